#include "view_app.hpp"

#include "cli_reference.hpp"
#include "error_window.hpp"
#include "glfw_keys.hpp"
#include "png.hpp"
#include "workspace_frame.hpp"
#include "x11_key_times.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/error_words.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/paths.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/settings.hpp"
#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/workspace.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <array>
#include <utility>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <thread>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::view {

namespace {

struct App {
    ui::AppState state;
    std::vector<ui::Key> keys;  // pressed since the last frame: the next frame's (ui::Workspace)
    GLFWwindow* window = nullptr;
    int windowed_x = 100, windowed_y = 100, windowed_w = 1280, windowed_h = 800;
    bool is_fullscreen = false;
    // What ImGui gets of the keyboard, one change per key per frame, fed before each NewFrame.
    ui::InputQueue input;
    // Each queued key press gets a time of its own before GLFW reads it (x11_key_times.hpp).
    KeyPressTimes press_times;
    // The remembered settings (ui/settings.hpp): their file ("" = none, or a write failed) and
    // what it holds now.
    std::filesystem::path settings_file;
    ui::Settings settings_saved;
};

// --- Remembered settings ----------------------------------------------------------------------

// The settings from the environment's file, or the first launch's (the locale's language). A file
// that does not load is one line on stderr and in the status line; the defaults then apply.
ui::Settings read_settings(App* app) {
    const Language locale = ui::language_of_locale(std::getenv("LC_ALL"), std::getenv("LC_MESSAGES"), std::getenv("LANG"));
    const ui::Settings first = ui::first_launch_settings(locale);
    app->settings_file = ui::settings_path(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME"));
    Result<std::optional<ui::Settings>> read = ui::load_settings_file(app->settings_file, first);
    if (!read) {
        std::fprintf(stderr, "shadestep-view: %s; using the default settings\n", read.error().message().c_str());
        app->state.message = ui::format(ui::tr(first.lang, ui::Text::message_settings_not_read), ui::error_line(read.error(), first.lang).c_str());
        app->settings_saved = ui::Settings{};  // differs from what the window will have: rewritten at the first change or exit
        return first;
    }
    app->settings_saved = read->value_or(ui::Settings{});
    return read->value_or(first);
}

// The language and the modes before the state file and the command line (which override them).
void apply_settings(const ui::Settings& s, ui::ViewState* view) {
    view->lang = s.lang;
    view->clicker = s.clicker;
    if (s.presentation) {  // as the P key does
        view->presentation = true;
        view->panels.controls = false;
        view->scale = std::max(view->scale, 2.0f);
    }
}

// The settings as the window stands now; the window's windowed size only with `with_size` (a
// resize writes at exit, not at every frame of a drag).
ui::Settings current_settings(const App& app, bool with_size) {
    ui::Settings s;
    s.lang = app.state.view.lang;
    s.presentation = app.state.view.presentation;
    s.clicker = app.state.view.clicker;
    s.window_width = app.settings_saved.window_width;
    s.window_height = app.settings_saved.window_height;
    if (with_size) {
        int w = app.windowed_w, h = app.windowed_h;
        if (!app.is_fullscreen && app.window != nullptr) glfwGetWindowSize(app.window, &w, &h);
        if (w >= ui::kMinWindowWidth && h >= ui::kMinWindowHeight) {
            s.window_width = std::min(w, ui::kMaxWindowSide);
            s.window_height = std::min(h, ui::kMaxWindowSide);
        }
    }
    return s;
}

// Written atomically when they changed (each frame: the language and modes; at exit: the size too).
void remember_settings(App* app, bool with_size) {
    if (app->settings_file.empty()) return;
    const ui::Settings now = current_settings(*app, with_size);
    if (now == app->settings_saved) return;
    if (const Result<bool> w = ui::save_settings_file(app->settings_file, now); !w) {
        std::fprintf(stderr, "shadestep-view: settings not saved: %s\n", w.error().message().c_str());
        app->settings_file.clear();  // one line, not one a frame
        return;
    }
    app->settings_saved = now;
}

// The window's size: --size as given; else the remembered one, else 1280x800, within the
// primary monitor's work area (a 1024x768 projector gets a window that fits it).
std::pair<int, int> window_size(const ViewOptions& o, const ui::Settings& s) {
    if (o.width > 0 && o.height > 0) return {o.width, o.height};
    int w = s.window_width > 0 ? s.window_width : 1280, h = s.window_height > 0 ? s.window_height : 800;
    int ax = 0, ay = 0, aw = 0, ah = 0;
    if (GLFWmonitor* m = glfwGetPrimaryMonitor()) glfwGetMonitorWorkarea(m, &ax, &ay, &aw, &ah);
    if (aw >= ui::kMinWindowWidth && ah >= ui::kMinWindowHeight) {
        w = std::min(w, aw);
        h = std::min(h, ah);
    }
    return {w, h};
}

bool is_modifier(int key) { return shadestep::app::glfw_modifier(key) != 0; }
static_assert(ImGuiKeyModFlags_Ctrl == 1 << 0 && ImGuiKeyModFlags_Shift == 1 << 1 && ImGuiKeyModFlags_Alt == 1 << 2 &&
                  ImGuiKeyModFlags_Super == 1 << 3,
              "glfw_modifier's flags are ImGui's");

// Every key comes here first; ImGui sees only what is handed to it. In stepping (the default) the
// widgets get no key, unless a field the mouse opened is being edited (then it gets the keys but
// Tab and Esc). In widget mode (Tab) ImGui gets every key but Tab, Esc, F11, F12 and Ctrl+Q.
// Tab and Esc never reach a widget: they return the keyboard to stepping (Esc also cancels the
// edit of a field), so no field ever starts editing on Tab and no stepping key types into one.
void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
    auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
    const bool have_imgui = ImGui::GetCurrentContext() != nullptr;
    if (app == nullptr) return;
    auto to_imgui = [&] {
        if (!have_imgui || action == GLFW_REPEAT) return;  // ImGui repeats a held key itself
        app->input.key(key, action == GLFW_PRESS, shadestep::app::glfw_modifier(key));
    };
    if (action == GLFW_RELEASE || is_modifier(key)) {  // ImGui's key-down table and modifiers stay true
        to_imgui();
        return;
    }
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL) != 0) {  // Ctrl+Q: quit, also while the widgets have the keyboard
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        return;
    }
    // The mode as it stands after the keys queued for the next frame (Esc then S typed within one
    // frame: S is a stepping-mode key already).
    const bool widgets_now = app->state.modes.keyboard_controls;
    bool widgets = widgets_now;
    for (ui::Key k : app->keys) {
        if (k == ui::Key::escape) widgets = false;
        if (k == ui::Key::keyboard_controls) widgets = !widgets;
    }
    const bool editing = have_imgui && ImGui::GetIO().WantTextInput && widgets == widgets_now;
    if (key == GLFW_KEY_TAB) {
        // Widget mode or an edit: back to stepping; stepping: into widget mode.
        app->keys.push_back(widgets || editing ? ui::Key::escape : ui::Key::keyboard_controls);
        return;
    }
    if (key == GLFW_KEY_ESCAPE) {
        if (editing) to_imgui();  // the field drops what was typed
        app->keys.push_back(ui::Key::escape);
        return;
    }
    if (key == GLFW_KEY_F11 || key == GLFW_KEY_F12) {
        app->keys.push_back(key == GLFW_KEY_F11 ? ui::Key::fullscreen : ui::Key::screenshot);
        return;
    }
    if (widgets || editing) {  // the widgets' keys
        to_imgui();
        return;
    }
    if ((mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) != 0) return;
    // The other keys through the table shared with the page ("?" and F1 open the key table).
    if (const std::optional<ui::Key> k = shadestep::app::key_of_glfw(key)) app->keys.push_back(*k);
}

