#include "shadestep/ui/session.hpp"

#include "shadestep/compare.hpp"

#include <algorithm>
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
    // generated mesh (the 400x400 Gaussian takes about 100 ms) is not made on the UI thread.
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
        // A render recording the same mesh finishes its recording first (so a drag shows results
        // while it goes on; the later stages are skipped for the newest request). A different
        // mesh (size, normals) or any later stage is cancelled at once.
        const bool same_mesh = active_controls_.mesh_size == r.controls.mesh_size && active_controls_.normals == r.controls.normals;
        if (active_ && !(stage_index_ == 1 && same_mesh)) active_->cancel = true;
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

void Session::run(const Request& r, RenderControl& control) {
    auto set_stage = [&](int index, int count, std::string name, std::size_t polygons, Method method = Method::gouraud) {
        std::lock_guard lock(mutex_);
        stage_index_ = index;
        stage_count_ = count;
        stage_name_ = std::move(name);
        stage_method_ = method;
        active_polygons_ = polygons == 0 ? 1 : polygons;
        control.polygons_done = 0;
    };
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

    set_stage(0, 5, "reading the scene", 1);
    Result<Scene> scene = scene_from_doc(r.doc, r.file.string(), r.base_dir);
    if (!scene) {
        s.scene_error = scene.error().message();
        s.complete = true;
        publish(s);
        return;
    }
    auto scene_ptr = std::make_shared<const Scene>(std::move(*scene));
    s.scene = scene_ptr;
    const std::size_t polygons = scene_ptr->mesh.polygons.size();
    if (control.cancel) return;

    set_stage(1, 5, std::string("recording ") + method_label(r.controls.method), polygons, r.controls.method);
    // Into a recording nobody holds any more (this run's copy of the old one let go first; the
    // old images stay on screen until the new ones land).
    s.traced.reset();
    const std::shared_ptr<Traced> target = traced_pool_.take();
    const std::optional<InputError> failed = render_traced_into(*target, *scene_ptr, TraceFilter{}, &control);
    // A recording too large to keep as a spare is not kept (the 400x400 Gaussian's is hundreds of MiB).
    if (failed || target->recording.bytes() > kMaxSpareRecordingBytes) traced_pool_.forget(target);
    if (control.cancel) return;
    if (!failed) {
        s.traced = target;
        s.trace_error.clear();
    } else {
        s.traced.reset();
        s.trace_error = failed->message();
    }
    publish(s);
    {
        // A newer request is waiting: it supersedes the remaining stages of this one.
        std::lock_guard lock(mutex_);
        if (pending_) return;
    }

    for (std::size_t i = 0; i < kCompareMethods.size(); ++i) {
        const Method m = kCompareMethods[i];
        if (s.traced && m == r.controls.method) {
            s.images[i] = std::shared_ptr<const Framebuffer>(s.traced, &s.traced->image);
            continue;
        }
        set_stage(2 + int(i), 5, std::string(method_label(m)) + " image", polygons, m);
        Scene variant = *scene_ptr;
        variant.shading.method = m;
        const std::shared_ptr<Framebuffer> image = image_pool_.take();
        render_into(*image, variant, RenderOptions{}, &control);
        if (control.cancel) return;
        s.images[i] = image;
        publish(s);
    }

    if (reference_) {
        set_stage(4, 5, "OpenGL reference", 1);
        if (reference_delay_.count() > 0) {
            // A newer request within the delay (a drag going on) supersedes this reference.
            std::unique_lock lock(mutex_);
            if (wake_.wait_for(lock, reference_delay_, [&] { return quit_ || pending_.has_value(); })) return;
        }
        s.reference = reference_(r.doc, *scene_ptr, r.base_dir);
        if (control.cancel) return;
        compare_with_reference(s, *scene_ptr);
    } else {
        s.reference = ReferenceImage{nullptr, "", "this app has no OpenGL reference renderer"};
        s.reference_renderer = false;
    }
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
    const Framebuffer* core = s.traced ? &s.traced->image : nullptr;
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
    Request request;
    Snapshot s;
    int stage = 0;  // 0 the scene, 1 the recording, 2..4 kCompareMethods' images, 5 the reference
    std::shared_ptr<const Scene> scene;
    std::shared_ptr<Traced> traced;
    std::shared_ptr<Framebuffer> image;
    std::optional<Scene> variant;  // the image stage's scene (its method), drawn by `render`
    std::optional<SlicedRender> render;
};

