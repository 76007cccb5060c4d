// The pixel history's owners against OpenGL: each polygon a history lists is drawn alone by
// llvmpipe, and it must cover the pixel exactly when the history says it does (so the polygon
// the history names the owner of a centre on a shared edge or vertex is the one GL draws there).
#include "oracle_support.hpp"

#include "shadestep/pixel_history.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace shadestep {
namespace {

// The scene with polygon k of its mesh only.
Scene only_polygon(const Scene& scene, std::uint32_t k) {
    Scene s = scene;
    s.mesh.polygons = {scene.mesh.polygons[k]};
    return s;
}

// Every entry of the history drawn alone by GL: covered there exactly when the history says so.
void expect_gl_agrees(const Scene& scene, const PixelHistory& h) {
    for (const PixelHistoryEntry& e : h.entries) {
        if (e.fan != 0) continue;  // triangles and whole polygons only
        const PixelMask gl = oracle::gl_coverage(only_polygon(scene, e.source_polygon));
        ASSERT_EQ(gl.width, scene.viewport.width);
        const bool covers = e.outcome == PixelOutcome::drawn || e.outcome == PixelOutcome::depth_failed;
        EXPECT_EQ(gl.at(h.x, h.y), covers) << "pixel " << h.x << "," << h.y << ", polygon " << e.source_polygon << " ("
                                           << outcome_name(e.outcome) << ")";
    }
}

TEST(PixelHistoryGl, TheOwnerOfACentreOnASharedEdgeOrVertexIsThePolygonGlDraws) {
    // The square (1,1)-(7,7) cut by x + y = 8: centre (3.5, 4.5) on the diagonal.
    Scene edge = oracle::flat_scene(8, 8, 0, 8, 0, 8);
    edge.mesh = oracle::make_mesh({{{{1, 1, 0}, {7, 1, 0}, {1, 7, 0}}, {{0, 0, 1}}},
                                   {{{7, 1, 0}, {7, 7, 0}, {1, 7, 0}}, {{0, 0, 1}}}});
    Result<PixelHistory> h = pixel_history(edge, 3, 4);
    ASSERT_TRUE(bool(h));
    ASSERT_EQ(h->entries.size(), 2u);
    ASSERT_TRUE(h->entries[0].owner.has_value());
    expect_gl_agrees(edge, *h);

    // Four triangles around (4.5, 4.5), the centre of pixel (4, 4).
    Scene vertex = oracle::flat_scene(9, 9, 0, 9, 0, 9);
    const glm::vec3 c{4.5f, 4.5f, 0}, a{1, 1, 0}, b{8, 1, 0}, d{8, 8, 0}, f{1, 8, 0};
    vertex.mesh = oracle::make_mesh({{{c, a, b}, {{0, 0, 1}}}, {{c, b, d}, {{0, 0, 1}}}, {{c, d, f}, {{0, 0, 1}}},
                                     {{c, f, a}, {{0, 0, 1}}}});
    h = pixel_history(vertex, 4, 4);
    ASSERT_TRUE(bool(h));
    ASSERT_EQ(h->covering(), 1u);
    expect_gl_agrees(vertex, *h);
}

// On the deck's Gaussian: the pixels of a few rows whose centre lies nearest an edge that left
// it out (within 1/64 pixel), each polygon of their histories drawn alone by GL.
TEST(PixelHistoryGl, OnTheDeckGaussianEveryPolygonCoversExactlyWhereGlDraws) {
    Result<Scene> scene = load_scene(std::string(SHADESTEP_LESSON_SCENES) + "/deck-gaussian-40.json");
    ASSERT_TRUE(bool(scene)) << scene.error().reason;
    int checked = 0;
    for (int y : {200, 300, 400, 500, 600}) {
        Result<std::vector<PixelHistory>> row = pixel_history_row(*scene, y);
        ASSERT_TRUE(bool(row));
        for (const PixelHistory& h : *row) {
            bool near_edge = false;
            for (const PixelHistoryEntry& e : h.entries)
                near_edge = near_edge || (e.outcome == PixelOutcome::not_covered && e.edge && e.owner &&
                                          std::abs(e.edge->distance) < 1.0 / 64);
            if (!near_edge) continue;
            expect_gl_agrees(*scene, h);
            if (++checked == 12 || ::testing::Test::HasFailure()) return;
        }
    }
    EXPECT_GT(checked, 3);
}

}  // namespace
}  // namespace shadestep
