# The code a fuzz input runs, shared by the fuzzer and the regression test.
add_library(ppcbed_fuzz_input scenario_input.cc reader_input.cc)
target_include_directories(ppcbed_fuzz_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppcbed_fuzz_input PUBLIC ppcbed_run)
target_compile_options(ppcbed_fuzz_input PRIVATE ${PPCBED_WARNINGS})

# The libFuzzer target: only in the fuzzing configuration (clang, -DPPCBED_FUZZ=ON; `make fuzz`).
if(PPCBED_FUZZ)
  add_executable(scenario_fuzzer scenario_fuzzer.cc)
  target_link_libraries(scenario_fuzzer PRIVATE ppcbed_fuzz_input)
  target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
  add_executable(reader_fuzzer reader_fuzzer.cc)
  target_link_libraries(reader_fuzzer PRIVATE ppcbed_fuzz_input)
  target_link_options(reader_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
