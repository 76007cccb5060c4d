// The normals of the deck's Gaussian programs, explained per vertex for the inspector: which
// calculateNormal call (if any) gave a vertex its glNormal3f, and with which three points.
// (The averaged N_V with its face list is explain_vertex_normal in mesh.hpp; it works on every
// mesh layout, the deck-face / deck-vertex ones included, since it goes by shared positions.)
#pragma once

#include "shadestep/mesh.hpp"

#include <cstdint>
#include <optional>

namespace shadestep {

// m[i][j] of the Gaussian of `size` cells per side stored at Mesh::positions[position]
// (the inverse of gaussian_position), or nullopt when the index is not one of its points.
struct GaussianPoint {
    int i = 0, j = 0;  // 1 .. size + 1
};
std::optional<GaussianPoint> gaussian_point_of(int size, std::uint32_t position);

// calculateNormal at m[i][j]: normalize(crossproduct(V2 - V1, V1 - V3)), V1 = m[i][j],
// V2 = m[i][j+1], V3 = m[i+1][j]. `exists` is false on the last row or column (i or j = size + 1):
// the deck computes no normal there (the deck-vertex program then sends none for that vertex and
// GL's current normal, the previous glNormal3f, stays in effect).
struct DeckCalculateNormal {
    GaussianPoint at;
    bool exists = false;
    glm::vec3 V1{0}, V2{0}, V3{0};
    glm::vec3 N{0};
};
DeckCalculateNormal deck_calculate_normal_at(int size, GaussianPoint at);

}  // namespace shadestep
