// What a figure shows, in words, for readers who cannot see it: the SVG's <title> and <desc>, the
// PDF's title and subject, the alt text of its HTML and Moodle images, the comment and caption of
// its Beamer frame. Made from the same recording and placeholders as the figure, in its language
// (decimal comma in pt), and under the same Concealment: an exercise's figure says "?" where the
// figure does, never the answer.
#pragma once

#include "figures/figures.hpp"

#include <string>
#include <vector>

namespace shadestep::fig {

struct FigureDescription {
    std::string title;                 // "Gouraud: pixel p = (8, 4) na scanline y = 4"
    std::string summary;               // what the figure shows, one sentence
    std::vector<std::string> numbers;  // its numbers: "p = (8, 4)", "x4 = 5,267", "w4 = 0,420", ...
    std::vector<std::string> key;      // the few of them a caption names: p, x4, x5, w4, Ip (Gouraud at p)

    // "p = (8, 4); x4 = 5,267; ..." ("" without numbers).
    std::string numbers_text() const;
    // "p = (8, 4); x4 = 5,267; x5 = 10,842; w4 = 0,420; Ip = (0,794; 0,517; 0,279)" ("" without).
    std::string key_text() const;
    // The summary followed by the numbers: the alt text.
    std::string text() const;
};

// The description of `kind` drawn from `input` (the figure draw_figure draws from it).
FigureDescription describe_figure(FigureKind kind, const FigureInput& input);

}  // namespace shadestep::fig
