// The session: the loaded scene, the controls, and what the core computed for them - the
// recording of the current method, the flat / Gouraud / Phong images and, when the app can get
// one, OpenGL's image. Rendering runs on a worker thread (std::thread + RenderControl for
// progress and cancel); the UI thread only swaps in finished results in poll(), so it never
// waits for a render. Plain data behind accessors; the panels get const references.
//
// A large scene (the 400x400 Gaussian) shows its image before its recording: the core's fast
// path draws the current method's image first (Snapshot::image, with recording_pending set and
// no recording), then the recording is made (the same image bit for bit, and the same recording
// as render_traced_into's). A newer request cancels that recording, so a light drag shows a new
// image every fast-path render and the recording fills in once the drag stops.
#pragma once

#include "shadestep/compare.hpp"
#include "shadestep/render.hpp"
#include "shadestep/ui/scene_doc.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace shadestep::ui {

// OpenGL's picture of the scene, or why there is none.
struct ReferenceImage {
    std::shared_ptr<const Framebuffer> image;  // null: not available
    std::string label;                         // "gl-smooth", ...
    std::string reason;                        // why not available (one line)
};
// Provided by the app (the window runs the CLI as a child process; the headless library calls
// shadestep::gl::gl_render). Called on the worker thread with the edited scene document.
using ReferenceRenderer = std::function<ReferenceImage(const nlohmann::json& doc, const Scene& scene,
                                                       const std::filesystem::path& base_dir)>;

// The three methods the compare panel shows, in order.
inline constexpr std::array<Method, 3> kCompareMethods = {Method::flat, Method::gouraud, Method::phong};

// Everything one render of the controls produced. Fields fill in as the worker gets to them.
struct Snapshot {
    std::uint64_t generation = 0;                          // bumped by every request
    SceneControls controls;                                // what was rendered
    std::shared_ptr<const Scene> scene;                    // null until the scene was built
    std::string scene_error;                               // the reader's message for a bad edit
    std::shared_ptr<const Traced> traced;                  // the current method with its recording
    std::string trace_error;                               // e.g. the recording cap
    // The same two as the readers' InputError (the UI words them in its language: error_words.hpp).
    InputError scene_problem, trace_problem;
    // The current method's image of these controls (the fast path's, or the recording's own):
    // set before the recording lands when recording_pending.
    std::shared_ptr<const Framebuffer> image;
    // The recording of these controls is being made: `traced` is null meanwhile (never the
    // recording of older controls), so no step, pixel or number is shown from it.
    bool recording_pending = false;
    // The image was lit again from the previous image's fragments (a change of the light or the
    // material only: relight_into), not drawn polygon by polygon.
    bool image_relit = false;
    std::array<std::shared_ptr<const Framebuffer>, 3> images;  // kCompareMethods
    ReferenceImage reference;                              // OpenGL, current method
    std::shared_ptr<const Framebuffer> diff;               // heat map of |core - OpenGL| (null: no reference)
    std::string diff_summary;                              // compare_images(core, OpenGL).summary()
    std::optional<CompareStats> diff_stats;                // the same numbers (the UI words them in its language)
    bool reference_renderer = true;                        // false: this app has none (reference.reason says so)
    bool complete = false;                                 // every field above is final
};

struct RenderStatus {
    bool busy = false;       // a render is running or queued
    float progress = 1.0f;   // 0..1 over all stages of the current render
    std::string stage;       // "recording Gouraud", "flat image", "OpenGL reference", ...
    // The same for the UI's own words: which stage (0 reading the scene, 1 recording, 2..3 a
    // method's image, 4 the OpenGL reference) and the method it records or draws.
    int stage_index = 0;
    Method stage_method = Method::gouraud;
};

