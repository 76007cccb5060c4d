// The scanline rasterizer: the deck's two interpolation steps, OpenGL's coverage rules, and the
// recording that mirrors them.
#include "raster_fixtures.hpp"

#include "shadestep/render.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

using namespace shadestep;
using shadestep::testing::add_polygon;
using shadestep::testing::pixel_scene;
using shadestep::testing::random_grid_mesh;

namespace {

Traced trace_all(const Scene& s) {
    Result<Traced> r = render_traced(s);
    EXPECT_TRUE(r.ok());
    return std::move(r).value();
}

// Coverage as an ASCII mask, top row first (as one would draw it), '#' = drawn.
std::string mask(const Framebuffer& fb, Rgba8 clear) {
    std::string out;
    for (int y = fb.height - 1; y >= 0; --y) {
        for (int x = 0; x < fb.width; ++x) out += fb.at(x, y) == clear ? '.' : '#';
        out += '\n';
    }
    return out;
}

bool finite(const glm::vec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

TEST(Raster, FillRuleSquare) {
    // GL-FACTS: a square spanning 1.5..4.5 covers pixels 1..3 in x and y: centres on the left and
    // bottom edges are drawn, on the right and top edges are not; the shared diagonal once.
    Scene s = pixel_scene(6, 6, Method::color);
    add_polygon(s.mesh, {{1.5f, 1.5f, 0}, {4.5f, 1.5f, 0}, {4.5f, 4.5f, 0}});
    add_polygon(s.mesh, {{1.5f, 1.5f, 0}, {4.5f, 4.5f, 0}, {1.5f, 4.5f, 0}});
    const Traced t = trace_all(s);
    EXPECT_EQ(mask(t.image, Rgba8{}),
              "......\n"
              "......\n"
              ".###..\n"
              ".###..\n"
              ".###..\n"
              "......\n");
    EXPECT_EQ(t.recording.pixels.size(), 9u);  // the diagonal's centres (2.5,2.5)... drawn once
}

TEST(Raster, SmallTriangleMask) {
    // A 6x4 triangle: (0.5,0.5) (5.5,0.5) (0.5,3.5). Rows at 0.5, 1.5, 2.5: the hypotenuse
    // x = 5.5 - (y - 0.5) * 5/3 gives right crossings 5.5, 3.83, 2.17 (exclusive), left edge x = 0.5
    // (inclusive): 5, 4 and 2 pixels; the row at 3.5 only touches the top vertex and is out.
    Scene s = pixel_scene(6, 4, Method::color);
    add_polygon(s.mesh, {{0.5f, 0.5f, 0}, {5.5f, 0.5f, 0}, {0.5f, 3.5f, 0}});
    EXPECT_EQ(mask(render(s), Rgba8{}),
              "......\n"
              "##....\n"
              "####..\n"
              "#####.\n");
}

TEST(Raster, DeckFormulasByHand) {
    // The deck's figure: 1 at the top, 2 at the bottom, 3 on the right. Method `color` makes I the
    // object position, and z carries a third value: I1.b = 0.2, I2.b = 0.8, I3.b = 0.5.
    Scene s = pixel_scene(12, 10, Method::color);
    add_polygon(s.mesh, {{2, 9, 0.2f}, {4, 1, 0.8f}, {9, 6, 0.5f}});
    TraceFilter f;
    f.row = 3;  // scanline y = 3.5
    Result<Traced> r = render_traced(s, f);
    ASSERT_TRUE(r.ok());
    const Recording& rec = r->recording;
    ASSERT_EQ(rec.scanline_count(), 1u);
    const ScanlineTrace& sl = rec.scanline(0);
    const auto v = rec.polygon_vertices(0);
    // Point 4 on edge 1-2: w1 = (y4 - y2)/(y1 - y2) = (3.5 - 1)/(9 - 1) = 0.3125, w2 = 0.6875.
    EXPECT_EQ(v[sl.p4.top].label, 1);
    EXPECT_EQ(v[sl.p4.bottom].label, 2);
    EXPECT_NEAR(sl.p4.s_top, 0.3125, 1e-6);  // window y is float, as in OpenGL
    EXPECT_NEAR(sl.p4.s_bottom, 0.6875, 1e-6);
    EXPECT_NEAR(sl.p4.x, 0.3125 * 2 + 0.6875 * 4, 1e-6);               // x4 = 3.375
    EXPECT_NEAR(sl.p4.I.b, 0.3125 * 0.2 + 0.6875 * 0.8, 1e-6);         // I4 = 0.6125
    // Point 5 on edge 2-3 (3 is its top): w3 = (3.5 - 1)/(6 - 1) = 0.5.
    EXPECT_EQ(v[sl.p5.top].label, 3);
    EXPECT_EQ(v[sl.p5.bottom].label, 2);
    EXPECT_NEAR(sl.p5.x, 6.5, 1e-6);                                     // x5 = 0.5*9 + 0.5*4
    EXPECT_NEAR(sl.p5.I.b, 0.65, 1e-6);                                  // I5 = 0.5*0.5 + 0.5*0.8
    // Covered: centres 3.5, 4.5, 5.5 (x4 = 3.375 <= xc < x5 = 6.5; 6.5 itself is on the right edge: out).
    EXPECT_EQ(sl.x_begin, 3);
    EXPECT_EQ(sl.x_end, 6);
    // Pixel p = (5, 3): Ip = (x5 - xp)/(x5 - x4) I4 + (xp - x4)/(x5 - x4) I5 = 0.32 I4 + 0.68 I5.
    const std::vector<std::size_t> steps = rec.steps_at_pixel(5, 3);
    ASSERT_EQ(steps.size(), 1u);
    const PixelTrace p = explain_pixel(rec, rec.step(steps[0]).index);
    EXPECT_NEAR(p.sample.w4, 0.32, 1e-6);  // window x is computed in float, as OpenGL does
    EXPECT_NEAR(p.sample.w5, 0.68, 1e-6);
    EXPECT_NEAR(p.sample.I.b, 0.32 * 0.6125 + 0.68 * 0.65, 1e-6);       // 0.638
    EXPECT_NEAR(p.sample.I.r, 5.5, 1e-5);                                // I = position: x
    EXPECT_EQ(p.sample.rgba.b, unorm8(0.638f));                          // 162.69 -> 163
    EXPECT_EQ(p.sample.rgba.b, 163);
}

TEST(Raster, ScanlineEqualsBarycentric) {
    // For seeded random triangles, Gouraud's two-step interpolation at each covered pixel equals
    // the direct barycentric interpolation of the vertex colours at the pixel centre.
    std::mt19937 rng(20231120);
    std::uniform_real_distribution<float> coord(-4.0f, 68.0f), unit(-1.0f, 1.0f);
    int pixels = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Scene s = pixel_scene(64, 64, Method::gouraud);
        s.lights[0].position = {0.3f, 0.5f, 1.0f, 0.0f};
        s.material.specular = {1, 1, 1, 1};
        s.material.shininess = 10;
        std::vector<glm::vec3> c, n;
        for (int k = 0; k < 3; ++k) {
            c.push_back({coord(rng), coord(rng), unit(rng) * 0.9f});
            n.push_back(glm::normalize(glm::vec3(unit(rng), unit(rng), 1.0f)));
        }
        add_polygon(s.mesh, c, n);
        const Traced t = trace_all(s);
        const Recording& rec = t.recording;
        if ((rec.polygon_count() == 0) || rec.polygon(0).zero_area || rec.polygon(0).culled) continue;
        // A triangle partly off-screen is clipped to a polygon; the colour is one linear function over
        // it, so any three of its corners define it: take the widest triple.
        const auto all = rec.polygon_vertices(0);
        std::array<std::size_t, 3> best{0, 1, 2};
        double best_area = 0;
        for (std::size_t a = 0; a < all.size(); ++a)
            for (std::size_t b = a + 1; b < all.size(); ++b)
                for (std::size_t k = b + 1; k < all.size(); ++k) {
                    const double ar = std::abs((all[b].x - all[a].x) * (all[k].y - all[a].y) - (all[k].x - all[a].x) * (all[b].y - all[a].y));
                    if (ar > best_area) best_area = ar, best = {a, b, k};
                }
        const WindowVertex v[3] = {all[best[0]], all[best[1]], all[best[2]]};
        const double x0 = v[0].x, y0 = v[0].y, x1 = v[1].x, y1 = v[1].y, x2 = v[2].x, y2 = v[2].y;
        const double area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
        for (std::uint32_t i = 0; i < rec.pixels.size(); ++i) {
            const PixelTrace p = explain_pixel(rec, i);
            const double px = p.xp, py = p.yp;
            const double b0 = ((x1 - px) * (y2 - py) - (x2 - px) * (y1 - py)) / area;
            const double b1 = ((x2 - px) * (y0 - py) - (x0 - px) * (y2 - py)) / area;
            const double b2 = 1.0 - b0 - b1;
            for (int ch = 0; ch < 3; ++ch) {
                const double expect = b0 * v[0].I[ch] + b1 * v[1].I[ch] + b2 * v[2].I[ch];
                ASSERT_NEAR(p.sample.I[ch], expect, 1e-5) << "trial " << trial << " pixel " << p.sample.x << "," << p.sample.y;
            }
            ++pixels;
        }
    }
    EXPECT_GT(pixels, 20000);
}

TEST(Raster, RandomMeshesAreWatertight) {
    // Every pixel of a mesh that tiles the viewport is drawn exactly once: shared edges neither
    // double nor drop a pixel, vertices on pixel centres included.
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        Scene s = pixel_scene(97, 61, Method::color);
        s.mesh = random_grid_mesh(rng, 97, 61, 11, 7);
        const Traced t = trace_all(s);
        std::vector<int> count(std::size_t(97 * 61), 0);
        for (const PixelRecord& p : t.recording.pixels) ++count[t.image.index(p.x, t.recording.scanline_row(p.scanline))];
        for (int y = 0; y < 61; ++y)
            for (int x = 0; x < 97; ++x) ASSERT_EQ(count[t.image.index(x, y)], 1) << "trial " << trial << " pixel " << x << "," << y;
    }
}

