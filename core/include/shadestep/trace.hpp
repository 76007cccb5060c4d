// The trace as data: what the scanline rasterizer computed, with the deck's names.
//
//   polygon   its vertices 1, 2, 3 ... in window space with I and N at each
//   scanline  row y, the points 4 and 5 where it crosses the two active edges, the weights,
//             I4, I5 (Gouraud) and N4, N5 (Phong)
//   pixel     x, the weights of points 4 and 5, Ip or Np (raw and renormalized), the lighting
//             terms, the unclamped and the 8-bit colour, depth, whether the depth test passed
//
// The rasterizer's own working values ARE these structs: a sink receives them as computed, so
// the recording cannot disagree with the image. Coordinates are OpenGL window coordinates:
// origin at the bottom-left of the viewport's window, pixel (x, y) centred at (x+0.5, y+0.5).
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/lighting.hpp"
#include "shadestep/scene.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace shadestep {

inline constexpr int kSubpixelBits = 8;                   // llvmpipe snaps to 1/256 pixel
inline constexpr int kSubpixelOne = 1 << kSubpixelBits;

// A polygon corner after transform, clipping, perspective division and viewport mapping.
struct WindowVertex {
    int label = 0;                    // the deck's vertex number 1, 2, 3...; 0 for a vertex made by clipping
    std::uint32_t mesh_vertex = 0;    // index into Mesh::vertices (meaningless when label == 0)
    double x = 0, y = 0;              // window coordinates as OpenGL computes them (float precision)
    double z = 0;                     // window depth z_w
    double q = 1;                     // 1/w_clip, for perspective-correct interpolation (1 under glOrtho)
    std::int64_t x_fixed = 0;         // x snapped to 1/256 pixel (round to nearest), for coverage
    std::int64_t y_fixed = 0;
    glm::vec4 I{0};                   // the colour at the vertex: lit (Gouraud), object position (color)
    glm::vec3 N{0};                   // eye-space normal, the normal matrix applied (renormalized only with GL_NORMALIZE)
    glm::vec3 P{0};                   // eye-space position
};

// Where the scanline meets one active edge: the deck's point 4 (left) or point 5 (right).
struct EdgePoint {
    std::uint16_t top = 0, bottom = 0;  // the edge's end points, as indices into the polygon's vertices
                                        // (top = larger y: the deck's 1 and 2 in I4 = w1 I1 + w2 I2)
    double x = 0;                       // x4 or x5
    double s_top = 0, s_bottom = 0;     // screen weights (y4 - y2)/(y1 - y2) and (y1 - y4)/(y1 - y2)
    double w_top = 0, w_bottom = 0;     // weights applied to the attributes: equal to s_* for
                                        // screen-linear interpolation, perspective-corrected otherwise
    double q = 1;                       // 1/w at the point (screen-linear along the edge)
    double z = 0;                       // depth at the point (screen-linear)
    glm::vec4 I{0};                     // I4 / I5
    glm::vec3 N{0};                     // N4 / N5 (not renormalized)
    glm::vec3 P{0};                     // eye-space position at the point
};

struct ScanlineTrace {
    std::uint32_t polygon = 0;  // index of its PolygonTrace in the recording (or the polygon counter)
    int y = 0;                  // the row; the scanline is at y + 0.5
    EdgePoint p4, p5;           // left and right crossings
    int x_begin = 0, x_end = 0; // covered columns [x_begin, x_end): fill rule applied, cut to the viewport
    // Filled in by a recording (zero while rasterizing):
    std::uint32_t step = 0;         // this scanline's step
    std::uint32_t first_pixel = 0;  // its pixels in Recording::pixels (they follow it in the steps)
    std::uint32_t pixel_count = 0;
};

// One fragment as the rasterizer produced it.
struct PixelSample {
    int x = 0, y = 0;
    double t = 0;                  // screen weight of point 5: (xp - x4)/(x5 - x4)
    double w4 = 1, w5 = 0;         // weights applied: Ip = w4 I4 + w5 I5 (perspective-corrected if so)
    glm::vec4 I{0};                // Ip (Gouraud, color) or the polygon's flat colour
    glm::vec3 N{0};                // Np before renormalization (Phong)
    glm::vec3 P{0};                // eye-space position at p (Phong)
    double z = 0;                  // window depth
    std::uint32_t depth = 0;       // 24-bit depth value compared with GL_LESS
    bool depth_passed = true;      // false: computed but not written
    glm::vec4 color{0};            // the final float colour before 8-bit conversion (may hold NaN)
    Rgba8 rgba;                    // what is written
};

