// What the rasterizer hands on, polygon by polygon, scanline by scanline, pixel by pixel: the
// sinks of Rasterizer::run (rasterizer.hpp). None of them computes a step of the deck; each keeps
// (or counts, or drops) what the deck's procedure in render.cpp computed:
//   NullSink      nothing (the image only: the fast path)
//   CountingSink  how big a full recording will be, before it is made
//   Recorder      the recording a trace and the explanations read (trace.hpp)
//   LoggingSink   every struct whole, for the test that a recording re-derives them
//   FragmentSink  the image, and each pixel's last fragment for a relight (KeptFragments)
// Internal header: not part of the public API.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/mesh.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/render.hpp"
#include "shadestep/trace.hpp"

#include "lanes.hpp"
#include "raster_steps.hpp"
#include "rasterizer.hpp"

#include <glm/vec3.hpp>

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadestep::detail {

struct NullSink {
    static constexpr bool enabled = false;  // nothing recorded: the fast path
    static constexpr bool draws = true;     // pixels shaded and written
    void polygon(const PolygonView&) {}
    void scanline(const ScanlineTrace&) {}
    void pixel(int, bool, Rgba8) {}
    bool stopped() const { return false; }
};

// A dry run before a full recording: how many polygons, corners, vertex records, positions,
// scanlines and pixels it will hold, from the same walk over the polygons and rows without
// shading a pixel, so that the recording's arrays are allocated once at their final size (and a
// recording over the memory cap fails before anything is recorded). A full recording shares one
// vertex record per mesh vertex (and one position per mesh position) between the polygons that
// use it: the slots, numbered in order of first use, are handed to the Recorder, which meets the
// vertices in the same order.
struct CountingSink {
    static constexpr bool enabled = false;
    static constexpr bool draws = false;
    explicit CountingSink(const Mesh& mesh)
        : mesh_(mesh), vertex_slot(mesh.vertices.size(), kNone), position_slot(mesh.positions.size(), kNone) {}
    static constexpr std::uint32_t kNone = ~std::uint32_t(0);
    std::size_t polygons = 0, corners = 0, vertices = 0, positions = 0, scanlines = 0, pixels = 0;
    void polygon(const PolygonView& view) {
        ++polygons;
        corners += view.corners.size();
        for (std::uint32_t v : view.corners) {
            if (vertex_slot[v] != kNone) continue;
            vertex_slot[v] = std::uint32_t(vertices++);
            std::uint32_t& p = position_slot[mesh_.vertices[v].position];
            if (p == kNone) p = std::uint32_t(positions++);
        }
    }
    void scanline(const ScanlineTrace& s) {
        ++scanlines;
        pixels += std::size_t(s.x_end - s.x_begin);
    }
    void pixel(int, bool, Rgba8) {}
    bool stopped() const { return false; }
    std::size_t bytes() const {  // as Recorder::account adds them up
        return polygons * sizeof(PolygonRecord) + corners * sizeof(std::uint32_t) + vertices * sizeof(VertexRecord) +
               positions * sizeof(glm::vec3) + scanlines * sizeof(ScanlineRecord) + pixels * sizeof(PixelRecord);
    }

    const Mesh& mesh_;
    std::vector<std::uint32_t> vertex_slot, position_slot;  // per mesh vertex / position, kNone if unused
};

// Records what the filter asks for. A polygon (or scanline) is committed lazily, when the first
// scanline (or pixel) the filter wants arrives, so a one-pixel trace of a big mesh stays small.
// Given the counting pass's slots (a full recording), vertex records are shared between
// polygons; otherwise each committed polygon gets its own.
class Recorder {
public:
    static constexpr bool enabled = true;
    static constexpr bool draws = true;
    Recorder(Recording& r, const TraceFilter& f, const Mesh& mesh, const CountingSink* slots)
        : rec_(r), filter_(f), mesh_(mesh), slots_(slots) {}

    void polygon(const PolygonView& view) {
        pending_polygon_ = view.info;
        pending_corners_.assign(view.corners.begin(), view.corners.end());
        pending_fan_ = view.fan;
        polygon_committed_ = false;
        scanline_wanted_ = false;
        polygon_wanted_ = !filter_.polygon || *filter_.polygon == view.info.source_polygon;
        if (polygon_wanted_ && !filter_.row) commit_polygon();
    }
    void scanline(const ScanlineTrace& s) {
        scanline_committed_ = false;
        scanline_wanted_ = polygon_wanted_ && (!filter_.row || *filter_.row == s.y);
        if (!scanline_wanted_) return;
        assert(s.y >= 0 && s.y <= 0xffff && s.x_begin >= 0 && s.x_end <= 0xffff && "rows and columns of the window");
        pending_scanline_ = ScanlineRecord{std::uint8_t(s.p4.top),   std::uint8_t(s.p4.bottom), std::uint8_t(s.p5.top),
                                           std::uint8_t(s.p5.bottom), std::uint16_t(s.y),        std::uint16_t(s.x_begin),
                                           std::uint16_t(s.x_end),    0};
        if (!filter_.column) commit_scanline();
    }
    // A fragment: its column, whether it passed the depth test, its colour (the rest of its
    // PixelSample is re-derived by explain_pixel).
    void pixel(int x, bool depth_passed, Rgba8 rgba) {
        if (!scanline_wanted_ || (filter_.column && *filter_.column != x)) return;
        commit_scanline();
        rec_.pixels.push_back(PixelRecord{std::uint32_t(rec_.scanline_records().size() - 1), std::uint16_t(x), depth_passed, rgba});
        account(sizeof(PixelRecord));
    }
    bool stopped() const { return stopped_; }

private:
    void commit_polygon();  // sinks.cpp
    void commit_scanline() {
        if (scanline_committed_) return;
        scanline_committed_ = true;
        commit_polygon();
        ScanlineRecord s = pending_scanline_;
        s.first_pixel = std::uint32_t(rec_.pixels.size());
        rec_.scanline_records().push_back(s);
        account(sizeof(ScanlineRecord));
    }
    void account(std::size_t bytes) {
        bytes_ += bytes;
        if (bytes_ > filter_.max_bytes) stopped_ = true;
    }

    Recording& rec_;
    const TraceFilter& filter_;
    const Mesh& mesh_;
    const CountingSink* slots_;
    PolygonTrace pending_polygon_;
    std::vector<std::uint32_t> pending_corners_;
    std::uint32_t pending_fan_ = 0;
    ScanlineRecord pending_scanline_;
    bool polygon_wanted_ = false, polygon_committed_ = false;
    bool scanline_wanted_ = false, scanline_committed_ = false;
    bool stopped_ = false;
    std::size_t bytes_ = 0;
};

// What detail::sink_log keeps: every struct the rasterizer hands its sink, whole.
struct LoggingSink {
    static constexpr bool enabled = true;  // as a Recorder: every attribute at points 4 and 5
    static constexpr bool draws = true;
    detail::SinkLog& log;
    void polygon(const PolygonView& view) {
        log.polygons.push_back({view.info, std::vector<WindowVertex>(view.vertices.begin(), view.vertices.end())});
    }
    void scanline(const ScanlineTrace& s) {
        log.scanlines.push_back(s);
        log.scanlines.back().polygon = std::uint32_t(log.polygons.size() - 1);
        log.scanline_first_pixel.push_back(std::uint32_t(log.pixels.size()));
    }
    void pixel(int x, bool depth_passed, Rgba8 rgba) { log.pixels.push_back({x, depth_passed, rgba}); }
    bool stopped() const { return false; }
};

// One pixel's last fragment, as a relight reads it (relight.cpp).
struct KeptFragment {
    static constexpr std::uint32_t kNone = ~std::uint32_t(0);
    // Gouraud and colour: the mesh vertices at the ends of point 4's edge and point 5's (top,
    // bottom, top, bottom); for a clipped polygon (`clipped` set) its window vertices instead,
    // which a relight makes again by clipping the polygon under the new lights. Flat: vertex[0] the polygon's provoking vertex, or kNone with
    // vertex[1] == 1 for its centroid. Phong: vertex[1] == 0. vertex[0] == vertex[1] == kNone:
    // no fragment (the clear colour).
    std::uint32_t vertex[4] = {kNone, kNone, kNone, kNone};
    // Gouraud and colour: w_top and w_bottom at point 4, at point 5, then w4 and w5 (as floats,
    // as the span applies them). Phong: Np then Pp. Flat at the centroid: its P then N.
    float w[6] = {};
    // A clipped Gouraud or colour polygon: after the render, the index of its entry in
    // KeptFragments::State::clipped; while it draws, its source polygon (and `fan`).
    std::uint32_t clipped = kNone;
    std::uint32_t fan = 0;
    bool empty() const { return vertex[0] == kNone && vertex[1] == kNone; }
};

}  // namespace shadestep::detail

