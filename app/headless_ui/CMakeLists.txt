# shadestep_headless_ui: the same ImGui panels rendered off-screen through a headless GL context
# (shadestep_gl's HeadlessContext) and ImGui's OpenGL 2 backend into a Framebuffer. Used by tests
# and figure export. Like shadestep_gl (see app/gl/CMakeLists.txt), compiled once without any GL
# library and linked once per backend: shadestep_headless_ui_osmesa, shadestep_headless_ui_egl;
# `shadestep_headless_ui` is the default backend's.
add_library(shadestep_headless_ui_code OBJECT src/headless_ui.cpp src/gl_reference.cpp ../gl_texture/gl_texture_store.cpp)
target_include_directories(shadestep_headless_ui_code PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/../gl_texture)
target_link_libraries(shadestep_headless_ui_code PUBLIC shadestep_ui shadestep_gl_code PRIVATE shadestep_warnings)
foreach(backend IN LISTS SHADESTEP_GL_BUILT)
  add_library(shadestep_headless_ui_${backend} STATIC)
  target_link_libraries(shadestep_headless_ui_${backend} PUBLIC shadestep_headless_ui_code shadestep_gl_${backend})
endforeach()
add_library(shadestep_headless_ui INTERFACE)
target_link_libraries(shadestep_headless_ui INTERFACE shadestep_headless_ui_${SHADESTEP_GL_DEFAULT})