TEST(Raster, TracedEqualsUntraced) {
    std::mt19937 rng(11);
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        Scene s = pixel_scene(80, 60, m);
        s.mesh = random_grid_mesh(rng, 80, 60, 9, 6);
        s.material.specular = {1, 1, 1, 1};
        s.material.shininess = 30;
        s.lights[0].position = {20, 30, 40, 1};
        s.light_model.local_viewer = true;
        const Framebuffer fast = render(s);
        const Traced traced = trace_all(s);
        EXPECT_EQ(fast.color, traced.image.color) << to_string(m);
        EXPECT_EQ(fast.depth, traced.image.depth) << to_string(m);
        // And every recorded pixel re-derives to exactly what was written.
        for (std::uint32_t i = 0; i < traced.recording.pixels.size(); ++i) {
            const PixelTrace p = explain_pixel(traced.recording, i);
            ASSERT_EQ(p.sample.rgba, traced.recording.pixels[i].rgba);
            ASSERT_EQ(p.sample.rgba, traced.image.at(p.sample.x, p.sample.y));
        }
    }
}

TEST(Raster, RecordingIntoAReusedTracedEqualsAFreshOne) {
    // render_traced_into keeps the arrays' memory: a second recording (of another scene, another
    // window size first) must hold exactly what a fresh render_traced holds. The width 83 is not a
    // multiple of the span loop's block, so the blocks at the rows' right end are exercised too.
    std::mt19937 rng(5);
    Traced reused;
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        Scene other = pixel_scene(40, 30, m);
        other.mesh = random_grid_mesh(rng, 40, 30, 5, 4);
        ASSERT_TRUE(render_traced_into(reused, other).ok());
        Scene s = pixel_scene(83, 61, m);
        s.mesh = random_grid_mesh(rng, 83, 61, 9, 7);
        s.material.specular = {1, 1, 1, 1};
        s.material.shininess = 30;
        for (int pass = 0; pass < 2; ++pass) {  // from the other scene's arrays, then from its own
            ASSERT_TRUE(render_traced_into(reused, s).ok()) << to_string(m);
            const Traced fresh = trace_all(s);
            EXPECT_EQ(reused.image.color, fresh.image.color) << to_string(m);
            EXPECT_EQ(reused.image.depth, fresh.image.depth) << to_string(m);
            EXPECT_EQ(reused.image.color, render(s).color) << to_string(m);
            const Recording &a = reused.recording, &b = fresh.recording;
            ASSERT_EQ(a.polygon_count(), b.polygon_count());
            ASSERT_EQ(a.bytes() > 0, b.bytes() > 0);
            ASSERT_EQ(a.vertex_records().size(), b.vertex_records().size());
            ASSERT_EQ(a.corner_records().size(), b.corner_records().size());
            ASSERT_EQ(a.position_records().size(), b.position_records().size());
            ASSERT_EQ(a.scanline_count(), b.scanline_count());
            ASSERT_EQ(a.pixels.size(), b.pixels.size());
            ASSERT_EQ(a.step_count(), b.step_count());
            for (std::size_t i = 0; i < a.pixels.size(); ++i) {
                ASSERT_EQ(a.pixels[i].scanline, b.pixels[i].scanline);
                ASSERT_EQ(a.pixels[i].x, b.pixels[i].x);
                ASSERT_EQ(a.pixels[i].depth_passed, b.pixels[i].depth_passed);
                ASSERT_EQ(a.pixels[i].rgba, b.pixels[i].rgba);
            }
            for (std::uint32_t i = 0; i < a.scanline_count(); ++i) {
                ASSERT_EQ(a.scanline_row(i), b.scanline_row(i));
                ASSERT_EQ(a.scanline(i).x_begin, b.scanline(i).x_begin);
                ASSERT_EQ(a.scanline(i).x_end, b.scanline(i).x_end);
                ASSERT_EQ(a.scanline(i).p4.x, b.scanline(i).p4.x);
                ASSERT_EQ(a.scanline(i).p5.I, b.scanline(i).p5.I);
            }
            for (std::size_t i = 0; i < a.step_count(); ++i) {
                ASSERT_EQ(a.step(i).kind, b.step(i).kind);
                ASSERT_EQ(a.step(i).index, b.step(i).index);
            }
        }
    }
    // Over the cap: the error, and an empty recording (nothing partial).
    Scene big = pixel_scene(200, 200, Method::gouraud);
    add_polygon(big.mesh, {{0, 0, 0}, {200, 0, 0}, {200, 200, 0}, {0, 200, 0}});
    TraceFilter f;
    f.max_bytes = 10000;
    const Result<bool> done = render_traced_into(reused, big, f);
    ASSERT_FALSE(done.ok());
    EXPECT_NE(done.error().reason.find("MiB"), std::string::npos);
    EXPECT_TRUE(reused.recording.pixels.empty());
    EXPECT_TRUE(reused.recording.empty());
}

