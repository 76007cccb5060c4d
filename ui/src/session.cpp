#include "shadestep/ui/session.hpp"

#include "shadestep/compare.hpp"

#include <algorithm>
#include <thread>
#include <utility>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace shadestep::ui {

namespace {
// Recordings above this are dropped after use rather than kept for the next render.
constexpr std::size_t kMaxSpareRecordingBytes = std::size_t(96) << 20;
void compare_with_reference(Snapshot& s, const Scene& scene);
}  // namespace

Session::Session(ReferenceRenderer reference, SessionThreading threading)
    : reference_(std::move(reference)), threading_(threading) {
    if (threading_ == SessionThreading::worker) thread_ = std::thread([this] { worker_loop(); });
}

Session::~Session() {
    if (threading_ == SessionThreading::on_poll) return;  // no thread; the job is dropped
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
        if (active_) active_->cancel = true;
    }
    wake_.notify_all();
    thread_.join();
}

Result<bool> Session::open(const std::filesystem::path& path) {
    Result<nlohmann::json> doc = read_scene_doc(path);
    if (!doc) return doc.error();
    return open_document(*doc, path.string(), path.parent_path());
}

Result<bool> Session::open_document(const nlohmann::json& doc, const std::string& name, const std::filesystem::path& base_dir) {
    if (!doc.is_object()) return InputError{name, "", "the scene is not a JSON object"};
    // Validate with the core's reader before replacing anything. The worker makes the scene: a
    // generated mesh (the 400x400 Gaussian's 320,000 triangles) is not made on the UI thread.
    Result<bool> valid = check_scene_doc(doc, name, base_dir);
    if (!valid) return valid.error();
    path_ = name;
    base_dir_ = base_dir;
    file_doc_ = doc;
    controls_ = read_controls(file_doc_);
    doc_ = apply_controls(file_doc_, controls_);
    view_ = Snapshot{};
    request();
    return true;
}

void Session::set_controls(const SceneControls& controls) {
    if (controls == controls_) return;
    controls_ = controls;
    doc_ = apply_controls(file_doc_, controls_);
    request();
}

void Session::request() {
    Request r;
    r.generation = ++generation_;
    r.doc = doc_;
    r.controls = controls_;
    r.file = path_;
    r.base_dir = base_dir_;
    {
        std::lock_guard lock(mutex_);
        // A render of the same mesh finishes the stage that keeps first (so a drag shows results
        // while it goes on; the later stages are skipped for the newest request): the scene, the
        // preview image, or the recording of a scene that has no preview. A different mesh (size,
        // normals) or any other stage (a large scene's recording) is cancelled at once.
        const bool same_mesh = active_controls_.mesh_size == r.controls.mesh_size && active_controls_.normals == r.controls.normals;
        if (active_ && !(stage_keeps_ && same_mesh)) active_->cancel = true;
        pending_ = std::move(r);
    }
    wake_.notify_all();
}

void Session::worker_loop() {
#if defined(__linux__)
    // Renders yield to the UI thread: on a busy machine a frame still comes in time.
    setpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)), 10);
#endif
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return quit_ || pending_.has_value(); });
        if (quit_) return;
        Request r = std::move(*pending_);
        pending_.reset();
        running_ = true;
        auto control = std::make_shared<RenderControl>();
        active_ = control;
        active_controls_ = r.controls;
        stage_index_ = 0;
        stage_order_ = 0;
        stage_keeps_ = true;  // the scene's stage (make_scene)
        lock.unlock();
        run(r, *control);
        lock.lock();
        active_.reset();
        running_ = false;
        if (!pending_) idle_.notify_all();
    }
}

void Session::publish(const Snapshot& snapshot) {
    std::lock_guard lock(mutex_);
    published_ = snapshot;
}

