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
#include <memory>
#include <vector>

namespace shadestep {

// Optional: watch a long render from another thread, or stop it.
struct RenderControl {
    std::atomic<std::uint64_t> polygons_done{0};  // source polygons finished (of scene.mesh.polygons.size())
    std::atomic<bool> cancel{false};              // set to stop early: the image is then incomplete
};

// How to render (not what): results never depend on these.
struct RenderOptions {
    // Threads for the fast path (std::thread, joined before render returns). The framebuffer is
    // cut into horizontal bands of rows, one per thread; each thread walks every polygon in order
    // and fills only its band's rows, so every pixel sees the same fragments in the same order
    // and the image is identical bit for bit to the single-threaded one. 1: the calling thread only.
    int threads = 1;
};

// Draw the scene into a framebuffer of its viewport's size (cleared to clear_color, depth 1.0).
Framebuffer render(const Scene& scene, RenderControl* control = nullptr);
Framebuffer render(const Scene& scene, const RenderOptions& options, RenderControl* control = nullptr);
// The same image into `target`, whose memory is reused when it already has the window's size
// (otherwise it is reallocated): a viewer or a benchmark drawing frame after frame avoids the
// allocation and page faults of a new framebuffer. Cleared first, by the band threads.
void render_into(Framebuffer& target, const Scene& scene, const RenderOptions& options = {},
                 RenderControl* control = nullptr);

// A light drag's shortcut. A change of the lights, the light model, the material, the lighting
// form or the clear colour moves no polygon: every pixel keeps the fragment it was written with
// last, and that fragment's weights (w_top and w_bottom at points 4 and 5, w4 and w5 at p) and
// its Np and Pp stay what they were. Kept by a render, these give the image under new lights
// without drawing a polygon: Gouraud lights the vertices again and runs Ip = w4 I4 + w5 I5 with
// I4 = w_top I1 + w_bottom I2 at each pixel; Phong runs the model at each kept (Pp, Np); flat
// lights each pixel's polygon once more. The image is render_into's bit for bit
// (tests/test_relight.cpp).
class KeptFragments {
public:
    KeptFragments();
    ~KeptFragments();
    KeptFragments(KeptFragments&&) noexcept;
    KeptFragments& operator=(KeptFragments&&) noexcept;

    // Whether relight_into can draw `scene` from these: kept by a finished render of a scene that
    // differs from `scene` in lights, light model, material, lighting form and clear colour
    // only (the mesh compared whole). A clipped polygon's new vertices carry colours the clipper
    // interpolated: a relight clips that polygon again under the new lights.
    bool fit(const Scene& scene) const;
    void clear();  // fits nothing

    struct State;

private:
    std::unique_ptr<State> state_;
    friend class SlicedRender;
    friend void render_into(Framebuffer&, const Scene&, const RenderOptions&, RenderControl*, KeptFragments*);
    friend bool relight_into(Framebuffer&, const Scene&, KeptFragments&, const RenderOptions&);
};
// render_into, keeping each pixel's last fragment in `keep` (cleared when the render is cancelled).
void render_into(Framebuffer& target, const Scene& scene, const RenderOptions& options, RenderControl* control,
                 KeptFragments* keep);
// The image render_into(target, scene) would draw, from fragments that fit `scene`, without
// drawing a polygon. False, and `target` untouched, when they do not fit. `kept` keeps the
// vertex colours' memory for the next relight (one relight at a time on one KeptFragments).
bool relight_into(Framebuffer& target, const Scene& scene, KeptFragments& kept, const RenderOptions& options = {});

struct Traced {
    Framebuffer image;
    Recording recording;
};
// Draw and record (on the calling thread: a recording is in drawing order). Fails (with a message naming the cap) when the recording would pass
// filter.max_bytes, or when cancelled through `control`; nothing partial is returned then.
Result<Traced> render_traced(const Scene& scene, const TraceFilter& filter = {}, RenderControl* control = nullptr);
// The same into `out`, whose image and recording arrays keep their memory when it is reused (a
// viewer or a benchmark recording frame after frame avoids the allocation and the page faults of
// new arrays; Recording::bytes() then counts what the arrays hold). True on success; on failure
// the error, and `out` holds an empty recording.
Result<bool> render_traced_into(Traced& out, const Scene& scene, const TraceFilter& filter = {},
                                RenderControl* control = nullptr);

// A render a slice at a time, on the calling thread: a single-threaded page (the browser build)
// draws some polygons per frame and stays responsive. The image, and the recording, are the
// same bit for bit as render_into (one thread) / render_traced_into's, whatever the slices
// (tests/test_sliced_render.cpp). `scene` and `target` must outlive it; the target is cleared
// (or sized) at construction and complete once done().
class SlicedRender {
public:
    SlicedRender(Framebuffer& target, const Scene& scene);                                // image only
    // Image only, each pixel's last fragment kept in `keep` (which fits once done(); must outlive it).
    SlicedRender(Framebuffer& target, const Scene& scene, KeptFragments* keep);
    SlicedRender(Traced& target, const Scene& scene, const TraceFilter& filter = {});    // with its recording
    ~SlicedRender();
    SlicedRender(SlicedRender&&) noexcept;
    SlicedRender& operator=(SlicedRender&&) noexcept;

    // Draw at most `polygons` more source polygons (a full recording counts each polygon twice:
    // a counting pass, then the recording pass). True once finished.
    bool advance(std::size_t polygons);
    bool done() const;
    // Once done: render_traced_into's result (true, or the recording cap's message; the recording
    // then empty). True while not done.
    const Result<bool>& result() const;
    float progress() const;  // 0..1

private:
    struct State;
    std::unique_ptr<State> state_;
};

namespace detail {
// Everything the rasterizer hands a recording's sink, kept whole as it was computed: for the test
// that a recording's re-derived polygons, vertices and scanlines equal these field by field
// (tests/test_recording.cpp). Runs a full recording's rasterizer (one thread, every attribute).
struct SinkLog {
    struct Polygon {
        PolygonTrace info;
        std::vector<WindowVertex> vertices;
    };
    struct Pixel {
        int x = 0;
        bool depth_passed = true;
        Rgba8 rgba;
    };
    std::vector<Polygon> polygons;
    std::vector<ScanlineTrace> scanlines;  // polygon: its index in `polygons`
    std::vector<std::uint32_t> scanline_first_pixel;
    std::vector<Pixel> pixels;
};
SinkLog sink_log(const Scene& scene);
}  // namespace detail

}  // namespace shadestep
