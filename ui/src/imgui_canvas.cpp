#include "shadestep/ui/imgui_canvas.hpp"

#include <cmath>
#include <string>

namespace shadestep::ui {

namespace {
ImU32 col(fig::Color c) { return IM_COL32(c.r, c.g, c.b, c.a); }
ImVec2 v(fig::Point p) { return ImVec2(float(p.x), float(p.y)); }
}  // namespace

ImFont* ImGuiCanvas::font(const fig::Font& f) const {
    ImGuiIO& io = ImGui::GetIO();
    if (f.mono && io.Fonts->Fonts.Size > 1) return io.Fonts->Fonts[1];
    return ImGui::GetFont();
}

void ImGuiCanvas::polyline(std::span<const fig::Point> pts, const fig::Stroke& s, bool closed) {
    if (pts.size() < 2) return;
    if (s.dashed) {
        // Dashes as short segments (ImGui has no dash pattern).
        const double on = s.width * 4, off = s.width * 3;
        for (std::size_t i = 0; i + 1 < pts.size() + (closed ? 1 : 0); ++i) {
            const fig::Point a = pts[i], b = pts[(i + 1) % pts.size()];
            const double len = std::hypot(b.x - a.x, b.y - a.y);
            for (double t = 0; t < len; t += on + off) {
                const double e = std::min(len, t + on);
                dl_->AddLine(ImVec2(float(a.x + (b.x - a.x) * t / len), float(a.y + (b.y - a.y) * t / len)),
                             ImVec2(float(a.x + (b.x - a.x) * e / len), float(a.y + (b.y - a.y) * e / len)), col(s.color), float(s.width));
            }
        }
        return;
    }
    scratch_.clear();
    for (const fig::Point& p : pts) scratch_.push_back(v(p));
    dl_->AddPolyline(scratch_.data(), int(scratch_.size()), col(s.color), closed ? ImDrawFlags_Closed : ImDrawFlags_None, float(s.width));
}

void ImGuiCanvas::fill_polygon(std::span<const fig::Point> pts, fig::Color c) {
    if (pts.size() < 3) return;
    scratch_.clear();
    for (const fig::Point& p : pts) scratch_.push_back(v(p));
    dl_->AddConvexPolyFilled(scratch_.data(), int(scratch_.size()), col(c));
}

void ImGuiCanvas::circle(fig::Point c, double r, const fig::Color* fill, const fig::Stroke* s) {
    if (fill) dl_->AddCircleFilled(v(c), float(r), col(*fill), 16);
    if (s) dl_->AddCircle(v(c), float(r), col(s->color), 16, float(s->width));
}

void ImGuiCanvas::text(fig::Point at, std::string_view s, const fig::TextStyle& st) {
    const std::string z(s);
    const double w = text_width(s, st.font), a = ascent(st.font), d = descent(st.font);
    double x = at.x, y = at.y;  // ImGui draws from the line's top
    if (st.h == fig::HAlign::center) x -= w / 2;
    if (st.h == fig::HAlign::right) x -= w;
    switch (st.v) {
        case fig::VAlign::top: break;
        case fig::VAlign::middle: y -= (a + d) / 2; break;
        case fig::VAlign::baseline: y -= a; break;
        case fig::VAlign::bottom: y -= a + d; break;
    }
    dl_->AddText(font(st.font), float(st.font.size), ImVec2(float(x), float(y)), col(st.color), z.c_str());
}

double ImGuiCanvas::text_width(std::string_view s, const fig::Font& f) {
    const std::string z(s);
    return font(f)->CalcTextSizeA(float(f.size), 1e9f, 0.0f, z.c_str()).x;
}
double ImGuiCanvas::ascent(const fig::Font& f) {
    ImFont* ft = font(f);
    return ft->Ascent * f.size / ft->FontSize;
}
double ImGuiCanvas::descent(const fig::Font& f) {
    ImFont* ft = font(f);
    return -ft->Descent * f.size / ft->FontSize;
}
void ImGuiCanvas::image(const Framebuffer&, fig::Rect) {}
void ImGuiCanvas::push_clip(fig::Rect r) {
    dl_->PushClipRect(ImVec2(float(r.x), float(r.y)), ImVec2(float(r.right()), float(r.bottom())), true);
}
void ImGuiCanvas::pop_clip() { dl_->PopClipRect(); }

}  // namespace shadestep::ui