namespace {
// The progress bar's stages: the scene, the preview image, the recording, the three images, the reference.
constexpr int kStageCount = 7;
constexpr int kOrderScene = 0, kOrderPreview = 1, kOrderRecording = 2, kOrderImages = 3, kOrderReference = 6;
// The UI's words for a stage (RenderStatus::stage_index).
constexpr int kIndexScene = 0, kIndexRecording = 1, kIndexImage = 2, kIndexReference = 4;

std::size_t compare_index(Method m) {
    for (std::size_t i = 0; i < kCompareMethods.size(); ++i)
        if (kCompareMethods[i] == m) return i;
    return kCompareMethods.size();
}
// The preview's threads: both cores of a small machine, the UI thread still runs first (nice).
int preview_threads() { return int(std::clamp(std::thread::hardware_concurrency(), 1u, 2u)); }
// A scene's mesh depends on its "mesh" key alone; an OBJ's file is read again each time (it may
// have changed on disk).
bool mesh_reusable(const nlohmann::json& mesh) {
    return mesh.is_object() && !(mesh.contains("type") && mesh["type"] == "obj");
}
}  // namespace

void Session::set_stage(int index, int order, std::string name, Method method, bool keeps) {
    std::lock_guard lock(mutex_);
    stage_index_ = index;
    stage_order_ = order;
    stage_count_ = kStageCount;
    stage_name_ = std::move(name);
    stage_method_ = method;
    stage_keeps_ = keeps;
    if (active_) active_->polygons_done = 0;
}

Snapshot Session::start_snapshot(const Request& r) {
    // Start from what is on screen, so the UI keeps showing the last images until new ones land.
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = published_ ? *published_ : working_;
    }
    s.generation = r.generation;
    s.controls = r.controls;
    s.complete = false;
    s.scene_error.clear();
    s.scene_problem = InputError{};
    return s;
}

std::shared_ptr<const Scene> Session::make_scene(const Request& r, Snapshot* s) {
    // Kept for the same mesh: under load a scene read longer than a frame would otherwise be
    // cancelled by every frame of a drag, and no image would ever land.
    set_stage(kIndexScene, kOrderScene, "reading the scene", r.controls.method, true);
    const nlohmann::json* mesh = r.doc.contains("mesh") ? &r.doc["mesh"] : nullptr;
    Result<Scene> scene = InputError{};
    const bool reuse = cached_scene_ && mesh != nullptr && mesh_reusable(*mesh) && *mesh == cached_mesh_ && r.base_dir == cached_base_dir_;
    mesh_reused_ = reuse;
    if (reuse) {
        // The same mesh key: everything else is read again, the mesh is the one made last time.
        nlohmann::json without_mesh = r.doc;
        without_mesh["mesh"] = nlohmann::json{{"type", "deck-triangle"}};
        scene = scene_from_doc(without_mesh, r.file.string(), r.base_dir);
        if (scene) scene->mesh = cached_scene_->mesh;
    } else {
        scene = scene_from_doc(r.doc, r.file.string(), r.base_dir);
    }
    if (scene) scene->window_overrides = r.controls.moved_vertices;  // dragged on the stage
    if (!scene) {
        s->scene_error = scene.error().message();
        s->scene_problem = scene.error();
        s->recording_pending = false;  // nothing is being recorded for these controls
        s->complete = true;
        publish(*s);
        return nullptr;
    }
    auto made = std::make_shared<const Scene>(std::move(*scene));
    s->scene = made;
    if (mesh != nullptr && mesh_reusable(*mesh)) {
        cached_mesh_ = *mesh;
        cached_base_dir_ = r.base_dir;
        cached_scene_ = made;
    } else {
        cached_scene_.reset();
    }
    {
        std::lock_guard lock(mutex_);
        active_polygons_ = std::max<std::size_t>(1, made->mesh.polygons.size());
    }
    return made;
}

