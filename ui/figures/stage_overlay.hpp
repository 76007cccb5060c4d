// The stage's overlays, shared by the exported stage figure and the window's stage panel (through
// ui::ImGuiCanvas), so the two cannot disagree: the polygon's outline with vertices 1 2 3, the
// scanline with its covered cells and points 4 and 5, pixel p (its label below the cell, never
// over it), and under Phong the normals N1..N3, N4, N5, Np as arrows.
#pragma once

#include "figures/canvas.hpp"

#include "shadestep/trace.hpp"

#include <optional>
#include <vector>

namespace shadestep::fig {

struct StageOverlay {
    std::vector<WindowVertex> verts;        // the focused polygon's window vertices (empty: none)
    std::optional<ScanlineTrace> scanline;  // the focused scanline
    std::optional<PixelTrace> pixel;        // the focused pixel
    Method method = Method::gouraud;
    // Window coordinates -> canvas: (ox + x s, oy - y s).
    double ox = 0, oy = 0, s = 1;
    double u = 24;                          // text size; marks scale with it
    double min_text = 0;                    // no label's text smaller than this (a figure's FigureSize::min_text)
    bool labels = true;                     // the 1 2 3 4 5 p labels and the normals' names
    std::optional<Rect> bounds;             // where the labels must stay (a figure's grid area; none: anywhere)
    Point at(double x, double y) const { return {ox + x * s, oy - y * s}; }
};

// Where the marks landed (for callouts).
struct StageMarks {
    std::vector<Point> vertices;  // per window vertex
    Point centroid, p4, p5;
    Rect pixel;
    double vertex_radius = 0, point_radius = 0;  // the dots of 1 2 3 and of 4 5
    std::vector<Rect> labels;                    // the plates of 1 2 3 4 5 p and the normals' names
};

StageMarks draw_stage_overlays(Canvas& c, const StageOverlay& o);
// What the overlays reach before any label is moved: the marks, the normals' tips and every
// label's first place (a figure leaves this much room around its grid).
Rect overlay_extent(Canvas& c, const StageOverlay& o);

}  // namespace shadestep::fig
