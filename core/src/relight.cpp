// The deck's last steps again under new lights, for a light drag: a change of the lights leaves
// every polygon, scanline and fragment where it was, so the image is made from each pixel's
// kept fragment (KeptFragments, render.hpp) instead of drawing the polygons:
//   Gouraud: the vertices lit again (prepare), then at each pixel I4 = w_top I1 + w_bottom I2,
//            I5 the same on point 5's edge, and Ip = w4 I4 + w5 I5 with the kept weights;
//   Phong:   the model at each pixel's kept Pp with its Np (light_phong_lanes, as the span);
//   flat:    each pixel's polygon colour, its provoking vertex lit again or the model at its
//            centroid.
// The same operations in the same order as the span (raster_steps.hpp), so the same bits.
#include "shadestep/render.hpp"

#include "rasterizer.hpp"
#include "raster_steps.hpp"
#include "sinks.hpp"

#include <algorithm>
#include <cstring>
#include <thread>
#include <vector>

namespace shadestep {

KeptFragments::KeptFragments() = default;
KeptFragments::~KeptFragments() = default;
KeptFragments::KeptFragments(KeptFragments&&) noexcept = default;
KeptFragments& KeptFragments::operator=(KeptFragments&&) noexcept = default;

void KeptFragments::clear() {
    if (state_) state_->complete = false;
}

namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_geometry(const Scene& a, const Scene& b) {
    const Viewport &va = a.viewport, &vb = b.viewport;
    const Camera &ca = a.camera, &cb = b.camera;
    const ShadingOptions &sa = a.shading, &sb = b.shading;
    return va.x == vb.x && va.y == vb.y && va.width == vb.width && va.height == vb.height &&
           va.depth_near == vb.depth_near && va.depth_far == vb.depth_far &&  //
           ca.eye == cb.eye && ca.center == cb.center && ca.up == cb.up && ca.perspective == cb.perspective &&
           ca.left == cb.left && ca.right == cb.right && ca.bottom == cb.bottom && ca.top == cb.top &&
           ca.fovy == cb.fovy && ca.aspect == cb.aspect && ca.near_val == cb.near_val && ca.far_val == cb.far_val &&
           a.depth_test == b.depth_test && a.normalize == b.normalize && a.model.translate == b.model.translate &&
           a.model.scale == b.model.scale && a.normal_transform == b.normal_transform && sa.method == sb.method &&
           sa.flat_vertex == sb.flat_vertex && sa.interpolation == sb.interpolation &&
           sa.polygon_fill == sb.polygon_fill &&  //
           same_bytes(a.mesh.positions, b.mesh.positions) && same_bytes(a.mesh.vertices, b.mesh.vertices) &&
           same_bytes(a.mesh.indices, b.mesh.indices) && same_bytes(a.mesh.polygons, b.mesh.polygons) &&
           a.window_overrides == b.window_overrides;
}

// f(row_begin, row_end) over the rows, cut into `threads` contiguous ranges, the first here.
template <class F>
void parallel_rows(int rows, int threads, F f) {
    const int parts = std::clamp(threads, 1, std::max(1, rows / 64));
    std::vector<std::thread> pool;
    for (int t = 1; t < parts; ++t) pool.emplace_back([&f, rows, parts, t] { f(rows * t / parts, rows * (t + 1) / parts); });
    f(0, rows / parts);
    for (std::thread& th : pool) th.join();
}

// Gouraud and colour: I4 and I5 from the vertices' new colours, then Ip (edge_point, shade_block).
// `I[v]`: the colour of the kept fragment's vertex v.
template <class Colours>
Rgba8 gouraud_pixel(const detail::KeptFragment& k, const Colours& I) {
    const glm::vec4 I4 = k.w[0] * I[k.vertex[0]] + k.w[1] * I[k.vertex[1]];
    const glm::vec4 I5 = k.w[2] * I[k.vertex[2]] + k.w[3] * I[k.vertex[3]];
    return detail::rgba8(k.w[4] * I4 + k.w[5] * I5);
}

// The window vertices' colours of each clipped polygon, clipped again under the new lights
// (the clipper interpolates the corners' colours: draw_polygon's assembly, run once more).
std::vector<std::vector<glm::vec4>> clip_again(const Scene& scene, const detail::Prepared& prepared,
                                               const detail::ShadeContext& ctx, const std::vector<glm::vec4>& vertex_I,
                                               const std::vector<KeptFragments::State::Clipped>& clipped) {
    std::vector<std::vector<glm::vec4>> colours;
    colours.reserve(clipped.size());
    detail::PolygonAssembler assembler;
    std::vector<std::uint32_t> order, corner_vertex;
    std::vector<detail::VertexData> lit;  // the corners with their new colours
    for (const KeptFragments::State::Clipped& c : clipped) {
        const Polygon& poly = scene.mesh.polygons[c.source];
        const auto corners = scene.mesh.corners(poly);
        order.clear();
        if (c.fan != 0) {
            order = {0, c.fan, c.fan + 1};
        } else {
            for (std::uint32_t i = 0; i < poly.count; ++i) order.push_back(i);
        }
        corner_vertex.clear();
        for (std::uint32_t i : order) corner_vertex.push_back(corners[i]);
        lit.clear();
        for (std::uint32_t v : corner_vertex) {
            lit.push_back(prepared.vertices[v]);
            lit.back().I = vertex_I[v];
        }
        auto corner = [&](std::size_t i) {
            return std::pair<const detail::VertexData&, const detail::PositionData&>(lit[i], prepared.positions[lit[i].position]);
        };
        PolygonTrace info;
        assembler.gather(corner_vertex.size(), corner);
        assembler.assemble(ctx, scene.viewport, scene.shading.flat_vertex, order, corner_vertex, corner, info);
        std::vector<glm::vec4>& I = colours.emplace_back();
        for (const WindowVertex& w : assembler.window) I.push_back(w.I);
    }
    return colours;
}


// Phong: the pixels of one row with a fragment, kLanes at a time through the span's own lighting.
void phong_row(const detail::ShadeContext& ctx, const detail::KeptFragment* kept, Rgba8* out, int width) {
    int x = 0;
    while (x < width) {
        ShadeBlock p{};
        int column[detail::kLanes];
        int n = 0;
        for (; x < width && n < detail::kLanes; ++x) {
            if (kept[x].empty()) continue;
            for (int c = 0; c < 3; ++c) {
                p.N[c][n] = kept[x].w[c];
                p.P[c][n] = kept[x].w[3 + c];
            }
            column[n++] = x;
        }
        if (n == 0) return;
        for (int l = n; l < detail::kLanes; ++l)  // the unused lanes repeat the first (thrown away)
            for (int c = 0; c < 3; ++c) {
                p.N[c][l] = p.N[c][0];
                p.P[c][l] = p.P[c][0];
            }
        detail::Ints rgba[4];
        detail::light_phong_lanes(ctx, p, rgba);
        for (int l = 0; l < n; ++l)
            out[column[l]] = Rgba8{std::uint8_t(rgba[0][l]), std::uint8_t(rgba[1][l]), std::uint8_t(rgba[2][l]),
                                   std::uint8_t(rgba[3][l])};
    }
}

}  // namespace

