// The term map figure (`shadestep figure SCENE --kind map --quantity N.H^ns`): the core's map of
// one quantity at every covered pixel (shadestep/term_map.hpp) on its colour scale, with a
// labelled colour bar, the range, the count of covered pixels and what the values are. The colour
// bar and the words are shared with the window's Maps panel (ui/src/maps_panel.cpp), which draws
// them through the ImGui canvas.
#pragma once

#include "figures/canvas.hpp"
#include "figures/figures.hpp"

#include "shadestep/term_map.hpp"

#include <string>
#include <vector>

namespace shadestep::fig {

// The quantity as the figure and the panel name it: "(N.H)^ns", "diffuse Il·kd·(N.L), channel b",
// "Gouraud − Phong, colour written".
std::string map_label(const MapSpec& spec, Language lang);
// What the values are, one sentence (the model at every pixel, w4's meaning, the clamp's, the
// difference's colours).
std::string map_note(const MapSpec& spec, Language lang);
// The decimals the scale's numbers need (its span, at least 2), and a value printed with them.
int map_decimals(const MapScale& scale);
std::string map_number(double v, const MapScale& scale, Language lang);
// The colour of pixels no polygon covers, in every map.
inline constexpr Rgba8 kMapBackground{200, 200, 200, 255};

// A vertical colour bar in `bar` (lo at the bottom, hi at the top) with five ticks (one for a
// constant map) printed on its right in `font`.
void draw_color_bar(Canvas& c, Rect bar, const MapScale& scale, Language lang, const Font& font, Color ink);
// The width the bar's tick labels take right of the bar (its tick marks included).
double color_bar_labels_width(Canvas& c, const MapScale& scale, Language lang, const Font& font);

struct MapFigureInput {
    const TermMap* map = nullptr;
    std::string scene_name;
    Language lang = Language::pt;
    std::string title;  // the figure's title line ("": the map's own)
};
Result<bool> draw_map_figure(Canvas& canvas, const MapFigureInput& input, const FigureSize& size);

}  // namespace shadestep::fig
