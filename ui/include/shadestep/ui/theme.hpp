// Looks: a dark theme for the desk and a light, high-contrast theme that reads on a projector;
// real TTF fonts (DejaVu) rebuilt at the chosen size, so a 2x or 3x scale is crisp (no
// FontGlobalScale blur). After build_fonts() the app must recreate its backend's font texture.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shadestep/lesson.hpp"  // Language
#include "shadestep/scene.hpp"

#include <cstdint>

struct ImFont;

namespace shadestep::ui {

struct FontOptions {
    std::string sans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";      // UI text
    std::string mono = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";  // formulas (aligned columns)
    float base_size = 16.0f;                                                  // pixels at scale 1
    float scale = 1.0f;                                                       // 1 .. 3
};

// Clear ImGui's font atlas and add the fonts at base_size*scale (font 0 = sans, font 1 = mono).
// A missing file falls back to ImGui's built-in font; the returned text says so ("" = all fine).
std::string build_fonts(const FontOptions& options);
// The mono font for formulas (the default font when it could not be loaded).
ImFont* formula_font();

// A method's colour in the Okabe-Ito colour-blind-safe palette (ui/figures/palette.hpp), as an
// ImGui colour (IM_COL32 packing): the window's plots and legends use the figures' colours.
std::uint32_t method_color(Method method);

// Replace ImGui's style: presentation = light high-contrast, thicker borders; sizes scaled.
void apply_theme(bool presentation, float scale);

// Lines of `text` no wider than `width` (by `measure`), broken only at spaces and at '\n': ImGui's
// TextWrapped also breaks after '.' and ',', which splits a decimal number across two lines
// ("0," / "433" in Portuguese, "0." / "4201" in English). A word wider than `width` stays whole on
// its own line. Each line is [first, second) in `text`, without the space it was broken at.
std::vector<std::pair<std::size_t, std::size_t>> wrap_at_spaces(std::string_view text, float width,
                                                                const std::function<float(std::string_view)>& measure);
// ImGui text wrapped that way to the width left in the window.
void WrappedText(std::string_view text);
void WrappedTextF(const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

// Widgets at `factor` of the current size: the window's font scale and the style's frame
// padding and item spacings (presentation draws the lecturer's toolbar and the lesson panel's
// buttons at desk size, factor 1 / scale). Pop with PopWidgetScale() before the window ends;
// factor 1 sets the font scale back to 1 and pushes nothing else.
void PushWidgetScale(float factor);
void PopWidgetScale(float factor);

// ImGui's CollapsingHeader, whose label wraps instead of making the panel wider than itself
// (ImGui sizes a header's item by its whole label, so a long one scrolls the panel sideways):
// a label that does not fit is drawn wrapped, its first line on the header bar.
bool WrappedCollapsingHeader(const char* label, int flags = 0);

// The next item on this line when `width` more pixels fit in the window, else on the next line.
// Use it instead of SameLine() followed by a NewLine() when the item does not fit: that pair
// counts the item spacing after the last item as content and widens the window by it.
void SameLineIfFits(float width);
// WrappedText in the dim (disabled) text colour.
void DimWrappedText(std::string_view text);
// A tooltip of `text` wrapped at about 30 letters' width (a sentence, not one long line).
void TipWrapped(std::string_view text);
// `text` on one line in a badge of the accent colour (PlotHistogram), black on it, at `factor`
// of the current text size, or smaller until it fits the width left in the window (so the lesson
// panel's "off the lesson step" notice is one line in a small projector's column).
void OneLineBadge(std::string_view text, float factor = 1.0f);

// ImGui's sliders and drags print their value with printf, a decimal point. These print it as
// `lang` writes numbers (pt: "0,50"): ImGui's own value text is not drawn and the localized one
// is drawn in its place, centred in the frame as ImGui centres it. While the field is being
// typed into (Ctrl+click, double click) it is ImGui's text field (ImGui 1.86 takes a decimal
// point there, not a comma). Same arguments and results as ImGui's.
bool LocalizedSliderFloat(Language lang, const char* label, float* v, float v_min, float v_max, const char* format, int flags = 0);
bool LocalizedDragFloat(Language lang, const char* label, float* v, float speed, float v_min, float v_max, const char* format);
// Three drags side by side, the label after them (ImGui's DragFloat3).
bool LocalizedDragFloat3(Language lang, const char* label, float v[3], float speed, float v_min, float v_max, const char* format);
// A colour as three 0..1 drags "R:0,500" "G:..." "B:..." and a swatch (ImGui's ColorEdit3 with
// ImGuiColorEditFlags_Float, without its picker, whose numbers are ImGui's).
bool LocalizedColorEdit3(Language lang, const char* label, float rgb[3]);

}  // namespace shadestep::ui
