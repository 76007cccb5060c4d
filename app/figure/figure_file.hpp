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

namespace shadestep::figure {

enum class Format { svg, pdf, png };
const char* to_string(Format f);  // "svg", "pdf", "png"
bool parse_format(const std::string& name, Format* out);
// From a file name's extension (.svg, .pdf, .png, any case).
bool format_from_path(const std::filesystem::path& path, Format* out);

using DrawFn = std::function<Result<bool>(fig::Canvas&)>;
// The figure's bytes in `format`; `title` goes in the file's metadata.
Result<std::string> render_figure(Format format, const fig::FigureSize& size, const std::string& title, const DrawFn& draw);

}  // namespace shadestep::figure
