// Mach-band maths: the derivative of a Gouraud ramp, the lateral-inhibition overshoot, edges.
#include "shadestep/ui/profile.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace shadestep::ui {
namespace {

TEST(UiProfile, DogOfAStepOvershootsOnTheBrightSideAndUndershootsOnTheDark) {
    const int n = 200, s = 100;
    const double a = 0.2, b = 0.8;
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i) v[std::size_t(i)] = i < s ? a : b;
    LateralInhibition m;
    m.sigma_center = 0.0;
    m.sigma_surround = 6.0;
    m.strength = 0.5;
    const std::vector<double> p = perceived_brightness(v, m);
    const double over = step_overshoot(a, b, m);
    // Computable: k (b - a) (1 - W), W the surround's weight on the bright side.
    const std::vector<double> g = gaussian_kernel(m.sigma_surround);
    double w = 0;
    for (std::size_t i = g.size() / 2; i < g.size(); ++i) w += g[i];
    EXPECT_NEAR(over, 0.5 * 0.6 * (1 - w), 1e-12);
    EXPECT_GT(over, 0.0);
    EXPECT_LT(over, 0.5 * 0.6 / 2);  // less than half the step times k
    EXPECT_NEAR(p[s], b + over, 1e-12);        // bright band at the first bright sample
    EXPECT_NEAR(p[s - 1], a - over, 1e-12);    // dark band at the last dark sample
    EXPECT_NEAR(*std::max_element(p.begin(), p.end()), b + over, 1e-12);
    EXPECT_NEAR(*std::min_element(p.begin(), p.end()), a - over, 1e-12);
    EXPECT_NEAR(p[10], a, 1e-12);   // far from the step: seen as it is
    EXPECT_NEAR(p[190], b, 1e-12);
}

TEST(UiProfile, ConstantSignalIsSeenAsItself) {
    const std::vector<double> v(50, 0.4);
    LateralInhibition m;
    m.sigma_center = 1.5;
    for (double x : perceived_brightness(v, m)) EXPECT_NEAR(x, 0.4, 1e-12);
}

TEST(UiProfile, DerivativeOfARampIsConstantAndBreaksAtItsEnds) {
    const std::vector<double> v = bands_ramp(90, 0.2, 0.8);
    const std::vector<double> d = derivative(v);
    ASSERT_EQ(d.size(), 89u);
    EXPECT_NEAR(d[5], 0.0, 1e-12);
    EXPECT_NEAR(d[45], 0.6 / 30.0, 1e-12);
    EXPECT_NEAR(d[40], d[50], 1e-12);
    EXPECT_NEAR(d[80], 0.0, 1e-12);
}

TEST(UiProfile, GouraudIpAlongAScanlineHasAConstantDerivative) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    for (const ScanlineTrace& sl : rec.scanlines) {
        if (sl.pixel_count < 4) continue;
        std::vector<double> ip;
        for (std::uint32_t i = 0; i < sl.pixel_count; ++i) ip.push_back(explain_pixel(rec, sl.first_pixel + i).sample.I.r);
        const std::vector<double> d = derivative(ip);
        for (double x : d) EXPECT_NEAR(x, d[0], 1e-5) << "row " << sl.y;
        EXPECT_NE(d[0], 0.0);
    }
}

TEST(UiProfile, PolygonEdgesAreWhereTheCoveringPolygonChanges) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    const int row = 400;
    const std::vector<int> edges = polygon_edges(t.recording, row, t.image.width);
    EXPECT_GT(edges.size(), 20u);  // the 40x40 Gaussian's triangles are about 10-20 pixels wide
    EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end()));
    // The flat image changes colour only at polygon edges (one colour per polygon).
    Scene flat = testing::load("deck-gaussian-40.json");
    flat.shading.method = Method::flat;
    const Framebuffer f = render(flat);
    const std::vector<double> prof = row_profile(f, row);
    for (int x = 1; x < f.width; ++x) {
        if (prof[std::size_t(x)] != prof[std::size_t(x - 1)]) {
            EXPECT_TRUE(std::binary_search(edges.begin(), edges.end(), x)) << "flat colour changes at x = " << x << " off an edge";
        }
    }
}

TEST(UiProfile, SyntheticBands) {
    const std::vector<double> st = bands_steps(60, 3, 0.0, 1.0);
    EXPECT_DOUBLE_EQ(st[0], 0.0);
    EXPECT_DOUBLE_EQ(st[30], 0.5);
    EXPECT_DOUBLE_EQ(st[59], 1.0);
    EXPECT_DOUBLE_EQ(luminance(Rgba8{255, 255, 255, 255}), 1.0);
    EXPECT_DOUBLE_EQ(luminance(Rgba8{51, 0, 0, 255}, 0), 0.2);
}

}  // namespace
}  // namespace shadestep::ui
