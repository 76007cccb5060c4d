// shadestep_bench: the core rasterizer against Mesa's llvmpipe (through OSMesa) on the deck's
// Gaussian, in one process per thread count (llvmpipe reads LP_NUM_THREADS once per process).
//
//   shadestep_bench [--threads=N] [--summary=FILE] [Google Benchmark flags]
//       N (default 1) is both the core's RenderOptions::threads and LP_NUM_THREADS; the
//       recording cases (always one thread) run only when N = 1. At the end a table of medians
//       with the ratio core / llvmpipe for every case is printed, and written to FILE as TSV.
//   shadestep_bench --merge FILE...
//       one table from the summaries of several runs (tests/bench/run-bench.sh does both).
//
// What each case measures, per frame (wall-clock time):
//   core/tN/...    render_into(fb, scene, {threads = N}) into a reused framebuffer: its clear,
//                  per-vertex transform and lighting, clipping, the scanline loop
//                  (core-new-fb/...: render(), a new framebuffer allocated every frame);
//   traced/...     render_traced(scene) with an empty filter: the same plus a recording of every
//                  polygon, scanline and pixel; counters: bytes per traced pixel and MiB
//                  (traced-reused/...: render_traced_into one reused Traced, no new memory);
//   gl/tN/...      gl::gl_render into a reused context, after a warm-up frame: all GL state set,
//                  the deck's shader program built and linked (Phong; the gl-program case measures
//                  that part alone, on an empty mesh), glClear, every vertex sent in immediate mode,
//                  llvmpipe's vertex processing, setup and rasterization, up to glFinish returning.
//                  glReadPixels is NOT included (the context's read_back stops the clock at glFinish);
//   ui/tN/...      one headless frame of the visualizer (HeadlessUi::frame: ImGui build + GL 2 draw,
//                  glFinish; the read back apart in counters) on the 40x40 Gaussian at 1280x800, step,
//                  compare and Mach-band tabs, if shadestep_headless_ui exists;
//   relight/tN/... a light change from kept fragments (relight_into, KeptFragments): the lights
//                  moved back and forth, the image relit into a reused framebuffer, no polygon
//                  drawn;
//   session-image/g400/800x800/smooth
//                  a light-direction change on the deck's 400x400 Gaussian (Gouraud, as the scene
//                  file) in ui::Session, from set_controls until the session's view holds the new
//                  image (the fast path's preview, its recording still being made on the worker);
//                  session-image-with-recording/...: the same with the preview off
//                  (set_preview_min_polygons at its maximum: the image lands with its recording,
//                  as a scene without a preview). Reported with the ratio to llvmpipe's frame of
//                  the same scene in the same run (gl/tN/g400/800x800/smooth).
#include "shadestep/gl/gl_render.hpp"
#include "shadestep/gl/headless_context.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/vertex_move.hpp"

#ifdef SHADESTEP_BENCH_UI
#include "shadestep/headless_ui/headless_ui.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/workspace.hpp"
#endif

#include <GL/gl.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace shadestep;
using Clock = std::chrono::steady_clock;

int g_threads = 1;

// CPU time of the whole process (every thread: the core's bands, llvmpipe's rasterizer threads),
// which the machine's other load disturbs less than wall-clock time.
double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// ---- scenes ---------------------------------------------------------------------------------

struct MethodCase {
    const char* name;
    Method method;
    LightingForm form;
    NormalOption normals;
    gl::GlMethod gl;
};
constexpr MethodCase kMethods[] = {
    {"flat", Method::flat, LightingForm::fixed_function, NormalOption::deck_face, gl::GlMethod::gl_flat},
    {"smooth", Method::gouraud, LightingForm::fixed_function, NormalOption::deck_vertex, gl::GlMethod::gl_smooth},
    {"phong", Method::phong, LightingForm::deck_shader, NormalOption::deck_vertex, gl::GlMethod::gl_phong},
};
struct Size {
    int w, h;
};
constexpr Size kSizes[] = {{800, 800}, {1920, 1080}};
constexpr int kCells[] = {40, 400};

std::string size_name(Size s) { return std::to_string(s.w) + "x" + std::to_string(s.h); }

// The deck's scene (camera, light, material of deck_gaussian_scene) at a window size.
const Scene& scene_for(int cells, const MethodCase& m, Size size) {
    static std::map<std::string, std::unique_ptr<Scene>> cache;
    const std::string key = std::to_string(cells) + m.name + size_name(size);
    auto& slot = cache[key];
    if (!slot) {
        Scene s = deck_gaussian_scene(cells, m.normals, m.method);
        s.shading.method = m.method;
        s.shading.lighting = m.form;
        s.viewport.width = size.w;
        s.viewport.height = size.h;
        slot = std::make_unique<Scene>(std::move(s));
    }
    return *slot;
}