// Results the worker recycles: an item nobody else holds any more (the UI let go of the
// snapshot that showed it) is drawn into again, so a drag's re-renders reuse their memory
// instead of faulting in new pages for each one (the bench cases `traced` and `traced-reused`
// time a recording into new and into reused memory: tests/README.md, "Speed"). Worker thread only.
template <class T>
class ReusePool {
public:
    explicit ReusePool(std::size_t capacity) : capacity_(capacity) {}
    // A free item (its old content still there), or a new one.
    std::shared_ptr<T> take() {
        for (const std::shared_ptr<T>& item : items_) {
            if (item.use_count() == 1) {
                // The other owners' last reads happened before their releases; see them first.
                std::atomic_thread_fence(std::memory_order_acquire);
                return item;
            }
        }
        auto item = std::make_shared<T>();
        if (items_.size() >= capacity_) items_.erase(items_.begin());  // the oldest stays with its owners
        items_.push_back(item);
        return item;
    }
    // Stop keeping `item` (too large to hold on to as a spare).
    void forget(const std::shared_ptr<T>& item) { std::erase(items_, item); }
    std::size_t size() const { return items_.size(); }

private:
    std::size_t capacity_;
    std::vector<std::shared_ptr<T>> items_;
};

// Where the session renders. worker: a std::thread (the window app, the headless tests).
// on_poll: on the calling thread inside poll(), at most a time budget per call, a slice of
// polygons at a time (core SlicedRender): a single-threaded build (the browser page, no threads)
// stays responsive while a 400x400 Gaussian renders; the results are the same bit for bit.
enum class SessionThreading { worker, on_poll };

class Session {
public:
    explicit Session(ReferenceRenderer reference = {}, SessionThreading threading = SessionThreading::worker);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Load a scene file and start rendering it. Errors: unreadable file, bad JSON, or the
    // reader's message (the session keeps its previous scene then).
    Result<bool> open(const std::filesystem::path& path);
    // Open a scene document (a lesson step's scene, its method and overrides written in: see
    // lesson_scene_doc) named `name` in messages, with mesh paths resolving against base_dir.
    // Validated with the core's reader first (check_scene: a generated mesh is made on the
    // worker, not here); on error the previous scene stays.
    Result<bool> open_document(const nlohmann::json& doc, const std::string& name, const std::filesystem::path& base_dir);
    // Change the controls; re-renders on the worker (cancelling a render in progress).
    void set_controls(const SceneControls& controls);

    // UI thread, once a frame: take the newest finished results. True when something changed.
    bool poll();
    const Snapshot& view() const { return view_; }
    const SceneControls& controls() const { return controls_; }
    const std::filesystem::path& path() const { return path_; }      // the scene file (or the document's name)
    const std::filesystem::path& base_dir() const { return base_dir_; }
    const nlohmann::json& document() const { return doc_; }  // the file's JSON, controls applied
    const nlohmann::json& opened_document() const { return file_doc_; }  // as opened, without the controls
    // The generation of the newest request: view().generation reaches it once that render landed.
    std::uint64_t generation() const { return generation_; }
    RenderStatus status() const;

    // The OpenGL reference waits until the controls have been still this long (0, the default:
    // at once). While a control is dragged a request comes every frame, and in the window app
    // each reference is a child process: it runs once the drag settles, not for every step.
    void set_reference_delay(std::chrono::milliseconds delay) { reference_delay_ = delay; }