// Characters reach a field only while the widgets have the keyboard or a field is being edited.
void on_char(GLFWwindow* window, unsigned int c) {
    auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
    if (app == nullptr || ImGui::GetCurrentContext() == nullptr) return;
    if (app->state.modes.keyboard_controls || ImGui::GetIO().WantTextInput) app->input.character(c);
}

// A focus change reaches ImGui in the queue's order, between frames (a fullscreen switch moves
// the focus while keys are still on their way).
void on_focus(GLFWwindow* window, int focused) {
    auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
    if (app != nullptr) app->input.focus(focused != 0);
}

void set_fullscreen(App* app, bool on) {
    if (on == app->is_fullscreen) return;
    if (on) {
        glfwGetWindowPos(app->window, &app->windowed_x, &app->windowed_y);
        glfwGetWindowSize(app->window, &app->windowed_w, &app->windowed_h);
        GLFWmonitor* monitor = glfwGetPrimaryMonitor();
        const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
        if (mode == nullptr) return;
        glfwSetWindowMonitor(app->window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    } else {
        glfwSetWindowMonitor(app->window, nullptr, app->windowed_x, app->windowed_y, app->windowed_w, app->windowed_h, 0);
    }
    app->is_fullscreen = on;
}

double cpu_ms(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}
double thread_cpu_ms() { return cpu_ms(CLOCK_THREAD_CPUTIME_ID); }

// The back buffer as a PNG (written atomically: a failed write leaves no file).
Result<bool> write_back_buffer(const std::filesystem::path& path, int width, int height) {
    return io::write_png(path, shadestep::app::read_back_buffer(width, height));
}

// F12's file: DIR/shadestep-NAME-step-N.png, with -2, -3... rather than overwriting an earlier one.
std::filesystem::path screenshot_path(const std::filesystem::path& dir, const std::filesystem::path& shown, std::size_t step) {
    const std::filesystem::path name = shadestep::app::screenshot_name(shown, step);
    const std::string base = name.stem().string();
    std::filesystem::path p = dir / name;
    std::error_code ec;
    for (int n = 2; std::filesystem::exists(p, ec) && n < 10000; ++n) p = dir / (base + "-" + std::to_string(n) + ".png");
    return p;
}

struct FrameStats {
    std::vector<double> work_ms;  // poll + build + render + glFinish (wall clock, or the UI thread's CPU time)
    void print(const char* what) const {
        if (work_ms.empty()) return;
        std::vector<double> v = work_ms;
        std::sort(v.begin(), v.end());
        double sum = 0;
        for (double x : v) sum += x;
        const auto pct = [&](double p) { return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))]; };
        const std::size_t over = std::size_t(std::count_if(v.begin(), v.end(), [](double x) { return x > 16.7; }));
        std::printf("frame times (%s): %zu frames, mean %.2f ms, median %.2f ms, p95 %.2f ms, max %.2f ms, %zu over 16.7 ms\n",
                    what, v.size(), sum / double(v.size()), pct(0.5), pct(0.95), v.back(), over);
    }
};

