// shadestep in the browser: the window app's loop (app/view/view_app.cpp) as an emscripten main
// loop around the same ui::Workspace, with GLFW (emscripten's -sUSE_GLFW=3), WebGL2 and ImGui's
// glfw + OpenGL3 (ES3) backends. The session renders on this thread, in slices inside poll()
// (SessionThreading::on_poll: a single-threaded build has no threads). Lessons and fonts are
// preloaded into the page's file system (/lessons, the DejaVu paths). The Compare tab's OpenGL
// reference is drawn with WebGL2 on the page's context (webgl_reference.hpp), inside poll() on this
// thread. Steps:
//   1. C functions the page's JavaScript calls (index.html): open a picked file, download a PNG,
//      the test object's state (window.shadestep in index.html), and for the browser test and the
//      budget script: the core against the WebGL reference for a scene, the core's render time.
//   2. The frame: app::WorkspaceFrame's (shared with the window: poll, fonts, the ImGui frame,
//      the workspace, the draw), then the download, the frame's times, the saved state.
//      Only when something changes (input, playing, a render in progress, a resize: the page's
//      events call shadestep_wake) is a frame drawn; idle, one every 5 s (1 s with a text field's caret). After each drawn frame
//      the address (history.replaceState) and the text outside the canvas (ui/page_mirror.hpp:
//      the step's text, progress, the pixel's values, for screen readers) follow the view.
//   3. main: state from localStorage, the language from the browser, the place the address
//      names (?lesson=06&step=3&lang=pt&tab=compare&pixel=8,4), else the first lesson.
#include "glfw_keys.hpp"
#include "png.hpp"
#include "shadestep/compare.hpp"
#include "shadestep/json_file.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/page_mirror.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/workspace.hpp"
#include "webgl_reference.hpp"
#include "workspace_frame.hpp"

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace shadestep;
namespace fs = std::filesystem;

constexpr const char* kLessonsDir = "/lessons";

struct Page {
    ui::AppState state;
    std::vector<ui::Key> keys;       // pressed since the last frame: the next frame's (ui::Workspace)
    ui::InputQueue input;            // what ImGui gets of the keyboard, one change per key per frame
    bool screenshot_requested = false;  // the page's button (shadestep_request_screenshot)
    web::WebGlReference reference;  // before the session, which draws with it
    ui::Session session{web::webgl_reference_renderer(reference), ui::SessionThreading::on_poll};
    ui::LessonPlayer player;
    GLFWwindow* window = nullptr;
    std::unique_ptr<app::WorkspaceFrame> frame;  // made with the WebGL2 context (its textures are GL's)
    std::uint64_t frames = 0;
    double first_frame_ms = -1;      // emscripten_get_now() at the end of the first frame
    std::vector<double> frame_ms;    // the page's own work per frame (poll + ImGui + uploads)
    // The same split in three: events and fonts; the ImGui frame (the workspace: the session's
    // poll, the panels, the texture uploads); the draw (clear + ImGui's OpenGL3 backend).
    // own_ms: the first two, the page's own CPU work; the draw's GL calls also wait for the GPU
    // process (in SwiftShader, the software renderer drawing the frames before).
    std::vector<double> events_ms, workspace_ms, draw_ms, own_ms;
    std::string saved_state;         // the last state written to localStorage
    double last_save_ms = 0;
    std::string test_json;           // shadestep_test_state's buffer
    bool state_download_requested = false;  // S: the state file as a download
    // Drawing only when something changes: frames are drawn until awake_until_ms (an input event
    // wakes the page for kAwakeMs), while a render runs or playback plays; else one a second.
    double awake_until_ms = 0;
    double last_drawn_ms = -1e9;
    double last_event_ms = -1e9;     // wake()'s last call
    // While a render runs and nothing asks for a frame: main loop callbacks that only render
    // (the session's poll for render_poll_ms, no ImGui frame, no draw), a frame drawn every
    // render_frame_ms (the progress bar), at once when an image landed, and at every event.
    // 0: every callback draws a frame with an 8 ms poll (shadestep_set_render_slices).
    double render_poll_ms = 80, render_frame_ms = 250;
    bool landed = false;             // a render-only callback's poll brought something new
    std::uint64_t render_only = 0;   // render-only callbacks (tests)
    std::uint64_t idle_skips = 0;    // times the main loop paused, idle (tests)
    bool paused = false;             // the main loop is paused (idle) until an event or the idle timer
    // The address's place, applied once its step's render has landed (its pixel needs the image).
    bool place_pending = false;
    std::optional<std::array<int, 2>> place_pixel;
    std::string address;             // the query last written with history.replaceState
    std::string mirror_key, mirror_json;  // what the mirror was computed from, and what it said
    // The last new render asked of the session (a step, a scene, a control): when its frame began
    // and when its first image, its recording and the step's texts were on screen (the end of the
    // frame that uploaded and drew them), and what the frames in between spent (the budget script
    // times lesson 10's switch from 40x40 to 400x400 with it).
    struct RenderLog {
        std::uint64_t generation = 0;
        double requested_ms = -1, first_image_ms = -1, recording_ms = -1, texts_ms = -1, complete_ms = -1;
        int frames = 0;
        double events_ms = 0, workspace_ms = 0, draw_ms = 0, longest_frame_ms = 0;  // summed over its frames
        std::vector<std::pair<double, std::string>> stages;  // a stage first seen at the end of a frame
        std::vector<std::array<double, 3>> drawn;  // each drawn frame: its end, its ImGui frame (with the poll), its draw
        int render_only = 0;
        double render_only_ms = 0;  // the render-only callbacks' time, summed
    } render_log;
};
constexpr auto kFramePollBudget = std::chrono::milliseconds(8);  // a drawn frame's share of a render
constexpr double kAwakeMs = 600;     // frames after an input event (ImGui settles hover, layout, focus)
constexpr double kSettleMs = 300;    // frames after a render, the focus or playback ended
// Idle: a frame every 5 s (in case a change came without an event), every second while a text
// field has the keyboard (its caret blinks).
constexpr double kIdleFrameMs = 5000, kIdleTypingFrameMs = 1000;
Page* g_page = nullptr;  // the emscripten main loop and the page's JavaScript reach the page here

