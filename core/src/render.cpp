// The deck's procedure, one polygon at a time:
//   prepare: light the vertices (Gouraud) / keep their normals (Phong), per vertex, once;
//   draw a polygon: clip, window coordinates (vertex_stage.hpp);
//   scan it: for each scanline, points 4 and 5 on the two active edges, I (or N) interpolated to
//   them (raster_steps.hpp: edge_point), then along the span to each pixel p, shaded, depth
//   tested and written (span_lanes.hpp: the same steps a block of pixels at a time);
// and the public API (render, render_into, render_traced). What each step hands on goes to a
// sink (sinks.hpp: the image only, a count, a recording); a render in slices is
// sliced_render.cpp.
// OpenGL's conventions throughout: pixel centres at +0.5, vertices snapped to 1/256 pixel for
// coverage with exact integer edge tests, the fill rule that draws a centre on an edge only for a
// left edge or a bottom horizontal edge, GL_LESS on a 24-bit depth buffer, round-to-nearest-even
// to 8 bits. Window coordinates have their origin at the bottom-left.
#include "shadestep/render.hpp"

#include "coverage.hpp"
#include "moved_vertex.hpp"
#include "history_sink.hpp"
#include "rasterizer.hpp"
#include "raster_steps.hpp"
#include "sinks.hpp"
#include "span_lanes.hpp"
#include "vertex_stage.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace shadestep {

namespace {

using detail::ActiveEdge;
using detail::Band;
using detail::CountingSink;
using detail::edge_point;
using detail::normalize_or_zero;
using detail::NullSink;
using detail::Prepared;
using detail::Rasterizer;
using detail::Recorder;
using detail::ShadeContext;

using detail::first_column_at_or_right;

using detail::PositionData;
using detail::VertexData;
using detail::begin_recording;
using detail::make_framebuffer;
using detail::parallel_ranges;
using detail::prepare;

}  // namespace

// --- Prepare ---------------------------------------------------------------------------------------

// Per vertex: eye-space position and normal (the normal matrix applied; GL_NORMALIZE
// renormalizes for fixed function only: the deck's vertex shader passes it on as it is),
// clip-space position, and which vertices the method lights: everything a change of the lights
// leaves alone (a relight keeps it). Split over `threads` by range.
Prepared detail::prepare_geometry(const Scene& scene, int threads) {
    Prepared pr;
    const glm::mat4 MV = scene_modelview(scene);
    const glm::mat4 MVP = scene.camera.projection(scene.viewport) * MV;
    const glm::mat3 NM = scene_normal_matrix(scene);
    pr.ctx = shade_context(scene);
    const Method method = scene.shading.method;

    const Mesh& mesh = scene.mesh;
    const bool fma = detail::cpu_has_fma();
    pr.positions.resize(mesh.positions.size());
    parallel_ranges(mesh.positions.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            pr.positions[i] = detail::position_data(MV, MVP, scene.viewport, fma, mesh.positions[i]);
    });
    for (const WindowOverride& o : scene.window_overrides)  // moved vertices (vertex_move.hpp)
        if (o.position < pr.positions.size()) detail::move_to_window(pr.positions[o.position], MV, MVP, scene.viewport, o.x, o.y);

    const bool lit = method == Method::gouraud || method == Method::flat;
    pr.vertices.resize(mesh.vertices.size());
    parallel_ranges(mesh.vertices.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            VertexData& d = pr.vertices[i];
            d.position = mesh.vertices[i].position;
            d.N = detail::vertex_normal(NM, scene.normalize, method, mesh.vertices[i].normal);
            if (method == Method::color) d.I = glm::vec4(mesh.positions[d.position], 1.0f);  // vertex_color = gl_Vertex.xyz
        }
    });
    if (!lit) return pr;
    // Flat shading reads the colour of one corner per polygon only (its provoking vertex, as
    // run() and draw_polygon pick it; none at the centroid, which is lit per polygon): the other
    // vertices are not lit at all.
    std::vector<std::uint8_t> read;
    if (method == Method::flat) {
        read.assign(pr.vertices.size(), 0);
        const FlatVertex where = scene.shading.flat_vertex;
        if (where != FlatVertex::centroid) {
            const bool last = where == FlatVertex::last;
            for (const Polygon& poly : mesh.polygons) {
                if (poly.count == 0) continue;
                const auto corners = mesh.corners(poly);
                if (poly.count > 3 && scene.shading.polygon_fill == PolygonFill::fan) {
                    for (std::uint32_t c = 1; c + 1 < poly.count; ++c) read[last ? corners[c + 1] : corners[0]] = 1;
                } else {
                    read[last ? corners[poly.count - 1] : corners[0]] = 1;
                }
            }
        }
    }
    auto needed = [&](std::size_t i) { return read.empty() || read[i] != 0; };
    // The lighting of a vertex depends on its position and normal only: a vertex that repeats
    // both of the first vertex at its position (the deck's strips send each point up to four
    // times) takes that vertex's result instead of evaluating the same model again.
    std::vector<std::uint32_t> first_at(mesh.positions.size(), Prepared::kUnlit);
    for (std::size_t i = 0; i < pr.vertices.size(); ++i) {
        std::uint32_t& f = first_at[pr.vertices[i].position];
        if (f == Prepared::kUnlit && needed(i)) f = std::uint32_t(i);
    }
    pr.lit_from.assign(pr.vertices.size(), Prepared::kUnlit);
    parallel_ranges(pr.vertices.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            if (!needed(i)) continue;
            const std::uint32_t f = first_at[pr.vertices[i].position];
            const bool repeats = f != i && f != Prepared::kUnlit &&
                                 std::memcmp(&pr.vertices[f].N, &pr.vertices[i].N, sizeof(glm::vec3)) == 0;
            pr.lit_from[i] = repeats ? f : std::uint32_t(i);
        }
    });
    return pr;
}

