// Lanes: one value per pixel of a block of kShadeBlock pixels, as one vector value (GCC and Clang
// vector extensions). The span loop (raster_steps.hpp) and the deck's shader on a block
// (lighting.cpp) write the deck's formulas once on these, and every + - * / and comparison runs on
// all lanes at once (one SSE register of floats on any x86-64, two of doubles). Each lane gets
// exactly the IEEE operation the scalar code does, so the numbers are the same bit for bit.
// Selections (c ? a : b) are only made on Floats: the compiler keeps those in vector registers.
// Internal header: not part of the public API. Values are passed by reference (a 32-byte vector
// passed by value would depend on whether AVX is enabled).
#pragma once

#include "shadestep/lighting.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace shadestep::detail {

inline constexpr int kLanes = kShadeBlock;

// The lane functions are inlined into the rasterizer's span loop, which is compiled twice: for
// any x86-64 (SSE2) and for CPUs with AVX2, chosen at run time (render.cpp), where each Doubles is
// one register instead of two. Same operations either way, so the same numbers.
#define SHADESTEP_LANES_INLINE [[gnu::always_inline]] inline
using Floats = float __attribute__((vector_size(kLanes * sizeof(float))));
using Doubles = double __attribute__((vector_size(kLanes * sizeof(double))));
using Ints = std::int32_t __attribute__((vector_size(kLanes * sizeof(std::int32_t))));  // also masks of Floats
using Uints = std::uint32_t __attribute__((vector_size(kLanes * sizeof(std::uint32_t))));
#if defined(__SSE__) || defined(__x86_64__)
static_assert(sizeof(Floats) == sizeof(__m128), "one SSE register of floats");
#endif

// 0, 1, 2 ... kLanes - 1: lane l of a block is pixel x0 + l.
SHADESTEP_LANES_INLINE Ints lane_index() {
    Ints i{};
    for (int l = 0; l < kLanes; ++l) i[l] = l;
    return i;
}
// Whether some / every lane of a mask (-1 or 0 per lane) is set.
SHADESTEP_LANES_INLINE bool any_lane(const Ints& mask) {
#if defined(__SSE__) || defined(__x86_64__)
    __m128 m;
    std::memcpy(&m, &mask, sizeof m);
    return _mm_movemask_ps(m) != 0;
#else
    bool any = false;
    for (int l = 0; l < kLanes; ++l) any = any || mask[l] != 0;
    return any;
#endif
}
SHADESTEP_LANES_INLINE bool all_lanes(const Ints& mask) {
#if defined(__SSE__) || defined(__x86_64__)
    __m128 m;
    std::memcpy(&m, &mask, sizeof m);
    return _mm_movemask_ps(m) == (1 << kLanes) - 1;
#else
    bool all = true;
    for (int l = 0; l < kLanes; ++l) all = all && mask[l] != 0;
    return all;
#endif
}

// The correctly rounded square root of every lane (as std::sqrt), without errno handling.
SHADESTEP_LANES_INLINE void sqrt_lanes(const Floats& v, Floats& out) {
#if defined(__SSE__) || defined(__x86_64__)
    __m128 m;
    std::memcpy(&m, &v, sizeof m);
    m = _mm_sqrt_ps(m);
    std::memcpy(&out, &m, sizeof out);
#else
    for (int l = 0; l < kLanes; ++l) out[l] = std::sqrt(v[l]);
#endif
}

// A vector of 3 lanes-wide coordinates: x, y and z of kLanes vectors.
struct Vec3Lanes {
    Floats x, y, z;
};

// normalize_or_zero on every lane: v / sqrt(dot(v, v)), the zero vector left alone.
SHADESTEP_LANES_INLINE void normalize_lanes(const Vec3Lanes& v, Vec3Lanes& out) {
    const Floats len2 = (v.x * v.x + v.y * v.y) + v.z * v.z;  // glm::dot's order
    Floats len;
    sqrt_lanes(len2, len);
    const Ints nonzero = len2 > 0.0f;
    const Floats zero{};
    out.x = nonzero ? v.x / len : zero;
    out.y = nonzero ? v.y / len : zero;
    out.z = nonzero ? v.z / len : zero;
}
SHADESTEP_LANES_INLINE void dot_lanes(const Vec3Lanes& a, const Vec3Lanes& b, Floats& out) { out = (a.x * b.x + a.y * b.y) + a.z * b.z; }

}  // namespace shadestep::detail
