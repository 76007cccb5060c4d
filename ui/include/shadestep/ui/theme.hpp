// Looks: a dark theme for the desk and a light, high-contrast theme that reads on a projector;
// real TTF fonts (DejaVu) rebuilt at the chosen size, so a 2x or 3x scale is crisp (no
// FontGlobalScale blur). After build_fonts() the app must recreate its backend's font texture.
#pragma once

#include <string>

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

// Replace ImGui's style: presentation = light high-contrast, thicker borders; sizes scaled.
void apply_theme(bool presentation, float scale);

}  // namespace shadestep::ui