detail::ShadeContext detail::shade_context(const Scene& scene) {
    ShadeContext ctx;
    ctx.method = scene.shading.method;
    ctx.interpolation = scene.shading.interpolation;
    ctx.lighting = LightingSetup{scene.lights, scene.light_model, scene.material, scene.shading.lighting};
    return ctx;
}

Prepared detail::prepare(const Scene& scene, int threads) {
    Prepared pr = prepare_geometry(scene, threads);
    light_vertices(pr, pr.ctx, threads, [&](std::size_t i) -> glm::vec4& { return pr.vertices[i].I; });
    return pr;
}

// --- Draw a polygon ----------------------------------------------------------------------------

template <class Sink>
bool detail::Rasterizer::run_range(Framebuffer& fb, Sink& sink, RenderControl* control, std::size_t begin, std::size_t end) {
    const Mesh& mesh = scene_.mesh;
    const bool report = band_.index == 0;
    for (auto k = std::uint32_t(begin); k < end; ++k) {
        if (control) {
            if (report) control->polygons_done.store(k, std::memory_order_relaxed);
            if (control->cancel.load(std::memory_order_relaxed)) return false;
        }
        const Polygon& poly = mesh.polygons[k];
        const auto corners = mesh.corners(poly);
        if (poly.count > 3 && scene_.shading.polygon_fill == PolygonFill::fan) {
            // Mesa draws GL_POLYGON as the fan (c0, ck, ck+1); each triangle is its own polygon.
            for (std::uint32_t c = 1; c + 1 < poly.count; ++c) {
                const std::uint32_t tri[3] = {0, c, c + 1};
                draw_polygon(k, corners, tri, c, fb, sink);
                if (sink.stopped()) return true;
            }
        } else {
            corner_order_.resize(poly.count);
            for (std::uint32_t c = 0; c < poly.count; ++c) corner_order_[c] = c;
            draw_polygon(k, corners, corner_order_, 0, fb, sink);
        }
        if (sink.stopped()) return true;
    }
    if (control && report) control->polygons_done.store(end, std::memory_order_relaxed);
    return true;
}

