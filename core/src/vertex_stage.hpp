// The vertex stage and a polygon's set-up, shared by the rasterizer (render.cpp) and a
// recording's explanations (trace.cpp), so that a re-derived window vertex is bit for bit the
// one the rasterizer drew with: per position, eye and clip space and where it lands on screen;
// per vertex, its eye-space normal (and colour); per polygon, the flat evaluation, clipping,
// perspective division, the viewport and the snapped coordinates.
// Internal header: not part of the public API.
#pragma once

#include "shadestep/camera.hpp"
#include "shadestep/lighting.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/trace.hpp"

#include "raster_steps.hpp"

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

// The span loop is also compiled for AVX2 (GCC on x86-64), run where the CPU has it; the vertex
// transform likewise uses the FMA instruction where the CPU has it.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHADESTEP_SPAN_AVX2 1
#else
#define SHADESTEP_SPAN_AVX2 0
#endif

namespace shadestep::detail {

// M * v as Mesa's fixed-function vertex program computes positions (ffvertex_prog.c
// emit_transpose_matrix_transform_vec4): MUL by column 0, then a multiply-add per column, which
// llvmpipe's JIT fuses on a CPU with FMA. Summing the products pairwise (as GLM's operator* does)
// differs in the last bit, enough to move a vertex across a 1/256-pixel snapping boundary.
inline glm::vec4 transform_mad(const glm::mat4& m, const glm::vec4& v) {
    glm::vec4 r = m[0] * v.x;
    for (int c = 1; c < 4; ++c)
        for (int i = 0; i < 4; ++i) r[i] = std::fma(m[c][i], v[c], r[i]);
    return r;
}
#if SHADESTEP_SPAN_AVX2
// The same for CPUs with FMA: std::fma becomes the instruction instead of a call into libm (the
// fused result is exact-rounded either way, so the same bits).
[[gnu::target("fma")]] inline glm::vec4 transform_mad_fma(const glm::mat4& m, const glm::vec4& v) {
    glm::vec4 r = m[0] * v.x;
    for (int c = 1; c < 4; ++c)
        for (int i = 0; i < 4; ++i) r[i] = std::fma(m[c][i], v[c], r[i]);
    return r;
}
#endif
inline bool cpu_has_fma() {
#if SHADESTEP_SPAN_AVX2
    return __builtin_cpu_supports("fma");
#else
    return false;
#endif
}

// A vertex in clip space with the attributes that clipping interpolates.
struct ClipVertex {
    glm::vec4 clip{0};
    glm::vec4 I{0};
    glm::vec3 N{0};
    glm::vec3 P{0};
    int label = 0;
    std::uint32_t mesh_vertex = 0;
};

// Per mesh position: eye and clip space, and where the vertex stage puts it on screen
// (perspective division and viewport, as assemble() does for an unclipped corner).
struct PositionData {
    glm::vec4 clip{0};
    glm::vec3 P{0};
    unsigned clip_code = 0;  // planes the position is outside of (clip_code below)
    float x = 0, y = 0, z = 0, q = 1;  // window coordinates and 1/w, as floats (WindowVertex widens them)
    std::int64_t x_fixed = 0, y_fixed = 0;
};

// A corner's window vertex from its position (the lighting's I and N are the caller's).
inline WindowVertex window_position(const PositionData& pd, int label, std::uint32_t mesh_vertex) {
    WindowVertex w;
    w.label = label;
    w.mesh_vertex = mesh_vertex;
    w.x = pd.x;
    w.y = pd.y;
    w.z = pd.z;
    w.q = pd.q;
    w.x_fixed = pd.x_fixed;
    w.y_fixed = pd.y_fixed;
    return w;
}

// Per mesh vertex (OpenGL lights each vertex it is sent).
struct VertexData {
    std::uint32_t position = 0;  // into the positions
    glm::vec3 N{0};
    glm::vec4 I{0};
};

// The clip code of a vertex: bit i set when it is outside plane i (x > w, x < -w, y > w, y < -w,
// z < -w, z > w: right, left, top, bottom, near, far), Mesa's order.
inline unsigned clip_code(const glm::vec4& c) {
    return (c.x > c.w ? 1u : 0u) | (c.x < -c.w ? 2u : 0u) | (c.y > c.w ? 4u : 0u) | (c.y < -c.w ? 8u : 0u) |
           (c.z < -c.w ? 16u : 0u) | (c.z > c.w ? 32u : 0u);
}

// One object-space position through the modelview, the projection and the viewport.
inline PositionData position_data(const glm::mat4& MV, const glm::mat4& MVP, const Viewport& viewport, bool fma,
                                  const glm::vec3& position) {
    const glm::vec4 obj(position, 1.0f);
    PositionData d;
    d.P = glm::vec3(MV * obj);
#if SHADESTEP_SPAN_AVX2
    d.clip = fma ? transform_mad_fma(MVP, obj) : transform_mad(MVP, obj);
#else
    (void)fma;
    d.clip = transform_mad(MVP, obj);
#endif
    d.clip_code = clip_code(d.clip);
    // Perspective division and the viewport for a corner the clipper leaves alone
    // (llvmpipe's fused viewport transform, ndc_to_window); meaningless when w <= 0.
    const float inv_w = 1.0f / d.clip.w;
    const glm::vec3 win = ndc_to_window(viewport, glm::vec3(d.clip) * inv_w);
    d.x = win.x;
    d.y = win.y;
    d.z = win.z;
    d.q = inv_w;
    if (std::isfinite(win.x) && std::isfinite(win.y)) {
        d.x_fixed = std::llrint(double(win.x) * kSubpixelOne);
        d.y_fixed = std::llrint(double(win.y) * kSubpixelOne);
    }
    return d;
}

// A vertex's eye-space normal: the normal matrix applied; GL_NORMALIZE renormalizes for fixed
// function only (the deck's vertex shader passes it on as it is).
inline glm::vec3 vertex_normal(const glm::mat3& NM, bool normalize, Method method, const glm::vec3& normal) {
    glm::vec3 N = NM * normal;
    if (normalize && method != Method::phong) N = normalize_or_zero(N);
    return N;
}

// One polygon from its corners' vertex and position data to window vertices, as OpenGL sets it
// up: the flat evaluation, clipping (Mesa's draw module), perspective division, the viewport,
// the snapped coordinates, the signed area and convexity. Its buffers are reused from polygon
// to polygon.
class PolygonAssembler {
public:
    std::vector<WindowVertex> window;  // the result
    glm::vec4 flat_I{0};
    std::int64_t area2 = 0;            // twice the signed area from the snapped positions
    bool convex = true;
    // From gather():
    unsigned outside_all = 0x3f, outside_any = 0;
    bool w_positive = true;
    bool inside() const { return outside_any == 0; }  // the usual case: nothing to clip

