// RenderOptions::threads: a multi-threaded render is the single-threaded image bit for bit
// (colour and depth), on every method and on the awkward cases (clipping, perspective, a
// viewport not at the origin, fewer rows than threads, scanline fill of quads); progress and
// cancel still work; and the recording's memory cap (TraceFilter::max_bytes) stops cleanly.
#include "raster_fixtures.hpp"

#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace shadestep {
namespace {

using testing::add_polygon;
using testing::pixel_scene;
using testing::random_grid_mesh;

void expect_same_for_every_thread_count(const Scene& scene, const std::string& what) {
    const Framebuffer one = render(scene);
    for (int threads : {2, 3, 4, 7}) {
        RenderOptions options;
        options.threads = threads;
        const Framebuffer many = render(scene, options);
        ASSERT_EQ(many.width, one.width) << what;
        ASSERT_EQ(many.height, one.height) << what;
        std::size_t colour_diff = 0, depth_diff = 0;
        for (std::size_t i = 0; i < one.color.size(); ++i) {
            colour_diff += one.color[i] == many.color[i] ? 0 : 1;
            depth_diff += one.depth[i] == many.depth[i] ? 0 : 1;
        }
        EXPECT_EQ(colour_diff, 0u) << what << " with " << threads << " threads";
        EXPECT_EQ(depth_diff, 0u) << what << " with " << threads << " threads";
    }
}

Scene with(Scene s, Method method, LightingForm form = LightingForm::fixed_function) {
    s.shading.method = method;
    s.shading.lighting = form;
    return s;
}

TEST(Threads, DeckGaussianIsIdenticalAtEveryThreadCount) {
    for (int size : {40, 100}) {
        expect_same_for_every_thread_count(deck_gaussian_scene(size, NormalOption::deck_face, Method::flat), "flat");
        expect_same_for_every_thread_count(deck_gaussian_scene(size, NormalOption::deck_vertex, Method::gouraud), "gouraud");
        expect_same_for_every_thread_count(
            with(deck_gaussian_scene(size, NormalOption::deck_vertex, Method::phong), Method::phong, LightingForm::deck_shader),
            "phong deck shader");
        expect_same_for_every_thread_count(
            with(deck_gaussian_scene(size, NormalOption::deck_vertex, Method::phong), Method::phong), "phong fixed function");
        expect_same_for_every_thread_count(deck_gaussian_scene(size, NormalOption::deck_vertex, Method::color), "color");
    }
}

TEST(Threads, WideWindowAndViewportOffset) {
    Scene s = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    s.viewport = Viewport{13, 29, 331, 97, 0.0f, 1.0f};  // rows start at 29, bands of 16 rows do not divide 97
    expect_same_for_every_thread_count(s, "offset viewport");
    s.viewport = Viewport{0, 0, 300, 5, 0.0f, 1.0f};  // fewer rows than one band
    expect_same_for_every_thread_count(s, "5 rows");
}

TEST(Threads, RandomMeshesAndFills) {
    std::mt19937 rng(11);
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        Scene s = pixel_scene(97, 83, m);
        s.mesh = random_grid_mesh(rng, 97, 83, 9, 7);
        expect_same_for_every_thread_count(s, std::string("grid ") + to_string(m));
        s.depth_test = true;
        expect_same_for_every_thread_count(s, std::string("grid with depth ") + to_string(m));
    }
    // Quads drawn by the deck's scanline fill and as fans, overlapping, with depth.
    Scene q = pixel_scene(120, 90, Method::gouraud);
    q.depth_test = true;
    add_polygon(q.mesh, {{5, 3, 0.5f}, {110, 10, -0.5f}, {100, 85, 0.2f}, {12, 70, 0.0f}},
                {{0, 0, 1}, {0.3f, 0, 1}, {0, 0.4f, 1}, {-0.2f, 0.1f, 1}});
    add_polygon(q.mesh, {{40, 0, -0.9f}, {80, 0, 0.9f}, {80, 90, 0.9f}, {40, 90, -0.9f}});
    for (PolygonFill fill : {PolygonFill::fan, PolygonFill::scanline}) {
        q.shading.polygon_fill = fill;
        expect_same_for_every_thread_count(q, std::string("quads ") + to_string(fill));
    }
}

