// The figures' Canvas (ui/figures/canvas.hpp) drawn into an ImGui draw list: the window's stage
// draws its overlays through the same figure code as the exported stage figure. Figure units are
// screen pixels here (x right, y down); text uses the atlas's fonts (sans = font 0, mono = font 1,
// no bold face: bold is drawn regular).
#pragma once

#include "figures/canvas.hpp"

#include <imgui.h>

#include <vector>

namespace shadestep::ui {

class ImGuiCanvas final : public fig::Canvas {
public:
    explicit ImGuiCanvas(ImDrawList* list) : dl_(list) {}
    void polyline(std::span<const fig::Point> points, const fig::Stroke& stroke, bool closed) override;
    void fill_polygon(std::span<const fig::Point> points, fig::Color fill) override;
    void circle(fig::Point center, double radius, const fig::Color* fill, const fig::Stroke* stroke) override;
    void text(fig::Point at, std::string_view utf8, const fig::TextStyle& style) override;
    double text_width(std::string_view utf8, const fig::Font& font) override;
    double ascent(const fig::Font& font) override;
    double descent(const fig::Font& font) override;
    void image(const Framebuffer& image, fig::Rect dest) override;  // not drawn (the stage draws its own cells)
    void push_clip(fig::Rect r) override;
    void pop_clip() override;

private:
    ImFont* font(const fig::Font& f) const;
    ImDrawList* dl_;
    std::vector<ImVec2> scratch_;
};

}  // namespace shadestep::ui
