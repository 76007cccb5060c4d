# Fuzzing (see README.md in this folder).
#   - shadestep_fuzz_entry: the targets' entry points (fuzz_entry.cpp), shared by both below.
#   - shadestep_fuzz_replay: built with the normal compiler; ctest replays every regression input
#     (regressions/<target>/) and the seed corpus through it, so a fixed crash stays fixed.
#   - shadestep_fuzz_<target>: libFuzzer executables, only with -DSHADESTEP_FUZZ=ON and clang.
set(SHADESTEP_FUZZ_TARGETS scene obj state settings)
set(SHADESTEP_FUZZ_SEEDS_scene ${PROJECT_SOURCE_DIR}/lessons/scenes ${PROJECT_SOURCE_DIR}/tests/data/scenes)
set(SHADESTEP_FUZZ_SEEDS_obj ${PROJECT_SOURCE_DIR}/tests/data)
# The window's state file and remembered settings (shadestep_ui's readers, over the core's strict JSON).
set(SHADESTEP_FUZZ_SEEDS_state ${CMAKE_CURRENT_SOURCE_DIR}/seeds/state)
set(SHADESTEP_FUZZ_SEEDS_settings ${CMAKE_CURRENT_SOURCE_DIR}/seeds/settings)
# The lesson reader's target, once core/include/shadestep/lesson.hpp exists.
if(EXISTS ${PROJECT_SOURCE_DIR}/core/include/shadestep/lesson.hpp)
  list(APPEND SHADESTEP_FUZZ_TARGETS lesson)
  set(SHADESTEP_FUZZ_SEEDS_lesson ${PROJECT_SOURCE_DIR}/lessons ${PROJECT_SOURCE_DIR}/tests/data/bad_lessons)
endif()

add_library(shadestep_fuzz_entry STATIC fuzz_entry.cpp)
target_link_libraries(shadestep_fuzz_entry PUBLIC shadestep_core shadestep_ui PRIVATE shadestep_warnings)
target_compile_definitions(shadestep_fuzz_entry PRIVATE
  SHADESTEP_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/tests/data/scenes/good"
  SHADESTEP_FUZZ_LESSON_DIR="${PROJECT_SOURCE_DIR}/lessons"
  $<$<IN_LIST:lesson,${SHADESTEP_FUZZ_TARGETS}>:SHADESTEP_FUZZ_LESSON>)

add_executable(shadestep_fuzz_replay replay.cpp)
target_link_libraries(shadestep_fuzz_replay PRIVATE shadestep_fuzz_entry shadestep_warnings)
foreach(target IN LISTS SHADESTEP_FUZZ_TARGETS)
  add_test(NAME FuzzRegressions.${target}
           COMMAND shadestep_fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  add_test(NAME FuzzSeeds.${target} COMMAND shadestep_fuzz_replay ${target} ${SHADESTEP_FUZZ_SEEDS_${target}})
  set_tests_properties(FuzzRegressions.${target} FuzzSeeds.${target} PROPERTIES TIMEOUT 300)
endforeach()

option(SHADESTEP_FUZZ "Build the libFuzzer targets (needs clang; configure with CXX=clang++)" OFF)
if(SHADESTEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHADESTEP_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  foreach(target IN LISTS SHADESTEP_FUZZ_TARGETS)
    add_executable(shadestep_fuzz_${target} fuzz_target.cpp)
    target_compile_definitions(shadestep_fuzz_${target} PRIVATE SHADESTEP_FUZZ_TARGET="${target}")
    target_compile_options(shadestep_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(shadestep_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(shadestep_fuzz_${target} PRIVATE shadestep_fuzz_entry shadestep_warnings)
  endforeach()
  # The seed folders per target, for scripts/run's fuzz smoke (one "target dir..." line each).
  set(_seeds "")
  foreach(target IN LISTS SHADESTEP_FUZZ_TARGETS)
    string(REPLACE ";" " " _dirs "${SHADESTEP_FUZZ_SEEDS_${target}}")
    string(APPEND _seeds "${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target} ${_dirs}\n")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds.txt "${_seeds}")
endif()