// How long a control change takes to show its image (and its recording) in
// this window. Each new request's generation is noted when the frame sees it; a frame whose
// view holds the image (or the recording) of a newer generation than the last one shown adds
// the time from that generation's request to the end of the frame that draws it.
class ImageLatency {
public:
    using Clock = std::chrono::steady_clock;
    explicit ImageLatency(std::uint64_t ignore_up_to) : image_shown_(ignore_up_to), recording_shown_(ignore_up_to), noted_(ignore_up_to) {}
    void note_request(std::uint64_t generation, Clock::time_point now) {
        if (generation <= noted_) return;
        requested_[generation] = now;
        noted_ = generation;
        ++requests_;
    }
    void note_view(const ui::Snapshot& v, Clock::time_point now) {
        const auto at = requested_.find(v.generation);
        if (at == requested_.end()) return;
        if (v.image && v.generation > image_shown_) {
            image_ms_.push_back(ms(now - at->second));
            if (last_image_) between_ms_.push_back(ms(now - *last_image_));
            last_image_ = now;
            image_shown_ = v.generation;
        }
        if (v.traced && v.generation > recording_shown_) {
            recording_ms_.push_back(ms(now - at->second));
            recording_shown_ = v.generation;
        }
        // Requests older than the newest shown recording can land no more.
        requested_.erase(requested_.begin(), requested_.lower_bound(std::min(image_shown_, recording_shown_)));
    }
    void print() const {
        std::printf("new images: %zu of %zu requests shown; request to image: %s; between new images: %s; "
                    "request to recording: %s (%zu recordings)\n",
                    image_ms_.size(), requests_, summary(image_ms_).c_str(), summary(between_ms_).c_str(),
                    summary(recording_ms_).c_str(), recording_ms_.size());
    }

private:
    static double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }
    static std::string summary(std::vector<double> v) {
        if (v.empty()) return "none";
        std::sort(v.begin(), v.end());
        char buf[96];
        std::snprintf(buf, sizeof buf, "median %.0f ms, max %.0f ms", v[(v.size() - 1) / 2], v.back());
        return buf;
    }
    std::uint64_t image_shown_, recording_shown_, noted_;
    std::size_t requests_ = 0;
    std::map<std::uint64_t, Clock::time_point> requested_;
    std::optional<Clock::time_point> last_image_;
    std::vector<double> image_ms_, between_ms_, recording_ms_;
};