// The main loop runs again (it pauses when idle: no requestAnimationFrame at all then).
void resume(Page& p) {
    if (!p.paused) return;
    p.paused = false;
    emscripten_resume_main_loop();
}
// Something happened: frames for kAwakeMs.
void wake(Page& p) {
    p.last_event_ms = emscripten_get_now();
    p.awake_until_ms = p.last_event_ms + kAwakeMs;
    resume(p);
}

// --- 1. Called from the page's JavaScript ---------------------------------------------------------

EM_JS(void, js_save_state, (const char* json), { try { localStorage.setItem("shadestep-state", UTF8ToString(json)); } catch (e) {} });
EM_JS(char*, js_load_state, (), {
    let s = null;
    try { s = localStorage.getItem("shadestep-state"); } catch (e) {}
    if (s === null) return 0;
    const n = lengthBytesUTF8(s) + 1;
    const p = _malloc(n);
    stringToUTF8(s, p, n);
    return p;
});
EM_JS(int, js_browser_is_portuguese, (), {
    const l = (navigator.languages && navigator.languages[0]) || navigator.language || "";
    return l.toLowerCase().startsWith("pt") ? 1 : 0;
});
// The PNG's bytes straight from the wasm heap (not through a file: in emscripten 3.1.6's MEMFS a
// file written atomically - mkstemp, then rename - is listed by readdir but FS.readFile says
// ENOENT, and the uncaught error stopped the main loop).
EM_JS(void, js_download, (const char* data, int size, const char* name, const char* type), {
    const bytes = HEAPU8.slice(data, data + size);
    const url = URL.createObjectURL(new Blob([bytes], { type: UTF8ToString(type) }));
    const a = document.createElement("a");
    a.href = url;
    a.download = UTF8ToString(name);
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
});
// Idle: the main loop paused, resumed by an event (shadestep_wake) or after `ms` (shadestep_resume).
EM_JS(void, js_idle_timer, (double ms), {
    clearTimeout(Module.idleTimer);
    Module.idleTimer = setTimeout(() => Module._shadestep_resume(), ms);
});
EM_JS(void, js_status, (const char* text), { if (Module.onStatus) Module.onStatus(UTF8ToString(text)); });
// The address's parameters as a JSON object of strings (URLSearchParams decodes them).
EM_JS(char*, js_query_json, (), {
    const s = JSON.stringify(Object.fromEntries(new URLSearchParams(location.search)));
    const n = lengthBytesUTF8(s) + 1;
    const p = _malloc(n);
    stringToUTF8(s, p, n);
    return p;
});
EM_JS(void, js_replace_query, (const char* query), {
    try { history.replaceState(null, "", location.pathname + "?" + UTF8ToString(query) + location.hash); } catch (e) {}
});
// The text outside the canvas (index.html's onMirror puts it in as text, never as markup).
EM_JS(void, js_mirror, (const char* json), { if (Module.onMirror) Module.onMirror(JSON.parse(UTF8ToString(json))); });
EM_JS(int, js_canvas_width, (), { return Module.canvas.clientWidth || window.innerWidth; });
EM_JS(int, js_canvas_height, (), { return Module.canvas.clientHeight || window.innerHeight; });

std::string rgba_json(const Rgba8& c) {
    return "[" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," + std::to_string(c.a) + "]";
}

// The numbers of a comparison of the core with the reference, as the Compare tab has them.
nlohmann::json stats_json(const CompareStats& st) {
    return {{"compared", st.pixels_compared},       {"equal", st.pixels_equal},
            {"equal_fraction", st.equal_fraction()}, {"max", st.max_abs_error},
            {"mean", st.mean_abs_error},             {"coverage_mismatches", st.coverage_mismatches},
            {"covered", st.covered_either},          {"over_1", st.pixels_over(1)},
            {"over_8", st.pixels_over(8)},           {"summary", st.summary()}};
}

}  // namespace

