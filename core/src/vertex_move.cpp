// Moving a vertex on screen (shadestep/vertex_move.hpp).
#include "shadestep/vertex_move.hpp"

#include "moved_vertex.hpp"
#include "vertex_stage.hpp"

#include "shadestep/float_chars.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace shadestep {

namespace {

// A number of the text, all of it ("6.4", "-0.5", "1e-3").
std::optional<float> read_float(std::string_view t) {
    while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
    while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
    if (t.empty()) return std::nullopt;
    double v = 0;  // chars::: the browser build's libc++ has no floating-point from_chars
    const auto [end, ec] = chars::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
    if (std::isfinite(v) && std::fabs(v) > double(std::numeric_limits<float>::max())) return std::nullopt;
    return float(v);
}

// The window point of mesh position `position` (with the scene's moves), as prepare_geometry
// computes it.
detail::PositionData moved_position_data(const Scene& scene, std::uint32_t position) {
    const glm::mat4 MV = scene_modelview(scene);
    const glm::mat4 MVP = scene.camera.projection(scene.viewport) * MV;
    detail::PositionData d =
        detail::position_data(MV, MVP, scene.viewport, detail::cpu_has_fma(), scene.mesh.positions[position]);
    if (const WindowOverride* o = window_override(scene, position)) detail::move_to_window(d, MV, MVP, scene.viewport, o->x, o->y);
    return d;
}

// Twice the signed area of polygon `p` from its corners' snapped window positions (0: nothing
// drawn). Corners behind the eye are left out of this check (the clipper decides those).
std::int64_t snapped_area2(const Scene& scene, const Polygon& p) {
    std::vector<detail::PositionData> corner;
    for (std::uint32_t v : scene.mesh.corners(p)) corner.push_back(moved_position_data(scene, scene.mesh.vertices[v].position));
    std::int64_t area2 = 0;
    for (std::size_t i = 0; i < corner.size(); ++i) {
        const detail::PositionData& a = corner[i];
        const detail::PositionData& b = corner[(i + 1) % corner.size()];
        if (!(a.clip.w > 0.0f)) return 1;
        area2 += a.x_fixed * b.y_fixed - b.x_fixed * a.y_fixed;
    }
    return area2;
}

std::string number(float v) {
    char buf[32];
    const auto [end, ec] = chars::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

}  // namespace

Result<VertexMove> parse_vertex_move(std::string_view text) {
    const std::string shown(text);
    const auto bad = [&](const std::string& why) {
        return Result<VertexMove>(reason_only(why));
    };
    const std::size_t eq = text.find('='), comma = text.find(',', eq == std::string_view::npos ? 0 : eq);
    if (eq == std::string_view::npos || comma == std::string_view::npos)
        return bad("expected K=X,Y (vertex K = 1, 2, 3... of the polygon at window X,Y in pixels, e.g. 2=6.4,0.72)");
    VertexMove m;
    const std::string_view k = text.substr(0, eq);
    const auto [kend, kec] = std::from_chars(k.data(), k.data() + k.size(), m.vertex);
    if (kec != std::errc() || kend != k.data() + k.size() || m.vertex < 1)
        return bad("the vertex K must be a whole number from 1 (the deck's vertices 1, 2, 3)");
    const std::optional<float> x = read_float(text.substr(eq + 1, comma - eq - 1));
    const std::optional<float> y = read_float(text.substr(comma + 1));
    if (!x || !y) return bad("X and Y must be numbers with a decimal point, e.g. 2=6.4,0.72");
    if (!std::isfinite(*x) || !std::isfinite(*y)) return bad("X and Y must be finite numbers");
    m.x = *x;
    m.y = *y;
    return m;
}

const WindowOverride* window_override(const Scene& scene, std::uint32_t position) {
    for (const WindowOverride& o : scene.window_overrides)
        if (o.position == position) return &o;
    return nullptr;
}

std::optional<glm::vec2> vertex_window_position(const Scene& scene, std::uint32_t polygon, int vertex) {
    if (polygon >= scene.mesh.polygons.size()) return std::nullopt;
    const Polygon& p = scene.mesh.polygons[polygon];
    if (vertex < 1 || std::uint32_t(vertex) > p.count) return std::nullopt;
    const detail::PositionData d =
        moved_position_data(scene, scene.mesh.vertices[scene.mesh.corners(p)[std::size_t(vertex - 1)]].position);
    if (!(d.clip.w > 0.0f)) return std::nullopt;
    return glm::vec2(d.x, d.y);
}

Result<bool> move_vertex(Scene& scene, std::uint32_t polygon, const VertexMove& move) {
    const std::string what = "vertex " + std::to_string(move.vertex) + " of polygon " + std::to_string(polygon);
    if (polygon >= scene.mesh.polygons.size())
        return reason_only("polygon " + std::to_string(polygon) + " does not exist (the mesh has " +
                           std::to_string(scene.mesh.polygons.size()) + ")");
    const Polygon& p = scene.mesh.polygons[polygon];
    if (move.vertex < 1 || std::uint32_t(move.vertex) > p.count)
        return reason_only("polygon " + std::to_string(polygon) + " has no vertex " + std::to_string(move.vertex) +
                           " (its vertices are 1 to " + std::to_string(p.count) + ")");
    if (!std::isfinite(move.x) || !std::isfinite(move.y))
        return reason_only(what + ": the window point must be finite numbers");
    if (std::abs(move.x) > kMaxMovedCoordinate || std::abs(move.y) > kMaxMovedCoordinate)
        return reason_only(what + ": (" + number(move.x) + ", " + number(move.y) + ") is beyond " +
                           number(kMaxMovedCoordinate) + " pixels");
    const std::uint32_t position = scene.mesh.vertices[scene.mesh.corners(p)[std::size_t(move.vertex - 1)]].position;
    if (!(moved_position_data(scene, position).clip.w > 0.0f))
        return reason_only(what + " is behind the eye (w <= 0): it has no window point to move");

    // The polygons using the position, and which of them have an area now (a polygon of zero
    // area already is not the move's doing).
    std::vector<std::size_t> users;
    for (std::size_t k = 0; k < scene.mesh.polygons.size(); ++k) {
        const auto corners = scene.mesh.corners(scene.mesh.polygons[k]);
        if (std::any_of(corners.begin(), corners.end(),
                        [&](std::uint32_t v) { return scene.mesh.vertices[v].position == position; }) &&
            snapped_area2(scene, scene.mesh.polygons[k]) != 0)
            users.push_back(k);
    }
    const std::vector<WindowOverride> before = scene.window_overrides;
    auto& list = scene.window_overrides;
    list.erase(std::remove_if(list.begin(), list.end(), [&](const WindowOverride& o) { return o.position == position; }),
               list.end());
    list.push_back(WindowOverride{position, move.x, move.y});
    for (std::size_t k : users) {
        if (snapped_area2(scene, scene.mesh.polygons[k]) != 0) continue;
        scene.window_overrides = before;
        return reason_only(what + " at (" + number(move.x) + ", " + number(move.y) + ") leaves polygon " +
                           std::to_string(k) + " with zero area (its vertices on one line): nothing would be drawn");
    }
    return true;
}

}  // namespace shadestep
