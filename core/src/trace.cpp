#include "shadestep/trace.hpp"

#include "moved_vertex.hpp"
#include "raster_steps.hpp"
#include "vertex_stage.hpp"

#include <algorithm>
#include <array>
#include <cassert>

namespace shadestep {

namespace {
detail::ShadeContext context_of(const Recording& r) {
    detail::ShadeContext ctx;
    ctx.method = r.method;
    ctx.interpolation = r.shading.interpolation;
    ctx.lighting = r.lighting();
    return ctx;
}
}  // namespace

std::size_t Recording::bytes() const {
    return polygons_.capacity() * sizeof(PolygonRecord) + polygon_numbers_.capacity() * sizeof(std::uint32_t) +
           corners_.capacity() * sizeof(std::uint32_t) +
           vertices_.capacity() * sizeof(VertexRecord) + positions_.capacity() * sizeof(glm::vec3) +
           scanlines_.capacity() * sizeof(ScanlineRecord) + pixels.capacity() * sizeof(PixelRecord) +
           lights.capacity() * sizeof(Light);
}

void Recording::clear() {
    polygons_.clear();
    polygon_numbers_.clear();
    corners_.clear();
    vertices_.clear();
    positions_.clear();
    scanlines_.clear();
    pixels.clear();
}

void Recording::derive_polygon(std::uint32_t i, PolygonTrace& info, std::vector<WindowVertex>& window) const {
    assert(i < polygons_.size());
    const PolygonRecord& r = polygons_[i];
    const detail::ShadeContext ctx = context_of(*this);
    const std::size_t n = r.corner_count;
    std::array<std::uint32_t, kMaxPolygonCorners> order{}, mesh_vertex{};
    std::array<detail::VertexData, kMaxPolygonCorners> vd{};
    std::array<detail::PositionData, kMaxPolygonCorners> pd{};
    const bool fma = detail::cpu_has_fma();
    // The corner lit for flat shading (the provoking vertex of the drawn polygon), as prepare()
    // lights it; none at the centroid.
    const std::size_t flat_lit = shading.flat_vertex == FlatVertex::centroid ? n
                                 : shading.flat_vertex == FlatVertex::last   ? n - 1
                                                                             : 0;
    for (std::size_t k = 0; k < n; ++k) {
        const VertexRecord& v = vertices_[corners_[r.first_corner + k]];
        const glm::vec3& position = positions_[v.position];
        order[k] = r.fan == 0 ? std::uint32_t(k) : (k == 0 ? 0 : r.fan + std::uint32_t(k) - 1);
        mesh_vertex[k] = v.mesh_vertex;
        pd[k] = detail::position_data(modelview, modelview_projection, viewport, fma, position);
        if (!moved_vertices.empty()) {  // a moved vertex, as prepare_geometry moved it
            const auto m = std::lower_bound(moved_vertices.begin(), moved_vertices.end(), v.mesh_vertex,
                                            [](const auto& e, std::uint32_t mv) { return e.first < mv; });
            if (m != moved_vertices.end() && m->first == v.mesh_vertex)
                detail::move_to_window(pd[k], modelview, modelview_projection, viewport, m->second.x, m->second.y);
        }
        vd[k].position = std::uint32_t(k);
        vd[k].N = detail::vertex_normal(normal_matrix, normalize, method, v.normal);
        switch (method) {
            case Method::color: vd[k].I = glm::vec4(position, 1.0f); break;
            case Method::gouraud: vd[k].I = illuminate(ctx.lighting, pd[k].P, vd[k].N); break;
            case Method::flat:
                if (k == flat_lit) vd[k].I = illuminate(ctx.lighting, pd[k].P, vd[k].N);
                break;
            case Method::phong: break;
        }
    }
    auto corner = [&](std::size_t k) { return std::pair<const detail::VertexData&, const detail::PositionData&>(vd[k], pd[k]); };
    detail::PolygonAssembler assembler;
    assembler.gather(n, corner);
    info = PolygonTrace{};
    assembler.assemble(ctx, viewport, shading.flat_vertex, std::span<const std::uint32_t>(order.data(), n),
                       std::span<const std::uint32_t>(mesh_vertex.data(), n), corner, info);
    window = std::move(assembler.window);
}

PolygonTrace Recording::polygon(std::uint32_t i) const {
    assert(i < polygons_.size());
    const PolygonRecord& r = polygons_[i];
    PolygonTrace p;
    if (method == Method::flat) {  // flat_P, flat_N, flat_I
        std::vector<WindowVertex> window;
        derive_polygon(i, p, window);
    }
    p.polygon = polygon_number(i);
    p.source_polygon = r.source_polygon;
    p.vertex_count = r.vertex_count;
    p.zero_area = (r.flags & PolygonRecord::kZeroArea) != 0;
    p.clipped = (r.flags & PolygonRecord::kClipped) != 0;
    p.culled = (r.flags & PolygonRecord::kCulled) != 0;
    p.nonconvex = (r.flags & PolygonRecord::kNonconvex) != 0;
    p.first_scanline = r.first_scanline;
    p.scanline_count = first_scanline_of(i + 1) - r.first_scanline;
    p.step = std::uint32_t(polygon_step(i));
    return p;
}

std::vector<WindowVertex> Recording::polygon_vertices(std::uint32_t polygon) const {
    PolygonTrace info;
    std::vector<WindowVertex> window;
    derive_polygon(polygon, info, window);
    return window;
}

ScanlineSpan Recording::scanline_span(std::uint32_t i) const {
    assert(i < scanlines_.size());
    const ScanlineRecord& r = scanlines_[i];
    ScanlineSpan s;
    s.polygon = scanline_polygon(i);
    s.y = r.y;
    s.x_begin = r.x_begin;
    s.x_end = r.x_end;
    s.step = std::uint32_t(scanline_step(s.polygon, i));
    s.first_pixel = r.first_pixel;
    s.pixel_count = first_pixel_of(i + 1) - r.first_pixel;
    return s;
}

ScanlineTrace Recording::scanline(std::uint32_t i) const {
    return scanline(i, polygon_vertices(scanline_polygon(i)));
}

ScanlineTrace Recording::scanline(std::uint32_t i, std::span<const WindowVertex> vertices) const {
    const ScanlineRecord& r = scanlines_[i];
    const ScanlineSpan span = scanline_span(i);
    ScanlineTrace s;
    s.polygon = span.polygon;
    s.y = r.y;
    // Points 4 and 5 as the rasterizer's scanline loop computed them (a recording's sink
    // receives every attribute: colour and normal both).
    const double y_centre = double(r.y) + 0.5;
    s.p4 = detail::edge_point(vertices, r.top4, r.bottom4, y_centre, shading.interpolation, true, true);
    s.p5 = detail::edge_point(vertices, r.top5, r.bottom5, y_centre, shading.interpolation, true, true);
    s.x_begin = r.x_begin;
    s.x_end = r.x_end;
    s.step = span.step;
    s.first_pixel = span.first_pixel;
    s.pixel_count = span.pixel_count;
    return s;
}

std::uint32_t Recording::scanline_polygon(std::uint32_t i) const {
    // The last polygon whose scanlines start at or before i.
    const auto it = std::upper_bound(polygons_.begin(), polygons_.end(), i,
                                     [](std::uint32_t s, const PolygonRecord& p) { return s < p.first_scanline; });
    assert(it != polygons_.begin());
    return std::uint32_t(it - polygons_.begin() - 1);
}

Step Recording::step(std::size_t t) const {
    assert(t < step_count());
    // The polygon: the last one whose step is at or before t.
    std::size_t lo = 0, hi = polygons_.size();
    while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (polygon_step(mid) <= t) lo = mid;
        else hi = mid;
    }
    const std::size_t p = lo;
    if (polygon_step(p) == t) return Step{StepKind::polygon, std::uint32_t(p)};
    // Its scanline: the last one whose step is at or before t; then one of its pixels.
    std::size_t s_lo = first_scanline_of(p), s_hi = first_scanline_of(p + 1);
    assert(s_lo < s_hi);
    while (s_hi - s_lo > 1) {
        const std::size_t mid = s_lo + (s_hi - s_lo) / 2;
        if (scanline_step(std::uint32_t(p), mid) <= t) s_lo = mid;
        else s_hi = mid;
    }
    const std::size_t at = scanline_step(std::uint32_t(p), s_lo);
    if (at == t) return Step{StepKind::scanline, std::uint32_t(s_lo)};
    return Step{StepKind::pixel, std::uint32_t(first_pixel_of(s_lo) + (t - at - 1))};
}

