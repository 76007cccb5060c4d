// Scene files (JSON). Every key is documented in the README with its OpenGL default; unknown
// keys, wrong types, NaN/Inf and out-of-range values are errors naming the JSON pointer.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/limits.hpp"
#include "shadestep/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace shadestep {

// Scene files (and in-memory scene text) larger than this are refused before parsing.
// (The default of Limits::max_scene_file_bytes.)
inline constexpr std::uintmax_t kMaxSceneFileBytes = 64u * 1024u * 1024u;  // 64 MiB
static_assert(Limits{}.max_scene_file_bytes == kMaxSceneFileBytes);

// Read and validate a scene file; an OBJ mesh path resolves relative to the file's folder and
// may not leave it (no absolute paths, no "..").
// `limits` (see limits.hpp): the scene's and its OBJ's file sizes, polygons and positions per
// mesh (generated meshes included: a Gaussian's 2 size^2 triangles are checked before it is made).
Result<Scene> load_scene(const std::filesystem::path& path, const Limits& limits = {});
// The same from text already in memory; `file` names it in messages, `base_dir` resolves OBJ paths.
Result<Scene> parse_scene(const std::string& text, const std::string& file, const std::filesystem::path& base_dir,
                          const Limits& limits = {});
// The same checks as parse_scene, with the same messages, without making the generated meshes
// (a Gaussian, a sphere: their parameters and sizes are checked, and making them cannot fail
// otherwise). An OBJ file is still read, since its content is what is checked. For a UI that
// must refuse a bad document at once but build the 400x400 Gaussian (320,000 triangles) elsewhere.
Result<bool> check_scene(const std::string& text, const std::string& file, const std::filesystem::path& base_dir,
                         const Limits& limits = {});

}  // namespace shadestep
