// `shadestep export`: lesson figures for slides and handouts, headless (OSMesa), plus the deck's
// own figures reproduced with real OpenGL, and an index.html that shows them with their captions.
#pragma once

#include "figure_file.hpp"
#include "figures/figures.hpp"

#include "shadestep/lesson.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::cli {

// The CLI's one way to report bad input: one line "shadestep: MESSAGE" on stderr; returns the
// exit code for bad input (2). Everything below it reports through Result<T> (shadestep/error.hpp).
inline constexpr int kExitBadInput = 2;
int fail(const std::string& message);
int fail(const InputError& error);

struct ExportOptions {
    std::vector<std::filesystem::path> lessons;  // lesson files; empty: every lesson in lessons_dir
    std::filesystem::path lessons_dir;           // the lesson folder (default set, and lessons/scenes for the deck's figures)
    std::filesystem::path out;                   // the output folder (created if missing)
    fig::FigureSize size;                        // figure size (default 16:9, 1920 x 1080, a slide)
    std::vector<figure::Format> formats{figure::Format::svg, figure::Format::pdf, figure::Format::png};
    Language lang = Language::pt;                // captions and narrative
    bool deck_figures = true;                    // also write deck/ (the slides' own figures)
    std::uint64_t seed = 0;                      // the handouts' and answer keys' seed (handout.hpp)
    bool moodle = false;                         // write only the Moodle banks, DIR/<lesson>/moodle-pt.xml and -en.xml (moodle.hpp)
    std::size_t variants = 10;                   // --moodle: questions per exercise, seeds 0..variants-1
    bool beamer = false;                         // also write the Beamer deck DIR/slides-LL.tex (beamer.hpp)
    bool frames_only = false;                    // --frames: DIR/frames-LL.tex, only the frames, to \input
    bool title = true;                           // the figures' own title line (--no-title: none)
    bool caption = true;                         // the figures' caption box (--no-caption: none)
    std::size_t step = 0;                        // --step N: only step N (1..) of each lesson; 0: every step
    std::optional<FigureKind> kind;              // --kind K: only the figures of kind K
};

// Everything is validated (every lesson loads, the folder is writable, every exercise can be made)
// before anything is rendered; then one progress line per lesson on stderr. Every file is written
// atomically, under its own name: nothing else in the folder is touched. Besides the figures, each
// lesson with exercises gets its handout and answer key in both languages (handout.hpp); with
// `moodle`, only the Moodle banks are written. index.html, figures.tex and the Beamer decks are
// made from the folder's manifest (export_manifest.hpp): an export adds its lessons and replaces
// only their own entries. With --step or --kind, neither the deck's figures nor the handouts.
// Returns the process exit code (0, or 2 with one line on stderr for bad input).
int run_export(const ExportOptions& options);

// `shadestep figure`: one figure of a lecturer's own scene.
struct FigureOptions {
    std::filesystem::path scene;
    FigureKind kind = FigureKind::stage;
    Focus focus;                       // none, pixel, scanline or polygon
    std::optional<Method> method;      // default: the scene's
    Language lang = Language::pt;
    fig::FigureSize size;
    std::filesystem::path out;         // .svg, .pdf or .png
    std::string title;                 // "" : none
    std::vector<Method> methods;       // --methods (compare: the tiles; profile: the curves); empty: the figure's default
    bool opengl = true;                // compare: OpenGL's tile and the difference map (--methods without "opengl": none)
    std::optional<bool> perceived;     // profile: --perceived (default: on Mach-band steps)
    std::vector<std::string> vertices; // --vertex K=X,Y, each as typed (vertex_option.hpp)
};
int run_figure(const FigureOptions& options);

// The default lesson set: lessons_dir/*.json in name order (the teaching order).
std::vector<std::filesystem::path> default_lessons(const std::filesystem::path& lessons_dir);

}  // namespace shadestep::cli