// A display and GLFW, or the exit code (2) after saying where the headless path is.
std::optional<int> start_glfw() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || *display == 0) && (wayland == nullptr || *wayland == 0)) {
        std::fprintf(stderr, "shadestep-view: no display (DISPLAY is not set); %s\n", kNoWindowHint);
        return 2;
    }
    if (!glfwInit()) {
        std::fprintf(stderr, "shadestep-view: cannot open a window (glfwInit failed: no usable display); %s\n", kNoWindowHint);
        return 2;
    }
    return std::nullopt;
}

// What the window opens: the command line's lesson or scene, else the state file's lesson or
// scene, else the first lesson of lessons/ (chosen later, from the catalog).
struct Startup {
    std::filesystem::path scene, lesson_file;
    std::size_t lesson_step = 0;
    std::optional<ui::LoadedState> loaded_state;
    bool from_state = false;  // the state file's own lesson / scene is opened: its view, step and controls apply
};

Result<Startup> choose_startup(const ViewOptions& o, ui::AppState* state) {
    Startup st;
    if (!o.state.empty()) {
        state->state_path = o.state;
        std::error_code ec;
        if (std::filesystem::exists(o.state, ec)) {
            Result<ui::LoadedState> loaded = ui::load_state_file(o.state, &state->view, ui::SceneControls{});
            if (!loaded) return loaded.error();
            st.loaded_state = *loaded;
        }
    }
    const std::optional<ui::LoadedState>& ls = st.loaded_state;
    if (!o.scene.empty()) {
        if (ui::is_lesson_file(o.scene)) {
            st.lesson_file = o.scene;
            std::error_code ec;
            if (ls && !ls->lesson.empty() && std::filesystem::equivalent(ls->lesson, o.scene, ec)) {
                st.lesson_step = ls->lesson_step;
                st.from_state = true;
            }
        } else {
            st.scene = o.scene;
            st.from_state = ls && ls->lesson.empty();
        }
    } else if (ls && !ls->lesson.empty()) {
        st.lesson_file = ls->lesson;
        st.lesson_step = ls->lesson_step;
        st.from_state = true;
    } else if (ls && !ls->scene.empty()) {
        st.scene = ls->scene;
        st.from_state = true;
    }
    return st;
}

// The lesson catalog (the opened lesson's folder, or the one beside the executable), the
// default lesson when nothing was named, and the lesson or scene opened; true, or why not.
Result<bool> open_startup(Startup* st, const std::filesystem::path& exe_dir, ui::LessonPlayer* player, ui::Session* session,
                         ui::ViewState* state) {
    std::filesystem::path lessons_dir;
    for (const std::filesystem::path& d : ui::lesson_dirs(exe_dir)) {
        std::error_code ec;
        if (std::filesystem::is_directory(d / "scenes", ec)) {
            lessons_dir = std::filesystem::weakly_canonical(d, ec);
            break;
        }
    }
    if (!st->lesson_file.empty()) lessons_dir = st->lesson_file.parent_path();
    if (!lessons_dir.empty()) player->set_catalog(ui::list_lessons(lessons_dir));
    if (st->scene.empty() && st->lesson_file.empty()) {
        for (const ui::LessonEntry& e : player->catalog()) {
            if (e.error.empty()) {
                st->lesson_file = e.file;
                break;
            }
        }
        if (st->lesson_file.empty())
            return reason_only("no lesson found near " + exe_dir.string() +
                               " (looked in ../../lessons, ../lessons, ../share/shadestep/lessons); give a lesson or scene file");
    }
    if (!st->lesson_file.empty()) return player->open(st->lesson_file, st->lesson_step, *session, state);
    return session->open(st->scene);
}