Scene detail::relight_geometry(const Scene& scene) {
    Scene g = scene;  // what a relight may change left out (same_geometry compares the rest)
    g.name.clear();
    g.lights.clear();
    g.light_model = LightModel{};
    g.material = Material{};
    g.clear_color = glm::vec4(0.0f);
    g.shading.lighting = LightingForm{};
    return g;
}

void detail::begin_keeping(KeptFragments::State& state, const Framebuffer& fb) {
    state.complete = false;
    state.pixels.assign(fb.color.size(), KeptFragment{});
}

void detail::finish_keeping(KeptFragments::State& state, const Framebuffer& fb, const Scene& scene, Prepared&& prepared,
                            bool finished) {
    state.width = fb.width;
    state.height = fb.height;
    state.depth = fb.depth;
    state.geometry = relight_geometry(scene);
    state.prepared = std::move(prepared);  // its lights' colours are not read again
    state.clipped.clear();
    for (const KeptFragment& k : state.pixels)
        if (k.clipped != KeptFragment::kNone) state.clipped.push_back({k.clipped, k.fan});
    std::sort(state.clipped.begin(), state.clipped.end());
    state.clipped.erase(std::unique(state.clipped.begin(), state.clipped.end()), state.clipped.end());
    for (KeptFragment& k : state.pixels) {
        if (k.clipped == KeptFragment::kNone) continue;
        const KeptFragments::State::Clipped key{k.clipped, k.fan};
        k.clipped = std::uint32_t(std::lower_bound(state.clipped.begin(), state.clipped.end(), key) - state.clipped.begin());
    }
    state.complete = finished;
}

