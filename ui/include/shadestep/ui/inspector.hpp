// The inspector: the deck's formulas for the current step with the numbers substituted
// (formulas.hpp builds the text), the illumination model term by term, the averaged vertex
// normal N_V with its faces, and a small diagram of N, L, V, H at the point.
#pragma once

#include "shadestep/pixel_history.hpp"
#include "shadestep/render.hpp"
#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/stage.hpp"

#include <imgui.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace shadestep::ui {

struct InspectorData {
    const Traced* traced = nullptr;  // null: nothing yet
    const Scene* scene = nullptr;    // its mesh, for N_V
    SceneControls controls;          // the normal option
    std::size_t step = 0;
    std::optional<PixelPick> picked;  // the stage's last click (a miss is explained at the top)
    Language lang = Language::pt;     // the UI's language (ViewState::lang)
    // An open exercise's Concealment (LessonPlayer::concealment): at its place the inspector
    // prints "?" for the answer and what gives it away; null: everything shown.
    const Concealment* hidden = nullptr;
};

struct InspectorView {
    int vertex = 0;             // which vertex of the polygon the lighting/N_V section explains
    bool show_diagram = true;   // the N, L, V, H sketch
    int scroll_lines = 0;       // J / U: lines to scroll the panel by on the next frame (not saved)
    float scroll_y = 0.0f;      // written by the panel: its scroll position
    std::string notice;         // written each frame: the note at the top, if any ("" = none)
    // The shown pixel's history (pixel_history.hpp): a render of its own, made again only when
    // the pixel, the scene's geometry or the image there changes (history_key).
    std::optional<PixelHistory> history;
    std::uint64_t history_key = 0;
};

bool InspectorPanel(const InspectorData& data, InspectorView* view);

// Keyboard scrolling of the current window (J / U): scroll by *lines text lines (then zero them)
// and report the window's scroll position in *scroll_y.
void KeyboardScroll(int* lines, float* scroll_y);

// Draw a formula's lines (headings in the accent colour), numbers as `lang` writes them. A line
// wider than the panel is broken before each " = " (each result on its own, indented line), then
// at spaces: the panel never scrolls sideways.
void FormulaText(const Formula& formula, Language lang);
// One line of text broken that way (in the current font and colour).
void FormulaLineText(std::string_view text);
// printf text with the numbers as `lang` writes them, broken as FormulaLineText does.
void LocalizedText(Language lang, const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
// The N, L, V, H diagram of one evaluation, `side` pixels square, in the current window.
void VectorDiagram(const Illumination& lit, float side, Language lang);

}  // namespace shadestep::ui