    // corner(i) for i < n: {const VertexData&, const PositionData&} of the polygon's i-th corner
    // in drawing order.
    template <class Corner>
    void gather(std::size_t n, Corner corner) {
        outside_all = 0x3f;
        outside_any = 0;
        w_positive = true;
        for (std::size_t i = 0; i < n; ++i) {
            const PositionData& pd = corner(i).second;
            outside_all &= pd.clip_code;
            outside_any |= pd.clip_code;
            w_positive = w_positive && pd.clip.w > 0.0f;
        }
    }

    // After gather(): everything else. order[i]: the corner number (0-based) of the i-th corner
    // drawn, mesh_vertex[i] its mesh vertex. Fills info's flags and flat evaluation.
    template <class Corner>
    void assemble(const ShadeContext& ctx, const Viewport& viewport, FlatVertex flat_vertex,
                  std::span<const std::uint32_t> order, std::span<const std::uint32_t> mesh_vertex, Corner corner,
                  PolygonTrace& info) {
        const std::size_t n = mesh_vertex.size();
        // Flat shading: the single evaluation, at a vertex or at the centroid.
        flat_I = glm::vec4(0.0f);
        if (ctx.method == Method::flat) {
            if (flat_vertex == FlatVertex::centroid) {
                glm::vec3 P(0.0f), N(0.0f);
                for (std::size_t i = 0; i < n; ++i) {
                    P += corner(i).second.P;
                    N += corner(i).first.N;
                }
                P /= float(n);
                info.flat_source = FlatSource::centroid;
                info.flat_P = P;
                info.flat_N = normalize_or_zero(N);
                flat_I = illuminate(ctx.lighting, info.flat_P, info.flat_N);
            } else {
                const std::size_t i = flat_vertex == FlatVertex::last ? n - 1 : 0;
                const auto [d, pd] = corner(i);
                info.flat_source = FlatSource::vertex;
                info.flat_corner = order[i];
                info.flat_P = pd.P;
                info.flat_N = d.N;
                flat_I = d.I;
            }
            info.flat_I = flat_I;
        }

        window.clear();
        bool culled = false;
        if (inside()) {
            // Nothing to clip: the corners' window coordinates are their positions'.
            culled = !w_positive;
            if (!culled) {
                for (std::size_t i = 0; i < n; ++i) {
                    const auto [d, pd] = corner(i);
                    WindowVertex w = window_position(pd, int(order[i]) + 1, mesh_vertex[i]);
                    w.I = ctx.method == Method::flat ? flat_I : d.I;
                    w.N = d.N;
                    w.P = pd.P;
                    window.push_back(w);
                }
            }
        } else {
            // Clip to the view volume, as Mesa's draw module does (draw_pipe_clip.c): only against the
            // planes some corner is outside of, in its plane order, from the corners' own clip codes.
            clip_a_.clear();
            for (std::size_t i = 0; i < n; ++i) {
                const auto [d, pd] = corner(i);
                clip_a_.push_back(ClipVertex{pd.clip, d.I, d.N, pd.P, int(order[i]) + 1, mesh_vertex[i]});
            }
            culled = outside_all != 0;  // wholly outside one plane
            for (int plane = 0; plane < 6 && !culled; ++plane) {
                if (!(outside_any & (1u << plane))) continue;
                clip_against(plane);
                info.clipped = true;
                culled = clip_a_.size() < 3;
            }
            for (const ClipVertex& cv : clip_a_) culled = culled || !(cv.clip.w > 0.0f);

            // Perspective division and the viewport: window coordinates, snapped copies for coverage.
            if (!culled) {
                for (const ClipVertex& cv : clip_a_) {
                    const float inv_w = 1.0f / cv.clip.w;
                    // Vertices from the vertex stage: llvmpipe's fused viewport transform (ndc_to_window);
                    // vertices made by the clipper: its own C code, (x * (1/w)) * scale + translate, unfused.
                    const glm::vec3 win = cv.label != 0 ? ndc_to_window(viewport, glm::vec3(cv.clip) * inv_w)
                                                        : clipper_window(viewport, glm::vec3(cv.clip), inv_w);
                    WindowVertex w;
                    w.label = cv.label;
                    w.mesh_vertex = cv.mesh_vertex;
                    w.x = win.x;
                    w.y = win.y;
                    w.z = win.z;
                    w.q = inv_w;
                    w.x_fixed = std::llrint(double(win.x) * kSubpixelOne);
                    w.y_fixed = std::llrint(double(win.y) * kSubpixelOne);
                    w.I = ctx.method == Method::flat ? flat_I : cv.I;
                    w.N = cv.N;
                    w.P = cv.P;
                    window.push_back(w);
                }
            }
        }
        info.culled = culled;

        // Twice the signed area from the snapped positions: zero draws nothing, as in OpenGL.
        area2 = 0;
        for (std::size_t i = 0; i < window.size(); ++i) {
            const WindowVertex& a = window[i];
            const WindowVertex& b = window[(i + 1) % window.size()];
            area2 += a.x_fixed * b.y_fixed - b.x_fixed * a.y_fixed;
        }
        info.zero_area = !culled && area2 == 0;

        convex = window.size() == 3 || is_convex(area2);
        info.nonconvex = !culled && !info.zero_area && !convex;
        info.vertex_count = std::uint32_t(window.size());
    }

private:
    // Signed distance to plane i, evaluated as Mesa's dot4 with its plane vectors.
    static float plane_distance(const glm::vec4& c, int plane) {
        static constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                                                {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};
        const float* p = kPlanes[plane];
        return c.x * p[0] + c.y * p[1] + c.z * p[2] + c.w * p[3];
    }
    // OUT + t (IN - OUT) for the position and every attribute, as Mesa's LINTERP.
    static ClipVertex interpolate(float t, const ClipVertex& out, const ClipVertex& in) {
        ClipVertex m;
        m.clip = out.clip + t * (in.clip - out.clip);
        m.I = out.I + t * (in.I - out.I);
        m.N = out.N + t * (in.N - out.N);
        m.P = out.P + t * (in.P - out.P);
        m.label = 0;  // made by clipping
        m.mesh_vertex = out.mesh_vertex;
        return m;
    }
    static glm::vec3 clipper_window(const Viewport& vp, glm::vec3 clip, float inv_w) {
        const float sx = float(vp.width) * 0.5f, tx = float(vp.x) + sx;
        const float sy = float(vp.height) * 0.5f, ty = float(vp.y) + sy;
        const float sz = (vp.depth_far - vp.depth_near) * 0.5f, tz = (vp.depth_far + vp.depth_near) * 0.5f;
        return {clip.x * inv_w * sx + tx, clip.y * inv_w * sy + ty, clip.z * inv_w * sz + tz};
    }

