// The fuzz targets' entry points, shared by the libFuzzer executables (clang, -fsanitize=fuzzer)
// and by the regression runner (the normal compiler, in ctest): both feed an input to the very
// same function, so a crash the fuzzer found is replayed exactly by the normal test suite.
//
// Each entry point runs the reader on the bytes and, when the input is accepted, checks what it
// produced (mesh indices in range, sizes within the limits) and pushes it through the rasterizer
// on a small viewport, so malformed-but-accepted input reaches render.cpp too. A broken invariant
// aborts with a message on stderr (the fuzzer reports it as a crash; the runner fails).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace shadestep::fuzz {

int scene_one(const std::uint8_t* data, std::size_t size);   // parse_scene (JSON)
int obj_one(const std::uint8_t* data, std::size_t size);     // parse_obj (Wavefront OBJ)
int lesson_one(const std::uint8_t* data, std::size_t size);  // parse_lesson (only with SHADESTEP_FUZZ_LESSON)
int state_one(const std::uint8_t* data, std::size_t size);   // the window's state file: parse_json_object, ui::state_from_json
int settings_one(const std::uint8_t* data, std::size_t size);  // the remembered settings: ui::settings_from_json

// The entry point of a target by name ("scene", "obj", "lesson", "state", "settings"); nullptr for an unknown name.
using Entry = int (*)(const std::uint8_t*, std::size_t);
Entry entry(std::string_view target);

}  // namespace shadestep::fuzz