TEST(Raster, AFullRecordingIsSizedExactlyByItsCountingPass) {
    // The counting pass walks exactly what the recording records (sub-pixel triangles between
    // two pixel rows included): every array is allocated once at its final size.
    std::mt19937 rng(9);
    Scene s = pixel_scene(64, 48, Method::gouraud);
    s.mesh = random_grid_mesh(rng, 64, 48, 40, 30);  // cells of about 1.6 x 1.6 pixels
    add_polygon(s.mesh, {{10.1f, 10.6f, 0}, {11.9f, 10.6f, 0}, {11.0f, 11.4f, 0}});  // between rows 10 and 11
    const Traced t = trace_all(s);
    const Recording& r = t.recording;
    EXPECT_EQ(r.polygon_records().capacity(), r.polygon_count());
    EXPECT_EQ(r.corner_records().capacity(), r.corner_records().size());
    EXPECT_EQ(r.vertex_records().capacity(), r.vertex_records().size());
    EXPECT_EQ(r.position_records().capacity(), r.position_records().size());
    EXPECT_EQ(r.scanline_records().capacity(), r.scanline_count());
    EXPECT_EQ(r.pixels.capacity(), r.pixels.size());
    // Shared vertex records: one per mesh vertex used, one position per mesh position used.
    EXPECT_EQ(r.vertex_records().size(), s.mesh.vertices.size());
    EXPECT_EQ(r.position_records().size(), s.mesh.positions.size());
    EXPECT_EQ(r.bytes(), r.polygon_count() * sizeof(PolygonRecord) + r.corner_records().size() * 4 +
                             r.vertex_records().size() * sizeof(VertexRecord) + r.position_records().size() * 12 +
                             r.scanline_count() * sizeof(ScanlineRecord) + r.pixels.size() * sizeof(PixelRecord) +
                             r.lights.capacity() * sizeof(Light));
    EXPECT_EQ(r.polygon_count(), s.mesh.polygons.size());  // every triangle, drawn or not
}

