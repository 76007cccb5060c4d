// Meshes: the deck's Gaussian (createMatrix, calculateNormal, both display() programs), vertex
// normal averaging, Newell face normals, the sphere, explicit polygons and OBJ files.
#include "shadestep/mesh.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

using shadestep::Mesh;
using shadestep::NormalOption;
using shadestep::Polygon;

const std::string kData = SHADESTEP_TEST_DATA;

std::string show(const glm::vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z));
    return buf;
}

::testing::AssertionResult vec3_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance) {
    for (int c = 0; c < 3; ++c) {
        if (!(std::fabs(actual[c] - expected[c]) <= tolerance)) {
            return ::testing::AssertionFailure() << show(actual) << " is not within " << tolerance << " of " << show(expected);
        }
    }
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult vec3_eq(const glm::vec3& actual, const glm::vec3& expected) {
    if (actual.x == expected.x && actual.y == expected.y && actual.z == expected.z) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << show(actual) << " != " << show(expected);
}

#define EXPECT_VEC3_NEAR(actual, ex, ey, ez, tol) EXPECT_TRUE(vec3_near((actual), glm::vec3((ex), (ey), (ez)), (tol)))
#define EXPECT_VEC3_EQ(actual, expected) EXPECT_TRUE(vec3_eq((actual), (expected)))

glm::vec3 corner_normal(const Mesh& mesh, const Polygon& p, std::uint32_t k) {
    return mesh.vertices[mesh.indices[p.first + k]].normal;
}

bool is_finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// For size 2, (size+2) = 4, so x_j = 4j/4 - 2 = j - 2 and z_i = i - 2 exactly: the drawn points
// m[1..3][1..3] sit on x, z in {-1, 0, 1} with y = exp(-x^2) exp(-z^2) in {1, e^-1, e^-2}.
// Let a = e^-1 - e^-2 = 0.2325442 and b = 1 - e^-1 = 0.6321206. calculateNormal
// (V1 = m[i][j], V2 = m[i][j+1], V3 = m[i+1][j], cross(V2 - V1, V1 - V3)):
//   N11: V2-V1 = (1, a, 0),  V1-V3 = (0, -a, -1) -> (-a, 1, -a), |.| = 1.0526887
//   N12: V2-V1 = (1, -a, 0), V1-V3 = (0, -b, -1) -> ( a, 1, -b), |.| = 1.2056754
//   N21: V2-V1 = (1, b, 0),  V1-V3 = (0, a, -1)  -> (-b, 1,  a), |.| = 1.2056754
//   N22: V2-V1 = (1, -b, 0), V1-V3 = (0, b, -1)  -> ( b, 1,  b), |.| = 1.3413250
const glm::vec3 kN11(-0.2209050f, 0.9499484f, -0.2209050f);
const glm::vec3 kN12(0.1928746f, 0.8294106f, -0.5242875f);
const glm::vec3 kN21(-0.5242875f, 0.8294106f, 0.1928746f);
const glm::vec3 kN22(0.4712658f, 0.7455315f, 0.4712658f);
constexpr float kTol = 2e-6f;

// ---------------------------------------------------------------------------------------------
// Gaussian

TEST(Gaussian, DeckFormulaPositions) {
    // size 40: size+2 = 42.
    //   j = 21: x = 84/42 - 2 = 0; i = 21 likewise, y = exp(0) exp(0) = 1 (the summit).
    //   j = 1:  x = 4/42 - 2 = -1.9047619; x^2 = 3.6281179, y(1,1) = exp(-3.6281179)^2 = 0.00070576
    //   i = 30, j = 10: x = 40/42 - 2 = -1.0476190, z = 120/42 - 2 = 0.8571429,
    //   y = exp(-1.0975057) exp(-0.7346939) = 0.3337 * 0.4797 = 0.1600611
    const Mesh g = shadestep::make_gaussian(40, NormalOption::average);
    ASSERT_EQ(g.positions.size(), 41u * 41u);
    const auto at = [&](int i, int j) { return g.positions[shadestep::gaussian_position(40, i, j)]; };
    EXPECT_VEC3_NEAR(at(21, 21), 0.0f, 1.0f, 0.0f, 1e-7f);
    EXPECT_VEC3_NEAR(at(1, 1), -1.9047619f, 0.00070576f, -1.9047619f, 1e-6f);
    EXPECT_VEC3_NEAR(at(30, 10), -1.0476190f, 0.1600611f, 0.8571429f, 1e-6f);
    // The last drawn row/column, index size+1 = 41: x = 164/42 - 2 = 1.9047619 (symmetric to j = 1).
    EXPECT_VEC3_NEAR(at(41, 41), 1.9047619f, 0.00070576f, 1.9047619f, 1e-6f);

    // size 2 (x_j = j - 2): m[1][1] = (-1, e^-2, -1), m[2][3] = (1, e^-1, 0).
    const Mesh s = shadestep::make_gaussian(2, NormalOption::average);
    EXPECT_VEC3_NEAR(s.positions[shadestep::gaussian_position(2, 1, 1)], -1.0f, 0.1353353f, -1.0f, 1e-7f);
    EXPECT_VEC3_NEAR(s.positions[shadestep::gaussian_position(2, 2, 3)], 1.0f, 0.3678794f, 0.0f, 1e-7f);
}

TEST(Gaussian, PositionsAreTheJavaFloatExpressionBitForBit) {
    // The Java line by line: float x = (4.0f * j) / ((float) size + 2) - 2.0f; same for z with i;
    // float y = (float) (Math.exp(-x * x) * Math.exp(-z * z)).
    const int size = 40;
    const Mesh g = shadestep::make_gaussian(size, NormalOption::deck_vertex);
    for (int i = 1; i <= size + 1; i += 7) {
        for (int j = 1; j <= size + 1; j += 5) {
            const float x = (4.0f * static_cast<float>(j)) / (static_cast<float>(size) + 2) - 2.0f;
            const float z = (4.0f * static_cast<float>(i)) / (static_cast<float>(size) + 2) - 2.0f;
            const float nx = -x, nz = -z;
            const auto y = static_cast<float>(std::exp(static_cast<double>(nx * x)) * std::exp(static_cast<double>(nz * z)));
            EXPECT_VEC3_EQ(g.positions[shadestep::gaussian_position(size, i, j)], glm::vec3(x, y, z)) << i << "," << j;
        }
    }
}

TEST(Gaussian, TwoTrianglesPerCell) {
    for (int size : {1, 2, 40}) {
        const Mesh g = shadestep::make_gaussian(size, NormalOption::deck_face);
        EXPECT_EQ(g.polygons.size(), static_cast<std::size_t>(2 * size * size));
        EXPECT_EQ(g.triangle_count(), static_cast<std::size_t>(2 * size * size));
        for (const Polygon& p : g.polygons) EXPECT_EQ(p.count, 3u);
    }
}

TEST(Gaussian, StripCornerOrderAndProvokingVertex) {
    // Cell (i, j) is the strip m[i+1][j], m[i+1][j+1], m[i][j], m[i][j+1] = v0 v1 v2 v3, drawn by GL
    // as (v0 v1 v2) then (v2 v1 v3): the last corners v2 = m[i][j] and v3 = m[i][j+1] are the
    // provoking vertices. Cells in the deck's loop order (i outer, j inner).
    const auto pos = [&](int i, int j) { return shadestep::gaussian_position(2, i, j); };
    struct Cell { int i, j; };
    const Cell cells[] = {{1, 1}, {1, 2}, {2, 1}, {2, 2}};
    for (NormalOption option : {NormalOption::average, NormalOption::face, NormalOption::deck_face, NormalOption::deck_vertex}) {
        SCOPED_TRACE(shadestep::to_string(option));
        const Mesh m = shadestep::make_gaussian(2, option);
        const auto corner_pos = [&](std::size_t p, std::uint32_t k) { return m.vertices[m.indices[m.polygons[p].first + k]].position; };
        for (std::size_t c = 0; c < 4; ++c) {
            const auto [i, j] = cells[c];
            EXPECT_EQ(corner_pos(2 * c, 0), pos(i + 1, j));
            EXPECT_EQ(corner_pos(2 * c, 1), pos(i + 1, j + 1));
            EXPECT_EQ(corner_pos(2 * c, 2), pos(i, j));  // provoking vertex of triangle 0
            EXPECT_EQ(corner_pos(2 * c + 1, 0), pos(i, j));
            EXPECT_EQ(corner_pos(2 * c + 1, 1), pos(i + 1, j + 1));
            EXPECT_EQ(corner_pos(2 * c + 1, 2), pos(i, j + 1));  // provoking vertex of triangle 1
        }
    }
    // The deck layouts index the glVertex3f calls themselves: (4c, 4c+1, 4c+2), (4c+2, 4c+1, 4c+3).
    const Mesh deck = shadestep::make_gaussian(2, NormalOption::deck_face);
    std::vector<std::uint32_t> calls;
    for (std::uint32_t c = 0; c < 4; ++c) calls.insert(calls.end(), {4 * c, 4 * c + 1, 4 * c + 2, 4 * c + 2, 4 * c + 1, 4 * c + 3});
    EXPECT_EQ(deck.indices, calls);
    const Mesh g = shadestep::make_gaussian(2, NormalOption::average);
    // Cell (1,1), triangle 0: m[2][1] = (-1, e^-1, 0), m[2][2] = (0, 1, 0), m[1][1] = (-1, e^-2, -1).
    EXPECT_VEC3_NEAR(g.corner_position(g.polygons[0], 0), -1.0f, 0.3678794f, 0.0f, 1e-7f);
    EXPECT_VEC3_NEAR(g.corner_position(g.polygons[0], 1), 0.0f, 1.0f, 0.0f, 1e-7f);
    EXPECT_VEC3_NEAR(g.corner_position(g.polygons[0], 2), -1.0f, 0.1353353f, -1.0f, 1e-7f);
    // Both strip triangles are counter-clockwise seen from above: their Newell normals point up.
    for (const Polygon& p : g.polygons) EXPECT_GT(shadestep::face_normal(g, p).y, 0.5f);
}

TEST(Gaussian, CalculateNormalByHand) {
    // Cell normals of size 2 (see the arithmetic at the top of the file), via the exposed helper.
    const auto m = [](int i, int j) { return shadestep::deck_gaussian_point(2, i, j); };
    EXPECT_VEC3_NEAR(shadestep::deck_calculate_normal(m(1, 1), m(1, 2), m(2, 1)), kN11.x, kN11.y, kN11.z, kTol);
    EXPECT_VEC3_NEAR(shadestep::deck_calculate_normal(m(1, 2), m(1, 3), m(2, 2)), kN12.x, kN12.y, kN12.z, kTol);
    EXPECT_VEC3_NEAR(shadestep::deck_calculate_normal(m(2, 1), m(2, 2), m(3, 1)), kN21.x, kN21.y, kN21.z, kTol);
    EXPECT_VEC3_NEAR(shadestep::deck_calculate_normal(m(2, 2), m(2, 3), m(3, 2)), kN22.x, kN22.y, kN22.z, kTol);
    // The Java's crossproduct(vec1, vec2) with vec1 = V2 - V1 along +x and vec2 = V1 - V3 along -z:
    // (+x) x (-z) = +y, so the normal points up even at a flat spot.
    const glm::vec3 flat = shadestep::deck_calculate_normal({0, 0, 0}, {1, 0, 0}, {0, 0, 1});
    EXPECT_VEC3_EQ(flat, glm::vec3(0, 1, 0));
}

TEST(Gaussian, DeckFaceNormalsAreCalculateNormalOfTheCell) {
    // First display(): glNormal3f(m[i][j].n) once before each strip, so all four strip vertices
    // (and both triangles) carry calculateNormal at m[i][j].
    const Mesh g = shadestep::make_gaussian(2, NormalOption::deck_face);
    ASSERT_EQ(g.vertices.size(), 16u);  // one per glVertex3f call
    const glm::vec3 expected[] = {kN11, kN12, kN21, kN22};
    for (std::size_t c = 0; c < 4; ++c) {
        for (std::uint32_t t = 0; t < 2; ++t) {
            for (std::uint32_t k = 0; k < 3; ++k) {
                const glm::vec3 n = corner_normal(g, g.polygons[2 * c + t], k);
                EXPECT_VEC3_NEAR(n, expected[c].x, expected[c].y, expected[c].z, kTol) << "cell " << c;
                EXPECT_GT(n.y, 0.0f);
            }
        }
    }
    // Bit-exact against the helper on the 40x40 deck mesh, and pointing up everywhere.
    const Mesh d = shadestep::make_gaussian(40, NormalOption::deck_face);
    const auto m = [](int i, int j) { return shadestep::deck_gaussian_point(40, i, j); };
    for (int i = 1; i <= 40; i += 13) {
        for (int j = 1; j <= 40; j += 9) {
            const std::size_t cell = static_cast<std::size_t>((i - 1) * 40 + (j - 1));
            const glm::vec3 want = shadestep::deck_calculate_normal(m(i, j), m(i, j + 1), m(i + 1, j));
            for (std::uint32_t k = 0; k < 4; ++k) EXPECT_VEC3_EQ(d.vertices[4 * cell + k].normal, want);
        }
    }
    for (const auto& v : d.vertices) EXPECT_GT(v.normal.y, 0.0f);
}

TEST(Gaussian, DeckVertexInheritsTheCurrentNormalOnTheLastRowAndColumn) {
    // Second display(), size 2, replayed by hand. Normals exist at m[i][j] for i, j in {1, 2};
    // row/column 3 has none, so glNormal3f is skipped and the vertex takes GL's current normal.
    //   cell (1,1): m[2][1] N21, m[2][2] N22, m[1][1] N11, m[1][2] N12      current -> N12
    //   cell (1,2): m[2][2] N22, m[2][3] (none) N22, m[1][2] N12, m[1][3] (none) N12
    //   cell (2,1): m[3][1] (none) N12 (!), m[3][2] (none) N12, m[2][1] N21, m[2][2] N22
    //   cell (2,2): m[3][2] (none) N22, m[3][3] (none) N22, m[2][2] N22, m[2][3] (none) N22
    // The bottom-left corner m[3][1] (x = -1, z = +1) inherits N12, the normal computed at
    // (0, -1): it leans towards -z although the surface there falls towards +z.
    const Mesh g = shadestep::make_gaussian(2, NormalOption::deck_vertex);
    ASSERT_EQ(g.vertices.size(), 16u);
    const glm::vec3 expected[16] = {kN21, kN22, kN11, kN12, kN22, kN22, kN12, kN12,
                                    kN12, kN12, kN21, kN22, kN22, kN22, kN22, kN22};
    for (std::size_t v = 0; v < 16; ++v) {
        EXPECT_VEC3_NEAR(g.vertices[v].normal, expected[v].x, expected[v].y, expected[v].z, kTol) << "glVertex call " << v;
    }
    EXPECT_EQ(g.vertices[8].position, shadestep::gaussian_position(2, 3, 1));
    EXPECT_LT(g.vertices[8].normal.z, -0.5f);
    // Triangles index the calls in strip order: cell 2 = (2,1), triangle 0 = calls 8, 9, 10.
    EXPECT_EQ(g.indices[g.polygons[4].first + 0], 8u);
    EXPECT_EQ(g.indices[g.polygons[4].first + 2], 10u);
    EXPECT_EQ(g.indices[g.polygons[5].first + 2], 11u);
}

TEST(Gaussian, DeckVertexStartsWithGlDefaultNormal) {
    // size 1: the only cell's strip m[2][1], m[2][2], m[1][1], m[1][2]; only m[1][1] has a normal.
    // The first two calls have none and get GL's initial current normal (0, 0, 1); the last
    // inherits m[1][1]'s normal. (Later frames would start from the previous frame's last normal.)
    const Mesh g = shadestep::make_gaussian(1, NormalOption::deck_vertex);
    ASSERT_EQ(g.vertices.size(), 4u);
    const auto m = [](int i, int j) { return shadestep::deck_gaussian_point(1, i, j); };
    const glm::vec3 n11 = shadestep::deck_calculate_normal(m(1, 1), m(1, 2), m(2, 1));
    EXPECT_VEC3_EQ(g.vertices[0].normal, glm::vec3(0, 0, 1));
    EXPECT_VEC3_EQ(g.vertices[1].normal, glm::vec3(0, 0, 1));
    EXPECT_VEC3_EQ(g.vertices[2].normal, n11);
    EXPECT_VEC3_EQ(g.vertices[3].normal, n11);
    EXPECT_GT(n11.y, 0.5f);
}

TEST(Gaussian, AnalyticNormalsAreTheExactSurfaceNormal) {
    // y = exp(-x^2 - z^2): N = normalize(2xy, 1, 2zy). At m[1][2] = (0, e^-1, -1) (size 2):
    // (0, 1, -2e^-1) = (0, 1, -0.7357589), |.| = sqrt(1 + 0.5413411) = 1.2415076
    //   -> (0, 0.8054723, -0.5926334).
    const Mesh g = shadestep::make_gaussian(2, NormalOption::analytic);
    ASSERT_EQ(g.vertices.size(), 9u);  // shared: one vertex per drawn point
    const auto& v = g.vertices[shadestep::gaussian_position(2, 1, 2)];
    EXPECT_EQ(v.position, shadestep::gaussian_position(2, 1, 2));
    EXPECT_VEC3_NEAR(v.normal, 0.0f, 0.8054723f, -0.5926334f, 1e-6f);
    EXPECT_VEC3_NEAR(g.vertices[shadestep::gaussian_position(2, 2, 2)].normal, 0.0f, 1.0f, 0.0f, 0.0f);
}

TEST(Gaussian, AverageSharesVerticesAndFaceSplitsThem) {
    const Mesh avg = shadestep::make_gaussian(3, NormalOption::average);
    EXPECT_EQ(avg.vertices.size(), 16u);  // (size+1)^2
    const Mesh face = shadestep::make_gaussian(3, NormalOption::face);
    EXPECT_EQ(face.vertices.size(), 18u * 3u);  // one per corner
    for (const Polygon& p : face.polygons) {
        const glm::vec3 n = shadestep::face_normal(face, p);
        for (std::uint32_t k = 0; k < 3; ++k) EXPECT_VEC3_EQ(corner_normal(face, p, k), n);
    }
    // size 2, summit m[2][2] = (0,1,0): six triangles around it, N_V close to +y and unit.
    const Mesh two = shadestep::make_gaussian(2, NormalOption::average);
    const glm::vec3 c = two.vertices[shadestep::gaussian_position(2, 2, 2)].normal;
    EXPECT_NEAR(glm::length(c), 1.0f, 1e-6f);
    EXPECT_GT(c.y, 0.95f);
}

// ---------------------------------------------------------------------------------------------
// Normals: the deck's N_V and its weighted variants on a hand-made pyramid apex

// Apex A = (0,0,1) over E = (2,0,0) (pushed out: bigger faces), N = (0,1,0), W = (-1,0,0),
// S = (0,-1,0); faces (A,E,N), (A,N,W), (A,W,S), (A,S,E), counter-clockwise from outside.
// Newell vectors (= cross products): AEN (2,0,-1)x(0,1,-1) = (1,2,2), |.| = 3;
// ANW (-1,1,1), AWS (-1,-1,1), |.| = sqrt 3; ASE (1,-2,2), |.| = 3.
Mesh pyramid(NormalOption option) {
    auto r = shadestep::make_polygons({{0, 0, 1}, {2, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}}, {},
                                      {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}, option, "pyramid", "/mesh");
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    return std::move(r).value();
}

TEST(Normals, AverageAtPyramidApex) {
    // sum N_k = (1/3 - 2/sqrt3 + 1/3, 2/3 - 2/3, 2/3 + 2/sqrt3 + 2/3)
    //         = (-0.4880339, 0, 2.4880339), |sum| = 2.5354467 -> N_V = (-0.1924844, 0, 0.9813000).
    const Mesh m = pyramid(NormalOption::average);
    EXPECT_VEC3_NEAR(m.vertices[0].normal, -0.1924844f, 0.0f, 0.9813000f, 1e-6f);
    const auto ex = shadestep::explain_vertex_normal(m, 0, NormalOption::average);
    ASSERT_EQ(ex.faces, (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_VEC3_NEAR(ex.face_normals[0], 1.0f / 3, 2.0f / 3, 2.0f / 3, 1e-6f);
    EXPECT_VEC3_NEAR(ex.face_normals[1], -0.5773503f, 0.5773503f, 0.5773503f, 1e-6f);
    EXPECT_EQ(ex.weights, (std::vector<float>{1, 1, 1, 1}));
    EXPECT_VEC3_NEAR(ex.sum, -0.4880339f, 0.0f, 2.4880339f, 1e-6f);
    EXPECT_VEC3_EQ(ex.N_V, m.vertices[0].normal);  // the same computation
}

TEST(Normals, AreaWeightedAtPyramidApex) {
    // Areas 1.5, sqrt3/2, sqrt3/2, 1.5; sum area_k N_k = (sum of Newell vectors) / 2
    //   = ((1 - 1 - 1 + 1), (2 + 1 - 1 - 2), (2 + 1 + 1 + 2)) / 2 = (0, 0, 3) -> N_V = (0, 0, 1):
    // around a closed fan the area vectors add up to the base's, whatever the bigger face.
    const Mesh m = pyramid(NormalOption::area_weighted);
    EXPECT_VEC3_NEAR(m.vertices[0].normal, 0.0f, 0.0f, 1.0f, 1e-6f);
    const auto ex = shadestep::explain_vertex_normal(m, 0, NormalOption::area_weighted);
    ASSERT_EQ(ex.weights.size(), 4u);
    EXPECT_NEAR(ex.weights[0], 1.5f, 1e-6f);
    EXPECT_NEAR(ex.weights[1], 0.8660254f, 1e-6f);
    EXPECT_NEAR(ex.weights[3], 1.5f, 1e-6f);
    EXPECT_VEC3_NEAR(ex.sum, 0.0f, 0.0f, 3.0f, 1e-5f);
    EXPECT_VEC3_EQ(ex.N_V, m.vertices[0].normal);
}

TEST(Normals, AngleWeightedAtPyramidApex) {
    // Apex angles: AEN and ASE acos(1/(sqrt5 sqrt2)) = acos(1/sqrt10) = 1.2490458;
    // ANW and AWS acos(1/2) = pi/3 = 1.0471976. sum = (2a/3 - 2b/sqrt3, 0, 4a/3 + 2b/sqrt3)
    //   = (-0.3765024, 0, 2.8745939), |sum| = 2.8991456 -> N_V = (-0.1298667, 0, 0.9915315).
    const Mesh m = pyramid(NormalOption::angle_weighted);
    EXPECT_VEC3_NEAR(m.vertices[0].normal, -0.1298667f, 0.0f, 0.9915315f, 1e-6f);
    const auto ex = shadestep::explain_vertex_normal(m, 0, NormalOption::angle_weighted);
    ASSERT_EQ(ex.weights.size(), 4u);
    EXPECT_NEAR(ex.weights[0], 1.2490458f, 1e-6f);
    EXPECT_NEAR(ex.weights[1], 1.0471976f, 1e-6f);
    EXPECT_VEC3_NEAR(ex.sum, -0.3765024f, 0.0f, 2.8745939f, 1e-5f);
    EXPECT_VEC3_EQ(ex.N_V, m.vertices[0].normal);
}

TEST(Normals, ExplainMatchesComputeEverywhere) {
    for (NormalOption option : {NormalOption::average, NormalOption::area_weighted, NormalOption::angle_weighted}) {
        const Mesh g = shadestep::make_gaussian(4, option);
        for (std::uint32_t p = 0; p < g.positions.size(); ++p) {
            EXPECT_VEC3_EQ(shadestep::explain_vertex_normal(g, p, option).N_V, g.vertices[p].normal);
        }
    }
}

TEST(Normals, CancellingNormalsGiveZeroNotNaN) {
    // The same triangle twice with opposite windings: N_1 + N_2 = (0,0,1) + (0,0,-1) = 0.
    for (NormalOption option : {NormalOption::average, NormalOption::area_weighted, NormalOption::angle_weighted}) {
        auto r = shadestep::make_polygons({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, {{0, 1, 2}, {0, 2, 1}}, option, "", "/mesh");
        ASSERT_TRUE(r.ok());
        for (const auto& v : r->vertices) {
            EXPECT_TRUE(is_finite(v.normal));
            EXPECT_VEC3_EQ(v.normal, glm::vec3(0.0f));
        }
        const auto ex = shadestep::explain_vertex_normal(*r, 0, option);
        EXPECT_EQ(ex.faces.size(), 2u);
        EXPECT_VEC3_EQ(ex.N_V, glm::vec3(0.0f));
    }
}

TEST(Normals, DegenerateFacesContributeNothing) {
    // Triangle (0,1,2) in z = 0 plus a collinear sliver (0,1,3) sharing corners 0 and 1.
    auto r = shadestep::make_polygons({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}}, {}, {{0, 1, 2}, {0, 1, 3}},
                                      NormalOption::average, "", "/mesh");
    ASSERT_TRUE(r.ok());
    EXPECT_VEC3_EQ(shadestep::face_normal(*r, r->polygons[1]), glm::vec3(0.0f));
    EXPECT_VEC3_NEAR(r->vertices[0].normal, 0.0f, 0.0f, 1.0f, 0.0f);
    EXPECT_VEC3_EQ(r->vertices[3].normal, glm::vec3(0.0f));  // only the sliver touches it
    for (const auto& v : r->vertices) EXPECT_TRUE(is_finite(v.normal));
}

TEST(Normals, FaceOptionGivesEachCornerItsPolygonsNormal) {
    const Mesh m = pyramid(NormalOption::face);
    ASSERT_EQ(m.vertices.size(), 12u);  // split: 4 triangles x 3 corners
    for (std::uint32_t c = 0; c < m.indices.size(); ++c) EXPECT_EQ(m.indices[c], c);
    EXPECT_VEC3_NEAR(corner_normal(m, m.polygons[0], 0), 1.0f / 3, 2.0f / 3, 2.0f / 3, 1e-6f);
    EXPECT_VEC3_NEAR(corner_normal(m, m.polygons[3], 2), 1.0f / 3, -2.0f / 3, 2.0f / 3, 1e-6f);
    // The apex position is still shared topology: all four polygons' corner 0 sit on position 0.
    for (const Polygon& p : m.polygons) EXPECT_EQ(m.vertices[m.indices[p.first]].position, 0u);
}

// ---------------------------------------------------------------------------------------------
// Mesh basics: Newell, options, fan, explicit polygons, the deck triangle

TEST(Mesh, NewellNormalAndArea) {
    // Quad (0,0)(2,0)(2,1)(0,1) counter-clockwise in z = 0: area 2, Newell vector (0,0,4).
    auto r = shadestep::make_polygons({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}}, {},
                                      {{0, 1, 2, 3}, {3, 2, 1, 0}, {4, 2, 5}, {0, 4, 1}}, NormalOption::average, "", "/m");
    ASSERT_TRUE(r.ok());
    EXPECT_VEC3_NEAR(shadestep::face_area_vector(*r, r->polygons[0]), 0.0f, 0.0f, 4.0f, 0.0f);
    EXPECT_VEC3_NEAR(shadestep::face_normal(*r, r->polygons[0]), 0.0f, 0.0f, 1.0f, 0.0f);
    EXPECT_VEC3_NEAR(shadestep::face_normal(*r, r->polygons[1]), 0.0f, 0.0f, -1.0f, 0.0f);  // clockwise
    // (1,0,0) (2,1,0) (0,0,1): (1,1,0) x (-1,0,1) = (1,-1,1), unit (1,-1,1)/sqrt3.
    EXPECT_VEC3_NEAR(shadestep::face_area_vector(*r, r->polygons[2]), 1.0f, -1.0f, 1.0f, 1e-6f);
    EXPECT_VEC3_NEAR(shadestep::face_normal(*r, r->polygons[2]), 0.5773503f, -0.5773503f, 0.5773503f, 1e-6f);
    EXPECT_VEC3_EQ(shadestep::face_normal(*r, r->polygons[3]), glm::vec3(0.0f));  // collinear
}

TEST(Mesh, NormalOptionNames) {
    const std::pair<const char*, NormalOption> names[] = {
        {"average", NormalOption::average},     {"area", NormalOption::area_weighted},
        {"angle", NormalOption::angle_weighted}, {"face", NormalOption::face},
        {"deck-face", NormalOption::deck_face}, {"deck-vertex", NormalOption::deck_vertex},
        {"analytic", NormalOption::analytic},   {"file", NormalOption::file}};
    for (const auto& [name, option] : names) {
        NormalOption parsed = option == NormalOption::file ? NormalOption::average : NormalOption::file;  // anything else
        EXPECT_TRUE(shadestep::parse_normal_option(name, &parsed)) << name;
        EXPECT_EQ(parsed, option) << name;
        EXPECT_STREQ(shadestep::to_string(option), name);
    }
    NormalOption untouched = NormalOption::face;
    EXPECT_FALSE(shadestep::parse_normal_option("area_weighted", &untouched));
    EXPECT_FALSE(shadestep::parse_normal_option("Average", &untouched));
    EXPECT_EQ(untouched, NormalOption::face);
}

TEST(Mesh, OptionSupportPerSource) {
    using shadestep::MeshSource;
    EXPECT_TRUE(shadestep::normal_option_supported(MeshSource::gaussian, NormalOption::deck_vertex));
    EXPECT_FALSE(shadestep::normal_option_supported(MeshSource::gaussian, NormalOption::file));
    EXPECT_TRUE(shadestep::normal_option_supported(MeshSource::sphere, NormalOption::analytic));
    EXPECT_FALSE(shadestep::normal_option_supported(MeshSource::sphere, NormalOption::deck_face));
    EXPECT_TRUE(shadestep::normal_option_supported(MeshSource::obj, NormalOption::file));
    EXPECT_FALSE(shadestep::normal_option_supported(MeshSource::obj, NormalOption::analytic));
}

TEST(Mesh, TriangulateFanKeepsOrder) {
    // Pentagon p0..p4 -> (p0,p1,p2), (p0,p2,p3), (p0,p3,p4); the following triangle is copied.
    auto r = shadestep::make_polygons({{0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {1, 2, 0}, {-1, 1, 0}, {5, 0, 0}}, {},
                                      {{0, 1, 2, 3, 4}, {1, 5, 2}}, NormalOption::average, "", "/m");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->triangle_count(), 4u);
    std::vector<std::uint32_t> source;
    const Mesh t = shadestep::triangulate_fan(*r, &source);
    ASSERT_EQ(t.polygons.size(), 4u);
    EXPECT_EQ(t.triangle_count(), 4u);
    EXPECT_EQ(source, (std::vector<std::uint32_t>{0, 0, 0, 1}));
    const std::vector<std::uint32_t> expected = {0, 1, 2, 0, 2, 3, 0, 3, 4, 1, 5, 2};
    EXPECT_EQ(t.indices, expected);
    for (const Polygon& p : t.polygons) EXPECT_EQ(p.count, 3u);
    EXPECT_EQ(t.vertices.size(), r->vertices.size());
    EXPECT_EQ(shadestep::triangulate_fan(*r).indices, expected);
}

TEST(Mesh, MakePolygonsUsesGivenNormalsAsTheyAre) {
    auto r = shadestep::make_polygons({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 2}, {0, 1, 0}, {1, 0, 0}}, {{0, 1, 2}},
                                      NormalOption::face, "f.json", "/mesh");
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->vertices.size(), 3u);
    EXPECT_VEC3_EQ(r->vertices[0].normal, glm::vec3(0, 0, 2));  // not renormalized
    EXPECT_VEC3_EQ(r->vertices[2].normal, glm::vec3(1, 0, 0));
}

