// The deck's vocabulary: every name the lecture gives a quantity (I4, I5, N4, N5, Ip, Np, w4, w5,
// N.L, N.H^ns...) and the few shadestep adds (depth24, rgba8...), each spelled once, in one table
// (core/src/vocabulary.cpp), with its level, its type, the methods it exists for, its meaning and
// how to read it from a recording. The trace writer (app/io/trace_format.cpp: its JSON keys and
// CSV columns), the lesson placeholders (core/src/lesson_placeholders.cpp: {I4.r}, {N.L@p}) and the
// inspector's formulas (ui/src/formulas.cpp) take every name from here; tests/test_vocabulary.cpp
// checks that the three agree.
//
// A vertex name is a stem followed by the vertex's label, as in the deck: x1, I2, N3 (stem x, I,
// N; label 1, 2, 3; "c" for a vertex made by clipping). The trace writes a vertex's values under
// their stems inside the vertex's object, which carries its label.
#pragma once

#include "shadestep/lighting.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/trace.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::vocabulary {

// Where a quantity lives: the scene, the mesh (not in a recording), a polygon, one of its
// vertices, a scanline (points 4 and 5), a pixel p, or the illumination model at a site.
enum class Level { scene, mesh, polygon, vertex, scanline, pixel, lighting };
// scalar: a real number; integer; vec3: x, y, z; rgb: a colour term r, g, b (its alpha is not
// part of the term); rgba: a colour r, g, b, a (texts print r, g, b); rgba8: the 8-bit value
// written; flag: true or false (the trace only: a text cannot print it).
enum class Type { scalar, integer, vec3, rgb, rgba, rgba8, flag };

// The methods a name exists for, as a bit set.
inline constexpr unsigned kFlat = 1, kGouraud = 2, kPhong = 4, kColor = 8;
inline constexpr unsigned kAll = kFlat | kGouraud | kPhong | kColor;
inline constexpr unsigned kNotPhong = kFlat | kGouraud | kColor;  // intensities interpolated (or flat)
inline constexpr unsigned kLit = kFlat | kGouraud | kPhong;       // the illumination model is evaluated
unsigned method_bit(Method m);
inline bool exists_for(unsigned methods, Method m) { return (methods & method_bit(m)) != 0; }

// Every name, in the table's order (which is the trace's order of keys).
enum class Name {
    // scene
    triangles, polygons, width, height, lights, ns, ka, kd, ks, ke, Ia, Il, Lpos,
    // mesh: the averaged vertex normal and the deck program's calculateNormal
    N_V, N_k, w_k, m, V1, V2, V3,
    // polygon
    polygon, source_polygon, zero_area, clipped, culled, nonconvex, scanlines, If,
    // vertex stems (x1, y2, I3...)
    vertex_x, vertex_y, vertex_z, vertex_q, vertex_I, vertex_N, vertex_P,
    // scanline: points 4 and 5
    scanline, row, y4, y5, x4, x5, top4, bottom4, s4_top, s4_bottom, w4_top, w4_bottom,
    top5, bottom5, s5_top, s5_bottom, w5_top, w5_bottom, x_begin, x_end, z4, z5, q4, q5,
    I4, I5, N4, N5, P4, P5,
    // pixel p
    x, y, xp, yp, t, w4, w5, Ip, Np_raw, Np, Pp, color, rgba8, z, depth24, depth_passed,
    // the illumination model at a site; the per-light terms (light 0 in texts)
    P, N, V, emission, kaIa, Iraw, I,
    L, H, distance, N_dot_L, N_dot_H, f, attenuation, spot, N_dot_H_ns, R, R_dot_V, R_dot_V_ns,
    ambient, diffuse, specular,
    count
};

// A value read from a recording: one number or up to four (type says how many).
struct Value {
    Type type = Type::scalar;
    std::array<double, 4> v{};
};

