// Phong's original specular, the deck's "V·R (ou N·H)": lighting "phong-reflection" computes
//   I = ka*Ia + Il [kd max(N.L, 0) + ks max(R.V, 0)^ns],  R = 2 (N.L) N - L
// (zero specular where N.L <= 0), everything else as the fixed-function equation. The expected
// values are computed here in double from that formula and the deck triangle's data, as
// test_deck_triangle.cpp does for N.H; the option is read from a scene file and refused by the
// OpenGL reference, which has no such equation.
#include "shadestep/lighting.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace shadestep;

namespace {

using D3 = std::array<double, 3>;
D3 add(D3 a, D3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
D3 mul(double k, D3 a) { return {k * a[0], k * a[1], k * a[2]}; }
double dot(D3 a, D3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 unit(D3 a) { return mul(1.0 / std::sqrt(dot(a, a)), a); }

// The deck triangle's normals and light (make_deck_triangle, deck_triangle_scene).
const D3 kN1 = unit({-0.35, 0.3, 1}), kN2 = unit({0.05, -0.45, 1}), kN3 = unit({0.5, 0.25, 1});
const D3 kL = unit({0.3, 0.4, 1.0});
const D3 kV{0, 0, 1};  // the infinite viewer

struct Spec {
    double R_dot_V, power;
    D3 I;
};
// The deck's model with R.V: ka = 0.2, Ia = 0.2, kd = (0.9, 0.5, 0.2), ks = 0.6, ns = 20.
Spec phong_rv(D3 N) {
    const double NL = dot(N, kL);
    const D3 R = add(mul(2.0 * NL, N), mul(-1.0, kL));
    Spec s;
    s.R_dot_V = dot(R, kV);
    s.power = std::pow(std::max(s.R_dot_V, 0.0), 20.0);
    const double spec = NL > 0 ? s.power : 0.0;
    const D3 kd{0.9, 0.5, 0.2};
    for (int c = 0; c < 3; ++c) s.I[std::size_t(c)] = std::min(0.2 * 0.2 + kd[std::size_t(c)] * std::max(NL, 0.0) + 0.6 * spec, 1.0);
    return s;
}
double blinn_power(D3 N) { return std::pow(std::max(dot(N, unit(add(kL, kV))), 0.0), 20.0); }

}  // namespace

TEST(PhongReflection, VertexColoursFollowRDotV) {
    Scene s = deck_triangle_scene(Method::gouraud);
    s.shading.lighting = LightingForm::phong_reflection;
    Result<Traced> t = render_traced(s, TraceFilter{});
    ASSERT_TRUE(t.ok()) << t.error().message();
    const std::vector<WindowVertex> vs = t->recording.polygon_vertices(0);
    ASSERT_EQ(vs.size(), 3u);
    const D3 normals[3] = {kN1, kN2, kN3};
    for (std::uint32_t k = 0; k < 3; ++k) {
        const Spec want = phong_rv(normals[k]);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(vs[k].I[c], want.I[std::size_t(c)], 1e-5) << "I" << k + 1 << " channel " << c;
        Illumination ill;
        ASSERT_TRUE(explain_vertex(t->recording, 0, k, &ill));
        ASSERT_EQ(ill.lights.size(), 1u);
        EXPECT_NEAR(ill.lights[0].R_dot_V, want.R_dot_V, 1e-6);
        EXPECT_NEAR(ill.lights[0].specular_power, want.power, 1e-5);
        // R is the reflection of L: unit length for a unit N, and N.R = N.L.
        const glm::vec3 R = ill.lights[0].R;
        EXPECT_NEAR(glm::length(R), 1.0f, 1e-5f);
        EXPECT_NEAR(double(glm::dot(R, ill.N)), double(ill.lights[0].N_dot_L), 1e-5);
    }
}

TEST(PhongReflection, RDotVGivesASmallerTermThanNDotHAndWiderHighlights) {
    // For the same N, L, V: the angle between R and V is twice the one between N and H (in the
    // plane of L and V), so (R.V)^ns <= (N.H)^ns wherever the light is in front.
    for (const D3& N : {kN1, kN2, kN3, unit({0.2, 0.3, 1.0})}) {
        EXPECT_LE(phong_rv(N).power, blinn_power(N) + 1e-12);
    }
    // At a Phong pixel the core's term is the formula's, with the renormalized Np.
    Scene s = deck_triangle_scene(Method::phong);
    s.shading.lighting = LightingForm::phong_reflection;
    TraceFilter f;
    f.row = 4;
    f.column = 8;
    Result<Traced> t = render_traced(s, f);
    ASSERT_TRUE(t.ok()) << t.error().message();
    ASSERT_EQ(t->recording.pixels.size(), 1u);
    const PixelTrace p = explain_pixel(t->recording, 0);
    const D3 Np = unit({p.Np.x, p.Np.y, p.Np.z});
    const Spec want = phong_rv(Np);
    ASSERT_TRUE(p.lit_here);
    EXPECT_NEAR(p.lighting.lights[0].R_dot_V, want.R_dot_V, 1e-5);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.sample.color[c], want.I[std::size_t(c)], 1e-5) << "channel " << c;
}

TEST(PhongReflection, ReadFromASceneFileAndNamedBack) {
    LightingForm f{};
    ASSERT_TRUE(parse_lighting_form("phong-reflection", &f));
    EXPECT_EQ(f, LightingForm::phong_reflection);
    EXPECT_STREQ(to_string(LightingForm::phong_reflection), "phong-reflection");
    EXPECT_TRUE(fixed_equation(LightingForm::phong_reflection));
    EXPECT_FALSE(fixed_equation(LightingForm::deck_shader));
}
