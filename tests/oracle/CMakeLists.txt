# The oracle suite: OpenGL (Mesa llvmpipe through a headless backend) against itself (harness
# facts) and against the core rasterizer. Compiled once (shadestep_oracle_code, no GL library)
# and linked once per headless backend built (app/gl/CMakeLists.txt: one backend per executable):
# shadestep_oracle_tests on the default backend, shadestep_oracle_tests_<backend> on the other,
# whose ctest names start with the backend (EGL.GlFacts...). Each logs every image it draws, and
# GlBackends.OracleImagesAreIdentical checks that both backends drew the same images bit for bit.
file(GLOB SHADESTEP_ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shadestep_oracle_code OBJECT ${SHADESTEP_ORACLE_SOURCES})
target_link_libraries(shadestep_oracle_code PUBLIC shadestep_gl_code shadestep_core shadestep_io GTest::gtest PRIVATE shadestep_warnings)
set(oracle_images "${CMAKE_CURRENT_BINARY_DIR}/images")
target_compile_definitions(shadestep_oracle_code PRIVATE
  # Failing comparisons write core / GL / diff PNGs here, named by test and seed.
  SHADESTEP_ORACLE_OUT="${CMAKE_CURRENT_BINARY_DIR}/oracle-failures"
  # Every GL image's hashes, per backend and test (oracle_support.cpp).
  SHADESTEP_ORACLE_IMAGES="${oracle_images}"
  # Only to check that the embedded shaders equal the files in the source tree.
  SHADESTEP_GL_SHADER_DIR="${PROJECT_SOURCE_DIR}/app/gl/shaders"
  # The lessons' scene files the oracle draws as they are (lessons/scenes/scaled-sphere*.json).
  SHADESTEP_LESSON_SCENES="${PROJECT_SOURCE_DIR}/lessons/scenes")
foreach(backend IN LISTS SHADESTEP_GL_BUILT)
  if(backend STREQUAL SHADESTEP_GL_DEFAULT)
    set(exe shadestep_oracle_tests)
    set(prefix "")
  else()
    set(exe shadestep_oracle_tests_${backend})
    string(TOUPPER "${backend}." prefix)
  endif()
  add_executable(${exe})
  target_link_libraries(${exe} PRIVATE shadestep_oracle_code shadestep_gl_${backend} GTest::gtest_main shadestep_warnings)
  gtest_discover_tests(${exe} TEST_PREFIX "${prefix}" DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 FIXTURES_SETUP oracle_images_${backend})
endforeach()
list(LENGTH SHADESTEP_GL_BUILT backend_count)
if(backend_count GREATER 1)
  list(GET SHADESTEP_GL_BUILT 0 first)
  list(GET SHADESTEP_GL_BUILT 1 second)
  add_test(NAME GlBackends.OracleImagesAreIdentical
           COMMAND ${CMAKE_COMMAND} -DA=${oracle_images}/${first} -DB=${oracle_images}/${second}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_backend_images.cmake)
  set_tests_properties(GlBackends.OracleImagesAreIdentical PROPERTIES
                       FIXTURES_REQUIRED "oracle_images_${first};oracle_images_${second}")
endif()
