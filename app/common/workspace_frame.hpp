// One frame of the visualizer in a GLFW window, as both hosts run it: the window app (app/view,
// desktop GLFW + OpenGL 3) and the page (app/web, emscripten's GLFW + WebGL2). The steps, in
// order: poll the events, rebuild the fonts when the last frame asked, ImGui's new frame, the
// workspace with the keys pressed since the last frame, ImGui's draw over the window's
// background colour. What the two hosts do differently inside a frame comes through FrameHost
// and FrameOptions; what they do with the frame's requests (F12, F11) and the back buffer after
// it (the swap, a file or a download) stays with them. Window code, built by both hosts: only
// what desktop GL and emscripten's GL both have. Not in ui/, which holds no window code.
#pragma once

#include "gl_texture_store.hpp"
#include "shadestep/color.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/input_queue.hpp"
#include "shadestep/ui/keys.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/workspace.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

struct GLFWwindow;

namespace shadestep::app {

// What the window and the page do differently at three points of a frame.
class FrameHost {
public:
    // The events are polled and the fonts rebuilt: the window presses its --keys and moves the
    // light of --drag-light here; the page notes the time (its events' share of the frame).
    virtual void events_done() {}
    // The fonts fell back (build_fonts' warning): each host reports it in its own words.
    virtual void fonts_fell_back(const std::string& warning) = 0;
    // The workspace is built and ImGui's draw data made (ImGui::Render), before the GL draw.
    virtual void workspace_built() {}

protected:
    ~FrameHost() = default;
};

struct FrameOptions {
    // The window's title as created ("shadestep - 06-gouraud-scanline.json"); the title then
    // follows what is open (L / K change the lesson). Empty: the title is not the frame's (the
    // page's is index.html's).
    std::string title;
    bool skip_empty = false;  // no frame while the framebuffer is 0x0 (a minimised window)
    bool finish = false;      // glFinish after the draw, so a frame's time includes the GPU's work
};

struct FrameResult {
    bool drawn = false;          // false: skipped (FrameOptions::skip_empty), nothing else happened
    ui::FrameRequests requests;  // what the frame asks of the host (F12, F11); the fonts are done here
    int width = 0, height = 0;   // the framebuffer drawn
};

// The frame's state kept from one frame to the next: the workspace's cache, its textures, whether
// the fonts need a rebuild, the title shown. The host owns the rest and outlives this.
class WorkspaceFrame {
public:
    // keys: the host's key handler adds the keys pressed since the last frame; each frame takes them.
    // input: what the host's callbacks queued for ImGui (keys, characters, focus); each frame
    // feeds ImGui its share just before ImGui's NewFrame, never later.
    WorkspaceFrame(GLFWwindow* window, ui::Session* session, ui::LessonPlayer* player, ui::AppState* state,
                   std::vector<ui::Key>* keys, ui::InputQueue* input, FrameOptions options);
    FrameResult run(FrameHost& host);

private:
    void rebuild_fonts(FrameHost& host);
    void follow_title();

    GLFWwindow* window_;
    ui::Session& session_;
    ui::LessonPlayer& player_;
    ui::AppState& state_;
    std::vector<ui::Key>& keys_;
    ui::InputQueue& input_;
    FrameOptions options_;
    GlTextureStore textures_;
    ui::WorkspaceCache cache_;
    bool rebuild_fonts_ = true;  // before the first frame, and when a frame asks (ui::FrameRequests)
    std::string shown_title_;    // the window's title now ("": not the frame's)
};

// The lesson open now, or the scene when no lesson is.
std::filesystem::path shown_file(const ui::LessonPlayer& player, const ui::Session& session);

// "shadestep - NAME": the window's title for what is open.
std::string window_title(const std::filesystem::path& shown);

// A screenshot's file name: shadestep-NAME-step-N.png, N the step as the toolbar shows it (from 1).
std::string screenshot_name(const std::filesystem::path& shown, std::size_t shown_step);

// The back buffer as drawn, before the swap, opaque (alpha 255); row 0 the bottom, as Framebuffer's.
Framebuffer read_back_buffer(int width, int height);

}  // namespace shadestep::app
