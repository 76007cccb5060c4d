// The deck's Gouraud figure, number by number. Every expectation is computed here, in double,
// straight from the deck's formulas and the scene's data (vertices 1, 2, 3, the light, the
// material), independently of the core's own code:
//   I  = ka*Ia + Il [kd (N.L) + ks (N.H)^ns]                       at each vertex
//   I4 = (y4 - y2)/(y1 - y2) I1 + (y1 - y4)/(y1 - y2) I2            along edge 1-2
//   I5 = (y5 - y2)/(y3 - y2) I3 + (y3 - y5)/(y3 - y2) I2            along edge 3-2
//   Ip = (x5 - xp)/(x5 - x4) I4 + (xp - x4)/(x5 - x4) I5            along the scanline
// and the same for N (Phong), renormalized at p.
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"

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

// The triangle of make_deck_triangle(), in object space = glOrtho(0,1,0,1) on 16x12 pixels.
const D3 kP1{0.2, 0.95, 0}, kP2{0.4, 0.06, 0}, kP3{0.92, 0.65, 0};
const D3 kN1 = unit({-0.35, 0.3, 1}), kN2 = unit({0.05, -0.45, 1}), kN3 = unit({0.5, 0.25, 1});
// Window coordinates: x_w = 16 x, y_w = 12 y.
double wx(D3 p) { return 16.0 * p[0]; }
double wy(D3 p) { return 12.0 * p[1]; }

// The deck's model for the scene's single directional light (ambient of the light black):
// I = ka*Ia + Il [kd (N.L) + ks (N.H)^ns], ka = 0.2, Ia = 0.2, kd = (0.9, 0.5, 0.2), ks = 0.6,
// ns = 20, Il = 1, L = normalize(0.3, 0.4, 1), infinite viewer V = (0,0,1), H = normalize(L + V).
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

struct Expected {
    double x4, x5, w1, w2, w3, w2b;  // edge weights of points 4 (1-2) and 5 (3-2)
};
Expected deck_scanline(double y) {
    Expected e;
    e.w1 = (y - wy(kP2)) / (wy(kP1) - wy(kP2));
    e.w2 = (wy(kP1) - y) / (wy(kP1) - wy(kP2));
    e.w3 = (y - wy(kP2)) / (wy(kP3) - wy(kP2));
    e.w2b = (wy(kP3) - y) / (wy(kP3) - wy(kP2));
    e.x4 = e.w1 * wx(kP1) + e.w2 * wx(kP2);
    e.x5 = e.w3 * wx(kP3) + e.w2b * wx(kP2);
    return e;
}

const PixelTrace* find_pixel(const Recording& r, int x, int y, PixelTrace* out) {
    const auto steps = r.steps_at_pixel(x, y);
    if (steps.size() != 1) return nullptr;
    *out = explain_pixel(r, r.step(steps[0]).index);
    return out;
}

}  // namespace

TEST(DeckTriangle, GouraudPointsFourFiveAndP) {
    const Scene s = deck_triangle_scene(Method::gouraud);
    TraceFilter f;
    f.row = 4;  // the scanline through y = 4.5, below vertex 3: it crosses edges 1-2 and 3-2
    Result<Traced> t = render_traced(s, f);
    ASSERT_TRUE(t.ok());
    const Recording& r = t->recording;
    ASSERT_EQ(r.scanline_count(), 1u);
    const ScanlineTrace& sl = r.scanline(0);
    const auto v = r.polygon_vertices(0);
    const Expected e = deck_scanline(4.5);
    // By hand: w1 = (4.5 - 0.72)/(11.4 - 0.72) = 0.35393, x4 = 0.35393*3.2 + 0.64607*6.4 = 5.26742.
    EXPECT_NEAR(e.x4, 5.26742, 1e-5);
    EXPECT_NEAR(e.x5, 10.84203, 1e-5);  // w3 = 3.78/7.08 = 0.53390: 0.53390*14.72 + 0.46610*6.4
    EXPECT_EQ(v[sl.p4.top].label, 1);
    EXPECT_EQ(v[sl.p4.bottom].label, 2);
    EXPECT_EQ(v[sl.p5.top].label, 3);
    EXPECT_EQ(v[sl.p5.bottom].label, 2);
    EXPECT_NEAR(sl.p4.x, e.x4, 1e-5);
    EXPECT_NEAR(sl.p5.x, e.x5, 1e-5);
    EXPECT_NEAR(sl.p4.w_top, e.w1, 1e-6);
    EXPECT_NEAR(sl.p5.w_top, e.w3, 1e-6);

    const D3 I1 = deck_I(kN1), I2 = deck_I(kN2), I3 = deck_I(kN3);
    const D3 I4 = add(mul(e.w1, I1), mul(e.w2, I2));
    const D3 I5 = add(mul(e.w3, I3), mul(e.w2b, I2));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(v[0].I[c], I1[std::size_t(c)], 1e-5) << "I1 channel " << c;
        EXPECT_NEAR(sl.p4.I[c], I4[std::size_t(c)], 1e-5) << "I4 channel " << c;
        EXPECT_NEAR(sl.p5.I[c], I5[std::size_t(c)], 1e-5) << "I5 channel " << c;
    }
    // Pixel p = (8, 4), centre xp = 8.5.
    PixelTrace p;
    ASSERT_NE(find_pixel(r, 8, 4, &p), nullptr);
    const double a4 = (e.x5 - 8.5) / (e.x5 - e.x4), a5 = (8.5 - e.x4) / (e.x5 - e.x4);
    const D3 Ip = add(mul(a4, I4), mul(a5, I5));
    EXPECT_NEAR(p.sample.w4, a4, 1e-6);
    EXPECT_NEAR(p.sample.w5, a5, 1e-6);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.sample.I[c], Ip[std::size_t(c)], 1e-5) << "Ip channel " << c;
    // And the 8-bit value is round-to-nearest of 255 * Ip.
    EXPECT_EQ(p.sample.rgba.r, int(std::nearbyint(255.0 * Ip[0])));
    EXPECT_EQ(p.sample.rgba.g, int(std::nearbyint(255.0 * Ip[1])));
    EXPECT_EQ(p.sample.rgba.b, int(std::nearbyint(255.0 * Ip[2])));
}