enum class FlatSource : std::uint8_t { vertex, centroid };

struct PolygonTrace {
    std::uint32_t polygon = 0;         // index into the mesh's polygons (the rendered, possibly fan-split, mesh)
    std::uint32_t source_polygon = 0;  // index into the scene's mesh before fan splitting
    std::uint32_t vertex_count = 0;    // its window vertices (Recording::polygon_vertices)
    bool zero_area = false;            // nothing drawn (OpenGL draws nothing either)
    bool clipped = false;              // clipping changed the polygon
    bool culled = false;               // entirely outside the view volume
    bool nonconvex = false;            // scanline fill only: not convex on screen, drawn as a fan instead
    // Flat shading: where the single evaluation happened.
    FlatSource flat_source = FlatSource::vertex;
    std::uint32_t flat_corner = 0;     // corner of the polygon (before clipping) when flat_source == vertex
    glm::vec3 flat_P{0}, flat_N{0};    // eye-space point and normal of the evaluation
    glm::vec4 flat_I{0};               // its colour
    std::uint32_t first_scanline = 0;  // into the recording's scanlines (filled in by a recording)
    std::uint32_t scanline_count = 0;
    std::uint32_t step = 0;            // this polygon's step (filled in by a recording)
};

// What a sink sees of a polygon: its record, its window-space vertices, and the mesh vertices of
// its corners in drawing order (for a fan triangle (0, c, c+1) of a bigger polygon: those three).
struct PolygonView {
    const PolygonTrace& info;
    std::span<const WindowVertex> vertices;
    std::span<const std::uint32_t> corners;
    std::uint32_t fan = 0;  // 0: the mesh polygon drawn whole; c >= 1: its fan triangle (0, c, c+1)
};

// ---- The recording's stored form --------------------------------------------------------------
// A recording stores what cannot be recomputed cheaply and re-derives the rest on demand by the
// very functions the rasterizer ran (the vertex stage, edge_point, shade_pixel), so every value
// it returns is the one the rasterizer computed, bit for bit (tests/test_recording.cpp compares
// them field by field with what a sink received). The types below are its storage; read a
// recording through Recording's accessors.

// A drawn polygon: which one, its corners, its scanlines.
struct PolygonRecord {
    std::uint32_t source_polygon = 0;  // (PolygonTrace::polygon: the record's index in a full
                                       // recording, which records every polygon; kept apart otherwise)
    std::uint32_t first_corner = 0;    // into Recording's corner list (vertex records, drawing order)
    std::uint32_t first_scanline = 0;  // its scanlines follow, up to the next polygon's first
    std::uint8_t corner_count = 0;     // <= kMaxPolygonCorners
    std::uint8_t fan = 0;              // PolygonView::fan
    std::uint8_t vertex_count = 0;     // window vertices after clipping (<= corners + 6 planes)
    std::uint8_t flags = 0;            // kZeroArea | kClipped | kCulled | kNonconvex
    static constexpr std::uint8_t kZeroArea = 1, kClipped = 2, kCulled = 4, kNonconvex = 8;
};
static_assert(sizeof(PolygonRecord) == 16);

// A mesh vertex some recorded polygon uses: the inputs of its vertex stage (shared by every
// polygon of a full recording that uses it).
struct VertexRecord {
    std::uint32_t mesh_vertex = 0;  // into Mesh::vertices
    std::uint32_t position = 0;     // into the recording's object-space positions
    glm::vec3 normal{0};            // object-space normal (Vertex::normal)
};
static_assert(sizeof(VertexRecord) == 20);

