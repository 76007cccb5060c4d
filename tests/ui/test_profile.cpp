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
    for (std::uint32_t si = 0; si < rec.scanline_count(); ++si) {
        const ScanlineSpan sl = rec.scanline_span(si);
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

TEST(UiProfile, ALineAlongARowIsThatRowsProfileAndEdges) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    const int row = 400, w = t.image.width;
    const ProfileLine line{0.5, row + 0.5, w - 0.5, row + 0.5};
    EXPECT_EQ(line_profile(t.image, line), row_profile(t.image, row));
    EXPECT_EQ(line_profile(t.image, line, 1), row_profile(t.image, row, 1));
    EXPECT_EQ(line_polygon_edges(t.recording, line, w, t.image.height), polygon_edges(t.recording, row, w));
    // Drawn from right to left: the same samples reversed, the edges mirrored.
    const ProfileLine back{w - 0.5, row + 0.5, 0.5, row + 0.5};
    std::vector<double> rev = row_profile(t.image, row);
    std::reverse(rev.begin(), rev.end());
    EXPECT_EQ(line_profile(t.image, back), rev);
    std::vector<int> mirrored;
    for (int e : polygon_edges(t.recording, row, w)) mirrored.push_back(w - e);
    std::sort(mirrored.begin(), mirrored.end());
    EXPECT_EQ(line_polygon_edges(t.recording, back, w, t.image.height), mirrored);
}

TEST(UiProfile, ADiagonalLineSamplesAboutOnePixelPerStepAndFindsEdges) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    const ProfileLine diag{100, 100, 700, 700};
    const std::vector<LinePixel> px = line_pixels(diag, t.image.width, t.image.height);
    ASSERT_EQ(px.size(), std::size_t(std::ceil(diag.length())) + 1);
    EXPECT_EQ(px.front().x, 100);
    EXPECT_EQ(px.back().x, 700);  // b = (700, 700) is the corner of pixel (700, 700)
    for (std::size_t i = 1; i < px.size(); ++i) {
        EXPECT_LE(std::abs(px[i].x - px[i - 1].x), 1);
        EXPECT_LE(std::abs(px[i].y - px[i - 1].y), 1);
    }
    const std::vector<int> edges = line_polygon_edges(t.recording, diag, t.image.width, t.image.height);
    EXPECT_GT(edges.size(), 20u);
    // Flat shading changes colour along the line only where the covering polygon changes.
    Scene flat = testing::load("deck-gaussian-40.json");
    flat.shading.method = Method::flat;
    const std::vector<double> prof = line_profile(render(flat), diag);
    for (std::size_t i = 1; i < prof.size(); ++i) {
        if (prof[i] != prof[i - 1]) {
            EXPECT_TRUE(std::binary_search(edges.begin(), edges.end(), int(i))) << "sample " << i;
        }
    }
}

TEST(UiProfile, HostileLinesStayInsideTheImage) {
    const Framebuffer img(16, 12, Rgba8{10, 20, 30, 255});
    for (const ProfileLine& l : {ProfileLine{-1e9, -1e9, 1e9, 1e9}, ProfileLine{5, 5, 5, 5},
                                 ProfileLine{std::nan(""), 0, 3, 3}, ProfileLine{0, 0, INFINITY, 0}}) {
        const std::vector<LinePixel> px = line_pixels(l, img.width, img.height);
        ASSERT_GE(px.size(), 2u);
        EXPECT_LE(px.size(), 2u * 21u + 1u);  // bounded by twice the diagonal
        for (const LinePixel& p : px) {
            EXPECT_TRUE(p.x >= 0 && p.x < 16 && p.y >= 0 && p.y < 12);
        }
        EXPECT_EQ(line_profile(img, l).size(), px.size());
    }
    EXPECT_TRUE(line_pixels(ProfileLine{0, 0, 5, 5}, 0, 0).empty());
}

