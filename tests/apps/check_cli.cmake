# Runs PROGRAM with ARGS (a ;-list), optionally feeding STDIN from a file, and checks the exit
# code and regular expressions on stdout and stderr. An empty stdout is required when the
# expected exit code is 2 (docs/conventions.md §4: nothing on stdout for bad usage or input).
# Optional: REJECT, a regular expression neither stdout nor stderr may match; NO_GLOB, a glob
# that must match no file afterwards (stray temporary files, a folder that must not be made);
# TTY, run under a pseudo-terminal (script(1)): stdout and stderr both arrive as stdout;
# SHELL, run through sh -c, so that an argument written '' is an empty argument (a CMake list
# drops empty elements).
if(NO_GLOB)
  file(GLOB stale "${NO_GLOB}")  # left by an earlier run: the check is about this one
  if(stale)
    file(REMOVE_RECURSE ${stale})
  endif()
endif()
set(input_args)
if(STDIN)
  set(input_args INPUT_FILE ${STDIN})
endif()
if(TTY)
  list(JOIN ARGS " " arg_text)
  execute_process(COMMAND script -qec "${PROGRAM} ${arg_text}" /dev/null
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
elseif(SHELL)
  list(JOIN ARGS " " arg_text)
  execute_process(COMMAND sh -c "${PROGRAM} ${arg_text}" ${input_args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
else()
  execute_process(COMMAND ${PROGRAM} ${ARGS} ${input_args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endif()
if(NOT rc STREQUAL EXPECT_EXIT)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}':\n${out}")
endif()
if(EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(REJECT AND (out MATCHES "${REJECT}" OR err MATCHES "${REJECT}"))
  message(FATAL_ERROR "output matches '${REJECT}':\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(EXPECT_EXIT STREQUAL "2" AND NOT TTY AND NOT out STREQUAL "")
  message(FATAL_ERROR "exit code 2 must print nothing on stdout, got:\n${out}")
endif()
if(NO_GLOB)
  file(GLOB stray "${NO_GLOB}")
  if(stray)
    message(FATAL_ERROR "left behind: ${stray}")
  endif()
endif()