std::vector<std::size_t> Recording::steps_at_pixel(int x, int y) const {
    std::vector<std::size_t> out;
    for (std::size_t p = 0; p < polygons_.size(); ++p) {
        const std::uint32_t end = first_scanline_of(p + 1);
        for (std::uint32_t si = polygons_[p].first_scanline; si < end; ++si) {
            const ScanlineRecord& s = scanlines_[si];
            if (s.y != y || x < s.x_begin || x >= s.x_end) continue;
            const std::uint32_t pixel_end = first_pixel_of(si + 1);
            const std::size_t step = scanline_step(std::uint32_t(p), si);
            for (std::uint32_t i = s.first_pixel; i < pixel_end; ++i)
                if (pixels[i].x == x) out.push_back(step + 1 + (i - s.first_pixel));
        }
    }
    return out;
}

std::size_t Recording::step_of(StepKind kind, std::uint32_t index) const {
    switch (kind) {
        case StepKind::polygon: return polygon_step(index);
        case StepKind::scanline: return scanline_step(scanline_polygon(index), index);
        case StepKind::pixel: {
            const std::uint32_t s = pixels[index].scanline;
            return scanline_step(scanline_polygon(s), s) + 1 + (index - scanlines_[s].first_pixel);  // a scanline's pixels follow it
        }
    }
    return 0;
}

