// Moving through a recording: the step cursor, one pixel / scanline / polygon forward and back,
// playback, and the framebuffer as it stands after a given step (filled pixels in their colours,
// pending ones empty). Pure functions over core::Recording; no ImGui.
#pragma once

#include "shadestep/render.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace shadestep::ui {

enum class StepUnit { pixel, scanline, polygon };
const char* to_string(StepUnit unit);  // "pixel", "scanline", "polygon"

// The polygon, scanline and pixel a step belongs to (a scanline step has no pixel, a polygon
// step neither scanline nor pixel).
struct StepContext {
    std::optional<std::uint32_t> polygon;
    std::optional<std::uint32_t> scanline;
    std::optional<std::uint32_t> pixel;
};
StepContext context_of(const Recording& recording, std::size_t step);

// The next / previous step of that kind; stays put at the ends. An empty recording gives 0.
std::size_t step_forward(const Recording& recording, std::size_t step, StepUnit unit);
std::size_t step_backward(const Recording& recording, std::size_t step, StepUnit unit);
std::size_t last_step(const Recording& recording);

// The stepping keys' moves, in the recording's one order: polygon, its first scanline, that
// scanline's pixels, its next scanline, ..., the next polygon. Every move stays put at the ends.
//  next / previous:                   the next / previous step of any kind (Right / Left);
//  next_scanline / previous_scanline: the step of the scanline after / before the current one,
//    the current one being the step's scanline (on a polygon step: the next scanline is its
//    first, the previous one the last scanline before it) (Up / Down, PageDown / PageUp);
//  next_polygon / previous_polygon:   the same for polygons (N / B);
//  first / last:                      step 0 / the last step (Home / End).
enum class StepMove { next, previous, next_scanline, previous_scanline, next_polygon, previous_polygon, first, last };
std::size_t move_step(const Recording& recording, std::size_t step, StepMove move);
// The step that drew pixel (x, y) last (the one whose colour is on screen), if any.
std::optional<std::size_t> step_for_pixel(const Recording& recording, int x, int y);

struct Playback {
    bool playing = false;             // advancing by itself
    float speed = 8.0f;               // units per second
    StepUnit unit = StepUnit::pixel;  // what one tick advances
    double carry = 0.0;               // fractional ticks not taken yet
};
// Advance by dt seconds of playback; stops (playing = false) at the last step.
std::size_t advance(const Recording& recording, std::size_t step, Playback* playback, double dt);

// The image after `step`: pixels written by steps 0..step in their 8-bit colours (alpha 255),
// everything else transparent (alpha 0). Incremental when the step moves forward.
class PartialImage {
public:
    // Returns true when the image changed. `source_id` names the recording (the session's
    // generation): a new id rebuilds from scratch.
    bool update(const Traced& traced, std::uint64_t source_id, std::size_t step);
    const Framebuffer& image() const { return image_; }
    std::uint64_t revision() const { return revision_; }

private:
    std::uint64_t source_ = 0;
    std::size_t applied_ = 0;  // steps [0, applied_) are in the image
    bool valid_ = false;
    Framebuffer image_;
    std::uint64_t revision_ = 0;
};

}  // namespace shadestep::ui
