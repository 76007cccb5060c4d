// The illumination model against hand-computed values of
//   I = ka*Ia + sum_l Il [ kd (N.L) + ks (N.H)^ns ]   in OpenGL 2.1's fixed-function form.
#include "shadestep/color.hpp"
#include "shadestep/lighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace shadestep;

namespace {
LightingSetup setup_with(const std::vector<Light>& lights, Material m = {}, LightModel lm = {},
                         LightingForm form = LightingForm::fixed_function) {
    return LightingSetup{lights, lm, m, form};
}
}  // namespace

TEST(Lighting, DefaultStateMatchesOpenGL) {
    // GL defaults: light 0 directional along +z, diffuse 1; material ambient 0.2, diffuse 0.8;
    // light model ambient 0.2. N = +z: 0.2*0.2 + 0.8*1 = 0.84 -> round(214.2) = 214. N = -z: 0.04 -> 10.
    const std::vector<Light> lights{Light{}};
    const LightingSetup s = setup_with(lights);
    const glm::vec4 front = illuminate(s, {0, 0, 0}, {0, 0, 1});
    EXPECT_FLOAT_EQ(front.r, 0.84f);
    EXPECT_EQ(unorm8(front.r), 214);
    EXPECT_EQ(unorm8(illuminate(s, {0, 0, 0}, {0, 0, -1}).g), 10);
    EXPECT_FLOAT_EQ(front.a, 1.0f);  // alpha = the material diffuse alpha, 1 by default
}

TEST(Lighting, AlphaIsMaterialDiffuseAlpha) {
    Material m;
    m.diffuse.a = 0.25f;
    const std::vector<Light> lights{Light{}};
    EXPECT_FLOAT_EQ(illuminate(setup_with(lights, m), {0, 0, 0}, {0, 0, 1}).a, 0.25f);
}

TEST(Lighting, EveryTermIsReturned) {
    // Directional light at 60 degrees from N: N.L = cos 60 = 0.5.
    Light l;
    l.position = {0, std::sin(1.0471975512f), std::cos(1.0471975512f), 0};
    l.ambient = {0.1f, 0.1f, 0.1f, 1};
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 8;
    m.emission = {0.05f, 0, 0, 1};
    const std::vector<Light> lights{l};
    Illumination ex;
    const glm::vec4 c = illuminate(setup_with(lights, m), {0, 0, 0}, {0, 0, 1}, &ex);
    ASSERT_EQ(ex.lights.size(), 1u);
    const LightTerms& t = ex.lights[0];
    EXPECT_NEAR(t.N_dot_L, 0.5, 1e-6);
    // H bisects L (60 deg) and V = +z: 30 degrees from N, so N.H = cos 30.
    EXPECT_NEAR(t.N_dot_H, std::cos(M_PI / 6), 1e-6);
    EXPECT_NEAR(t.specular_power, std::pow(std::cos(M_PI / 6), 8), 1e-6);
    EXPECT_NEAR(t.ambient.r, 0.2 * 0.1, 1e-7);
    EXPECT_NEAR(t.diffuse.r, 0.5 * 0.8, 1e-6);
    EXPECT_NEAR(t.specular.r, std::pow(std::cos(M_PI / 6), 8), 1e-6);
    EXPECT_NEAR(ex.global_ambient.r, 0.04, 1e-7);
    EXPECT_NEAR(ex.emission.r, 0.05, 1e-7);
    const double sum_r = 0.05 + 0.04 + 0.02 + 0.4 + std::pow(std::cos(M_PI / 6), 8);
    EXPECT_NEAR(ex.unclamped.r, sum_r, 1e-6);
    EXPECT_NEAR(c.r, std::min(sum_r, 1.0), 1e-6);
    EXPECT_NEAR(c.g, 0.04 + 0.02 + 0.4 + std::pow(std::cos(M_PI / 6), 8), 1e-6);
}