PixelTrace explain_pixel(const Recording& recording, std::uint32_t pixel) {
    assert(pixel < recording.pixels.size());
    const PixelRecord& rec = recording.pixels[pixel];
    const std::uint32_t polygon = recording.scanline_polygon(rec.scanline);
    const ScanlineTrace s = recording.scanline(rec.scanline, recording.polygon_vertices(polygon));
    const glm::vec4 flat_I = recording.method == Method::flat ? recording.polygon(polygon).flat_I : glm::vec4(0.0f);
    const detail::ShadeContext ctx = context_of(recording);

    PixelTrace t;
    t.polygon = polygon;
    t.scanline = rec.scanline;
    // The very function the rasterizer ran, on the very scanline: the same numbers.
    t.sample = detail::shade_pixel(ctx, flat_I, s, rec.x);
    t.sample.depth = depth24(t.sample.z);
    t.sample.depth_passed = rec.depth_passed;
    t.xp = double(rec.x) + 0.5;
    t.yp = double(s.y) + 0.5;
    if (recording.method == Method::phong) {
        t.Np = detail::normalize_or_zero(t.sample.N);
        t.lit_here = true;
        const glm::vec3 N = fixed_equation(ctx.lighting.form) ? t.Np : t.sample.N;
        illuminate(ctx.lighting, t.sample.P, N, &t.lighting);
    }
    assert(t.sample.rgba == rec.rgba && "a re-derived pixel must equal the recorded one");
    return t;
}

bool explain_vertex(const Recording& recording, std::uint32_t polygon, std::uint32_t vertex, Illumination* out) {
    const std::vector<WindowVertex> vs = recording.polygon_vertices(polygon);
    const WindowVertex& v = vs.at(vertex);
    if (v.label == 0) return false;
    illuminate(recording.lighting(), v.P, v.N, out);
    return true;
}

Illumination explain_flat(const Recording& recording, std::uint32_t polygon) {
    const PolygonTrace p = recording.polygon(polygon);
    Illumination out;
    illuminate(recording.lighting(), p.flat_P, p.flat_N, &out);
    return out;
}

}  // namespace shadestep
