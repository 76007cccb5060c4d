# shadestep_ui: Dear ImGui panels over the core's data. No window code, no GLFW, no GL headers:
# images reach the panels as texture handles through ui/texture.hpp, which each app implements
# for its GL backend (app/view: OpenGL 3 via GLFW; app/headless_ui: OpenGL 2 via OSMesa).
if(NOT TARGET PkgConfig::IMGUI)  # the web build (app/web) brings its own, compiled from source
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # libimgui-dev 1.86 (imported: SYSTEM includes)
endif()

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
  src/strings.cpp)
target_include_directories(shadestep_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shadestep_ui
  PUBLIC shadestep_core shadestep_io PkgConfig::IMGUI nlohmann_json::nlohmann_json
  PRIVATE shadestep_warnings)
if(NOT SHADESTEP_WEB)  # the web build is single-threaded (SessionThreading::on_poll)
  find_package(Threads REQUIRED)
  target_link_libraries(shadestep_ui PUBLIC Threads::Threads)
endif()
