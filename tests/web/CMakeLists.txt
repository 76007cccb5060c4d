# The core in WebAssembly gives the same bits as natively.
#   native build: shadestep_web_hashes (the reference output)
#   web build (app/web/web.cmake): the same tool and the core's portable GoogleTest tests as
#   node programs (SINGLE_FILE: node 20 cannot fetch a .wasm from a path; NODERAWFS: the host's
#   files, so the tests read tests/data and lessons/ where they are), and their ctests.
add_executable(shadestep_web_hashes hashes.cpp)
target_link_libraries(shadestep_web_hashes PRIVATE shadestep_core shadestep_io shadestep_warnings)
if(NOT SHADESTEP_WEB)
  # The session's single-threaded mode (the page's), natively against the worker thread.
  add_executable(shadestep_web_session_tests test_session_on_poll.cpp)
  target_link_libraries(shadestep_web_session_tests PRIVATE shadestep_ui shadestep_io GTest::gtest_main shadestep_warnings)
  target_compile_definitions(shadestep_web_session_tests PRIVATE SHADESTEP_LESSONS="${PROJECT_SOURCE_DIR}/lessons")
  gtest_discover_tests(shadestep_web_session_tests DISCOVERY_TIMEOUT 60)
  return()
endif()

find_program(SHADESTEP_NODE node REQUIRED)
set(node_link -sSINGLE_FILE=1 -sNODERAWFS=1 -sENVIRONMENT=node -sEXIT_RUNTIME=1)
target_link_options(shadestep_web_hashes PRIVATE ${node_link})

if(SHADESTEP_NATIVE_HASHES)
  add_test(NAME WebCore.SameBitsAsNative
    COMMAND ${CMAKE_COMMAND} -DNATIVE=${SHADESTEP_NATIVE_HASHES} -DNODE=${SHADESTEP_NODE}
            -DWEB=$<TARGET_FILE:shadestep_web_hashes> -DROOT=${PROJECT_SOURCE_DIR}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_hashes.cmake)
  set_tests_properties(WebCore.SameBitsAsNative PROPERTIES TIMEOUT 600)
else()
  message(STATUS "SHADESTEP_NATIVE_HASHES not set: no native/wasm comparison test")
endif()

# The core's tests that need no threads, no child process and no OpenGL. Their files come from
# tests/test_files.hpp; SHADESTEP_CLI is left undefined so that one including cli_runner.hpp (which
# forks and runs programs) does not compile here.
set(gtest_dir /usr/src/googletest/googletest)  # libgtest-dev ships the sources
add_library(shadestep_web_gtest STATIC ${gtest_dir}/src/gtest-all.cc ${gtest_dir}/src/gtest_main.cc)
target_include_directories(shadestep_web_gtest SYSTEM PUBLIC ${gtest_dir}/include PRIVATE ${gtest_dir})
set(portable_tests test_camera test_compare test_deck_triangle test_float_chars test_lessons test_lighting
    test_mesh test_raster test_recording test_scene_io test_sliced_render)
list(TRANSFORM portable_tests PREPEND ${PROJECT_SOURCE_DIR}/tests/)
list(TRANSFORM portable_tests APPEND .cpp)
add_executable(shadestep_web_core_tests ${portable_tests})
target_include_directories(shadestep_web_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(shadestep_web_core_tests PRIVATE shadestep_core shadestep_io shadestep_web_gtest
                      nlohmann_json::nlohmann_json shadestep_warnings)
target_compile_definitions(shadestep_web_core_tests PRIVATE
  SHADESTEP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  SHADESTEP_LESSONS="${PROJECT_SOURCE_DIR}/lessons")
target_link_options(shadestep_web_core_tests PRIVATE ${node_link} -sTOTAL_STACK=4MB)
# The sliced recording's comparison (minutes in wasm: whole recordings of the 40x40 Gaussian,
# slice by slice) runs natively; the wasm core's recordings are compared with native ones by
# WebCore.SameBitsAsNative.
add_test(NAME WebCore.PortableTestsUnderNode COMMAND ${SHADESTEP_NODE} $<TARGET_FILE:shadestep_web_core_tests>
         --gtest_filter=-SlicedRender.RecordingEqualsOneRenderTraced)
set_tests_properties(WebCore.PortableTestsUnderNode PROPERTIES TIMEOUT 900)
