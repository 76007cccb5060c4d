// Compare: flat, Gouraud and Phong of the same scene side by side, and OpenGL's image with its
// difference heat map when the app could get one. A linked cursor: hovering a pixel in one
// image highlights it in all of them and lists the values.
#pragma once

#include "shadestep/lesson.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/texture.hpp"

#include <array>
#include <optional>

namespace shadestep::ui {

struct CompareView {
    bool show_reference = true;  // the OpenGL image and the diff, when available
    bool hover_valid = false;    // written by the panel: the linked cursor's pixel
    int hover_x = 0, hover_y = 0;
    bool pinned = false;         // a click pins the cursor (keeps listing that pixel)
    // Written by the panel: where the last frame drew the first image (its top-left corner on
    // screen) and at what scale, so pixel (x, y) is at origin + ((x + 0.5) s, (h - y - 0.5) s).
    ImVec2 first_origin{0, 0};
    float scale = 1.0f;
    int scroll_lines = 0;        // J / U: lines to scroll on the next frame (not saved)
    float scroll_y = 0.0f;       // written by the panel
};

struct CompareData {
    const Snapshot* snapshot = nullptr;
    std::array<Texture, 3> images;  // kCompareMethods
    Texture reference;              // OpenGL (empty: none)
    Texture diff;                   // heat map of |core - OpenGL| for the current method
    const Framebuffer* diff_image = nullptr;
    std::string diff_summary;       // compare_images(...).summary()
    std::optional<CompareStats> diff_stats;  // the same numbers, worded in `lang`
    Language lang = Language::pt;   // the UI's language (ViewState::lang)
};

bool ComparePanel(const CompareData& data, CompareView* view);

}  // namespace shadestep::ui
