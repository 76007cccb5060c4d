# shadestep_headless_ui: the same ImGui panels rendered off-screen through OSMesa (shadestep_gl's
# headless context) and ImGui's OpenGL 2 backend into a Framebuffer. Used by tests and figure
# export. Links libOSMesa through shadestep_gl and never GLVND's libGL (both export gl*).
add_library(shadestep_headless_ui STATIC src/headless_ui.cpp src/gl_reference.cpp ../gl_texture/gl_texture_store.cpp)
target_include_directories(shadestep_headless_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/../gl_texture)
target_link_libraries(shadestep_headless_ui PUBLIC shadestep_ui shadestep_gl PRIVATE shadestep_warnings)
