// Mach bands: the intensity profile along a row, or a line dragged on the picture, for flat, Gouraud and Phong together, its first
// derivative, the polygon edges along the row, and the perceived brightness of a lateral-
// inhibition model; plus the deck's synthetic bands (ramp and staircase).
#pragma once

#include "shadestep/lesson.hpp"
#include "shadestep/ui/profile.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/texture.hpp"

#include <imgui.h>

#include <array>
#include <cstdint>
#include <optional>

namespace shadestep::ui {

struct MachView {
    bool follow_scanline = true;   // the row is the current step's scanline
    int row = 0;                   // the row otherwise (dragged on the thumbnail or the slider)
    int channel = -1;              // -1 luminance, 0 R, 1 G, 2 B
    int x_min = 0, x_max = 0;      // plotted columns [x_min, x_max); x_max <= x_min: the whole row
    std::array<bool, 3> methods{true, true, true};  // which of flat / Gouraud / Phong to plot
    bool derivative = true;        // plot the first derivative
    bool perceived = true;         // plot the lateral-inhibition response
    bool edges = true;             // mark polygon edges
    LateralInhibition model;       // its parameters
    int demo = 0;                  // synthetic bands: 0 ramp, 1 staircase
    int demo_steps = 6;            // staircase steps
    bool compact = false;          // presentation: the model/range options start folded away
    bool along_line = false;       // profile along `line` (dragged on the picture) instead of a row
    ProfileLine line;              // window coordinates; length 0 = not drawn yet
    bool dragging_line = false;    // a drag is drawing it (not saved)
    int scroll_lines = 0;          // J / U: lines to scroll on the next frame (not saved)
    float scroll_y = 0.0f;         // written by MachPanel
    ImVec2 thumb_min{0, 0}, thumb_max{0, 0};  // written by MachPanel: the picture on screen
};

struct MachData {
    const Snapshot* snapshot = nullptr;
    std::array<Texture, 3> images;       // kCompareMethods, for the thumbnail
    std::optional<int> current_row;      // the current step's scanline y
    std::optional<int> current_x;        // the current step's pixel x
    Language lang = Language::pt;        // the UI's language (ViewState::lang)
};

// How the panel draws each curve: a method's curves share its colour (the
// Okabe-Ito method colours of the figures; the synthetic demo: grey intensity, vermillion
// perception) and differ by style: intensity and derivative solid, the perceived brightness
// dashed, at the same width and opacity (not "thin" against "wide, faint").
enum class MachCurve { intensity, perceived, derivative };
struct CurveStyle {
    std::uint32_t color = 0;  // IM_COL32 packing, opaque
    float thickness = 2.0f;   // screen pixels
    float dash = 0.0f;        // dash (and gap) length in font sizes; 0: solid
};
// `method`: flat, Gouraud or Phong; none: the synthetic demo's curves.
CurveStyle mach_curve_style(MachCurve curve, std::optional<Method> method);

bool MachPanel(const MachData& data, MachView* view);
// The synthetic-bands demo alone (strip and curves).
bool BandsDemo(MachView* view, Language lang);

}  // namespace shadestep::ui
