// Term maps: one quantity of the deck's model at every covered pixel of the image (N.L, N.H,
// N.H^ns, the diffuse and specular terms, kaIa, the clamp, w4, the difference of two methods),
// with the colour scales that draw it. Every value is the core's own: read from a recording by
// explain_pixel, the function `shadestep trace --pixel` prints, at the fragment the image shows
// (the last one drawn there that passed the depth test).
//
// Where the model is evaluated: N.L, N.H, N.H^ns, diffuse, specular, kaIa and the clamp are the
// illumination model at each pixel's own point and normal (Pp, Np), which only Phong computes:
// their map is the scene rendered with method phong, whatever its own method (Gouraud evaluates
// the model at the vertices, flat once per polygon). A value equals
// `shadestep trace SCENE --pixel X,Y --method phong`'s lighting (light 0's terms for N.L, N.H,
// N.H^ns, diffuse and specular). w4 is the scene's own method's (the weights do not depend on it).
// A difference "gouraud-phong" is the colour written (`color`, before 8 bits) by the first method
// minus the second's, at the pixels both cover.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/error.hpp"
#include "shadestep/scene.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep {

enum class MapQuantity { N_dot_L, N_dot_H, N_dot_H_ns, diffuse, specular, kaIa, clamp, w4, difference };
// A colour quantity's channel: one of r, g, b, or the mean of the three ((r + g + b) / 3).
enum class MapChannel { mean, r, g, b };

struct MapSpec {
    MapQuantity quantity = MapQuantity::N_dot_H_ns;
    MapChannel channel = MapChannel::mean;  // colour quantities only
    Method a = Method::gouraud, b = Method::phong;  // difference: a − b
    friend bool operator==(const MapSpec&, const MapSpec&) = default;
};

// The quantities' names, as the vocabulary spells them (vocabulary.hpp): "N.L", "N.H", "N.H^ns",
// "diffuse", "specular", "kaIa", "w4"; the clamp "clamp" (Iraw − I, what clamping to [0, 1]
// removed); a difference "gouraud-phong" (any two of flat, gouraud, phong, color). A colour
// quantity (diffuse, specular, kaIa, clamp, a difference) takes ".r", ".g" or ".b" for one
// channel; without it, the mean of the three.
std::vector<std::string> map_quantity_names();  // the base names, for lists and messages
// The spec a name spells, or why it spells none (the reason lists every valid name).
Result<MapSpec> parse_map_quantity(std::string_view name);
std::string map_quantity_name(const MapSpec& spec);  // parse_map_quantity's inverse
bool colour_quantity(MapQuantity q);
bool lighting_quantity(MapQuantity q);  // evaluated by the model (rendered with phong)
bool diverging(const MapSpec& spec);    // drawn on the diverging scale (a difference)

struct TermMap {
    MapSpec spec;
    int width = 0, height = 0;               // the window's size (the image's)
    std::vector<double> value;               // per pixel, y * width + x (0 where not covered)
    std::vector<std::uint8_t> covered;       // 1: a fragment is shown there
    std::vector<std::uint8_t> saturated;     // 1: some channel of the sum Iraw was clamped (lighting quantities)
    std::size_t covered_count = 0, saturated_count = 0;
    double min = 0, max = 0;                 // over the covered pixels (0, 0 when none)
    Method evaluated = Method::phong;        // the method whose recording gave the values (a difference: a)

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
    std::optional<double> at(int x, int y) const;  // nullopt: outside the image or not covered
};

// The map of `spec` over `scene`. Fails (a reason only) when the scene cannot have it: no light
// for a light's term, N.H^ns under lighting phong-reflection, the same method twice in a
// difference, or a recording over its memory cap.
Result<TermMap> compute_term_map(const Scene& scene, const MapSpec& spec);

// --- Colour scales ------------------------------------------------------------------------------
// Magnitudes: viridis (perceptually uniform, readable in grey and by the colour-blind), as
// matplotlib publishes it (bids/colormap, CC0), its 256 entries sampled at 9 equal steps and
// interpolated linearly. Differences: ColorBrewer's RdBu (11 classes), blue for negative, white
// for 0, red for positive.
Rgba8 viridis(double t);    // t in [0, 1] (clamped)
Rgba8 diverging_rdbu(double t);  // t in [-1, 1] (clamped): -1 blue, 0 white, +1 red

// The range a map is drawn over: [min, max] for magnitudes (widened around a constant map), and
// [-m, m] with m = max(|min|, |max|) for a difference, so that white is 0.
struct MapScale {
    double lo = 0, hi = 1;
    bool diverging = false;
    Rgba8 color(double v) const;  // the scale's colour of value v
};
MapScale map_scale(const TermMap& map);
// The map drawn with its scale: covered pixels in their colour, the rest `background`
// (row 0 = bottom, Framebuffer's layout).
Framebuffer term_map_image(const TermMap& map, const MapScale& scale, Rgba8 background);

}  // namespace shadestep
