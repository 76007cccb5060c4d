# The page (web build only; app/web/web.cmake adds this folder): Dear ImGui 1.86 from Debian's
# source package (SHADESTEP_IMGUI_SRC, fetched by app/web/fetch_imgui.sh), the same shadestep_ui
# as the window app, and main.cpp. Output: site/ with index.html, app.js, app.wasm, app.data
# and their .gz copies.
set(imgui ${SHADESTEP_IMGUI_SRC})
add_library(shadestep_web_imgui STATIC
  ${imgui}/imgui.cpp ${imgui}/imgui_draw.cpp ${imgui}/imgui_tables.cpp ${imgui}/imgui_widgets.cpp
  ${imgui}/backends/imgui_impl_glfw.cpp ${imgui}/backends/imgui_impl_opengl3.cpp)
target_include_directories(shadestep_web_imgui SYSTEM PUBLIC ${imgui})
target_compile_definitions(shadestep_web_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3)
target_compile_options(shadestep_web_imgui PRIVATE -sUSE_GLFW=3)
add_library(PkgConfig::IMGUI ALIAS shadestep_web_imgui)  # the name ui/CMakeLists.txt links

add_subdirectory(${PROJECT_SOURCE_DIR}/ui ${CMAKE_BINARY_DIR}/ui)

set(site ${CMAKE_BINARY_DIR}/site)
add_executable(shadestep_web main.cpp webgl_reference.cpp ${PROJECT_SOURCE_DIR}/app/common/workspace_frame.cpp
  ${PROJECT_SOURCE_DIR}/app/gl_texture/gl_texture_store.cpp)
target_include_directories(shadestep_web PRIVATE ${PROJECT_SOURCE_DIR}/app/gl_texture ${PROJECT_SOURCE_DIR}/app/common)
target_link_libraries(shadestep_web PRIVATE shadestep_ui shadestep_io shadestep_web_imgui shadestep_warnings)
set(dejavu /usr/share/fonts/truetype/dejavu)
target_link_options(shadestep_web PRIVATE
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sENVIRONMENT=web
  -sINITIAL_MEMORY=64MB -sTOTAL_STACK=1MB
  -sEXPORTED_FUNCTIONS=_main,_malloc,_free,_shadestep_open_file,_shadestep_request_screenshot,_shadestep_test_state,_shadestep_core_rgba,_shadestep_reference_stats,_shadestep_time_render,_shadestep_wake,_shadestep_resume,_shadestep_link_copied,_shadestep_save_state
  "-sEXPORTED_RUNTIME_METHODS=FS,ccall,cwrap,UTF8ToString"
  # SHELL: keeps each --preload-file (CMake removes repeated options otherwise)
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/lessons@/lessons"
  "SHELL:--preload-file ${dejavu}/DejaVuSans.ttf@${dejavu}/DejaVuSans.ttf"
  "SHELL:--preload-file ${dejavu}/DejaVuSansMono.ttf@${dejavu}/DejaVuSansMono.ttf")
set_target_properties(shadestep_web PROPERTIES OUTPUT_NAME app SUFFIX .js RUNTIME_OUTPUT_DIRECTORY ${site})
set_property(TARGET shadestep_web APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/lessons)
# Beside each file its gzip -9 copy (index.html.gz, app.wasm.gz...), for a server that sends a
# precompressed file as it is (scripts/run web's server, nginx's gzip_static, Caddy's precompressed).
add_custom_command(TARGET shadestep_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${site}/index.html
  COMMAND gzip -9 -n -k -f ${site}/index.html ${site}/app.js ${site}/app.wasm ${site}/app.data)
