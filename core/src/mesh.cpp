// Meshes: face normals (Newell), the deck's vertex-normal average and its weighted variants,
// and the generators (the deck's Gaussian, the Gouraud-figure triangle, a UV sphere).
#include "shadestep/mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

namespace shadestep {

namespace {

// Unit vector in double precision, rounded once to float; zero for a zero, tiny or non-finite input.
glm::vec3 safe_normalize(const glm::vec3& v) {
    const double x = v.x, y = v.y, z = v.z;
    const double len = std::sqrt(x * x + y * y + z * z);
    if (!(len > 0.0) || !std::isfinite(len)) return glm::vec3(0.0f);
    return {static_cast<float>(x / len), static_cast<float>(y / len), static_cast<float>(z / len)};
}

// One corner of one polygon that sits on a given position.
struct CornerRef {
    std::uint32_t polygon = 0;
    std::uint32_t corner = 0;  // k in 0..count-1
};

// Interior angle (radians) of the polygon at corner k, between the edges to its neighbours.
float corner_angle(const Mesh& mesh, const Polygon& polygon, std::uint32_t k) {
    const std::uint32_t n = polygon.count;
    const glm::dvec3 p(mesh.corner_position(polygon, k));
    const glm::dvec3 prev = glm::dvec3(mesh.corner_position(polygon, (k + n - 1) % n)) - p;
    const glm::dvec3 next = glm::dvec3(mesh.corner_position(polygon, (k + 1) % n)) - p;
    const double lp = glm::length(prev), ln = glm::length(next);
    if (!(lp > 0.0) || !(ln > 0.0)) return 0.0f;
    const double c = std::clamp(glm::dot(prev, next) / (lp * ln), -1.0, 1.0);
    return static_cast<float>(std::acos(c));
}

// THE vertex-normal computation (the deck's N_V = sum N_k / |sum N_k| and its weighted forms).
// `refs` lists the corners sitting on `position`, grouped by polygon in polygon order;
// `unit_normal(p)` gives polygon p's unit normal and `area_vector(p)` its Newell vector.
// explain_vertex_normal and compute_vertex_normals both call this, so they cannot disagree.
template <class UnitNormalFn, class AreaVectorFn>
void accumulate_vertex_normal(const Mesh& mesh, std::uint32_t position, std::span<const CornerRef> refs,
                              NormalOption option, UnitNormalFn&& unit_normal, AreaVectorFn&& area_vector,
                              VertexNormalExplain* out) {
    out->position = position;
    out->faces.clear();
    out->face_normals.clear();
    out->weights.clear();

    // List the faces around the position with their unit normals N_k and weights w_k.
    for (const CornerRef& ref : refs) {
        const Polygon& polygon = mesh.polygons[ref.polygon];
        const bool same_face = !out->faces.empty() && out->faces.back() == ref.polygon;
        if (same_face) {
            // A polygon touching the position twice: only the angle weight grows.
            if (option == NormalOption::angle_weighted) out->weights.back() += corner_angle(mesh, polygon, ref.corner);
            continue;
        }
        float weight = 1.0f;
        if (option == NormalOption::area_weighted) weight = 0.5f * glm::length(area_vector(ref.polygon));
        if (option == NormalOption::angle_weighted) weight = corner_angle(mesh, polygon, ref.corner);
        out->faces.push_back(ref.polygon);
        out->face_normals.push_back(unit_normal(ref.polygon));
        out->weights.push_back(weight);
    }

    // Sum the weighted unit normals, sum_k w_k N_k (degenerate faces have N_k = 0).
    // (Average: w_k = 1 and 1 * N_k == N_k exactly, so this is the deck's plain sum.)
    glm::vec3 sum(0.0f);
    for (std::size_t k = 0; k < out->faces.size(); ++k) sum += out->weights[k] * out->face_normals[k];
    out->sum = sum;

    // N_V = sum / |sum|, or zero when the normals cancel.
    out->N_V = safe_normalize(sum);
}

bool is_averaging(NormalOption option) {
    return option == NormalOption::average || option == NormalOption::area_weighted ||
           option == NormalOption::angle_weighted;
}

// Every corner gets its own vertex carrying its polygon's unit normal.
void split_face_normals(Mesh& mesh) {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    vertices.reserve(mesh.indices.size());
    indices.reserve(mesh.indices.size());
    for (Polygon& polygon : mesh.polygons) {
        const glm::vec3 n = face_normal(mesh, polygon);
        const auto first = static_cast<std::uint32_t>(indices.size());
        for (std::uint32_t k = 0; k < polygon.count; ++k) {
            const std::uint32_t position = mesh.vertices[mesh.indices[polygon.first + k]].position;
            indices.push_back(static_cast<std::uint32_t>(vertices.size()));
            vertices.push_back(Vertex{position, n});
        }
        polygon.first = first;
    }
    mesh.vertices = std::move(vertices);
    mesh.indices = std::move(indices);
}

// One vertex per position (vertices[k].position == k) with a placeholder normal.
void add_shared_vertices(Mesh& mesh) {
    mesh.vertices.resize(mesh.positions.size());
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
        mesh.vertices[k] = Vertex{static_cast<std::uint32_t>(k), glm::vec3(0, 0, 1)};
    }
}

void add_polygon(Mesh& mesh, std::initializer_list<std::uint32_t> corners) {
    mesh.polygons.push_back(Polygon{static_cast<std::uint32_t>(mesh.indices.size()),
                                    static_cast<std::uint32_t>(corners.size())});
    mesh.indices.insert(mesh.indices.end(), corners);
}

}  // namespace