extern "C" {

// A file the user picked (index.html wrote it, and any files picked with it, into /user/): a
// lesson or a scene, through the same strict readers; on error the reader's one line is shown
// and nothing else changes.
EMSCRIPTEN_KEEPALIVE int shadestep_open_file(const char* path_text) {
    Page& p = *g_page;
    const fs::path path(path_text);
    wake(p);
    const Result<bool> opened = ui::open_user_file(path, p.session, p.player, &p.state.view);
    p.state.message = ui::open_file_line(path, opened, p.state.view.lang);
    js_status(p.state.message.c_str());
    return opened ? 1 : 0;
}

// The button beside F12: the next frame is downloaded as a PNG.
EMSCRIPTEN_KEEPALIVE void shadestep_request_screenshot() {
    g_page->screenshot_requested = true;
    wake(*g_page);
}

// The pointer from the page's touch.js (mouse, wheel, touch gestures) into ImGui's queue
// (ui/input_queue.hpp): kind 0 a move to (a, b), 1 a press of ImGui's button a, 2 its release,
// 3 the wheel (a horizontal, b vertical notches), 4 off the canvas.
EMSCRIPTEN_KEEPALIVE void shadestep_pointer(int kind, double a, double b) {
    ui::InputQueue& q = g_page->input;
    if (kind == 0) q.pointer_move(float(a), float(b));
    else if (kind == 1 || kind == 2) q.pointer_button(int(a), kind == 1);
    else if (kind == 3) q.wheel(float(a), float(b));
    else if (kind == 4) q.pointer_leave();
}

// The strip at the bottom that the page's own buttons cover (touch.js measures it): no panel there.
EMSCRIPTEN_KEEPALIVE void shadestep_reserve_bottom(double pixels) { g_page->state.reserved_bottom = float(pixels); }

// The stage's canvas in the last frame, "x0,y0,x1,y1" ("" when it was not drawn): touch.js pans there.
EMSCRIPTEN_KEEPALIVE const char* shadestep_stage_rect() {
    Page& p = *g_page;
    const ui::StageView& s = p.state.view.stage;
    p.test_json = s.shown ? std::to_string(s.canvas_min.x) + "," + std::to_string(s.canvas_min.y) + "," + std::to_string(s.canvas_max.x) +
                                "," + std::to_string(s.canvas_max.y)
                          : "";
    return p.test_json.c_str();
}

// Where a label is drawn in the last frame, "x,y" ("" when not on screen), in the first window
// whose name holds `window` ("" any): the touch test taps named controls there.
EMSCRIPTEN_KEEPALIVE const char* shadestep_find_label(const char* window, const char* label) {
    Page& p = *g_page;
    const std::optional<ImVec2> at = ui::find_drawn_label(ImGui::GetDrawData(), window, label);
    p.test_json = at ? std::to_string(at->x) + "," + std::to_string(at->y) : "";
    return p.test_json.c_str();
}

// Any event of the page (a key, the pointer, a touch, the wheel, a resize, the focus): frames
// are drawn for a while (index.html calls it from its listeners).
EMSCRIPTEN_KEEPALIVE void shadestep_wake() { wake(*g_page); }
// The idle timer: one frame (then the loop pauses again if nothing else happened).
EMSCRIPTEN_KEEPALIVE void shadestep_resume() { resume(*g_page); }

// The render-only callbacks' poll and the drawn frames' interval during a render (ms; 0: every
// callback draws, an 8 ms poll in each): the budget script compares the two.
EMSCRIPTEN_KEEPALIVE void shadestep_set_render_slices(double poll_ms, double frame_ms) {
    g_page->render_poll_ms = poll_ms;
    g_page->render_frame_ms = frame_ms;
}

// The "Copy link" button copied the address: the status line says so, in the page's language.
EMSCRIPTEN_KEEPALIVE void shadestep_link_copied(const char* url) {
    Page& p = *g_page;
    p.state.message = ui::format(ui::tr(p.state.view.lang, ui::Text::page_link_copied), url);
    js_status(p.state.message.c_str());
    wake(p);
}

// For the browser test (and the curious): the page's state as JSON.
EMSCRIPTEN_KEEPALIVE const char* shadestep_test_state() {
    Page& p = *g_page;
    using nlohmann::json;
    json j;
    j["frames"] = p.frames;
    j["first_frame_ms"] = p.first_frame_ms;
    j["lesson"] = p.player.has_lesson() ? p.player.file().filename().string() : "";
    j["lesson_step"] = p.player.step();
    j["lesson_steps"] = p.player.step_count();
    const ui::ViewState& v = p.state.view;
    j["step"] = v.step;
    j["language"] = v.lang == Language::pt ? "pt" : "en";
    j["presentation"] = v.presentation;
    j["message"] = p.state.message;
    const ui::RenderStatus st = p.session.status();
    j["busy"] = st.busy;
    j["tab"] = v.tab == ui::Tab::compare ? "compare" : v.tab == ui::Tab::mach ? "mach" : "step";
    const ui::Snapshot& view = p.session.view();
    j["complete"] = view.complete;
    j["reference"] = {{"present", view.reference.image != nullptr}, {"label", view.reference.label},
                      {"reason", view.reference.reason},
                      {"stats", view.diff_stats ? stats_json(*view.diff_stats) : json()},
                      {"diff_map", view.diff != nullptr}};
    const Traced* traced = view.traced.get();
    j["steps"] = traced ? traced->recording.step_count() : 0;
    j["image"] = traced ? json::array({traced->image.width, traced->image.height}) : json();
    const ui::StageView& stage = v.stage;
    j["stage"] = {{"min", {stage.canvas_min.x, stage.canvas_min.y}}, {"max", {stage.canvas_max.x, stage.canvas_max.y}},
                  {"origin", {stage.transform.origin.x, stage.transform.origin.y}}, {"scale", stage.transform.scale}};
    if (stage.picked) {
        const ui::PixelPick& pick = *stage.picked;
        j["pixel"] = {{"x", pick.x}, {"y", pick.y}, {"in_image", pick.in_image}};
        if (traced && pick.in_image) j["pixel"]["rgba"] = json::parse(rgba_json(traced->image.at(pick.x, pick.y)));
    } else {
        j["pixel"] = nullptr;
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    j["frame_ms_median"] = median(p.frame_ms);
    j["frame_parts_ms_median"] = {{"events", median(p.events_ms)}, {"workspace", median(p.workspace_ms)}, {"draw", median(p.draw_ms)}};
    j["own_ms_median"] = median(p.own_ms);
    j["frame_samples"] = p.frame_ms.size();
    j["idle_skips"] = p.idle_skips;
    j["render_only"] = p.render_only;
    j["address"] = p.address;
    j["place_pending"] = p.place_pending;
    j["mirror"] = p.mirror_json.empty() ? json() : json::parse(p.mirror_json);
    const Page::RenderLog& log = p.render_log;
    json stages = json::array();
    for (const auto& [ms, name] : log.stages) stages.push_back({ms, name});
    j["render_log"] = {{"generation", log.generation}, {"requested_ms", log.requested_ms}, {"first_image_ms", log.first_image_ms},
                       {"recording_ms", log.recording_ms}, {"texts_ms", log.texts_ms}, {"complete_ms", log.complete_ms},
                       {"frames", log.frames}, {"events_ms", log.events_ms}, {"workspace_ms", log.workspace_ms},
                       {"draw_ms", log.draw_ms}, {"longest_frame_ms", log.longest_frame_ms}, {"stages", stages},
                       {"drawn", log.drawn}, {"render_only", log.render_only}, {"render_only_ms", log.render_only_ms}};
    p.test_json = j.dump();
    return p.test_json.c_str();
}

// The core's rgba8 of image pixel (x, y) of the current recording's full image, as "[r,g,b,a]".
EMSCRIPTEN_KEEPALIVE const char* shadestep_core_rgba(int x, int y) {
    Page& p = *g_page;
    const Traced* traced = p.session.view().traced.get();
    if (traced == nullptr || x < 0 || y < 0 || x >= traced->image.width || y >= traced->image.height) p.test_json = "null";
    else p.test_json = rgba_json(traced->image.at(x, y));
    return p.test_json.c_str();
}

// The core against the WebGL reference for a scene file of the page's file system, with its
// method and lighting form set ("gouraud", "fixed-function", ...): JSON with the reference's
// label (or why there is none) and the statistics the Compare tab shows (compare_images).
EMSCRIPTEN_KEEPALIVE const char* shadestep_reference_stats(const char* scene_path, const char* method, const char* lighting) {
    Page& p = *g_page;
    using nlohmann::json;
    json j;
    Result<Scene> scene = load_scene(scene_path);
    Method m{};
    LightingForm l{};
    if (!scene) j["error"] = scene.error().message();
    else if (!parse_method(method, &m)) j["error"] = std::string("unknown method ") + method;
    else if (!parse_lighting_form(lighting, &l)) j["error"] = std::string("unknown lighting form ") + lighting;
    else {
        scene->shading.method = m;
        scene->shading.lighting = l;
        const double t0 = emscripten_get_now();
        const Framebuffer core = render(*scene);
        const double t1 = emscripten_get_now();
        const ui::ReferenceImage ref = p.reference.render(*scene);
        j["core_ms"] = t1 - t0;
        j["reference_ms"] = emscripten_get_now() - t1;  // the draw, the read-back (waits for the GPU)
        j["label"] = ref.label;
        j["reason"] = ref.reason;
        if (ref.image) {
            CompareOptions opt;
            opt.compare_alpha = false;  // as the Compare tab
            j["stats"] = stats_json(compare_images(core, *ref.image, to_rgba8(scene->clear_color), opt));
        }
    }
    p.test_json = j.dump();
    return p.test_json.c_str();
}

// The core's render of a scene file, `repeats` times: the median and all times in ms (the
// budget script puts it beside the native build's time for the same scene).
EMSCRIPTEN_KEEPALIVE const char* shadestep_time_render(const char* scene_path, int repeats) {
    Page& p = *g_page;
    nlohmann::json j;
    Result<Scene> scene = load_scene(scene_path);
    if (!scene) {
        j["error"] = scene.error().message();
    } else {
        std::vector<double> ms;
        for (int i = 0; i < repeats; ++i) {
            const double t0 = emscripten_get_now();
            const Framebuffer image = render(*scene);
            ms.push_back(emscripten_get_now() - t0);
            if (image.width == 0) break;
        }
        j["ms"] = ms;
        std::sort(ms.begin(), ms.end());
        j["median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
    }
    p.test_json = j.dump();
    return p.test_json.c_str();
}

// The parts of a switch to a scene file, each whole on this thread, in the order the page's
// session does them (ms, each run `repeats` times into new memory): the document read and
// checked (as LessonPlayer::go_to opens it), the scene made from it (the mesh and its normals),
// the first image without and with its kept fragments, and the recording; with the recording's
// size. The budget script prints them beside lesson 10's switch.
EMSCRIPTEN_KEEPALIVE const char* shadestep_time_switch_parts(const char* scene_path, int repeats) {
    Page& p = *g_page;
    nlohmann::json j;
    const fs::path path(scene_path);
    auto timed = [&](const char* name, auto&& part) {
        for (int i = 0; i < repeats; ++i) {
            const double t0 = emscripten_get_now();
            part();
            j[name].push_back(emscripten_get_now() - t0);
        }
    };
    Result<nlohmann::json> doc = ui::read_scene_doc(path);
    Result<Scene> scene = doc ? ui::scene_from_doc(*doc, path.filename().string(), path.parent_path()) : Result<Scene>(doc.error());
    if (!scene) {
        j["error"] = scene.error().message();
        p.test_json = j.dump();
        return p.test_json.c_str();
    }
    timed("document", [&] { (void)(ui::read_scene_doc(path) && ui::check_scene_doc(*doc, path.filename().string(), path.parent_path())); });
    timed("scene", [&] { (void)ui::scene_from_doc(*doc, path.filename().string(), path.parent_path()); });
    timed("image", [&] {
        Framebuffer fb;
        SlicedRender r(fb, *scene);
        r.advance(SIZE_MAX);
    });
    timed("image_kept", [&] {
        Framebuffer fb;
        KeptFragments kept;
        SlicedRender r(fb, *scene, &kept);
        r.advance(SIZE_MAX);
    });
    timed("recording", [&] {
        Traced t;
        SlicedRender r(t, *scene, TraceFilter{});
        r.advance(SIZE_MAX);
        j["recording_bytes"] = t.recording.bytes();
    });
    p.test_json = j.dump();
    return p.test_json.c_str();
}

}  // extern "C"

namespace {
void save_state(Page& p);
}

// The page is left (index.html's pagehide): the state now, not at the next frame.
extern "C" EMSCRIPTEN_KEEPALIVE void shadestep_save_state() { save_state(*g_page); }

namespace {

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
    auto* p = static_cast<Page*>(glfwGetWindowUserPointer(window));
    if (p == nullptr) return;
    // ImGui sees every key, through the queue (ImGui repeats a held key itself).
    if (action != GLFW_REPEAT) p->input.key(key, action == GLFW_PRESS, app::glfw_modifier(key));
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    // Esc always hands the keyboard back to stepping (a field being edited drops the edit too,
    // ImGui got the key above), as the widget mode's banner says.
    if (key == GLFW_KEY_ESCAPE) {
        p->keys.push_back(ui::Key::escape);
        return;
    }
    if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantTextInput) return;
    if (p->state.modes.keyboard_controls && key != GLFW_KEY_TAB && key != GLFW_KEY_F12) return;
    if ((mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) != 0) return;
    // The window app's keys ("?" and F1: the key table; Esc closes it), but S (save) and F11
    // (fullscreen): they are the browser's (the state lives in localStorage; F11 is its fullscreen).
    // S downloads the state file (the page has no folder to save it in).
    const std::optional<ui::Key> k = app::key_of_glfw(key);
    if (k && *k == ui::Key::save_state) p->state_download_requested = true;
    else if (k && *k != ui::Key::fullscreen) p->keys.push_back(*k);
}

void on_char(GLFWwindow* window, unsigned int c) {
    if (auto* p = static_cast<Page*>(glfwGetWindowUserPointer(window))) p->input.character(c);
}

void on_focus(GLFWwindow* window, int focused) {
    if (auto* p = static_cast<Page*>(glfwGetWindowUserPointer(window))) p->input.focus(focused != 0);
}

// The canvas follows the browser window.
EM_BOOL on_resize(int, const EmscriptenUiEvent*, void* data) {
    auto* p = static_cast<Page*>(data);
    glfwSetWindowSize(p->window, js_canvas_width(), js_canvas_height());
    wake(*p);
    return EM_FALSE;
}

// The view as shown (the back buffer, before the swap) downloaded as a PNG.
void download_view(Page& p, int width, int height) {
    const std::string png = io::encode_png(app::read_back_buffer(width, height));
    const std::string name = app::screenshot_name(app::shown_file(p.player, p.session), p.state.view.step + 1);
    js_download(png.data(), int(png.size()), name.c_str(), "image/png");
    p.state.message = ui::format(ui::tr(p.state.view.lang, ui::Text::page_downloaded), name.c_str());
}

// S: the state file (the window's, state_to_json) as a download; Open reads it back as the
// window's --state does not, but the page keeps its state in localStorage anyway.
void download_state(Page& p) {
    const std::string json = ui::state_to_json(p.state.view, p.session.path(), p.session.controls()).dump(2) + "\n";
    const std::string name = "shadestep-state.json";
    js_download(json.data(), int(json.size()), name.c_str(), "application/json");
    p.state.message = ui::format(ui::tr(p.state.view.lang, ui::Text::page_downloaded), name.c_str());
    js_status(p.state.message.c_str());
}

// The address's pixel once its step's render has landed (selected as a click selects it), then
// the address follows the view.
void settle_place(Page& p) {
    const ui::Snapshot& snap = p.session.view();
    if (!p.place_pending || p.player.focus_pending() || p.session.status().busy || snap.traced == nullptr) return;
    p.place_pending = false;
    if (!p.place_pixel) return;
    const std::string moved = ui::select_pixel((*p.place_pixel)[0], (*p.place_pixel)[1], *snap.traced, &p.state.view);
    if (moved.empty()) return;
    p.state.message = p.state.message.empty() ? moved : p.state.message + "; " + moved;
    js_status(p.state.message.c_str());
}

// The state in localStorage when it changed.
void save_state(Page& p) {
    const std::string json = ui::state_to_json(p.state.view, p.session.path(), p.session.controls()).dump();
    if (json == p.saved_state) return;
    js_save_state(json.c_str());
    p.saved_state = json;
}

// After a drawn frame: the address and the text outside the canvas follow what is shown.
void follow_view(Page& p) {
    settle_place(p);
    if (!p.place_pending) {
        const std::string query = ui::place_query(p.player, p.session, p.state.view);
        if (query != p.address) {
            js_replace_query(query.c_str());
            p.address = query;
        }
    }
    const ui::ViewState& v = p.state.view;
    const ui::StepTexts& t = p.player.texts();
    const std::string key = std::to_string(p.session.view().generation) + "/" + std::to_string(v.step) + "/" + std::to_string(int(v.lang)) + "/" +
                            p.player.file().string() + "/" + std::to_string(p.player.step()) + "/" + std::to_string(t.ready) + "/" +
                            t.title + "/" + std::to_string(t.text.size()) + "/" + std::to_string(v.solved_exercises.size()) + "/" +
                            std::to_string(v.revealed_exercises.size()) + "/" + p.session.path().string();
    if (key == p.mirror_key) return;
    p.mirror_key = key;
    const ui::PageMirror m = ui::page_mirror(p.player, p.session, v);
    const std::string json = nlohmann::json{{"lang", m.lang}, {"title", m.title}, {"text", m.text}, {"progress", m.progress}, {"pixel", m.pixel},
                                            {"open", m.open_label}, {"copy_link", m.copy_link_label}, {"png", m.png_label}, {"canvas", m.canvas_name}}
                                 .dump();
    if (json == p.mirror_json) return;
    p.mirror_json = json;
    js_mirror(json.c_str());
}

// --- 2. One frame ---------------------------------------------------------------------------------

// The page's part inside a frame: the times that split it, the fonts' warning as it is.
class PageFrameHost final : public app::FrameHost {
public:
    explicit PageFrameHost(Page* page) : page_(*page) {}
    double events_done_ms = 0, workspace_built_ms = 0;  // emscripten_get_now() at those points

private:
    void events_done() override { events_done_ms = emscripten_get_now(); }
    void fonts_fell_back(const std::string& warning) override {
        std::fprintf(stderr, "shadestep: %s\n", warning.c_str());
        page_.state.message = ui::format(ui::tr(page_.state.view.lang, ui::Text::message_fonts_fallback), warning.c_str());
    }
    void workspace_built() override { workspace_built_ms = emscripten_get_now(); }
    Page& page_;
};

// The render log (Page::render_log) after a drawn frame that began at t0.
void log_render(Page& p, double t0, double t_events, double t_workspace, double t1) {
    Page::RenderLog& log = p.render_log;
    if (p.session.generation() != log.generation) {
        log = Page::RenderLog{};
        log.generation = p.session.generation();
        log.requested_ms = t0;  // the frame that took the key (or the click) asked for it
    }
    const ui::Snapshot& v = p.session.view();
    if (log.complete_ms >= 0) return;
    ++log.frames;
    log.events_ms += t_events - t0;
    log.workspace_ms += t_workspace - t_events;
    log.draw_ms += t1 - t_workspace;
    log.longest_frame_ms = std::max(log.longest_frame_ms, t1 - t0);
    log.drawn.push_back({t1, t_workspace - t_events, t1 - t_workspace});
    const ui::RenderStatus st = p.session.status();
    if (st.busy && (log.stages.empty() || log.stages.back().second != st.stage)) log.stages.emplace_back(t1, st.stage);
    if (v.generation != log.generation) return;
    if (log.first_image_ms < 0 && (v.image || v.traced)) log.first_image_ms = t1;
    if (log.recording_ms < 0 && (v.traced || !v.trace_error.empty())) log.recording_ms = t1;
    if (log.texts_ms < 0 && log.recording_ms >= 0 && p.player.texts().ready) log.texts_ms = t1;
    if (v.complete) log.complete_ms = t1;
}

// A render-only callback (Page::render_poll_ms) when a render runs and nothing asks for a frame:
// no event, key or pointer change waiting, no image landed, the last frame recent. True: done.
bool render_only(Page& p, double t0) {
    constexpr double kEventFramesMs = 150;  // frames after an event: ImGui's press, release, hover
    if (p.render_poll_ms <= 0 || !p.session.status().busy || p.landed || !p.keys.empty() || !p.input.empty() ||
        t0 - p.last_event_ms < kEventFramesMs || t0 - p.last_drawn_ms >= p.render_frame_ms)
        return false;
    p.session.set_poll_budget(std::chrono::microseconds(std::int64_t(p.render_poll_ms * 1000)));
    p.landed = p.session.poll();
    ++p.render_only;
    if (p.render_log.complete_ms < 0) {
        ++p.render_log.render_only;
        p.render_log.render_only_ms += emscripten_get_now() - t0;
    }
    return true;
}

void frame() {
    Page& p = *g_page;
    const double t0 = emscripten_get_now();
    // Idle (no event for a while, no render running, not playing): kIdleFrameMs apart.
    const bool moving = p.session.status().busy || p.player.focus_pending() || p.place_pending || p.state.view.playback.playing ||
                        p.state_download_requested || p.screenshot_requested;
    // After a render or a step's focus lands, ImGui settles its layout over the next frames.
    if (moving) p.awake_until_ms = std::max(p.awake_until_ms, t0 + kSettleMs);
    const double idle_ms = ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantTextInput ? kIdleTypingFrameMs : kIdleFrameMs;
    if (!moving && t0 >= p.awake_until_ms && t0 - p.last_drawn_ms < idle_ms) {
        ++p.idle_skips;
        p.paused = true;
        emscripten_pause_main_loop();
        js_idle_timer(idle_ms - (t0 - p.last_drawn_ms));
        return;
    }
    if (render_only(p, t0)) return;
    // A render-only callback's poll just landed a result: this frame shows it, rendering nothing first.
    p.session.set_poll_budget(p.landed ? std::chrono::microseconds(0) : std::chrono::microseconds(kFramePollBudget));
    p.last_drawn_ms = t0;
    p.landed = false;
    PageFrameHost host(&p);
    const app::FrameResult f = p.frame->run(host);  // (F11 never reaches the page: toggle_fullscreen stays false)
    if (f.requests.screenshot || std::exchange(p.screenshot_requested, false)) download_view(p, f.width, f.height);
    if (std::exchange(p.state_download_requested, false)) download_state(p);
    follow_view(p);
    const double t1 = emscripten_get_now(), t_events = host.events_done_ms, t_workspace = host.workspace_built_ms;
    log_render(p, t0, t_events, t_workspace, t1);
    if (p.frames > 0) {  // the first frame builds the font atlas
        const std::pair<std::vector<double>*, double> parts[] = {
            {&p.frame_ms, t1 - t0}, {&p.events_ms, t_events - t0}, {&p.workspace_ms, t_workspace - t_events}, {&p.draw_ms, t1 - t_workspace},
            {&p.own_ms, t_workspace - t0}};
        for (const auto& [v, ms] : parts) {
            v->push_back(ms);
            if (v->size() > 600) v->erase(v->begin());
        }
    }
    if (p.frames == 0) p.first_frame_ms = t1;
    ++p.frames;
    // The state (lesson, step, language, view) in localStorage, when it changed (at most twice a
    // second; and when the page is left: shadestep_save_state).
    if (t1 - p.last_save_ms > 500) {
        p.last_save_ms = t1;
        save_state(p);
    }
}

// --- 3. Start ---------------------------------------------------------------------------------------

// The place the address names (ui::read_place, "current": the lesson the page would open without
// it); `any`: the address has parameters at all.
struct AddressPlace {
    ui::PagePlace place;
    bool any = false;
};
AddressPlace read_address(const Page& p, const fs::path& current) {
    AddressPlace a;
    char* text = js_query_json();
    const nlohmann::json j = nlohmann::json::parse(std::string(text), nullptr, false);
    std::free(text);
    std::map<std::string, std::string> query;
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            if (v.is_string()) query[k] = v.get<std::string>();
        }
    }
    if (query.empty()) return a;
    a.any = true;
    a.place = ui::read_place(query, p.player.catalog(), current, p.state.view.lang);
    return a;
}

}  // namespace