TEST(Raster, StepsAreOrderedAndIndexable) {
    Scene s = pixel_scene(16, 12, Method::gouraud);
    add_polygon(s.mesh, {{1, 1, 0}, {15, 2, 0}, {7, 11, 0}});
    add_polygon(s.mesh, {{0, 0, 0.5f}, {5, 0, 0.5f}, {0, 5, 0.5f}});
    const Traced t = trace_all(s);
    const Recording& r = t.recording;
    ASSERT_EQ(r.polygon_count(), 2u);
    ASSERT_EQ(r.step(0).kind, StepKind::polygon);
    for (std::uint32_t i = 0; i < r.pixels.size(); ++i) {
        const std::size_t step = r.step_of(StepKind::pixel, i);
        ASSERT_EQ(r.step(step).kind, StepKind::pixel);
        ASSERT_EQ(r.step(step).index, i);
    }
    for (std::uint32_t i = 0; i < r.scanline_count(); ++i) ASSERT_EQ(r.step(r.step_of(StepKind::scanline, i)).index, i);
    EXPECT_EQ(r.step_count(), r.polygon_count() + r.scanline_count() + r.pixels.size());
    // Pixel (2,1) lies in both triangles: two steps, in drawing order.
    EXPECT_EQ(r.steps_at_pixel(2, 1).size(), 2u);
}

