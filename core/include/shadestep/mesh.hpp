// Polygon meshes in object space: shared positions (the topology the deck's vertex-normal
// average needs), vertices carrying the normal OpenGL would receive with glNormal3f, and
// convex polygons listed as runs of vertex indices in drawing order.
//
// Vertex layout (which Vertex objects exist) per source and normal option:
//   - average / area_weighted / angle_weighted / analytic: one vertex per position, shared by
//     every polygon touching it (vertices[k].position == k; a position no polygon uses gets the
//     zero normal).
//   - face: one vertex per polygon corner (indices[c] == c), so no two polygons share a vertex.
//   - deck_face / deck_vertex (Gaussian): one vertex per glVertex3f call of display(), four per
//     cell in call order: cell c = (i-1)*size + (j-1), vertices[4c+0..3] = strip v0..v3 =
//     m[i+1][j], m[i+1][j+1], m[i][j], m[i][j+1].
//   - file (OBJ): one vertex per distinct (v, vn) pair, in order of first use.
//   - make_polygons with explicit normals: one vertex per position with its given normal.
// Gaussian positions: only the points display() draws, m[i][j] for i, j in 1..size+1, at
// positions[gaussian_position(size, i, j)]; row/column 0 of createMatrix is never used.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/limits.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep {

// Limits (inputs beyond them are InputErrors in make_polygons/load_obj and clamped in the
// generators, whose callers validate first).
inline constexpr std::size_t kMaxPolygonCorners = 64;                 // tinyobj stores counts in a byte
inline constexpr std::uintmax_t kMaxObjFileBytes = 256ull << 20;      // 256 MiB (Limits' default)
static_assert(Limits{}.max_obj_file_bytes == kMaxObjFileBytes);
inline constexpr int kMinGaussianSize = 1, kMaxGaussianSize = 1000;   // cells per side (2 size^2 triangles)
inline constexpr int kMinSphereSlices = 3, kMaxSphereSlices = 1000;
inline constexpr int kMinSphereStacks = 2, kMaxSphereStacks = 1000;

struct Vertex {
    std::uint32_t position = 0;  // index into Mesh::positions (shared between polygons)
    glm::vec3 normal{0, 0, 1};   // object-space normal as passed to glNormal3f (not renormalized)
};

struct Polygon {
    std::uint32_t first = 0;  // first index into Mesh::indices
    std::uint32_t count = 0;  // number of corners, >= 3. In drawing order: with OpenGL's default
                              // provoking-vertex convention the LAST corner is the provoking one.
};

struct Mesh {
    std::vector<glm::vec3> positions;     // object space
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;   // polygon corners, into vertices
    std::vector<Polygon> polygons;

    std::span<const std::uint32_t> corners(const Polygon& p) const { return {indices.data() + p.first, p.count}; }
    glm::vec3 corner_position(const Polygon& p, std::uint32_t k) const {
        return positions[vertices[indices[p.first + k]].position];
    }
    std::size_t triangle_count() const;   // sum over polygons of (count - 2)
};

// How vertex normals are obtained.
enum class NormalOption {
    average,        // the deck's N_V = sum N_k / |sum N_k| over the unit normals of adjacent faces
    area_weighted,  // sum of unnormalized face normals (each weighted by its face's area), normalized
    angle_weighted, // each unit face normal weighted by the polygon's angle at the vertex, normalized
    face,           // one normal per face (every corner of a face gets the face's unit normal)
    deck_face,      // Gaussian only: the deck's first program, glNormal3f(calculateNormal at m[i][j]) per cell
    deck_vertex,    // Gaussian only: the deck's second program, calculateNormal per vertex; vertices
                    // on the last row/column have no normal and inherit GL's current normal
    analytic,       // Gaussian and sphere only: the exact surface normal
    file,           // OBJ only: the normals in the file (every face corner must have one)
};

// Parse/print the names used in scene files ("average", "area", "angle", "face", "deck-face",
// "deck-vertex", "analytic", "file").
bool parse_normal_option(const std::string& name, NormalOption* out);
const char* to_string(NormalOption option);

// Which options each mesh source accepts (scene readers report the others as InputError).
//   gaussian: all but file; sphere: average, area, angle, face, analytic;
//   polygons (explicit list, `file` = use the given normals) and obj: average, area, angle, face, file;
//   deck_triangle: its normals are fixed, every option is accepted and ignored.
enum class MeshSource { gaussian, sphere, polygons, obj, deck_triangle };
bool normal_option_supported(MeshSource source, NormalOption option);

// Unit normal of one polygon by Newell's method (robust for any planar or near-planar polygon),
// oriented by the corners' counter-clockwise order. Zero vector for a degenerate polygon.
glm::vec3 face_normal(const Mesh& mesh, const Polygon& polygon);
// Newell's vector without normalization: its length is twice the polygon's area.
glm::vec3 face_area_vector(const Mesh& mesh, const Polygon& polygon);

// Replace every vertex normal by the chosen average over the faces sharing its POSITION
// (options average, area_weighted, angle_weighted; face splits vertices so each face owns its own).
// A vertex whose face normals cancel (sum of zero length) gets the zero normal: lighting then sees
// N = 0 (ambient and emission only), never a NaN.
// Options deck_face, deck_vertex, analytic and file leave the mesh unchanged (their normals are
// set by the generator or the file).
void compute_vertex_normals(Mesh& mesh, NormalOption option);