void Session::land_recording(Snapshot* s, const std::shared_ptr<Traced>& target, const Result<bool>& recorded) {
    // A recording too large to keep as a spare is not kept (the 400x400 Gaussian's is hundreds of MiB).
    if (!recorded || target->recording.bytes() > kMaxSpareRecordingBytes) traced_pool_.forget(target);
    s->recording_pending = false;
    if (recorded) {
        s->traced = target;
        s->trace_error.clear();
        s->trace_problem = InputError{};
        // The preview, when there was one, is this image bit for bit: it stays (no new upload).
        if (!s->image) s->image = std::shared_ptr<const Framebuffer>(s->traced, &s->traced->image);
    } else {
        s->traced.reset();
        s->trace_error = recorded.error().message();
        s->trace_problem = recorded.error();
    }
}

void Session::land_reference(Snapshot* s, const Request& r, const Scene& scene) {
    if (reference_) {
        s->reference = reference_(r.doc, scene, r.base_dir);
        compare_with_reference(*s, scene);
    } else {
        s->reference = ReferenceImage{nullptr, "", "this app has no OpenGL reference renderer"};
        s->reference_renderer = false;
    }
}

void Session::keep_fragments(const Scene& scene, RenderControl& control) {
    if (kept_.fit(scene)) return;  // the preview kept them (or relit from them)
    // The preview's image again (bit for bit), its fragments kept, so that a light change
    // relights them. Not shown: the image on screen is already this one.
    const Method m = scene.shading.method;  // its slot among the images, which render_images skips
    set_stage(kIndexImage, kOrderImages + int(std::min(compare_index(m), kCompareMethods.size() - 1)), std::string(method_label(m)) + " image", m, false);
    RenderOptions options;
    options.threads = preview_threads();
    render_into(kept_image_, scene, options, &control, &kept_);
}

void Session::render_images(Snapshot* s, const Request& r, const Scene& scene, RenderControl& control) {
    for (std::size_t i = 0; i < kCompareMethods.size(); ++i) {
        const Method m = kCompareMethods[i];
        if (s->image && m == r.controls.method) {
            s->images[i] = s->image;
            continue;
        }
        set_stage(kIndexImage, kOrderImages + int(i), std::string(method_label(m)) + " image", m, false);
        Scene variant = scene;
        variant.shading.method = m;
        const std::shared_ptr<Framebuffer> image = image_pool_.take();
        render_into(*image, variant, RenderOptions{}, &control);
        if (control.cancel) return;
        s->images[i] = image;
        publish(*s);
    }
}

void Session::run(const Request& r, RenderControl& control) {
    Snapshot s = start_snapshot(r);
    const std::shared_ptr<const Scene> scene = make_scene(r, &s);
    if (!scene || control.cancel) return;
    const Method method = r.controls.method;
    // The old recording and image let go (the UI keeps its own copy until the new ones land).
    s.traced.reset();
    s.image.reset();
    const bool preview = wants_preview(*scene);
    s.image_relit = false;
    if (!preview) kept_ = KeptFragments{};  // a small scene's image comes with its recording
    if (preview) {
        // The fast path's image first: shown while the recording is made.
        set_stage(kIndexImage, kOrderPreview, std::string(method_label(method)) + " image", method, true);
        const std::shared_ptr<Framebuffer> image = image_pool_.take();
        RenderOptions options;
        options.threads = preview_threads();
        // A light drag moves no polygon: the kept fragments lit again (the same image bit for
        // bit); otherwise the polygons are drawn, their fragments kept for the next change. A
        // new mesh (another scene, another size) is drawn without them first: keeping a fragment
        // per pixel in new memory takes several times the frame (the bench's switch-part cases);
        // they are kept after its recording (keep_fragments).
        s.image_relit = relight_into(*image, *scene, kept_, options);
        if (!s.image_relit) render_into(*image, *scene, options, &control, mesh_reused_ ? &kept_ : nullptr);
        if (control.cancel) return;
        s.image = image;
        s.recording_pending = true;
        if (const std::size_t i = compare_index(method); i < kCompareMethods.size()) s.images[i] = image;
        publish(s);
        std::lock_guard lock(mutex_);
        if (pending_) return;  // a newer request (the drag goes on): its image next, the recording later
    }

    set_stage(kIndexRecording, kOrderRecording, std::string("recording ") + method_label(method), method, !preview);
    // Into a recording nobody holds any more.
    const std::shared_ptr<Traced> target = traced_pool_.take();
    const Result<bool> recorded = render_traced_into(*target, *scene, TraceFilter{}, &control);
    if (control.cancel) {
        traced_pool_.forget(target);
        return;
    }
    land_recording(&s, target, recorded);
    publish(s);
    {
        // A newer request is waiting: it supersedes the remaining stages of this one.
        std::lock_guard lock(mutex_);
        if (pending_) return;
    }
    if (preview) keep_fragments(*scene, control);
    if (control.cancel) return;
    render_images(&s, r, *scene, control);
    if (control.cancel) return;

    if (reference_) {
        set_stage(kIndexReference, kOrderReference, "OpenGL reference", method, false);
        if (reference_delay_.count() > 0) {
            // A newer request within the delay (a drag going on) supersedes this reference.
            std::unique_lock lock(mutex_);
            if (wake_.wait_for(lock, reference_delay_, [&] { return quit_ || pending_.has_value(); })) return;
        }
    }
    land_reference(&s, r, *scene);
    if (control.cancel) return;
    s.complete = true;
    publish(s);
    std::lock_guard lock(mutex_);
    working_ = s;
}