    // Block until the worker is idle and poll() (tests, headless export, --frames runs).
    // on_poll: runs the whole render here.
    void wait_idle();
    // on_poll: how long one poll() may render (default 8 ms; a scene's reading is not cut; 0: it
    // renders nothing, only takes what landed). A poll returns once a result landed, and the next
    // stage's render is made by the next poll, so the caller shows each result first.
    void set_poll_budget(std::chrono::microseconds budget) { poll_budget_ = budget; }
    // A scene with at least this many polygons shows the fast path's image before its recording
    // (default 20,000: the 400x400 Gaussian's 320,000, not the 40x40's 3,200, whose recording
    // lands within the drag's frames: the bench case `traced-reused/g40/800x800/smooth` in
    // tests/README.md, "Speed"). 0: every scene (tests).
    void set_preview_min_polygons(std::size_t polygons) { preview_min_polygons_ = polygons; }
    SessionThreading threading() const { return threading_; }

private:
    struct Request {
        std::uint64_t generation = 0;
        nlohmann::json doc;
        SceneControls controls;
        std::filesystem::path file;
        std::filesystem::path base_dir;
    };
    void request();
    void worker_loop();
    void run(const Request& request, RenderControl& control);
    void publish(const Snapshot& snapshot);
    // The render side's stages (worker thread, or the poll() thread on_poll).
    // The snapshot a render starts from: what is on screen, with the request's controls.
    Snapshot start_snapshot(const Request& request);
    // The request's scene; the previous scene's mesh when the mesh key did not change (a light
    // drag does not make the 400x400 Gaussian again). Null, with s->scene_error, on bad input.
    std::shared_ptr<const Scene> make_scene(const Request& request, Snapshot* s);
    bool wants_preview(const Scene& scene) const { return scene.mesh.polygons.size() >= preview_min_polygons_; }
    // The recording's outcome into the snapshot: traced (or the error), the image, pending off.
    void land_recording(Snapshot* s, const std::shared_ptr<Traced>& target, const Result<bool>& recorded);
    void land_reference(Snapshot* s, const Request& request, const Scene& scene);
    // Stage bookkeeping: index for the UI's words (0 scene, 1 recording, 2..3 an image, 4 the
    // reference), `order` for the progress bar, `keeps`: a newer request for the same mesh lets
    // this stage finish (the scene, the preview image; the recording when there is no preview).
    void set_stage(int index, int order, std::string name, Method method, bool keeps);
    void render_images(Snapshot* s, const Request& request, const Scene& scene, RenderControl& control);
    // A large scene's fragments kept for a light change (the preview's image drawn again, not
    // shown), when its preview did not keep them (a new mesh's first image comes sooner so).
    void keep_fragments(const Scene& scene, RenderControl& control);
    // on_poll: the render in progress, a stage and a slice at a time (the same stages as run()).
    struct InlineJob;
    void run_inline(std::chrono::steady_clock::time_point deadline);
    bool take_inline_request();
    void inline_scene(InlineJob& job);
    void inline_stage_done(InlineJob& job);
    void inline_start_render(InlineJob& job);
    void inline_next_render(InlineJob& job);
    void inline_finish_job();

    ReferenceRenderer reference_;
    std::chrono::milliseconds reference_delay_{0};
    std::filesystem::path path_;
    std::filesystem::path base_dir_;
    nlohmann::json file_doc_;   // as read from the file
    nlohmann::json doc_;        // with controls applied
    SceneControls controls_;
    Snapshot view_;             // UI thread's copy
    std::uint64_t generation_ = 0;

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable idle_;
    std::optional<Request> pending_;
    bool running_ = false;
    bool quit_ = false;
    std::shared_ptr<RenderControl> active_;
    SceneControls active_controls_;  // what the running render renders
    std::size_t active_polygons_ = 1;
    int stage_index_ = 0, stage_order_ = 0, stage_count_ = 1;
    bool stage_keeps_ = false;
    std::size_t preview_min_polygons_ = 20000;
    // Render side only: the last scene made, by its mesh key (make_scene).
    nlohmann::json cached_mesh_;
    std::filesystem::path cached_base_dir_;
    std::shared_ptr<const Scene> cached_scene_;
    bool mesh_reused_ = false;  // the last make_scene took cached_scene_'s mesh
    std::string stage_name_;
    Method stage_method_ = Method::gouraud;
    std::optional<Snapshot> published_;
    Snapshot working_;
    // Worker only: two of each, the one on screen and the one being drawn.
    ReusePool<Traced> traced_pool_{2};
    ReusePool<Framebuffer> image_pool_{4};
    // Worker only: the last preview's fragments, from which a light change relights the image
    // instead of drawing the polygons again (KeptFragments, core's render.hpp).
    KeptFragments kept_;
    Framebuffer kept_image_;  // keep_fragments' image (the one on screen, drawn again)
    std::thread thread_;
    SessionThreading threading_ = SessionThreading::worker;
    std::chrono::microseconds poll_budget_{8000};
    std::unique_ptr<InlineJob> inline_job_;
};

}  // namespace shadestep::ui