TEST(UiProfile, SyntheticBands) {
    const std::vector<double> st = bands_steps(60, 3, 0.0, 1.0);
    EXPECT_DOUBLE_EQ(st[0], 0.0);
    EXPECT_DOUBLE_EQ(st[30], 0.5);
    EXPECT_DOUBLE_EQ(st[59], 1.0);
    EXPECT_DOUBLE_EQ(luminance(Rgba8{255, 255, 255, 255}), 1.0);
    EXPECT_DOUBLE_EQ(luminance(Rgba8{51, 0, 0, 255}, 0), 0.2);
}

// The vertical distance from p to the polyline `line` (x increasing) at p's x.
double distance_below(const std::vector<PlotPoint>& line, PlotPoint p) {
    for (std::size_t k = 1; k < line.size(); ++k) {
        if (p.x < line[k - 1].x || p.x > line[k].x) continue;
        const double t = line[k].x == line[k - 1].x ? 0.0 : (double(p.x) - line[k - 1].x) / (double(line[k].x) - line[k - 1].x);
        return std::fabs(double(line[k - 1].y) + t * (double(line[k].y) - line[k - 1].y) - double(p.y));
    }
    return 1e300;
}

TEST(UiProfile, SimplifiedPlotsStayWithinTheToleranceAndKeepEverySlopeBreak) {
    // A Mach-band row: a plateau, a Gouraud ramp (a straight line), a smooth Phong-like bump, a
    // step, and 1-pixel noise; 800 samples about 1 screen pixel apart.
    std::vector<PlotPoint> row;
    for (int i = 0; i < 800; ++i) {
        double y = 100.0;
        if (i >= 200 && i < 300) y = 100.0 + 0.8 * (i - 200);
        if (i >= 300 && i < 500) y = 180.0 + 40.0 * std::exp(-std::pow((i - 400) / 30.0, 2));
        if (i >= 500) y = 60.0 + ((i % 7 == 0) ? 1.0 : 0.0);
        row.push_back(PlotPoint{10.0f + 1.125f * float(i), float(y)});
    }
    std::vector<PlotPoint> kept = row;
    simplify_polyline(&kept, 0.25f);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front().x, row.front().x);
    EXPECT_EQ(kept.back().x, row.back().x);
    EXPECT_EQ(kept.back().y, row.back().y);
    for (const PlotPoint& p : row) EXPECT_LE(distance_below(kept, p), 0.25 + 1e-4) << "x " << p.x;
    // The corners survive as points of the polyline: the ramp's start, the step (the ramp's end
    // lies on the line from the ramp into the bump, within the tolerance, so it may go).
    for (int corner : {200, 499, 500}) {
        const PlotPoint c = row[std::size_t(corner)];
        const bool found = std::any_of(kept.begin(), kept.end(), [&](PlotPoint q) { return q.x == c.x && q.y == c.y; });
        EXPECT_TRUE(found) << "corner " << corner;
    }
    // Plateaus and the ramp collapse; the bump and the noise keep what they need.
    EXPECT_LT(kept.size(), row.size() / 2);

    std::vector<PlotPoint> flat = {{0, 5}, {1, 5}, {2, 5}, {3, 5}, {4, 5.1f}};
    simplify_polyline(&flat, 0.25f);
    ASSERT_EQ(flat.size(), 2u);
    EXPECT_EQ(flat[1].y, 5.1f);

    // x that does not increase is kept rather than bridged.
    std::vector<PlotPoint> back = {{0, 0}, {1, 0}, {1, 9}, {2, 9}};
    simplify_polyline(&back, 0.25f);
    EXPECT_EQ(back.size(), 4u);
    std::vector<PlotPoint> two = {{0, 0}, {1, 1}};
    simplify_polyline(&two, 0.25f);
    EXPECT_EQ(two.size(), 2u);
}

}  // namespace
}  // namespace shadestep::ui
