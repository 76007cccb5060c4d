// The two steps of the deck's interpolation, shared by the rasterizer (render.cpp) and the
// explanations (trace.cpp) so that a re-derived pixel is bit for bit the rendered one.
// Internal header: not part of the public API.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/lighting.hpp"
#include "shadestep/trace.hpp"

#include "lanes.hpp"

#include <glm/geometric.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace shadestep::detail {

// color.hpp's unorm8 and depth24, with the rounding done inline by cvtss2si where the CPU has
// it, instead of a call to nearbyintf: both round to nearest, ties to even, in the current
// rounding mode, and give the same integer for every float in [0, 2^24] (checked exhaustively),
// which holds every product below.
inline std::uint32_t round_even(float v) {
#if defined(__SSE__) || defined(__x86_64__)
    return std::uint32_t(_mm_cvtss_si32(_mm_set_ss(v)));
#else
    return std::uint32_t(std::nearbyint(v));
#endif
}
inline Rgba8 rgba8(const glm::vec4& c) {
    auto channel = [](float v) {
        const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;  // NaN fails v > 0
        return std::uint8_t(round_even(clamped * 255.0f));
    };
    return {channel(c.r), channel(c.g), channel(c.b), channel(c.a)};
}
inline std::uint32_t depth24_of(double z_window) {
    const float z = float(z_window);
    const float clamped = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    return round_even(clamped * 16777215.0f);
}

struct ShadeContext {
    Method method = Method::gouraud;
    Interpolation interpolation = Interpolation::perspective;
    LightingSetup lighting;
};

inline glm::vec3 normalize_or_zero(glm::vec3 v) {
    const float len2 = glm::dot(v, v);
    return len2 > 0.0f ? v / std::sqrt(len2) : glm::vec3(0.0f);
}

// Weights along a segment from screen weights (a, b), a + b = 1. Screen-linear: as they are.
// Perspective-correct: each weighted by its end's 1/w and renormalized, which is OpenGL's
// perspective-correct interpolation written in the deck's two-weight form.
inline void apply_perspective(Interpolation interpolation, double a, double b, double qa, double qb,
                              double* wa, double* wb, double* q) {
    *q = a * qa + b * qb;  // 1/w is linear in screen space
    if (interpolation == Interpolation::perspective && *q != 0.0) {
        *wa = a * qa / *q;
        *wb = b * qb / *q;
    } else {
        *wa = a;
        *wb = b;
    }
}

// Step 1: interpolate along the edge top-bottom to the scanline at height yc (points 4 and 5):
//   I4 = (y4 - y2)/(y1 - y2) I1 + (y1 - y4)/(y1 - y2) I2   with 1 = top, 2 = bottom.
// `colour` / `normal`: whether I (Gouraud, color) and N, P (Phong) are wanted; the fast path
// leaves out what its method does not read (each attribute is interpolated on its own, so the
// others are the same either way); a recording always has them all.
inline EdgePoint edge_point(std::span<const WindowVertex> v, std::uint16_t top, std::uint16_t bottom, double yc,
                            Interpolation interpolation, bool colour = true, bool normal = true) {
    const WindowVertex& T = v[top];
    const WindowVertex& B = v[bottom];
    EdgePoint e;
    e.top = top;
    e.bottom = bottom;
    const double dy = T.y - B.y;
    if (dy != 0.0) {
        e.s_top = (yc - B.y) / dy;
        e.s_bottom = (T.y - yc) / dy;
    } else {  // cannot happen for an active edge (its snapped ends differ in y); keep it finite anyway
        e.s_top = 0.5;
        e.s_bottom = 0.5;
    }
    e.x = e.s_top * T.x + e.s_bottom * B.x;
    e.z = e.s_top * T.z + e.s_bottom * B.z;  // depth is screen-linear in OpenGL
    if (!colour && !normal) return e;  // the fast path of flat shading reads x and z only
    apply_perspective(interpolation, e.s_top, e.s_bottom, T.q, B.q, &e.w_top, &e.w_bottom, &e.q);
    const float wt = float(e.w_top), wb = float(e.w_bottom);
    if (colour) e.I = wt * T.I + wb * B.I;
    if (normal) {
        e.N = wt * T.N + wb * B.N;
        e.P = wt * T.P + wb * B.P;
    }
    return e;
}

// Step 2: interpolate along the scanline from point 4 to point 5 at pixel x (centre xp = x + 0.5):
//   Ip = (x5 - xp)/(x5 - x4) I4 + (xp - x4)/(x5 - x4) I5   (and Np the same way for Phong)
// then shade: flat -> the polygon's colour; Gouraud / color -> Ip; Phong -> the model at (Pp, Np).
// Depth test and framebuffer write are the caller's. In three pieces so that the fast path can
// test depth before shading (span_weights, then shade_at) and still run exactly these lines.

