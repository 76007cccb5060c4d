#include "shadestep/headless_ui/headless_ui.hpp"

#include <GL/gl.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <backends/imgui_impl_opengl2.h>

#include <chrono>
#include <ctime>
#include <cstdarg>
#include <cstdio>

namespace shadestep::headless_ui {

Result<std::unique_ptr<HeadlessUi>> HeadlessUi::create(int max_width, int max_height) {
    auto ctx = gl::create_headless_context(max_width, max_height);
    if (!ctx) return ctx.error();
    std::unique_ptr<HeadlessUi> ui(new HeadlessUi());
    ui->gl_ = std::move(*ctx);
    ui->max_w_ = max_width;
    ui->max_h_ = max_height;
    IMGUI_CHECKVERSION();
    ui->imgui_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(ui->imgui_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    ImGui_ImplOpenGL2_Init();
    return ui;
}

HeadlessUi::~HeadlessUi() {
    if (imgui_ != nullptr) {
        gl_->make_current();
        ImGui::SetCurrentContext(imgui_);
        ImGui_ImplOpenGL2_Shutdown();
        ImGui::DestroyContext(imgui_);
    }
}

std::string HeadlessUi::set_fonts(const ui::FontOptions& options) {
    gl_->make_current();
    ImGui::SetCurrentContext(imgui_);
    ImGui_ImplOpenGL2_DestroyFontsTexture();
    std::string warning = ui::build_fonts(options);
    ImGui_ImplOpenGL2_CreateFontsTexture();
    return warning;
}

void HeadlessUi::set_mouse(float x, float y, bool left_down) {
    mouse_x_ = x;
    mouse_y_ = y;
    mouse_down_ = left_down;
}

namespace {
struct ErrorLog {
    std::string text;
};
void log_error(void* user, const char* fmt, ...) {
    auto* log = static_cast<ErrorLog*>(user);
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    if (!log->text.empty()) log->text += "; ";
    log->text += buf;
}
}  // namespace

Result<Framebuffer> HeadlessUi::frame(int w, int h, const std::function<void()>& build_ui, float dt) {
    if (w <= 0 || h <= 0 || w > max_w_ || h > max_h_) {
        return reason_only("frame size " + std::to_string(w) + "x" + std::to_string(h) + " outside the context's " +
                           std::to_string(max_w_) + "x" + std::to_string(max_h_));
    }
    const auto t0 = std::chrono::steady_clock::now();
    timespec c0{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    gl_->make_current();
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(w), float(h));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = dt > 0 ? dt : 1.0f / 60.0f;
    io.MousePos = ImVec2(mouse_x_, mouse_y_);
    io.MouseDown[0] = mouse_down_;
    ImGui_ImplOpenGL2_NewFrame();
    ImGui::NewFrame();
    build_ui();
    ErrorLog log;
    ImGui::ErrorCheckEndFrameRecover(log_error, &log);
    ImGui::Render();
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    // The style's window background: the workspace's tiled panels draw none of their own.
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    glFinish();
    const auto t1 = std::chrono::steady_clock::now();
    timespec c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    last_frame_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
    last_frame_cpu_ms_ = double(c1.tv_sec - c0.tv_sec) * 1e3 + double(c1.tv_nsec - c0.tv_nsec) * 1e-6;
    Framebuffer full = gl_->read_back();
    Framebuffer out;
    if (w == full.width && h == full.height) {
        out = std::move(full);
    } else {
        out = Framebuffer(w, h, Rgba8{});
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) out.at(x, y) = full.at(x, y);
        }
    }
    last_read_back_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    if (!log.text.empty()) return InputError{"", "ImGui", "the UI left ImGui inconsistent: " + log.text};
    return out;
}

}  // namespace shadestep::headless_ui