// ---- the OpenGL side --------------------------------------------------------------------------

// A HeadlessContext whose read_back() ends with glFinish: it notes the time and skips
// glReadPixels (unless asked to read), so a frame is timed from gl_render's start to glFinish.
class FinishTimedContext final : public gl::HeadlessContext {
public:
    explicit FinishTimedContext(std::unique_ptr<gl::HeadlessContext> inner) : inner_(std::move(inner)) {}
    int width() const override { return inner_->width(); }
    int height() const override { return inner_->height(); }
    bool make_current() override { return inner_->make_current(); }
    Framebuffer read_back() override {
        glFinish();
        finished_ = Clock::now();
        if (read_pixels_) return inner_->read_back();
        return Framebuffer(1, 1, Rgba8{});
    }
    std::string description() const override { return inner_->description(); }

    Clock::time_point finished() const { return finished_; }
    void set_read_pixels(bool on) { read_pixels_ = on; }

private:
    std::unique_ptr<gl::HeadlessContext> inner_;
    Clock::time_point finished_{};
    bool read_pixels_ = false;
};

// One context per window size for the whole process (destroyed in main before exit).
std::map<std::string, std::unique_ptr<FinishTimedContext>> g_contexts;
FinishTimedContext* context_for(Size size) {
    auto& slot = g_contexts[size_name(size)];
    if (!slot) {
        auto c = gl::create_headless_context(size.w, size.h);
        if (!c) {
            std::cerr << "no OpenGL context: " << c.error().reason << "\n";
            return nullptr;
        }
        slot = std::make_unique<FinishTimedContext>(std::move(*c));
    }
    return slot.get();
}

// ---- cases ----------------------------------------------------------------------------------

// Into a reused framebuffer (render_into), as llvmpipe draws into the context's buffers: the
// frame clears it and draws. core-new-fb: render(), which allocates a new one every frame.
void bench_core(benchmark::State& state, const Scene* scene) {
    RenderOptions options;
    options.threads = g_threads;
    Framebuffer fb;
    render_into(fb, *scene, options);
    const double cpu0 = process_cpu_ms();
    for (auto _ : state) {
        render_into(fb, *scene, options);
        benchmark::DoNotOptimize(fb.color.data());
    }
    state.counters["cpu_ms"] = (process_cpu_ms() - cpu0) / double(state.iterations());
}
void bench_core_new_framebuffer(benchmark::State& state, const Scene* scene) {
    RenderOptions options;
    options.threads = g_threads;
    for (auto _ : state) {
        Framebuffer fb = render(*scene, options);
        benchmark::DoNotOptimize(fb.color.data());
    }
}

void bench_traced(benchmark::State& state, const Scene* scene) {
    double bytes = 0, pixels = 0;
    for (auto _ : state) {
        Result<Traced> t = render_traced(*scene);
        if (!t) {
            state.SkipWithError(t.error().reason.c_str());
            break;
        }
        bytes = double(t->recording.bytes());
        pixels = double(t->recording.pixels.size());
        benchmark::DoNotOptimize(t->image.color.data());
    }
    state.counters["B_per_px"] = pixels > 0 ? bytes / pixels : 0.0;
    state.counters["MiB"] = bytes / (1024.0 * 1024.0);
    state.counters["Mpx"] = pixels / 1e6;
}

// A light change from kept fragments (relight_into): two scenes that differ in the light's
// position only, relit in turn into a reused framebuffer, as a light drag does.
void bench_relight(benchmark::State& state, const Scene* scene) {
    RenderOptions options;
    options.threads = g_threads;
    Scene moved[2] = {*scene, *scene};
    moved[1].lights.at(0).position += glm::vec4(0.3f, -0.2f, 0.1f, 0.0f);
    Framebuffer fb;
    KeptFragments kept;
    render_into(fb, *scene, options, nullptr, &kept);
    std::size_t i = 0;
    const double cpu0 = process_cpu_ms();
    for (auto _ : state) {
        if (!relight_into(fb, moved[++i % 2], kept, options)) {
            state.SkipWithError("the kept fragments do not fit the moved light's scene");
            break;
        }
        benchmark::DoNotOptimize(fb.color.data());
    }
    state.counters["cpu_ms"] = (process_cpu_ms() - cpu0) / double(state.iterations());
}