// A scanline: its row, the two active edges (ends as indices into the polygon's window
// vertices: fewer than kMaxPolygonCorners + 6), its covered columns, its first pixel (its pixels
// run up to the next one's first). Rows and columns lie in the window, at most 32768 pixels
// across (a viewport of up to 16384 at an offset of up to 16384), as PixelRecord::x does.
struct ScanlineRecord {
    std::uint8_t top4 = 0, bottom4 = 0, top5 = 0, bottom5 = 0;
    std::uint16_t y = 0;
    std::uint16_t x_begin = 0, x_end = 0;
    std::uint32_t first_pixel = 0;
};
static_assert(sizeof(ScanlineRecord) == 16);
static_assert(kMaxPolygonCorners + 6 <= 256);

// Pixels are stored compactly; the full per-pixel explanation is re-derived on demand from its
// scanline by the same functions the rasterizer ran (explain_pixel), so it is exact.
struct PixelRecord {
    std::uint32_t scanline = 0;  // index of its scanline in the recording (gives y, points 4 and 5, polygon)
    std::uint16_t x = 0;
    bool depth_passed = true;
    Rgba8 rgba;
};
static_assert(sizeof(PixelRecord) <= 12);

enum class StepKind : std::uint8_t { polygon, scanline, pixel };
struct Step {
    StepKind kind = StepKind::polygon;
    std::uint32_t index = 0;  // into polygons, scanlines or pixels
};

// The cheap part of a scanline (no re-derivation): where it is and which steps are its pixels.
struct ScanlineSpan {
    std::uint32_t polygon = 0;  // index of its polygon in the recording
    int y = 0;
    int x_begin = 0, x_end = 0;
    std::uint32_t step = 0, first_pixel = 0, pixel_count = 0;
};

// A recording: ordered steps with random access. The steps are implicit: each polygon, then
// each of its scanlines followed by that scanline's pixels; a step index is mapped to its
// polygon, scanline or pixel by binary search (O(log n)).
class Recording {
public:
    // Context needed to re-derive explanations.
    Method method = Method::gouraud;
    ShadingOptions shading;
    Viewport viewport;
    std::vector<Light> lights;         // eye space
    LightModel light_model;
    Material material;
    // The vertex stage's transforms (Camera::modelview, projection * modelview, normal_matrix)
    // and GL_NORMALIZE: with a vertex record they give its window vertex again.
    glm::mat4 modelview{1}, modelview_projection{1};
    glm::mat3 normal_matrix{1};
    bool normalize = false;
    // Moved vertices (Scene::window_overrides) by mesh vertex, sorted: their window points.
    std::vector<std::pair<std::uint32_t, glm::vec2>> moved_vertices;

    std::vector<PixelRecord> pixels;

    LightingSetup lighting() const { return {lights, light_model, material, shading.lighting}; }

    std::size_t polygon_count() const { return polygons_.size(); }
    std::size_t scanline_count() const { return scanlines_.size(); }
    std::size_t pixel_count() const { return pixels.size(); }
    std::size_t step_count() const { return polygons_.size() + scanlines_.size() + pixels.size(); }
    bool empty() const { return step_count() == 0; }

    // The explained values, re-derived (by value). polygon() runs the vertex stage only for
    // flat shading (its flat_P, flat_N, flat_I); polygon_vertices() and scanline() run it for
    // the scanline's polygon (pass the polygon's vertices to scanline() to skip that).
    PolygonTrace polygon(std::uint32_t i) const;
    std::vector<WindowVertex> polygon_vertices(std::uint32_t polygon) const;
    ScanlineTrace scanline(std::uint32_t i) const;
    ScanlineTrace scanline(std::uint32_t i, std::span<const WindowVertex> polygon_vertices) const;
    ScanlineSpan scanline_span(std::uint32_t i) const;   // cheap
    std::uint32_t scanline_polygon(std::uint32_t i) const;  // O(log n)
    int scanline_row(std::uint32_t i) const { return scanlines_[i].y; }
    std::uint32_t source_polygon(std::uint32_t polygon) const { return polygons_[polygon].source_polygon; }
    std::uint32_t polygon_number(std::uint32_t polygon) const {  // PolygonTrace::polygon
        return polygon_numbers_.empty() ? polygon : polygon_numbers_[polygon];
    }
    Step step(std::size_t i) const;  // O(log n)

