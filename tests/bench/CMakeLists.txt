# Benchmarks and the bit-exactness snapshot. Built with the project, never run by ctest (no
# add_test here): timings depend on the machine and its load. See the README's "Speed" section.

# shadestep_snapshot DIR: writes every framebuffer of a fixed scene set, to compare bit for bit
# before and after a change to the rasterizer (the 200 seeded oracle scenes are included).
add_executable(shadestep_snapshot snapshot.cpp ${PROJECT_SOURCE_DIR}/tests/oracle/random_scene.cpp)
target_include_directories(shadestep_snapshot PRIVATE ${PROJECT_SOURCE_DIR}/tests/oracle)
target_link_libraries(shadestep_snapshot PRIVATE shadestep_core shadestep_warnings)
# Also check that 2, 3 and 7 threads give the 1-thread image (RenderOptions::threads).
target_compile_definitions(shadestep_snapshot PRIVATE SHADESTEP_SNAPSHOT_THREADS=1)

find_package(benchmark QUIET)  # libbenchmark-dev
if(NOT benchmark_FOUND)
  message(STATUS "shadestep: Google Benchmark (libbenchmark-dev) not found, shadestep_bench not built")
  return()
endif()
find_package(Threads REQUIRED)

add_executable(shadestep_bench bench.cpp)
target_link_libraries(shadestep_bench PRIVATE shadestep_core shadestep_gl benchmark::benchmark Threads::Threads shadestep_warnings)
if(TARGET shadestep_headless_ui)
  # The visualizer's frame, headless (stage + compare + profile panels).
  target_link_libraries(shadestep_bench PRIVATE shadestep_headless_ui)
  target_compile_definitions(shadestep_bench PRIVATE SHADESTEP_BENCH_UI=1 SHADESTEP_BENCH_LESSONS="${PROJECT_SOURCE_DIR}/lessons")
endif()