// The screen weights of points 4 and 5 at pixel x, and the depth there (screen-linear).
struct SpanWeights {
    double a4 = 1.0, a5 = 0.0;  // a span of zero width (a pixel at a vertex) takes point 4's values
    double z = 0.0;
};
inline SpanWeights span_weights(const ScanlineTrace& s, int x) {
    SpanWeights w;
    const double xp = double(x) + 0.5;
    const double dx = s.p5.x - s.p4.x;
    if (dx != 0.0) {
        w.a4 = (s.p5.x - xp) / dx;
        w.a5 = (xp - s.p4.x) / dx;
    }
    w.z = w.a4 * s.p4.z + w.a5 * s.p5.z;
    return w;
}

// Fills p.w4, p.w5, p.I / p.N, p.P and p.color from the weights.
inline void shade_at(const ShadeContext& ctx, const glm::vec4& flat_I, const ScanlineTrace& s, const SpanWeights& a,
                     PixelSample& p) {
    double q = 1.0;
    apply_perspective(ctx.interpolation, a.a4, a.a5, s.p4.q, s.p5.q, &p.w4, &p.w5, &q);
    const float w4 = float(p.w4), w5 = float(p.w5);
    switch (ctx.method) {
        case Method::flat:
            p.I = flat_I;
            p.color = flat_I;
            break;
        case Method::gouraud:
        case Method::color:
            p.I = w4 * s.p4.I + w5 * s.p5.I;
            p.color = p.I;
            break;
        case Method::phong: {
            p.N = w4 * s.p4.N + w5 * s.p5.N;
            p.P = w4 * s.p4.P + w5 * s.p5.P;
            // The fixed-function form wants a unit N; the deck's shader normalizes it itself.
            const glm::vec3 N = fixed_equation(ctx.lighting.form) ? normalize_or_zero(p.N) : p.N;
            p.color = illuminate(ctx.lighting, p.P, N);
            break;
        }
    }
}

inline PixelSample shade_pixel(const ShadeContext& ctx, const glm::vec4& flat_I, const ScanlineTrace& s, int x) {
    PixelSample p;
    p.x = x;
    p.y = s.y;
    const SpanWeights a = span_weights(s, x);
    p.t = a.a5;
    p.z = a.z;
    shade_at(ctx, flat_I, s, a, p);
    p.rgba = rgba8(p.color);  // to_rgba8
    return p;
}

// ---- The fast path's span loop, a block of kShadeBlock pixels at a time ----------------------
// span_weights, depth24_of, shade_at and rgba8 once more, on one array per quantity: lane by lane
// the same operations in the same order (so the same numbers bit for bit, which the snapshot
// and the recorded-equals-unrecorded tests check), written as loops of fixed length over the
// lanes that the compiler turns into vector instructions. A lane past the span's end is
// computed and thrown away.

// round_even(v) for v in [0, 2^24] on every lane, with float arithmetic only: below 2^23, adding
// and taking away 2^23 rounds v to an integer (to nearest, ties to even, as cvtss2si does in the
// default rounding mode); from 2^23 on every float is an integer already.
SHADESTEP_LANES_INLINE void round_even_lanes(const Floats& v, Ints& out) {
    constexpr float k = 8388608.0f;  // 2^23
    const Floats r = (v + k) - k;
    out = __builtin_convertvector(v < k ? r : v, Ints);
}
// rgba8's channel on every lane.
SHADESTEP_LANES_INLINE void unorm8_lanes(const Floats& v, Ints& out) {
    const Floats zero{};
    const Floats clamped = v > 0.0f ? (v < 1.0f ? v : zero + 1.0f) : zero;  // NaN fails v > 0
    round_even_lanes(clamped * 255.0f, out);
}

struct SpanBlock {
    static constexpr int n = kLanes;
    Doubles a4, a5;   // screen weights of points 4 and 5 (SpanWeights)
    Ints depth;       // depth24_of(z)
    Floats w4, w5;    // the weights applied to I4, I5 or N4, N5 (shade_at)
    Ints rgba[4];     // the written colour, channel by channel
};

// The colour of every lane as the framebuffer holds it (Rgba8 {r, g, b, a} in memory).
SHADESTEP_LANES_INLINE void pack_rgba8(const SpanBlock& b, Uints& out) {
    static_assert(sizeof(Rgba8) == 4 && std::endian::native == std::endian::little);
    const Uints r = __builtin_convertvector(b.rgba[0], Uints), g = __builtin_convertvector(b.rgba[1], Uints);
    const Uints bl = __builtin_convertvector(b.rgba[2], Uints), a = __builtin_convertvector(b.rgba[3], Uints);
    out = r | (g << 8) | (bl << 16) | (a << 24);
}