TEST(DeckTriangle, PhongNormalsFourFiveAndP) {
    const Scene s = deck_triangle_scene(Method::phong);
    TraceFilter f;
    f.row = 4;
    f.column = 8;
    Result<Traced> t = render_traced(s, f);
    ASSERT_TRUE(t.ok());
    const Recording& r = t->recording;
    ASSERT_EQ(r.pixels.size(), 1u);
    const ScanlineTrace& sl = r.scanline(0);
    const Expected e = deck_scanline(4.5);
    // N4 = w1 N1 + w2 N2, N5 = w3 N3 + w2 N2, Np = a4 N4 + a5 N5, then Np / |Np|.
    const D3 N4 = add(mul(e.w1, kN1), mul(e.w2, kN2));
    const D3 N5 = add(mul(e.w3, kN3), mul(e.w2b, kN2));
    const double a4 = (e.x5 - 8.5) / (e.x5 - e.x4), a5 = (8.5 - e.x4) / (e.x5 - e.x4);
    const D3 Np = add(mul(a4, N4), mul(a5, N5));
    const D3 Nu = unit(Np);
    const PixelTrace p = explain_pixel(r, 0);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sl.p4.N[c], N4[std::size_t(c)], 1e-6) << "N4";
        EXPECT_NEAR(sl.p5.N[c], N5[std::size_t(c)], 1e-6) << "N5";
        EXPECT_NEAR(p.sample.N[c], Np[std::size_t(c)], 1e-6) << "Np before renormalization";
        EXPECT_NEAR(p.Np[c], Nu[std::size_t(c)], 1e-6) << "Np renormalized";
    }
    EXPECT_LT(std::sqrt(dot(Np, Np)), 1.0);  // interpolating unit normals shortens them
    // The model evaluated at p with the renormalized normal.
    const D3 Ip = deck_I(Nu);
    ASSERT_TRUE(p.lit_here);
    ASSERT_EQ(p.lighting.lights.size(), 1u);
    EXPECT_NEAR(p.lighting.lights[0].N_dot_L, dot(Nu, unit({0.3, 0.4, 1.0})), 1e-6);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.sample.color[c], Ip[std::size_t(c)], 1e-5) << "Ip channel " << c;
}

TEST(DeckTriangle, FlatUsesTheProvokingVertex) {
    // OpenGL's default: the last vertex (3) provides the colour of the whole triangle.
    Scene s = deck_triangle_scene(Method::flat);
    const Framebuffer img = render(s);
    const D3 I3 = deck_I(kN3);
    const Rgba8 c = img.at(8, 4);
    EXPECT_EQ(c.r, int(std::nearbyint(255.0 * I3[0])));
    EXPECT_EQ(c.g, int(std::nearbyint(255.0 * I3[1])));
    EXPECT_EQ(img.at(6, 9), c);  // same colour everywhere inside
    s.shading.flat_vertex = FlatVertex::first;
    const D3 I1 = deck_I(kN1);
    EXPECT_EQ(render(s).at(8, 4).g, int(std::nearbyint(255.0 * I1[1])));
}
