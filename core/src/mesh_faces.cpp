#include "shadestep/mesh_faces.hpp"

#include <algorithm>

namespace shadestep {

std::optional<GaussianPoint> gaussian_point_of(int size, std::uint32_t position) {
    size = std::clamp(size, kMinGaussianSize, kMaxGaussianSize);
    const auto n = static_cast<std::uint32_t>(size + 1);
    if (position >= n * n) return std::nullopt;
    GaussianPoint p;
    p.i = static_cast<int>(position / n) + 1;
    p.j = static_cast<int>(position % n) + 1;
    return p;
}

DeckCalculateNormal deck_calculate_normal_at(int size, GaussianPoint at) {
    size = std::clamp(size, kMinGaussianSize, kMaxGaussianSize);
    DeckCalculateNormal out;
    out.at = at;
    out.exists = at.i >= 1 && at.i <= size && at.j >= 1 && at.j <= size;
    if (!out.exists) return out;
    // The same float arithmetic make_gaussian uses, so N is the normal it stored.
    out.V1 = deck_gaussian_point(size, at.i, at.j);
    out.V2 = deck_gaussian_point(size, at.i, at.j + 1);
    out.V3 = deck_gaussian_point(size, at.i + 1, at.j);
    out.N = deck_calculate_normal(out.V1, out.V2, out.V3);
    return out;
}

}  // namespace shadestep