// span_weights and depth24_of for the pixels x0 .. x0 + n - 1.
SHADESTEP_LANES_INLINE void block_weights(const ScanlineTrace& s, int x0, SpanBlock& b) {
    const double x4 = s.p4.x, x5 = s.p5.x, dx = x5 - x4;
    if (dx != 0.0) {
        const Doubles xp = __builtin_convertvector(lane_index() + x0, Doubles) + 0.5;  // pixel centres
        b.a4 = (x5 - xp) / dx;
        b.a5 = (xp - x4) / dx;
    } else {  // every lane at point 4
        b.a4 = Doubles{} + 1.0;
        b.a5 = Doubles{};
    }
    const Floats z = __builtin_convertvector(b.a4 * s.p4.z + b.a5 * s.p5.z, Floats);
    const Floats zero{};
    const Floats clamped = z > 0.0f ? (z < 1.0f ? z : zero + 1.0f) : zero;
    round_even_lanes(clamped * 16777215.0f, b.depth);
}

// apply_perspective on every lane: w4, w5 (as floats, as shade_at uses them).
SHADESTEP_LANES_INLINE void block_applied_weights(Interpolation interpolation, const ScanlineTrace& s, SpanBlock& b) {
    if (interpolation == Interpolation::perspective) {
        const Doubles q = b.a4 * s.p4.q + b.a5 * s.p5.q;
        // 1/w at p is never 0 for a drawn polygon. A lane whose q is 0 in float (0, or under
        // 1e-45) sends the block one pixel at a time through apply_perspective.
        if (all_lanes(__builtin_convertvector(q, Floats) != 0.0f)) {
            b.w4 = __builtin_convertvector(b.a4 * s.p4.q / q, Floats);
            b.w5 = __builtin_convertvector(b.a5 * s.p5.q / q, Floats);
        } else {
            Floats w4s{}, w5s{};  // whole vectors, written lane by lane
            for (int l = 0; l < b.n; ++l) {
                double w4 = 0, w5 = 0, q_l = 0;
                apply_perspective(interpolation, b.a4[l], b.a5[l], s.p4.q, s.p5.q, &w4, &w5, &q_l);
                w4s[l] = float(w4);
                w5s[l] = float(w5);
            }
            b.w4 = w4s;
            b.w5 = w5s;
        }
    } else {
        b.w4 = __builtin_convertvector(b.a4, Floats);
        b.w5 = __builtin_convertvector(b.a5, Floats);
    }
}

// The model at Pp with Np on every lane of a filled block (Phong), and rgba8 of each colour:
// the end of shade_block, and what a relight (relight.cpp) runs on each kept Np and Pp.
SHADESTEP_LANES_INLINE void light_phong_lanes(const ShadeContext& ctx, ShadeBlock& p, Ints (&rgba)[4]) {
    if (fixed_equation(ctx.lighting.form)) {  // one pixel at a time
        for (int l = 0; l < kLanes; ++l) {
            const glm::vec3 N = normalize_or_zero({p.N[0][l], p.N[1][l], p.N[2][l]});
            const glm::vec4 color = illuminate(ctx.lighting, {p.P[0][l], p.P[1][l], p.P[2][l]}, N);
            for (int c = 0; c < 4; ++c) p.color[c][l] = color[c];
        }
    } else {
        illuminate_deck_shader(ctx.lighting, p);
    }
    for (int c = 0; c < 4; ++c) {
        Floats color;
        std::memcpy(&color, p.color[c], sizeof color);
        unorm8_lanes(color, rgba[c]);
    }
}

// shade_at and rgba8 on every lane (not for flat: its colour is the polygon's).
SHADESTEP_LANES_INLINE void shade_block(const ShadeContext& ctx, const ScanlineTrace& s, SpanBlock& b) {
    block_applied_weights(ctx.interpolation, s, b);
    if (ctx.method == Method::gouraud || ctx.method == Method::color) {
        for (int c = 0; c < 4; ++c) unorm8_lanes(b.w4 * s.p4.I[c] + b.w5 * s.p5.I[c], b.rgba[c]);  // Ip
        return;
    }
    // Phong: Np and Pp, then the model there.
    ShadeBlock p;
    for (int c = 0; c < 3; ++c) {
        const Floats N = b.w4 * s.p4.N[c] + b.w5 * s.p5.N[c];
        const Floats P = b.w4 * s.p4.P[c] + b.w5 * s.p5.P[c];
        std::memcpy(p.N[c], &N, sizeof N);
        std::memcpy(p.P[c], &P, sizeof P);
    }
    light_phong_lanes(ctx, p, b.rgba);
}

}  // namespace shadestep::detail
