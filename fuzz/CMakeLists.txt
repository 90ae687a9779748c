# libFuzzer targets (clang only). The sanitize preset builds them with ASan + UBSan and the
# library instrumented for coverage (-fsanitize=fuzzer-no-link); CTest runs each for a short,
# fixed number of inputs from the committed seed corpus. docs/fuzzing.md says how to fuzz longer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARCID_BUILD_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ or use the sanitize preset")
endif()

# name, libraries, inputs per CTest run. The budgets keep each run under a minute under ASan on
# 2 cores: the CSV reader and the options parser take microseconds per input (300 000 options
# inputs take 10 s); the fitter targets ~0.1 s, dominated by inputs on which landau (and
# projected:landau) runs to its 200 000-pass cap.
set(ARCID_FUZZ_TARGETS
  "csv|arcid::core|20000"
  "circle2|arcid::fitters|300"
  "fit3d|arcid::fitters|300"
  "options|arcid::fitters|300000")
foreach(entry IN LISTS ARCID_FUZZ_TARGETS)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 libs)
  list(GET fields 2 runs)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${libs})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  arcid_set_warnings(fuzz_${name})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
  if(ARCID_BUILD_TESTS)
    add_test(NAME fuzz.${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${name}>
              ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${runs})
    # No PASS_REGULAR_EXPRESSION: it would make CTest ignore the exit code (a leak reported after
    # the completion line would pass); run_fuzz.sh requires both.
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 600)
  endif()
endforeach()