    std::size_t bytes() const;  // memory held by the recording's arrays
    // Steps whose pixel is (x, y), in drawing order (several polygons may cover one pixel).
    std::vector<std::size_t> steps_at_pixel(int x, int y) const;
    // The step that records a given polygon / scanline / pixel.
    std::size_t step_of(StepKind kind, std::uint32_t index) const;

    // Storage (for the rasterizer's recorder and for tests that check the sizes).
    std::vector<PolygonRecord>& polygon_records() { return polygons_; }
    std::vector<std::uint32_t>& polygon_numbers() { return polygon_numbers_; }  // empty in a full recording
    std::vector<std::uint32_t>& corner_records() { return corners_; }
    std::vector<VertexRecord>& vertex_records() { return vertices_; }
    std::vector<glm::vec3>& position_records() { return positions_; }
    std::vector<ScanlineRecord>& scanline_records() { return scanlines_; }
    const std::vector<PolygonRecord>& polygon_records() const { return polygons_; }
    const std::vector<std::uint32_t>& corner_records() const { return corners_; }
    const std::vector<VertexRecord>& vertex_records() const { return vertices_; }
    const std::vector<glm::vec3>& position_records() const { return positions_; }
    const std::vector<ScanlineRecord>& scanline_records() const { return scanlines_; }
    void clear();  // every record gone, the memory kept

private:
    // The vertex stage for recorded polygon i, as the rasterizer ran it: its flags, flat
    // evaluation and window vertices.
    void derive_polygon(std::uint32_t i, PolygonTrace& info, std::vector<WindowVertex>& window) const;
    std::uint32_t first_scanline_of(std::size_t polygon) const {
        return polygon < polygons_.size() ? polygons_[polygon].first_scanline : std::uint32_t(scanlines_.size());
    }
    std::uint32_t first_pixel_of(std::size_t scanline) const {
        return scanline < scanlines_.size() ? scanlines_[scanline].first_pixel : std::uint32_t(pixels.size());
    }
    std::size_t polygon_step(std::size_t polygon) const {
        const std::uint32_t s = first_scanline_of(polygon);
        return polygon + s + first_pixel_of(s);
    }
    std::size_t scanline_step(std::uint32_t polygon, std::size_t scanline) const {
        return polygon + 1 + scanline + first_pixel_of(scanline);
    }

    std::vector<PolygonRecord> polygons_;
    std::vector<std::uint32_t> polygon_numbers_;  // PolygonTrace::polygon of each, when not every polygon is recorded
    std::vector<std::uint32_t> corners_;   // per polygon corner: its vertex record
    std::vector<VertexRecord> vertices_;
    std::vector<glm::vec3> positions_;     // object space
    std::vector<ScanlineRecord> scanlines_;
};

// The full per-pixel explanation.
struct PixelTrace {
    std::uint32_t polygon = 0;       // index of its polygon in the recording
    std::uint32_t scanline = 0;      // index of its scanline in the recording
    PixelSample sample;              // x, y, t, w4, w5, Ip / Np raw, P, depth, colour, 8-bit value
    double xp = 0, yp = 0;           // pixel centre
    glm::vec3 Np{0};                 // Np renormalized (Phong)
    bool lit_here = false;           // Phong: the model was evaluated at this pixel
    Illumination lighting;           // when lit_here: every term of the model at p
};
PixelTrace explain_pixel(const Recording& recording, std::uint32_t pixel);

// Lighting at one polygon vertex (Gouraud, Phong inputs) or at the flat evaluation point.
// A vertex made by clipping has interpolated attributes: returns false and leaves *out alone.
bool explain_vertex(const Recording& recording, std::uint32_t polygon, std::uint32_t vertex, Illumination* out);
Illumination explain_flat(const Recording& recording, std::uint32_t polygon);

// What to record. Empty filter: everything.
struct TraceFilter {
    std::optional<std::uint32_t> polygon;  // source polygon index
    std::optional<int> row;                // scanline y
    std::optional<int> column;             // with row: one pixel
    std::size_t max_bytes = std::size_t(1) << 30;  // recording memory cap (1 GiB)
};

}  // namespace shadestep