TEST(Mesh, MakePolygonsErrorsNameThePlace) {
    const float inf = INFINITY, nan = NAN;
    struct Case {
        std::vector<glm::vec3> positions, normals;
        std::vector<std::vector<std::uint32_t>> polygons;
        NormalOption option;
        std::string place, reason_part;
    };
    const std::vector<glm::vec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const Case cases[] = {
        {{{0, 0, 0}, {1, 0, nan}, {0, 1, 0}}, {}, {{0, 1, 2}}, NormalOption::average, "/mesh/positions/1/2", "finite"},
        {tri, {}, {{0, 1, 2}, {0, 1, 3}}, NormalOption::average, "/mesh/polygons/1/2", "out of range"},
        {tri, {}, {{0, 1}}, NormalOption::average, "/mesh/polygons/0", "at least 3"},
        {tri, {}, {}, NormalOption::average, "/mesh/polygons", "at least one"},
        {tri, {{0, 0, 1}}, {{0, 1, 2}}, NormalOption::average, "/mesh/normals", "one normal per position"},
        {tri, {{0, 0, 1}, {0, inf, 1}, {0, 0, 1}}, {{0, 1, 2}}, NormalOption::file, "/mesh/normals/1/1", "finite"},
        {tri, {}, {{0, 1, 2}}, NormalOption::file, "/mesh", "needs a \"normals\" array"},
        {tri, {}, {{0, 1, 2}}, NormalOption::deck_vertex, "/mesh", "does not apply"},
        {tri, {}, {std::vector<std::uint32_t>(65, 0)}, NormalOption::average, "/mesh/polygons/0", "at most 64"},
    };
    for (const Case& c : cases) {
        auto r = shadestep::make_polygons(c.positions, c.normals, c.polygons, c.option, "scene.json", "/mesh");
        ASSERT_FALSE(r.ok()) << c.place;
        EXPECT_EQ(r.error().file, "scene.json");
        EXPECT_EQ(r.error().place, c.place);
        EXPECT_NE(r.error().reason.find(c.reason_part), std::string::npos) << r.error().reason;
    }
}