// The same recording into one reused Traced (render_traced_into), as core/ reuses its framebuffer:
// the arrays keep their memory from frame to frame, so no allocation and no page faults.
void bench_traced_reused(benchmark::State& state, const Scene* scene) {
    Traced t;
    if (const Result<bool> done = render_traced_into(t, *scene); !done) {
        state.SkipWithError(done.error().reason.c_str());
        return;
    }
    for (auto _ : state) {
        if (const Result<bool> done = render_traced_into(t, *scene); !done) {
            state.SkipWithError(done.error().reason.c_str());
            break;
        }
        benchmark::DoNotOptimize(t.image.color.data());
    }
}

// A drag of vertex 2 of the deck's triangle: each iteration moves it (move_vertex) and draws
// and records the triangle again into reused memory, what the session's worker does per drag frame.
void bench_drag_vertex(benchmark::State& state) {
    const Scene still = deck_triangle_scene(Method::gouraud);
    Traced t;
    float phase = 0.0f;
    for (auto _ : state) {
        Scene s = still;
        phase += 0.3f;
        if (!move_vertex(s, 0, VertexMove{2, 8.0f + 2.0f * std::sin(phase), 1.5f + std::cos(phase)})) {
            state.SkipWithError("move refused");
            break;
        }
        if (const Result<bool> done = render_traced_into(t, s); !done) {
            state.SkipWithError(done.error().reason.c_str());
            break;
        }
        benchmark::DoNotOptimize(t.image.color.data());
    }
}

void bench_gl(benchmark::State& state, const Scene* scene, gl::GlMethod method, Size size) {
    FinishTimedContext* ctx = context_for(size);
    if (!ctx) {
        state.SkipWithError("no OpenGL context");
        return;
    }
    // Warm-up: llvmpipe compiles its shader variants for this state on the first draw.
    ctx->set_read_pixels(true);
    if (auto warm = gl::gl_render(*ctx, *scene, method); !warm) {
        state.SkipWithError(warm.error().reason.c_str());
        return;
    }
    ctx->set_read_pixels(false);
    const double cpu0 = process_cpu_ms();
    for (auto _ : state) {
        const Clock::time_point start = Clock::now();
        Result<Framebuffer> r = gl::gl_render(*ctx, *scene, method);
        if (!r) {
            state.SkipWithError(r.error().reason.c_str());
            break;
        }
        state.SetIterationTime(std::chrono::duration<double>(ctx->finished() - start).count());
    }
    state.counters["cpu_ms"] = (process_cpu_ms() - cpu0) / double(state.iterations());  // includes glReadPixels-free frames only
}

#ifdef SHADESTEP_BENCH_UI
std::unique_ptr<headless_ui::HeadlessUi> hui;  // destroyed in main, before exit

void bench_ui(benchmark::State& state, ui::Tab tab) {
    if (!hui) {
        auto h = headless_ui::HeadlessUi::create(1280, 800);
        if (!h) {
            state.SkipWithError(h.error().reason.c_str());
            return;
        }
        hui = std::move(*h);
        hui->set_fonts(ui::FontOptions{});
    }
    ui::Session session(headless_ui::gl_reference_renderer());
    if (auto opened = session.open(std::string(SHADESTEP_BENCH_LESSONS) + "/scenes/deck-gaussian-40.json"); !opened) {
        state.SkipWithError(opened.error().reason.c_str());
        return;
    }
    session.wait_idle();
    ui::AppState app;
    app.view.tab = tab;
    ui::WorkspaceCache cache;
    for (int i = 0; i < 3; ++i)  // warm-up: textures uploaded, layout settled
        (void)hui->frame(1280, 800, [&] { (void)ui::Workspace(session, &app, {}, hui->textures(), &cache); });
    // The iteration time is what a window pays per frame: building the UI and drawing it
    // (glFinish included). Reading the pixels back (export only) is reported apart.
    double read_back = 0, with_read_back = 0;
    for (auto _ : state) {
        const Clock::time_point start = Clock::now();
        Result<Framebuffer> f = hui->frame(1280, 800, [&] { (void)ui::Workspace(session, &app, {}, hui->textures(), &cache); });
        if (!f) {
            state.SkipWithError(f.error().reason.c_str());
            break;
        }
        with_read_back += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        read_back += hui->last_read_back_ms();
        state.SetIterationTime(hui->last_frame_ms() * 1e-3);
    }
    const double n = double(std::max<benchmark::IterationCount>(state.iterations(), 1));
    state.counters["read_back_ms"] = read_back / n;
    state.counters["with_read_back_ms"] = with_read_back / n;
}

