// The single entry point: render a scene with its shading options. The fast path and the traced
// path run the same rasterizer (a sink template parameter that does nothing when tracing is off),
// so their images are identical bit for bit.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/error.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/trace.hpp"

#include <atomic>
#include <cstdint>

namespace shadestep {

// Optional: watch a long render from another thread, or stop it.
struct RenderControl {
    std::atomic<std::uint64_t> polygons_done{0};  // source polygons finished (of scene.mesh.polygons.size())
    std::atomic<bool> cancel{false};              // set to stop early: the image is then incomplete
};

// Draw the scene into a framebuffer of its viewport's size (cleared to clear_color, depth 1.0).
Framebuffer render(const Scene& scene, RenderControl* control = nullptr);

struct Traced {
    Framebuffer image;
    Recording recording;
};
// Draw and record. Fails (with a message naming the cap) when the recording would pass
// filter.max_bytes, or when cancelled through `control`; nothing partial is returned then.
Result<Traced> render_traced(const Scene& scene, const TraceFilter& filter = {}, RenderControl* control = nullptr);

}  // namespace shadestep