TEST(Mesh, DeckTriangle) {
    const Mesh t = shadestep::make_deck_triangle();
    ASSERT_EQ(t.polygons.size(), 1u);
    ASSERT_EQ(t.polygons[0].count, 3u);
    EXPECT_VEC3_EQ(t.corner_position(t.polygons[0], 0), glm::vec3(0.2f, 0.95f, 0.0f));
    EXPECT_VEC3_EQ(t.corner_position(t.polygons[0], 1), glm::vec3(0.4f, 0.06f, 0.0f));
    EXPECT_VEC3_EQ(t.corner_position(t.polygons[0], 2), glm::vec3(0.92f, 0.65f, 0.0f));
    // normalize(-0.35, 0.3, 1): |.| = sqrt(0.1225 + 0.09 + 1) = 1.1011358 -> (-0.3178536, 0.2724460, 0.9081532)
    EXPECT_VEC3_NEAR(corner_normal(t, t.polygons[0], 0), -0.3178536f, 0.2724460f, 0.9081532f, 1e-6f);
    // normalize(0.05, -0.45, 1): |.| = sqrt(0.0025 + 0.2025 + 1) = 1.0977249
    EXPECT_VEC3_NEAR(corner_normal(t, t.polygons[0], 1), 0.0455488f, -0.4099388f, 0.9109750f, 1e-6f);
    // normalize(0.5, 0.25, 1): |.| = sqrt(0.25 + 0.0625 + 1) = 1.1456439
    EXPECT_VEC3_NEAR(corner_normal(t, t.polygons[0], 2), 0.4364358f, 0.2182179f, 0.8728716f, 1e-6f);
    // On 16x12 pixels with glOrtho(0,1,0,1,-1,1): 1 at (3.2, 11.4) top, 2 at (6.4, 0.72) bottom,
    // 3 at (14.72, 7.8) right; counter-clockwise, so its Newell normal is +z (front-facing).
    EXPECT_GT(shadestep::face_normal(t, t.polygons[0]).z, 0.99f);
}

