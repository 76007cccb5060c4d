// The compact recording re-derives its polygons, window vertices and scanlines on demand (the
// vertex stage, edge_point) instead of storing them: every value it returns must be, bit for bit,
// the one the rasterizer computed and handed its sink while drawing. Checked field by field
// against detail::sink_log (a sink that keeps the full structs) on the deck's triangle, the
// 40x40 Gaussian, a clipped polygon and a scanline-filled quad, in every method.
#include "raster_fixtures.hpp"

#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

using namespace shadestep;
using namespace shadestep::testing;

namespace {

// Bitwise equality (NaN-safe, -0 != +0): "the same numbers", not "close".
template <class T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

#define EXPECT_BITS(a, b) EXPECT_TRUE(same_bits(a, b)) << where << ": " #a

void expect_same_vertex(const WindowVertex& a, const WindowVertex& b, const std::string& where) {
    EXPECT_EQ(a.label, b.label) << where;
    EXPECT_EQ(a.mesh_vertex, b.mesh_vertex) << where;
    EXPECT_BITS(a.x, b.x);
    EXPECT_BITS(a.y, b.y);
    EXPECT_BITS(a.z, b.z);
    EXPECT_BITS(a.q, b.q);
    EXPECT_EQ(a.x_fixed, b.x_fixed) << where;
    EXPECT_EQ(a.y_fixed, b.y_fixed) << where;
    EXPECT_BITS(a.I, b.I);
    EXPECT_BITS(a.N, b.N);
    EXPECT_BITS(a.P, b.P);
}

void expect_same_edge_point(const EdgePoint& a, const EdgePoint& b, const std::string& where) {
    EXPECT_EQ(a.top, b.top) << where;
    EXPECT_EQ(a.bottom, b.bottom) << where;
    EXPECT_BITS(a.x, b.x);
    EXPECT_BITS(a.s_top, b.s_top);
    EXPECT_BITS(a.s_bottom, b.s_bottom);
    EXPECT_BITS(a.w_top, b.w_top);
    EXPECT_BITS(a.w_bottom, b.w_bottom);
    EXPECT_BITS(a.q, b.q);
    EXPECT_BITS(a.z, b.z);
    EXPECT_BITS(a.I, b.I);
    EXPECT_BITS(a.N, b.N);
    EXPECT_BITS(a.P, b.P);
}

// The recording of `scene` against what its rasterizer handed a sink.
void expect_recording_equals_sink(const Scene& scene, const std::string& name) {
    const detail::SinkLog log = detail::sink_log(scene);
    Result<Traced> traced = render_traced(scene);
    ASSERT_TRUE(traced.ok()) << name;
    const Recording& rec = traced->recording;
    ASSERT_GT(log.pixels.size(), 0u) << name;
    ASSERT_EQ(rec.polygon_count(), log.polygons.size()) << name;
    ASSERT_EQ(rec.scanline_count(), log.scanlines.size()) << name;
    ASSERT_EQ(rec.pixel_count(), log.pixels.size()) << name;
    ASSERT_EQ(rec.step_count(), log.polygons.size() + log.scanlines.size() + log.pixels.size()) << name;

    // Polygons: the record and the flat evaluation; their window vertices.
    std::vector<std::vector<WindowVertex>> vertices(rec.polygon_count());
    for (std::uint32_t i = 0; i < rec.polygon_count(); ++i) {
        const std::string where = name + " polygon " + std::to_string(i);
        const PolygonTrace p = rec.polygon(i);
        const PolygonTrace& q = log.polygons[i].info;
        EXPECT_EQ(p.polygon, q.polygon) << where;
        EXPECT_EQ(p.source_polygon, q.source_polygon) << where;
        EXPECT_EQ(p.vertex_count, q.vertex_count) << where;
        EXPECT_EQ(p.zero_area, q.zero_area) << where;
        EXPECT_EQ(p.clipped, q.clipped) << where;
        EXPECT_EQ(p.culled, q.culled) << where;
        EXPECT_EQ(p.nonconvex, q.nonconvex) << where;
        EXPECT_EQ(p.flat_source, q.flat_source) << where;
        EXPECT_EQ(p.flat_corner, q.flat_corner) << where;
        EXPECT_BITS(p.flat_P, q.flat_P);
        EXPECT_BITS(p.flat_N, q.flat_N);
        EXPECT_BITS(p.flat_I, q.flat_I);
        vertices[i] = rec.polygon_vertices(i);
        const std::vector<WindowVertex>& w = log.polygons[i].vertices;
        ASSERT_EQ(vertices[i].size(), w.size()) << where;
        for (std::size_t k = 0; k < w.size(); ++k) expect_same_vertex(vertices[i][k], w[k], where + " vertex " + std::to_string(k));
        EXPECT_EQ(rec.step_of(StepKind::polygon, i), p.step) << where;
        const Step st = rec.step(p.step);
        EXPECT_EQ(st.kind, StepKind::polygon) << where;
        EXPECT_EQ(st.index, i) << where;
    }

    // Scanlines: points 4 and 5 with every weight, I, N, P; the covered columns; their pixels.
    for (std::uint32_t i = 0; i < rec.scanline_count(); ++i) {
        const std::string where = name + " scanline " + std::to_string(i);
        const ScanlineTrace& q = log.scanlines[i];
        const ScanlineTrace s = rec.scanline(i);
        EXPECT_EQ(s.polygon, q.polygon) << where;
        EXPECT_EQ(s.y, q.y) << where;
        EXPECT_EQ(s.x_begin, q.x_begin) << where;
        EXPECT_EQ(s.x_end, q.x_end) << where;
        expect_same_edge_point(s.p4, q.p4, where + " p4");
        expect_same_edge_point(s.p5, q.p5, where + " p5");
        const ScanlineTrace t = rec.scanline(i, vertices[q.polygon]);  // the same with the vertices passed in
        expect_same_edge_point(t.p4, q.p4, where + " p4 (vertices given)");
        EXPECT_EQ(s.first_pixel, log.scanline_first_pixel[i]) << where;
        const std::uint32_t end = i + 1 < log.scanlines.size() ? log.scanline_first_pixel[i + 1] : std::uint32_t(log.pixels.size());
        EXPECT_EQ(s.pixel_count, end - s.first_pixel) << where;
        EXPECT_EQ(rec.step(s.step).kind, StepKind::scanline) << where;
        EXPECT_EQ(rec.step(s.step).index, i) << where;
        EXPECT_EQ(rec.scanline_polygon(i), q.polygon) << where;
    }

    // Pixels: as written, and re-derived (explain_pixel) to the same 8-bit colour; their steps.
    for (std::uint32_t i = 0; i < rec.pixel_count(); ++i) {
        const std::string where = name + " pixel " + std::to_string(i);
        const PixelRecord& r = rec.pixels[i];
        EXPECT_EQ(int(r.x), log.pixels[i].x) << where;
        EXPECT_EQ(r.depth_passed, log.pixels[i].depth_passed) << where;
        EXPECT_EQ(r.rgba, log.pixels[i].rgba) << where;
        if (i % 7 == 0) {
            EXPECT_EQ(explain_pixel(rec, i).sample.rgba, r.rgba) << where;
        }
        const std::size_t step = rec.step_of(StepKind::pixel, i);
        EXPECT_EQ(rec.step(step).kind, StepKind::pixel) << where;
        EXPECT_EQ(rec.step(step).index, i) << where;
    }
    // Every step, in order: polygon, its scanlines, each followed by its pixels.
    std::size_t t = 0;
    std::uint32_t scanline = 0, pixel = 0;
    for (std::uint32_t p = 0; p < log.polygons.size(); ++p) {
        ASSERT_EQ(rec.step(t).kind, StepKind::polygon) << name << " step " << t;
        ++t;
        for (; scanline < log.scanlines.size() && log.scanlines[scanline].polygon == p; ++scanline) {
            ASSERT_EQ(rec.step(t).kind, StepKind::scanline) << name << " step " << t;
            ASSERT_EQ(rec.step(t).index, scanline) << name << " step " << t;
            ++t;
            const std::uint32_t end =
                scanline + 1 < log.scanlines.size() ? log.scanline_first_pixel[scanline + 1] : std::uint32_t(log.pixels.size());
            for (; pixel < end; ++pixel, ++t) {
                ASSERT_EQ(rec.step(t).kind, StepKind::pixel) << name << " step " << t;
                ASSERT_EQ(rec.step(t).index, pixel) << name << " step " << t;
            }
        }
    }
    EXPECT_EQ(t, rec.step_count()) << name;
}

}  // namespace