// The deck's averaged normal at one position, with its ingredients, for the inspector.
struct VertexNormalExplain {
    std::uint32_t position = 0;
    std::vector<std::uint32_t> faces;     // polygons that share the position
    std::vector<glm::vec3> face_normals;  // their unit normals N_k
    std::vector<float> weights;           // 1 (average), area or angle per face
    glm::vec3 sum{0};                     // sum_k w_k N_k
    glm::vec3 N_V{0};                     // sum / |sum| (zero if |sum| == 0)
};
// Weights: average 1; area_weighted the polygon's area (|Newell vector| / 2); angle_weighted the
// polygon's interior angle at the position in radians (summed if the polygon touches it twice).
// Degenerate polygons are listed with N_k = 0 and so contribute nothing. Options other than
// area_weighted and angle_weighted explain the deck's plain average. compute_vertex_normals uses
// this very computation, so N_V here is bit-identical to the normal it assigns.
VertexNormalExplain explain_vertex_normal(const Mesh& mesh, std::uint32_t position, NormalOption option);

// --- Generators -------------------------------------------------------------------------------

// The deck's Gaussian: createMatrix(size) makes (size+2)^2 points
//   x = 4j/(size+2) - 2, z = 4i/(size+2) - 2, y = exp(-x^2) exp(-z^2)
// and display() draws the size x size cells i, j in 1..size as GL_TRIANGLE_STRIPs of
// m[i+1][j], m[i+1][j+1], m[i][j], m[i][j+1]: two triangles per cell, stored in OpenGL's strip
// order (v0 v1 v2), (v2 v1 v3) so that the last corner is the provoking vertex.
// size is clamped to [kMinGaussianSize, kMaxGaussianSize]; option file is treated as average.
// deck_face / deck_vertex reproduce the two display() programs' glNormal3f state exactly (the
// current normal starts at GL's default (0,0,1), as in the first frame); analytic is the exact
// normal of y = exp(-x^2 - z^2), normalize(2xy, 1, 2zy).
Mesh make_gaussian(int size, NormalOption normals);

// createMatrix's point m[i][j] (float arithmetic as in the Java) and calculateNormal's
// normalize(crossproduct(V2 - V1, V1 - V3)) for V1 = m[i][j], V2 = m[i][j+1], V3 = m[i+1][j]
// (float, as the Java's crossproduct and normalize). Exposed for the inspector and the tests.
glm::vec3 deck_gaussian_point(int size, int i, int j);
glm::vec3 deck_calculate_normal(const glm::vec3& v1, const glm::vec3& v2, const glm::vec3& v3);
// Index into Mesh::positions of m[i][j], i and j in 1..size+1.
inline std::uint32_t gaussian_position(int size, int i, int j) {
    return static_cast<std::uint32_t>((i - 1) * (size + 1) + (j - 1));
}

// The single triangle of the deck's Gouraud figure: vertex 1 at the top, 2 at the bottom, 3 on
// the right, so a scanline below vertex 3 crosses edge 1-2 at point 4 and edge 2-3 at point 5.
// Object coordinates in [0,1]^2 (z = 0), meant for glOrtho(0,1,0,1,-1,1) on a coarse viewport.
Mesh make_deck_triangle();

// A UV sphere of `slices` around the y axis and `stacks` from pole to pole, radius r,
// quads split into triangles; poles are triangle fans.
// Counter-clockwise seen from outside. Positions: north pole (0, r, 0), then stacks-1 rings from
// north to south of `slices` points each at angle phi = 2 pi s / slices, direction
// (sin theta cos phi, cos theta, -sin theta sin phi), then the south pole. slices and stacks are
// clamped to their limits, a non-positive or non-finite radius becomes 1; options deck_face,
// deck_vertex and file are treated as average.
Mesh make_sphere(int slices, int stacks, float radius, NormalOption normals);

// Explicit polygons (scene files): positions, optional per-position normals (empty: computed
// with `normals`), polygons as lists of position indices.
// Errors: InputError{file, place + "/positions/3/1" | "/normals/2/0" | "/normals" | "/polygons" |
// "/polygons/K" | "/polygons/K/J", reason}, `place` being the JSON pointer of the mesh object.
// Given normals are used as they are (the option is then ignored); without them the option must
// be average, area, angle or face (error at `place` otherwise).
Result<Mesh> make_polygons(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                           const std::vector<std::vector<std::uint32_t>>& polygons, NormalOption normals_option,
                           const std::string& file, const std::string& place);

// Wavefront OBJ through tinyobjloader. Faces keep their polygons (no triangulation); errors name
// the file and the line. `normals` = file uses the file's vn; other options compute them.
// tinyobjloader reads bad numbers as 0, so a strict pre-scan runs first: v (3, 4, 6 or 7 finite
// numbers), vn (3), f/l/p indices (non-zero, in range, negative = relative to the lines so far),
// faces of 3..kMaxPolygonCorners corners, with `file` a vn at every face corner. Errors are
// InputError{display_name, "line N", reason}, or place "" for file-level problems (missing,
// too big, no faces, unsupported option). Files above limits.max_obj_file_bytes (default
// kMaxObjFileBytes) are refused.
// `limits`: files above limits.max_obj_file_bytes are refused before reading, files with more
// than limits.max_polygons faces or limits.max_positions vertices (v lines) before anything is
// allocated for them.
Result<Mesh> load_obj(const std::filesystem::path& path, NormalOption normals, const std::string& display_name,
                      const Limits& limits = {});
// The same on OBJ text already in memory (a UTF-8 BOM is skipped); the fuzzer's entry point.
Result<Mesh> parse_obj(std::string_view text, NormalOption normals, const std::string& display_name,
                       const Limits& limits = {});

// Split every polygon with more than 3 corners into the fan (c0, c_k, c_k+1), as Mesa does
// for GL_POLYGON; triangle order and corner order kept.
Mesh triangulate_fan(const Mesh& mesh);
// The same, also giving for every output triangle the index of the polygon it came from.
Mesh triangulate_fan(const Mesh& mesh, std::vector<std::uint32_t>* source_polygon);

}  // namespace shadestep
