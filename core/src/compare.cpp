#include "shadestep/compare.hpp"

#include "shadestep/render.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace shadestep {
namespace {

int channel_error(const Rgba8& a, const Rgba8& b, bool alpha, int* sum) {
    const int dr = std::abs(int(a.r) - int(b.r));
    const int dg = std::abs(int(a.g) - int(b.g));
    const int db = std::abs(int(a.b) - int(b.b));
    const int da = alpha ? std::abs(int(a.a) - int(b.a)) : 0;
    *sum = dr + dg + db + da;
    return std::max(std::max(dr, dg), std::max(db, da));
}

bool in_region(const CompareOptions& o, std::size_t i) { return o.region == nullptr || o.region->bits[i] != 0; }

}  // namespace

std::size_t PixelMask::count() const {
    return std::size_t(std::count_if(bits.begin(), bits.end(), [](std::uint8_t b) { return b != 0; }));
}

PixelMask coverage_from_clear(const Framebuffer& image, Rgba8 clear) {
    PixelMask mask(image.width, image.height);
    for (std::size_t i = 0; i < image.color.size(); ++i) mask.bits[i] = image.color[i] == clear ? 0 : 1;
    return mask;
}

PixelMask coverage_from_alpha(const Framebuffer& image, std::uint8_t background_alpha) {
    PixelMask mask(image.width, image.height);
    for (std::size_t i = 0; i < image.color.size(); ++i) mask.bits[i] = image.color[i].a == background_alpha ? 0 : 1;
    return mask;
}

std::size_t CompareStats::pixels_over(int tolerance) const {
    std::size_t n = 0;
    for (int e = std::max(tolerance + 1, 0); e < 256; ++e) n += error_histogram[std::size_t(e)];
    return n;
}

std::string CompareStats::summary() const {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%zu px: %zu compared, %.4f%% equal, max %d/255, mean %.5f, %zu coverage mismatches (%.4f%% of %zu covered)",
                  pixels_in_region, pixels_compared, 100.0 * equal_fraction(), max_abs_error, mean_abs_error,
                  coverage_mismatches, 100.0 * coverage_mismatch_fraction(), covered_either);
    return buf;
}

CompareStats compare_images(const Framebuffer& a, const Framebuffer& b, Rgba8 clear, const CompareOptions& options) {
    assert(a.width == b.width && a.height == b.height && "compare_images: the images differ in size");
    const auto check_mask = [&](const PixelMask* m) {
        (void)m;
        assert((m == nullptr || (m->width == a.width && m->height == a.height)) && "compare_images: mask size");
    };
    check_mask(options.coverage_a);
    check_mask(options.coverage_b);
    check_mask(options.region);

    const PixelMask own_a = options.coverage_a ? PixelMask{} : coverage_from_clear(a, clear);
    const PixelMask own_b = options.coverage_b ? PixelMask{} : coverage_from_clear(b, clear);
    const PixelMask& cov_a = options.coverage_a ? *options.coverage_a : own_a;
    const PixelMask& cov_b = options.coverage_b ? *options.coverage_b : own_b;

    CompareStats s;
    s.width = a.width;
    s.height = a.height;
    const int channels = options.compare_alpha ? 4 : 3;
    double error_sum = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const std::size_t i = a.index(x, y);
            if (!in_region(options, i)) continue;
            ++s.pixels_in_region;
            const bool da = cov_a.bits[i] != 0, db = cov_b.bits[i] != 0;
            s.covered_a += da;
            s.covered_b += db;
            s.covered_either += (da || db);
            s.covered_both += (da && db);
            int sum = 0;
            const int e = channel_error(a.color[i], b.color[i], options.compare_alpha, &sum);
            if (da != db) {
                ++s.coverage_mismatches;
                continue;
            }
            if (!da) {
                s.background_differences += e != 0;
                continue;
            }
            ++s.pixels_compared;
            s.pixels_equal += e == 0;
            ++s.error_histogram[std::size_t(e)];
            error_sum += sum;
            if (s.worst_x < 0 || e > s.max_abs_error) {
                s.max_abs_error = e;
                s.worst_x = x;
                s.worst_y = y;
            }
        }
    }
    if (s.pixels_compared) s.mean_abs_error = error_sum / (double(s.pixels_compared) * channels);
    return s;
}

Rgba8 heat_color(int e) {
    if (e <= 0) return {0, 0, 0, 255};
    e = std::min(e, 255);
    // t = log2(e)/7 in [0, 1] for e in [1, 128]; anchors every power of two.
    struct Anchor { float t; float r, g, b; };
    static constexpr Anchor ramp[] = {
        {0.0f / 7, 0, 255, 255},    // 1   cyan
        {1.0f / 7, 0, 255, 160},    // 2   green-cyan
        {2.0f / 7, 0, 255, 0},      // 4   green
        {3.0f / 7, 160, 255, 0},    // 8   yellow-green
        {4.0f / 7, 255, 255, 0},    // 16  yellow
        {5.0f / 7, 255, 150, 0},    // 32  orange
        {6.0f / 7, 255, 0, 0},      // 64  red
        {7.0f / 7, 255, 0, 255},    // 128 magenta
    };
    const float t = std::min(std::log2(float(e)) / 7.0f, 1.0f);
    std::size_t k = 0;
    while (k + 2 < std::size(ramp) && t > ramp[k + 1].t) ++k;
    const Anchor& lo = ramp[k];
    const Anchor& hi = ramp[k + 1];
    const float u = std::clamp((t - lo.t) / (hi.t - lo.t), 0.0f, 1.0f);
    const auto mix = [u](float p, float q) { return std::uint8_t(std::lround(p + (q - p) * u)); };
    return {mix(lo.r, hi.r), mix(lo.g, hi.g), mix(lo.b, hi.b), 255};
}

Framebuffer diff_heat_map(const Framebuffer& a, const Framebuffer& b, const CompareOptions& options) {
    assert(a.width == b.width && a.height == b.height && "diff_heat_map: the images differ in size");
    Framebuffer out(a.width, a.height, Rgba8{0, 0, 0, 255});
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        if (!in_region(options, i)) continue;
        if (options.coverage_a && options.coverage_b && options.coverage_a->bits[i] != options.coverage_b->bits[i]) {
            out.color[i] = {255, 255, 255, 255};
            continue;
        }
        int sum = 0;
        out.color[i] = heat_color(channel_error(a.color[i], b.color[i], options.compare_alpha, &sum));
    }
    return out;
}

Scene coverage_scene(Scene scene) {
    scene.shading.method = Method::color;
    scene.depth_test = false;
    scene.clear_color = {0, 0, 0, 0};
    return scene;
}

PixelMask core_coverage(const Scene& scene) { return coverage_from_alpha(render(coverage_scene(scene)), 0); }

}  // namespace shadestep
