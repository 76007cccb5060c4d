# shadestep_ui: Dear ImGui panels over the core's data. No window code, no GLFW, no GL headers:
# images reach the panels as texture handles through ui/texture.hpp, which each app implements
# for its GL backend (app/view: OpenGL 3 via GLFW; app/headless_ui: OpenGL 2, headless; app/web:
# WebGL2). It links nothing of app/ (no upward dependency: the atomic file writes it needs are the core's).
if(NOT TARGET PkgConfig::IMGUI)  # the web build (app/web) brings its own, compiled from source
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # libimgui-dev 1.86 (imported: SYSTEM includes)
endif()

# shadestep_figures: the lesson figures drawn on a small Canvas interface (ui/figures; no ImGui),
# with the profile maths they plot (src/profile.cpp has no ImGui either).
add_library(shadestep_figures STATIC
  figures/canvas.cpp
  figures/common.cpp
  figures/words.cpp
  figures/figures.cpp
  figures/stage_figure.cpp
  figures/stage_overlay.cpp
  figures/vectors_figure.cpp
  figures/wireframe_figure.cpp
  figures/plot_figures.cpp
  figures/compare_figure.cpp
  figures/map_figure.cpp
  figures/describe.cpp
  figures/image_figure.cpp
  src/profile.cpp)
target_include_directories(shadestep_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shadestep_figures PUBLIC shadestep_core PRIVATE shadestep_warnings)

add_library(shadestep_ui STATIC
  src/scene_doc.cpp
  src/session.cpp
  src/stepping.cpp
  src/stage.cpp
  src/formulas.cpp
  src/inspector.cpp
  src/compare_panel.cpp
  src/maps_panel.cpp
  src/imgui_canvas.cpp
  src/mach_panel.cpp
  src/controls_panel.cpp
  src/theme.cpp
  src/app_state.cpp
  src/input_queue.cpp
  src/keys.cpp
  src/key_table.cpp
  src/workspace.cpp
  src/paths.cpp
  src/lesson_panel.cpp
  src/strings.cpp
  src/exercise_panel.cpp
  src/settings.cpp
  src/page_mirror.cpp
  src/error_words.cpp)
target_include_directories(shadestep_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shadestep_ui
  PUBLIC shadestep_core shadestep_figures PkgConfig::IMGUI nlohmann_json::nlohmann_json
  PRIVATE shadestep_warnings)
if(NOT SHADESTEP_WEB)  # the web build is single-threaded (SessionThreading::on_poll)
  find_package(Threads REQUIRED)
  target_link_libraries(shadestep_ui PUBLIC Threads::Threads)
endif()
# Where the programs of THIS build find the lessons (ui/include/shadestep/ui/paths.hpp): an
# executable inside this binary folder reads this source tree's lessons, any other one (installed)
# <prefix>/share/shadestep/lessons. Only paths.cpp sees the two paths.
set_source_files_properties(src/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "SHADESTEP_BUILD_DIR=\"${PROJECT_BINARY_DIR}\";SHADESTEP_SOURCE_LESSONS=\"${PROJECT_SOURCE_DIR}/lessons\"")
