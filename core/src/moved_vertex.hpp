// A moved vertex in the vertex stage: a position drawn at a given window point instead of where
// the camera puts it (Scene::window_overrides). Shared by prepare_geometry (render.cpp), a
// recording's re-derivation (trace.cpp) and the checks of vertex_move.cpp, so that all three
// compute the same bits. Internal header: not part of the public API.
#pragma once

#include "vertex_stage.hpp"

#include <glm/matrix.hpp>

namespace shadestep::detail {

// `d` (position_data's result) moved to window (x, y): its window coordinates are x and y
// exactly (and their 1/256-pixel snaps), its clip coordinates those that the perspective division
// and the viewport take to (x, y) at the same w and z (so clipping sees the moved vertex), its
// eye-space point P the one the projection takes there (Phong's Pp and a local viewer follow it).
// A position behind the eye (w <= 0) is left alone (vertex_move.cpp refuses to move it).
inline void move_to_window(PositionData& d, const glm::mat4& MV, const glm::mat4& MVP, const Viewport& vp, float x,
                           float y) {
    if (!(d.clip.w > 0.0f) || (x == d.x && y == d.y)) return;  // behind the eye, or not moved at all
    const float sx = float(vp.width) * 0.5f, tx = float(vp.x) + sx;
    const float sy = float(vp.height) * 0.5f, ty = float(vp.y) + sy;
    d.clip.x = (x - tx) / sx * d.clip.w;
    d.clip.y = (y - ty) / sy * d.clip.w;
    d.clip_code = clip_code(d.clip);
    const glm::vec4 object = glm::inverse(MVP) * d.clip;
    d.P = glm::vec3(MV * (object / object.w));
    d.x = x;
    d.y = y;
    d.x_fixed = std::llrint(double(x) * kSubpixelOne);
    d.y_fixed = std::llrint(double(y) * kSubpixelOne);
}

}  // namespace shadestep::detail
