// A moved vertex (shadestep/vertex_move.hpp, `--vertex K=X,Y`): the deck's triangle with vertex 2
// dragged to window (9.3, 1.6). Every expectation is computed here, in double, from the deck's
// formulas and the scene's data (vertices 1 and 3 where glOrtho(0,1,0,1) on 16x12 pixels puts
// them, vertex 2 where it was moved, the light, the material), not by the core's code:
//   x4 on edge 1-2, x5 on edge 3-2 at the scanline's centre y = row + 0.5,
//   I4 = (y - y2)/(y1 - y2) I1 + (y1 - y)/(y1 - y2) I2,  I5 likewise on 3-2,
//   w4 = (x5 - xp)/(x5 - x4),  Ip = w4 I4 + w5 I5,
// and the covered pixels: the centres with x4 <= xp < x5 on each row.
#include "cli_runner.hpp"

#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/vertex_move.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>
#include <cmath>
#include <set>
#include <utility>

using namespace shadestep;

namespace {

namespace fs = std::filesystem;
using D3 = std::array<double, 3>;
D3 add(D3 a, D3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
D3 mul(double k, D3 a) { return {k * a[0], k * a[1], k * a[2]}; }
double dot(D3 a, D3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 unit(D3 a) { return mul(1.0 / std::sqrt(dot(a, a)), a); }

// The deck triangle's normals (make_deck_triangle) and vertices 1, 3 in window coordinates
// (x_w = 16 x, y_w = 12 y); vertex 2 (0.4, 0.06) -> (6.4, 0.72) is moved to (9.3, 1.6).
const D3 kN1 = unit({-0.35, 0.3, 1}), kN2 = unit({0.05, -0.45, 1}), kN3 = unit({0.5, 0.25, 1});
const double kX1 = 16 * 0.2, kY1 = 12 * 0.95, kX3 = 16 * 0.92, kY3 = 12 * 0.65;
const double kX2 = 9.3, kY2 = 1.6;
constexpr float kMovedX = 9.3f, kMovedY = 1.6f;

// I = ka*Ia + Il [kd (N.L) + ks (N.H)^ns] for the scene's one directional light, infinite viewer.
D3 deck_I(D3 N) {
    const D3 L = unit({0.3, 0.4, 1.0});
    const D3 H = unit(add(L, {0, 0, 1}));
    const double NL = std::max(dot(N, L), 0.0);
    const double spec = NL > 0 ? std::pow(std::max(dot(N, H), 0.0), 20.0) : 0.0;
    const D3 kd{0.9, 0.5, 0.2};
    D3 I;
    for (int c = 0; c < 3; ++c) I[std::size_t(c)] = std::min(0.2 * 0.2 + kd[std::size_t(c)] * NL + 0.6 * spec, 1.0);
    return I;
}

// Where the edge (xa, ya)-(xb, yb) crosses y: (x, weight of a).
std::pair<double, double> cross(double xa, double ya, double xb, double yb, double y) {
    const double s = (y - yb) / (ya - yb);
    return {s * xa + (1 - s) * xb, s};
}

// The scanline at row + 0.5 below vertex 3 (y < 7.8): point 4 on edge 1-2, point 5 on edge 3-2.
struct Row {
    double y, x4, x5, s1, s3;
};
Row moved_row(int row) {
    Row r;
    r.y = row + 0.5;
    std::tie(r.x4, r.s1) = cross(kX1, kY1, kX2, kY2, r.y);
    std::tie(r.x5, r.s3) = cross(kX3, kY3, kX2, kY2, r.y);
    return r;
}

// The covered pixels of the triangle (x1,y1) (x2,y2) (x3,y3) on a 16x12 grid, by the deck's
// scanline: on each row whose centre lies within the triangle's height, the centres between the
// two crossings, the left one included.
std::set<std::pair<int, int>> covered(const std::array<std::pair<double, double>, 3>& v) {
    std::set<std::pair<int, int>> out;
    for (int row = 0; row < 12; ++row) {
        const double y = row + 0.5;
        std::vector<double> xs;
        for (int e = 0; e < 3; ++e) {
            const auto [xa, ya] = v[std::size_t(e)];
            const auto [xb, yb] = v[std::size_t((e + 1) % 3)];
            if (ya == yb || y < std::min(ya, yb) || y >= std::max(ya, yb)) continue;
            xs.push_back(cross(xa, ya, xb, yb, y).first);
        }
        if (xs.size() != 2) continue;
        const double x4 = std::min(xs[0], xs[1]), x5 = std::max(xs[0], xs[1]);
        for (int x = 0; x < 16; ++x)
            if (x4 <= x + 0.5 && x + 0.5 < x5) out.insert({x, row});
    }
    return out;
}

std::set<std::pair<int, int>> recorded_pixels(const Recording& r) {
    std::set<std::pair<int, int>> out;
    for (const PixelRecord& p : r.pixels) out.insert({p.x, r.scanline_row(p.scanline)});
    return out;
}

Scene moved_triangle(Method method) {
    Scene s = deck_triangle_scene(method);
    const Result<bool> done = move_vertex(s, 0, VertexMove{2, kMovedX, kMovedY});
    EXPECT_TRUE(done.ok()) << (done.ok() ? "" : done.error().reason);
    return s;
}

const ScanlineTrace* row_of(const Recording& r, int row, ScanlineTrace* out) {
    for (std::uint32_t i = 0; i < r.scanline_count(); ++i)
        if (r.scanline_row(i) == row) return &(*out = r.scanline(i));
    return nullptr;
}

}  // namespace

TEST(VertexMove, MovedVertexTwoGivesTheDecksPointsFourFiveAndPAtTheNewPositions) {
    const Scene s = moved_triangle(Method::gouraud);
    Result<Traced> t = render_traced(s, TraceFilter{});
    ASSERT_TRUE(t.ok());
    const Recording& r = t->recording;
    const auto v = r.polygon_vertices(0);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[1].label, 2);
    EXPECT_EQ(v[1].x, kMovedX);  // exactly where it was asked to be
    EXPECT_EQ(v[1].y, kMovedY);
    EXPECT_NEAR(v[0].x, kX1, 1e-5);
    EXPECT_NEAR(v[2].y, kY3, 1e-5);

    const D3 I1 = deck_I(kN1), I2 = deck_I(kN2), I3 = deck_I(kN3);  // a directional light: unchanged by the move
    for (int row = 2; row <= 7; ++row) {  // every scanline below vertex 3
        SCOPED_TRACE("row " + std::to_string(row));
        ScanlineTrace sl;
        ASSERT_NE(row_of(r, row, &sl), nullptr);
        const Row e = moved_row(row);
        EXPECT_EQ(v[sl.p4.top].label, 1);
        EXPECT_EQ(v[sl.p4.bottom].label, 2);
        EXPECT_EQ(v[sl.p5.top].label, 3);
        EXPECT_EQ(v[sl.p5.bottom].label, 2);
        EXPECT_NEAR(sl.p4.x, e.x4, 1e-5);
        EXPECT_NEAR(sl.p5.x, e.x5, 1e-5);
        const D3 I4 = add(mul(e.s1, I1), mul(1 - e.s1, I2));
        const D3 I5 = add(mul(e.s3, I3), mul(1 - e.s3, I2));
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(sl.p4.I[c], I4[std::size_t(c)], 1e-5) << "I4 channel " << c;
            EXPECT_NEAR(sl.p5.I[c], I5[std::size_t(c)], 1e-5) << "I5 channel " << c;
        }
    }
    // Pixel p = (8, 4): xp = 8.5, between x4 = 7.49 and x5 = 11.84 (before the move 5.27 and 10.84).
    const Row e = moved_row(4);
    EXPECT_NEAR(e.x4, 7.494898, 1e-6);
    const auto steps = r.steps_at_pixel(8, 4);
    ASSERT_EQ(steps.size(), 1u);
    const PixelTrace p = explain_pixel(r, r.step(steps[0]).index);
    const double w4 = (e.x5 - 8.5) / (e.x5 - e.x4), w5 = (8.5 - e.x4) / (e.x5 - e.x4);
    EXPECT_NEAR(p.sample.w4, w4, 1e-6);
    EXPECT_NEAR(p.sample.w5, w5, 1e-6);
    const D3 I4 = add(mul(e.s1, I1), mul(1 - e.s1, I2)), I5 = add(mul(e.s3, I3), mul(1 - e.s3, I2));
    const D3 Ip = add(mul(w4, I4), mul(w5, I5));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.sample.I[c], Ip[std::size_t(c)], 1e-5) << "Ip channel " << c;
    // The image holds what the recording says.
    const Framebuffer image = render(s);
    EXPECT_EQ(image.color[std::size_t(4 * image.width + 8)], p.sample.rgba);
}

