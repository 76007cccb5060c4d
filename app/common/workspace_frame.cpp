#include "workspace_frame.hpp"

#include "shadestep/ui/theme.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <GL/gl.h>  // GL 1.x entry points only: desktop libGL and emscripten's WebGL2 both have them
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <utility>

namespace shadestep::app {

WorkspaceFrame::WorkspaceFrame(GLFWwindow* window, ui::Session* session, ui::LessonPlayer* player, ui::AppState* state,
                               std::vector<ui::Key>* keys, ui::InputQueue* input, FrameOptions options)
    : window_(window), session_(*session), player_(*player), state_(*state), keys_(*keys), input_(*input), options_(options),
      shown_title_(std::move(options.title)) {}

void WorkspaceFrame::rebuild_fonts(FrameHost& host) {
    ui::apply_theme(state_.view.presentation, state_.view.scale);
    ui::FontOptions fo;
    fo.scale = state_.view.scale;
    const std::string warning = ui::build_fonts(fo);
    if (!warning.empty()) host.fonts_fell_back(warning);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    rebuild_fonts_ = false;
}

void WorkspaceFrame::follow_title() {
    if (shown_title_.empty()) return;
    const std::string now = window_title(shown_file(player_, session_));
    if (now == shown_title_) return;
    glfwSetWindowTitle(window_, now.c_str());
    shown_title_ = now;
}

FrameResult WorkspaceFrame::run(FrameHost& host) {
    FrameResult frame;
    glfwPollEvents();
    if (rebuild_fonts_) rebuild_fonts(host);
    host.events_done();
    glfwGetFramebufferSize(window_, &frame.width, &frame.height);
    if (options_.skip_empty && (frame.width <= 0 || frame.height <= 0)) return frame;
    follow_title();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    // ImGui 1.86 asserts on a zero delta: headless Chromium's clock can repeat a value.
    if (ImGui::GetIO().DeltaTime <= 0.0f) ImGui::GetIO().DeltaTime = 1.0f / 1000.0f;
    input_.feed(ImGui::GetIO());  // the last change to ImGui's input before its frame (input_queue.hpp)
    ImGui::NewFrame();
    frame.requests = ui::Workspace(session_, &state_, keys_, textures_, &cache_, &player_);
    keys_.clear();
    rebuild_fonts_ = frame.requests.rebuild_fonts;
    ImGui::Render();
    host.workspace_built();
    glViewport(0, 0, frame.width, frame.height);
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (options_.finish) glFinish();
    frame.drawn = true;
    return frame;
}

std::filesystem::path shown_file(const ui::LessonPlayer& player, const ui::Session& session) {
    return player.has_lesson() ? player.file() : session.path();
}

std::string window_title(const std::filesystem::path& shown) { return "shadestep - " + shown.filename().string(); }

std::string screenshot_name(const std::filesystem::path& shown, std::size_t shown_step) {
    return "shadestep-" + shown.stem().string() + "-step-" + std::to_string(shown_step) + ".png";
}

Framebuffer read_back_buffer(int width, int height) {
    Framebuffer shot(width, height, Rgba8{});
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, shot.color.data());
    for (Rgba8& c : shot.color) c.a = 255;
    return shot;
}

}  // namespace shadestep::app