// ---------------------------------------------------------------------------------------------
// Sphere

TEST(Sphere, CountsAndOutwardWinding) {
    const int slices = 8, stacks = 6;
    const Mesh s = shadestep::make_sphere(slices, stacks, 2.0f, NormalOption::average);
    EXPECT_EQ(s.positions.size(), 2u + 8u * 5u);
    EXPECT_EQ(s.polygons.size(), static_cast<std::size_t>(2 * slices * (stacks - 1)));  // caps 2*8, bands 2*8*4
    for (const Polygon& p : s.polygons) {
        ASSERT_EQ(p.count, 3u);
        const glm::vec3 centroid = (s.corner_position(p, 0) + s.corner_position(p, 1) + s.corner_position(p, 2)) / 3.0f;
        EXPECT_GT(glm::dot(shadestep::face_normal(s, p), glm::normalize(centroid)), 0.9f);
    }
    for (const auto& v : s.vertices) {
        EXPECT_NEAR(glm::length(s.positions[v.position]), 2.0f, 1e-5f);
        EXPECT_GT(glm::dot(v.normal, glm::normalize(s.positions[v.position])), 0.97f);  // averaged, close to radial
    }
}

TEST(Sphere, AnalyticNormalsAreUnitAndRadial) {
    const Mesh s = shadestep::make_sphere(12, 7, 3.0f, NormalOption::analytic);
    for (const auto& v : s.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
        const glm::vec3 radial = s.positions[v.position] / 3.0f;
        EXPECT_VEC3_NEAR(v.normal, radial.x, radial.y, radial.z, 1e-6f);
    }
    EXPECT_VEC3_EQ(s.vertices.front().normal, glm::vec3(0, 1, 0));   // north pole
    EXPECT_VEC3_EQ(s.vertices.back().normal, glm::vec3(0, -1, 0));   // south pole
}