// A light-direction change on the 400x400 Gaussian until the session shows the new image, as the
// window's UI thread sees it (polling every half millisecond). Between changes the worker goes
// on with the recording of the last one, which the next change cancels (with the preview) or
// waits for (without: the recording keeps, as a drag's did before).
void bench_session_image(benchmark::State& state, bool preview) {
    ui::Session session;
    if (!preview) session.set_preview_min_polygons(~std::size_t(0));
    if (auto opened = session.open(std::string(SHADESTEP_BENCH_LESSONS) + "/scenes/deck-gaussian-400.json"); !opened) {
        state.SkipWithError(opened.error().reason.c_str());
        return;
    }
    session.wait_idle();
    float phase = 0.0f;
    for (auto _ : state) {
        ui::SceneControls c = session.controls();
        phase += 0.3f;
        c.light_position.x = 1.0f + 0.5f * std::sin(phase);
        const Clock::time_point start = Clock::now();
        session.set_controls(c);
        const std::uint64_t wanted = session.generation();
        while (!(session.view().generation == wanted && session.view().image)) {
            session.poll();
            std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
        state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
        if (!session.view().scene_error.empty()) {
            state.SkipWithError(session.view().scene_error.c_str());
            break;
        }
    }
    session.wait_idle();  // the last recording, outside the clock
}

// A drag of vertex 2 of the deck's triangle through the session, as the stage hands it over
// (SceneControls::moved_vertices): from the request to the recording landed by poll().
void bench_session_drag_vertex(benchmark::State& state) {
    ui::Session session;
    if (auto opened = session.open(std::string(SHADESTEP_BENCH_LESSONS) + "/scenes/deck-triangle.json"); !opened) {
        state.SkipWithError(opened.error().reason.c_str());
        return;
    }
    session.wait_idle();
    float phase = 0.0f;
    for (auto _ : state) {
        ui::SceneControls c = session.controls();
        phase += 0.3f;
        c.moved_vertices = {WindowOverride{1, 8.0f + 2.0f * std::sin(phase), 1.5f + std::cos(phase)}};
        const Clock::time_point start = Clock::now();
        session.set_controls(c);
        const std::uint64_t wanted = session.generation();
        while (!(session.view().generation == wanted && session.view().traced)) {
            session.poll();
            std::this_thread::sleep_for(std::chrono::microseconds(100));
        }
        state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
    }
    session.wait_idle();
}

// Lesson 10's step 1 to step 2 (the 40x40 Gaussian to the 400x400 one) as the window does it:
// LessonPlayer::go_to on an idle session (the 40x40's render, reference included, finished), then
// poll() and LessonPlayer::update every half millisecond as the UI thread's frames would. Each
// iteration is a new Session (a window that has not shown the 400x400 yet: no mesh, no memory of
// its size kept). Timed: until the view holds the new scene's image (the iteration time) and
// until it holds its recording (the step's numbers), both from go_to's call; the texture upload
// is not part of it (800x800 RGBA8, the window's own thread: see tests/README.md, "Speed").
// The session's OpenGL reference is llvmpipe in this process (headless_ui::gl_reference_renderer).
const std::string kSwitchFirstImage = "session-switch/g40-to-g400/first-image";
const std::string kSwitchRecording = "session-switch/g40-to-g400/recording";
std::map<std::string, std::vector<double>> g_switch_ms;  // per iteration, into the summary

void bench_session_switch(benchmark::State& state) {
    const std::string lesson = std::string(SHADESTEP_BENCH_LESSONS) + "/10-gaussian-resolution.json";
    for (auto _ : state) {
        auto session = std::make_unique<ui::Session>(headless_ui::gl_reference_renderer());
        session->set_reference_delay(std::chrono::milliseconds(300));  // as the window
        ui::LessonPlayer player;
        ui::ViewState view;
        if (auto opened = player.open(lesson, 0, *session, &view); !opened) {
            state.SkipWithError(opened.error().reason.c_str());
            return;
        }
        session->wait_idle();
        player.update(*session, &view);
        const Clock::time_point start = Clock::now();
        if (!player.go_to(1, *session, &view) || session->controls().mesh_size != 400) {
            state.SkipWithError("lesson 10's step 2 is not the 400x400 Gaussian");
            return;
        }
        const std::uint64_t wanted = session->generation();
        double first_image = -1;
        for (;;) {
            session->poll();
            player.update(*session, &view);
            const ui::Snapshot& v = session->view();
            const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            if (v.generation == wanted && v.image && first_image < 0) first_image = ms;
            if (v.generation == wanted && (v.traced || !v.trace_error.empty() || !v.scene_error.empty())) {
                if (first_image < 0) first_image = ms;
                if (!v.scene_error.empty() || !v.traced) {
                    state.SkipWithError((v.scene_error + v.trace_error).c_str());
                    return;
                }
                g_switch_ms[kSwitchFirstImage].push_back(first_image);
                g_switch_ms[kSwitchRecording].push_back(ms);
                state.SetIterationTime(first_image * 1e-3);
                break;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
        session.reset();  // cancels the remaining images and the reference, outside the clock
    }
}

// The parts of that switch one at a time, on the calling thread, each from nothing as the first
// switch has it: the scene document checked (open_document, UI thread: JSON text and the core's
// reader, no mesh made), the scene made from it (make_scene: JSON text, the reader, the mesh),
// the mesh alone (positions and the deck's normals), the fast path's first image with its kept
// fragments (2 threads, new memory) and the recording into new memory (traced/g400/.../smooth).
enum class SwitchPart { check_doc, scene_from_doc, mesh, preview };
void bench_switch_part(benchmark::State& state, SwitchPart part) {
    Result<nlohmann::json> doc = ui::read_scene_doc(std::string(SHADESTEP_BENCH_LESSONS) + "/scenes/deck-gaussian-400.json");
    if (!doc) {
        state.SkipWithError(doc.error().reason.c_str());
        return;
    }
    const std::string name = "deck-gaussian-400.json";
    const Scene& scene = scene_for(400, kMethods[1], kSizes[0]);
    for (auto _ : state) {
        switch (part) {
            case SwitchPart::check_doc: benchmark::DoNotOptimize(bool(ui::check_scene_doc(*doc, name, SHADESTEP_BENCH_LESSONS))); break;
            case SwitchPart::scene_from_doc: benchmark::DoNotOptimize(ui::scene_from_doc(*doc, name, SHADESTEP_BENCH_LESSONS)->mesh.vertices.data()); break;
            case SwitchPart::mesh: benchmark::DoNotOptimize(make_gaussian(400, NormalOption::deck_vertex).vertices.data()); break;
            case SwitchPart::preview: {
                RenderOptions options;
                options.threads = 2;
                Framebuffer fb;
                KeptFragments kept;
                render_into(fb, scene, options, nullptr, &kept);
                benchmark::DoNotOptimize(fb.color.data());
                break;
            }
        }
    }
}
#endif

// OpenGL drawing a mesh it has not seen, from scratch: the 400x400 Gaussian made (positions,
// the deck's normals) and drawn by gl_render (immediate mode: every vertex sent to llvmpipe) up
// to glFinish, as a GL program switching to that mesh would. Beside session-switch/g40-to-g400.
void bench_gl_new_mesh(benchmark::State& state, const MethodCase* m, Size size) {
    FinishTimedContext* ctx = context_for(size);
    if (!ctx) {
        state.SkipWithError("no OpenGL context");
        return;
    }
    Scene scene = scene_for(400, *m, size);
    ctx->set_read_pixels(true);
    if (auto warm = gl::gl_render(*ctx, scene, m->gl); !warm) {  // llvmpipe's shader variants
        state.SkipWithError(warm.error().reason.c_str());
        return;
    }
    ctx->set_read_pixels(false);
    for (auto _ : state) {
        scene.mesh = Mesh{};
        const Clock::time_point start = Clock::now();
        scene.mesh = make_gaussian(400, m->normals);
        Result<Framebuffer> r = gl::gl_render(*ctx, scene, m->gl);
        if (!r) {
            state.SkipWithError(r.error().reason.c_str());
            break;
        }
        state.SetIterationTime(std::chrono::duration<double>(ctx->finished() - start).count());
    }
}

// ---- the summary ------------------------------------------------------------------------------

// Every iteration run's time per name; the median over repetitions goes into the table.
struct Sample {
    std::vector<double> ms, cpu_ms;
    std::map<std::string, double> counters;
};
std::map<std::string, Sample> g_samples;

class CollectingReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs) {
            if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
            Sample& s = g_samples[r.run_name.function_name];
            s.ms.push_back(r.GetAdjustedRealTime() * to_ms(r.time_unit));
            if (auto c = r.counters.find("cpu_ms"); c != r.counters.end()) s.cpu_ms.push_back(c->second.value);
            for (const auto& [k, c] : r.counters) s.counters[k] = c.value;
        }
    }

private:
    static double to_ms(benchmark::TimeUnit u) {
        switch (u) {
            case benchmark::kNanosecond: return 1e-6;
            case benchmark::kMicrosecond: return 1e-3;
            case benchmark::kMillisecond: return 1.0;
            case benchmark::kSecond: return 1e3;
        }
        return 1.0;
    }
};

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// name -> median wall ms, bytes per pixel, median process CPU ms; TSV "name\tms\tB_per_px\tcpu_ms".
struct Entry {
    double ms = 0, bytes_per_px = 0, cpu_ms = 0;
};
using Table = std::map<std::string, Entry>;

