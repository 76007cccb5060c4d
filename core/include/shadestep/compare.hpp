// Comparing two framebuffers pixel by pixel (the core's image against OpenGL's, a render against
// a golden file): statistics and a heat map in which a 1/255 difference is plainly visible.
// Pure C++; both images are in Framebuffer's layout (row 0 = bottom).
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/scene.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace shadestep {

// One flag per pixel, Framebuffer's layout: 1 = set (e.g. "a fragment was written here").
struct PixelMask {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> bits;  // width*height, index y*width + x

    PixelMask() = default;
    PixelMask(int w, int h) : width(w), height(h), bits(std::size_t(w) * std::size_t(h), 0) {}
    bool at(int x, int y) const { return bits[std::size_t(y) * std::size_t(width) + std::size_t(x)] != 0; }
    void set(int x, int y, bool v = true) { bits[std::size_t(y) * std::size_t(width) + std::size_t(x)] = v ? 1 : 0; }
    std::size_t count() const;
};

// Pixels whose colour differs from `clear` in any channel: "drawn", when nothing better is known
// (a drawn pixel that happens to equal the clear colour counts as not drawn).
PixelMask coverage_from_clear(const Framebuffer& image, Rgba8 clear);
// Pixels whose alpha differs from `background_alpha`: exact coverage when every fragment writes an
// alpha the clear colour does not have (e.g. clear alpha 0, material alpha 1).
PixelMask coverage_from_alpha(const Framebuffer& image, std::uint8_t background_alpha);

// The scene rendered for coverage only: method `color`, no depth test, clear colour (0,0,0,0), so
// every fragment writes alpha 1 and coverage_from_alpha(image, 0) is exact. Both the core and the
// OpenGL reference draw this scene to get their coverage masks.
Scene coverage_scene(Scene scene);
// The pixels the core draws for `scene` (with any method: coverage does not depend on shading).
PixelMask core_coverage(const Scene& scene);

struct CompareOptions {
    bool compare_alpha = true;               // RGBA (true) or RGB only
    const PixelMask* coverage_a = nullptr;   // drawn pixels of a; null: coverage_from_clear(a, clear)
    const PixelMask* coverage_b = nullptr;   // drawn pixels of b; null: coverage_from_clear(b, clear)
    const PixelMask* region = nullptr;       // null: every pixel; else only pixels set here are looked at
};

struct CompareStats {
    int width = 0, height = 0;
    std::size_t pixels_in_region = 0;     // pixels looked at (all, or the region's)
    std::size_t covered_a = 0;            // drawn in a
    std::size_t covered_b = 0;            // drawn in b
    std::size_t covered_both = 0;
    std::size_t covered_either = 0;       // "covered pixels": drawn in a or b
    std::size_t coverage_mismatches = 0;  // drawn by exactly one of them
    std::size_t pixels_compared = 0;      // drawn by both: their colours are compared
    std::size_t pixels_equal = 0;         // compared pixels equal in every compared channel
    std::size_t background_differences = 0;  // drawn by neither, yet different colours (e.g. clear colours differ)
    int max_abs_error = 0;                // 1/255 units: largest channel difference over compared pixels
    double mean_abs_error = 0;            // mean channel difference over compared pixels and channels
    std::array<std::size_t, 256> error_histogram{};  // compared pixels by their largest channel difference
    int worst_x = -1, worst_y = -1;       // a compared pixel with the largest difference (-1: none)

    // Compared pixels differing by more than `tolerance` (1/255 units) in some channel.
    std::size_t pixels_over(int tolerance) const;
    double equal_fraction() const { return pixels_compared ? double(pixels_equal) / double(pixels_compared) : 1.0; }
    double coverage_mismatch_fraction() const {
        return covered_either ? double(coverage_mismatches) / double(covered_either) : 0.0;
    }
    // One line: "640000 px: 123456 compared, 99.97% equal, max 1/255, mean 0.0003, 2 coverage
    // mismatches (0.0016% of 123460 covered)".
    std::string summary() const;
};

// Compare a and b (same size; asserts). `clear` decides coverage when no masks are given.
CompareStats compare_images(const Framebuffer& a, const Framebuffer& b, Rgba8 clear, const CompareOptions& options = {});

// Heat map of |a - b| (largest channel difference, alpha included when options.compare_alpha):
// black = equal; any difference is a bright colour on a log ramp
//   1 cyan, 2 green-cyan, 4 green, 8 yellow-green, 16 yellow, 32 orange, 64 red, >= 128 magenta
// and, when coverage masks are given, a pixel drawn by only one image is white. Opaque.
Framebuffer diff_heat_map(const Framebuffer& a, const Framebuffer& b, const CompareOptions& options = {});
// The heat map's colour for a largest channel difference e (0..255).
Rgba8 heat_color(int e);

}  // namespace shadestep