// The state file's view of the opened lesson step or scene, read again over what the step set,
// then the command line's scale and presentation mode.
void apply_state_and_options(const ViewOptions& o, const Startup& st, ui::LessonPlayer* player, ui::Session* session,
                             ui::ViewState* state) {
    std::optional<ui::SceneControls> state_controls;
    if (st.from_state && st.loaded_state) {
        if (Result<ui::LoadedState> again = ui::load_state_file(o.state, state, ui::SceneControls{}); again) {
            state_controls = again->controls;
            if (again->has_step) player->keep_recording_step();
        }
    }
    if (state_controls) {
        ui::SceneControls c = *state_controls;
        c.is_gaussian = session->controls().is_gaussian;
        c.mesh_type = session->controls().mesh_type;
        if (!c.is_gaussian) {
            c.normals = session->controls().normals;
            c.mesh_size = session->controls().mesh_size;
        }
        session->set_controls(c);
    }
    if (o.scale > 0) state->scale = o.scale;
    if (o.presentation) {
        state->presentation = true;
        state->panels.controls = false;  // as the P key does: the projector needs the room
        if (o.scale <= 0) state->scale = std::max(state->scale, 2.0f);
    }
    if (o.clicker) state->clicker = true;  // --clicker
}

// The OpenGL 3.3 window with ImGui on it (the keys and characters come to the app first, which
// hands ImGui only the widgets' ones). False, after saying why, when there is none.
bool create_window(const ViewOptions& o, App* app, const std::string& title, std::pair<int, int> size) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    app->windowed_w = size.first;
    app->windowed_h = size.second;
    app->window = glfwCreateWindow(size.first, size.second, title.c_str(), nullptr, nullptr);
    if (app->window == nullptr) {
        std::fprintf(stderr, "shadestep-view: cannot create an OpenGL 3.3 window; %s\n", kNoWindowHint);
        return false;
    }
    glfwMakeContextCurrent(app->window);
    glfwSwapInterval(o.frames > 0 ? 0 : 1);
    glfwSetWindowUserPointer(app->window, app);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(app->window, true);
    glfwSetKeyCallback(app->window, on_key);
    glfwSetCharCallback(app->window, on_char);
    glfwSetWindowFocusCallback(app->window, on_focus);
    ImGui_ImplOpenGL3_Init("#version 330");
    if (o.fullscreen) set_fullscreen(app, true);
    return true;
}

// The frame loop and what it measures. Each frame is app::WorkspaceFrame's (shared with the
// page); the window adds --keys, --drag-light, F12's file, the batch
// screenshot, the swap, F11 and the timings.
class FrameLoop final : private shadestep::app::FrameHost {
public:
    FrameLoop(const ViewOptions& o, App* app, ui::Session* session, ui::LessonPlayer* player, std::vector<ui::Key> inject,
              std::string title)
        : o_(o), app_(*app), session_(*session), player_(*player), inject_(std::move(inject)),
          frame_(app->window, session, player, &app->state, &app->keys, &app->input,
                 {.title = std::move(title), .skip_empty = o.frames <= 0, .finish = o.frame_times}),
          latency_(session->generation()) {}
    int run();
    void print_frame_times() const;

private:
    using Clock = std::chrono::steady_clock;
    void events_done() override;
    void fonts_fell_back(const std::string& warning) override;
    void workspace_built() override;
    bool last_frame() const { return o_.frames > 0 && frame_index_ == frames_ - 1; }  // --frames' last
    void save_f12_screenshot(int fw, int fh);
    void write_batch_screenshot(int fw, int fh);

    const ViewOptions& o_;
    App& app_;
    ui::Session& session_;
    ui::LessonPlayer& player_;
    std::vector<ui::Key> inject_;
    shadestep::app::WorkspaceFrame frame_;
    int frame_index_ = 0, frames_ = 0;  // this frame's number; with --frames, how many run
    FrameStats stats_, cpu_stats_, period_stats_;
    std::vector<double> triangles_;  // ImGui triangles drawn per frame
    double process_cpu_at_warm_ = 0;  // the process's CPU time (every thread: UI, worker, llvmpipe's)
    float drag_phase_ = 0.0f;
    int exit_code_ = 0;
    ImageLatency latency_;
};

