// The inspector's text carries the core's numbers: every value is formatted from the recording.
#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/stepping.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace shadestep::ui {
namespace {

using testing::contains;

std::string joined(const Formula& f) {
    std::string s;
    for (const FormulaLine& l : f) s += l.text + "\n";
    return s;
}

// The first pixel step of the deck triangle's scanline through y = 4.5 (pixel row 4).
std::uint32_t pixel_on_row(const Recording& rec, int row) {
    for (const PixelRecord& p : rec.pixels) {
        if (rec.scanline_row(p.scanline) == row) return std::uint32_t(&p - rec.pixels.data());
    }
    ADD_FAILURE() << "no pixel on row " << row;
    return 0;
}

TEST(UiFormulas, GouraudEdgePointsCarryTheRecordedI4AndI5) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    const PixelTrace px = explain_pixel(rec, pixel_on_row(rec, 4));
    const ScanlineTrace& sl = rec.scanline(px.scanline);
    const auto verts = rec.polygon_vertices(sl.polygon);
    const std::string f4 = joined(edge_point_formula(rec, px.scanline, 4, Language::en));
    const std::string f5 = joined(edge_point_formula(rec, px.scanline, 5, Language::en));
    // The deck's formula with the edge's own vertex labels (point 4 on edge 1-2 in the figure).
    EXPECT_TRUE(contains(f4, "I4 = (y4 - y2)/(y1 - y2) I1 + (y1 - y4)/(y1 - y2) I2")) << f4;
    EXPECT_EQ(verts[sl.p4.top].label, 1);
    EXPECT_EQ(verts[sl.p4.bottom].label, 2);
    for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(contains(f4, num(sl.p4.I[c]))) << "I4 channel " << c << " = " << num(sl.p4.I[c]) << "\n" << f4;
        EXPECT_TRUE(contains(f5, num(sl.p5.I[c]))) << "I5 channel " << c << "\n" << f5;
        EXPECT_TRUE(contains(f4, num(verts[sl.p4.top].I[c])));  // I1
    }
    EXPECT_TRUE(contains(f4, "= " + num(sl.p4.s_top))) << f4;
    EXPECT_TRUE(contains(f4, num(sl.y + 0.5)));
    EXPECT_TRUE(contains(f4, num(verts[sl.p4.top].y)));
    EXPECT_TRUE(contains(f5, "I5")) << f5;
}

TEST(UiFormulas, GouraudPixelCarriesIpAndTheWeights) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    const PixelTrace px = explain_pixel(rec, pixel_on_row(rec, 4) + 1);
    const std::string f = joined(pixel_formula(rec, px, Language::en));
    EXPECT_TRUE(contains(f, "Ip = (x5 - xp)/(x5 - x4) I4 + (xp - x4)/(x5 - x4) I5")) << f;
    EXPECT_TRUE(contains(f, num(px.xp)));
    EXPECT_TRUE(contains(f, "= " + num(px.sample.t))) << f;
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(contains(f, "= " + num(px.sample.I[c]))) << c << "\n" << f;
    const std::string col = joined(final_color_formula(px.sample.color, px.sample.rgba, Language::en));
    EXPECT_TRUE(contains(col, num(px.sample.color.r) + "  ->  " + std::to_string(int(px.sample.rgba.r)))) << col;
}

TEST(UiFormulas, PhongShowsNpBeforeAndAfterRenormalizationAndTheLighting) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::phong));
    const Recording& rec = t.recording;
    const PixelTrace px = explain_pixel(rec, pixel_on_row(rec, 4) + 1);
    ASSERT_TRUE(px.lit_here);
    const std::string f = joined(pixel_formula(rec, px, Language::en));
    EXPECT_TRUE(contains(f, "Np = (x5 - xp)/(x5 - x4) N4 + (xp - x4)/(x5 - x4) N5")) << f;
    EXPECT_TRUE(contains(f, "before " + vec(px.sample.N))) << f;
    EXPECT_TRUE(contains(f, "after  " + vec(px.Np))) << f;
    const std::string e4 = joined(edge_point_formula(rec, px.scanline, 4, Language::en));
    EXPECT_TRUE(contains(e4, "N4 = ")) << e4;
    EXPECT_TRUE(contains(e4, num(rec.scanline(px.scanline).p4.N.x)));
    const std::string lit = joined(lighting_formula(rec, px.lighting, Language::en));
    ASSERT_FALSE(px.lighting.lights.empty());
    const LightTerms& l = px.lighting.lights[0];
    EXPECT_TRUE(contains(lit, "N.L = " + num(l.N_dot_L))) << lit;
    EXPECT_TRUE(contains(lit, "N.H = " + num(l.N_dot_H))) << lit;
    EXPECT_TRUE(contains(lit, "(N.H)^ns = " + num(l.specular_power))) << lit;
    EXPECT_TRUE(contains(lit, num(l.diffuse.r))) << lit;
    EXPECT_TRUE(contains(lit, num(l.specular.g))) << lit;
    EXPECT_TRUE(contains(lit, num(px.lighting.color.b))) << lit;
}