// One polygon: corners[order[i]] in drawing order, labelled with their corner numbers 1, 2, 3...
// `fan`: 0 for a polygon drawn whole, c for the fan triangle (0, c, c+1) of a bigger one.
template <class Sink>
void detail::Rasterizer::draw_polygon(std::uint32_t source, std::span<const std::uint32_t> corners,
                                      std::span<const std::uint32_t> order, std::uint32_t fan, Framebuffer& fb,
                                      Sink& sink) {
    PolygonTrace info;
    info.polygon = polygon_counter_++;
    info.source_polygon = source;

    // Gather the corners and their clip codes (computed once per position, see prepare()).
    corner_vertex_.clear();
    for (std::uint32_t c : order) corner_vertex_.push_back(corners[c]);
    auto corner = [this](std::size_t i) {
        const VertexData& d = vertices_[corner_vertex_[i]];
        return std::pair<const VertexData&, const PositionData&>(d, positions_[d.position]);
    };
    assembler_.gather(corner_vertex_.size(), corner);

    // The fast path: a polygon with no pixel row in this thread's band (between two rows'
    // centres, or another thread's rows) draws nothing here; nothing else is computed for it.
    // (Not for a recording, nor for its counting pass: every polygon is recorded.)
    if constexpr (!Sink::enabled && Sink::draws) {
        if (assembler_.inside() && assembler_.w_positive && !touches_band()) return;
    }

    // The flat evaluation, clipping, window coordinates, area and convexity.
    assembler_.assemble(ctx_, scene_.viewport, scene_.shading.flat_vertex, order, corner_vertex_, corner, info);
    const glm::vec4 flat_I = assembler_.flat_I;
    const std::int64_t area2 = assembler_.area2;
    sink.polygon(PolygonView{info, window_, corner_vertex_, fan});
    if (info.culled || info.zero_area) return;

    if (assembler_.convex) {
        index_.resize(window_.size());
        for (std::size_t i = 0; i < window_.size(); ++i) index_[i] = std::uint16_t(i);
        scan_convex(info.polygon, index_, area2 > 0, flat_I, fb, sink);
    } else {
        // Not convex on screen (scanline fill of a non-planar or bent polygon): draw its fan.
        for (std::size_t c = 1; c + 1 < window_.size(); ++c) {
            const std::uint16_t tri[3] = {0, std::uint16_t(c), std::uint16_t(c + 1)};
            const WindowVertex &a = window_[0], &b = window_[c], &d = window_[c + 1];
            const std::int64_t t2 = (b.x_fixed - a.x_fixed) * (d.y_fixed - a.y_fixed) -
                                    (d.x_fixed - a.x_fixed) * (b.y_fixed - a.y_fixed);
            if (t2 != 0) scan_convex(info.polygon, tri, t2 > 0, flat_I, fb, sink);
        }
    }
}

// Whether the polygon of corner_vertex_ (all inside the view volume) covers a row of this band.
bool detail::Rasterizer::touches_band() const {
    std::int64_t y_min = positions_[vertices_[corner_vertex_[0]].position].y_fixed, y_max = y_min;
    for (std::uint32_t v : corner_vertex_) {
        y_min = std::min(y_min, positions_[vertices_[v].position].y_fixed);
        y_max = std::max(y_max, positions_[vertices_[v].position].y_fixed);
    }
    const detail::RowRange rows = detail::covered_rows(y_min, y_max, scene_.viewport);
    return rows.first < rows.end && band_.next_owned(rows.first) < rows.end;
}

// --- Scan it: points 4 and 5, the span -------------------------------------------------------------

