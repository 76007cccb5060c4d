#include "shadestep/ui/stepping.hpp"

#include <algorithm>
#include <cmath>

namespace shadestep::ui {

const char* to_string(StepUnit unit) {
    switch (unit) {
        case StepUnit::pixel: return "pixel";
        case StepUnit::scanline: return "scanline";
        case StepUnit::polygon: return "polygon";
    }
    return "?";
}

StepContext context_of(const Recording& rec, std::size_t step) {
    StepContext c;
    if (step >= rec.step_count()) return c;
    const Step s = rec.step(step);
    switch (s.kind) {
        case StepKind::pixel:
            c.pixel = s.index;
            c.scanline = rec.pixels[s.index].scanline;
            c.polygon = rec.scanline_polygon(*c.scanline);
            break;
        case StepKind::scanline:
            c.scanline = s.index;
            c.polygon = rec.scanline_polygon(s.index);
            break;
        case StepKind::polygon: c.polygon = s.index; break;
    }
    return c;
}

namespace {
StepKind kind_of(StepUnit unit) {
    switch (unit) {
        case StepUnit::pixel: return StepKind::pixel;
        case StepUnit::scanline: return StepKind::scanline;
        case StepUnit::polygon: return StepKind::polygon;
    }
    return StepKind::pixel;
}
std::size_t count_of(const Recording& rec, StepKind kind) {
    switch (kind) {
        case StepKind::pixel: return rec.pixel_count();
        case StepKind::scanline: return rec.scanline_count();
        case StepKind::polygon: return rec.polygon_count();
    }
    return 0;
}
// How many records of `kind` have their step before `step` (by binary search: the steps of one
// kind increase with its index).
std::size_t count_before(const Recording& rec, StepKind kind, std::size_t step) {
    std::size_t lo = 0, hi = count_of(rec, kind);
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (rec.step_of(kind, std::uint32_t(mid)) < step) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}
}  // namespace

std::size_t last_step(const Recording& rec) { return rec.empty() ? 0 : rec.step_count() - 1; }

std::size_t step_forward(const Recording& rec, std::size_t step, StepUnit unit) {
    const StepKind kind = kind_of(unit);
    const std::size_t i = count_before(rec, kind, step + 1);  // the first of its kind after `step`
    if (i < count_of(rec, kind)) return rec.step_of(kind, std::uint32_t(i));
    return last_step(rec);
}

std::size_t step_backward(const Recording& rec, std::size_t step, StepUnit unit) {
    const StepKind kind = kind_of(unit);
    if (step > rec.step_count()) step = rec.step_count();
    const std::size_t i = count_before(rec, kind, step);  // the last of its kind before `step`
    return i == 0 ? 0 : rec.step_of(kind, std::uint32_t(i - 1));
}

std::size_t move_step(const Recording& rec, std::size_t step, StepMove move) {
    if (rec.empty()) return 0;
    const std::size_t last = last_step(rec);
    step = std::min(step, last);
    // The step of the scanline / polygon the step belongs to (itself when it is one).
    const StepContext c = context_of(rec, step);
    auto previous_of = [&](StepKind kind, std::optional<std::uint32_t> current) {
        const std::size_t anchor = current ? rec.step_of(kind, *current) : step;
        const std::size_t i = count_before(rec, kind, anchor);  // the records of `kind` before the anchor
        return i == 0 ? std::size_t(0) : rec.step_of(kind, std::uint32_t(i - 1));
    };
    auto next_of = [&](StepKind kind) {
        const std::size_t i = count_before(rec, kind, step + 1);  // the first of `kind` after the step
        return i < count_of(rec, kind) ? rec.step_of(kind, std::uint32_t(i)) : step;
    };
    switch (move) {
        case StepMove::next: return std::min(step + 1, last);
        case StepMove::previous: return step == 0 ? 0 : step - 1;
        case StepMove::next_scanline: return next_of(StepKind::scanline);
        case StepMove::previous_scanline: return previous_of(StepKind::scanline, c.scanline);
        case StepMove::next_polygon: return next_of(StepKind::polygon);
        case StepMove::previous_polygon: return previous_of(StepKind::polygon, c.polygon);
        case StepMove::first: return 0;
        case StepMove::last: return last;
    }
    return step;
}

std::optional<std::size_t> step_for_pixel(const Recording& rec, int x, int y) {
    const std::vector<std::size_t> steps = rec.steps_at_pixel(x, y);
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
        if (rec.pixels[rec.step(*it).index].depth_passed) return *it;
    }
    if (!steps.empty()) return steps.back();
    return std::nullopt;
}

std::size_t advance(const Recording& rec, std::size_t step, Playback* pb, double dt) {
    if (!pb->playing) return step;
    pb->carry += dt * double(pb->speed);
    const double whole = std::floor(pb->carry);
    pb->carry -= whole;
    // `ticks` times step_forward, in one jump: the ticks-th step of the unit's kind after `step`
    // (or the last step).
    const std::size_t ticks = whole > 1e9 ? std::size_t(1e9) : std::size_t(whole);
    if (ticks > 0) {
        const StepKind kind = kind_of(pb->unit);
        const std::size_t target = count_before(rec, kind, step + 1) + ticks - 1;
        step = target < count_of(rec, kind) ? rec.step_of(kind, std::uint32_t(target)) : last_step(rec);
    }
    if (step >= last_step(rec)) pb->playing = false;
    return step;
}

bool PartialImage::update(const Traced& traced, std::uint64_t source_id, std::size_t step) {
    const Recording& rec = traced.recording;
    const std::size_t want = rec.empty() ? 0 : std::min(step, rec.step_count() - 1) + 1;
    if (valid_ && source_ == source_id && applied_ == want) return false;
    if (!valid_ || source_ != source_id || want < applied_ || image_.width != traced.image.width ||
        image_.height != traced.image.height) {
        image_ = Framebuffer(traced.image.width, traced.image.height, Rgba8{0, 0, 0, 0});
        applied_ = 0;
        source_ = source_id;
        valid_ = true;
    }
    // The pixels of steps [applied_, want) (the steps of pixels increase with their index).
    const std::size_t first = count_before(rec, StepKind::pixel, applied_), end = count_before(rec, StepKind::pixel, want);
    for (std::size_t i = first; i < end; ++i) {
        const PixelRecord& p = rec.pixels[i];
        if (!p.depth_passed) continue;
        const int y = rec.scanline_row(p.scanline);
        if (p.x >= image_.width || y < 0 || y >= image_.height) continue;
        Rgba8 c = p.rgba;
        c.a = 255;
        image_.at(int(p.x), y) = c;
    }
    applied_ = want;
    ++revision_;
    return true;
}

}  // namespace shadestep::ui
