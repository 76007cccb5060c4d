# Lesson figures: SVG text against `shadestep trace`, PDFs through poppler-utils,
# PNG goldens, no UI words, every lesson step in both languages.
add_executable(shadestep_figure_tests test_figures.cpp test_figure_layout.cpp)
target_link_libraries(shadestep_figure_tests PRIVATE shadestep_figures shadestep_figure_file shadestep_ui shadestep_io
  GTest::gtest_main nlohmann_json::nlohmann_json shadestep_warnings)
target_compile_definitions(shadestep_figure_tests PRIVATE
  SHADESTEP_LESSONS="${PROJECT_SOURCE_DIR}/lessons"
  SHADESTEP_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SHADESTEP_CLI="$<TARGET_FILE:shadestep>")
# tests/ for cli_runner.hpp, the suites' one way to run a program and make a scratch folder.
target_include_directories(shadestep_figure_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(shadestep_figure_tests shadestep)
gtest_discover_tests(shadestep_figure_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