// ---------------------------------------------------------------------------------------------
// OBJ

TEST(Obj, QuadAndTriangleKeepPolygonsWithFileNormals) {
    auto r = shadestep::load_obj(kData + "/quad_tri.obj", NormalOption::file, "quad_tri.obj");
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Mesh& m = *r;
    ASSERT_EQ(m.polygons.size(), 2u);
    EXPECT_EQ(m.polygons[0].count, 4u);  // not triangulated
    EXPECT_EQ(m.polygons[1].count, 3u);
    EXPECT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.vertices.size(), 7u);  // distinct (v, vn): 1/1 2/1 3/1 4/1 2/2 5/2 3/2
    // The triangle through relative indices -4, -1, -3 after 5 vertices: vertices 2, 5, 3.
    EXPECT_VEC3_EQ(m.corner_position(m.polygons[1], 0), glm::vec3(1, 0, 0));
    EXPECT_VEC3_EQ(m.corner_position(m.polygons[1], 1), glm::vec3(2, 0, 0));
    EXPECT_VEC3_EQ(m.corner_position(m.polygons[1], 2), glm::vec3(1, 1, 0));
    for (std::uint32_t k = 0; k < 4; ++k) EXPECT_VEC3_EQ(corner_normal(m, m.polygons[0], k), glm::vec3(0, 0, 1));
    for (std::uint32_t k = 0; k < 3; ++k) EXPECT_VEC3_EQ(corner_normal(m, m.polygons[1], k), glm::vec3(0.6f, 0, 0.8f));
    EXPECT_EQ(m.triangle_count(), 3u);
}