TEST(Raster, DepthTestLess) {
    // Two overlapping squares; the second is nearer (smaller window z) and wins; an equal-depth
    // third loses to the first (GL_LESS, not GL_LEQUAL).
    Scene s = pixel_scene(8, 8, Method::color);
    s.depth_test = true;
    // glOrtho(.., -1, 1): window z = (1 - z_obj)/2, so a larger object z is nearer.
    add_polygon(s.mesh, {{0, 0, 0.0f}, {8, 0, 0.0f}, {8, 8, 0.0f}, {0, 8, 0.0f}});   // z_w 0.5, blue 0
    add_polygon(s.mesh, {{0, 0, 0.5f}, {4, 0, 0.5f}, {4, 4, 0.5f}, {0, 4, 0.5f}});   // nearer, blue 0.5
    add_polygon(s.mesh, {{4, 4, 0.0f}, {8, 4, 0.0f}, {8, 8, 0.0f}, {4, 8, 0.0f}});   // equal depth to the first
    TraceFilter f;
    f.row = 6;
    f.column = 6;
    Result<Traced> r = render_traced(s, f);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->image.at(1, 1).b, unorm8(0.5f));
    EXPECT_EQ(r->image.at(6, 1).b, 0);
    ASSERT_EQ(r->recording.pixels.size(), 2u);  // (6,6): from the first and from the third
    EXPECT_TRUE(r->recording.pixels[0].depth_passed);
    EXPECT_FALSE(r->recording.pixels[1].depth_passed);
    EXPECT_EQ(explain_pixel(r->recording, 1).sample.depth, depth24(0.5));
}

