cmake_minimum_required(VERSION 3.25)
project(shadestep VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SHADESTEP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHADESTEP_WERROR "Treat warnings as errors" OFF)

# One interface target carries the warning policy; every project target links it.
add_library(shadestep_warnings INTERFACE)
target_compile_options(shadestep_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # The core's numbers must not depend on whether the compiler fuses a*b+c:
  # OpenGL's results are compared bit for bit, and traced/untraced paths must agree.
  -ffp-contract=off
  $<$<BOOL:${SHADESTEP_WERROR}>:-Werror>)

# The browser build (emscripten) has its own targets: app/web/web.cmake.
option(SHADESTEP_WEB "Build the WebAssembly site and its node tests (configure with emcmake)" OFF)
if(SHADESTEP_WEB)
  include(app/web/web.cmake)
  return()
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)                 # libglm-dev
find_package(nlohmann_json 3.10 REQUIRED)  # nlohmann-json3-dev
find_package(tinyobjloader REQUIRED)       # libtinyobjloader-dev
find_package(CLI11 REQUIRED)               # libcli11-dev
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # libstb-dev

enable_testing()
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(packaging)  # install rules and CPack (.deb)
if(SHADESTEP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
