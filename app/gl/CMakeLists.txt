# shadestep_gl: the OpenGL reference renderer (the GL half of the oracle), on one of two headless
# backends behind gl::HeadlessContext:
#   osmesa  libOSMesa (libosmesa6-dev; Mesa <= 25.0 only: Mesa 25.1 removed OSMesa)
#   egl     EGL's surfaceless platform + GLVND's libOpenGL (libegl-dev, libopengl-dev), into a pbuffer
# Both are built when both are found (SHADESTEP_GL_BACKENDS limits the list, e.g. "egl" to
# build as if OSMesa were gone). libOSMesa and GLVND's libOpenGL both export the gl* entry points,
# so ONE EXECUTABLE LINKS ONE BACKEND: the GL code (gl_render, GLU's matrices, the shaders) is
# compiled once into the object library shadestep_gl_code, which links no GL library, and
# archived twice, as shadestep_gl_osmesa and shadestep_gl_egl, each with its context file and
# its libraries. (The other clean design, loading a backend with dlopen, would need every gl*
# call through a function pointer and ImGui's context shared across the module boundary.)
# `shadestep_gl` is the default backend's library (OSMesa where built, else EGL).
set(SHADESTEP_GL_BACKENDS "osmesa;egl" CACHE STRING
    "Headless OpenGL backends to build when found, in order of preference: osmesa, egl")
set(built "")
foreach(backend IN LISTS SHADESTEP_GL_BACKENDS)
  if(backend STREQUAL "osmesa")
    pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)  # libosmesa6-dev (Mesa 22.3.6)
    if(OSMESA_FOUND)
      list(APPEND built osmesa)
    endif()
  elseif(backend STREQUAL "egl")
    pkg_check_modules(GLEGL QUIET IMPORTED_TARGET egl opengl)  # libegl-dev, libopengl-dev (GLVND)
    if(GLEGL_FOUND)
      list(APPEND built egl)
    endif()
  else()
    message(FATAL_ERROR "SHADESTEP_GL_BACKENDS: unknown backend '${backend}' (osmesa | egl)")
  endif()
endforeach()
if(NOT built)
  message(FATAL_ERROR "shadestep: no headless OpenGL backend (asked for: ${SHADESTEP_GL_BACKENDS}); install "
                      "libosmesa6-dev, or libegl-dev and libopengl-dev")
endif()
list(GET built 0 default_backend)
# For the rest of the project: the backends built, the default, and the CLI's name per backend.
set(SHADESTEP_GL_BUILT "${built}" CACHE INTERNAL "headless OpenGL backends built")
set(SHADESTEP_GL_DEFAULT "${default_backend}" CACHE INTERNAL "the default headless OpenGL backend")
message(STATUS "shadestep: headless OpenGL backends: ${built} (default ${default_backend})")

# The deck's shaders, kept as the text files the deck's readShader() loads, embedded at build
# time so the binary does not read the source tree at run time.
set(SHADESTEP_GL_SHADER_FILES
  phong_vertex_shader.txt
  phong_vertex_shader_modelview.txt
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

add_library(shadestep_gl_code OBJECT
  src/glu_compat.cpp
  src/gl_render.cpp
  "${shader_header}")
target_include_directories(shadestep_gl_code
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(shadestep_gl_code PUBLIC shadestep_core PRIVATE shadestep_warnings)

set(context_osmesa src/osmesa_context.cpp)
set(libs_osmesa PkgConfig::OSMESA)
set(context_egl src/egl_context.cpp)
set(libs_egl PkgConfig::GLEGL)
foreach(backend IN LISTS built)
  add_library(shadestep_gl_${backend} STATIC ${context_${backend}})
  target_link_libraries(shadestep_gl_${backend} PUBLIC shadestep_gl_code ${libs_${backend}} PRIVATE shadestep_warnings)
endforeach()
add_library(shadestep_gl INTERFACE)
target_link_libraries(shadestep_gl INTERFACE shadestep_gl_${default_backend})
