// `shadestep export`: lesson figures for slides and handouts, headless (OSMesa), plus the deck's
// own figures reproduced with real OpenGL, and an index.html that shows them with their captions.
#pragma once

#include "shadestep/lesson.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shadestep::cli {

struct ExportOptions {
    std::vector<std::filesystem::path> lessons;  // lesson files; empty: every lesson in lessons_dir
    std::filesystem::path lessons_dir;           // the lesson folder (default set, and lessons/scenes for the deck's figures)
    std::filesystem::path out;                   // the output folder (created if missing)
    int width = 1920, height = 1080;             // figure size (slides)
    float scale = 1.0f;                          // text scale of the figures' UI (1 to 3)
    Language lang = Language::pt;                // captions and narrative
    bool deck_figures = true;                    // also write deck/ (the slides' own figures)
};

// Everything is validated (every lesson loads, the folder is writable) before anything is
// rendered; then one progress line per lesson on stderr. Every file is written atomically.
// Returns the process exit code (0, or 2 with one line on stderr for bad input).
int run_export(const ExportOptions& options);

// The default lesson set: lessons_dir/*.json in name order (the teaching order).
std::vector<std::filesystem::path> default_lessons(const std::filesystem::path& lessons_dir);

}  // namespace shadestep::cli