int main() {
    static Page page;  // lives as long as the page
    g_page = &page;
    Page& p = page;
    if (!glfwInit()) {
        std::fprintf(stderr, "shadestep: glfwInit failed\n");
        return 1;
    }
    p.state.view.lang = js_browser_is_portuguese() ? Language::pt : Language::en;

    // The saved state's lesson and step (and its view), else the first lesson.
    p.player.set_catalog(ui::list_lessons(kLessonsDir));
    fs::path lesson_file;
    std::size_t lesson_step = 0;
    std::optional<ui::SceneControls> saved_controls;
    bool saved_recording_step = false;
    if (char* saved = js_load_state()) {
        const std::string text(saved);
        std::free(saved);
        const Result<nlohmann::json> j = parse_json_object(text, "localStorage", "state");
        ui::ViewState restored = p.state.view;
        if (j) {
            Result<ui::LoadedState> loaded = ui::state_from_json(*j, "localStorage", &restored, ui::SceneControls{});
            std::error_code ec;
            if (loaded && !loaded->lesson.empty() && fs::exists(loaded->lesson, ec)) {
                p.state.view = restored;
                lesson_file = loaded->lesson;
                lesson_step = loaded->lesson_step;
                saved_controls = loaded->controls;
                saved_recording_step = loaded->has_step;
            }
        }
    }
    p.state.state_path = "/tmp/shadestep-state.json";
    // The address's place comes before the saved one (its lesson's controls are not the saved ones).
    const AddressPlace address = read_address(p, lesson_file);
    if (address.place.lang) p.state.view.lang = *address.place.lang;
    if (address.place.named && !address.place.lesson.empty()) {
        if (address.place.lesson != lesson_file || address.place.step != lesson_step) {
            saved_controls.reset();
            saved_recording_step = false;
        }
        lesson_file = address.place.lesson;
        lesson_step = address.place.step;
    }
    if (lesson_file.empty()) {
        for (const ui::LessonEntry& e : p.player.catalog()) {
            if (e.error.empty()) {
                lesson_file = e.file;
                break;
            }
        }
    }
    if (lesson_file.empty()) {
        std::fprintf(stderr, "shadestep: no lesson in %s\n", kLessonsDir);
        return 1;
    }
    if (Result<bool> opened = p.player.open(lesson_file, lesson_step, p.session, &p.state.view); !opened) {
        std::fprintf(stderr, "shadestep: %s\n", opened.error().message().c_str());
        return 1;
    }
    if (saved_controls) {
        ui::SceneControls c = *saved_controls;
        c.is_gaussian = p.session.controls().is_gaussian;
        c.mesh_type = p.session.controls().mesh_type;
        if (!c.is_gaussian) {
            c.normals = p.session.controls().normals;
            c.mesh_size = p.session.controls().mesh_size;
        }
        p.session.set_controls(c);
        if (saved_recording_step) p.player.keep_recording_step();
    }
    if (address.any) {
        // A link to a lesson step without a tab shows the step (not the saved tab).
        if (address.place.tab || address.place.named) p.state.view.tab = address.place.tab.value_or(ui::Tab::step);
        p.place_pixel = address.place.pixel;
        p.place_pending = true;
        p.state.message = address.place.message;
        if (!p.state.message.empty()) js_status(p.state.message.c_str());
    }
    p.awake_until_ms = emscripten_get_now() + 2 * kAwakeMs;

    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    p.window = glfwCreateWindow(js_canvas_width(), js_canvas_height(), "shadestep", nullptr, nullptr);
    if (p.window == nullptr) {
        std::fprintf(stderr, "shadestep: cannot create a WebGL2 context\n");
        return 1;
    }
    glfwMakeContextCurrent(p.window);
    glfwSetWindowUserPointer(p.window, &p);
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, &p, EM_FALSE, on_resize);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // MEMFS does not persist; the state lives in localStorage
    ImGui_ImplGlfw_InitForOpenGL(p.window, true);
    // The keyboard and the focus come to the page, which queues them for ImGui (ui/input_queue.hpp):
    // these replace the backend's own callbacks; the mouse's stay the backend's.
    glfwSetKeyCallback(p.window, on_key);
    glfwSetCharCallback(p.window, on_char);
    glfwSetWindowFocusCallback(p.window, on_focus);
    ImGui_ImplOpenGL3_Init("#version 300 es");
    p.frame = std::make_unique<app::WorkspaceFrame>(p.window, &p.session, &p.player, &p.state, &p.keys, &p.input, app::FrameOptions{});
    emscripten_set_main_loop(frame, 0, false);
    return 0;
}