TEST(Obj, ComputedNormalsShareOneVertexPerPosition) {
    auto r = shadestep::load_obj(kData + "/quad_tri.obj", NormalOption::average, "quad_tri.obj");
    ASSERT_TRUE(r.ok()) << r.error().message();
    ASSERT_EQ(r->vertices.size(), 5u);
    for (const auto& v : r->vertices) EXPECT_VEC3_NEAR(v.normal, 0.0f, 0.0f, 1.0f, 0.0f);  // all faces CCW in z = 0
    // Vertex 2 (1,0,0) is shared by the quad and the triangle.
    EXPECT_EQ(shadestep::explain_vertex_normal(*r, 1, NormalOption::average).faces, (std::vector<std::uint32_t>{0, 1}));
}

TEST(Obj, AcceptsCommonSyntaxVariants) {
    // BOM, CRLF, tabs, trailing comments, "+1.5" ".5" "-1e-1", v with w and with colours,
    // v/vt/vn with relative vt/vn, a forward reference (face 2 uses vertex 4, defined after it).
    auto r = shadestep::load_obj(kData + "/syntax_variants.obj", NormalOption::average, "syntax_variants.obj");
    ASSERT_TRUE(r.ok()) << r.error().message();
    ASSERT_EQ(r->positions.size(), 4u);
    EXPECT_VEC3_EQ(r->positions[0], glm::vec3(1.5f, 0.5f, -0.1f));
    EXPECT_VEC3_EQ(r->positions[1], glm::vec3(2, 0, 0));
    EXPECT_VEC3_EQ(r->positions[2], glm::vec3(0, 2, 0));
    ASSERT_EQ(r->polygons.size(), 2u);
    EXPECT_VEC3_EQ(r->corner_position(r->polygons[1], 0), glm::vec3(0, 0, 0));
    // With `file`, the second face (line 10) has no vn.
    auto f = shadestep::load_obj(kData + "/syntax_variants.obj", NormalOption::file, "syntax_variants.obj");
    ASSERT_FALSE(f.ok());
    EXPECT_EQ(f.error().place, "line 10");
}

