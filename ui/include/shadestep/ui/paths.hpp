// Where the window app finds its files, spelled out so it can be tested: the lessons folder and
// the CLI next to the executable, in the build tree and in an installed tree.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace shadestep::ui {

// The folders searched for lessons, in order, for an executable in `exe_dir`:
//   exe_dir/../../lessons            build tree: build/app/shadestep-view -> <repo>/lessons
//   exe_dir/../lessons               build tree one level up (build/shadestep-view)
//   exe_dir/../share/shadestep/lessons   installed: <prefix>/bin -> <prefix>/share/shadestep/lessons
std::vector<std::filesystem::path> lesson_dirs(const std::filesystem::path& exe_dir);
// The first existing lessons/scenes/<name> among lesson_dirs(exe_dir).
std::optional<std::filesystem::path> find_lesson_scene(const std::filesystem::path& exe_dir,
                                                       const std::filesystem::path& name = "deck-triangle.json");
// The folder of the running executable (/proc/self/exe), or "" if unknown.
std::filesystem::path executable_dir();

}  // namespace shadestep::ui