namespace {
// The comparison of the core's image with OpenGL's (640,000 pixels for the deck's Gaussian),
// computed where the render runs (the worker), not on the UI thread.
void compare_with_reference(Snapshot& s, const Scene& scene) {
    s.diff.reset();
    s.diff_summary.clear();
    s.diff_stats.reset();
    const Framebuffer* ref = s.reference.image.get();
    const Framebuffer* core = s.image ? s.image.get() : s.traced ? &s.traced->image : nullptr;
    if (ref != nullptr && core != nullptr) {
        if (core->width == ref->width && core->height == ref->height) {
            CompareOptions opt;
            opt.compare_alpha = false;
            s.diff = std::make_shared<const Framebuffer>(diff_heat_map(*core, *ref, opt));
            s.diff_stats = compare_images(*core, *ref, to_rgba8(scene.clear_color), opt);
            s.diff_summary = s.diff_stats->summary();
        } else {
            s.diff_summary = "OpenGL's image is " + std::to_string(ref->width) + "x" + std::to_string(ref->height) + ", the core's " +
                             std::to_string(core->width) + "x" + std::to_string(core->height) + ": no diff";
        }
    }
}
}  // namespace

// --- on_poll: the same stages as run(), a slice at a time on the calling thread --------------------

struct Session::InlineJob {
    enum class Stage { scene, preview, recording, keep, images, reference };
    Request request;
    Snapshot s;
    Stage stage = Stage::scene;
    std::size_t next_image = 0;  // images: the next of kCompareMethods to draw
    std::shared_ptr<const Scene> scene;
    std::shared_ptr<Traced> traced;
    std::shared_ptr<Framebuffer> image;  // the preview or an image stage's target
    std::optional<Scene> variant;        // an image stage's scene (its method), drawn by `render`
    std::optional<SlicedRender> render;
};

void Session::inline_finish_job() {
    // A recording left half made is not kept as a spare (as the worker's cancelled one).
    if (inline_job_ && inline_job_->traced) traced_pool_.forget(inline_job_->traced);
    inline_job_.reset();
    running_ = false;
}

// A newer request replaces the job, except while a stage that keeps (the preview image; the
// recording when there is none) works on the same mesh: that stage finishes first, as the
// worker's does. True when a job is there to run.
bool Session::take_inline_request() {
    if (pending_) {
        const SceneControls& next = pending_->controls;
        const bool keep = inline_job_ && stage_keeps_ && inline_job_->request.controls.mesh_size == next.mesh_size &&
                          inline_job_->request.controls.normals == next.normals;
        if (!keep) {
            inline_finish_job();
            inline_job_ = std::make_unique<InlineJob>();
            inline_job_->request = std::move(*pending_);
            pending_.reset();
            running_ = true;
            active_controls_ = inline_job_->request.controls;
            inline_job_->s = start_snapshot(inline_job_->request);
        }
    }
    return inline_job_ != nullptr;
}

