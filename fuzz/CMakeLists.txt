# libFuzzer targets (clang only): configure with CC=clang CXX=clang++ -DTAKT_FUZZ=ON; scripts/fuzz
# builds and runs them.
foreach(target spec_fuzz csv_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE takt)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
