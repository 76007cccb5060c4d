#include "shadestep/ui/paths.hpp"

#ifndef SHADESTEP_BUILD_DIR
#error "ui/CMakeLists.txt defines SHADESTEP_BUILD_DIR and SHADESTEP_SOURCE_LESSONS for this file"
#endif

namespace shadestep::ui {
namespace fs = std::filesystem;

namespace {
// True when `path` is `dir` or below it (both made canonical first; symlinks resolved).
bool is_inside(const fs::path& path, const fs::path& dir) {
    if (dir.empty()) return false;
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(path, ec);
    const fs::path d = fs::weakly_canonical(dir, ec);
    if (ec || d.empty()) return false;
    const fs::path rel = p.lexically_relative(d);
    return !rel.empty() && *rel.begin() != "..";
}
}  // namespace

ConfiguredTree configured_tree() { return {SHADESTEP_BUILD_DIR, SHADESTEP_SOURCE_LESSONS}; }

std::vector<fs::path> lesson_dirs(const fs::path& exe_dir, const ConfiguredTree& tree) {
    std::vector<fs::path> dirs;
    if (is_inside(exe_dir, tree.build_dir)) dirs.push_back(tree.source_lessons);
    dirs.push_back(exe_dir / ".." / "share" / "shadestep" / "lessons");
    return dirs;
}

std::optional<fs::path> find_lessons_dir(const fs::path& exe_dir, const ConfiguredTree& tree) {
    for (const fs::path& dir : lesson_dirs(exe_dir, tree)) {
        std::error_code ec;
        if (fs::is_directory(dir / "scenes", ec)) return fs::weakly_canonical(dir, ec);
    }
    return std::nullopt;
}

std::optional<fs::path> find_lesson_scene(const fs::path& exe_dir, const fs::path& name, const ConfiguredTree& tree) {
    for (const fs::path& dir : lesson_dirs(exe_dir, tree)) {
        std::error_code ec;
        const fs::path p = dir / "scenes" / name;
        if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec);
    }
    return std::nullopt;
}

fs::path executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    return exe.parent_path();
}

}  // namespace shadestep::ui