bool KeptFragments::fit(const Scene& scene) const {
    return state_ && state_->complete && same_geometry(state_->geometry, scene);
}

bool relight_into(Framebuffer& fb, const Scene& scene, KeptFragments& kept, const RenderOptions& options) {
    if (!kept.fit(scene)) return false;
    KeptFragments::State& st = *kept.state_;
    const int threads = std::clamp(options.threads, 1, 256);
    const Method method = scene.shading.method;
    // The vertices' colours under the new lights (Gouraud, flat), from the kept positions and
    // normals; the colour method's are its positions.
    const detail::Prepared& prepared = st.prepared;
    const detail::ShadeContext ctx = detail::shade_context(scene);
    std::vector<glm::vec4>& vertex_I = st.vertex_I;  // its memory kept from one relight to the next
    if (method == Method::color) {
        vertex_I.resize(prepared.vertices.size());
        for (std::size_t i = 0; i < vertex_I.size(); ++i) vertex_I[i] = prepared.vertices[i].I;
    } else if (method != Method::phong) {
        vertex_I.resize(prepared.vertices.size());  // every vertex a pixel reads is written below
        detail::light_vertices(prepared, ctx, threads, [&](std::size_t i) -> glm::vec4& { return vertex_I[i]; });
    }
    const std::vector<std::vector<glm::vec4>> clipped = clip_again(scene, prepared, ctx, vertex_I, st.clipped);
    if (fb.width != st.width || fb.height != st.height || fb.color.size() != st.pixels.size()) fb = detail::make_framebuffer(scene);
    fb.depth = st.depth;
    const Rgba8 clear = to_rgba8(scene.clear_color);
    parallel_rows(st.height, threads, [&](int row_begin, int row_end) {
        for (int y = row_begin; y < row_end; ++y) {
            const detail::KeptFragment* kept_row = st.pixels.data() + std::size_t(y) * std::size_t(st.width);
            Rgba8* out = fb.color.data() + fb.index(0, y);
            for (int x = 0; x < st.width; ++x) {
                const detail::KeptFragment& k = kept_row[x];
                if (k.empty()) {
                    out[x] = clear;
                } else if (method == Method::gouraud || method == Method::color) {
                    out[x] = k.clipped == detail::KeptFragment::kNone ? gouraud_pixel(k, vertex_I)
                                                                       : gouraud_pixel(k, clipped[k.clipped]);
                } else if (method == Method::flat) {
                    const glm::vec4 flat_I = k.vertex[1] == 1
                                                 ? illuminate(ctx.lighting, {k.w[0], k.w[1], k.w[2]}, {k.w[3], k.w[4], k.w[5]})
                                                 : vertex_I[k.vertex[0]];
                    out[x] = detail::rgba8(flat_I);
                }
            }
            if (method == Method::phong) phong_row(ctx, kept_row, out, st.width);
        }
    });
    return true;
}

}  // namespace shadestep
