// The rasterizer's parts that render.cpp (the deck's procedure), sliced_render.cpp (the same in
// slices) and sinks.cpp (the sink log) share: what is prepared once per render, which rows a
// thread owns, and the Rasterizer that walks the polygons. Its methods are defined in render.cpp
// and compiled there for each sink of sinks.hpp.
// Internal header: not part of the public API.
#pragma once

#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/trace.hpp"

#include "lanes.hpp"
#include "raster_steps.hpp"
#include "vertex_stage.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <algorithm>
#include <string>
#include <thread>
#include <vector>

namespace shadestep::detail {

// Run f(begin, end) over [0, n) cut into `threads` contiguous ranges, the first on this thread.
// A range is at least 16384 items long: starting a thread costs more than a shorter one saves.
template <class F>
void parallel_ranges(std::size_t n, int threads, F f) {
    const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(threads), n / 16384 + 1));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < parts; ++t) pool.emplace_back([&f, n, parts, t] { f(n * t / parts, n * (t + 1) / parts); });
    f(0, n / parts);
    for (std::thread& th : pool) th.join();
}

// Everything the polygons share, read-only while they are drawn (by one thread or several).
struct Prepared {
    static constexpr std::uint32_t kUnlit = ~std::uint32_t(0);
    ShadeContext ctx;
    std::vector<PositionData> positions;
    std::vector<VertexData> vertices;
    // Gouraud and flat: per vertex, the vertex whose lighting it takes (itself: evaluated here;
    // kUnlit: its colour is never read). Empty for the other methods.
    std::vector<std::uint32_t> lit_from;
};

// The scene's lighting state and shading options, as the rasterizer reads them (the lights by
// reference: `scene` must outlive it).
ShadeContext shade_context(const Scene& scene);
// Positions, normals and which vertices are lit: what a change of the lights leaves alone.
Prepared prepare_geometry(const Scene& scene, int threads);
// Step 2 of the deck's Gouraud procedure, the model at each vertex: I(i) = the colour of vertex
// i under ctx's lights, for every vertex `geometry` lights (a repeat takes its first's result).
template <class Colour>
void light_vertices(const Prepared& geometry, const ShadeContext& ctx, int threads, Colour I) {
    const std::vector<std::uint32_t>& from = geometry.lit_from;
    parallel_ranges(from.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            if (from[i] == i) {
                const VertexData& d = geometry.vertices[i];
                I(i) = illuminate(ctx.lighting, geometry.positions[d.position].P, d.N);
            }
    });
    parallel_ranges(from.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            if (from[i] != i && from[i] != Prepared::kUnlit) I(i) = I(from[i]);
    });
}
// prepare_geometry, then light_vertices into the vertices' I.
Prepared prepare(const Scene& scene, int threads);

// Which rows a rasterizer fills: blocks of kBandRows rows dealt round-robin to `count` threads
// (band `index` owns the blocks index, index + count, ...), so that a surface filling only part
// of the window still keeps every thread busy. One band (count 1) owns every row.
struct Band {
    static constexpr int kBandRows = 16;
    int origin = 0;  // the viewport's first row
    int count = 1, index = 0;
    bool owns(std::int64_t row) const { return ((row - origin) / kBandRows) % count == index; }
    // The first owned row at or after `row` (row >= origin).
    std::int64_t next_owned(std::int64_t row) const {
        const std::int64_t block = (row - origin) / kBandRows;
        const std::int64_t skip = (index - block % count + count) % count;
        return skip == 0 ? row : origin + (block + skip) * kBandRows;
    }
};

// A polygon edge that a scanline can cross: rows with y_lo <= yc < y_hi (snapped, fixed point).
struct ActiveEdge {
    std::int64_t y_lo = 0, y_hi = 0;
    std::uint16_t top = 0, bottom = 0;  // its ends, as indices into the polygon's window vertices
    bool left = false;                  // point 4's edge (else point 5's)
    bool covers(std::int64_t yc) const { return yc >= y_lo && yc < y_hi; }
};

// The deck's procedure over the polygons of one scene (render.cpp), handing what it computes to
// a sink (sinks.hpp).
class Rasterizer {
public:
    Rasterizer(const Scene& scene, const Prepared& prepared, Band band)
        : scene_(scene), ctx_(prepared.ctx), positions_(prepared.positions), vertices_(prepared.vertices), band_(band) {
#if SHADESTEP_SPAN_AVX2
        avx2_ = __builtin_cpu_supports("avx2");
#endif
    }

    // Returns false when cancelled through `control`. Only band 0 reports progress.
    template <class Sink>
    bool run(Framebuffer& fb, Sink& sink, RenderControl* control) {
        return run_range(fb, sink, control, 0, scene_.mesh.polygons.size());
    }
    // The source polygons [begin, end) only: a render in slices (SlicedRender) calls it with
    // consecutive ranges on the same rasterizer and sink, which is the same as one run().
    template <class Sink>
    bool run_range(Framebuffer& fb, Sink& sink, RenderControl* control, std::size_t begin, std::size_t end);

private:
    template <class Sink>
    void draw_polygon(std::uint32_t source, std::span<const std::uint32_t> corners, std::span<const std::uint32_t> order,
                      std::uint32_t fan, Framebuffer& fb, Sink& sink);
    template <class Sink>
    void scan_convex(std::uint32_t polygon, std::span<const std::uint16_t> idx, bool ccw, const glm::vec4& flat_I,
                     Framebuffer& fb, Sink& sink);
    template <class Sink>
    void span(const ScanlineTrace& s, const Uints& flat_rgba, int width, Rgba8* color_row, std::uint32_t* depth_row,
              Sink& sink);
#if SHADESTEP_SPAN_AVX2
    template <class Sink>
    [[gnu::target("avx2")]] void span_avx2(const ScanlineTrace& s, const Uints& flat_rgba, int width, Rgba8* color_row,
                                           std::uint32_t* depth_row, Sink& sink);
#endif
    bool touches_band() const;

    const Scene& scene_;
    const ShadeContext& ctx_;
    const std::vector<PositionData>& positions_;
    const std::vector<VertexData>& vertices_;
    Band band_;
#if SHADESTEP_SPAN_AVX2
    bool avx2_ = false;  // the span loop's AVX2 build can run here
#endif
    std::uint32_t polygon_counter_ = 0;
    // Buffers reused across polygons: no allocation per polygon once warmed up.
    PolygonAssembler assembler_;
    std::vector<WindowVertex>& window_ = assembler_.window;
    std::vector<std::uint16_t> index_;
    std::vector<ActiveEdge> edges_;
    std::vector<std::uint32_t> corner_order_;
    std::vector<std::uint32_t> corner_vertex_;
};

// The window's framebuffer, cleared to the scene's clear colour.
Framebuffer make_framebuffer(const Scene& scene);
// render_traced_into's start: `out`'s image cleared (its memory kept when it has the size) and
// its recording emptied, with the scene's state written in.
void begin_recording(Traced& out, const Scene& scene);
// The error of a recording that would pass its cap.
InputError over_cap(const Scene& scene, const TraceFilter& filter);

}  // namespace shadestep::detail