// The scene (a generated mesh is made whole: it cannot be cut), then the preview or the recording.
void Session::inline_scene(InlineJob& job) {
    job.scene = make_scene(job.request, &job.s);
    if (!job.scene) {
        inline_finish_job();
        return;
    }
    job.s.traced.reset();
    job.s.image.reset();
    const Method method = job.request.controls.method;
    job.s.image_relit = false;
    if (wants_preview(*job.scene)) {
        set_stage(kIndexImage, kOrderPreview, std::string(method_label(method)) + " image", method, true);
        job.image = image_pool_.take();
        job.stage = InlineJob::Stage::preview;
        // A light change relights the kept fragments at once (as run() does); otherwise the
        // polygons are drawn in slices, keeping their fragments for the next change. A new mesh
        // is drawn without them first (a fragment per pixel in new memory, 30 MiB at 800x800,
        // costs more than the image itself): they are kept after its recording (Stage::keep).
        // (The render is made by the next slice: inline_start_render.)
        if (relight_into(*job.image, *job.scene, kept_)) {
            job.s.image_relit = true;
            inline_stage_done(job);
        }
        return;
    }
    kept_ = KeptFragments{};
    set_stage(kIndexRecording, kOrderRecording, std::string("recording ") + method_label(method), method, true);
    job.traced = traced_pool_.take();
    job.render.emplace(*job.traced, *job.scene, TraceFilter{});
    job.stage = InlineJob::Stage::recording;
}

// The render of the job's stage just finished: into the snapshot, and the next stage.
void Session::inline_stage_done(InlineJob& job) {
    Snapshot& snap = job.s;
    const Method method = job.request.controls.method;
    if (job.stage == InlineJob::Stage::preview) {
        job.render.reset();
        snap.image = job.image;
        snap.recording_pending = true;
        if (const std::size_t i = compare_index(method); i < kCompareMethods.size()) snap.images[i] = job.image;
        job.image.reset();
        publish(snap);
        set_stage(kIndexRecording, kOrderRecording, std::string("recording ") + method_label(method), method, false);
        job.stage = InlineJob::Stage::recording;  // its render made by the next slice
        return;
    }
    if (job.stage == InlineJob::Stage::recording) {
        const Result<bool> recorded = job.render->result();
        job.render.reset();
        land_recording(&snap, job.traced, recorded);
        job.traced.reset();
        publish(snap);
        if (pending_) {  // a newer request supersedes the remaining stages
            inline_finish_job();
            return;
        }
        job.next_image = 0;
        job.stage = InlineJob::Stage::images;
        if (snap.image && wants_preview(*job.scene) && !kept_.fit(*job.scene)) {
            // The preview's image again (bit for bit), its fragments kept so that a light change
            // relights them (as keep_fragments). Not shown: the image on screen is this one.
            const std::size_t i = std::min(compare_index(method), kCompareMethods.size() - 1);
            set_stage(kIndexImage, kOrderImages + int(i), std::string(method_label(method)) + " image", method, false);
            job.stage = InlineJob::Stage::keep;
        }
        return;
    }
    if (job.stage == InlineJob::Stage::keep) {
        job.render.reset();
        job.stage = InlineJob::Stage::images;
        return;
    }
    // An image just finished.
    snap.images[job.next_image] = job.image;
    job.render.reset();
    job.image.reset();
    job.variant.reset();
    publish(snap);
    ++job.next_image;
}