// After the frame's events: an injected key (--keys), the simulated drag (--drag-light), and
// before --screenshot's frame, everything rendered.
void FrameLoop::events_done() {
    if (std::size_t(frame_index_) < inject_.size())
        on_key(app_.window, shadestep::app::glfw_code_of(inject_[std::size_t(frame_index_)]), 0, GLFW_PRESS, 0);
    if (o_.drag_light) {
        ui::SceneControls c = session_.controls();
        drag_phase_ += 0.05f;
        c.light_position.x = 1.0f + 0.5f * std::sin(drag_phase_);
        session_.set_controls(c);
        latency_.note_request(session_.generation(), Clock::now());
    }
    if (last_frame() && !o_.screenshot.empty()) session_.wait_idle();
}

void FrameLoop::fonts_fell_back(const std::string& warning) {
    std::fprintf(stderr, "shadestep-view: %s\n", warning.c_str());
    app_.state.message = ui::format(ui::tr(app_.state.view.lang, ui::Text::message_fonts_fallback), warning.c_str());
}

void FrameLoop::workspace_built() { latency_.note_request(session_.generation(), Clock::now()); }  // a widget's edit this frame

void FrameLoop::save_f12_screenshot(int fw, int fh) {
    const std::filesystem::path shown = shadestep::app::shown_file(player_, session_);
    // Named with the step as the toolbar shows it ("step 10 of 65").
    const std::filesystem::path path = screenshot_path(o_.screenshot_dir, shown, app_.state.view.step + 1);
    const Result<bool> w = write_back_buffer(path, fw, fh);
    const Language lang = app_.state.view.lang;
    app_.state.message = w ? ui::format(ui::tr(lang, ui::Text::message_screenshot_saved), path.string().c_str())
                           : ui::format(ui::tr(lang, ui::Text::message_screenshot_not_saved), ui::error_line(w.error(), lang).c_str());
    if (w) std::printf("screenshot saved to %s\n", path.string().c_str());  // the log's line, in one language for scripts
    else std::fprintf(stderr, "%s\n", w.error().message().c_str());
    std::fflush(w ? stdout : stderr);
}

void FrameLoop::write_batch_screenshot(int fw, int fh) {
    const Result<bool> w = write_back_buffer(o_.screenshot, fw, fh);
    if (!w) {
        std::fprintf(stderr, "shadestep-view: %s\n", w.error().message().c_str());
        exit_code_ = 1;
        return;
    }
    std::printf("screenshot %s (%dx%d, step %zu", o_.screenshot.c_str(), fw, fh, app_.state.view.step);
    if (player_.has_lesson())
        std::printf(", lesson %s step %zu of %zu", player_.file().filename().c_str(), player_.step() + 1, player_.step_count());
    std::printf(")\n");
}

int FrameLoop::run() {
    const bool batch = o_.frames > 0;
    if (!o_.screenshot.empty()) session_.wait_idle();  // a deterministic picture: everything rendered first
    frames_ = batch ? std::max(o_.frames, int(inject_.size()) + 2) : 0;
    Clock::time_point previous_start{};
    const auto first_start = Clock::now();
    for (int frame = 0; !glfwWindowShouldClose(app_.window); ++frame) {
        // Paced: frame k starts at k/60 s, as with a 60 Hz display's vsync (Xvfb has none); a frame
        // that ran late starts the next one at once.
        if (batch && o_.paced) std::this_thread::sleep_until(first_start + std::chrono::microseconds(std::int64_t(frame) * 1000000 / 60));
        const auto t0 = Clock::now();
        if (frame > 0) period_stats_.work_ms.push_back(std::chrono::duration<double, std::milli>(t0 - previous_start).count());
        previous_start = t0;
        const double cpu0 = thread_cpu_ms();
        if (frame == 3) process_cpu_at_warm_ = cpu_ms(CLOCK_PROCESS_CPUTIME_ID);
        frame_index_ = frame;
        separate_queued_key_presses(&app_.press_times);  // the frame starts with glfwPollEvents
        const shadestep::app::FrameResult f = frame_.run(*this);
        if (!f.drawn) {
            glfwWaitEventsTimeout(0.1);  // minimised (0x0 framebuffer): no ImGui frame until it is back
            continue;
        }
        stats_.work_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        cpu_stats_.work_ms.push_back(thread_cpu_ms() - cpu0);
        triangles_.push_back(double(ImGui::GetDrawData()->TotalIdxCount / 3));
        if (o_.frame_delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(o_.frame_delay_ms));
        if (f.requests.screenshot) save_f12_screenshot(f.width, f.height);
        const bool last = last_frame();
        if (last && !o_.screenshot.empty()) write_batch_screenshot(f.width, f.height);
        glfwSwapBuffers(app_.window);
        latency_.note_view(session_.view(), Clock::now());  // what this frame showed
        if (f.requests.toggle_fullscreen) set_fullscreen(&app_, !app_.is_fullscreen);
        remember_settings(&app_, false);  // E, P, clicker mode: written as they change
        if (last) break;
    }
    return exit_code_;
}

