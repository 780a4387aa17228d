cmake_minimum_required(VERSION 3.25)
project(takt VERSION 0.1.0 DESCRIPTION "Motion profiles for wafer-transfer robots" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy and clangd
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TAKT_BUILD_TESTS "Build the test suite" ON)
option(TAKT_BUILD_BENCH "Build the benchmarks" ON)
option(TAKT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# Off by default so that binaries run on any x86-64; on lets the compiler use the building machine's
# FMA and vector units (a few ns less per evaluation; results differ in the last bits).
option(TAKT_NATIVE "Tune the build for this machine (-march=native -ffp-contract=fast)" OFF)

# libFuzzer targets (fuzz/): clang only; the library is instrumented for coverage and sanitized.
option(TAKT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(TAKT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TAKT_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TAKT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TAKT_NATIVE)
  add_compile_options(-march=native -ffp-contract=fast)
endif()

# Unity builds: each target's sources compiled in batches, so that the heavy headers (Eigen, CLI11,
# nlohmann-json, GoogleTest) are parsed and their common code generated once per batch, not once per
# file (docs/building.md). Off gives one object per source, as clang-tidy and clangd read them.
option(TAKT_UNITY_BUILD "Compile each target's sources in batches of TAKT_UNITY_BATCH" ON)
set(TAKT_UNITY_BATCH 8 CACHE STRING "Sources per unity batch")
set(CMAKE_UNITY_BUILD ${TAKT_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE ${TAKT_UNITY_BATCH})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Pagmo REQUIRED)
# pagmo's shared library fills its benchmark problems' tables as it loads, some 40 ms at the start of
# every takt run and every test process; its static archive brings in only the algorithms takt calls
# (docs/building.md). An installed takt's users link pagmo as its package exports it.
find_library(TAKT_PAGMO_ARCHIVE NAMES libpagmo.a)
if(TAKT_PAGMO_ARCHIVE)
  find_package(TBB REQUIRED)  # the archive's own dependency, which the shared library carries inside
  add_library(takt_pagmo STATIC IMPORTED)
  get_target_property(TAKT_PAGMO_INCLUDES Pagmo::pagmo INTERFACE_INCLUDE_DIRECTORIES)
  get_target_property(TAKT_PAGMO_DEPENDENCIES Pagmo::pagmo INTERFACE_LINK_LIBRARIES)
  set_target_properties(takt_pagmo PROPERTIES
    IMPORTED_LOCATION ${TAKT_PAGMO_ARCHIVE}
    INTERFACE_INCLUDE_DIRECTORIES "${TAKT_PAGMO_INCLUDES}"
    INTERFACE_LINK_LIBRARIES "${TAKT_PAGMO_DEPENDENCIES};TBB::tbb")
else()
  add_library(takt_pagmo INTERFACE IMPORTED)
  set_target_properties(takt_pagmo PROPERTIES INTERFACE_LINK_LIBRARIES Pagmo::pagmo)
endif()
# The archive's code is not position-independent: a shared object (the Python module) takes the
# shared library.
set(TAKT_SHARED_CONSUMER "$<OR:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY>,$<STREQUAL:$<TARGET_PROPERTY:TYPE>,MODULE_LIBRARY>>")
set(TAKT_PAGMO "$<IF:${TAKT_SHARED_CONSUMER},Pagmo::pagmo,takt_pagmo>")
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(Ceres 2 REQUIRED)  # the calibration's least squares

include(GNUInstallDirs)

# The library: numeric core (math, profile, metrics) and the file formats (io).
add_library(takt
  src/math/polynomial.cpp
  src/math/interval_roots.cpp
  src/math/bernstein.cpp
  src/math/small_roots.cpp
  src/profile/bezier_ramp.cpp
  src/profile/bezier_profile.cpp
  src/profile/compiled_ramp.cpp
  src/profile/piecewise_jerk_profile.cpp
  src/profile/boundary_profile.cpp
  src/profile/signed_limits.cpp
  src/profile/motion_limits.cpp
  src/profile/valid_ranges.cpp
  src/profile/scurve.cpp
  src/profile/time_optimal.cpp
  src/profile/cruise_family.cpp
  src/profile/junction_family.cpp
  src/profile/time_optimal_from_state.cpp
  src/profile/uddu_candidates.cpp
  src/profile/brake.cpp
  src/profile/jerk_trajectory.cpp
  src/profile/state_limits.cpp
  src/profile/time_optimal_batch.cpp
  src/profile/trapezoid.cpp
  src/profile/profile.cpp
  src/profile/sampling.cpp
  src/profile/input_shaper.cpp
  src/profile/shaped_profile.cpp
  src/profile/breakpoints.cpp
  src/profile/synchronization.cpp
  src/kinematics/arm_kinematics.cpp
  src/physics/slip.cpp
  src/coordinated/move.cpp
  src/coordinated/wafer_extremes.cpp
  src/coordinated/motor_extremes.cpp
  src/coordinated/move_metrics.cpp
  src/coordinated/path.cpp
  src/coordinated/path_stop.cpp
  src/coordinated/replan.cpp
  src/coordinated/state_sync.cpp
  src/coordinated/axis_brake.cpp
  src/metrics/ramp_extrema.cpp
  src/sim/robot_model.cpp
  src/sim/arm_model.cpp
  src/sim/arm_simulation.cpp
  src/sim/discrete_lti.cpp
  src/sim/servo_plant.cpp
  src/sim/simulation.cpp
  src/sim/spectrum.cpp
  src/sim/modal.cpp
  src/sim/noisy_settling.cpp
  src/sim/settling_model.cpp
  src/ilc/learning_control.cpp
  src/cell/cell.cpp
  src/cell/motor_check.cpp
  src/cell/polar_equivalent.cpp
  src/cell/path_lower_bound.cpp
  src/cell/transfer_leg.cpp
  src/cell/transfer_schedule.cpp
  src/cell/transfer_design.cpp
  src/cell/swap_design.cpp
  src/cell/swap_parts.cpp
  src/cell/half_swap_design.cpp
  src/cell/carry_design.cpp
  src/cell/periodic_schedule.cpp
  src/cell/sequences.cpp
  src/cell/cycle_schedule.cpp
  src/cell/leg_designs.cpp
  src/cell/swap_legs.cpp
  src/cell/cycle.cpp
  src/cell/lot.cpp
  src/calibration/robot_parameter.cpp
  src/calibration/residuals.cpp
  src/calibration/fit_statistics.cpp
  src/calibration/run_fit.cpp
  src/calibration/calibration.cpp
  src/design/central_composite.cpp
  src/design/response_surface.cpp
  src/design/quintic_jerk_experiment.cpp
  src/design/bezier_design.cpp
  src/design/pareto.cpp
  src/design/front_polish.cpp
  src/design/nsga2_design.cpp
  src/design/paper_asymmetric.cpp
  src/design/design_run.cpp
  src/design/settling_objective.cpp
  src/design/time_optimal_design.cpp
  src/design/trapezoid_design.cpp
  src/design/shaped_design.cpp
  src/design/shaped_design_run.cpp
  src/design/move_scaling.cpp
  src/design/move_design_problem.cpp
  src/design/move_design.cpp
  src/design/population_search.cpp
  src/metrics/profile_metrics.cpp
  src/metrics/shaped_peaks.cpp
  src/metrics/rotary_acceleration.cpp
  src/io/toml_reader.cpp
  src/io/toml_text.cpp
  src/spec/profile_file.cpp
  src/spec/move_file.cpp
  src/spec/path_file.cpp
  src/spec/move_design_file.cpp
  src/spec/cell_file.cpp
  src/io/atomic_file.cpp
  src/export/trajectory_csv.cpp
  src/export/move_csv.cpp
  src/export/blade_csv.cpp
  src/export/hermite_segment.cpp
  src/export/knot_source.cpp
  src/export/knot_placement.cpp
  src/export/knot_file.cpp
  src/export/knot_manifest.cpp
  src/export/knot_check.cpp
  src/export/controller_program.cpp
  src/io/csv_table.cpp
  src/spec/design_file.cpp
  src/spec/robot_file.cpp
  src/spec/calibration_file.cpp
  src/spec/solve_file.cpp
  src/spec/stop_motion.cpp
  src/io/sha256.cpp
  src/io/trajectory_manifest.cpp
  src/io/trajectory_check.cpp
  src/report/table.cpp
  src/report/figure.cpp
  src/report/stop_json.cpp
  src/report/gantt_chart.cpp
  src/report/html_report.cpp
  src/report/result_json.cpp
  src/report/cell_json.cpp
  src/report/calibration_json.cpp
  src/spec/study_file.cpp
  src/study/move_study.cpp
  src/study/steps/designs.cpp
  src/study/steps/asymmetric.cpp
  src/study/steps/comparators.cpp
  src/study/steps/settle_designs.cpp
  src/study/steps/simulation.cpp
  src/study/steps/learning.cpp
  src/study/steps/response_surface.cpp
  src/study/sections/common.cpp
  src/study/sections/summary.cpp
  src/study/sections/designs.cpp
  src/study/sections/comparators.cpp
  src/study/sections/slip.cpp
  src/study/sections/simulation.cpp
  src/study/sections/learning.cpp
  src/study/sections/response_surface.cpp
  src/study/sections/settle.cpp
  src/study/sections/transfers.cpp
  src/study/sections/linkage.cpp
  src/study/steps/transfers.cpp
  src/study/steps/cluster.cpp
  src/study/sections/cluster.cpp
  src/study/steps/calibration.cpp
  src/study/sections/calibration.cpp
  src/study/study_output.cpp
  src/study/study.cpp
  src/sweep/sweep_command.cpp
  src/sweep/case_file.cpp
  src/sweep/sweep_file.cpp
  src/sweep/sweep_cases.cpp
  src/sweep/case_run.cpp
  src/sweep/sweep_results.cpp
  src/sweep/sweep_run.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_study_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_cell_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_linkage_cell_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_cluster_cell_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
)
add_library(takt::takt ALIAS takt)
# The built-in study is examples/study.toml itself, compiled in: the file users copy is the default.
# The built-in cells (the study's transfers, its frog-leg and its cluster tool) are examples/cell.toml,
# cell_frogleg.toml and cluster.toml, compiled in the same way; editing an example reconfigures.
function(takt_embed_example function header example)
  set(TAKT_EMBED_SOURCE examples/${example})
  set(TAKT_EMBED_HEADER ${header})
  set(TAKT_EMBED_FUNCTION ${function})
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/examples/${example} TAKT_EMBED_TEXT)
  configure_file(cmake/embedded_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/${function}.cpp @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS examples/${example})
endfunction()
takt_embed_example(default_study_text takt/spec/study_file.hpp study.toml)
takt_embed_example(default_cell_text takt/spec/cell_file.hpp cell.toml)
takt_embed_example(default_linkage_cell_text takt/spec/cell_file.hpp cell_frogleg.toml)
takt_embed_example(default_cluster_cell_text takt/spec/cell_file.hpp cluster.toml)
# takt_version in sidecars and summaries, `takt --version`.
configure_file(cmake/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp @ONLY)
target_include_directories(takt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(takt PUBLIC cxx_std_20)
# GCC 12 warns on designated initializers that leave members at their defaults, which is their point.
set(TAKT_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
target_compile_options(takt PRIVATE ${TAKT_WARNINGS})
target_link_libraries(takt PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
  PRIVATE Eigen3::Eigen Boost::headers $<BUILD_INTERFACE:${TAKT_PAGMO}> $<INSTALL_INTERFACE:Pagmo::pagmo>
          OpenSSL::Crypto Ceres::ceres)
set_target_properties(takt PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The headers most of the library's sources read, parsed once per build (docs/building.md).
set(TAKT_COMMON_HEADERS <algorithm> <array> <cmath> <limits> <memory> <optional> <string> <vector>)
target_precompile_headers(takt PRIVATE ${TAKT_COMMON_HEADERS} <Eigen/Dense> <nlohmann/json.hpp>
  <toml++/toml.h>)

# The command.
add_executable(takt_cli cli/main.cpp cli/evaluate.cpp cli/sample.cpp cli/check.cpp cli/export.cpp cli/rsm.cpp cli/design.cpp cli/simulate.cpp cli/spectrum.cpp cli/modal.cpp cli/ilc.cpp cli/study.cpp cli/transfer.cpp cli/cycle.cpp cli/lot.cpp cli/swap.cpp cli/calibrate.cpp cli/solve.cpp cli/stop.cpp cli/sweep.cpp
  cli/help_formatter.cpp)
set_target_properties(takt_cli PROPERTIES OUTPUT_NAME takt RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The command's own code parses options and writes JSON; the numeric work is the library's, built at
# the build type's level. -O1 halves the command's compile time and costs it nothing measurable.
set(TAKT_WIRING_OPTIMIZATION $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
target_compile_options(takt_cli PRIVATE ${TAKT_WARNINGS} ${TAKT_WIRING_OPTIMIZATION})
target_link_libraries(takt_cli PRIVATE takt CLI11::CLI11 nlohmann_json::nlohmann_json)
target_precompile_headers(takt_cli PRIVATE ${TAKT_COMMON_HEADERS} <CLI/CLI.hpp> <nlohmann/json.hpp>
  <toml++/toml.h>)

# Install rules and a package config, so that `find_package(takt)` gives takt::takt.
include(CMakePackageConfigHelpers)
install(TARGETS takt EXPORT taktTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS takt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/takt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT taktTargets NAMESPACE takt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/takt)
configure_package_config_file(cmake/taktConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/taktConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/takt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/taktConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/taktConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/taktConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/takt)

# Python bindings (python/): on when pybind11 and Debian's Python are found. Debian's interpreter is
# preferred, as it is the one with Debian's numpy, pytest and matplotlib.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
set(takt_python_default OFF)
if(Python_FOUND AND pybind11_FOUND AND NOT TAKT_FUZZ)
  set(takt_python_default ON)
endif()
option(TAKT_BUILD_PYTHON "Build the Python module (pybind11)" ${takt_python_default})
if(TAKT_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "TAKT_BUILD_PYTHON needs pybind11 (apt-get install pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
endif()

if(TAKT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TAKT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TAKT_FUZZ)
  add_subdirectory(fuzz)
endif()
