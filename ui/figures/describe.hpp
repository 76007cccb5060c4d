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
    std::vector<std::string> numbers;  // its key numbers: "p = (8, 4)", "x4 = 5,267", "w4 = 0,420", ...

    // "p = (8, 4); x4 = 5,267; ..." ("" without numbers).
    std::string numbers_text() const;
    // The summary followed by the numbers: the alt text.
    std::string text() const;
};

// The description of `kind` drawn from `input` (the figure draw_figure draws from it).
FigureDescription describe_figure(FigureKind kind, const FigureInput& input);

}  // namespace shadestep::fig
