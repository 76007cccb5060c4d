// compare.hpp on hand-made tiny images.
#include "shadestep/compare.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shadestep {
namespace {

constexpr Rgba8 kClear{0, 0, 0, 0};

// A w x h image from ASCII rows written TOP row first (as one reads them): '.' = clear,
// a digit d = grey (100 + d) opaque.
Framebuffer from_ascii(std::initializer_list<const char*> rows_top_down) {
    const int h = int(rows_top_down.size());
    const int w = int(std::string(*rows_top_down.begin()).size());
    Framebuffer fb(w, h, kClear);
    int y = h - 1;
    for (const char* row : rows_top_down) {
        for (int x = 0; x < w; ++x) {
            const char c = row[x];
            if (c != '.') {
                const auto v = std::uint8_t(100 + (c - '0'));
                fb.at(x, y) = {v, v, v, 255};
            }
        }
        --y;
    }
    return fb;
}

TEST(Compare, IdenticalImages) {
    const Framebuffer a = from_ascii({"..1.", ".22.", "333."});
    const CompareStats s = compare_images(a, a, kClear);
    EXPECT_EQ(s.pixels_in_region, 12u);
    EXPECT_EQ(s.covered_a, 6u);
    EXPECT_EQ(s.covered_both, 6u);
    EXPECT_EQ(s.pixels_compared, 6u);
    EXPECT_EQ(s.pixels_equal, 6u);
    EXPECT_EQ(s.coverage_mismatches, 0u);
    EXPECT_EQ(s.max_abs_error, 0);
    EXPECT_EQ(s.mean_abs_error, 0.0);
    EXPECT_EQ(s.equal_fraction(), 1.0);
    EXPECT_EQ(s.error_histogram[0], 6u);
}

TEST(Compare, OneLevelDifferenceAndCoverage) {
    const Framebuffer a = from_ascii({"..1.", ".22.", "333."});
    const Framebuffer b = from_ascii({"..1.", ".23.", "33.3"});
    const CompareStats s = compare_images(a, b, kClear);
    EXPECT_EQ(s.covered_a, 6u);
    EXPECT_EQ(s.covered_b, 6u);
    EXPECT_EQ(s.covered_both, 5u);
    EXPECT_EQ(s.covered_either, 7u);
    EXPECT_EQ(s.coverage_mismatches, 2u);  // bottom row x = 2 and x = 3
    EXPECT_EQ(s.pixels_compared, 5u);
    EXPECT_EQ(s.pixels_equal, 4u);
    EXPECT_EQ(s.max_abs_error, 1);
    EXPECT_EQ(s.worst_x, 2);
    EXPECT_EQ(s.worst_y, 1);                  // second row from the top of 3 = y 1
    EXPECT_DOUBLE_EQ(s.mean_abs_error, 3.0 / (5.0 * 4.0));  // r, g, b each 1 off in one pixel
    EXPECT_EQ(s.pixels_over(0), 1u);
    EXPECT_EQ(s.pixels_over(1), 0u);
    EXPECT_DOUBLE_EQ(s.coverage_mismatch_fraction(), 2.0 / 7.0);
}

TEST(Compare, AlphaOnlyDifferenceIsSeenUnlessRgbOnly) {
    Framebuffer a = from_ascii({"1"});
    Framebuffer b = a;
    b.at(0, 0).a = 254;
    EXPECT_EQ(compare_images(a, b, kClear).max_abs_error, 1);
    CompareOptions rgb;
    rgb.compare_alpha = false;
    EXPECT_EQ(compare_images(a, b, kClear, rgb).max_abs_error, 0);
}

TEST(Compare, MasksOverrideTheClearColourTest) {
    // A drawn pixel that equals the clear colour is invisible to the clear test, not to a mask.
    Framebuffer a(2, 1, kClear);
    Framebuffer b(2, 1, kClear);
    a.at(1, 0) = {7, 7, 7, 255};
    b.at(1, 0) = {7, 7, 7, 255};
    PixelMask cov(2, 1);
    cov.set(0, 0);
    cov.set(1, 0);
    CompareOptions o;
    o.coverage_a = &cov;
    o.coverage_b = &cov;
    const CompareStats s = compare_images(a, b, kClear, o);
    EXPECT_EQ(s.covered_both, 2u);
    EXPECT_EQ(s.pixels_compared, 2u);
    EXPECT_EQ(s.pixels_equal, 2u);
    EXPECT_EQ(compare_images(a, b, kClear).pixels_compared, 1u);
}

TEST(Compare, RegionRestrictsEverything) {
    const Framebuffer a = from_ascii({"12", "34"});
    const Framebuffer b = from_ascii({"19", "34"});
    PixelMask left(2, 2);
    left.set(0, 0);
    left.set(0, 1);
    CompareOptions o;
    o.region = &left;
    const CompareStats s = compare_images(a, b, kClear, o);
    EXPECT_EQ(s.pixels_in_region, 2u);
    EXPECT_EQ(s.pixels_equal, 2u);
    EXPECT_EQ(compare_images(a, b, kClear).max_abs_error, 7);
}

TEST(Compare, BackgroundDifferencesAreCountedApart) {
    Framebuffer a(1, 1, kClear);
    Framebuffer b(1, 1, Rgba8{0, 0, 0, 0});
    PixelMask none(1, 1);
    CompareOptions o;
    o.coverage_a = &none;
    o.coverage_b = &none;
    b.at(0, 0) = {1, 0, 0, 0};
    const CompareStats s = compare_images(a, b, kClear, o);
    EXPECT_EQ(s.pixels_compared, 0u);
    EXPECT_EQ(s.background_differences, 1u);
}

TEST(Compare, CoverageFromAlpha) {
    Framebuffer fb(3, 1, Rgba8{9, 9, 9, 0});
    fb.at(1, 0) = {9, 9, 9, 255};
    const PixelMask m = coverage_from_alpha(fb, 0);
    EXPECT_FALSE(m.at(0, 0));
    EXPECT_TRUE(m.at(1, 0));
    EXPECT_EQ(m.count(), 1u);
}

TEST(Compare, HeatMapMakesOneLevelVisible) {
    const Framebuffer a = from_ascii({"11", "11"});
    Framebuffer b = a;
    b.at(0, 0).g = std::uint8_t(b.at(0, 0).g + 1);
    b.at(1, 1).r = 0;  // 101 off
    const Framebuffer h = diff_heat_map(a, b);
    EXPECT_EQ(h.at(1, 0), (Rgba8{0, 0, 0, 255}));  // equal: black
    const Rgba8 one = h.at(0, 0);
    EXPECT_GE(int(one.r) + int(one.g) + int(one.b), 400) << "a 1/255 difference must be bright";
    EXPECT_EQ(one, heat_color(1));
    EXPECT_NE(h.at(1, 1), heat_color(1));
    EXPECT_EQ(h.at(1, 1).a, 255);
    // Every level is bright and distinct from black.
    for (int e = 1; e < 256; ++e) {
        const Rgba8 c = heat_color(e);
        EXPECT_GE(std::max({int(c.r), int(c.g), int(c.b)}), 250) << e;
    }
    EXPECT_NE(heat_color(1), heat_color(2));
    EXPECT_NE(heat_color(2), heat_color(4));
}

TEST(Compare, HeatMapMarksCoverageMismatchesWhite) {
    Framebuffer a(2, 1, kClear);
    Framebuffer b(2, 1, kClear);
    PixelMask ca(2, 1), cb(2, 1);
    ca.set(0, 0);
    CompareOptions o;
    o.coverage_a = &ca;
    o.coverage_b = &cb;
    const Framebuffer h = diff_heat_map(a, b, o);
    EXPECT_EQ(h.at(0, 0), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(h.at(1, 0), (Rgba8{0, 0, 0, 255}));
}

}  // namespace
}  // namespace shadestep
