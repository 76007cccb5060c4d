# cmake -DTOOL=shadestep_function_length -DFIXTURES=tests/style/fixtures -P check_fixture.cmake
execute_process(COMMAND "${TOOL}" "${FIXTURES}" "${FIXTURES}/allow.txt" 120 tree
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(expected_err
"tree/long.cpp:2: too_long is 121 lines; the limit is 120 (cut it into named steps)
${FIXTURES}/allow.txt: \"tree/long.cpp just_right\" is no longer over the limit: take it off the list
")
set(expected_out "allowed for now: tree/long.cpp:509: member is 121 lines\n")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "exit code ${rc}, expected 1\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT err STREQUAL expected_err)
  message(FATAL_ERROR "stderr:\n${err}\nexpected:\n${expected_err}")
endif()
if(NOT out STREQUAL expected_out)
  message(FATAL_ERROR "stdout:\n${out}\nexpected:\n${expected_out}")
endif()
