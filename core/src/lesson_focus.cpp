// The lesson engine's focus: what a step shows (a polygon, a scanline, a pixel), as the filter
// its recording is made with (focus_filter) and as found again in a recording (locate_focus),
// and the step's render (render_step).
#include "shadestep/lesson.hpp"

#include <string>
#include <utility>

namespace shadestep {

Result<FocusTrace> locate_focus(const Focus& f, const Recording& rec) {
    FocusTrace out;
    auto take_polygon = [&](std::uint32_t i) {
        out.polygon = rec.polygon(i);
        out.polygon_index = i;
        out.vertices = rec.polygon_vertices(i);
    };
    switch (f.kind) {
        case FocusKind::none:
        case FocusKind::profile: return out;
        case FocusKind::polygon: {
            for (std::uint32_t i = 0; i < rec.polygon_count(); ++i) {
                if (rec.source_polygon(i) == *f.polygon) {
                    take_polygon(i);
                    return out;
                }
            }
            return reason_only("polygon " + std::to_string(*f.polygon) + " is not in the recording");
        }
        case FocusKind::scanline: {
            for (std::uint32_t i = 0; i < rec.scanline_count(); ++i) {
                const ScanlineSpan s = rec.scanline_span(i);
                if (s.y != f.y) continue;
                if (f.polygon && rec.source_polygon(s.polygon) != *f.polygon) continue;
                take_polygon(s.polygon);
                out.scanline = rec.scanline(i, out.vertices);
                return out;
            }
            return reason_only("no polygon crosses scanline " + std::to_string(f.y) +
                               (f.polygon ? " (polygon " + std::to_string(*f.polygon) + ")" : std::string()));
        }
        case FocusKind::pixel: {
            const std::vector<std::size_t> steps = rec.steps_at_pixel(f.x, f.y);
            if (steps.empty()) {
                return reason_only("no polygon covers pixel (" + std::to_string(f.x) + ", " + std::to_string(f.y) + ")");
            }
            // The visible fragment: the last one that passed the depth test (else the last one).
            std::uint32_t chosen = rec.step(steps.back()).index;
            for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
                const std::uint32_t p = rec.step(*it).index;
                if (rec.pixels[p].depth_passed) {
                    chosen = p;
                    break;
                }
            }
            out.pixel = explain_pixel(rec, chosen);
            take_polygon(out.pixel->polygon);
            out.scanline = rec.scanline(out.pixel->scanline, out.vertices);
            return out;
        }
    }
    return out;
}

TraceFilter step_filter(const Lesson& lesson, std::size_t step) { return focus_filter(lesson.steps.at(step).show); }

TraceFilter focus_filter(const Focus& f) {
    TraceFilter filter;
    switch (f.kind) {
        case FocusKind::none:
        case FocusKind::profile: filter.polygon = 0xFFFFFFFFu; break;  // no polygon has this index: record nothing
        case FocusKind::polygon: filter.polygon = f.polygon; break;
        case FocusKind::scanline:
            filter.row = f.y;
            filter.polygon = f.polygon;
            break;
        case FocusKind::pixel:
            filter.row = f.y;
            filter.column = f.x;
            break;
    }
    return filter;
}

Result<StepRender> render_step(const Lesson& lesson, std::size_t step) {
    StepRender out{step_scene(lesson, step), {}};
    Result<Traced> traced = render_traced(out.scene, step_filter(lesson, step));
    if (!traced) {
        InputError e = traced.error();
        e.file = lesson.file;
        e.place = lesson.steps.at(step).place;
        return e;
    }
    out.traced = std::move(traced).value();
    return out;
}

}  // namespace shadestep
