// A pixel's history: the scene drawn once more by the rasterizer of render.cpp with a sink that
// watches one pixel (history_sink.hpp). Covered, drawn and depth-failed are that render's own
// events; the edge that left a centre out is found with coverage.hpp's integer arithmetic, the
// rasterizer's.
#include "shadestep/pixel_history.hpp"

#include "coverage.hpp"
#include "history_sink.hpp"
#include "rasterizer.hpp"
#include "raster_steps.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace shadestep {

const char* outcome_name(PixelOutcome o) {
    switch (o) {
        case PixelOutcome::drawn: return "drawn";
        case PixelOutcome::depth_failed: return "depth_failed";
        case PixelOutcome::not_covered: return "not_covered";
        case PixelOutcome::clipped: return "clipped";
        case PixelOutcome::culled: return "culled";
        case PixelOutcome::zero_area: return "zero_area";
    }
    return "?";
}

const char* side_name(EdgeSide s) {
    switch (s) {
        case EdgeSide::left: return "left";
        case EdgeSide::right: return "right";
        case EdgeSide::top: return "top";
        case EdgeSide::bottom: return "bottom";
    }
    return "?";
}

std::size_t PixelHistory::covering() const {
    return std::size_t(std::count_if(entries.begin(), entries.end(), [](const PixelHistoryEntry& e) {
        return e.outcome == PixelOutcome::drawn || e.outcome == PixelOutcome::depth_failed;
    }));
}

namespace {

constexpr std::int64_t kHalf = kSubpixelOne / 2;

bool covers(PixelOutcome o) { return o == PixelOutcome::drawn || o == PixelOutcome::depth_failed; }

// The columns [first, end) of row y whose pixel squares (closed) the snapped box of `v` meets.
struct Columns {
    std::int64_t first = 0, end = 0;
};
Columns box_columns(const std::vector<WindowVertex>& v, int y) {
    if (v.empty()) return {};
    std::int64_t x0 = v[0].x_fixed, x1 = x0, y0 = v[0].y_fixed, y1 = y0;
    for (const WindowVertex& w : v) {
        x0 = std::min(x0, w.x_fixed);
        x1 = std::max(x1, w.x_fixed);
        y0 = std::min(y0, w.y_fixed);
        y1 = std::max(y1, w.y_fixed);
    }
    const std::int64_t py = std::int64_t(y) * kSubpixelOne;
    if (y1 < py || y0 > py + kSubpixelOne) return {};
    // x * 256 <= x1 and (x + 1) * 256 >= x0.
    return {detail::ceil_div(x0 - kSubpixelOne, kSubpixelOne), detail::floor_div(x1, kSubpixelOne) + 1};
}

// The centre against one active edge of a scanline (point 4's or point 5's).
EdgeTest side_test(const std::vector<WindowVertex>& v, const EdgePoint& e, EdgeSide side, std::int64_t xc,
                   std::int64_t yc) {
    const detail::EdgeCrossing c = detail::edge_crossing(v[e.top], v[e.bottom], yc);
    const std::int64_t d = detail::centre_against(c, xc);
    EdgeTest t;
    t.side = side;
    t.a = e.top;
    t.b = e.bottom;
    t.distance = double(d) / (double(c.den) * kSubpixelOne);
    t.on_edge = d == 0;
    return t;
}

// The centre against the polygon's top or its bottom: the vertex (or the horizontal edge's two)
// at the highest or the lowest snapped y.
// The centre is on it when level with it and between its ends (it may be level with it elsewhere).
EdgeTest extreme_test(const std::vector<WindowVertex>& v, std::int64_t xc, std::int64_t yc, bool top) {
    std::int64_t y_edge = v[0].y_fixed;
    for (const WindowVertex& w : v) y_edge = top ? std::max(y_edge, w.y_fixed) : std::min(y_edge, w.y_fixed);
    EdgeTest t;
    t.side = top ? EdgeSide::top : EdgeSide::bottom;
    std::vector<std::uint16_t> at;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i].y_fixed == y_edge) at.push_back(std::uint16_t(i));
    t.a = at.front();
    t.b = at.back();
    t.distance = double(yc - y_edge) / kSubpixelOne;
    const std::int64_t x_lo = std::min(v[t.a].x_fixed, v[t.b].x_fixed), x_hi = std::max(v[t.a].x_fixed, v[t.b].x_fixed);
    t.on_edge = yc == y_edge && xc >= x_lo && xc <= x_hi;
    return t;
}