// --- Mesh basics ----------------------------------------------------------------------------

std::size_t Mesh::triangle_count() const {
    std::size_t n = 0;
    for (const Polygon& p : polygons) n += p.count >= 2 ? p.count - 2 : 0;
    return n;
}

bool parse_normal_option(const std::string& name, NormalOption* out) {
    static constexpr std::pair<const char*, NormalOption> kNames[] = {
        {"average", NormalOption::average},     {"area", NormalOption::area_weighted},
        {"angle", NormalOption::angle_weighted}, {"face", NormalOption::face},
        {"deck-face", NormalOption::deck_face}, {"deck-vertex", NormalOption::deck_vertex},
        {"analytic", NormalOption::analytic},   {"file", NormalOption::file},
    };
    for (const auto& [text, option] : kNames) {
        if (name == text) {
            if (out) *out = option;
            return true;
        }
    }
    return false;
}

const char* to_string(NormalOption option) {
    switch (option) {
        case NormalOption::average: return "average";
        case NormalOption::area_weighted: return "area";
        case NormalOption::angle_weighted: return "angle";
        case NormalOption::face: return "face";
        case NormalOption::deck_face: return "deck-face";
        case NormalOption::deck_vertex: return "deck-vertex";
        case NormalOption::analytic: return "analytic";
        case NormalOption::file: return "file";
    }
    return "?";
}

bool normal_option_supported(MeshSource source, NormalOption option) {
    switch (source) {
        case MeshSource::gaussian: return option != NormalOption::file;
        case MeshSource::sphere: return is_averaging(option) || option == NormalOption::face || option == NormalOption::analytic;
        case MeshSource::polygons:
        case MeshSource::obj: return is_averaging(option) || option == NormalOption::face || option == NormalOption::file;
        case MeshSource::deck_triangle: return true;
    }
    return false;
}

// --- Face normals (Newell) --------------------------------------------------------------------