// What a name is read from: the scene, the polygon in question and its vertices, one vertex, a
// scanline, a pixel, the illumination at a site and one light's terms in it. A reader needs only
// what its level names (a scanline name: `scanline` and `vertices`).
struct Site {
    const Scene* scene = nullptr;
    const PolygonTrace* polygon = nullptr;
    std::uint32_t polygon_index = 0;
    std::span<const WindowVertex> vertices;
    const WindowVertex* vertex = nullptr;
    const ScanlineTrace* scanline = nullptr;
    std::uint32_t scanline_index = 0;
    const PixelTrace* pixel = nullptr;
    const Illumination* lighting = nullptr;
    const LightTerms* light = nullptr;
};

struct Entry {
    Name id;
    const char* name;       // as the deck spells it (a vertex name: its stem)
    Level level;
    Type type;
    unsigned methods;       // kAll, kPhong, ...
    bool per_light;         // a lighting term of one light (L, N.L, specular...)
    const char* meaning;    // one line
    const char* recording;  // where it is in a recording (trace.hpp, lighting.hpp)
    Value (*read)(const Site&);  // nullptr: not in a recording (scene or mesh explanations)
};

// The whole table, in order; entry(id) and name(id) index it.
std::span<const Entry> entries();
const Entry& entry(Name id);
const char* name(Name id);

// The entry a spelling names: "I4", "N.L", or a vertex name "x1".."x3" (then *vertex_label is
// set to 1..3); nullptr when no entry is spelled so.
const Entry* find(std::string_view spelling, int* vertex_label = nullptr);

// A vertex's label as the deck writes it: "1", "2", "3"; "c" for a vertex made by clipping (0).
std::string vertex_label(int label);
// A vertex name: the stem and the label: "I1", "yc".
std::string vertex_name(Name stem, int label);

// How a name is typeset in a formula: the deck writes a power of a dot product with parentheses,
// so "N.H^ns" is shown "(N.H)^ns"; every other name as it is.
std::string typeset(Name id);

// --- How the deck computes each quantity from the others ---------------------------------------
// A second table, beside the names: for each computed quantity, the quantities its formula
// takes (Ip = w4 I4 + w5 I5 takes w4, w5, I4, I5), and the weights that sum to one with another
// (w4 + w5 = 1: one gives the other). A name it does not list is an input (read from the scene,
// the mesh or the window position). An exercise hides what its answer gives away (gives_away).
//
// Where a value is: a lighting name at a site ("p", "flat", "1".."3"); a vertex name at its
// label ("1".."3"); every other name at the exercise's own place (its scanline, its pixel): "".
struct Placed {
    Name name = Name::count;
    std::string site;
    friend bool operator==(const Placed&, const Placed&) = default;
};
// The quantities `id`'s formula takes (empty: an input).
std::span<const Name> computed_from(Name id);
// The weights that sum to one with `id` (w4 with w5, s4_top with s4_bottom...): empty for others.
std::vector<Name> complements(Name id);
// Everything that gives `answer` (at `site`) away at once: the answer, the weights that sum to
// one with it, and every quantity computed from any of those, followed through the table
// (a lighting result at vertex k is the vertex's I, at p the pixel's colour, at "flat" the
// polygon's flat colour). In the table's order of discovery, each once.
std::vector<Placed> gives_away(Name answer, const std::string& site);

// Spellings used before this table, still read where files use them.
enum class Former { lesson, trace };  // in lesson placeholders (read), or in saved traces (documented)
struct FormerSpelling {
    const char* former;
    Name now;
    Former where;
};
std::span<const FormerSpelling> former_spellings();
// The entry a former lesson-placeholder spelling stands for ("depth" -> depth24), or nullptr.
const Entry* find_former_placeholder(std::string_view spelling);

// Whether a lighting name exists under a lighting form: R, R.V and R.V^ns only under
// phong-reflection, N.H^ns under every other (the trace writes one of the two powers).
bool exists_for_form(Name id, LightingForm form);

// The keys of the trace's JSON that are not quantities: the objects that hold others (lighting,
// lights, vertices, flat), a vertex's label, and where the flat evaluation happened (at, vertex).
std::span<const char* const> trace_structure_keys();

}  // namespace shadestep::vocabulary
