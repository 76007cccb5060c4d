// Moving a vertex on screen: the stage's drag and `shadestep trace / figure --vertex K=X,Y`.
// A moved vertex is a window-space override of the position it uses (Scene::window_overrides):
// the vertex stage draws that position at (x, y) exactly, with its clip coordinates and its
// eye-space point P taken back through the projection to match (so clipping, Phong's Pp and a
// local viewer follow it); its normal, its colour and the other positions stay. Every polygon
// sharing the position (the Gaussian's neighbours) moves with it; the recording re-derives
// the moved corners the same way (Recording::moved_vertices), so trace and image agree.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/scene.hpp"

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace shadestep {

// One move: vertex `vertex` (1-based, as the deck numbers a polygon's vertices 1, 2, 3) to
// window (x, y), in pixels with the origin at the bottom-left (as the stage and the trace show them).
struct VertexMove {
    int vertex = 0;
    float x = 0, y = 0;
};

// Limit of a moved vertex's coordinates, in pixels (far past any viewport: 2 * 16384 + 16384).
inline constexpr float kMaxMovedCoordinate = 65536.0f;

// "K=X,Y" (`--vertex 2=6.4,0.72`; X and Y with a decimal point). Errors are reason_only.
Result<VertexMove> parse_vertex_move(std::string_view text);

// Moves vertex move.vertex of mesh polygon `polygon` (0-based, as `--polygon K`) to (x, y),
// replacing an earlier move of the same position. Refused (reason_only, the scene unchanged):
// no such polygon or vertex, a coordinate that is not finite or beyond kMaxMovedCoordinate, a
// vertex behind the eye (w <= 0), or a move that leaves a polygon using it with zero area.
Result<bool> move_vertex(Scene& scene, std::uint32_t polygon, const VertexMove& move);

// Where the vertex stage puts vertex `vertex` (1-based) of mesh polygon `polygon`, moved or not
// (the window point before snapping); nullopt for no such vertex or one behind the eye.
std::optional<glm::vec2> vertex_window_position(const Scene& scene, std::uint32_t polygon, int vertex);

// The override of mesh position `position`, if it is moved.
const WindowOverride* window_override(const Scene& scene, std::uint32_t position);

}  // namespace shadestep