TEST(UiFormulas, VertexNormalListsItsFacesAndNV) {
    const Mesh mesh = make_gaussian(4, NormalOption::average);
    const std::uint32_t pos = gaussian_position(4, 3, 3);  // an interior point: 6 triangles around it
    const VertexNormalExplain e = explain_vertex_normal(mesh, pos, NormalOption::average);
    ASSERT_GE(e.faces.size(), 3u);
    const std::string f = joined(vertex_normal_formula(e, NormalOption::average, Language::en));
    EXPECT_TRUE(contains(f, "N_V = sum N_k / |sum N_k|")) << f;
    EXPECT_TRUE(contains(f, "N_V = " + vec(e.N_V))) << f;
    for (std::size_t k = 0; k < e.faces.size(); ++k) EXPECT_TRUE(contains(f, "face " + std::to_string(e.faces[k]) + ":"));
}

// deck-vertex: every vertex with a point of its own carries calculateNormal at that point; on the
// last row/column it carries GL's current normal (the previous vertex's). The explanation and the
// generator agree bit for bit, and the averaged N_V of the same point lists its faces.
TEST(UiFormulas, DeckVertexNormalsAreExplainedByTheirCalculateNormalCall) {
    const int size = 5;
    const Mesh mesh = make_gaussian(size, NormalOption::deck_vertex);
    std::size_t own = 0, inherited = 0;
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        const std::optional<GaussianPoint> at = gaussian_point_of(size, mesh.vertices[k].position);
        ASSERT_TRUE(at.has_value());
        EXPECT_EQ(gaussian_position(size, at->i, at->j), mesh.vertices[k].position);
        const DeckCalculateNormal d = deck_calculate_normal_at(size, *at);
        if (d.exists) {
            ++own;
            EXPECT_EQ(mesh.vertices[k].normal, d.N) << "vertex " << k;
            EXPECT_EQ(d.V1, mesh.positions[mesh.vertices[k].position]);
        } else {
            ++inherited;
            ASSERT_GT(k, 0u);
            EXPECT_EQ(mesh.vertices[k].normal, mesh.vertices[k - 1].normal) << "vertex " << k;
        }
    }
    EXPECT_GT(own, 0u);
    EXPECT_GT(inherited, 0u);
    EXPECT_FALSE(gaussian_point_of(size, std::uint32_t((size + 1) * (size + 1))).has_value());
    // The text: the three points and the result, then the comparison average with its faces.
    const Vertex& v = mesh.vertices[2];  // m[1][1], the first strip's third call
    const GaussianPoint at = *gaussian_point_of(size, v.position);
    EXPECT_EQ(at.i, 1);
    EXPECT_EQ(at.j, 1);
    const DeckCalculateNormal d = deck_calculate_normal_at(size, at);
    const std::string f = joined(deck_normal_formula(d, NormalOption::deck_vertex, at, v.normal, Language::en));
    EXPECT_TRUE(contains(f, "deck-vertex")) << f;
    EXPECT_TRUE(contains(f, "V1 = m[1][1] = " + vec(d.V1))) << f;
    EXPECT_TRUE(contains(f, "V2 = m[1][2] = " + vec(d.V2))) << f;
    EXPECT_TRUE(contains(f, "V3 = m[2][1] = " + vec(d.V3))) << f;
    EXPECT_TRUE(contains(f, "N = " + vec(d.N))) << f;
    const DeckCalculateNormal edge = deck_calculate_normal_at(size, GaussianPoint{size + 1, 2});
    EXPECT_FALSE(edge.exists);
    EXPECT_TRUE(contains(joined(deck_normal_formula(edge, NormalOption::deck_vertex, edge.at, v.normal, Language::en)), "last row or column"));
    const VertexNormalExplain avg = explain_vertex_normal(mesh, gaussian_position(size, 3, 3), NormalOption::average);
    EXPECT_EQ(avg.faces.size(), 6u);  // an interior point of the strip: six triangles
}

TEST(UiFormulas, DeckFaceNormalsComeFromTheirCellsCall) {
    const int size = 4;
    const Mesh mesh = make_gaussian(size, NormalOption::deck_face);
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
        const int cell = int(k / 4);
        const DeckCalculateNormal d = deck_calculate_normal_at(size, GaussianPoint{cell / size + 1, cell % size + 1});
        ASSERT_TRUE(d.exists);
        EXPECT_EQ(mesh.vertices[k].normal, d.N) << "vertex " << k;
    }
}

TEST(UiFormulas, FlatPixelNamesTheEvaluationPoint) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::flat));
    const Recording& rec = t.recording;
    const PixelTrace px = explain_pixel(rec, 0);
    const std::string f = joined(pixel_formula(rec, px, Language::en));
    EXPECT_TRUE(contains(f, "flat")) << f;
    EXPECT_TRUE(contains(f, "vertex 3")) << f;  // OpenGL's provoking vertex: the last
    EXPECT_TRUE(contains(f, num(px.sample.I.r)));
}

TEST(UiFormulas, NumbersAreFixedFourDecimals) {
    EXPECT_EQ(num(0.5), "0.5000");
    EXPECT_EQ(num(-0.00001), "0.0000");
    EXPECT_EQ(num(12.34567), "12.3457");
    EXPECT_EQ(vec(glm::vec3(1, 0, -1)), "(1.0000, 0.0000, -1.0000)");
}

}  // namespace
}  // namespace shadestep::ui
