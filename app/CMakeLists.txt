# File output shared by the executables: PNG encoding (stb_image_write) and atomic writes.
add_library(shadestep_io STATIC io/atomic_file.cpp io/png.cpp io/trace_format.cpp)
target_include_directories(shadestep_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(shadestep_io PUBLIC shadestep_core PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json shadestep_warnings)

# Figures as files (issue 13): Cairo (libcairo2-dev) for PDF and PNG, an SVG writer with real text.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(shadestep_figure_file STATIC figure/figure_file.cpp)
target_include_directories(shadestep_figure_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/figure)
target_link_libraries(shadestep_figure_file PUBLIC shadestep_figures shadestep_io PRIVATE PkgConfig::CAIRO shadestep_warnings)

# The command-line tool. It links libOSMesa (through shadestep_gl) for headless OpenGL, so the
# window app is a separate executable (shadestep-view) that links the system's libGL instead.
add_executable(shadestep cli/main.cpp cli/export.cpp)
target_link_libraries(shadestep PRIVATE shadestep_core shadestep_io shadestep_gl shadestep_figure_file CLI11::CLI11 shadestep_warnings)
add_subdirectory(gl)
add_subdirectory(view)
add_subdirectory(headless_ui)