TEST(Threads, ClippedPerspectiveScene) {
    // A quad reaching behind the eye (near-plane clipping) and beyond the window under gluPerspective.
    Scene s = pixel_scene(64, 48, Method::phong);
    s.camera.perspective = true;
    s.camera.fovy = 60;
    s.camera.near_val = 0.5f;
    s.camera.far_val = 50;
    s.depth_test = true;
    add_polygon(s.mesh, {{-4, -1, 2}, {4, -1, 2}, {4, -1, -20}, {-4, -1, -20}}, {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}});
    add_polygon(s.mesh, {{-30, -30, -6}, {30, -30, -6}, {0, 30, -6}}, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    for (Method m : {Method::flat, Method::gouraud, Method::phong}) {
        expect_same_for_every_thread_count(with(s, m), std::string("perspective ") + to_string(m));
        Scene linear = with(s, m);
        linear.shading.interpolation = Interpolation::screen_linear;
        expect_same_for_every_thread_count(linear, std::string("screen-linear ") + to_string(m));
    }
}

TEST(Threads, ProgressAndCancel) {
    std::mt19937 rng(3);
    Scene s = pixel_scene(64, 64, Method::gouraud);
    s.mesh = random_grid_mesh(rng, 64, 64, 8, 8);
    RenderOptions two;
    two.threads = 2;
    RenderControl done;
    render(s, two, &done);
    EXPECT_EQ(done.polygons_done.load(), s.mesh.polygons.size());
    RenderControl stop;
    stop.cancel = true;
    const Framebuffer img = render(s, two, &stop);
    EXPECT_EQ(stop.polygons_done.load(), 0u);
    for (const Rgba8& c : img.color) ASSERT_EQ(c, Rgba8{});  // nothing drawn by any thread
}

TEST(Threads, RenderIntoAReusedFramebufferClearsItFirst) {
    const Scene s = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    const Framebuffer expected = render(s);
    Framebuffer fb = render(deck_gaussian_scene(40, NormalOption::deck_face, Method::flat));  // same size, other image
    for (int threads : {1, 2, 3}) {
        RenderOptions options;
        options.threads = threads;
        render_into(fb, s, options);
        EXPECT_EQ(fb.color, expected.color) << threads;
        EXPECT_EQ(fb.depth, expected.depth) << threads;
    }
    Framebuffer small(3, 2, Rgba8{1, 2, 3, 4});  // wrong size: reallocated
    render_into(small, s);
    EXPECT_EQ(small.width, expected.width);
    EXPECT_EQ(small.color, expected.color);
}

TEST(Threads, NonPositiveThreadCountMeansOne) {
    const Scene s = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    RenderOptions zero;
    zero.threads = 0;
    EXPECT_EQ(render(s, zero).color, render(s).color);
}

TEST(RecordingCap, StopsWithAMessageNamingTheCapAndKeepsNothing) {
    const Scene s = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    Result<Traced> full = render_traced(s);
    ASSERT_TRUE(full.ok());
    const std::size_t need = full->recording.bytes();
    EXPECT_GT(need, 1000000u);

    TraceFilter capped;
    capped.max_bytes = need / 4;
    Result<Traced> r = render_traced(s, capped);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().reason.find("MiB"), std::string::npos) << r.error().reason;
    EXPECT_NE(r.error().reason.find("raise the cap"), std::string::npos) << r.error().reason;

    // A cap below one MiB is still named with its size, not "0 MiB".
    capped.max_bytes = 300000;
    r = render_traced(s, capped);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().reason.find("than 0 MiB"), std::string::npos) << r.error().reason;

    // The memory the full recording holds is enough.
    capped.max_bytes = need;
    EXPECT_TRUE(render_traced(s, capped).ok());
    // A one-pixel trace of the same scene fits in a tiny cap.
    TraceFilter pixel;
    pixel.row = 400;
    pixel.column = 400;
    pixel.max_bytes = 100000;
    EXPECT_TRUE(render_traced(s, pixel).ok());
}

}  // namespace
}  // namespace shadestep