TEST(VertexMove, TheCoveredPixelsAreTheMovedTrianglesOnes) {
    const std::set<std::pair<int, int>> before =
        covered({{{kX1, kY1}, {16 * 0.4, 12 * 0.06}, {kX3, kY3}}});
    const std::set<std::pair<int, int>> after = covered({{{kX1, kY1}, {kX2, kY2}, {kX3, kY3}}});
    ASSERT_NE(before, after);
    EXPECT_TRUE(before.count({5, 4}) && !after.count({5, 4}));  // row 4 now starts at x4 = 7.49
    Result<Traced> moved = render_traced(moved_triangle(Method::gouraud), TraceFilter{});
    Result<Traced> still = render_traced(deck_triangle_scene(Method::gouraud), TraceFilter{});
    ASSERT_TRUE(moved.ok() && still.ok());
    EXPECT_EQ(recorded_pixels(moved->recording), after);
    EXPECT_EQ(recorded_pixels(still->recording), before);
}

TEST(VertexMove, PhongCarriesTheNormalsToTheMovedPointsFourAndFive) {
    Result<Traced> t = render_traced(moved_triangle(Method::phong), TraceFilter{});
    ASSERT_TRUE(t.ok());
    ScanlineTrace sl;
    ASSERT_NE(row_of(t->recording, 4, &sl), nullptr);
    const Row e = moved_row(4);
    const D3 N4 = add(mul(e.s1, kN1), mul(1 - e.s1, kN2)), N5 = add(mul(e.s3, kN3), mul(1 - e.s3, kN2));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sl.p4.N[c], N4[std::size_t(c)], 1e-5) << "N4 component " << c;
        EXPECT_NEAR(sl.p5.N[c], N5[std::size_t(c)], 1e-5) << "N5 component " << c;
    }
    EXPECT_NEAR(sl.p4.x, e.x4, 1e-5);
}

