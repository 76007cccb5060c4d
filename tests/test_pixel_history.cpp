// A pixel's history (shadestep/pixel_history.hpp) against the image and the recording it must
// agree with: on the deck's Gaussian 40x40 every pixel of the 800x800 window, and hand-built
// cases of each outcome (a shared edge, a shared vertex, the depth test, culling, clipping,
// zero area).
#include "shadestep/pixel_history.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/scene_io.hpp"
#include "shadestep/trace.hpp"

#include "trace_format.hpp"

#include "cli_runner.hpp"
#include "raster_fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace shadestep {
namespace {

using testing::add_polygon;
using testing::pixel_scene;

bool covers(const PixelHistoryEntry& e) { return e.outcome == PixelOutcome::drawn || e.outcome == PixelOutcome::depth_failed; }

PixelHistory history_at(const Scene& s, int x, int y) {
    Result<PixelHistory> h = pixel_history(s, x, y);
    EXPECT_TRUE(bool(h));
    return h ? *h : PixelHistory{};
}

// What the history of every pixel must say about itself and about the image.
struct GaussianSweep {
    std::size_t covered = 0, single = 0, owned_across = 0, uncovered = 0, depth_failed = 0;
};

// Which side of the line a-b point p is on (snapped positions): -1, 0, 1.
int side_of(const WindowVertex& a, const WindowVertex& b, const WindowVertex& p) {
    const std::int64_t c = (b.x_fixed - a.x_fixed) * (p.y_fixed - a.y_fixed) - (b.y_fixed - a.y_fixed) * (p.x_fixed - a.x_fixed);
    return c > 0 ? 1 : (c < 0 ? -1 : 0);
}
bool same_point(const WindowVertex& a, const WindowVertex& b) { return a.x_fixed == b.x_fixed && a.y_fixed == b.y_fixed; }

// The side of the line a-b that the vertices of v off it lie on (-1, 1; 0 when all are on it).
int side_of(const WindowVertex& a, const WindowVertex& b, const std::vector<WindowVertex>& v) {
    for (const WindowVertex& p : v)
        if (const int c = side_of(a, b, p); c != 0) return c;
    return 0;
}

// Two polygons sharing two corners, the rest of each on opposite sides of that edge on screen.
bool across_a_shared_edge(const PixelHistoryEntry& p, const PixelHistoryEntry& q) {
    std::vector<const WindowVertex*> shared;
    for (const WindowVertex& v : p.vertices)
        for (const WindowVertex& w : q.vertices)
            if (same_point(v, w)) shared.push_back(&v);
    if (shared.size() != 2) return false;
    return side_of(*shared[0], *shared[1], p.vertices) * side_of(*shared[0], *shared[1], q.vertices) < 0;
}

void check_pixel(const PixelHistory& h, const Framebuffer& fb, GaussianSweep& sweep) {
    const std::size_t i = fb.index(h.x, h.y);
    ASSERT_EQ(h.rgba, fb.color[i]) << h.x << "," << h.y;
    ASSERT_EQ(h.depth24, fb.depth[i]) << h.x << "," << h.y;
    // Covered in the image: a fragment was written (GL_LESS against 1.0 writes below it).
    const bool covered = fb.depth[i] < kDepthClear;
    ASSERT_EQ(h.written.has_value(), covered) << h.x << "," << h.y;
    if (!covered) {
        ++sweep.uncovered;
        ASSERT_EQ(h.covering(), 0u) << h.x << "," << h.y;
        return;
    }
    ++sweep.covered;
    const PixelHistoryEntry& w = h.entries[*h.written];
    ASSERT_TRUE(w.last_written);
    ASSERT_EQ(w.rgba, fb.color[i]);
    ASSERT_EQ(w.depth24, fb.depth[i]);
    // Where the surface folds over itself (seen from the deck's eye, the far side of the bump)
    // several layers cover a pixel; but two polygons that meet at an edge and lie on its two
    // sides on screen never both cover it: each centre of the surface is owned by exactly one.
    if (h.covering() == 1) ++sweep.single;
    std::vector<const PixelHistoryEntry*> cov;
    for (const PixelHistoryEntry& e : h.entries)
        if (covers(e)) cov.push_back(&e);
    for (std::size_t a = 0; a < cov.size(); ++a)
        for (std::size_t b = a + 1; b < cov.size(); ++b)
            ASSERT_FALSE(across_a_shared_edge(*cov[a], *cov[b])) << h.x << "," << h.y << ": drawn twice";
    for (std::size_t k = 0; k < h.entries.size(); ++k) {
        const PixelHistoryEntry& e = h.entries[k];
        if (e.outcome != PixelOutcome::not_covered) continue;
        ASSERT_TRUE(e.edge.has_value()) << h.x << "," << h.y;
        // The fill rule as the rasterizer applies it: out left of a left edge, on or right of a
        // right edge, on or above the top, below the bottom.
        const EdgeTest& t = *e.edge;
        switch (t.side) {
            case EdgeSide::left: ASSERT_LT(t.distance, 0.0); break;
            case EdgeSide::right: ASSERT_GE(t.distance, 0.0); break;
            case EdgeSide::top: ASSERT_GE(t.distance, 0.0); break;
            case EdgeSide::bottom: ASSERT_LT(t.distance, 0.0); break;
        }
        if (t.side == EdgeSide::left || t.side == EdgeSide::right) {
            ASSERT_EQ(t.on_edge, t.distance == 0.0);
        }
        if (t.on_edge) {
            ASSERT_EQ(t.distance, 0.0);
        }
        if (t.on_edge) {  // a centre on an inner edge of the surface: the neighbour owns it
            ASSERT_TRUE(e.owner.has_value()) << h.x << "," << h.y;
        }
        if (e.owner) {  // the neighbour across the edge that left it out covers the centre
            ++sweep.owned_across;
            ASSERT_TRUE(covers(h.entries[*e.owner])) << h.x << "," << h.y;
            ASSERT_TRUE(across_a_shared_edge(e, h.entries[*e.owner]) || t.on_edge) << h.x << "," << h.y;
        }
    }
}

// Rows 0, row_step, ... of the scene: every pixel's history against the image, and every
// record_step-th row's against the recording of that row (the same polygons cover each pixel, in
// the same order, with the same depth test outcome, colour and depth).
void sweep_rows(const Scene& scene, int row_step, int record_step, GaussianSweep& sweep) {
    const Framebuffer fb = render(scene);
    for (int y = 0; y < scene.viewport.height; y += row_step) {
        Result<std::vector<PixelHistory>> row = pixel_history_row(scene, y);
        ASSERT_TRUE(bool(row));
        ASSERT_EQ(row->size(), std::size_t(scene.viewport.width));
        for (const PixelHistory& h : *row) {
            check_pixel(h, fb, sweep);
            if (::testing::Test::HasFatalFailure()) return;
            for (const PixelHistoryEntry& e : h.entries) sweep.depth_failed += e.outcome == PixelOutcome::depth_failed;
        }
        if (y % record_step != 0) continue;
        TraceFilter filter;
        filter.row = y;
        Result<Traced> traced = render_traced(scene, filter);
        ASSERT_TRUE(bool(traced));
        const Recording& rec = traced->recording;
        std::map<int, std::vector<const PixelRecord*>> at;
        for (const PixelRecord& p : rec.pixels) at[p.x].push_back(&p);
        for (const PixelHistory& h : *row) {
            std::vector<const PixelHistoryEntry*> cov;
            for (const PixelHistoryEntry& e : h.entries)
                if (covers(e)) cov.push_back(&e);
            const std::vector<const PixelRecord*>& recorded = at[h.x];
            ASSERT_EQ(cov.size(), recorded.size()) << h.x << "," << y;
            for (std::size_t k = 0; k < cov.size(); ++k) {
                const PixelRecord& p = *recorded[k];
                ASSERT_EQ(cov[k]->source_polygon, rec.source_polygon(rec.scanline_polygon(p.scanline))) << h.x << "," << y;
                ASSERT_EQ(cov[k]->outcome == PixelOutcome::drawn, p.depth_passed) << h.x << "," << y;
                ASSERT_EQ(cov[k]->rgba, p.rgba) << h.x << "," << y;
                const std::uint32_t index = std::uint32_t(&p - rec.pixels.data());
                ASSERT_EQ(cov[k]->depth24, explain_pixel(rec, index).sample.depth) << h.x << "," << y;
            }
        }
    }
}

Scene deck_gaussian_40() {
    Result<Scene> loaded = load_scene(std::string(SHADESTEP_LESSONS) + "/scenes/deck-gaussian-40.json");
    EXPECT_TRUE(bool(loaded)) << loaded.error().reason;
    return loaded ? *loaded : Scene{};
}

TEST(PixelHistory, EveryPixelOfTheDeckGaussianIsOwnedOnceAndAgreesWithTheImageAndTheRecording) {
    const Scene scene = deck_gaussian_40();
    GaussianSweep sweep;
    sweep_rows(scene, 1, 50, sweep);
    if (HasFatalFailure()) return;
    EXPECT_GT(sweep.covered, 100000u);  // the surface fills a good part of the window
    EXPECT_GT(sweep.uncovered, 10000u);
    EXPECT_GT(sweep.single, sweep.covered * 9 / 10);  // one layer almost everywhere
    // Beside most polygons that leave a centre out is the neighbour that owns it. (No centre of
    // this window lies exactly on an edge: the hand-built cases below test that.)
    EXPECT_GT(sweep.owned_across, sweep.covered);
}

// The deck draws its Gaussian back to front where it folds (every fragment passes GL_LESS); its
// polygons in the reverse order fail the depth test there, and the history says so.
TEST(PixelHistory, TheDeckGaussianDrawnFrontToBackReportsItsDepthFailures) {
    Scene scene = deck_gaussian_40();
    std::reverse(scene.mesh.polygons.begin(), scene.mesh.polygons.end());
    GaussianSweep sweep;
    sweep_rows(scene, 10, 10, sweep);
    if (HasFatalFailure()) return;
    EXPECT_GT(sweep.depth_failed, 100u);
}

// The square (1,1)-(7,7) cut by its diagonal x + y = 8: the centre (3.5, 4.5) of pixel (3, 4)
// lies on it. The lower triangle has it as its right edge (out), the upper one as its left (in).
TEST(PixelHistory, ACentreOnASharedEdgeIsOwnedByThePolygonWhoseLeftEdgeItIs) {
    Scene s = pixel_scene(8, 8, Method::gouraud);
    add_polygon(s.mesh, {{1, 1, 0}, {7, 1, 0}, {1, 7, 0}});
    add_polygon(s.mesh, {{7, 1, 0}, {7, 7, 0}, {1, 7, 0}});
    const PixelHistory h = history_at(s, 3, 4);
    ASSERT_EQ(h.entries.size(), 2u);
    const PixelHistoryEntry& lower = h.entries[0];
    const PixelHistoryEntry& upper = h.entries[1];
    EXPECT_EQ(lower.source_polygon, 0u);
    EXPECT_EQ(lower.outcome, PixelOutcome::not_covered);
    ASSERT_TRUE(lower.edge.has_value());
    EXPECT_EQ(lower.edge->side, EdgeSide::right);
    EXPECT_TRUE(lower.edge->on_edge);
    EXPECT_EQ(lower.edge->distance, 0.0);
    ASSERT_TRUE(lower.owner.has_value());
    EXPECT_EQ(*lower.owner, 1u);
    EXPECT_EQ(upper.outcome, PixelOutcome::drawn);
    ASSERT_TRUE(upper.edge.has_value());
    EXPECT_EQ(upper.edge->side, EdgeSide::left);
    EXPECT_TRUE(upper.edge->on_edge);
    EXPECT_EQ(h.covering(), 1u);
    ASSERT_TRUE(h.written.has_value());
    EXPECT_EQ(*h.written, 1u);

    // A centre a quarter pixel off the edge is no fill-rule question: the lower triangle owns
    // pixel (3, 3) (centre 3.5 + 3.5 = 7 < 8), and the upper one lists the distance.
    const PixelHistory off = history_at(s, 3, 3);
    ASSERT_EQ(off.entries.size(), 2u);
    EXPECT_EQ(off.entries[0].outcome, PixelOutcome::drawn);
    EXPECT_EQ(off.entries[1].outcome, PixelOutcome::not_covered);
    ASSERT_TRUE(off.entries[1].edge.has_value());
    EXPECT_EQ(off.entries[1].edge->side, EdgeSide::left);
    EXPECT_DOUBLE_EQ(off.entries[1].edge->distance, -1.0);  // xp = 3.5, the edge at x = 4.5
    EXPECT_FALSE(off.entries[1].edge->on_edge);
}

// Four triangles around the vertex (4.5, 4.5), the centre of pixel (4, 4): the one to its
// right owns it (its left edge from the vertex up, and the vertex is its bottom-left); the one
// below has it as its top, the one above as its bottom with an empty span, the left one as its
// right edge. Each not covering names that owner.
TEST(PixelHistory, ACentreOnASharedVertexIsOwnedByExactlyOneOfThePolygonsAroundIt) {
    Scene s = pixel_scene(9, 9, Method::gouraud);
    const glm::vec3 c{4.5f, 4.5f, 0}, a{1, 1, 0}, b{8, 1, 0}, d{8, 8, 0}, e{1, 8, 0};
    add_polygon(s.mesh, {c, a, b});  // below
    add_polygon(s.mesh, {c, b, d});  // right
    add_polygon(s.mesh, {c, d, e});  // above
    add_polygon(s.mesh, {c, e, a});  // left
    const PixelHistory h = history_at(s, 4, 4);
    ASSERT_EQ(h.entries.size(), 4u);
    EXPECT_EQ(h.covering(), 1u);
    EXPECT_EQ(h.entries[1].outcome, PixelOutcome::drawn);
    const EdgeSide expected[4] = {EdgeSide::top, EdgeSide::left, EdgeSide::right, EdgeSide::right};
    for (std::size_t k : {0u, 2u, 3u}) {
        const PixelHistoryEntry& n = h.entries[k];
        EXPECT_EQ(n.outcome, PixelOutcome::not_covered) << k;
        ASSERT_TRUE(n.edge.has_value()) << k;
        EXPECT_EQ(n.edge->side, expected[k]) << k;
        EXPECT_TRUE(n.edge->on_edge) << k;
        ASSERT_TRUE(n.owner.has_value()) << k;
        EXPECT_EQ(*n.owner, 1u) << k;
    }
    // The image agrees: pixel (4, 4) has the right triangle's colour and depth.
    const Framebuffer fb = render(s);
    EXPECT_EQ(fb.color[fb.index(4, 4)], h.entries[1].rgba);
    EXPECT_EQ(fb.color[fb.index(4, 4)], h.rgba);
}

TEST(PixelHistory, ADepthTestFailureReportsBothDepths) {
    Scene s = pixel_scene(8, 8, Method::gouraud);
    s.depth_test = true;
    add_polygon(s.mesh, {{0, 0, 0.5f}, {8, 0, 0.5f}, {0, 8, 0.5f}});     // nearer (glOrtho: z_w = (1 - z) / 2)
    add_polygon(s.mesh, {{0, 0, -0.5f}, {8, 0, -0.5f}, {0, 8, -0.5f}});  // behind it, drawn second
    const PixelHistory h = history_at(s, 2, 2);
    ASSERT_EQ(h.entries.size(), 2u);
    const PixelHistoryEntry& near = h.entries[0];
    const PixelHistoryEntry& far = h.entries[1];
    EXPECT_EQ(near.outcome, PixelOutcome::drawn);
    EXPECT_EQ(near.stored24, kDepthClear);
    EXPECT_EQ(far.outcome, PixelOutcome::depth_failed);
    EXPECT_EQ(far.stored24, near.depth24);  // GL_LESS compared it with the nearer one's depth
    EXPECT_GT(far.depth24, near.depth24);
    EXPECT_EQ(near.depth24, 4194304u);  // round(0.25 * (2^24 - 1))
    EXPECT_EQ(far.depth24, 12582911u);  // round(0.75 * (2^24 - 1))
    EXPECT_TRUE(near.last_written);
    EXPECT_FALSE(far.last_written);
    EXPECT_EQ(h.depth24, near.depth24);
    // The recording of that pixel says the same.
    TraceFilter filter;
    filter.row = 2;
    filter.column = 2;
    Result<Traced> traced = render_traced(s, filter);
    ASSERT_TRUE(bool(traced));
    ASSERT_EQ(traced->recording.pixels.size(), 2u);
    EXPECT_EQ(explain_pixel(traced->recording, 0).sample.depth, near.depth24);
    EXPECT_EQ(explain_pixel(traced->recording, 1).sample.depth, far.depth24);
    EXPECT_FALSE(traced->recording.pixels[1].depth_passed);
}

TEST(PixelHistory, CulledClippedAndZeroAreaPolygonsAreNamed) {
    Scene s = pixel_scene(16, 8, Method::gouraud);
    // Wholly behind the far plane (z_eye = -1): culled, its corners projected for its box.
    add_polygon(s.mesh, {{0, 0, -3}, {8, 0, -3}, {0, 8, -3}});
    // Crossing the far plane: the clipper keeps x <= 1 + 14/3 on its bottom edge.
    add_polygon(s.mesh, {{1, 1, 0}, {15, 1, -3}, {1, 7, 0}});
    // Collinear: zero area.
    add_polygon(s.mesh, {{1, 1, 0}, {5, 5, 0}, {3, 3, 0}});
    const PixelHistory h = history_at(s, 2, 2);
    ASSERT_EQ(h.entries.size(), 3u);
    EXPECT_EQ(h.entries[0].outcome, PixelOutcome::culled);
    EXPECT_EQ(h.entries[0].planes, 32u);  // far
    EXPECT_EQ(h.entries[0].vertices.size(), 3u);
    EXPECT_EQ(h.entries[1].outcome, PixelOutcome::drawn);
    EXPECT_TRUE(h.entries[1].clipped);
    EXPECT_EQ(h.entries[2].outcome, PixelOutcome::zero_area);

    // Pixel (10, 2) lies inside the unclipped triangle but past the clipper's new edge.
    const PixelHistory cut = history_at(s, 10, 2);
    ASSERT_EQ(cut.entries.size(), 1u);
    const PixelHistoryEntry& e = cut.entries[0];
    EXPECT_EQ(e.outcome, PixelOutcome::clipped);
    EXPECT_EQ(e.planes, 32u);
    ASSERT_TRUE(e.edge.has_value());
    EXPECT_EQ(e.vertices[e.edge->a].label, 0);
    EXPECT_EQ(e.vertices[e.edge->b].label, 0);
    EXPECT_FALSE(cut.written.has_value());

    EXPECT_FALSE(bool(pixel_history(s, 16, 0)));  // outside the viewport
    EXPECT_FALSE(bool(pixel_history(s, 0, -1)));
}

TEST(PixelHistory, TheCliPrintsTheHistoryAsJson) {
    const cli_runner::Scratch scratch("history");
    const std::string scene = std::string(SHADESTEP_LESSONS) + "/scenes/deck-gaussian-40.json";
    const cli_runner::Run r = cli_runner::run_cli(cli_runner::words("trace " + scene + " --pixel 400,400 --history"), scratch.root());
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    Result<Scene> loaded = load_scene(scene);
    ASSERT_TRUE(bool(loaded));
    const PixelHistory h = history_at(*loaded, 400, 400);
    EXPECT_EQ(j, nlohmann::json::parse(io::history_to_json(h, loaded->name)));
    ASSERT_EQ(j["history"].size(), h.entries.size());
    ASSERT_FALSE(h.entries.empty());
    EXPECT_EQ(j["covering"], 1);
    EXPECT_EQ(j["history"][*h.written]["outcome"], "drawn");
    EXPECT_EQ(j["history"][*h.written]["last_written"], true);

    const cli_runner::Run bad = cli_runner::run_cli(cli_runner::words("trace " + scene + " --scanline 4 --history"), scratch.root());
    EXPECT_NE(bad.code, 0);
    EXPECT_NE(bad.err.find("--history needs --pixel"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace shadestep
