// `shadestep figure SCENE --kind map --quantity Q`: the term map of one quantity over the whole
// image (shadestep/term_map.hpp, ui/figures/map_figure.hpp) as SVG, PDF or PNG.
#pragma once

#include "figures/figures.hpp"

#include "shadestep/lesson.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace shadestep::cli {

struct MapFigureOptions {
    std::filesystem::path scene;
    std::string quantity;          // a name parse_map_quantity reads ("N.H^ns", "gouraud-phong.r")
    std::optional<Method> method;  // default: the scene's (w4's method; the others do not depend on it)
    Language lang = Language::pt;
    fig::FigureSize size;
    std::filesystem::path out;     // .svg, .pdf or .png, written atomically
    std::string title;             // "": the scene's name
};
// Returns the exit code: 0, or 2 with one line on stderr (an unknown quantity lists the valid ones).
int run_map_figure(const MapFigureOptions& options);

}  // namespace shadestep::cli