glm::vec3 face_area_vector(const Mesh& mesh, const Polygon& polygon) {
    // Newell's method, relative to corner 0 (same vector, less cancellation), summed in double:
    //   N += ((y_a - y_b)(z_a + z_b), (z_a - z_b)(x_a + x_b), (x_a - x_b)(y_a + y_b)) over edges a->b.
    if (polygon.count < 3) return glm::vec3(0.0f);
    const glm::dvec3 origin(mesh.corner_position(polygon, 0));
    glm::dvec3 n(0.0);
    for (std::uint32_t k = 0; k < polygon.count; ++k) {
        const glm::dvec3 a = glm::dvec3(mesh.corner_position(polygon, k)) - origin;
        const glm::dvec3 b = glm::dvec3(mesh.corner_position(polygon, (k + 1) % polygon.count)) - origin;
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return glm::vec3(n);
}

glm::vec3 face_normal(const Mesh& mesh, const Polygon& polygon) {
    return safe_normalize(face_area_vector(mesh, polygon));
}

// --- Vertex normals -------------------------------------------------------------------------

VertexNormalExplain explain_vertex_normal(const Mesh& mesh, std::uint32_t position, NormalOption option) {
    // Gather the corners on this position, in polygon order.
    std::vector<CornerRef> refs;
    for (std::uint32_t p = 0; p < mesh.polygons.size(); ++p) {
        const Polygon& polygon = mesh.polygons[p];
        for (std::uint32_t k = 0; k < polygon.count; ++k) {
            if (mesh.vertices[mesh.indices[polygon.first + k]].position == position) refs.push_back({p, k});
        }
    }
    VertexNormalExplain out;
    accumulate_vertex_normal(
        mesh, position, refs, option, [&](std::uint32_t p) { return face_normal(mesh, mesh.polygons[p]); },
        [&](std::uint32_t p) { return face_area_vector(mesh, mesh.polygons[p]); }, &out);
    return out;
}

void compute_vertex_normals(Mesh& mesh, NormalOption option) {
    if (option == NormalOption::face) {
        split_face_normals(mesh);
        return;
    }
    if (!is_averaging(option)) return;  // deck_face, deck_vertex, analytic, file: already set

    // Face data once per polygon.
    std::vector<glm::vec3> area_vectors(mesh.polygons.size()), unit_normals(mesh.polygons.size());
    for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
        area_vectors[p] = face_area_vector(mesh, mesh.polygons[p]);
        unit_normals[p] = safe_normalize(area_vectors[p]);
    }

    // Corners per position (compressed rows: refs[offsets[v] .. offsets[v+1]) sit on position v).
    const std::size_t n_positions = mesh.positions.size();
    std::vector<std::uint32_t> offsets(n_positions + 1, 0);
    for (const Polygon& polygon : mesh.polygons) {
        for (std::uint32_t k = 0; k < polygon.count; ++k) ++offsets[mesh.vertices[mesh.indices[polygon.first + k]].position + 1];
    }
    for (std::size_t v = 0; v < n_positions; ++v) offsets[v + 1] += offsets[v];
    std::vector<CornerRef> refs(offsets.back());
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t p = 0; p < mesh.polygons.size(); ++p) {
        const Polygon& polygon = mesh.polygons[p];
        for (std::uint32_t k = 0; k < polygon.count; ++k) {
            const std::uint32_t position = mesh.vertices[mesh.indices[polygon.first + k]].position;
            refs[fill[position]++] = CornerRef{p, k};
        }
    }

    // N_V per position, then every vertex takes its position's N_V.
    std::vector<glm::vec3> position_normals(n_positions, glm::vec3(0.0f));
    VertexNormalExplain scratch;
    for (std::size_t v = 0; v < n_positions; ++v) {
        const std::span<const CornerRef> around(refs.data() + offsets[v], offsets[v + 1] - offsets[v]);
        if (around.empty()) continue;
        accumulate_vertex_normal(
            mesh, static_cast<std::uint32_t>(v), around, option, [&](std::uint32_t p) { return unit_normals[p]; },
            [&](std::uint32_t p) { return area_vectors[p]; }, &scratch);
        position_normals[v] = scratch.N_V;
    }
    for (Vertex& vertex : mesh.vertices) vertex.normal = position_normals[vertex.position];
}

// --- The deck's Gaussian ----------------------------------------------------------------------

glm::vec3 deck_gaussian_point(int size, int i, int j) {
    // createMatrix, in the Java's float arithmetic (Math.exp takes and returns double).
    const float x = (4.0f * static_cast<float>(j)) / (static_cast<float>(size) + 2) - 2.0f;
    const float z = (4.0f * static_cast<float>(i)) / (static_cast<float>(size) + 2) - 2.0f;
    const float y = static_cast<float>(std::exp(static_cast<double>(-x * x)) * std::exp(static_cast<double>(-z * z)));
    return {x, y, z};
}

glm::vec3 deck_calculate_normal(const glm::vec3& v1, const glm::vec3& v2, const glm::vec3& v3) {
    // vec1 = V2 - V1, vec2 = V1 - V3 (float, component by component as the Java).
    const glm::vec3 a(v2.x - v1.x, v2.y - v1.y, v2.z - v1.z);
    const glm::vec3 b(v1.x - v3.x, v1.y - v3.y, v1.z - v3.z);
    // crossproduct(a, b): (a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - b.x*a.y).
    const glm::vec3 c(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - b.x * a.y);
    // normalize(p): norm = (float) Math.sqrt(p.x*p.x + p.y*p.y + p.z*p.z), then p / norm in float.
    const float squared = c.x * c.x + c.y * c.y + c.z * c.z;
    const auto norm = static_cast<float>(std::sqrt(static_cast<double>(squared)));
    return {c.x / norm, c.y / norm, c.z / norm};
}