// The deck's scanline loop over one convex polygon (vertices window_[idx[i]] in order).
template <class Sink>
void detail::Rasterizer::scan_convex(std::uint32_t polygon, std::span<const std::uint16_t> idx, bool ccw,
                                     const glm::vec4& flat_I, Framebuffer& fb, Sink& sink) {
    const Viewport& vp = scene_.viewport;
    const std::size_t n = idx.size();
    std::int64_t y_min = window_[idx[0]].y_fixed, y_max = y_min;
    for (std::uint16_t i : idx) {
        y_min = std::min(y_min, window_[i].y_fixed);
        y_max = std::max(y_max, window_[i].y_fixed);
    }
    // Rows whose centre y + 0.5 lies in [y_min, y_max): the bottom is in, the top is out.
    const std::int64_t half = kSubpixelOne / 2;
    const detail::RowRange rows = detail::covered_rows(y_min, y_max, vp);
    const std::int64_t row_first = rows.first, row_end = rows.end;
    if (row_first >= row_end) return;  // no pixel centre row inside (a polygon thinner than a pixel)

    // What the fast path's method reads at points 4 and 5 (a recording keeps everything).
    const bool want_I = Sink::enabled || ctx_.method == Method::gouraud || ctx_.method == Method::color;
    const bool want_N = Sink::enabled || ctx_.method == Method::phong;
    detail::Uints flat_rgba{};  // flat: the polygon's colour as written, in every lane
    if (ctx_.method == Method::flat) {
        const Rgba8 c = detail::rgba8(flat_I);
        flat_rgba += std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16 | std::uint32_t(c.a) << 24;
    }

    // The polygon's edges that can be active (not horizontal), with their ends sorted once:
    // top = larger y (the deck's 1 and 2 in I4 = w1 I1 + w2 I2). In a counter-clockwise
    // polygon the edges going down are on the left (point 4).
    edges_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint16_t a = idx[i], b = idx[(i + 1) % n];
        if (window_[a].y_fixed == window_[b].y_fixed) continue;  // horizontal edges are never active
        const bool down = window_[a].y_fixed > window_[b].y_fixed;
        const std::uint16_t top = down ? a : b, bottom = down ? b : a;
        edges_.push_back(ActiveEdge{window_[bottom].y_fixed, window_[top].y_fixed, top, bottom, down == ccw});
    }
    const ActiveEdge* left = nullptr;   // the edges of point 4 and point 5 on the current scanline,
    const ActiveEdge* right = nullptr;  // kept from row to row while the scanline stays on them

    for (std::int64_t row = row_first; row < row_end; ++row) {
        if (sink.stopped()) return;
        if (!band_.owns(row)) {  // another thread's rows (never with one thread)
            row = band_.next_owned(row) - 1;
            continue;
        }
        const std::int64_t yc = row * kSubpixelOne + half;
        // The two active edges: their snapped ends straddle the scanline (half-open in y).
        if (!(left && left->covers(yc) && right && right->covers(yc))) {
            left = right = nullptr;
            for (const ActiveEdge& e : edges_)
                if (e.covers(yc)) (e.left ? left : right) = &e;
        }
        if (!left || !right) continue;  // unreachable for a convex polygon; never divide by zero
        const std::uint16_t lt = left->top, lb = left->bottom, rt = right->top, rb = right->bottom;

        ScanlineTrace s;
        s.polygon = polygon;
        s.y = int(row);
        // Points 4 and 5: interpolate along each active edge to the scanline.
        const double y_centre = double(row) + 0.5;
        s.p4 = edge_point(window_, lt, lb, y_centre, ctx_.interpolation, want_I, want_N);
        s.p5 = edge_point(window_, rt, rb, y_centre, ctx_.interpolation, want_I, want_N);
        // The covered pixels, from the exact snapped edges, cut to the viewport.
        const std::int64_t x_begin = first_column_at_or_right(window_[lt], window_[lb], yc);
        const std::int64_t x_end = first_column_at_or_right(window_[rt], window_[rb], yc);
        s.x_begin = int(std::clamp<std::int64_t>(x_begin, vp.x, vp.x + vp.width));
        s.x_end = int(std::clamp<std::int64_t>(x_end, vp.x, vp.x + vp.width));
        if (s.x_end < s.x_begin) s.x_end = s.x_begin;
        sink.scanline(s);
        if constexpr (!Sink::draws) continue;

        // Along the scanline: each pixel p between points 4 and 5.
        Rgba8* const color_row = fb.color.data() + fb.index(0, s.y);
        std::uint32_t* const depth_row = fb.depth.data() + fb.index(0, s.y);
#if SHADESTEP_SPAN_AVX2
        if (avx2_) {
            span_avx2(s, flat_rgba, fb.width, color_row, depth_row, sink);
            continue;
        }
#endif
        span(s, flat_rgba, fb.width, color_row, depth_row, sink);
    }
}

// Along one scanline: span_lanes.hpp, compiled once more for AVX2 where the CPU has it.
template <class Sink>
void detail::Rasterizer::span(const ScanlineTrace& s, const detail::Uints& flat_rgba, int width, Rgba8* color_row,
                      std::uint32_t* depth_row, Sink& sink) {
    detail::span_lanes(ctx_, scene_.depth_test, s, flat_rgba, width, color_row, depth_row, sink);
}
#if SHADESTEP_SPAN_AVX2
template <class Sink>
void detail::Rasterizer::span_avx2(const ScanlineTrace& s, const detail::Uints& flat_rgba, int width, Rgba8* color_row,
                           std::uint32_t* depth_row, Sink& sink) {
    detail::span_lanes(ctx_, scene_.depth_test, s, flat_rgba, width, color_row, depth_row, sink);
}
#endif

// The rasterizer for each sink (sinks.hpp, history_sink.hpp); sliced_render.cpp, sinks.cpp and
// pixel_history.cpp run it too.
template bool detail::Rasterizer::run_range(Framebuffer&, NullSink&, RenderControl*, std::size_t, std::size_t);
template bool detail::Rasterizer::run_range(Framebuffer&, CountingSink&, RenderControl*, std::size_t, std::size_t);
template bool detail::Rasterizer::run_range(Framebuffer&, Recorder&, RenderControl*, std::size_t, std::size_t);
template bool detail::Rasterizer::run_range(Framebuffer&, detail::LoggingSink&, RenderControl*, std::size_t, std::size_t);
template bool detail::Rasterizer::run_range(Framebuffer&, detail::FragmentSink&, RenderControl*, std::size_t, std::size_t);
template bool detail::Rasterizer::run_range(Framebuffer&, detail::HistorySink&, RenderControl*, std::size_t, std::size_t);

