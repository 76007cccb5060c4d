// Shared fixtures for the UI tests: the deck's scenes, traced.
#pragma once

#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace shadestep::ui::testing {

// Every file the fuzzers and the hardening tests feed the readers (the fuzz regressions and
// seeds, tests/data's good and bad inputs) and the lessons, sorted: what the window's and the
// page's open paths must answer with one line, never an abort.
inline std::vector<std::filesystem::path> input_corpus() {
    namespace fs = std::filesystem;
    const fs::path root = fs::path(SHADESTEP_LESSONS).parent_path();
    std::vector<fs::path> files;
    for (const fs::path& dir : {root / "tests/fuzz/regressions", root / "tests/fuzz/seeds", root / "tests/data", root / "lessons"}) {
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The shipped lessons (lessons/*.json), sorted.
inline std::vector<std::filesystem::path> lesson_files() {
    std::vector<std::filesystem::path> files;
    for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(std::filesystem::path(SHADESTEP_LESSONS)))
        if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

inline std::filesystem::path lesson(const std::string& name) { return std::filesystem::path(SHADESTEP_LESSONS) / "scenes" / name; }

inline Traced trace_scene(const Scene& scene) {
    Result<Traced> t = render_traced(scene);
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message());
    return std::move(t.value());
}

inline Scene load(const std::string& name) {
    Result<Scene> s = load_scene(lesson(name));
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message());
    return s.value();
}

inline bool contains(const std::string& haystack, const std::string& needle) { return haystack.find(needle) != std::string::npos; }

}  // namespace shadestep::ui::testing