Mesh make_gaussian(int size, NormalOption normals) {
    size = std::clamp(size, kMinGaussianSize, kMaxGaussianSize);
    if (normals == NormalOption::file) normals = NormalOption::average;
    const int n = size + 1;  // drawn points per row: m[.][1..size+1]

    // createMatrix: the drawn points m[i][j], i, j in 1..size+1.
    Mesh mesh;
    mesh.positions.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    for (int i = 1; i <= n; ++i) {
        for (int j = 1; j <= n; ++j) mesh.positions[gaussian_position(size, i, j)] = deck_gaussian_point(size, i, j);
    }
    const auto m = [&](int i, int j) { return gaussian_position(size, i, j); };

    // calculateNormal: m[i][j].normal for i, j in 1..size (row and column size+1 get none).
    std::vector<glm::vec3> deck_normals;
    if (normals == NormalOption::deck_face || normals == NormalOption::deck_vertex) {
        deck_normals.resize(mesh.positions.size(), glm::vec3(0.0f));
        for (int i = 1; i <= size; ++i) {
            for (int j = 1; j <= size; ++j) {
                deck_normals[m(i, j)] = deck_calculate_normal(mesh.positions[m(i, j)], mesh.positions[m(i, j + 1)],
                                                              mesh.positions[m(i + 1, j)]);
            }
        }
    }
    const auto has_normal = [&](int i, int j) { return i >= 1 && i <= size && j >= 1 && j <= size; };

    const auto cells = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
    mesh.indices.reserve(cells * 6);
    mesh.polygons.reserve(cells * 2);

    if (normals == NormalOption::deck_face || normals == NormalOption::deck_vertex) {
        // display(): one GL_TRIANGLE_STRIP per cell, four glVertex3f calls, GL's current normal
        // carried from call to call (initially (0,0,1)).
        mesh.vertices.reserve(cells * 4);
        glm::vec3 current_normal(0, 0, 1);
        for (int i = 1; i <= size; ++i) {
            for (int j = 1; j <= size; ++j) {
                // First program: glNormal3f(m[i][j].n) once before the strip.
                if (normals == NormalOption::deck_face) current_normal = deck_normals[m(i, j)];
                const int strip[4][2] = {{i + 1, j}, {i + 1, j + 1}, {i, j}, {i, j + 1}};
                const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
                for (const auto& [si, sj] : strip) {
                    // Second program: glNormal3f(m[.][.].n) only if that cell has a normal.
                    if (normals == NormalOption::deck_vertex && has_normal(si, sj)) current_normal = deck_normals[m(si, sj)];
                    mesh.vertices.push_back(Vertex{m(si, sj), current_normal});
                }
                // Strip triangles in GL order (v0 v1 v2), (v2 v1 v3): last corner = provoking vertex.
                add_polygon(mesh, {base + 0, base + 1, base + 2});
                add_polygon(mesh, {base + 2, base + 1, base + 3});
            }
        }
        return mesh;
    }

    // Shared vertices: one per position, the strip's triangles over position indices.
    add_shared_vertices(mesh);
    for (int i = 1; i <= size; ++i) {
        for (int j = 1; j <= size; ++j) {
            const std::uint32_t v0 = m(i + 1, j), v1 = m(i + 1, j + 1), v2 = m(i, j), v3 = m(i, j + 1);
            add_polygon(mesh, {v0, v1, v2});
            add_polygon(mesh, {v2, v1, v3});
        }
    }
    if (normals == NormalOption::analytic) {
        // y = exp(-x^2 - z^2): gradient of y - f(x, z) is (2x f, 1, 2z f).
        for (Vertex& vertex : mesh.vertices) {
            const glm::vec3 p = mesh.positions[vertex.position];
            vertex.normal = safe_normalize(glm::vec3(2.0f * p.x * p.y, 1.0f, 2.0f * p.z * p.y));
        }
        return mesh;
    }
    compute_vertex_normals(mesh, normals);
    return mesh;
}

