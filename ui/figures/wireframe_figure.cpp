// The wireframe figure, the deck's figure (a): every polygon's edges, projected by the scene's
// camera to window coordinates as OpenGL's glPolygonMode(GL_LINE) draws them (clipped to the
// viewport; an edge behind the eye is left out), fitted into the figure.
#include "figures/common.hpp"

#include "shadestep/camera.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace shadestep::fig {

namespace {
constexpr std::size_t kMaxWireframeEdges = 60000;
}

void draw_wireframe(Ctx& x) {
    Canvas& c = x.c;
    const Scene& s = x.scene();
    const Mesh& mesh = s.mesh;
    // 1. Unique edges (by position pair).
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const Polygon& p : mesh.polygons) {
        const auto cs = mesh.corners(p);
        for (std::size_t i = 0; i < cs.size() && edges.size() <= kMaxWireframeEdges; ++i) {
            std::uint32_t a = mesh.vertices[cs[i]].position, b = mesh.vertices[cs[(i + 1) % cs.size()]].position;
            if (a > b) std::swap(a, b);
            edges.insert({a, b});
        }
    }
    const std::string n = std::to_string(mesh.polygons.size());
    const double top = x.title();
    const bool too_many = edges.size() > kMaxWireframeEdges;
    const double cap_top = x.caption_box({subst(x.w(too_many ? W::wireframe_too_many : W::wireframe_caption, (long long)mesh.polygons.size()), {n})});
    // 2. The viewport fitted into the area, y up.
    const double mg = x.u() * 0.8;
    const Rect area{mg, top, x.size.width - 2 * mg, cap_top - top - mg};
    const Viewport& vp = s.viewport;
    const double k = std::min(area.w / vp.width, area.h / vp.height);
    const double ox = area.x + (area.w - k * vp.width) / 2, oy = area.y + (area.h - k * vp.height) / 2;
    const Rect frame{ox, oy, k * vp.width, k * vp.height};
    c.fill_rect(frame, kPaper);
    c.stroke_rect(frame, x.stroke(kGrid, 0.6));
    if (too_many) {
        c.image(sharp(x.image(), frame.w), frame);
        return;
    }
    const glm::mat4 mvp = s.camera.projection(vp) * scene_modelview(s);
    std::vector<glm::vec4> clip(mesh.positions.size());
    for (std::size_t i = 0; i < clip.size(); ++i) clip[i] = mvp * glm::vec4(mesh.positions[i], 1.0f);
    auto to_fig = [&](const glm::vec4& q) {
        const glm::vec3 wv = ndc_to_window(vp, glm::vec3(q) / q.w);
        return Point{ox + (double(wv.x) - vp.x) * k, oy + (vp.height - (double(wv.y) - vp.y)) * k};
    };
    c.push_clip(frame);
    const Stroke st{kInk, std::max(2.0, std::min(x.u() / 10.0, k * 0.6)), false};
    for (const auto& [a, b] : edges) {
        if (clip[a].w <= 0 || clip[b].w <= 0) continue;
        c.line(to_fig(clip[a]), to_fig(clip[b]), st);
    }
    c.pop_clip();
}

}  // namespace shadestep::fig