void FrameLoop::print_frame_times() const {
    // The first frames build fonts and upload every texture: reported apart.
    FrameStats warm, warm_cpu;
    const std::size_t skip = std::min<std::size_t>(3, stats_.work_ms.size());
    warm.work_ms.assign(stats_.work_ms.begin() + std::ptrdiff_t(skip), stats_.work_ms.end());
    warm_cpu.work_ms.assign(cpu_stats_.work_ms.begin() + std::ptrdiff_t(skip), cpu_stats_.work_ms.end());
    const std::string what = std::string(o_.drag_light ? "dragging the light" : !o_.keys.empty() ? "after --keys" : "idle") +
                             (o_.paced ? ", paced at 60 Hz" : ", back to back");
    warm.print((what + ", wall clock").c_str());
    warm_cpu.print((what + ", UI-thread CPU").c_str());
    // Start to start: the work above plus the buffer swap (the copy to the X server).
    FrameStats warm_period;
    if (!o_.paced && period_stats_.work_ms.size() > skip)  // paced, the period is the pacing's
        warm_period.work_ms.assign(period_stats_.work_ms.begin() + std::ptrdiff_t(skip), period_stats_.work_ms.end());
    warm_period.print((what + ", frame period with the swap").c_str());
    double tri = 0;
    for (std::size_t i = skip; i < triangles_.size(); ++i) tri += triangles_[i];
    if (triangles_.size() > skip) {
        const double n = double(triangles_.size() - skip);
        std::printf("triangles drawn per frame: mean %.0f; process CPU time per frame (all threads): %.2f ms\n", tri / n,
                    (cpu_ms(CLOCK_PROCESS_CPUTIME_ID) - process_cpu_at_warm_) / n);
    }
    latency_.print();
}

}  // namespace

int run_view(const ViewOptions& o) {
    const std::filesystem::path exe_dir = ui::executable_dir();
    if (const std::optional<int> no_window = start_glfw()) return *no_window;  // a display first

    App app;
    ui::Session session(cli_reference_renderer(exe_dir / "shadestep"));
    session.set_reference_delay(std::chrono::milliseconds(300));  // after a drag settles
    if (o.no_preview) session.set_preview_min_polygons(~std::size_t(0));
    ui::LessonPlayer player;
    // The CLI's line on stderr; the window's in the student's language (ui/error_words.hpp).
    auto quit = [&](const InputError& error) {
        std::fprintf(stderr, "shadestep-view: %s\n", error.message().c_str());
        std::fflush(stderr);
        if (o.error_window) show_error_window(ui::error_line(error, app.state.view.lang), app.state.view.lang);
        glfwTerminate();
        return 2;
    };
    const ui::Settings settings = read_settings(&app);
    apply_settings(settings, &app.state.view);
    Result<Startup> startup = choose_startup(o, &app.state);
    if (!startup) return quit(startup.error());
    Startup st = *startup;
    if (const Result<bool> opened = open_startup(&st, exe_dir, &player, &session, &app.state.view); !opened)
        return quit(opened.error());
    apply_state_and_options(o, st, &player, &session, &app.state.view);
    std::vector<ui::Key> inject;
    if (!o.keys.empty()) {
        Result<std::vector<ui::Key>> keys = ui::parse_key_list(o.keys);
        if (!keys) return quit(keys.error());
        inject = *keys;
    }
    const std::string title = shadestep::app::window_title(st.lesson_file.empty() ? st.scene : st.lesson_file);
    if (!create_window(o, &app, title, window_size(o, settings))) {
        glfwTerminate();
        return 2;
    }
    int exit_code = 0;
    {
        FrameLoop loop(o, &app, &session, &player, std::move(inject), title);
        exit_code = loop.run();
        if (o.frame_times) loop.print_frame_times();
    }
    remember_settings(&app, true);  // at exit, with the window's size
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(app.window);
    glfwTerminate();
    return exit_code;
}

}  // namespace shadestep::view