// --- The public API ------------------------------------------------------------------------------

namespace {
// "1024 MiB", "0.29 MiB": a cap under 1 MiB is not printed as 0.
std::string mib(std::size_t bytes) {
    const double m = double(bytes) / double(1u << 20);
    char buf[64];
    std::snprintf(buf, sizeof buf, m >= 10.0 ? "%.0f MiB" : "%.2f MiB", m);
    return buf;
}
}  // namespace

InputError detail::over_cap(const Scene& scene, const TraceFilter& filter) {
    return InputError{scene.name, "",
                      "the recording would need more than its cap of " + mib(filter.max_bytes) +
                          " (raise the cap, or trace one polygon, scanline or pixel)"};
}

Framebuffer detail::make_framebuffer(const Scene& scene) {
    const Viewport& vp = scene.viewport;
    assert(vp.width > 0 && vp.height > 0 && vp.x >= 0 && vp.y >= 0 && "viewport validated by the scene loader");
    return Framebuffer(vp.x + vp.width, vp.y + vp.height, to_rgba8(scene.clear_color));
}

Framebuffer render(const Scene& scene, RenderControl* control) { return render(scene, RenderOptions{}, control); }

namespace {

// glClear of one row of the colour and depth buffers, kLanes pixels per store.
void clear_row(Rgba8* color, std::uint32_t* depth, int width, Rgba8 clear) {
    std::uint32_t c = 0;
    std::memcpy(&c, static_cast<const void*>(&clear), sizeof c);
    const detail::Uints colors = detail::Uints{} + c, depths = detail::Uints{} + kDepthClear;
    int x = 0;
    for (; x + detail::kLanes <= width; x += detail::kLanes) {
        std::memcpy(static_cast<void*>(color + x), &colors, sizeof colors);
        std::memcpy(depth + x, &depths, sizeof depths);
    }
    for (; x < width; ++x) {
        color[x] = clear;
        depth[x] = kDepthClear;
    }
}

// The fast path into fb (of the window's size); `clear`: glClear first, each band its own rows.
// `keep`: each pixel's last fragment kept there too (its pixels sized and emptied).
void draw(Framebuffer& fb, bool clear, const Scene& scene, const RenderOptions& options, RenderControl* control,
          KeptFragments::State* keep = nullptr) {
    const Viewport& vp = scene.viewport;
    const int threads = std::clamp(options.threads, 1, 256);
    Prepared prepared = prepare(scene, threads);
    // No more threads than blocks of rows.
    const int bands = std::max(1, std::min(threads, (vp.height + Band::kBandRows - 1) / Band::kBandRows));
    const Rgba8 clear_rgba = to_rgba8(scene.clear_color);
    std::vector<std::uint8_t> finished(std::size_t(bands), 0);  // per band, when keeping fragments
    auto draw_band = [&](int index) {
        const Band band{vp.y, bands, index};
        if (clear) {  // the rows below the viewport belong to band 0
            for (int row = 0; row < fb.height; ++row) {
                if (row >= vp.y ? !band.owns(row) : index != 0) continue;
                clear_row(fb.color.data() + fb.index(0, row), fb.depth.data() + fb.index(0, row), fb.width, clear_rgba);
            }
        }
        Rasterizer rasterizer(scene, prepared, band);
        if (keep) {
            detail::FragmentSink sink;
            sink.method = scene.shading.method;
            sink.width = fb.width;
            sink.pixels = keep->pixels.data();
            finished[std::size_t(index)] = rasterizer.run(fb, sink, control);
            return;
        }
        NullSink sink;
        rasterizer.run(fb, sink, control);
    };
    if (keep) detail::begin_keeping(*keep, fb);
    std::vector<std::thread> pool;
    for (int b = 1; b < bands; ++b) pool.emplace_back(draw_band, b);
    draw_band(0);
    for (std::thread& t : pool) t.join();
    if (keep) {
        const bool all = std::all_of(finished.begin(), finished.end(), [](std::uint8_t r) { return r != 0; });
        detail::finish_keeping(*keep, fb, scene, std::move(prepared), all);
    }
}

}  // namespace

