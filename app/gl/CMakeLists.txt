# shadestep_gl: the OpenGL reference renderer (the GL half of the oracle). Links libOSMesa only:
# never GLVND's libGL (both export gl* symbols) and so never find_package(OpenGL) or libGLU.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # libosmesa6-dev (Mesa 22.3.6)

# The deck's shaders, kept as the text files the deck's readShader() loads, embedded at build
# time so the binary does not read the source tree at run time.
set(SHADESTEP_GL_SHADER_FILES
  phong_vertex_shader.txt
  phong_fragment_shader.txt
  phong_fragment_shader_clamped.txt
  vertex_color_vertex_shader.txt
  vertex_color_fragment_shader.txt)
set(shader_args "")
set(shader_paths "")
foreach(file IN LISTS SHADESTEP_GL_SHADER_FILES)
  string(REGEX REPLACE "\\.txt$" "" name "${file}")
  list(APPEND shader_args "${name}=${CMAKE_CURRENT_SOURCE_DIR}/shaders/${file}")
  list(APPEND shader_paths "${CMAKE_CURRENT_SOURCE_DIR}/shaders/${file}")
endforeach()
set(shader_header "${CMAKE_CURRENT_BINARY_DIR}/generated/shadestep_gl_shaders.hpp")
string(REPLACE ";" "|" shader_args_escaped "${shader_args}")  # "|": a list survives the command line
add_custom_command(
  OUTPUT "${shader_header}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${shader_header}" "-DSHADERS=${shader_args_escaped}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  DEPENDS ${shader_paths} "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  COMMENT "Embedding the deck's GLSL shaders"
  VERBATIM)

add_library(shadestep_gl STATIC
  src/osmesa_context.cpp
  src/glu_compat.cpp
  src/gl_render.cpp
  "${shader_header}")
target_include_directories(shadestep_gl
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(shadestep_gl PUBLIC shadestep_core PkgConfig::OSMESA PRIVATE shadestep_warnings)