TEST(Raster, HorizontalEdgesAndDegenerates) {
    // y1 = y2 (where the deck's formula would divide by zero), a zero-area triangle, a sub-pixel
    // triangle, a zero normal and cancelling normals: never a NaN, never a crash.
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        Scene s = pixel_scene(20, 20, m);
        s.material.specular = {1, 1, 1, 1};
        s.material.shininess = 5;
        add_polygon(s.mesh, {{2, 2, 0}, {18, 2, 0}, {10, 15, 0}});                                   // flat bottom
        add_polygon(s.mesh, {{2, 18, 0}, {10, 5, 0}, {18, 18, 0}});                                  // flat top
        add_polygon(s.mesh, {{1, 1, 0}, {5, 5, 0}, {9, 9, 0}});                                      // zero area
        add_polygon(s.mesh, {{3.4f, 3.4f, 0}, {3.6f, 3.45f, 0}, {3.5f, 3.6f, 0}});                   // sub-pixel, covers (3,3)
        add_polygon(s.mesh, {{5, 5, 0}, {15, 6, 0}, {9, 12, 0}}, {{0, 0, 0}, {0, 0, 1}, {0, 0, -1}});  // zero and opposite normals
        const Traced t = trace_all(s);
        const Recording& r = t.recording;
        EXPECT_TRUE(r.polygon(2).zero_area);
        EXPECT_EQ(r.polygon(2).scanline_count, 0u);
        for (std::uint32_t si = 0; si < r.scanline_count(); ++si) {
            const ScanlineTrace sl = r.scanline(si);
            ASSERT_TRUE(std::isfinite(sl.p4.x) && std::isfinite(sl.p5.x));
            ASSERT_TRUE(finite(sl.p4.I) && finite(sl.p5.I) && finite(sl.p4.N) && finite(sl.p5.N));
        }
        for (std::uint32_t i = 0; i < r.pixels.size(); ++i) {
            const PixelTrace p = explain_pixel(r, i);
            ASSERT_TRUE(finite(p.sample.color)) << to_string(m);
            ASSERT_TRUE(finite(p.Np));
        }
        // The sub-pixel triangle contains the centre (3.5, 3.5) and draws exactly that pixel.
        EXPECT_EQ(r.polygon(3).scanline_count, 1u);
        EXPECT_EQ(r.scanline(r.polygon(3).first_scanline).pixel_count, 1u);
    }
}

TEST(Raster, VerticesBehindTheEyeAreClipped) {
    // gluPerspective camera; one vertex behind the eye (z > 0 in eye space). The near plane (and
    // then the side planes) cut the triangle into a polygon: no NaN, and the visible part is drawn.
    Scene s = pixel_scene(40, 40, Method::gouraud);
    s.camera.perspective = true;
    s.camera.fovy = 60;
    s.camera.near_val = 0.5f;
    s.camera.far_val = 50;
    add_polygon(s.mesh, {{-1, -1, -3}, {1, -1, -3}, {0, 1, 2}});
    const Traced t = trace_all(s);
    const Recording& r = t.recording;
    ASSERT_EQ(r.polygon_count(), 1u);
    EXPECT_TRUE(r.polygon(0).clipped);
    EXPECT_GE(r.polygon(0).vertex_count, 4u);
    EXPECT_GT(r.pixels.size(), 100u);
    int made_by_clipping = 0;
    for (const WindowVertex& v : r.polygon_vertices(0)) {
        EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
        EXPECT_GE(v.x, -0.01);  // clipped to the view volume: inside the viewport
        EXPECT_LE(v.x, 40.01);
        made_by_clipping += v.label == 0;
    }
    EXPECT_GE(made_by_clipping, 2);
}

