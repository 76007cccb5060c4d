// A pixel's history: every polygon whose bounding box covers pixel (x, y), in drawing order, and
// what the rasterizer did with it there (as RenderDoc's pixel history answers "which triangles
// touched this pixel"). It is not a second rasterizer: the scene is drawn once more by the
// rasterizer of render.cpp with a sink that watches the one pixel, so "covered", "drawn" and
// "failed the depth test" are the events of that render (its image is render()'s, bit for bit),
// and the explanation of a centre left out (which edge, how far, on it) uses the very integer
// edge arithmetic the rasterizer filled its spans with.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/error.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/trace.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shadestep {

enum class PixelOutcome : std::uint8_t {
    drawn,         // covered, passed GL_LESS (or no depth test): written
    depth_failed,  // covered, its depth not less than the buffer's: computed, not written
    not_covered,   // the fill rule left the centre out: outside an edge, or exactly on a right or top edge
    clipped,       // the part of it over the pixel was cut away by clipping (an edge the clipper made)
    culled,        // wholly outside the view volume (or behind the eye): nothing drawn
    zero_area,     // collinear after snapping: nothing drawn, as OpenGL
};
const char* outcome_name(PixelOutcome o);  // "drawn", "depth_failed", ...

// Which rule left a centre out: the left edge (point 4's: a centre on it is drawn), the right
// edge (point 5's: a centre on it is not), the top (a centre on a top edge or vertex is not
// drawn) or the bottom of the polygon (the centre below its lowest vertex).
enum class EdgeSide : std::uint8_t { left, right, top, bottom };
const char* side_name(EdgeSide s);  // "left", "right", "top", "bottom"

// The edge that left the centre out, and where the centre is against it.
struct EdgeTest {
    EdgeSide side = EdgeSide::left;
    std::uint16_t a = 0, b = 0;  // its ends, as indices into the entry's vertices (a == b: one vertex)
    // Centre minus edge in pixels, from the snapped (1/256 pixel) positions: along the scanline
    // (xp - x4 or xp - x5) for left and right, vertically (yp - y) for top and bottom. Exact
    // rational arithmetic, then divided once.
    double distance = 0;
    // Exactly on it (in integers): the top-left rule decided. For top and bottom, level with it
    // and between its ends (a centre level with a top vertex but beside it is not on it).
    bool on_edge = false;
};

struct PixelHistoryEntry {
    std::uint32_t polygon = 0;         // PolygonTrace::polygon: the drawn polygon (fan triangles counted)
    std::uint32_t source_polygon = 0;  // the scene mesh's polygon
    std::uint32_t fan = 0;             // PolygonView::fan: 0 whole, c its fan triangle (0, c, c+1)
    PixelOutcome outcome = PixelOutcome::not_covered;
    bool clipped = false;              // clipping changed the polygon (whatever the outcome)
    bool nonconvex = false;            // scanline fill drew it as a fan
    unsigned planes = 0;               // clip planes its corners are outside of (bit i: right, left, top, bottom, near, far)
    std::vector<WindowVertex> vertices;  // its window vertices (empty when culled: then its corners
                                         // projected unclipped, labels 1, 2, 3...)
    // Covered (drawn, depth_failed): the fragment.
    double z = 0;                 // its window depth z_w
    std::uint32_t depth24 = 0;    // its 24-bit depth, compared with GL_LESS
    std::uint32_t stored24 = 0;   // the buffer's depth it was compared with (before the write)
    Rgba8 rgba;                   // its colour (written when drawn)
    bool last_written = false;    // the fragment the image holds at this pixel
    // Not covered or clipped: the edge that left the centre out.
    std::optional<EdgeTest> edge;
    // Not covered on an edge (or vertex) it shares with a polygon that covers the centre: that
    // polygon, as an index into PixelHistory::entries (the owner by the top-left rule).
    std::optional<std::uint32_t> owner;
};

struct PixelHistory {
    int x = 0, y = 0;
    double xp = 0, yp = 0;       // the centre, x + 0.5, y + 0.5
    bool depth_test = true;
    Rgba8 rgba;                  // the image's pixel
    std::uint32_t depth24 = kDepthClear;  // the depth buffer's value at the end
    std::vector<PixelHistoryEntry> entries;  // drawing order
    // The entry the image's colour comes from (none: the clear colour).
    std::optional<std::uint32_t> written;
    // The entries that cover the centre (drawn or depth_failed): exactly one polygon owns a
    // centre inside a surface, on shared edges and vertices too.
    std::size_t covering() const;
};

// The history of pixel (x, y) of `scene` (window coordinates, inside the viewport; otherwise an
// error naming the viewport). Draws the whole scene once.
Result<PixelHistory> pixel_history(const Scene& scene, int x, int y);
// Every pixel of row y of the viewport, left to right, from one render (the same histories as
// pixel_history at each).
Result<std::vector<PixelHistory>> pixel_history_row(const Scene& scene, int y);

}  // namespace shadestep
