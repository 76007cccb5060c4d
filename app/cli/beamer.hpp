// `shadestep export --beamer`: the lesson steps as Beamer frames, one per step (its title the
// frame's title, its figure sized to the frame, a short caption saying what the figure shows), as
// a whole deck that compiles with pdflatex as written, or (--frames) only the frames, to \input
// into a lecturer's own deck. Every text from a lesson reaches LaTeX through latex_escape.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/lesson.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::cli {

// LaTeX's specials # $ % & _ { } ~ ^ \ as text (\#, \textasciitilde{}, \textbackslash{}, ...),
// line breaks as spaces: the result is text in any LaTeX context, and "\input" stays words.
std::string latex_escape(std::string_view text);

struct BeamerFrame {
    std::string lesson;       // the lesson's file stem ("06-gouraud-scanline")
    std::string lesson_title; // in the deck's language
    std::string title;        // the step's title: the frame's title
    std::string figure;       // the figure's file relative to the export folder (a PDF or PNG)
    std::string caption;      // what the figure shows (and its key numbers when short)
    std::string description;  // the figure's whole description (its alt text): a comment in the frame
};

// The frames, in order; a new lesson opens a \section. The figure's height is
// \shadestepfigureheight (defined here unless the lecturer's deck defines it first), its width at
// most \linewidth, keepaspectratio: it never overflows the frame.
// The figures are found from any folder: `folder` (absolute) is added to graphicx's search path.
std::string beamer_frames(const std::vector<BeamerFrame>& frames, Language lang, const std::filesystem::path& folder);
// The LaTeX line that adds `folder` (absolute) to \graphicspath without replacing the document's own.
std::string add_graphicspath(const std::filesystem::path& folder);
// A whole deck (16:9, T1 fonts, babel-free: the words are the lessons'), with \graphicspath set
// to `folder` (absolute) and to the current folder, so it compiles from any folder.
std::string beamer_deck(const std::vector<BeamerFrame>& frames, Language lang, const std::filesystem::path& folder);
// Why `folder` cannot be a \graphicspath (a character LaTeX would read as a command), or "".
std::string graphicspath_problem(const std::filesystem::path& folder);
// The files' names: "slides-pt.tex", "frames-en.tex".
std::string beamer_file_name(Language lang, bool frames_only);

}  // namespace shadestep::cli