TEST(VertexMove, ASharedPositionMovesInEveryPolygonThatUsesIt) {
    Scene s = deck_gaussian_scene(4, NormalOption::deck_vertex, Method::gouraud);
    s.viewport = Viewport{0, 0, 64, 64, 0.0f, 1.0f};
    const Polygon& p = s.mesh.polygons[10];
    const std::uint32_t position = s.mesh.vertices[s.mesh.corners(p)[1]].position;
    ASSERT_TRUE(move_vertex(s, 10, VertexMove{2, 30.25f, 20.5f}).ok());
    Result<Traced> t = render_traced(s, TraceFilter{});
    ASSERT_TRUE(t.ok());
    int users = 0;
    for (std::uint32_t k = 0; k < t->recording.polygon_count(); ++k) {
        const std::uint32_t source = t->recording.source_polygon(k);
        const auto corners = s.mesh.corners(s.mesh.polygons[source]);
        const auto window = t->recording.polygon_vertices(k);
        for (std::size_t c = 0; c < corners.size(); ++c) {
            if (s.mesh.vertices[corners[c]].position != position) continue;
            ++users;
            EXPECT_EQ(window[c].x, 30.25f) << "polygon " << source;
            EXPECT_EQ(window[c].y, 20.5f) << "polygon " << source;
        }
    }
    EXPECT_GE(users, 3);  // an inner point of the strips belongs to several triangles
    EXPECT_EQ(vertex_window_position(s, 10, 2), glm::vec2(30.25f, 20.5f));
}

