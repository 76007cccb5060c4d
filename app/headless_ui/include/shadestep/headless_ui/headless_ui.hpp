// Render Dear ImGui frames off-screen: an OSMesa context (shadestep::gl::create_headless_context)
// and ImGui's OpenGL 2 backend, read back into a Framebuffer (rows bottom-up). One instance owns
// one ImGui context and one GL context, both current on the creating thread only.
#pragma once

#include "shadestep/error.hpp"
#include "gl_texture_store.hpp"
#include "shadestep/gl/headless_context.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/texture.hpp"
#include "shadestep/ui/theme.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

struct ImGuiContext;

namespace shadestep::headless_ui {

class HeadlessUi {
public:
    // A context of max_width x max_height; frames may be that size or smaller.
    static Result<std::unique_ptr<HeadlessUi>> create(int max_width, int max_height);
    ~HeadlessUi();
    HeadlessUi(const HeadlessUi&) = delete;
    HeadlessUi& operator=(const HeadlessUi&) = delete;

    // One ImGui frame of w x h pixels: NewFrame, build_ui(), Render, read back. `dt` is the
    // frame's DeltaTime. Fails if the UI left ImGui in an inconsistent state (an unbalanced
    // Begin/End or Push/Pop, which ImGui's error recovery reports), naming the problem.
    Result<Framebuffer> frame(int w, int h, const std::function<void()>& build_ui, float dt = 1.0f / 60.0f);
    // Rebuild the font atlas (presentation scale) and its texture. Returns build_fonts' warning.
    std::string set_fonts(const ui::FontOptions& options);
    // Mouse input for the next frame (screen pixels, top-left origin).
    void set_mouse(float x, float y, bool left_down);

    ui::TextureStore& textures() { return textures_; }
    ImGuiContext* imgui() { return imgui_; }
    // The last frame's timings: building the UI and drawing it (glFinish included) - what a
    // window does per frame - apart from reading the pixels back, which only export needs.
    double last_frame_ms() const { return last_frame_ms_; }          // build + draw, wall clock
    double last_frame_cpu_ms() const { return last_frame_cpu_ms_; }  // the same, this thread's CPU time
    double last_read_back_ms() const { return last_read_back_ms_; }  // glReadPixels into the Framebuffer

private:
    HeadlessUi() = default;
    std::unique_ptr<gl::HeadlessContext> gl_;
    ImGuiContext* imgui_ = nullptr;
    GlTextureStore textures_;
    int max_w_ = 0, max_h_ = 0;
    float mouse_x_ = -1, mouse_y_ = -1;
    bool mouse_down_ = false;
    double last_frame_ms_ = 0;
    double last_frame_cpu_ms_ = 0;
    double last_read_back_ms_ = 0;
};

// The OpenGL reference for a session, drawn with shadestep::gl::gl_render in a context of its
// own on the calling (worker) thread.
ui::ReferenceRenderer gl_reference_renderer();

}  // namespace shadestep::headless_ui
