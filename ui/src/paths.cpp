#include "shadestep/ui/paths.hpp"

namespace shadestep::ui {

std::vector<std::filesystem::path> lesson_dirs(const std::filesystem::path& exe_dir) {
    return {exe_dir / ".." / ".." / "lessons", exe_dir / ".." / "lessons", exe_dir / ".." / "share" / "shadestep" / "lessons"};
}

std::optional<std::filesystem::path> find_lesson_scene(const std::filesystem::path& exe_dir, const std::filesystem::path& name) {
    for (const std::filesystem::path& dir : lesson_dirs(exe_dir)) {
        std::error_code ec;
        const std::filesystem::path p = dir / "scenes" / name;
        if (std::filesystem::is_regular_file(p, ec)) return std::filesystem::weakly_canonical(p, ec);
    }
    return std::nullopt;
}

std::filesystem::path executable_dir() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    return exe.parent_path();
}

}  // namespace shadestep::ui