TEST(VertexMove, BadMovesAreRefusedAndLeaveTheSceneAlone) {
    Scene s = deck_triangle_scene(Method::gouraud);
    EXPECT_FALSE(move_vertex(s, 0, VertexMove{4, 1.0f, 1.0f}).ok());
    EXPECT_FALSE(move_vertex(s, 0, VertexMove{0, 1.0f, 1.0f}).ok());
    EXPECT_FALSE(move_vertex(s, 1, VertexMove{1, 1.0f, 1.0f}).ok());
    EXPECT_FALSE(move_vertex(s, 0, VertexMove{2, std::nanf(""), 1.0f}).ok());
    EXPECT_FALSE(move_vertex(s, 0, VertexMove{2, 1.0f, 1e9f}).ok());
    // Onto vertex 1: zero area.
    const Result<bool> flat = move_vertex(s, 0, VertexMove{2, 3.2f, 11.4f});
    ASSERT_FALSE(flat.ok());
    EXPECT_NE(flat.error().reason.find("zero area"), std::string::npos) << flat.error().reason;
    EXPECT_TRUE(s.window_overrides.empty());
    // A move to where the vertex already is changes nothing, bit for bit.
    const Framebuffer still = render(s);
    ASSERT_TRUE(move_vertex(s, 0, VertexMove{2, 6.4f, 0.72f}).ok());
    EXPECT_EQ(render(s).color, still.color);

    EXPECT_FALSE(parse_vertex_move("2=nan,1").ok());
    EXPECT_FALSE(parse_vertex_move("2=1").ok());
    EXPECT_FALSE(parse_vertex_move("x=1,2").ok());
    EXPECT_FALSE(parse_vertex_move("2=1,2,3").ok());
    const Result<VertexMove> m = parse_vertex_move("2=6.4,0.72");
    ASSERT_TRUE(m.ok());
    EXPECT_EQ(m->vertex, 2);
    EXPECT_EQ(m->x, 6.4f);
    EXPECT_EQ(m->y, 0.72f);
}

TEST(VertexMove, TraceAndFigureTakeVertexOnTheCommandLine) {
    const cli_runner::Scratch scratch("vertex-move");
    const std::string scene = std::string(SHADESTEP_LESSONS) + "/scenes/deck-triangle.json";
    const cli_runner::Run r = cli_runner::run_cli(
        cli_runner::words("trace " + scene + " --pixel 8,4 --vertex 2=9.3,1.6"), scratch.root());
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const Row e = moved_row(4);
    EXPECT_NEAR(j["scanlines"][0]["x4"].get<double>(), e.x4, 1e-5);
    EXPECT_NEAR(j["scanlines"][0]["x5"].get<double>(), e.x5, 1e-5);
    EXPECT_NEAR(j["pixels"][0]["w4"].get<double>(), (e.x5 - 8.5) / (e.x5 - e.x4), 1e-6);
    EXPECT_EQ(float(j["polygons"][0]["vertices"][1]["x"].get<double>()), kMovedX);

    const fs::path fig = scratch.path("moved.svg");
    const cli_runner::Run f = cli_runner::run_cli(
        cli_runner::words("figure " + scene + " --pixel 8,4 --vertex 2=9.3,1.6 --lang en -o " + fig.string()), scratch.root());
    ASSERT_EQ(f.code, 0) << f.err;
    std::ifstream svg(fig);
    const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("7.49"), std::string::npos);  // x4 printed in the figure

    // Bad input: one line naming the file and the option, exit 2, nothing written.
    for (const char* bad : {"4=1,1", "2=nan,1", "2=1", "2=3.2,11.4"}) {
        const fs::path none = scratch.path(std::string("bad-") + bad[0] + ".svg");
        const cli_runner::Run b = cli_runner::run_cli(
            cli_runner::words("figure " + scene + " --pixel 8,4 --vertex " + bad + " -o " + none.string()), scratch.root());
        EXPECT_EQ(b.code, 2) << bad;
        EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
        EXPECT_NE(b.err.find("deck-triangle.json:--vertex "), std::string::npos) << b.err;
        EXPECT_FALSE(fs::exists(none)) << bad;
        const cli_runner::Run bt = cli_runner::run_cli(cli_runner::words("trace " + scene + " --pixel 8,4 --vertex " + bad), scratch.root());
        EXPECT_EQ(bt.code, 2) << bad;
    }
}
