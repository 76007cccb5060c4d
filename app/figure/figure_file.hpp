// Figures as files: the Cairo canvas (PDF with DejaVu embedded, PNG) and an SVG canvas that keeps
// text as <text> (searchable, editable in Inkscape, checkable by tests), its layout measured with
// Cairo's DejaVu metrics. (Cairo 1.16's own SVG surface turns every glyph into an outline.)
#pragma once

#include "figures/canvas.hpp"
#include "figures/figures.hpp"

#include "shadestep/error.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shadestep::figure {

enum class Format { svg, pdf, png };
const char* to_string(Format f);  // "svg", "pdf", "png"
// The format named "svg", "pdf" or "png" (lower case), or why `name` is none of them.
Result<Format> parse_format(const std::string& name);
// From a file name's extension (.svg, .pdf, .png, any case), or why it is none of them.
Result<Format> format_from_path(const std::filesystem::path& path);

using DrawFn = std::function<Result<bool>(fig::Canvas&)>;

// What a figure drew, item by item, in figure units (for tests that check its geometry): every
// primitive with the innermost group it was drawn in (Canvas::begin_group; "" outside any).
struct Item {
    enum class Kind { polyline, polygon, circle, text, image } kind = Kind::polyline;
    std::string group;
    std::vector<fig::Point> points;  // polyline / polygon corners (a closed polyline repeats none)
    bool closed = false, dashed = false;
    fig::Rect box;                   // the item's bounds (text: its ink box from the font's metrics)
    std::string text;
};
Result<std::vector<Item>> record_figure(const fig::FigureSize& size, const DrawFn& draw);
// What a figure file says about itself: the SVG's <title> and <desc>, the PDF's Title and
// Subject (Cairo 1.16 has no alternate text on PDF content; the info dictionary carries it).
struct FigureMeta {
    std::string title;
    std::string description;  // "": none
};
// The figure's bytes in `format`, its metadata from `meta` (PNG: none).
Result<std::string> render_figure(Format format, const fig::FigureSize& size, const FigureMeta& meta, const DrawFn& draw);
// The same with a title only.
Result<std::string> render_figure(Format format, const fig::FigureSize& size, const std::string& title, const DrawFn& draw);

}  // namespace shadestep::figure
