#include "shadestep/ui/theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace shadestep::ui {

std::string build_fonts(const FontOptions& o) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const float px = o.base_size * (o.scale < 1.0f ? 1.0f : (o.scale > 3.0f ? 3.0f : o.scale));
    std::string warning;
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    // Latin-1 (Portuguese accents), Greek (Σ), punctuation (—), arrows and maths (−, ≤): the lessons' text.
    static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2190, 0x22FF, 0};
    cfg.GlyphRanges = kRanges;
    auto add = [&](const std::string& path, const char* what, float size) -> bool {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec)) {
            warning += std::string(warning.empty() ? "" : "; ") + what + " font " + path + " not found: using ImGui's built-in font";
            ImFontConfig d;
            d.SizePixels = std::max(13.0f, 13.0f * (size / 16.0f));
            io.Fonts->AddFontDefault(&d);
            return false;
        }
        return io.Fonts->AddFontFromFileTTF(path.c_str(), size, &cfg) != nullptr;
    };
    add(o.sans, "UI", px);
    // Formulas in the mono font, a little smaller: their aligned columns fit the inspector.
    add(o.mono, "formula", std::round(px * (o.scale >= 2.0f ? 0.72f : o.scale > 1.0f ? 0.8f : 0.9f)));
    io.Fonts->Build();
    return warning;
}

ImFont* formula_font() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.Fonts->Fonts.Size > 1) return io.Fonts->Fonts[1];
    return ImGui::GetFont();
}

void apply_theme(bool presentation, float scale) {
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    if (presentation) {
        ImGui::StyleColorsLight(&style);
        ImVec4* c = style.Colors;
        c[ImGuiCol_Text] = ImVec4(0, 0, 0, 1);
        c[ImGuiCol_TextDisabled] = ImVec4(0.25f, 0.25f, 0.25f, 1);
        c[ImGuiCol_WindowBg] = ImVec4(1, 1, 1, 1);
        c[ImGuiCol_ChildBg] = ImVec4(1, 1, 1, 1);
        c[ImGuiCol_FrameBg] = ImVec4(0.90f, 0.90f, 0.90f, 1);
        c[ImGuiCol_Border] = ImVec4(0.35f, 0.35f, 0.35f, 1);
        c[ImGuiCol_TitleBg] = ImVec4(0.80f, 0.80f, 0.80f, 1);
        c[ImGuiCol_TitleBgActive] = ImVec4(0.70f, 0.70f, 0.70f, 1);
        c[ImGuiCol_Button] = ImVec4(0.80f, 0.85f, 0.95f, 1);
        c[ImGuiCol_ButtonHovered] = ImVec4(0.65f, 0.75f, 0.95f, 1);
        c[ImGuiCol_PlotHistogram] = ImVec4(0.0f, 0.25f, 0.70f, 1);  // headings
        style.WindowBorderSize = 2.0f;
        style.FrameBorderSize = 1.0f;
    } else {
        ImGui::StyleColorsDark(&style);
        style.Colors[ImGuiCol_PlotHistogram] = ImVec4(0.45f, 0.75f, 1.0f, 1);
        style.Colors[ImGuiCol_WindowBg] = ImVec4(0.10f, 0.10f, 0.11f, 1);
    }
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.ScaleAllSizes(scale < 1.0f ? 1.0f : scale);
}

}  // namespace shadestep::ui