TEST(Obj, MalformedFilesNameLineAndReason) {
    struct Case {
        const char* file;
        NormalOption option;
        const char* place;
        const char* reason_part;
    };
    const Case cases[] = {
        {"bad_number.obj", NormalOption::average, "line 3", "'abc' is not a number"},
        {"nan.obj", NormalOption::average, "line 2", "NaN"},
        {"index_zero.obj", NormalOption::average, "line 5", "index 0"},
        {"index_out_of_range.obj", NormalOption::average, "line 4", "vertex index 4 in corner 3 ('4') is out of range: the file has 3 vertices"},
        {"relative_out_of_range.obj", NormalOption::average, "line 4", "relative vertex index -4"},
        {"two_corners.obj", NormalOption::average, "line 5", "at least 3 corners, found 2"},
        {"missing_vn.obj", NormalOption::file, "line 6", "corner 1 has none"},
        {"crlf_bad_normal.obj", NormalOption::average, "line 4", "exactly 3 numbers, found 2"},
        {"too_many_corners.obj", NormalOption::average, "line 67", "at most 64 corners, found 65"},
        {"no_faces.obj", NormalOption::average, "", "no faces"},
    };
    for (const Case& c : cases) {
        auto r = shadestep::load_obj(kData + "/bad_obj/" + c.file, c.option, c.file);
        ASSERT_FALSE(r.ok()) << c.file;
        EXPECT_EQ(r.error().file, c.file);
        EXPECT_EQ(r.error().place, c.place) << c.file << ": " << r.error().message();
        EXPECT_NE(r.error().reason.find(c.reason_part), std::string::npos) << c.file << ": " << r.error().message();
    }
    // The same missing-vn file is fine when normals are computed.
    EXPECT_TRUE(shadestep::load_obj(kData + "/bad_obj/missing_vn.obj", NormalOption::average, "m").ok());
}

TEST(Obj, MissingFileDirectoryAndUnsupportedOption) {
    auto missing = shadestep::load_obj(kData + "/bad_obj/does_not_exist.obj", NormalOption::average, "nope.obj");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message(), "nope.obj: file not found");
    auto dir = shadestep::load_obj(kData + "/bad_obj", NormalOption::average, "bad_obj");
    ASSERT_FALSE(dir.ok());
    EXPECT_NE(dir.error().reason.find("directory"), std::string::npos);
    auto option = shadestep::load_obj(kData + "/quad_tri.obj", NormalOption::deck_face, "quad_tri.obj");
    ASSERT_FALSE(option.ok());
    EXPECT_NE(option.error().reason.find("\"deck-face\" does not apply"), std::string::npos);
}

}  // namespace