void write_summary(const std::string& file, const Table& t) {
    std::ofstream out(file);
    for (const auto& [name, v] : t) out << name << '\t' << v.ms << '\t' << v.bytes_per_px << '\t' << v.cpu_ms << '\n';
}
bool read_summary(const std::string& file, Table* t) {
    std::ifstream in(file);
    if (!in) return false;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string name;
        Entry e;
        if (std::getline(ls, name, '\t') && ls >> e.ms >> e.bytes_per_px >> e.cpu_ms) (*t)[name] = e;
    }
    return true;
}

std::string fmt(double v, const char* f = "%.2f") {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// Lesson 10's switch to the 400x400 Gaussian, its parts, and OpenGL's frame of that scene
// (the mesh kept, and made anew: gl-new-mesh) in the same run.
void print_switch(const Table& t) {
    std::vector<int> threads;  // the llvmpipe thread counts this run has
    for (int n = 1; n <= 64; ++n)
        if (t.count("gl-new-mesh/t" + std::to_string(n) + "/g400/800x800/smooth")) threads.push_back(n);
    bool any = false;
    for (const auto& [k, v] : t) {
        if (k.rfind("session-switch/", 0) != 0 && k.rfind("switch-part/", 0) != 0) continue;
        if (!any) {
            std::cout << "\n| the 40x40 to 400x400 switch (lesson 10) | ms |";
            for (int n : threads) std::cout << " llvmpipe " << n << "t new mesh ms | ratio " << n << "t | llvmpipe " << n << "t frame ms | ratio " << n << "t |";
            std::cout << "\n|---|---:|";
            for (std::size_t i = 0; i < threads.size(); ++i) std::cout << "---:|---:|---:|---:|";
            std::cout << "\n";
        }
        any = true;
        std::cout << "| " << k << " | " << fmt(v.ms) << " |";
        for (int n : threads) {
            const std::string tail = "/t" + std::to_string(n) + "/g400/800x800/smooth";
            for (const std::string& g : {"gl-new-mesh" + tail, "gl" + tail}) {
                auto it = t.find(g);
                const double ms = it == t.end() ? 0.0 : it->second.ms;
                std::cout << ' ' << (ms > 0 ? fmt(ms) : "-") << " | " << (ms > 0 ? fmt(v.ms / ms, "%.2fx") : "-") << " |";
            }
        }
        std::cout << "\n";
    }
}

// Markdown: one row per scene, size and method; columns per thread count present. `cpu`: the
// process CPU time instead of wall-clock time.
void print_table(const Table& t, bool cpu) {
    auto get = [&](const std::string& k) -> const Entry* {
        auto it = t.find(k);
        return it == t.end() ? nullptr : &it->second;
    };
    auto val = [&](const Entry* e) { return cpu ? e->cpu_ms : e->ms; };
    std::vector<int> threads;
    for (int n = 1; n <= 64; ++n)
        for (const auto& [k, v] : t)
            if (k.rfind("core/t" + std::to_string(n) + "/", 0) == 0) {
                threads.push_back(n);
                break;
            }
    const char* unit = cpu ? "CPU ms" : "ms";
    std::cout << "\n| scene | window | method |";
    for (int n : threads)
        std::cout << " core " << n << "t " << unit << " | llvmpipe " << n << "t " << unit << " | core/llvmpipe " << n << "t |";
    if (!cpu)
        std::cout << " recording ms | recording/fast 1t | reused recording ms | reused/fast 1t | bytes per traced pixel |";
    std::cout << "\n|---|---|---|";
    for (std::size_t i = 0; i < threads.size(); ++i) std::cout << "---:|---:|---:|";
    if (!cpu) std::cout << "---:|---:|---:|---:|---:|";
    std::cout << "\n";
    for (int cells : kCells)
        for (Size size : kSizes)
            for (const MethodCase& m : kMethods) {
                const std::string tail = "/g" + std::to_string(cells) + "/" + size_name(size) + "/" + m.name;
                bool any = false;
                for (int n : threads) any = any || get("core/t" + std::to_string(n) + tail);
                if (!any) continue;
                std::cout << "| Gaussian " << cells << "x" << cells << " | " << size_name(size) << " | " << m.name << " |";
                for (int n : threads) {
                    const Entry* c = get("core/t" + std::to_string(n) + tail);
                    const Entry* g = get("gl/t" + std::to_string(n) + tail);
                    std::cout << ' ' << (c ? fmt(val(c)) : "-") << " | " << (g ? fmt(val(g)) : "-") << " | "
                              << (c && g && val(g) > 0 ? fmt(val(c) / val(g), "%.2fx") : "-") << " |";
                }
                if (!cpu) {
                    const Entry* r = get("traced" + tail);
                    const Entry* rr = get("traced-reused" + tail);
                    const Entry* c1 = get("core/t1" + tail);
                    std::cout << ' ' << (r ? fmt(r->ms) : "-") << " | "
                              << (r && c1 && c1->ms > 0 ? fmt(r->ms / c1->ms, "%.2fx") : "-") << " | "
                              << (rr ? fmt(rr->ms) : "-") << " | "
                              << (rr && c1 && c1->ms > 0 ? fmt(rr->ms / c1->ms, "%.2fx") : "-") << " | "
                              << (r ? fmt(r->bytes_per_px, "%.1f") : "-") << " |";
                }
                std::cout << "\n";
            }
    if (cpu) return;
    bool other = false;
    for (const auto& [k, v] : t)
        if (k.rfind("gl-program/", 0) == 0 || k.rfind("ui/", 0) == 0 || k.rfind("core-new-fb/", 0) == 0) {
            if (!other) std::cout << "\n| other case | ms |\n|---|---:|\n";
            other = true;
            std::cout << "| " << k << " | " << fmt(v.ms) << " |\n";
        }
    // A light change relit from kept fragments, against llvmpipe's frame of the same scene.
    bool relit = false;
    for (const auto& [k, v] : t) {
        if (k.rfind("relight/", 0) != 0) continue;
        if (!relit) std::cout << "\n| light change relit from kept fragments | ms | llvmpipe frame ms | relight/llvmpipe |\n|---|---:|---:|---:|\n";
        relit = true;
        const Entry* g = get("gl/" + k.substr(std::string("relight/").size()));
        std::cout << "| " << k << " | " << fmt(v.ms) << " | " << (g ? fmt(g->ms) : "-") << " | "
                  << (g && g->ms > 0 ? fmt(v.ms / g->ms, "%.2fx") : "-") << " |\n";
    }
    // A light change until the image is ready, against llvmpipe's frame of the same scene.
    bool session = false;
    for (const auto& [k, v] : t) {
        if (k.rfind("session-image", 0) != 0) continue;
        if (!session) {
            std::cout << "\n| light change on the 400x400 Gaussian until the image is ready | ms |";
            for (int n : threads) std::cout << " llvmpipe " << n << "t frame ms | ratio " << n << "t |";
            std::cout << "\n|---|---:|";
            for (std::size_t i = 0; i < threads.size(); ++i) std::cout << "---:|---:|";
            std::cout << "\n";
        }
        session = true;
        std::cout << "| " << k << " | " << fmt(v.ms) << " |";
        for (int n : threads) {
            const Entry* g = get("gl/t" + std::to_string(n) + "/g400/800x800/smooth");
            std::cout << ' ' << (g ? fmt(g->ms) : "-") << " | " << (g && g->ms > 0 ? fmt(v.ms / g->ms, "%.2fx") : "-") << " |";
        }
        std::cout << "\n";
    }
    print_switch(t);
    std::cout << std::flush;
}
void print_tables(const Table& t) {
    std::cout << "\nWall-clock time per frame (medians over repetitions):\n";
    print_table(t, false);
    std::cout << "\nProcess CPU time per frame (all threads; medians):\n";
    print_table(t, true);
}

void register_cases() {
    const std::string t = std::string("t").append(std::to_string(g_threads));
    benchmark::RegisterBenchmark("drag-vertex/deck-triangle", bench_drag_vertex)->Unit(benchmark::kMicrosecond);
    for (int cells : kCells)
        for (Size size : kSizes)
            for (const MethodCase& m : kMethods) {
                const Scene* scene = &scene_for(cells, m, size);
                const std::string tail = "/g" + std::to_string(cells) + "/" + size_name(size) + "/" + m.name;
                benchmark::RegisterBenchmark(("core/" + t + tail).c_str(), bench_core, scene)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
                benchmark::RegisterBenchmark(("relight/" + t + tail).c_str(), bench_relight, scene)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
                if (g_threads == 1) {
                    benchmark::RegisterBenchmark(("traced" + tail).c_str(), bench_traced, scene)
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime();
                    benchmark::RegisterBenchmark(("traced-reused" + tail).c_str(), bench_traced_reused, scene)
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime();
                }
                benchmark::RegisterBenchmark(("gl/" + t + tail).c_str(), bench_gl, scene, m.gl, size)
                    ->Unit(benchmark::kMillisecond)
                    ->UseManualTime();
            }
    for (int cells : kCells)
        benchmark::RegisterBenchmark(("core-new-fb/" + t + "/g" + std::to_string(cells) + "/1920x1080/flat").c_str(),
                                     bench_core_new_framebuffer, &scene_for(cells, kMethods[0], kSizes[1]))
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    // The Phong frame's program build alone: the same draw of an empty mesh.
    static Scene empty = [] {
        Scene s = scene_for(40, kMethods[2], kSizes[0]);
        s.mesh = Mesh{};
        return s;
    }();
    benchmark::RegisterBenchmark(("gl-program/" + t + "/800x800/phong-empty-mesh").c_str(), bench_gl, &empty,
                                 gl::GlMethod::gl_phong, kSizes[0])
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
#ifdef SHADESTEP_BENCH_UI
    benchmark::RegisterBenchmark(("ui/" + t + "/g40/1280x800/step-tab").c_str(), bench_ui, ui::Tab::step)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
    benchmark::RegisterBenchmark(("ui/" + t + "/g40/1280x800/compare-tab").c_str(), bench_ui, ui::Tab::compare)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
    benchmark::RegisterBenchmark(("ui/" + t + "/g40/1280x800/mach-tab").c_str(), bench_ui, ui::Tab::mach)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
    // The session's preview renders with up to 2 threads whatever --threads says (as in the window).
    if (g_threads == 1) {
        benchmark::RegisterBenchmark("session-image/g400/800x800/smooth", bench_session_image, true)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(10);
        benchmark::RegisterBenchmark("session-image-with-recording/g400/800x800/smooth", bench_session_image, false)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(4);
        benchmark::RegisterBenchmark("drag-vertex/session/deck-triangle", bench_session_drag_vertex)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(200);
        benchmark::RegisterBenchmark("session-switch/g40-to-g400", bench_session_switch)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(5);
        const std::pair<const char*, SwitchPart> parts[] = {{"check-scene-doc", SwitchPart::check_doc},
                                                            {"scene-from-doc", SwitchPart::scene_from_doc},
                                                            {"mesh", SwitchPart::mesh},
                                                            {"preview-2t-new-memory", SwitchPart::preview}};
        for (const auto& [name, part] : parts)
            benchmark::RegisterBenchmark((std::string("switch-part/g400/") + name).c_str(), bench_switch_part, part)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
    }
#endif
    benchmark::RegisterBenchmark(("gl-new-mesh/" + t + "/g400/800x800/smooth").c_str(), bench_gl_new_mesh, &kMethods[1], kSizes[0])
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
}

}  // namespace

