#include "shadestep/trace.hpp"

#include "raster_steps.hpp"

#include <cassert>

namespace shadestep {

std::size_t Recording::bytes() const {
    return polygons.capacity() * sizeof(PolygonTrace) + vertices.capacity() * sizeof(WindowVertex) +
           scanlines.capacity() * sizeof(ScanlineTrace) + pixels.capacity() * sizeof(PixelRecord) +
           steps.capacity() * sizeof(Step) + lights.capacity() * sizeof(Light);
}

std::vector<std::size_t> Recording::steps_at_pixel(int x, int y) const {
    std::vector<std::size_t> out;
    for (const ScanlineTrace& s : scanlines) {
        if (s.y != y || x < s.x_begin || x >= s.x_end) continue;
        for (std::uint32_t i = 0; i < s.pixel_count; ++i)
            if (pixels[s.first_pixel + i].x == x) out.push_back(s.step + 1 + i);
    }
    return out;
}

std::size_t Recording::step_of(StepKind kind, std::uint32_t index) const {
    switch (kind) {
        case StepKind::polygon: return polygons[index].step;
        case StepKind::scanline: return scanlines[index].step;
        case StepKind::pixel: {
            const ScanlineTrace& s = scanlines[pixels[index].scanline];
            return s.step + 1 + (index - s.first_pixel);  // a scanline's pixels follow it
        }
    }
    return 0;
}

namespace {
detail::ShadeContext context_of(const Recording& r) {
    detail::ShadeContext ctx;
    ctx.method = r.method;
    ctx.interpolation = r.shading.interpolation;
    ctx.lighting = r.lighting();
    return ctx;
}
}  // namespace

PixelTrace explain_pixel(const Recording& recording, std::uint32_t pixel) {
    assert(pixel < recording.pixels.size());
    const PixelRecord& rec = recording.pixels[pixel];
    const ScanlineTrace& s = recording.scanlines[rec.scanline];
    const PolygonTrace& poly = recording.polygons[s.polygon];
    const detail::ShadeContext ctx = context_of(recording);

    PixelTrace t;
    t.polygon = s.polygon;
    t.scanline = rec.scanline;
    // The very function the rasterizer ran, on the very scanline record: the same numbers.
    t.sample = detail::shade_pixel(ctx, poly.flat_I, s, rec.x);
    t.sample.depth = depth24(t.sample.z);
    t.sample.depth_passed = rec.depth_passed;
    t.xp = double(rec.x) + 0.5;
    t.yp = double(s.y) + 0.5;
    if (recording.method == Method::phong) {
        t.Np = detail::normalize_or_zero(t.sample.N);
        t.lit_here = true;
        const glm::vec3 N = ctx.lighting.form == LightingForm::fixed_function ? t.Np : t.sample.N;
        illuminate(ctx.lighting, t.sample.P, N, &t.lighting);
    }
    assert(t.sample.rgba == rec.rgba && "a re-derived pixel must equal the recorded one");
    return t;
}

bool explain_vertex(const Recording& recording, std::uint32_t polygon, std::uint32_t vertex, Illumination* out) {
    const PolygonTrace& p = recording.polygons[polygon];
    const WindowVertex& v = recording.vertices[p.first_vertex + vertex];
    if (v.label == 0) return false;
    illuminate(recording.lighting(), v.P, v.N, out);
    return true;
}

Illumination explain_flat(const Recording& recording, std::uint32_t polygon) {
    const PolygonTrace& p = recording.polygons[polygon];
    Illumination out;
    illuminate(recording.lighting(), p.flat_P, p.flat_N, &out);
    return out;
}

}  // namespace shadestep