namespace shadestep {
struct KeptFragments::State {
    Scene geometry;  // the scene kept for, lights, light model, material, lighting form, clear colour left out
    int width = 0, height = 0;
    std::vector<detail::KeptFragment> pixels;  // row by row from the bottom, as Framebuffer
    std::vector<std::uint32_t> depth;          // the depth buffer as the render left it
    struct Clipped {                           // a clipped Gouraud or colour polygon that wrote a pixel
        std::uint32_t source = 0, fan = 0;     // the mesh polygon, and its fan triangle (PolygonView::fan)
        bool operator<(const Clipped& o) const { return source != o.source ? source < o.source : fan < o.fan; }
        bool operator==(const Clipped&) const = default;
    };
    std::vector<Clipped> clipped;
    detail::Prepared prepared;                 // the render's positions, normals and lit vertices
    std::vector<glm::vec4> vertex_I;           // a relight's vertex colours (memory reused)
    bool complete = false;                     // a finished render
};
}  // namespace shadestep

namespace shadestep::detail {

// The scene a relight compares with: `scene` without what a relight may change.
Scene relight_geometry(const Scene& scene);
// A keeping render's start: every pixel without a fragment, nothing fits yet.
void begin_keeping(KeptFragments::State& state, const Framebuffer& fb);
// Its end: the depth buffer, the scene's geometry and its prepared vertices kept, the clipped
// polygons the pixels name listed once each (each such pixel's `clipped` made the index of its
// entry); it fits from now on if the render `finished` (was not cancelled).
void finish_keeping(KeptFragments::State& state, const Framebuffer& fb, const Scene& scene, Prepared&& prepared,
                    bool finished);

// The fast path's image, and each written pixel's inputs kept in KeptFragments::State (its band's
// rows only: each band's sink writes rows no other band owns).
struct FragmentSink {
    static constexpr bool enabled = false;  // nothing recorded: the fast path's attributes only
    static constexpr bool draws = true;
    static constexpr bool keeps_fragments = true;
    Method method = Method::gouraud;
    int width = 0;
    KeptFragment* pixels = nullptr;

