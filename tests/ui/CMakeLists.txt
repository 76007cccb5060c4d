# The visualizer's tests: panel text and maths (pure), the panels rendered headless through
# OSMesa (shadestep_headless_ui), and the real window under Xvfb (shadestep-view as a child).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(shadestep_ui_tests
  test_formulas.cpp
  test_stepping.cpp
  test_profile.cpp
  test_state.cpp
  test_headless.cpp
  test_window.cpp
  test_hostile.cpp
  test_cli_reference.cpp
  test_lessons_panel.cpp
  test_strings.cpp
  test_exercise_panel.cpp
  test_layout.cpp
  test_panel_details.cpp
  test_session.cpp
  test_keys.cpp
  test_input_queue.cpp
  test_ask_before_tell.cpp
  test_small_projectors.cpp
  test_clicker.cpp
  test_stable_images.cpp
  test_key_press_times.cpp
  test_settings.cpp
  test_corpora.cpp
  test_cli_messages.cpp
  test_page_mirror.cpp
  test_pointer.cpp
  test_narrow.cpp
  test_compare_panel.cpp
  test_error_words.cpp
  test_maps_panel.cpp
  test_vertex_drag.cpp
  test_lesson_maps_history.cpp
  ${PROJECT_SOURCE_DIR}/app/view/cli_reference.cpp)
# tests/ for cli_runner.hpp, the suites' one way to run a program and make a scratch folder.
target_include_directories(shadestep_ui_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/view ${PROJECT_SOURCE_DIR}/app/common
                           ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(shadestep_ui_tests PRIVATE shadestep_headless_ui shadestep_io GTest::gtest_main shadestep_warnings)
target_compile_definitions(shadestep_ui_tests PRIVATE
  SHADESTEP_LESSONS="${PROJECT_SOURCE_DIR}/lessons"
  SHADESTEP_VIEW="$<TARGET_FILE:shadestep-view>"
  SHADESTEP_CLI="$<TARGET_FILE:shadestep>"
  SHADESTEP_WINDOW_SESSION="${CMAKE_CURRENT_SOURCE_DIR}/window_session.sh"
  SHADESTEP_KEYBOARD_SESSION="${CMAKE_CURRENT_SOURCE_DIR}/keyboard_session.sh"
  SHADESTEP_MODIFIER_SESSION="${CMAKE_CURRENT_SOURCE_DIR}/modifier_session.sh"
  SHADESTEP_BURST_SESSION="${CMAKE_CURRENT_SOURCE_DIR}/burst_session.sh"
  SHADESTEP_RANDOM_KEYS_SESSION="${CMAKE_CURRENT_SOURCE_DIR}/random_keys_session.sh"
  SHADESTEP_ERROR_WINDOW_SESSION="${CMAKE_CURRENT_SOURCE_DIR}/error_window_session.sh"
  SHADESTEP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  SHADESTEP_UI_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(shadestep_ui_tests shadestep-view shadestep)
gtest_discover_tests(shadestep_ui_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