// --- The deck's Gouraud-figure triangle ---------------------------------------------------------

Mesh make_deck_triangle() {
    Mesh mesh;
    mesh.positions = {{0.2f, 0.95f, 0.0f}, {0.4f, 0.06f, 0.0f}, {0.92f, 0.65f, 0.0f}};
    mesh.vertices = {
        Vertex{0, safe_normalize({-0.35f, 0.3f, 1.0f})},  // N1, vertex 1 (top)
        Vertex{1, safe_normalize({0.05f, -0.45f, 1.0f})}, // N2, vertex 2 (bottom)
        Vertex{2, safe_normalize({0.5f, 0.25f, 1.0f})},   // N3, vertex 3 (right)
    };
    add_polygon(mesh, {0, 1, 2});
    return mesh;
}

// --- UV sphere --------------------------------------------------------------------------------

Mesh make_sphere(int slices, int stacks, float radius, NormalOption normals) {
    slices = std::clamp(slices, kMinSphereSlices, kMaxSphereSlices);
    stacks = std::clamp(stacks, kMinSphereStacks, kMaxSphereStacks);
    if (!(radius > 0.0f) || !std::isfinite(radius)) radius = 1.0f;
    if (normals == NormalOption::deck_face || normals == NormalOption::deck_vertex || normals == NormalOption::file) {
        normals = NormalOption::average;
    }
    const auto n_slices = static_cast<std::uint32_t>(slices);
    const auto rings = static_cast<std::uint32_t>(stacks - 1);

    // Unit directions: north pole, rings north to south, south pole.
    std::vector<glm::vec3> directions;
    directions.reserve(2 + static_cast<std::size_t>(rings) * n_slices);
    directions.emplace_back(0.0f, 1.0f, 0.0f);
    for (std::uint32_t r = 1; r <= rings; ++r) {
        const double theta = std::numbers::pi * r / stacks;
        for (std::uint32_t s = 0; s < n_slices; ++s) {
            const double phi = 2.0 * std::numbers::pi * s / slices;
            directions.emplace_back(static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::cos(theta)),
                                    static_cast<float>(-std::sin(theta) * std::sin(phi)));
        }
    }
    directions.emplace_back(0.0f, -1.0f, 0.0f);

    Mesh mesh;
    mesh.positions.reserve(directions.size());
    for (const glm::vec3& d : directions) mesh.positions.push_back(radius * d);
    add_shared_vertices(mesh);

    const std::uint32_t north = 0, south = static_cast<std::uint32_t>(directions.size() - 1);
    const auto ring = [&](std::uint32_t r, std::uint32_t s) { return 1 + (r - 1) * n_slices + s % n_slices; };
    // North cap: (pole, ring 1 [s], ring 1 [s+1]) - phi grows counter-clockwise seen from above.
    for (std::uint32_t s = 0; s < n_slices; ++s) add_polygon(mesh, {north, ring(1, s), ring(1, s + 1)});
    // Bands: quad a b (upper ring) over c d (lower ring) as (a, c, d) and (a, d, b).
    for (std::uint32_t r = 1; r < rings; ++r) {
        for (std::uint32_t s = 0; s < n_slices; ++s) {
            const std::uint32_t a = ring(r, s), b = ring(r, s + 1), c = ring(r + 1, s), d = ring(r + 1, s + 1);
            add_polygon(mesh, {a, c, d});
            add_polygon(mesh, {a, d, b});
        }
    }
    // South cap: (ring last [s], pole, ring last [s+1]).
    for (std::uint32_t s = 0; s < n_slices; ++s) add_polygon(mesh, {ring(rings, s), south, ring(rings, s + 1)});

    if (normals == NormalOption::analytic) {
        for (Vertex& vertex : mesh.vertices) vertex.normal = directions[vertex.position];  // = position / radius
        return mesh;
    }
    compute_vertex_normals(mesh, normals);
    return mesh;
}

// --- Explicit polygons ------------------------------------------------------------------------