TEST(Lighting, PositionalLightAttenuation) {
    // Light 2 units above P: d = 2, att = 1 / (1 + 0.5*2 + 0.25*4) = 1/3.
    Light l;
    l.position = {0, 0, 2, 1};
    l.constant_attenuation = 1;
    l.linear_attenuation = 0.5f;
    l.quadratic_attenuation = 0.25f;
    const std::vector<Light> lights{l};
    Illumination ex;
    const glm::vec4 c = illuminate(setup_with(lights), {0, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_NEAR(ex.lights[0].distance, 2.0, 1e-6);
    EXPECT_NEAR(ex.lights[0].attenuation, 1.0 / 3.0, 1e-7);
    EXPECT_NEAR(c.r, 0.04 + 0.8 / 3.0, 1e-6);
}

TEST(Lighting, PositionalLightDividesByW) {
    // (0,0,4,2) is the point (0,0,2).
    Light l;
    l.position = {0, 0, 4, 2};
    const std::vector<Light> lights{l};
    Illumination ex;
    illuminate(setup_with(lights), {0, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_NEAR(ex.lights[0].distance, 2.0, 1e-6);
}

TEST(Lighting, SpotlightConeAndExponent) {
    Light l;
    l.position = {0, 0, 2, 1};
    l.spot_direction = {0, 0, -1};
    l.spot_cutoff = 30;
    l.spot_exponent = 2;
    const std::vector<Light> lights{l};
    const LightingSetup s = setup_with(lights);
    Illumination ex;
    // Straight below: -L.s = 1 -> spot 1.
    illuminate(s, {0, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_NEAR(ex.lights[0].spot, 1.0, 1e-6);
    // At (1,0,0): -L.s = 2/sqrt(5) (26.6 deg, inside 30) -> (2/sqrt 5)^2 = 0.8.
    illuminate(s, {1, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_NEAR(ex.lights[0].spot, 0.8, 1e-6);
    // At (2,0,0): 45 deg, outside -> 0: only the global ambient remains.
    const glm::vec4 c = illuminate(s, {2, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_EQ(ex.lights[0].spot, 0.0f);
    EXPECT_NEAR(c.r, 0.04, 1e-7);
}

TEST(Lighting, NoHighlightOnTheUnlitSide) {
    // Light below the surface (N.L < 0) but N.H > 0 with a local viewer straight above: f = 0.
    Light l;
    l.position = {1, -0.1f, 0, 0};  // grazing, just below the tangent plane
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 1;
    LightModel lm;
    lm.local_viewer = true;
    const std::vector<Light> lights{l};
    Illumination ex;
    illuminate(setup_with(lights, m, lm), {0, -5, 0}, {0, 1, 0}, &ex);  // V = +y
    EXPECT_LT(ex.lights[0].N_dot_L, 0.0f);
    EXPECT_GT(ex.lights[0].N_dot_H, 0.0f);
    EXPECT_EQ(ex.lights[0].f, 0.0f);
    EXPECT_EQ(ex.lights[0].specular, glm::vec4(0.0f));
    EXPECT_EQ(ex.lights[0].diffuse, glm::vec4(0.0f));
}

TEST(Lighting, LocalViewerChangesTheHalfVector) {
    // P = (1,0,-1): the local viewer's V = normalize(-P) = (-1,0,1)/sqrt2; the infinite one is +z.
    Light l;
    l.position = {0, 0, 1, 0};
    const std::vector<Light> lights{l};
    LightModel local;
    local.local_viewer = true;
    Illumination inf_ex, loc_ex;
    illuminate(setup_with(lights), {1, 0, -1}, {0, 0, 1}, &inf_ex);
    illuminate(setup_with(lights, {}, local), {1, 0, -1}, {0, 0, 1}, &loc_ex);
    EXPECT_NEAR(inf_ex.lights[0].N_dot_H, 1.0, 1e-6);
    EXPECT_NEAR(loc_ex.V.x, -std::sqrt(0.5), 1e-6);
    // H = normalize(L + V) = normalize((0,0,1) + (-0.7071,0,0.7071)): angle 22.5 deg from +z.
    EXPECT_NEAR(loc_ex.lights[0].N_dot_H, std::cos(M_PI / 8), 1e-6);
}

TEST(Lighting, ShininessZeroMesaQuirk) {
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 0;
    Light l;
    l.position = {0, std::sin(1.0471975512f), std::cos(1.0471975512f), 0};  // N.L = 0.5
    l.diffuse = {0, 0, 0, 1};
    const std::vector<Light> directional{l};
    Illumination ex;
    illuminate(setup_with(directional, m), {0, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_EQ(ex.lights[0].specular_power, 1.0f);  // (N.H)^0 = 1
    // With attenuation Mesa evaluates pow(N.L, N.L): light at distance 1 at 60 degrees.
    Light a = l;
    a.position = {0, std::sin(1.0471975512f), std::cos(1.0471975512f), 1};
    a.linear_attenuation = 0.5f;
    const std::vector<Light> attenuated{a};
    illuminate(setup_with(attenuated, m), {0, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_NEAR(ex.lights[0].specular_power, std::pow(0.5, 0.5), 1e-6);
}

TEST(Lighting, ClampsToOne) {
    Light l;
    l.diffuse = {3, 3, 3, 1};
    const std::vector<Light> lights{l};
    const glm::vec4 c = illuminate(setup_with(lights), {0, 0, 0}, {0, 0, 1});
    EXPECT_EQ(c.r, 1.0f);
    EXPECT_EQ(unorm8(c.r), 255);
}

TEST(Lighting, LightsAddUp) {
    Light a, b;
    b.diffuse = {0.5f, 0.5f, 0.5f, 1};
    b.position = {0, 0, 1, 0};
    const std::vector<Light> lights{a, b};
    // 0.04 + 0.8*1 + 0.8*0.5 = 1.24 -> clamped 1; check the unclamped sum.
    Illumination ex;
    illuminate(setup_with(lights), {0, 0, 0}, {0, 0, 1}, &ex);
    EXPECT_NEAR(ex.unclamped.r, 1.24, 1e-6);
    EXPECT_EQ(ex.lights.size(), 2u);
}

TEST(Lighting, DeckShaderNegativeDotLosesOnlyTheHighlight) {
    // The deck's fragment shader: pow(dot(halfv, normv), ns) with a negative dot is NaN in
    // llvmpipe, but its max(0.0, NaN) returns the other operand, 0.0: the specular term vanishes
    // and the pixel keeps ambient + diffuse, exactly as the clamped shader computes it.
    Light l;
    // P = (0,0,-1) so viewv = +z; light at (5,0,-3): lightv = normalize(5,0,-2), halfv ~ (0.83,0,0.56);
    // N = normalize(-1,0,0.2) faces the viewer (N.V > 0) but N.H ~ -0.70 < 0.
    l.position = {5, 0, -3, 1};
    l.ambient = {0.1f, 0.1f, 0.1f, 1};
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 100;
    const std::vector<Light> lights{l};
    const glm::vec3 P{0, 0, -1}, N{-1, 0, 0.2f};
    Illumination ex;
    const glm::vec4 as_written = illuminate(setup_with(lights, m, {}, LightingForm::deck_shader), P, N, &ex);
    EXPECT_LT(ex.lights[0].N_dot_H, 0.0f);
    EXPECT_EQ(ex.lights[0].specular_power, 0.0f);  // max(0.0, NaN) = 0.0
    EXPECT_FALSE(std::isnan(as_written.r));
    const glm::vec4 fixed = illuminate(setup_with(lights, m, {}, LightingForm::deck_shader_clamped), P, N);
    EXPECT_EQ(to_rgba8(as_written), to_rgba8(fixed));
    // ambient 0.2*0.1 = 0.02; N.L = normalize(-1,0,0.2).normalize(5,0,-2) < 0 -> diffuse 0.
    EXPECT_NEAR(as_written.r, 0.02, 1e-6);
}

TEST(Lighting, OverflowingHighlightTimesZeroSaturates) {
    // Unnormalized N makes N.H > 1 and (N.H)^121 overflows to inf; with a black specular colour
    // inf * 0 is NaN, and llvmpipe's vertex colour clamp max(min(NaN, 1), 0) gives 1.
    Light l;
    l.position = {0, 0, 1, 0};
    Material m;
    m.specular = {0, 0, 0, 1};
    m.shininess = 121;
    const std::vector<Light> lights{l};
    const glm::vec4 c = illuminate(setup_with(lights, m), {0, 0, 0}, {0, 0, 2.2f});
    EXPECT_EQ(to_rgba8(c), (Rgba8{255, 255, 255, 255}));
}

TEST(Lighting, DeckShaderMatchesItsFormula) {
    // Light at (0,0,1) in eye space, P = (0,0,-1), N = +z: lightv = viewv = +z, halfv = +z.
    Light l;
    l.position = {0, 0, 1, 1};
    l.ambient = {0.1f, 0.1f, 0.1f, 1};
    Material m;
    m.specular = {0.5f, 0.5f, 0.5f, 1};
    m.shininess = 50;
    m.diffuse = {0.5f, 0.5f, 0.8f, 1};
    const std::vector<Light> lights{l};
    const glm::vec4 c = illuminate(setup_with(lights, m, {}, LightingForm::deck_shader), {0, 0, -1}, {0, 0, 2});
    // ambient 0.2*0.1 + diffuse 1*0.5*1 + specular 1*0.5*1 = 1.02 -> 1 (r), b: 0.02 + 0.8 + 0.5 -> 1.
    EXPECT_EQ(c.r, 1.0f);
    Material dim = m;
    dim.specular = {0.1f, 0.1f, 0.1f, 1};
    const glm::vec4 d = illuminate(setup_with(lights, dim, {}, LightingForm::deck_shader), {0, 0, -1}, {0, 0, 2});
    EXPECT_NEAR(d.r, 0.02 + 0.5 + 0.1, 1e-6);
}

TEST(Lighting, GlslPowAsLlvmpipe) {
    EXPECT_TRUE(std::isnan(glsl_pow(-0.5f, 2.0f)));
    EXPECT_EQ(glsl_pow(0.0f, 0.0f), 0.0f);
    EXPECT_NEAR(glsl_pow(0.5f, 3.0f), 0.125f, 1e-7);
}

TEST(Color, RoundsToNearestEven) {
    EXPECT_EQ(unorm8(2.5f / 255.0f), 2);
    EXPECT_EQ(unorm8(127.5f / 255.0f), 128);
    EXPECT_EQ(unorm8(0.84f), 214);
    EXPECT_EQ(unorm8(-0.1f), 0);
    EXPECT_EQ(unorm8(1.5f), 255);
    EXPECT_EQ(unorm8(std::nanf("")), 0);
}
