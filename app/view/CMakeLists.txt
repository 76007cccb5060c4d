# shadestep-view: the window app (GLFW 3.3 + ImGui's glfw and OpenGL 3 backends). Links GLVND's
# libGL and so must never link shadestep_gl / libOSMesa: its OpenGL reference image comes from
# the CLI (`shadestep render --method gl-...`) run as a child process.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)  # libglfw3-dev 3.3.8
pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)      # x11_key_times.cpp: GLFW's X display's queue
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
add_executable(shadestep-view main.cpp view_app.cpp cli_reference.cpp x11_key_times.cpp error_window.cpp ../common/workspace_frame.cpp ../gl_texture/gl_texture_store.cpp)
target_include_directories(shadestep-view PRIVATE ../gl_texture ../common)
target_link_libraries(shadestep-view PRIVATE shadestep_ui shadestep_io PkgConfig::GLFW3 PkgConfig::X11 OpenGL::GL shadestep_warnings)
# Next to the CLI (build/app), so `shadestep view` can exec it and ../../lessons is the repo's.
set_target_properties(shadestep-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
add_dependencies(shadestep-view shadestep)