// The render of the job's stage, made in the slice after the one that landed the last result
// (making one prepares the scene's geometry again: for the 400x400 Gaussian more than a frame), so
// that result is shown first.
void Session::inline_start_render(InlineJob& job) {
    switch (job.stage) {
        case InlineJob::Stage::preview:
            if (mesh_reused_) job.render.emplace(*job.image, *job.scene, &kept_);
            else job.render.emplace(*job.image, *job.scene);
            return;
        case InlineJob::Stage::recording:
            job.traced = traced_pool_.take();
            job.render.emplace(*job.traced, *job.scene, TraceFilter{});
            return;
        case InlineJob::Stage::keep: job.render.emplace(kept_image_, *job.scene, &kept_); return;
        case InlineJob::Stage::images: inline_next_render(job); return;
        case InlineJob::Stage::scene:
        case InlineJob::Stage::reference: return;
    }
}

// The next image to draw (the current method's is the preview's or the recording's), or the
// reference once all three are there.
void Session::inline_next_render(InlineJob& job) {
    Snapshot& snap = job.s;
    const Request& r = job.request;
    while (job.next_image < kCompareMethods.size()) {
        const std::size_t i = job.next_image;
        const Method m = kCompareMethods[i];
        if (snap.image && m == r.controls.method) {
            snap.images[i] = snap.image;
            ++job.next_image;
            continue;
        }
        set_stage(kIndexImage, kOrderImages + int(i), std::string(method_label(m)) + " image", m, false);
        job.variant.emplace(*job.scene);
        job.variant->shading.method = m;
        job.image = image_pool_.take();
        job.render.emplace(*job.image, *job.variant);
        return;
    }
    // The reference (an app that has one: drawn whole), then the snapshot is complete.
    if (reference_) set_stage(kIndexReference, kOrderReference, "OpenGL reference", r.controls.method, false);
    land_reference(&snap, r, *job.scene);
    snap.complete = true;
    publish(snap);
    working_ = snap;
    inline_finish_job();
}

void Session::run_inline(std::chrono::steady_clock::time_point deadline) {
    constexpr std::size_t kSlicePolygons = 256;  // polygons between looks at the clock
    do {
        if (!take_inline_request()) return;
        InlineJob& job = *inline_job_;
        if (job.stage == InlineJob::Stage::scene) inline_scene(job);
        else if (!job.render) inline_start_render(job);
        else if (job.render->advance(kSlicePolygons)) inline_stage_done(job);  // else more of this stage
        // What landed is shown before anything else is done (the caller's frame draws it).
        std::lock_guard lock(mutex_);
        if (published_) return;
    } while (std::chrono::steady_clock::now() < deadline);
}

bool Session::poll() {
    if (threading_ == SessionThreading::on_poll && poll_budget_.count() > 0) run_inline(std::chrono::steady_clock::now() + poll_budget_);
    std::lock_guard lock(mutex_);
    if (!published_) return false;
    view_ = std::move(*published_);
    published_.reset();
    working_ = view_;
    return true;
}

RenderStatus Session::status() const {
    std::lock_guard lock(mutex_);
    RenderStatus st;
    st.busy = running_ || pending_.has_value();
    if (!st.busy) return st;
    float within = 0.0f;
    if (active_) within = float(double(active_->polygons_done.load()) / double(active_polygons_));
    if (inline_job_ && inline_job_->render) within = inline_job_->render->progress();
    if (within > 1.0f) within = 1.0f;
    st.progress = (float(stage_order_) + within) / float(stage_count_);
    st.stage = stage_name_;
    st.stage_index = stage_index_;
    st.stage_method = stage_method_;
    return st;
}

void Session::wait_idle() {
    if (threading_ == SessionThreading::on_poll) {
        while (inline_job_ || pending_) run_inline(std::chrono::steady_clock::time_point::max());
        poll();
        return;
    }
    {
        std::unique_lock lock(mutex_);
        idle_.wait(lock, [&] { return !running_ && !pending_.has_value(); });
    }
    poll();
}

}  // namespace shadestep::ui
