// Coverage in exact integer arithmetic, as llvmpipe decides it: which pixel rows a polygon's
// snapped vertices span and where a scanline crosses a snapped edge. The rasterizer
// (render.cpp) fills its spans with these, and a pixel's history (pixel_history.cpp) explains
// with the same numbers why a centre was or was not covered.
// Internal header: not part of the public API.
#pragma once

#include "shadestep/scene.hpp"
#include "shadestep/trace.hpp"

#include <algorithm>
#include <cstdint>

namespace shadestep::detail {

// floor(a / b) and ceil(a / b) for b > 0 in exact integer arithmetic.
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    const std::int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}
inline std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// Rows whose centre y + 0.5 lies in [y_min, y_max) (snapped, fixed point), cut to the viewport:
// [first, end). The bottom is in, the top is out.
struct RowRange {
    std::int64_t first = 0, end = 0;
};
inline RowRange covered_rows(std::int64_t y_min, std::int64_t y_max, const Viewport& vp) {
    const std::int64_t half = kSubpixelOne / 2;
    return {std::max<std::int64_t>(ceil_div(y_min - half, kSubpixelOne), vp.y),
            std::min<std::int64_t>(ceil_div(y_max - half, kSubpixelOne), vp.y + vp.height)};
}

// Where the edge top-bottom (T.y_fixed > B.y_fixed) crosses the scanline at fixed-point height
// yc: x = num / den in fixed point, den > 0.
struct EdgeCrossing {
    std::int64_t num = 0, den = 1;
};
inline EdgeCrossing edge_crossing(const WindowVertex& T, const WindowVertex& B, std::int64_t yc) {
    const std::int64_t den = T.y_fixed - B.y_fixed;  // > 0
    return {B.x_fixed * den + (yc - B.y_fixed) * (T.x_fixed - B.x_fixed), den};
}
// The centre xc (fixed point) against a crossing, times its den: negative left of the edge,
// zero exactly on it, positive right of it.
inline std::int64_t centre_against(const EdgeCrossing& c, std::int64_t xc) { return xc * c.den - c.num; }

// First pixel column whose centre lies at or right of the edge's crossing with the scanline at
// fixed-point height yc: the covered span is [first(left edge), first(right edge)), which draws a
// centre exactly on an edge for left edges and not for right edges.
inline std::int64_t first_column_at_or_right(const WindowVertex& T, const WindowVertex& B, std::int64_t yc) {
    const EdgeCrossing c = edge_crossing(T, B, yc);
    const std::int64_t half = kSubpixelOne / 2;
    return ceil_div(c.num - half * c.den, std::int64_t(kSubpixelOne) * c.den);
}

}  // namespace shadestep::detail
