// Colour conversion and the framebuffer, both exactly as OpenGL defines them.
#pragma once

#include <glm/vec4.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace shadestep {

// Float colour channel to an 8-bit unsigned-normalized value, the way llvmpipe writes it:
// clamp to [0,1] (NaN becomes 0, as a NaN channel is written as black), then round float(c*255)
// to nearest, ties to even (2.5/255 -> 2, 127.5/255 -> 128). Not truncation.
inline std::uint8_t unorm8(float c) {
    const float clamped = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;  // NaN fails c > 0
    return static_cast<std::uint8_t>(std::nearbyint(clamped * 255.0f));
}

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

inline Rgba8 to_rgba8(const glm::vec4& c) { return {unorm8(c.r), unorm8(c.g), unorm8(c.b), unorm8(c.a)}; }

// Depth as stored in a 24-bit depth buffer (OSMesa's default), the way llvmpipe converts it:
// the window depth in float, times 2^24 - 1 in FLOAT, rounded to nearest (even):
// nearbyint(float(clamp(z)) * 16777215.0f). Rounding the product in double instead differs for
// about 12% of depths (oracle: GlFacts.DepthIsFloatTimes2Pow24Minus1RoundedToNearest).
inline std::uint32_t depth24(double z_window) {
    const float z = float(z_window);
    const float clamped = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    return static_cast<std::uint32_t>(std::nearbyint(clamped * 16777215.0f));
}
inline constexpr std::uint32_t kDepthClear = 16777215u;  // glClearDepth(1.0)

// Colour and depth buffers in OpenGL window coordinates: row 0 is the BOTTOM row, as glReadPixels
// and OSMesa return it. Writers that want a top-down image (PNG) flip rows on output.
struct Framebuffer {
    int width = 0;
    int height = 0;
    std::vector<Rgba8> color;          // width*height, index y*width + x
    std::vector<std::uint32_t> depth;  // width*height, 24-bit values

    Framebuffer() = default;
    Framebuffer(int w, int h, Rgba8 clear)
        : width(w), height(h), color(std::size_t(w) * std::size_t(h), clear),
          depth(std::size_t(w) * std::size_t(h), kDepthClear) {}

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
    Rgba8& at(int x, int y) { return color[index(x, y)]; }
    const Rgba8& at(int x, int y) const { return color[index(x, y)]; }
};

}  // namespace shadestep