// When the pixel's row is none of the polygon's rows: at or above its top (a centre on a top
// edge or vertex is out), or below its bottom.
std::optional<EdgeTest> row_test(const std::vector<WindowVertex>& v, std::int64_t xc, std::int64_t yc) {
    const EdgeTest top = extreme_test(v, xc, yc, true);
    if (top.distance >= 0) return top;
    const EdgeTest bottom = extreme_test(v, xc, yc, false);
    if (bottom.distance < 0) return bottom;
    return std::nullopt;
}

bool same_point(const WindowVertex& a, const WindowVertex& b) { return a.x_fixed == b.x_fixed && a.y_fixed == b.y_fixed; }

bool has_point(const PixelHistoryEntry& e, const WindowVertex& p) {
    return std::any_of(e.vertices.begin(), e.vertices.end(), [&](const WindowVertex& w) { return same_point(w, p); });
}

// Which side of the line a-b the first vertex of v off it lies on (snapped): -1, 1, or 0.
int side_of_line(const WindowVertex& a, const WindowVertex& b, const std::vector<WindowVertex>& v) {
    for (const WindowVertex& p : v) {
        const std::int64_t c =
            (b.x_fixed - a.x_fixed) * (p.y_fixed - a.y_fixed) - (b.y_fixed - a.y_fixed) * (p.x_fixed - a.x_fixed);
        if (c != 0) return c > 0 ? 1 : -1;
    }
    return 0;
}

// The covering entry across the edge which left entry `i`'s centre out (it has both ends, and
// lies on the edge's other side on screen: not a fold of the surface), or, with the centre
// exactly on one of its ends, a covering entry with that vertex.
std::optional<std::uint32_t> owner_of(const PixelHistory& h, std::size_t i) {
    const PixelHistoryEntry& e = h.entries[i];
    const WindowVertex& a = e.vertices[e.edge->a];
    const WindowVertex& b = e.vertices[e.edge->b];
    const int side = a.x_fixed == b.x_fixed && a.y_fixed == b.y_fixed ? 0 : side_of_line(a, b, e.vertices);
    for (std::size_t j = 0; j < h.entries.size(); ++j) {
        const PixelHistoryEntry& q = h.entries[j];
        if (covers(q.outcome) && has_point(q, a) && has_point(q, b) && side * side_of_line(a, b, q.vertices) < 0)
            return std::uint32_t(j);
    }
    const std::int64_t xc = std::int64_t(h.x) * kSubpixelOne + kHalf, yc = std::int64_t(h.y) * kSubpixelOne + kHalf;
    for (const WindowVertex* end : {&a, &b}) {
        if (end->x_fixed != xc || end->y_fixed != yc) continue;
        for (std::size_t j = 0; j < h.entries.size(); ++j)
            if (covers(h.entries[j].outcome) && has_point(h.entries[j], *end)) return std::uint32_t(j);
    }
    return std::nullopt;
}

}  // namespace

