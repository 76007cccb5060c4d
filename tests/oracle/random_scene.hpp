// Seeded random scenes for the core-vs-OpenGL comparison: thin, large, partly off-screen and
// sub-pixel triangles and quads, random (not necessarily unit) normals, 1-3 positional and
// directional lights with attenuation and spotlights, local and infinite viewer, shininess
// 0..128, glOrtho and gluPerspective cameras. Deterministic on every platform (own generator
// and own distributions, no <random> distributions).
#pragma once

#include "shadestep/scene.hpp"

#include <cstdint>
#include <string>

namespace shadestep::oracle {

Scene random_scene(std::uint64_t seed);

// A one-line description of what the generator chose ("seed 17: 96x64 perspective, 23 triangles,
// 2 lights (positional+spot, directional), local viewer, shininess 0, depth test").
std::string describe_random_scene(std::uint64_t seed);

}  // namespace shadestep::oracle