int main(int argc, char** argv) {
    std::string summary_file;
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--merge") {
            Table t;
            for (int k = i + 1; k < argc; ++k)
                if (!read_summary(argv[k], &t)) {
                    std::cerr << "cannot read " << argv[k] << "\n";
                    return 2;
                }
            print_tables(t);
            return 0;
        }
        if (a.rfind("--threads=", 0) == 0) {
            g_threads = std::atoi(a.c_str() + 10);
            if (g_threads < 1) {
                std::cerr << "--threads must be at least 1\n";
                return 2;
            }
        } else if (a.rfind("--summary=", 0) == 0) {
            summary_file = a.substr(10);
        } else {
            rest.push_back(argv[i]);
        }
    }
    // Before the first context: llvmpipe reads it once.
    setenv("LP_NUM_THREADS", std::to_string(g_threads).c_str(), 1);

    int rest_argc = int(rest.size());
    benchmark::Initialize(&rest_argc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 2;
    register_cases();
    CollectingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    g_contexts.clear();  // before exit(): Mesa tears itself down in its own exit handlers
#ifdef SHADESTEP_BENCH_UI
    hui.reset();
#endif

    Table t;
    for (const auto& [name, s] : g_samples) {
        Entry e;
        e.ms = median(s.ms);
        e.cpu_ms = median(s.cpu_ms);
        if (auto it = s.counters.find("B_per_px"); it != s.counters.end()) e.bytes_per_px = it->second;
        t[name] = e;
    }
#ifdef SHADESTEP_BENCH_UI
    for (const auto& [name, ms] : g_switch_ms) t[name].ms = median(ms);
#endif
    std::cout << "\nLP_NUM_THREADS=" << g_threads << ", core threads=" << g_threads << ":\n";
    print_tables(t);
    if (!summary_file.empty()) write_summary(summary_file, t);
    return 0;
}