TEST(Recording, ReDerivedValuesEqualWhatTheRasterizerHandedItsSink) {
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        expect_recording_equals_sink(deck_triangle_scene(m), std::string("deck triangle ") + to_string(m));
        expect_recording_equals_sink(deck_gaussian_scene(40, NormalOption::deck_vertex, m),
                                     std::string("Gaussian 40x40 ") + to_string(m));
    }
    // Flat shading's other evaluation points, the deck's literal screen-linear interpolation,
    // the deck shader's lighting, GL_NORMALIZE.
    Scene g = deck_gaussian_scene(40, NormalOption::deck_face, Method::flat);
    g.shading.flat_vertex = FlatVertex::centroid;
    expect_recording_equals_sink(g, "Gaussian 40x40 flat centroid");
    g.shading.flat_vertex = FlatVertex::first;
    expect_recording_equals_sink(g, "Gaussian 40x40 flat first");
    g = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::phong);
    g.shading.interpolation = Interpolation::screen_linear;
    g.shading.lighting = LightingForm::deck_shader;
    expect_recording_equals_sink(g, "Gaussian 40x40 phong screen-linear deck shader");
    g = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    g.normalize = true;
    expect_recording_equals_sink(g, "Gaussian 40x40 gouraud GL_NORMALIZE");
}