Framebuffer render(const Scene& scene, const RenderOptions& options, RenderControl* control) {
    Framebuffer fb = make_framebuffer(scene);
    draw(fb, false, scene, options, control);
    return fb;
}

void render_into(Framebuffer& fb, const Scene& scene, const RenderOptions& options, RenderControl* control) {
    render_into(fb, scene, options, control, nullptr);
}

void render_into(Framebuffer& fb, const Scene& scene, const RenderOptions& options, RenderControl* control,
                 KeptFragments* keep) {
    if (keep && !keep->state_) keep->state_ = std::make_unique<KeptFragments::State>();
    const Viewport& vp = scene.viewport;
    const int width = vp.x + vp.width, height = vp.y + vp.height;
    const bool reuse = fb.width == width && fb.height == height &&
                       fb.color.size() == std::size_t(width) * std::size_t(height) && fb.depth.size() == fb.color.size();
    if (!reuse) fb = make_framebuffer(scene);
    draw(fb, reuse, scene, options, control, keep ? keep->state_.get() : nullptr);
}

void detail::begin_recording(Traced& out, const Scene& scene) {
    const Viewport& vp = scene.viewport;
    Framebuffer& fb = out.image;
    const int width = vp.x + vp.width, height = vp.y + vp.height;
    if (fb.width == width && fb.height == height && fb.color.size() == std::size_t(width) * std::size_t(height) &&
        fb.depth.size() == fb.color.size()) {
        std::fill(fb.color.begin(), fb.color.end(), to_rgba8(scene.clear_color));
        std::fill(fb.depth.begin(), fb.depth.end(), kDepthClear);
    } else {
        fb = make_framebuffer(scene);
    }
    Recording& rec = out.recording;
    rec.method = scene.shading.method;
    rec.shading = scene.shading;
    rec.viewport = scene.viewport;
    rec.lights = scene.lights;
    rec.light_model = scene.light_model;
    rec.material = scene.material;
    rec.modelview = scene_modelview(scene);
    rec.modelview_projection = scene.camera.projection(scene.viewport) * rec.modelview;
    rec.normal_matrix = scene_normal_matrix(scene);
    rec.normalize = scene.normalize;
    rec.moved_vertices.clear();  // by mesh vertex, for the re-derivation of a moved corner
    for (const WindowOverride& o : scene.window_overrides)
        for (std::uint32_t v = 0; v < scene.mesh.vertices.size(); ++v)
            if (scene.mesh.vertices[v].position == o.position) rec.moved_vertices.push_back({v, glm::vec2(o.x, o.y)});
    std::sort(rec.moved_vertices.begin(), rec.moved_vertices.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    rec.clear();  // emptied, the memory kept
}

Result<bool> render_traced_into(Traced& out, const Scene& scene, const TraceFilter& filter, RenderControl* control) {
    begin_recording(out, scene);
    Recording& rec = out.recording;
    Framebuffer& fb = out.image;
    auto fail = [&](InputError e) {
        rec.clear();
        return Result<bool>(std::move(e));
    };
    const Prepared prepared = prepare(scene, 1);
    const bool everything = !filter.polygon && !filter.row && !filter.column;
    std::optional<CountingSink> count;
    if (everything) {
        // Count first (the recording then holds every polygon, scanline and pixel counted).
        count.emplace(scene.mesh);
        Rasterizer counter(scene, prepared, Band{scene.viewport.y, 1, 0});
        if (!counter.run(fb, *count, control)) return fail(InputError{scene.name, "", "cancelled"});
        if (count->bytes() > filter.max_bytes) return fail(detail::over_cap(scene, filter));
        rec.polygon_records().reserve(count->polygons);
        rec.corner_records().reserve(count->corners);
        rec.vertex_records().reserve(count->vertices);
        rec.position_records().reserve(count->positions);
        rec.scanline_records().reserve(count->scanlines);
        rec.pixels.reserve(count->pixels);
    }
    Rasterizer rasterizer(scene, prepared, Band{scene.viewport.y, 1, 0});
    Recorder recorder(rec, filter, scene.mesh, count ? &*count : nullptr);
    if (!rasterizer.run(fb, recorder, control)) return fail(InputError{scene.name, "", "cancelled"});
    if (recorder.stopped()) return fail(detail::over_cap(scene, filter));
    return true;
}

Result<Traced> render_traced(const Scene& scene, const TraceFilter& filter, RenderControl* control) {
    Traced out;
    if (const Result<bool> done = render_traced_into(out, scene, filter, control); !done) return done.error();
    return out;
}

}  // namespace shadestep