TEST(Raster, PerspectiveCorrectVersusScreenLinear) {
    // A floor quad receding from the camera, blue = object z. Perspective-correct interpolation gives
    // the z of the 3D point seen through the pixel; screen-linear (the deck taken literally) does not.
    Scene s = pixel_scene(64, 64, Method::color);
    s.camera.perspective = true;
    s.camera.fovy = 90;
    s.camera.near_val = 0.1f;
    s.camera.far_val = 100;
    // Floor y = -1 from z = -1 to z = -9, colours b = -z/10 in [0.1, 0.9].
    s.mesh = Mesh{};
    add_polygon(s.mesh, {{-4, -1, -1}, {4, -1, -1}, {4, -1, -9}});
    add_polygon(s.mesh, {{-4, -1, -1}, {4, -1, -9}, {-4, -1, -9}});
    TraceFilter row;
    row.row = 20;
    row.column = 32;
    s.shading.interpolation = Interpolation::perspective;
    Result<Traced> persp = render_traced(s, row);
    s.shading.interpolation = Interpolation::screen_linear;
    Result<Traced> linear = render_traced(s, row);
    ASSERT_TRUE(persp.ok() && linear.ok());
    ASSERT_EQ(persp->recording.pixels.size(), 1u);
    // Through pixel row 20 (centre y_ndc = (20.5/32) - 1 = -0.359375) with fovy 90: the ray
    // (x, y_ndc, -1) hits y = -1 at eye z = -1 / 0.359375 = -2.7826; I.z = object z there.
    const PixelTrace p = explain_pixel(persp->recording, 0);
    EXPECT_NEAR(p.sample.I.z, -1.0 / 0.359375, 1e-3);
    const PixelTrace q = explain_pixel(linear->recording, 0);
    EXPECT_GT(std::abs(q.sample.I.z - p.sample.I.z), 0.5);
}

TEST(Raster, ScanlinePolygonVersusFan) {
    // A convex quad with different corner colours: the deck's scanline fill interpolates along its
    // real edges; Mesa's fan splits it at the diagonal 1-3. Coverage is the same, values differ.
    Scene s = pixel_scene(32, 32, Method::gouraud);
    s.lights[0].position = {0, 0, 1, 0};
    add_polygon(s.mesh, {{2, 2, 0}, {30, 4, 0}, {28, 30, 0}, {4, 26, 0}},
                {{0, 0, 1}, {0.9f, 0, 0.3f}, {0, 0, 1}, {-0.9f, 0, 0.3f}});
    s.shading.polygon_fill = PolygonFill::fan;
    const Traced fan = trace_all(s);
    s.shading.polygon_fill = PolygonFill::scanline;
    const Traced scan = trace_all(s);
    EXPECT_EQ(fan.recording.polygon_count(), 2u);
    EXPECT_EQ(scan.recording.polygon_count(), 1u);
    EXPECT_EQ(mask(fan.image, Rgba8{}), mask(scan.image, Rgba8{}));
    EXPECT_NE(fan.image.color, scan.image.color);
}

TEST(Raster, RecordingCapStopsCleanly) {
    Scene s = pixel_scene(200, 200, Method::gouraud);
    add_polygon(s.mesh, {{0, 0, 0}, {200, 0, 0}, {200, 200, 0}, {0, 200, 0}});
    TraceFilter f;
    f.max_bytes = 10000;
    Result<Traced> r = render_traced(s, f);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().reason.find("MiB"), std::string::npos);
}

TEST(Raster, ProgressAndCancel) {
    std::mt19937 rng(3);
    Scene s = pixel_scene(64, 64, Method::gouraud);
    s.mesh = random_grid_mesh(rng, 64, 64, 8, 8);
    RenderControl done;
    render(s, &done);
    EXPECT_EQ(done.polygons_done.load(), s.mesh.polygons.size());
    RenderControl stop;
    stop.cancel = true;
    const Framebuffer img = render(s, &stop);
    EXPECT_EQ(stop.polygons_done.load(), 0u);
    EXPECT_EQ(img.at(10, 10), Rgba8{});  // nothing drawn
    Result<Traced> t = render_traced(s, {}, &stop);
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.error().reason, "cancelled");
}
