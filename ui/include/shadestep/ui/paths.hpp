// Where the executables (the CLI and the window app) find the lessons, spelled out so it can be
// tested. Two places, never a guess relative to the current folder:
//   - an executable inside the build tree this was configured as (CMake's binary dir, wherever it
//     is: build/, ../build-elsewhere, /tmp/x) reads the lessons of the source tree it was
//     configured from (CMake's source dir), compiled in as SHADESTEP_SOURCE_LESSONS;
//   - any other executable is an installed one: <prefix>/bin/shadestep reads
//     <prefix>/share/shadestep/lessons (relocatable: the prefix is found from /proc/self/exe, so
//     a .deb unpacked anywhere with dpkg-deb -x works too), and never the source tree.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace shadestep::ui {

// The build this was configured as: its binary folder and its source tree's lessons folder.
struct ConfiguredTree {
    std::filesystem::path build_dir;       // CMake's PROJECT_BINARY_DIR
    std::filesystem::path source_lessons;  // CMake's PROJECT_SOURCE_DIR/lessons
};
ConfiguredTree configured_tree();

// The folders searched for lessons, in order, for an executable in `exe_dir`:
//   tree.source_lessons                  when exe_dir is inside tree.build_dir
//   exe_dir/../share/shadestep/lessons   always (installed: <prefix>/bin -> <prefix>/share/...)
std::vector<std::filesystem::path> lesson_dirs(const std::filesystem::path& exe_dir,
                                               const ConfiguredTree& tree = configured_tree());
// The first of lesson_dirs() that holds a scenes/ folder (canonical), if any.
std::optional<std::filesystem::path> find_lessons_dir(const std::filesystem::path& exe_dir,
                                                      const ConfiguredTree& tree = configured_tree());
// The first existing <dir>/scenes/<name> among lesson_dirs(exe_dir, tree).
std::optional<std::filesystem::path> find_lesson_scene(const std::filesystem::path& exe_dir,
                                                       const std::filesystem::path& name = "deck-triangle.json",
                                                       const ConfiguredTree& tree = configured_tree());
// The folder of the running executable (/proc/self/exe), or "" if unknown.
std::filesystem::path executable_dir();

}  // namespace shadestep::ui