Result<Mesh> make_polygons(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                           const std::vector<std::vector<std::uint32_t>>& polygons, NormalOption normals_option,
                           const std::string& file, const std::string& place) {
    const auto error = [&](const std::string& suffix, const std::string& reason) {
        return InputError{file, place + suffix, reason};
    };

    // Validate positions and normals.
    if (positions.size() >= std::numeric_limits<std::uint32_t>::max()) return error("/positions", "too many positions");
    for (std::size_t k = 0; k < positions.size(); ++k) {
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(positions[k][c])) {
                return error("/positions/" + std::to_string(k) + "/" + std::to_string(c), "a coordinate must be a finite number");
            }
        }
    }
    if (!normals.empty() && normals.size() != positions.size()) {
        return error("/normals", "expected one normal per position (" + std::to_string(positions.size()) + " positions, " +
                                     std::to_string(normals.size()) + " normals)");
    }
    for (std::size_t k = 0; k < normals.size(); ++k) {
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(normals[k][c])) {
                return error("/normals/" + std::to_string(k) + "/" + std::to_string(c), "a normal component must be a finite number");
            }
        }
    }

    // Validate polygons.
    if (polygons.empty()) return error("/polygons", "expected at least one polygon");
    std::size_t corners = 0;
    for (std::size_t p = 0; p < polygons.size(); ++p) {
        const auto& polygon = polygons[p];
        const std::string at = "/polygons/" + std::to_string(p);
        if (polygon.size() < 3) {
            return error(at, "a polygon needs at least 3 corners (this one has " + std::to_string(polygon.size()) + ")");
        }
        if (polygon.size() > kMaxPolygonCorners) {
            return error(at, "a polygon may have at most " + std::to_string(kMaxPolygonCorners) + " corners (this one has " +
                                 std::to_string(polygon.size()) + ")");
        }
        for (std::size_t k = 0; k < polygon.size(); ++k) {
            if (polygon[k] >= positions.size()) {
                return error(at + "/" + std::to_string(k), "position index " + std::to_string(polygon[k]) +
                                                               " is out of range (there are " +
                                                               std::to_string(positions.size()) + " positions, indexed from 0)");
            }
        }
        corners += polygon.size();
    }
    if (corners >= std::numeric_limits<std::uint32_t>::max()) return error("/polygons", "too many polygon corners");
    if (normals.empty() && normals_option == NormalOption::file) {
        return error("", "normals option \"file\" needs a \"normals\" array (one normal per position)");
    }
    if (normals.empty() && !(is_averaging(normals_option) || normals_option == NormalOption::face)) {
        return error("", std::string("normals option \"") + to_string(normals_option) +
                             "\" does not apply to explicit polygons; use average, area, angle or face, or give normals");
    }

    // Build: one vertex per position, polygons in the given order.
    Mesh mesh;
    mesh.positions = positions;
    add_shared_vertices(mesh);
    mesh.indices.reserve(corners);
    mesh.polygons.reserve(polygons.size());
    for (const auto& polygon : polygons) {
        mesh.polygons.push_back(Polygon{static_cast<std::uint32_t>(mesh.indices.size()), static_cast<std::uint32_t>(polygon.size())});
        mesh.indices.insert(mesh.indices.end(), polygon.begin(), polygon.end());
    }
    if (!normals.empty()) {
        for (std::size_t k = 0; k < normals.size(); ++k) mesh.vertices[k].normal = normals[k];
        return mesh;
    }
    compute_vertex_normals(mesh, normals_option);
    return mesh;
}

// --- Fan triangulation ------------------------------------------------------------------------

Mesh triangulate_fan(const Mesh& mesh, std::vector<std::uint32_t>* source_polygon) {
    Mesh out;
    out.positions = mesh.positions;
    out.vertices = mesh.vertices;
    out.indices.reserve(mesh.triangle_count() * 3);
    out.polygons.reserve(mesh.triangle_count());
    if (source_polygon) {
        source_polygon->clear();
        source_polygon->reserve(mesh.triangle_count());
    }
    for (std::uint32_t p = 0; p < mesh.polygons.size(); ++p) {
        const auto corners = mesh.corners(mesh.polygons[p]);
        // Fan (c0, c_k, c_k+1), k = 1 .. count-2.
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
            add_polygon(out, {corners[0], corners[k], corners[k + 1]});
            if (source_polygon) source_polygon->push_back(p);
        }
    }
    return out;
}

Mesh triangulate_fan(const Mesh& mesh) { return triangulate_fan(mesh, nullptr); }

}  // namespace shadestep