    // Sutherland-Hodgman against one plane, written as Mesa's do_clip_tri: the new vertex is
    // interpolated from whichever end lies nearer the plane. Attributes are interpolated
    // linearly in clip space, as OpenGL does.
    void clip_against(int plane) {
        clip_b_.clear();
        const std::size_t n = clip_a_.size();
        for (std::size_t i = 0; i < n; ++i) {
            const ClipVertex& prev = clip_a_[i];
            const ClipVertex& vert = clip_a_[(i + 1) % n];
            const float dp_prev = plane_distance(prev.clip, plane), dp = plane_distance(vert.clip, plane);
            bool different_sign;
            if (dp_prev >= 0.0f) {
                clip_b_.push_back(prev);
                different_sign = dp < 0.0f;
            } else {
                different_sign = !(dp < 0.0f);
            }
            if (!different_sign) continue;
            const float denom = dp - dp_prev;
            if (dp < 0.0f) {  // going out
                clip_b_.push_back(-dp < dp_prev ? interpolate(dp / denom, vert, prev) : interpolate(-dp_prev / denom, prev, vert));
            } else {  // coming back in
                clip_b_.push_back(-dp_prev < dp ? interpolate(-dp_prev / denom, prev, vert) : interpolate(dp / denom, vert, prev));
            }
        }
        clip_a_.swap(clip_b_);
    }

    // Convex on screen: every turn the same way (or straight) and y changes direction twice.
    bool is_convex(std::int64_t area) const {
        const std::size_t n = window.size();
        int y_turns = 0, last_dy = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const WindowVertex& a = window[i];
            const WindowVertex& b = window[(i + 1) % n];
            const WindowVertex& c = window[(i + 2) % n];
            const std::int64_t turn = (b.x_fixed - a.x_fixed) * (c.y_fixed - b.y_fixed) -
                                      (b.y_fixed - a.y_fixed) * (c.x_fixed - b.x_fixed);
            if ((turn > 0 && area < 0) || (turn < 0 && area > 0)) return false;
        }
        for (std::size_t i = 0; i < 2 * n; ++i) {  // walk twice around to count direction changes cyclically
            const std::int64_t dy = window[(i + 1) % n].y_fixed - window[i % n].y_fixed;
            const int sign = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
            if (sign == 0) continue;
            if (last_dy != 0 && sign != last_dy && i >= n) ++y_turns;
            last_dy = sign;
        }
        return y_turns <= 2;
    }

    std::vector<ClipVertex> clip_a_, clip_b_;
};

}  // namespace shadestep::detail
