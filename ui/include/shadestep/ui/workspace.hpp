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
#include <span>
#include <string>

namespace shadestep::ui {

// Where the view is in the recording, in the picture's terms: a re-render
// with another recording (a new mesh size, another scene) puts the view back at the same place.
struct RecordingPlace {
    bool valid = false;
    std::size_t step_count = 0;      // the recording it was taken in
    bool at_end = false;             // End stays End
    StepKind kind = StepKind::polygon;
    int x = 0, y = 0;                // a pixel of the step: its own, its scanline's middle, its polygon's first
    bool has_pixel = false;
    double fraction = 0;             // step / step_count: the last resort
};
RecordingPlace place_of(const Recording& recording, std::size_t step);
// The step of `recording` at `place`: the last step for End; the same pixel's step (its scanline's,
// its polygon's for those kinds), else the nearest pixel's within 16 pixels; else the same fraction.
std::size_t step_at_place(const Recording& recording, const RecordingPlace& place);

// UI-thread caches: the partial image and which images are on the GPU already.
struct WorkspaceCache {
    RecordingPlace place;  // last frame's place (see RecordingPlace)
    std::size_t place_step = 0;  // the step it was taken at
    std::vector<WindowOverride> place_moved;  // the moved vertices of its recording (a drag keeps the place too)
    int middle_row = 0;          // the Mach profile's row at End: the covered rows' middle
    std::uint64_t middle_row_generation = ~std::uint64_t(0);
    std::size_t middle_row_count = 0;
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
    float toolbar_height = 0.0f;  // this frame's, measured before the other panels are laid out
    // The stage while a re-render is made. The fast path's image (a large scene's,
    // before its recording) for the stage, with the stage's background (the clear colour's pixels
    // transparent, as the recording's partial image leaves them), and which image it was made from.
    Texture still;
    const Framebuffer* still_source = nullptr;
    std::uint64_t still_generation = ~std::uint64_t(0);
    Framebuffer still_buffer;
    std::uint64_t partial_generation = ~std::uint64_t(0);  // the recording the partial texture shows
    float outdated_seconds = 0.0f;  // how long the stage has shown an older render than the newest request
    bool keyboard_controls = false;  // last frame's UiModes::keyboard_controls
    MapsCache maps;                  // the Maps tab's map and its texture
    int focus_controls = 0;          // frames left to give the controls the focus (Tab just pressed)
    int pane_tab = -1;               // narrow screens: the tab the pane last followed (-1: none yet)
};

// What a frame asks of the host window, which does it before the next frame (the UI cannot:
// fonts, the back buffer and the window are the host's). Workspace returns it.
struct FrameRequests {
    bool rebuild_fonts = false;      // presentation or the text size changed: apply_theme and build_fonts at view.scale
    bool screenshot = false;         // F12: write this frame, as drawn, to a PNG
    bool toggle_fullscreen = false;  // F11: fullscreen <-> windowed
};

// One frame. `keys` are the keys pressed since the last frame, in order (the host's, or --keys).
// With a lesson player, a lesson panel on the right (when a lesson is open and panels.lesson),
// and the lesson keys (Enter / Backspace, L / K) move through it.
[[nodiscard]] FrameRequests Workspace(Session& session, AppState* state, std::span<const Key> keys, TextureStore& textures,
                                      WorkspaceCache* cache, LessonPlayer* lesson = nullptr);

}  // namespace shadestep::ui
