find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)

add_executable(takt_tests
  main.cpp
  math/polynomial_test.cpp
  math/interval_roots_test.cpp
  math/bernstein_test.cpp
  math/small_roots_test.cpp
  profile/bezier_ramp_test.cpp
  profile/compiled_ramp_test.cpp
  profile/error_shapes_test.cpp
  profile/bezier_profile_test.cpp
  profile/piecewise_profiles_test.cpp
  profile/profile_properties_test.cpp
  profile/time_optimal_from_state_test.cpp
  profile/min_duration_test.cpp
  profile/sampling_test.cpp
  profile/input_shaper_test.cpp
  profile/valid_ranges_test.cpp
  metrics/profile_metrics_test.cpp
  metrics/rotary_acceleration_test.cpp
  metrics/shaped_peaks_test.cpp
  kinematics/arm_kinematics_test.cpp
  physics/slip_test.cpp
  design/response_surface_test.cpp
  design/quintic_jerk_experiment_test.cpp
  design/pareto_test.cpp
  design/nsga2_design_test.cpp
  design/paper_asymmetric_test.cpp
  design/move_and_settle_test.cpp
  design/shaped_design_test.cpp
  sim/simulation_test.cpp
  sim/arm_simulation_test.cpp
  sim/spectrum_test.cpp
  sim/modal_test.cpp
  sim/settling_model_test.cpp
  sim/torque_driven_mode_test.cpp
  ilc/learning_control_test.cpp
  spec/profile_file_test.cpp
  spec/boundary_states_test.cpp
  spec/path_start_states_test.cpp
  spec/robot_file_test.cpp
  io/csv_table_test.cpp
  spec/design_file_test.cpp
  io/trajectory_manifest_test.cpp
  report/table_test.cpp
  report/figure_test.cpp
  spec/study_file_test.cpp
  study/study_steps_test.cpp
  io/toml_reader_test.cpp
  io/atomic_file_test.cpp
  export/trajectory_csv_test.cpp
  report/html_report_test.cpp
  math/bisection_test.cpp
  sim/discrete_lti_test.cpp
  sim/robot_model_test.cpp
  design/bezier_design_test.cpp
  design/time_optimal_design_test.cpp
  coordinated/move_test.cpp
  sweep/sweep_file_test.cpp
  coordinated/motor_extremes_test.cpp
  coordinated/move_properties_test.cpp
  coordinated/path_stop_test.cpp
  coordinated/replan_test.cpp
  coordinated/moving_ends_test.cpp
  export/move_csv_test.cpp
  export/knot_placement_test.cpp
  export/knot_file_test.cpp
  spec/move_file_test.cpp
  spec/cell_file_test.cpp
  design/move_design_test.cpp
  cell/transfer_test.cpp
  cell/cycle_test.cpp
  cell/periodic_schedule_test.cpp
  cell/cycle_schedule_test.cpp
  cell/lot_test.cpp
  cell/swap_lot_test.cpp
  cell/swap_test.cpp
  cell/swap_cycle_test.cpp
  cell/motor_limited_transfer_test.cpp
  calibration/calibration_test.cpp
  study/calibration_step_test.cpp
  design/front_polish_test.cpp
  design/population_search_test.cpp
  sim/noisy_settling_test.cpp
)
# The study's steps and sections are the library's own (src/study/*.hpp); their tests reach them there.
target_include_directories(takt_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(takt_tests PRIVATE takt GTest::gtest GTest::gmock rapidcheck Eigen3::Eigen)
target_compile_definitions(takt_tests PRIVATE TAKT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_precompile_headers(takt_tests PRIVATE ${TAKT_COMMON_HEADERS} <gtest/gtest.h> <gmock/gmock.h>
  <rapidcheck.h> <rapidcheck/gtest.h> <Eigen/Dense> <nlohmann/json.hpp> <toml++/toml.h>)
include(GoogleTest)
gtest_discover_tests(takt_tests DISCOVERY_TIMEOUT 60)

# The integration tests run the real command. Under the sanitizers only the unit and property tests
# above and one small study run (below): the unsanitized suite has run every integration test, and
# the sanitizers need each path taken, not every example.
set(takt_test_env TAKT=$<TARGET_FILE:takt_cli> EXAMPLES=${PROJECT_SOURCE_DIR}/examples
    DATA=${CMAKE_CURRENT_SOURCE_DIR}/data)
# Runs that several tests check are written here once (ctest fixtures), not once per test.
set(takt_test_runs ${PROJECT_BINARY_DIR}/test-runs)

if(TAKT_SANITIZE)
  set(study_budget smoke)
else()
  set(study_budget reduced)
endif()
# One study run, shared: its report checked and rendered in a browser.
add_test(NAME study.run
  COMMAND ${CMAKE_COMMAND} -E env ${takt_test_env}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/study/run_study.sh ${takt_test_runs}/study ${study_budget})
set_tests_properties(study.run PROPERTIES FIXTURES_SETUP study_report)
# The rerun from the effective study.toml is scripts/check-figures' (CI): a second study here would
# double the suite's longest path.
add_test(NAME study.end_to_end
  COMMAND ${CMAKE_COMMAND} -E env ${takt_test_env} REPORT=${takt_test_runs}/study RERUN=0
          HERE=${CMAKE_CURRENT_SOURCE_DIR}/study bash ${CMAKE_CURRENT_SOURCE_DIR}/study/study_test.sh)
set_tests_properties(study.end_to_end PROPERTIES FIXTURES_REQUIRED study_report)
# The longest tests start first (ctest runs higher costs first): on a clean clone it has no timings
# of its own yet, and a long test started last would run alone.
# Under the sanitizers the study's calibration fits alone take about 20 minutes: past ctest's default
# 1500 s limit on a slow day.
set_tests_properties(study.run PROPERTIES COST 1000 TIMEOUT 3600)

if(NOT TAKT_SANITIZE)
  add_test(NAME study.renders_in_chromium
    COMMAND ${CMAKE_COMMAND} -E env ${takt_test_env} REPORT=${takt_test_runs}/study
            bash ${CMAKE_CURRENT_SOURCE_DIR}/study/render_test.sh)
  set_tests_properties(study.renders_in_chromium PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED study_report)

  # End-to-end runs of the real command on the example files; every bad input file; exports a
  # controller can trust (sidecar, takt check, SIGKILL mid-export); same seed, same bytes.
  foreach(name cli bad_inputs exports determinism knots calibrate solve stop moves sweep)
    set(test_name cli.${name})
    if(name STREQUAL cli)
      set(test_name cli.end_to_end)
    endif()
    add_test(NAME ${test_name}
      COMMAND ${CMAKE_COMMAND} -E env ${takt_test_env} bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}_test.sh)
  endforeach()
  # The cell commands end to end; a transfer's rows checked by a reader of their own.
  add_test(NAME cli.cell
    COMMAND ${CMAKE_COMMAND} -E env ${takt_test_env} HERE=${CMAKE_CURRENT_SOURCE_DIR}/cli
            bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cell_test.sh)
  # The longest scripts first: on a fresh build ctest has no timings of its own, and one of them
  # started last would leave a core idle for its whole run.
  set_tests_properties(cli.bad_inputs cli.determinism cli.cell PROPERTIES COST 500)

  # The install rules and package config: a separate project finds and links takt::takt.
  add_test(NAME install.find_package
    COMMAND ${CMAKE_COMMAND} -E env BUILD=${PROJECT_BINARY_DIR} SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install
            bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh)

  # The Python module against the command (pytest, Debian's python3).
  if(TAKT_BUILD_PYTHON)
    add_test(NAME python.bindings
      COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python TAKT=$<TARGET_FILE:takt_cli> DATA=${CMAKE_CURRENT_SOURCE_DIR}/data
              EXAMPLES=${PROJECT_SOURCE_DIR}/examples PYTHONDONTWRITEBYTECODE=1
              ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.bindings PROPERTIES COST 300)
  endif()

  # The headline-figures checker (scripts/check-figures) on cases of its own.
  add_test(NAME figures.checker COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/figures/check_figures_test.py)

  # The module order of docs/architecture.md, on every #include (and a self-test of the checker).
  add_test(NAME layers.include_order
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_SOURCE_DIR})
endif()
