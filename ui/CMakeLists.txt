# shadestep_ui: Dear ImGui panels over the core's data. No window code, no GLFW, no GL headers:
# images reach the panels as texture handles through ui/texture.hpp, which each app implements
# for its GL backend (app/view: OpenGL 3 via GLFW; app/headless_ui: OpenGL 2, headless). It links
# nothing of app/ (no upward dependency: the atomic file writes it needs are the core's).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # libimgui-dev 1.86 (imported: SYSTEM includes)

add_library(shadestep_ui STATIC
  src/scene_doc.cpp
  src/session.cpp
  src/stepping.cpp
  src/stage.cpp
  src/formulas.cpp
  src/inspector.cpp
  src/profile.cpp
  src/compare_panel.cpp
  src/mach_panel.cpp
  src/controls_panel.cpp
  src/theme.cpp
  src/app_state.cpp
  src/workspace.cpp
  src/paths.cpp
  src/lesson_panel.cpp
  src/strings.cpp
  src/exercise_panel.cpp)
target_include_directories(shadestep_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shadestep_ui
  PUBLIC shadestep_core PkgConfig::IMGUI nlohmann_json::nlohmann_json
  PRIVATE shadestep_warnings)
find_package(Threads REQUIRED)
target_link_libraries(shadestep_ui PUBLIC Threads::Threads)
# Where the programs of THIS build find the lessons (ui/include/shadestep/ui/paths.hpp): an
# executable inside this binary folder reads this source tree's lessons, any other one (installed)
# <prefix>/share/shadestep/lessons. Only paths.cpp sees the two paths.
set_source_files_properties(src/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "SHADESTEP_BUILD_DIR=\"${PROJECT_BINARY_DIR}\";SHADESTEP_SOURCE_LESSONS=\"${PROJECT_SOURCE_DIR}/lessons\"")
