#include "shadestep/ui/stepping.hpp"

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
    if (step >= rec.steps.size()) return c;
    const Step& s = rec.steps[step];
    switch (s.kind) {
        case StepKind::pixel:
            c.pixel = s.index;
            c.scanline = rec.pixels[s.index].scanline;
            c.polygon = rec.scanlines[*c.scanline].polygon;
            break;
        case StepKind::scanline:
            c.scanline = s.index;
            c.polygon = rec.scanlines[s.index].polygon;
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
}  // namespace

std::size_t last_step(const Recording& rec) { return rec.steps.empty() ? 0 : rec.steps.size() - 1; }

std::size_t step_forward(const Recording& rec, std::size_t step, StepUnit unit) {
    const StepKind kind = kind_of(unit);
    for (std::size_t i = step + 1; i < rec.steps.size(); ++i) {
        if (rec.steps[i].kind == kind) return i;
    }
    return last_step(rec);
}

std::size_t step_backward(const Recording& rec, std::size_t step, StepUnit unit) {
    const StepKind kind = kind_of(unit);
    if (step > rec.steps.size()) step = rec.steps.size();
    for (std::size_t i = step; i-- > 0;) {
        if (rec.steps[i].kind == kind) return i;
    }
    return 0;
}

std::optional<std::size_t> step_for_pixel(const Recording& rec, int x, int y) {
    const std::vector<std::size_t> steps = rec.steps_at_pixel(x, y);
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
        if (rec.pixels[rec.steps[*it].index].depth_passed) return *it;
    }
    if (!steps.empty()) return steps.back();
    return std::nullopt;
}

std::size_t advance(const Recording& rec, std::size_t step, Playback* pb, double dt) {
    if (!pb->playing) return step;
    pb->carry += dt * double(pb->speed);
    const double whole = std::floor(pb->carry);
    pb->carry -= whole;
    // Cap the work per frame: a huge jump goes straight through the steps array once.
    std::size_t ticks = whole > 1e9 ? std::size_t(1e9) : std::size_t(whole);
    while (ticks-- > 0) {
        const std::size_t next = step_forward(rec, step, pb->unit);
        if (next == step) break;
        step = next;
    }
    if (step >= last_step(rec)) pb->playing = false;
    return step;
}

bool PartialImage::update(const Traced& traced, std::uint64_t source_id, std::size_t step) {
    const Recording& rec = traced.recording;
    const std::size_t want = rec.steps.empty() ? 0 : std::min(step, rec.steps.size() - 1) + 1;
    if (valid_ && source_ == source_id && applied_ == want) return false;
    if (!valid_ || source_ != source_id || want < applied_ || image_.width != traced.image.width ||
        image_.height != traced.image.height) {
        image_ = Framebuffer(traced.image.width, traced.image.height, Rgba8{0, 0, 0, 0});
        applied_ = 0;
        source_ = source_id;
        valid_ = true;
    }
    for (std::size_t i = applied_; i < want; ++i) {
        const Step& s = rec.steps[i];
        if (s.kind != StepKind::pixel) continue;
        const PixelRecord& p = rec.pixels[s.index];
        if (!p.depth_passed) continue;
        const int y = rec.scanlines[p.scanline].y;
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
