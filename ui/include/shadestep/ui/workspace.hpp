// One frame of the whole visualizer: the toolbar, the scene controls, and the tab's panels
// (Step: stage + inspector; Compare; Mach bands), laid out to fill the display. Shared by the
// window app and the headless renderer, so both show the same thing. Call between
// ImGui::NewFrame() and ImGui::Render().
#pragma once

#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/stepping.hpp"
#include "shadestep/ui/texture.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace shadestep::ui {

// UI-thread caches: the partial image and which images are on the GPU already.
struct WorkspaceCache {
    PartialImage partial;
    std::uint64_t partial_uploaded = ~std::uint64_t(0);
    Texture partial_texture;
    std::array<const Framebuffer*, 3> uploaded{};
    std::array<std::uint64_t, 3> uploaded_generation{};
    std::array<Texture, 3> images;
    const Framebuffer* uploaded_reference = nullptr;
    std::uint64_t reference_generation = 0;
    Texture reference, diff;
    const Framebuffer* diff_source = nullptr;
    std::string diff_summary;
    std::optional<CompareStats> diff_stats;
    float toolbar_height = 0.0f;  // last frame's
    bool keyboard_controls = false;  // last frame's AppState::keyboard_controls
    int focus_controls = 0;          // frames left to give the controls the focus (Tab just pressed)
};

// With a lesson player, a lesson panel on the right (when a lesson is open and panels.lesson),
// and the lesson keys (Enter / Backspace, L / K) move through it.
void Workspace(Session& session, AppState* state, TextureStore& textures, WorkspaceCache* cache, LessonPlayer* lesson = nullptr);

}  // namespace shadestep::ui
