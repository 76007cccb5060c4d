# File output shared by the executables: PNG encoding (stb_image_write) and atomic writes.
add_library(shadestep_io STATIC io/atomic_file.cpp io/png.cpp io/trace_format.cpp)
target_include_directories(shadestep_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(shadestep_io PUBLIC shadestep_core PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json shadestep_warnings)

# The command-line tool. It links libOSMesa (through shadestep_gl) for headless OpenGL, so the
# window app is a separate executable (shadestep-view) that links the system's libGL instead.
add_executable(shadestep cli/main.cpp cli/export.cpp)
target_link_libraries(shadestep PRIVATE shadestep_core shadestep_io shadestep_gl shadestep_headless_ui CLI11::CLI11 shadestep_warnings)
add_subdirectory(gl)
add_subdirectory(view)
add_subdirectory(headless_ui)