    void polygon(const PolygonView& view) {
        mesh_vertex_.clear();
        for (const WindowVertex& w : view.vertices) mesh_vertex_.push_back(w.mesh_vertex);
        clipped_ = view.info.clipped;
        source_ = view.info.source_polygon;
        fan_ = view.fan;
        flat_ = KeptFragment{};
        if (method != Method::flat) return;
        if (view.info.flat_source == FlatSource::centroid) {
            flat_.vertex[1] = 1;
            for (int c = 0; c < 3; ++c) {
                flat_.w[c] = view.info.flat_P[c];
                flat_.w[3 + c] = view.info.flat_N[c];
            }
        } else {
            // flat_corner is the mesh polygon's corner; view.corners are the drawn (fan) triangle's.
            const std::uint32_t c = view.info.flat_corner;
            const std::uint32_t i = view.fan == 0 ? c : (c == 0 ? 0 : c - view.fan + 1);
            flat_.vertex[0] = view.corners[i];
            flat_.vertex[1] = 0;
        }
    }
    void scanline(const ScanlineTrace&) {}
    void pixel(int, bool, Rgba8) {}
    bool stopped() const { return false; }

    // After a block of the span is shaded (span_lanes): the lanes written.
    SHADESTEP_LANES_INLINE void fragments(const ScanlineTrace& s, int x0, const SpanBlock& b, const Ints& drawn) {
        KeptFragment* row = pixels + std::size_t(s.y) * std::size_t(width);
        for (int l = 0; l < kLanes; ++l) {
            if (!drawn[l]) continue;
            KeptFragment& k = row[x0 + l];
            switch (method) {
                case Method::flat:
                    k = flat_;
                    break;
                case Method::gouraud:
                case Method::color:
                    if (clipped_) {  // the window vertices, made again by the relight
                        k.vertex[0] = s.p4.top;
                        k.vertex[1] = s.p4.bottom;
                        k.vertex[2] = s.p5.top;
                        k.vertex[3] = s.p5.bottom;
                        k.clipped = source_;
                        k.fan = fan_;
                    } else {
                        k.vertex[0] = mesh_vertex_[s.p4.top];
                        k.vertex[1] = mesh_vertex_[s.p4.bottom];
                        k.vertex[2] = mesh_vertex_[s.p5.top];
                        k.vertex[3] = mesh_vertex_[s.p5.bottom];
                        k.clipped = KeptFragment::kNone;
                    }
                    k.w[0] = float(s.p4.w_top);
                    k.w[1] = float(s.p4.w_bottom);
                    k.w[2] = float(s.p5.w_top);
                    k.w[3] = float(s.p5.w_bottom);
                    k.w[4] = b.w4[l];
                    k.w[5] = b.w5[l];
                    break;
                case Method::phong:  // Np and Pp as shade_block computes them
                    k.vertex[0] = KeptFragment::kNone;
                    k.vertex[1] = 0;
                    for (int c = 0; c < 3; ++c) {
                        k.w[c] = b.w4[l] * s.p4.N[c] + b.w5[l] * s.p5.N[c];
                        k.w[3 + c] = b.w4[l] * s.p4.P[c] + b.w5[l] * s.p5.P[c];
                    }
                    break;
            }
        }
    }

private:
    std::vector<std::uint32_t> mesh_vertex_;  // the polygon's window vertices' mesh vertices
    bool clipped_ = false;
    std::uint32_t source_ = 0, fan_ = 0;
    KeptFragment flat_;
};

}  // namespace shadestep::detail
