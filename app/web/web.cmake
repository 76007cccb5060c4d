# The browser build: configured with emscripten's CMake wrapper,
#   emcmake cmake -S . -B build-web -DSHADESTEP_WEB=ON -DSHADESTEP_IMGUI_SRC=DIR [-DSHADESTEP_NATIVE_HASHES=EXE]
# (scripts/run web-build does it). Included from the top CMakeLists instead of the native
# targets. Builds:
#   shadestep_core, shadestep_io         the same sources as natively
#   shadestep_web_hashes (.js, node)     tests/web/hashes.cpp; ctest WebCore.SameBitsAsNative
#                                        compares its output with the native build's
#   shadestep_web_core_tests (.js, node) the core's portable GoogleTest tests
#   shadestep_web (site/app.js + .wasm + .data, site/index.html)   the page: app/web/
# Third-party headers come from the Debian -dev packages through a folder of links to the
# individual headers (-I/usr/include would pull in glibc's host headers); their implementations
# (tinyobjloader, stb_image) are compiled here, as Debian's .so files are host code.
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "SHADESTEP_WEB needs emscripten: emcmake cmake ... -DSHADESTEP_WEB=ON")
endif()

# --- Exceptions: thrown errors must be catchable by type (-fwasm-exceptions at compile and link)
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions -sALLOW_MEMORY_GROWTH=1)

# --- Header-only dependencies from the Debian -dev packages --------------------------------------
set(SHADESTEP_WEB_INCLUDE ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${SHADESTEP_WEB_INCLUDE})
foreach(link IN ITEMS glm nlohmann tiny_obj_loader.h stb/stb_image.h stb/stb_image_write.h)
  get_filename_component(name ${link} NAME)
  if(NOT EXISTS /usr/include/${link})
    message(FATAL_ERROR "/usr/include/${link} is missing (libglm-dev, nlohmann-json3-dev, libtinyobjloader-dev, libstb-dev)")
  endif()
  file(CREATE_LINK /usr/include/${link} ${SHADESTEP_WEB_INCLUDE}/${name} SYMBOLIC)
endforeach()
foreach(target IN ITEMS glm::glm nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader PkgConfig::STB)
  add_library(${target} INTERFACE IMPORTED)  # imported: its includes are -isystem
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${SHADESTEP_WEB_INCLUDE})
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/web-impl/third_party.cpp.in
  "// Implementations of the header-only libraries (Debian's .so files are host code).\n"
  "#define TINYOBJLOADER_IMPLEMENTATION\n#include <tiny_obj_loader.h>\n"
  "#define STB_IMAGE_IMPLEMENTATION\n#include <stb_image.h>\n"
  "#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb_image_write.h>\n")
configure_file(${CMAKE_BINARY_DIR}/web-impl/third_party.cpp.in ${CMAKE_BINARY_DIR}/web-impl/third_party.cpp COPYONLY)  # touched only when it changes
add_library(shadestep_third_party STATIC ${CMAKE_BINARY_DIR}/web-impl/third_party.cpp)
target_link_libraries(shadestep_third_party PRIVATE glm::glm)  # the links folder; no warning flags (their code)
set_property(TARGET tinyobjloader::tinyobjloader PROPERTY INTERFACE_LINK_LIBRARIES shadestep_third_party)
set_property(TARGET PkgConfig::STB PROPERTY INTERFACE_LINK_LIBRARIES shadestep_third_party)

enable_testing()
add_subdirectory(core)
add_library(shadestep_io STATIC app/io/png.cpp app/io/trace_format.cpp)  # the atomic writes are the core's (core/src/atomic_file.cpp)
target_include_directories(shadestep_io PUBLIC ${PROJECT_SOURCE_DIR}/app/io)
target_link_libraries(shadestep_io PUBLIC shadestep_core PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json shadestep_warnings)

add_subdirectory(tests/web ${CMAKE_BINARY_DIR}/tests-web)
if(SHADESTEP_IMGUI_SRC)
  add_subdirectory(app/web ${CMAKE_BINARY_DIR}/app-web)
else()
  message(STATUS "SHADESTEP_IMGUI_SRC not set: the page is not built (bash app/web/fetch_imgui.sh DIR fetches the sources)")
endif()

# The page's pointer (app/web/touch.js, loaded by index.html before app.js) beside the page,
# with its gzip copy as the other files have.
if(SHADESTEP_IMGUI_SRC)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/site/touch.js
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/app/web/touch.js ${CMAKE_BINARY_DIR}/site/touch.js
    COMMAND gzip -9 -n -k -f ${CMAKE_BINARY_DIR}/site/touch.js
    DEPENDS ${PROJECT_SOURCE_DIR}/app/web/touch.js)
  add_custom_target(shadestep_web_touch ALL DEPENDS ${CMAKE_BINARY_DIR}/site/touch.js)
  add_dependencies(shadestep_web shadestep_web_touch)
endif()
