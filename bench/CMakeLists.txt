find_package(benchmark REQUIRED)
add_executable(takt_bench profile_bench.cpp design_bench.cpp sim_bench.cpp move_bench.cpp cell_bench.cpp kinematics_bench.cpp any_state_bench.cpp stop_bench.cpp replan_bench.cpp)
target_link_libraries(takt_bench PRIVATE takt benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(takt_bench PRIVATE TAKT_BENCH_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  TAKT_BENCH_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