namespace detail {

void HistorySink::polygon(const PolygonView& view) {
    for (std::size_t i : watching_) close_polygon(watches_[i]);
    watching_.clear();
    rows_.clear();
    at_row_ = false;
    PixelHistoryEntry& e = current_;
    e = PixelHistoryEntry{};
    e.polygon = view.info.polygon;
    e.source_polygon = view.info.source_polygon;
    e.fan = view.fan;
    e.clipped = view.info.clipped;
    e.nonconvex = view.info.nonconvex;
    e.vertices.assign(view.vertices.begin(), view.vertices.end());
    // Its corners as the vertex stage put them on screen, unclipped: the box of a culled polygon,
    // and of the part of a clipped one that clipping cut away (only when every w > 0).
    std::vector<WindowVertex> corners;
    unsigned outside_all = 0x3f, outside_any = 0;
    bool w_positive = true;
    for (std::size_t i = 0; i < view.corners.size(); ++i) {
        const PositionData& pd = prepared_.positions[prepared_.vertices[view.corners[i]].position];
        outside_all &= pd.clip_code;
        outside_any |= pd.clip_code;
        w_positive = w_positive && pd.clip.w > 0.0f;
        corners.push_back(window_position(pd, int(i == 0 || view.fan == 0 ? i + 1 : view.fan + i), view.corners[i]));
    }
    e.planes = view.info.culled ? outside_all : outside_any;
    if (view.info.culled) {
        e.outcome = PixelOutcome::culled;
        e.vertices = corners;
    } else if (view.info.zero_area) {
        e.outcome = PixelOutcome::zero_area;
    }
    if (watches_.empty()) return;
    const int y = watches_.front().out->y;
    const std::int64_t x_first = watches_.front().out->x;
    const std::int64_t x_end = x_first + std::int64_t(watches_.size());
    // The watched pixels the boxes meet: the window vertices', and the unclipped corners' when
    // every w > 0 (both boxes are column ranges of this row; the union is taken pixel by pixel).
    const Columns boxes[2] = {box_columns(e.vertices, y), w_positive ? box_columns(corners, y) : Columns{}};
    for (const Columns& c : boxes)
        for (std::int64_t x = std::max(c.first, x_first); x < std::min(c.end, x_end); ++x) {
            Watch& w = watches_[std::size_t(x - x_first)];
            if (w.watching) continue;
            w.watching = true;
            w.covered = false;
            w.out->entries.push_back(e);
            watching_.push_back(std::size_t(x - x_first));
        }
}

void HistorySink::fragment(Watch& w, bool depth_passed, Rgba8 rgba) {
    PixelHistory& h = *w.out;
    if (!w.watching) {  // its box meets every pixel it covers: never taken
        h.entries.push_back(current_);
        w.watching = true;
        w.covered = false;
        watching_.push_back(std::size_t(&w - watches_.data()));
    }
    PixelHistoryEntry& e = h.entries.back();
    const ScanlineTrace& s = rows_.back();
    // The fragment's depth, as the span computed it (span_weights, depth24_of: what
    // explain_pixel re-derives), and the buffer's value it was compared with.
    const SpanWeights a = span_weights(s, h.x);
    e.z = a.z;
    e.depth24 = depth24_of(a.z);
    e.rgba = rgba;
    const std::uint32_t now = fb_.depth[fb_.index(h.x, h.y)];
    e.stored24 = depth_passed ? w.buffer24 : now;
    w.buffer24 = now;
    e.outcome = depth_passed ? PixelOutcome::drawn : PixelOutcome::depth_failed;
    if (depth_passed) h.written = std::uint32_t(h.entries.size() - 1);
    w.covered = true;
    // A centre exactly on its left edge, or on its bottom: drawn by the top-left rule.
    const std::int64_t xc = std::int64_t(h.x) * kSubpixelOne + kHalf, yc = std::int64_t(h.y) * kSubpixelOne + kHalf;
    const EdgeTest left = side_test(e.vertices, s.p4, EdgeSide::left, xc, yc);
    if (left.on_edge) {
        e.edge = left;
    } else if (const EdgeTest bottom = extreme_test(e.vertices, xc, yc, false); bottom.on_edge) {
        e.edge = bottom;
    }
}

void HistorySink::close_polygon(Watch& w) {
    if (!w.watching) return;
    w.watching = false;
    if (w.covered) return;
    PixelHistory& h = *w.out;
    PixelHistoryEntry& e = h.entries.back();
    if (e.outcome == PixelOutcome::culled || e.outcome == PixelOutcome::zero_area) return;
    e.outcome = PixelOutcome::not_covered;
    const std::int64_t xc = std::int64_t(h.x) * kSubpixelOne + kHalf, yc = std::int64_t(h.y) * kSubpixelOne + kHalf;
    // The row's spans (one, or one per fan triangle): the nearest edge that left x out.
    for (const ScanlineTrace& s : rows_) {
        if (h.x >= s.x_begin && h.x < s.x_end) continue;  // cannot happen: it would be covered
        const EdgeTest t = h.x < s.x_begin ? side_test(e.vertices, s.p4, EdgeSide::left, xc, yc)
                                           : side_test(e.vertices, s.p5, EdgeSide::right, xc, yc);
        if (!e.edge || std::abs(t.distance) < std::abs(e.edge->distance)) e.edge = t;
    }
    if (rows_.empty() && !e.vertices.empty()) e.edge = row_test(e.vertices, xc, yc);
    // The edge that left it out was made by the clipper (both ends new vertices): clipping cut
    // the part over this pixel away.
    if (e.clipped && e.edge && e.vertices[e.edge->a].label == 0 && e.vertices[e.edge->b].label == 0)
        e.outcome = PixelOutcome::clipped;
}

void HistorySink::finish() {
    for (std::size_t i : watching_) close_polygon(watches_[i]);
    watching_.clear();
    for (Watch& w : watches_) {
        w.watching = false;
        PixelHistory& h = *w.out;
        for (std::size_t i = 0; i < h.entries.size(); ++i) {
            PixelHistoryEntry& e = h.entries[i];
            if (e.outcome == PixelOutcome::not_covered && e.edge) e.owner = owner_of(h, i);
        }
        if (h.written) h.entries[*h.written].last_written = true;
        h.rgba = fb_.color[fb_.index(h.x, h.y)];
        h.depth24 = fb_.depth[fb_.index(h.x, h.y)];
    }
}

}  // namespace detail

