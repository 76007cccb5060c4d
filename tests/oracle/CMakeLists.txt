# The oracle suite: OpenGL (Mesa llvmpipe through OSMesa) against itself (harness facts) and
# against the core rasterizer. Links shadestep_gl (libOSMesa) and never GLVND's libGL.
file(GLOB SHADESTEP_ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(shadestep_oracle_tests ${SHADESTEP_ORACLE_SOURCES})
target_link_libraries(shadestep_oracle_tests PRIVATE shadestep_gl shadestep_core shadestep_io GTest::gtest_main shadestep_warnings)
target_compile_definitions(shadestep_oracle_tests PRIVATE
  # Failing comparisons write core / GL / diff PNGs here, named by test and seed.
  SHADESTEP_ORACLE_OUT="${CMAKE_CURRENT_BINARY_DIR}/oracle-failures"
  # Only to check that the embedded shaders equal the files in the source tree.
  SHADESTEP_GL_SHADER_DIR="${PROJECT_SOURCE_DIR}/app/gl/shaders")
gtest_discover_tests(shadestep_oracle_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
