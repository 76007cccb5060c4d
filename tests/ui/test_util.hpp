// Shared fixtures for the UI tests: the deck's scenes, traced.
#pragma once

#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace shadestep::ui::testing {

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
