# Runs PROGRAM with ARGS (a ;-list), optionally feeding STDIN from a file, and checks the exit
# code and regular expressions on stdout and stderr. An empty stdout is required when the
# expected exit code is 2 (docs/conventions.md §4: nothing on stdout for bad usage or input).
set(input_args)
if(STDIN)
  set(input_args INPUT_FILE ${STDIN})
endif()
execute_process(COMMAND ${PROGRAM} ${ARGS} ${input_args}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL EXPECT_EXIT)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}':\n${out}")
endif()
if(EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(EXPECT_EXIT STREQUAL "2" AND NOT out STREQUAL "")
  message(FATAL_ERROR "exit code 2 must print nothing on stdout, got:\n${out}")
endif()
