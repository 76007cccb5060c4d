// A render in slices (SlicedRender, render.hpp): the deck's procedure of render.cpp run a few
// polygons at a time, so that a caller (the visualizer's frame) can draw between two slices. A
// recording is counted first when it holds everything, as render_traced_into does.
#include "shadestep/render.hpp"

#include "rasterizer.hpp"
#include "sinks.hpp"

#include <algorithm>
#include <memory>
#include <optional>

namespace shadestep {

using detail::Band;
using detail::begin_recording;
using detail::CountingSink;
using detail::make_framebuffer;
using detail::NullSink;
using detail::over_cap;
using detail::Prepared;
using detail::prepare;
using detail::Rasterizer;
using detail::Recorder;

struct SlicedRender::State {
    enum class Pass { count, record, image, done };
    const Scene& scene;
    Framebuffer& fb;
    TraceFilter filter;
    Prepared prepared;
    Pass pass;
    std::size_t next = 0;  // the next source polygon of the current pass
    std::optional<CountingSink> count;
    std::optional<Rasterizer> rasterizer;
    std::optional<Recorder> recorder;
    Recording* rec = nullptr;
    Result<bool> result = true;  // the error once failed
    NullSink null_sink;
    KeptFragments::State* keep = nullptr;  // the image pass keeps its fragments there
    std::optional<detail::FragmentSink> fragment_sink;

    State(const Scene& s, Framebuffer& target, const TraceFilter& f, Pass first)
        : scene(s), fb(target), filter(f), prepared(prepare(s, 1)), pass(first) {}
    void fail(InputError e) {
        if (rec) rec->clear();
        result = std::move(e);
        pass = Pass::done;
    }
    // The recording pass (after the count, when there is one): as render_traced_into.
    void start_recording() {
        if (count) {
            if (count->bytes() > filter.max_bytes) return fail(over_cap(scene, filter));
            rec->polygon_records().reserve(count->polygons);
            rec->corner_records().reserve(count->corners);
            rec->vertex_records().reserve(count->vertices);
            rec->position_records().reserve(count->positions);
            rec->scanline_records().reserve(count->scanlines);
            rec->pixels.reserve(count->pixels);
        }
        rasterizer.emplace(scene, prepared, Band{scene.viewport.y, 1, 0});
        recorder.emplace(*rec, filter, scene.mesh, count ? &*count : nullptr);
        pass = Pass::record;
        next = 0;
    }
};

SlicedRender::SlicedRender(Framebuffer& target, const Scene& scene, KeptFragments* keep) : SlicedRender(target, scene) {
    if (!keep) return;
    if (!keep->state_) keep->state_ = std::make_unique<KeptFragments::State>();
    State& st = *state_;
    st.keep = keep->state_.get();
    detail::begin_keeping(*st.keep, target);
    st.fragment_sink.emplace();
    st.fragment_sink->method = scene.shading.method;
    st.fragment_sink->width = target.width;
    st.fragment_sink->pixels = st.keep->pixels.data();
}

SlicedRender::SlicedRender(Framebuffer& target, const Scene& scene) {
    const Viewport& vp = scene.viewport;
    const int width = vp.x + vp.width, height = vp.y + vp.height;
    const bool reuse = target.width == width && target.height == height &&
                       target.color.size() == std::size_t(width) * std::size_t(height) &&
                       target.depth.size() == target.color.size();
    if (reuse) {
        std::fill(target.color.begin(), target.color.end(), to_rgba8(scene.clear_color));
        std::fill(target.depth.begin(), target.depth.end(), kDepthClear);
    } else {
        target = make_framebuffer(scene);
    }
    state_ = std::make_unique<State>(scene, target, TraceFilter{}, State::Pass::image);
    state_->rasterizer.emplace(scene, state_->prepared, Band{scene.viewport.y, 1, 0});
}

SlicedRender::SlicedRender(Traced& target, const Scene& scene, const TraceFilter& filter) {
    begin_recording(target, scene);
    const bool everything = !filter.polygon && !filter.row && !filter.column;
    state_ = std::make_unique<State>(scene, target.image, filter, State::Pass::count);
    state_->rec = &target.recording;
    if (everything) {
        state_->count.emplace(scene.mesh);
        state_->rasterizer.emplace(scene, state_->prepared, Band{scene.viewport.y, 1, 0});
    } else {
        state_->start_recording();
    }
}

SlicedRender::~SlicedRender() = default;
SlicedRender::SlicedRender(SlicedRender&&) noexcept = default;
SlicedRender& SlicedRender::operator=(SlicedRender&&) noexcept = default;

bool SlicedRender::advance(std::size_t polygons) {
    State& st = *state_;
    const std::size_t total = st.scene.mesh.polygons.size();
    while (polygons > 0 && st.pass != State::Pass::done) {
        const std::size_t end = std::min(total, st.next + std::min(polygons, total - st.next));
        polygons -= end - st.next;
        switch (st.pass) {
            case State::Pass::count: st.rasterizer->run_range(st.fb, *st.count, nullptr, st.next, end); break;
            case State::Pass::record: st.rasterizer->run_range(st.fb, *st.recorder, nullptr, st.next, end); break;
            case State::Pass::image:
                if (st.fragment_sink) st.rasterizer->run_range(st.fb, *st.fragment_sink, nullptr, st.next, end);
                else st.rasterizer->run_range(st.fb, st.null_sink, nullptr, st.next, end);
                break;
            case State::Pass::done: break;
        }
        st.next = end;
        if (st.pass == State::Pass::record && st.recorder->stopped()) {
            st.fail(over_cap(st.scene, st.filter));
        } else if (st.next >= total) {
            if (st.pass == State::Pass::count) {
                st.start_recording();
            } else {
                // The rasterizer reads the prepared vertices no more: the kept fragments take them.
                if (st.pass == State::Pass::image && st.keep) {
                    st.rasterizer.reset();
                    detail::finish_keeping(*st.keep, st.fb, st.scene, std::move(st.prepared), true);
                }
                st.pass = State::Pass::done;
            }
        }
    }
    return done();
}

bool SlicedRender::done() const { return state_->pass == State::Pass::done; }
const Result<bool>& SlicedRender::result() const { return state_->result; }

float SlicedRender::progress() const {
    const State& st = *state_;
    if (st.pass == State::Pass::done) return 1.0f;
    const double total = double(std::max<std::size_t>(1, st.scene.mesh.polygons.size()));
    const double within = double(st.next) / total;
    if (st.count) return float(st.pass == State::Pass::count ? within / 2 : 0.5 + within / 2);  // two passes
    return float(within);
}

}  // namespace shadestep