TEST(Recording, ReDerivedClippedAndScanlineFilledPolygonsEqualTheSinks) {
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        // A vertex behind the eye: clipping makes new vertices (label 0).
        Scene s = pixel_scene(40, 40, m);
        s.camera.perspective = true;
        s.camera.fovy = 60;
        s.camera.near_val = 0.5f;
        s.camera.far_val = 50;
        add_polygon(s.mesh, {{-1, -1, -3}, {1, -1, -3}, {0, 1, 2}});
        add_polygon(s.mesh, {{-3, -2, -4}, {2, -2, -4}, {3, 2, -6}, {0, 3, -5}, {-2, 2, -4}});  // a pentagon, fan split
        expect_recording_equals_sink(s, std::string("clipped ") + to_string(m));
        // The deck's scanline fill of a whole polygon (and of a bent one, drawn as its fan).
        Scene q = pixel_scene(32, 32, m);
        add_polygon(q.mesh, {{2, 2, 0}, {30, 4, 0}, {28, 30, 0}, {4, 26, 0}},
                    {{0, 0, 1}, {0.9f, 0, 0.3f}, {0, 0, 1}, {-0.9f, 0, 0.3f}});
        add_polygon(q.mesh, {{1, 1, 0.1f}, {20, 2, 0.1f}, {8, 8, 0.1f}, {3, 20, 0.1f}});  // not convex
        q.shading.polygon_fill = PolygonFill::scanline;
        expect_recording_equals_sink(q, std::string("scanline fill ") + to_string(m));
    }
}

TEST(Recording, FilteredRecordingsReDeriveTheSameValues) {
    // A one-polygon and a one-pixel trace hold their own vertex records (no counting pass): the
    // values must be those of the full recording.
    const Scene s = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::phong);
    Result<Traced> full = render_traced(s);
    ASSERT_TRUE(full.ok());
    TraceFilter one;
    one.polygon = 1500;
    Result<Traced> part = render_traced(s, one);
    ASSERT_TRUE(part.ok());
    const Recording &a = full->recording, &b = part->recording;
    ASSERT_GE(b.polygon_count(), 1u);
    std::uint32_t in_full = 0;
    while (in_full < a.polygon_count() && a.source_polygon(in_full) != 1500) ++in_full;
    ASSERT_LT(in_full, a.polygon_count());
    const std::vector<WindowVertex> va = a.polygon_vertices(in_full), vb = b.polygon_vertices(0);
    ASSERT_EQ(va.size(), vb.size());
    for (std::size_t k = 0; k < va.size(); ++k) expect_same_vertex(va[k], vb[k], "polygon 1500 vertex " + std::to_string(k));
    const PolygonTrace pa = a.polygon(in_full), pb = b.polygon(0);
    EXPECT_EQ(pa.polygon, pb.polygon);
    EXPECT_EQ(pa.source_polygon, pb.source_polygon);
    EXPECT_EQ(pb.step, 0u);
    ASSERT_EQ(b.scanline_count(), pa.scanline_count);
    for (std::uint32_t i = 0; i < b.scanline_count(); ++i) {
        const ScanlineTrace sa = a.scanline(pa.first_scanline + i), sb = b.scanline(i);
        expect_same_edge_point(sa.p4, sb.p4, "scanline " + std::to_string(i));
        expect_same_edge_point(sa.p5, sb.p5, "scanline " + std::to_string(i));
    }
    // Less memory than the full recording by far.
    EXPECT_LT(b.bytes() * 50, a.bytes());
}
