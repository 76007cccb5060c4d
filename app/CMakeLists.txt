# File output shared by the executables: PNG encoding (stb_image_write) and trace JSON/CSV. (The
# atomic writes are the core's, core/include/shadestep/atomic_file.hpp, so that ui/ can use them
# without reaching up into app/.)
add_library(shadestep_io STATIC io/png.cpp io/trace_format.cpp)
target_include_directories(shadestep_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(shadestep_io PUBLIC shadestep_core PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json shadestep_warnings)

# Figures as files: Cairo (libcairo2-dev) for PDF and PNG, an SVG writer with real text.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(shadestep_figure_file STATIC figure/figure_file.cpp)
target_include_directories(shadestep_figure_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/figure)
target_link_libraries(shadestep_figure_file PUBLIC shadestep_figures shadestep_io PRIVATE PkgConfig::CAIRO shadestep_warnings)

add_subdirectory(gl)
add_subdirectory(headless_ui)

# The command-line tool. It links a headless GL backend (through shadestep_headless_ui_<backend>),
# so the window app is a separate executable (shadestep-view) that links the system's libGL.
# Its sources are compiled once (shadestep_cli_code, no GL library) and linked once per backend
# built (app/gl/CMakeLists.txt says why one executable holds one backend): `shadestep` on the
# default backend and `shadestep-<backend>` on the other; SHADESTEP_GL picks one at run time
# (cli/gl_backend_select.hpp).
set(SHADESTEP_CLI_SOURCES cli/main.cpp cli/export.cpp cli/gl_backend_select.cpp
  cli/exercise_cmd.cpp cli/exercise_figure.cpp cli/exercise_words.cpp cli/handout.cpp cli/handout_pdf.cpp
  cli/markup.cpp cli/moodle.cpp cli/beamer.cpp cli/export_manifest.cpp)
list(APPEND SHADESTEP_CLI_SOURCES cli/map_figure_cmd.cpp)  # shadestep figure --kind map
add_library(shadestep_cli_code OBJECT ${SHADESTEP_CLI_SOURCES})
target_link_libraries(shadestep_cli_code PUBLIC shadestep_core shadestep_io shadestep_figure_file shadestep_headless_ui_code CLI11::CLI11 PRIVATE PkgConfig::CAIRO shadestep_warnings)
string(REPLACE ";" "," built_csv "${SHADESTEP_GL_BUILT}")
target_compile_definitions(shadestep_cli_code PRIVATE
  SHADESTEP_GL_BUILT="${built_csv}" SHADESTEP_GL_DEFAULT="${SHADESTEP_GL_DEFAULT}")
set(cli_targets "")
foreach(backend IN LISTS SHADESTEP_GL_BUILT)
  if(backend STREQUAL SHADESTEP_GL_DEFAULT)
    set(cli shadestep)
  else()
    set(cli shadestep-${backend})
  endif()
  add_executable(${cli})
  target_link_libraries(${cli} PRIVATE shadestep_cli_code shadestep_headless_ui_${backend} shadestep_warnings)
  list(APPEND cli_targets ${cli})
endforeach()
set(SHADESTEP_CLI_TARGETS "${cli_targets}" CACHE INTERNAL "the CLI executables, one per GL backend")
if(TARGET shadestep-egl)
  add_dependencies(shadestep shadestep-egl)  # `SHADESTEP_GL=egl shadestep ...` execs it
endif()
add_subdirectory(view)

include(GNUInstallDirs)
install(TARGETS ${SHADESTEP_CLI_TARGETS} shadestep-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
