# Style checks on the sources themselves.
# Style.FunctionsAreAtMost120Lines: no function in core/, ui/ or app/ is over 120 lines, but for
# those in long_functions.txt, a list that may only shrink (function_length.cpp says how).
add_executable(shadestep_function_length function_length.cpp)
target_link_libraries(shadestep_function_length PRIVATE shadestep_warnings)
add_test(NAME Style.FunctionsAreAtMost120Lines
         COMMAND shadestep_function_length ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/long_functions.txt 120
                 core ui app)
# The check itself, on a fixture whose line counts are known: a 121-line function fails, a
# 120-line one and a 130-line table do not, a listed 121-line member passes, a stale entry fails.
add_test(NAME Style.FunctionLengthCheckCountsExactly
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:shadestep_function_length>
                 -DFIXTURES=${CMAKE_CURRENT_SOURCE_DIR}/fixtures -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fixture.cmake)
# Style.NoIssueNumbersInTheSources: history lives in git, not in comments or READMEs.
add_test(NAME Style.NoIssueNumbersInTheSources
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/no_history.cmake)
