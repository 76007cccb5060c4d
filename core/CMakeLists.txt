# shadestep_core: the deck's maths as data. Pure C++: GLM and the standard library, plus
# nlohmann-json and tinyobjloader for reading files. No GL, GLFW or ImGui header may appear here.
file(GLOB SHADESTEP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(shadestep_core STATIC ${SHADESTEP_CORE_SOURCES})
target_include_directories(shadestep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shadestep_core
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader shadestep_warnings)
