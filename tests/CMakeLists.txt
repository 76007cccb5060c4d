find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SHADESTEP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(shadestep_tests ${SHADESTEP_TEST_SOURCES})
target_link_libraries(shadestep_tests PRIVATE shadestep_core shadestep_io GTest::gtest_main nlohmann_json::nlohmann_json shadestep_warnings)
target_compile_definitions(shadestep_tests PRIVATE
  SHADESTEP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHADESTEP_LESSONS="${PROJECT_SOURCE_DIR}/lessons"
  SHADESTEP_CLI="$<TARGET_FILE:shadestep>")
add_dependencies(shadestep_tests shadestep)
gtest_discover_tests(shadestep_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(oracle)
add_subdirectory(ui)
add_subdirectory(bench)
add_subdirectory(fuzz)
add_subdirectory(web)