void Session::run_inline(std::chrono::steady_clock::time_point deadline) {
    constexpr std::size_t kSlicePolygons = 256;  // polygons between looks at the clock
    auto finish = [&] {
        inline_job_.reset();
        running_ = false;
    };
    auto set_stage = [&](int index, std::string name, Method method = Method::gouraud) {
        stage_index_ = index;
        stage_count_ = 5;
        stage_name_ = std::move(name);
        stage_method_ = method;
    };
    do {
        // A newer request replaces the job, except while it records the same mesh (the recording
        // finishes first and is shown, as the worker does).
        if (pending_) {
            const SceneControls& next = pending_->controls;
            const bool keep = inline_job_ && inline_job_->stage == 1 &&
                              inline_job_->request.controls.mesh_size == next.mesh_size &&
                              inline_job_->request.controls.normals == next.normals;
            if (!keep) {
                finish();
                inline_job_ = std::make_unique<InlineJob>();
                inline_job_->request = std::move(*pending_);
                pending_.reset();
                running_ = true;
                active_controls_ = inline_job_->request.controls;
                Snapshot& snap = inline_job_->s;
                snap = published_ ? *published_ : working_;
                snap.generation = inline_job_->request.generation;
                snap.controls = inline_job_->request.controls;
                snap.complete = false;
                snap.scene_error.clear();
                set_stage(0, "reading the scene");
            }
        }
        if (!inline_job_) return;
        InlineJob& job = *inline_job_;
        Snapshot& snap = job.s;
        const Request& r = job.request;

        if (job.stage == 0) {  // the scene (a generated mesh is made whole: it cannot be cut)
            Result<Scene> scene = scene_from_doc(r.doc, r.file.string(), r.base_dir);
            if (!scene) {
                snap.scene_error = scene.error().message();
                snap.complete = true;
                publish(snap);
                finish();
                continue;
            }
            job.scene = std::make_shared<const Scene>(std::move(*scene));
            snap.scene = job.scene;
            snap.traced.reset();
            job.traced = traced_pool_.take();
            job.render.emplace(*job.traced, *job.scene, TraceFilter{});
            active_polygons_ = std::max<std::size_t>(1, job.scene->mesh.polygons.size());
            set_stage(1, std::string("recording ") + method_label(r.controls.method), r.controls.method);
            job.stage = 1;
            continue;
        }
        if (job.render && !job.render->advance(kSlicePolygons)) continue;  // more of this stage

        if (job.stage == 1) {
            const std::optional<InputError> failed = job.render->error();
            job.render.reset();
            if (failed || job.traced->recording.bytes() > kMaxSpareRecordingBytes) traced_pool_.forget(job.traced);
            if (!failed) {
                snap.traced = job.traced;
                snap.trace_error.clear();
            } else {
                snap.traced.reset();
                snap.trace_error = failed->message();
            }
            job.traced.reset();
            publish(snap);
            if (pending_) {  // a newer request supersedes the remaining stages
                finish();
                continue;
            }
            job.stage = 2;
        } else if (job.stage >= 2 && job.stage <= 4 && job.image) {  // an image just finished
            snap.images[std::size_t(job.stage - 2)] = job.image;
            job.render.reset();
            job.image.reset();
            job.variant.reset();
            publish(snap);
            ++job.stage;
        }
        // The next image to draw (the current method's is the recording's).
        while (job.stage >= 2 && job.stage <= 4) {
            const std::size_t i = std::size_t(job.stage - 2);
            const Method m = kCompareMethods[i];
            if (snap.traced && m == r.controls.method) {
                snap.images[i] = std::shared_ptr<const Framebuffer>(snap.traced, &snap.traced->image);
                ++job.stage;
                continue;
            }
            set_stage(job.stage, std::string(method_label(m)) + " image", m);
            job.variant.emplace(*job.scene);
            job.variant->shading.method = m;
            job.image = image_pool_.take();
            job.render.emplace(*job.image, *job.variant);
            break;
        }
        if (job.render) continue;

        // The reference (an app that has one: drawn whole), then the snapshot is complete.
        if (reference_) {
            set_stage(4, "OpenGL reference");
            snap.reference = reference_(r.doc, *job.scene, r.base_dir);
            compare_with_reference(snap, *job.scene);
        } else {
            snap.reference = ReferenceImage{nullptr, "", "this app has no OpenGL reference renderer"};
            snap.reference_renderer = false;
        }
        snap.complete = true;
        publish(snap);
        working_ = snap;
        finish();
    } while (std::chrono::steady_clock::now() < deadline);
}

bool Session::poll() {
    if (threading_ == SessionThreading::on_poll) run_inline(std::chrono::steady_clock::now() + poll_budget_);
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
    st.progress = (float(stage_index_) + within) / float(stage_count_);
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
