find_package(GTest REQUIRED)
string(REPLACE ";" "," built_csv "${SHADESTEP_GL_BUILT}")
include(GoogleTest)

file(GLOB SHADESTEP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SHADESTEP_TEST_SOURCES EXCLUDE REGEX "test_vocabulary\\.cpp$")  # its own executable, below
add_executable(shadestep_tests ${SHADESTEP_TEST_SOURCES})
target_link_libraries(shadestep_tests PRIVATE shadestep_core shadestep_io GTest::gtest_main nlohmann_json::nlohmann_json shadestep_warnings)
target_compile_definitions(shadestep_tests PRIVATE
  SHADESTEP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHADESTEP_LESSONS="${PROJECT_SOURCE_DIR}/lessons"
  SHADESTEP_CLI="$<TARGET_FILE:shadestep>"
  # The headless OpenGL backends built (app/gl/CMakeLists.txt), for tests/test_gl_backends.cpp.
  SHADESTEP_GL_BUILT="${built_csv}" SHADESTEP_GL_DEFAULT="${SHADESTEP_GL_DEFAULT}")
add_dependencies(shadestep_tests ${SHADESTEP_CLI_TARGETS})
gtest_discover_tests(shadestep_tests DISCOVERY_TIMEOUT 60)
# The CLI and export tests once more through the other headless backend: SHADESTEP_GL makes the
# `shadestep` they run hand over to shadestep-egl (app/cli/gl_backend_select.hpp).
if("egl" IN_LIST SHADESTEP_GL_BUILT AND NOT SHADESTEP_GL_DEFAULT STREQUAL "egl")
  gtest_discover_tests(shadestep_tests TEST_PREFIX "EGL." TEST_FILTER "Cli.*:Export.*" DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SHADESTEP_GL=egl")
endif()
# The deck's vocabulary and its three users (the trace writer, the lesson placeholders, the
# inspector's formulas in shadestep_ui): one executable that links all three.
add_executable(shadestep_vocabulary_tests test_vocabulary.cpp)
target_link_libraries(shadestep_vocabulary_tests PRIVATE shadestep_ui shadestep_io GTest::gtest_main nlohmann_json::nlohmann_json
                      shadestep_warnings)
target_compile_definitions(shadestep_vocabulary_tests PRIVATE SHADESTEP_LESSONS="${PROJECT_SOURCE_DIR}/lessons")
gtest_discover_tests(shadestep_vocabulary_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(oracle)
add_subdirectory(ui)
add_subdirectory(bench)
add_subdirectory(fuzz)
add_subdirectory(install)  # the install tree and the .deb (packaging/)
add_subdirectory(docs)     # every relative link in every .md resolves
add_subdirectory(style)    # no function over 120 lines
add_subdirectory(figures)
add_subdirectory(web)