namespace {

// The histories of pixels [x_first, x_end) of row y (inside the viewport), from one render.
std::vector<PixelHistory> watch_row(const Scene& scene, int y, int x_first, int x_end) {
    std::vector<PixelHistory> out(std::size_t(x_end - x_first));
    for (int x = x_first; x < x_end; ++x) {
        PixelHistory& h = out[std::size_t(x - x_first)];
        h.x = x;
        h.y = y;
        h.xp = x + 0.5;
        h.yp = y + 0.5;
        h.depth_test = scene.depth_test;
    }
    const Viewport& vp = scene.viewport;
    const detail::Prepared prepared = detail::prepare(scene, 1);
    Framebuffer fb = detail::make_framebuffer(scene);
    detail::HistorySink sink(out, prepared, fb);
    detail::Rasterizer rasterizer(scene, prepared, detail::Band{vp.y, 1, 0});
    rasterizer.run(fb, sink, nullptr);
    sink.finish();
    return out;
}

}  // namespace

Result<PixelHistory> pixel_history(const Scene& scene, int x, int y) {
    const Viewport& vp = scene.viewport;
    if (x < vp.x || x >= vp.x + vp.width || y < vp.y || y >= vp.y + vp.height)
        return InputError{scene.name, "", "pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                                              std::to_string(vp.width) + "x" + std::to_string(vp.height) +
                                              " viewport at " + std::to_string(vp.x) + "," + std::to_string(vp.y)};
    return std::move(watch_row(scene, y, x, x + 1).front());
}

Result<std::vector<PixelHistory>> pixel_history_row(const Scene& scene, int y) {
    const Viewport& vp = scene.viewport;
    if (y < vp.y || y >= vp.y + vp.height)
        return InputError{scene.name, "", "row " + std::to_string(y) + " is outside the viewport (rows " +
                                              std::to_string(vp.y) + ".." + std::to_string(vp.y + vp.height - 1) + ")"};
    return watch_row(scene, y, vp.x, vp.x + vp.width);
}

}  // namespace shadestep
