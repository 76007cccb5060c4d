#include "shadestep/ui/mach_panel.hpp"

#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/inspector.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::ui {

namespace {

struct Series {
    const std::vector<double>* v = nullptr;          // samples, sample i drawn at x = i + x_offset
    const std::vector<Breakpoint>* shape = nullptr;  // or a shape, drawn through its breakpoints
    CurveStyle style;
    double x_offset = 0.0;  // 0.5: pixel centres, 1.0: the derivative (between samples)
    const char* name = "";  // legend ("": none)
    bool legend_neutral = false;  // the legend draws its style in the text colour (one entry for all methods)
};

// The plot's data area inside its box (the strip above a plot uses the same, so they line up).
float plot_left() { return ImGui::GetFontSize() * 4.0f; }
constexpr float kPlotRight = 6.0f;

// Data x -> screen x over a box at `box_x`, `width` wide: the plot and the strip above it.
struct XMap {
    float a = 0, b = 1;
    double x0 = 0, x1 = 1;
    float operator()(double x) const { return a + float((x - x0) / (x1 - x0)) * (b - a); }
};
XMap plot_x(float box_x, float width, double x0, double x1) {
    if (!(x1 > x0)) x1 = x0 + 1;
    return XMap{box_x + plot_left(), box_x + width - kPlotRight, x0, x1};
}

// A polyline drawn as dashes of `dash` screen pixels with gaps as long.
void dashed_polyline(ImDrawList* dl, const std::vector<ImVec2>& pts, ImU32 col, float thickness, float dash) {
    bool on = true;
    float left = dash;
    for (std::size_t i = 1; i < pts.size(); ++i) {
        ImVec2 a = pts[i - 1];
        const ImVec2 b = pts[i];
        float len = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
        while (len > 0.0f) {
            const float t = std::min(left, len);
            const ImVec2 m(a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len);
            if (on) dl->AddLine(a, m, col, thickness);
            a = m;
            len -= t;
            left -= t;
            if (left <= 0.0f) {
                on = !on;
                left = dash;
            }
        }
    }
}

// A curve in its style: solid, or dashed (dash in font sizes).
void styled_polyline(ImDrawList* dl, const std::vector<ImVec2>& pts, const CurveStyle& st, ImU32 color) {
    if (pts.size() < 2) return;
    if (st.dash > 0.0f) dashed_polyline(dl, pts, color, st.thickness, std::max(4.0f, ImGui::GetFontSize() * st.dash));
    else dl->AddPolyline(pts.data(), int(pts.size()), color, ImDrawFlags_None, st.thickness);
}

// The y axis: grid lines and labels with the decimals the tick step needs (so that neighbouring
// labels differ), in `lang`'s decimal mark.
void plot_y_axis(ImDrawList* dl, ImVec2 a, ImVec2 b, double y0, double y1, Language lang) {
    const float font = ImGui::GetFontSize();
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
    const ImU32 grid = ImGui::GetColorU32(ImGuiCol_Border);
    auto Y = [&](double y) { return b.y - float((y - y0) / (y1 - y0)) * (b.y - a.y); };
    const int yticks = std::clamp(int((b.y - a.y) / (font * 1.6f)), 1, 4);
    const int decimals = std::clamp(int(std::ceil(-std::log10((y1 - y0) / yticks))) + 1, 0, 6);
    for (int i = 0; i <= yticks; ++i) {
        const double y = y0 + (y1 - y0) * i / double(yticks);
        dl->AddLine(ImVec2(a.x, Y(y)), ImVec2(b.x, Y(y)), grid, 1.0f);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(y) < 1e-12 ? 0.0 : y);
        const std::string label = localized(buf, lang);  // pt: "0,25"
        const ImVec2 ts = ImGui::CalcTextSize(label.c_str());
        dl->AddText(ImVec2(a.x - ts.x - 4, Y(y) - ts.y / 2), text, label.c_str());
    }
}

// Polygon edges: few, full-height lines; many, ticks along the bottom (the curves stay readable).
void plot_edges(ImDrawList* dl, const XMap& X, ImVec2 a, ImVec2 b, const std::vector<int>& edges) {
    std::size_t visible = 0;
    for (int e : edges) visible += (e >= X.x0 && e <= X.x1);
    const float top = visible > 60 ? b.y - ImGui::GetFontSize() * 0.6f : a.y;
    for (int e : edges) {
        if (e < X.x0 || e > X.x1) continue;
        dl->AddLine(ImVec2(X(e), top), ImVec2(X(e), b.y), IM_COL32(150, 150, 150, 150), 1.0f);
    }
}

// The series' curves, clipped to the data area.
void plot_curves(ImDrawList* dl, const XMap& X, const std::function<float(double)>& Y, const std::vector<Series>& series) {
    std::vector<PlotPoint> curve;
    std::vector<ImVec2> pts;
    for (const Series& s : series) {
        curve.clear();
        if (s.shape != nullptr) {
            for (const Breakpoint& p : *s.shape) curve.push_back(PlotPoint{X(p.x), Y(p.y)});
        } else if (s.v != nullptr && !s.v->empty()) {
            const int n = int(s.v->size());
            const int i0 = std::max(0, int(std::floor(X.x0 - s.x_offset)) - 1);
            const int i1 = std::min(n, int(std::ceil(X.x1 - s.x_offset)) + 1);
            for (int i = i0; i < i1; ++i) curve.push_back(PlotPoint{X(i + s.x_offset), Y((*s.v)[std::size_t(i)])});
        }
        // Within a quarter of a screen pixel of every sample: the same picture, far fewer triangles.
        simplify_polyline(&curve, 0.25f);
        pts.resize(curve.size());
        for (std::size_t i = 0; i < curve.size(); ++i) pts[i] = ImVec2(curve[i].x, curve[i].y);
        styled_polyline(dl, pts, s.style, s.style.color);
    }
}

// The legend along the top of the data area, each entry a short line in its series' style.
void plot_legend(ImDrawList* dl, ImVec2 a, ImVec2 b, const std::vector<Series>& series) {
    const float font = ImGui::GetFontSize();
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
    float lx = a.x + 6;
    for (const Series& s : series) {
        if ((s.v == nullptr || s.v->empty()) && s.shape == nullptr) continue;
        if (s.name[0] == 0) continue;
        const float sw = font * 1.6f;
        if (lx + sw + ImGui::CalcTextSize(s.name).x > b.x) break;  // no legend entry runs off the plot
        CurveStyle st = s.style;
        st.thickness += 1;
        if (st.dash > 0) st.dash = 0.3f;
        styled_polyline(dl, {ImVec2(lx, a.y + font * 0.6f), ImVec2(lx + sw, a.y + font * 0.6f)}, st, s.legend_neutral ? text : st.color);
        dl->AddText(ImVec2(lx + sw + font * 0.2f, a.y + 1), text, s.name);
        lx += sw + font * 0.6f + ImGui::CalcTextSize(s.name).x + font;
    }
}

// A line plot drawn with ImDrawList: x over [x0, x1), y over [y0, y1], vertical markers at `edges`.
void Plot(const char* id, ImVec2 size, const std::vector<Series>& series, double x0, double x1, double y0, double y1,
          const std::vector<int>* edges, Language lang) {
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton(id, size);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float font = ImGui::GetFontSize();
    const XMap X = plot_x(p0.x, size.x, x0, x1);
    const ImVec2 a(X.a, p0.y + 4), b(X.b, p0.y + size.y - font * 1.4f);
    dl->AddRectFilled(a, b, ImGui::GetColorU32(ImGuiCol_FrameBg));
    if (!(y1 > y0)) y1 = y0 + 1;
    const std::function<float(double)> Y = [&](double y) { return b.y - float((y - y0) / (y1 - y0)) * (b.y - a.y); };
    plot_y_axis(dl, a, b, y0, y1, lang);
    for (int i = 0; i <= 4; ++i) {
        const double x = X.x0 + (X.x1 - X.x0) * i / 4.0;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%d", int(std::lround(x)));
        const ImVec2 ts = ImGui::CalcTextSize(buf);
        dl->AddText(ImVec2(X(x) - ts.x / 2, b.y + 2), ImGui::GetColorU32(ImGuiCol_Text), buf);
    }
    dl->PushClipRect(a, b, true);
    if (edges) plot_edges(dl, X, a, b, *edges);
    plot_curves(dl, X, Y, series);
    dl->PopClipRect();
    plot_legend(dl, a, b, series);
}

// The y range of the samples drawn in columns [x0, x1).
void range_of(const std::vector<Series>& series, double* lo, double* hi, double x0 = -1e300, double x1 = 1e300) {
    *lo = 1e300;
    *hi = -1e300;
    for (const Series& s : series) {
        if (s.shape) {
            for (const Breakpoint& p : *s.shape) *lo = std::min(*lo, p.y), *hi = std::max(*hi, p.y);
        }
        if (!s.v) continue;
        for (std::size_t i = 0; i < s.v->size(); ++i) {
            const double x = double(i) + s.x_offset;
            if (x < x0 || x > x1) continue;
            *lo = std::min(*lo, (*s.v)[i]);
            *hi = std::max(*hi, (*s.v)[i]);
        }
    }
    if (*lo > *hi) *lo = 0, *hi = 1;
    // A flat profile is drawn as flat: at least a span of 0.05 (else 0.999 .. 1.001 shows noise).
    if (*hi - *lo < 0.05) {
        const double mid = (*hi + *lo) / 2;
        *lo = mid - 0.025;
        *hi = mid + 0.025;
    }
    const double pad = std::max(1e-3, (*hi - *lo) * 0.08);
    *lo -= pad;
    *hi += pad;
}

ImU32 grey(double v) {
    const int g = int(std::lround(std::clamp(v, 0.0, 1.0) * 255));
    return IM_COL32(g, g, g, 255);
}

// The synthetic strip over the plot's data area below it: the shape itself (tall), and under it
// the model's perceived brightness as grey (between sample centres), on the plot's x map.
void bands_strip(const SyntheticBands& bands, const std::vector<double>& seen, float w) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetFontSize() * 2.2f;
    ImGui::Dummy(ImVec2(w, h * 1.5f));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const int n = int(bands.samples.size());
    const XMap X = plot_x(p.x, w, 0, n);
    for (std::size_t i = 1; i < bands.shape.size(); ++i) {
        const Breakpoint& a = bands.shape[i - 1];
        const Breakpoint& b = bands.shape[i];
        if (!(b.x > a.x)) continue;  // a riser: the next piece starts at the same x
        dl->AddRectFilledMultiColor(ImVec2(X(a.x), p.y), ImVec2(X(b.x), p.y + h), grey(a.y), grey(b.y), grey(b.y), grey(a.y));
    }
    for (int i = 0; i <= n && n > 0; ++i) {  // centre to centre; the half cells at both ends flat
        const double xa = std::max(0.0, i - 0.5), xb = std::min(double(n), i + 0.5);
        const ImU32 ca = grey(seen[std::size_t(std::max(0, i - 1))]), cb = grey(seen[std::size_t(std::min(n - 1, i))]);
        dl->AddRectFilledMultiColor(ImVec2(X(xa), p.y + h), ImVec2(X(xb), p.y + h * 1.5f), ca, cb, cb, ca);
    }
}

}  // namespace

CurveStyle mach_curve_style(MachCurve curve, std::optional<Method> method) {
    CurveStyle st;
    if (method) st.color = method_color(*method);
    else st.color = curve == MachCurve::perceived ? IM_COL32(213, 94, 0, 255) : IM_COL32(150, 150, 150, 255);  // Okabe-Ito vermillion
    st.thickness = 2.0f;
    st.dash = curve == MachCurve::perceived ? 0.45f : 0.0f;
    return st;
}

bool BandsDemo(MachView* view, Language lang) {
    bool edited = false;
    WrappedText(tr(lang, Text::mach_synthetic));
    const ImGuiStyle& st = ImGui::GetStyle();
    edited |= ImGui::RadioButton(tr(lang, Text::mach_ramp), &view->demo, 0);
    SameLineIfFits(ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_staircase), nullptr, true).x);
    edited |= ImGui::RadioButton(tr(lang, Text::mach_staircase), &view->demo, 1);
    if (view->demo == 1) {
        SameLineIfFits(ImGui::GetFontSize() * 8 + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_steps), nullptr, true).x);
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
        edited |= ImGui::SliderInt(tr(lang, Text::mach_steps), &view->demo_steps, 2, 12);
    }
    const float w = ImGui::GetContentRegionAvail().x;
    const SyntheticBands bands = synthetic_bands(view->demo == 1, view->demo_steps);
    const std::vector<double> seen = perceived_brightness(bands.samples, view->model);
    bands_strip(bands, seen, w);
    std::vector<Series> s(2);
    s[0].shape = &bands.shape;
    s[0].style = mach_curve_style(MachCurve::intensity, std::nullopt);
    s[0].name = tr(lang, Text::mach_intensity);
    s[1].v = &seen;
    s[1].style = mach_curve_style(MachCurve::perceived, std::nullopt);
    s[1].x_offset = 0.5;
    s[1].name = tr(lang, Text::mach_perceived_model);
    double lo = 0, hi = 1;
    range_of(s, &lo, &hi);
    const float plot_h = std::max(ImGui::GetFontSize() * 7.0f, ImGui::GetContentRegionAvail().y - ImGui::GetTextLineHeightWithSpacing() * 3);
    Plot("##demo", ImVec2(w, plot_h), s, 0, double(bands.samples.size()), lo, hi, nullptr, lang);
    DimWrappedText(tr(lang, Text::mach_perceived_range));
    return edited;
}

namespace {

// The first rows: follow the scanline, the row, the channel, the methods.
bool mach_selectors(const Framebuffer& any, MachView* view, Language lang) {
    bool edited = ImGui::Checkbox(tr(lang, Text::mach_follow_scanline), &view->follow_scanline);
    const ImGuiStyle& st = ImGui::GetStyle();
    SameLineIfFits(ImGui::GetFontSize() * 10 + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_row), nullptr, true).x);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
    if (ImGui::SliderInt(tr(lang, Text::mach_row), &view->row, 0, any.height - 1)) {
        view->follow_scanline = false;
        edited = true;
    }
    SameLineIfFits(ImGui::GetFontSize() * 7);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    int ch = view->channel + 1;
    if (ImGui::Combo("##channel", &ch, tr(lang, Text::mach_channel_items))) {
        view->channel = ch - 1;
        edited = true;
    }
    const float box = ImGui::GetFrameHeight() + st.ItemInnerSpacing.x;
    for (int i = 0; i < 3; ++i) {
        const std::string method = std::string(method_label(kCompareMethods[std::size_t(i)], lang)) + "###method" + std::to_string(i);
        SameLineIfFits(box + ImGui::CalcTextSize(method.c_str(), nullptr, true).x);
        const CurveStyle cs = mach_curve_style(MachCurve::intensity, kCompareMethods[std::size_t(i)]);
        ImGui::PushStyleColor(ImGuiCol_CheckMark, ImGui::ColorConvertU32ToFloat4(cs.color));
        edited |= ImGui::Checkbox(method.c_str(), &view->methods[std::size_t(i)]);
        ImGui::PopStyleColor();
    }
    return edited;
}

// One of the model's sliders, on this line when it fits.
bool model_slider(Language lang, const char* label, double* value, float lo, float hi, const char* fmt) {
    SameLineIfFits(ImGui::GetFontSize() * 7 + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    float v = float(*value);
    if (!LocalizedSliderFloat(lang, label, &v, lo, hi, fmt)) return false;
    *value = v;
    return true;
}

// "Model and range": edges, perceived, the model's sigmas and k, the row's columns.
bool mach_model_and_range(const MachData& d, const Framebuffer& any, MachView* view) {
    const Language lang = d.lang;
    const ImGuiStyle& st = ImGui::GetStyle();
    bool edited = ImGui::Checkbox(tr(lang, Text::mach_edges), &view->edges);
    SameLineIfFits(ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_perceived), nullptr, true).x);
    edited |= ImGui::Checkbox(tr(lang, Text::mach_perceived), &view->perceived);
    edited |= model_slider(lang, tr(lang, Text::mach_centre_sigma), &view->model.sigma_center, 0.0f, 4.0f, "%.1f");
    edited |= model_slider(lang, tr(lang, Text::mach_surround_sigma), &view->model.sigma_surround, 1.0f, 40.0f, "%.1f");
    edited |= model_slider(lang, "k", &view->model.strength, 0.0f, 2.0f, "%.2f");
    if (view->along_line) return edited;  // the columns of a row (a line is plotted whole)
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12);
    if (ImGui::DragIntRange2(tr(lang, Text::mach_columns), &view->x_min, &view->x_max, 1.0f, 0, any.width, tr(lang, Text::mach_from),
                             tr(lang, Text::mach_to)))
        edited = true;
    SameLineIfFits(ImGui::CalcTextSize(tr(lang, Text::mach_whole_row), nullptr, true).x + st.FramePadding.x * 2);
    if (ImGui::Button(tr(lang, Text::mach_whole_row))) {
        view->x_min = 0;
        view->x_max = any.width;
        edited = true;
    }
    if (d.current_x) {
        SameLineIfFits(ImGui::CalcTextSize(tr(lang, Text::mach_around_p), nullptr, true).x + st.FramePadding.x * 2);
        if (ImGui::Button(tr(lang, Text::mach_around_p))) {
            view->x_min = std::max(0, *d.current_x - 40);
            view->x_max = std::min(any.width, *d.current_x + 40);
            edited = true;
        }
    }
    return edited;
}

// The line dragged on the thumbnail (window coordinates), drawn over it with its ends a and b.
bool thumbnail_line(MachView* view, double mx, double my, double W, double H, ImDrawList* dl,
                    const std::function<ImVec2(double, double)>& on_thumb) {
    bool edited = false;
    ProfileLine& L = view->line;
    if (ImGui::IsItemActivated()) {
        L = ProfileLine{mx, my, mx, my};
        view->dragging_line = true;
    }
    if (view->dragging_line && ImGui::IsItemActive()) {
        L.bx = mx;
        L.by = my;
        edited = true;
    }
    if (!ImGui::IsItemActive()) view->dragging_line = false;
    if (L.length() < 1.0 && !view->dragging_line) L = ProfileLine{0, H * 0.5, W, H * 0.5};
    const ImVec2 a = on_thumb(L.ax, L.ay), b = on_thumb(L.bx, L.by);
    const ImU32 mark = IM_COL32(220, 0, 90, 255);
    dl->AddLine(a, b, IM_COL32(255, 255, 255, 230), 4.0f);
    dl->AddLine(a, b, mark, 2.0f);
    dl->AddCircleFilled(a, 4.0f, mark);
    dl->AddText(ImVec2(a.x + 4, a.y - ImGui::GetFontSize()), mark, "a");
    dl->AddText(ImVec2(b.x + 4, b.y - ImGui::GetFontSize()), mark, "b");
    return edited;
}

// The picture with the row or the line; a drag on it chooses the row, or draws the line.
bool mach_thumbnail(const MachData& d, const Framebuffer& any, MachView* view) {
    bool edited = false;
    const float thumb = std::max(ImGui::GetFontSize() * 4.0f,
                                 std::min(ImGui::GetFontSize() * (view->along_line ? 12.0f : 9.0f), ImGui::GetContentRegionAvail().y * 0.3f));
    const float tw = thumb * float(any.width) / float(any.height);
    const ImVec2 tp = ImGui::GetCursorScreenPos();
    const std::size_t ti = view->methods[1] ? 1 : 0;
    ImGui::InvisibleButton("##thumbnail", ImVec2(tw, thumb));
    view->thumb_min = tp;
    view->thumb_max = ImVec2(tp.x + tw, tp.y + thumb);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (d.images[ti]) dl->AddImage(d.images[ti].id, tp, view->thumb_max);
    else dl->AddRectFilled(tp, view->thumb_max, ImGui::GetColorU32(ImGuiCol_FrameBg));
    const double W = any.width, H = any.height;
    // Screen <-> window coordinates of the picture (y up), clamped to the image.
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const double mx = std::clamp(double((mouse.x - tp.x) / tw) * W, 0.0, W);
    const double my = std::clamp(H - double((mouse.y - tp.y) / thumb) * H, 0.0, H);
    const std::function<ImVec2(double, double)> on_thumb = [&](double x, double y) {
        return ImVec2(tp.x + float(x / W) * tw, tp.y + float((H - y) / H) * thumb);
    };
    ProfileLine& L = view->line;
    // A line from a state file (or none yet) kept inside the image.
    if (!(std::isfinite(L.ax) && std::isfinite(L.ay) && std::isfinite(L.bx) && std::isfinite(L.by))) L = ProfileLine{};
    L.ax = std::clamp(L.ax, 0.0, W), L.bx = std::clamp(L.bx, 0.0, W);
    L.ay = std::clamp(L.ay, 0.0, H), L.by = std::clamp(L.by, 0.0, H);
    if (view->along_line) return thumbnail_line(view, mx, my, W, H, dl, on_thumb);
    if (ImGui::IsItemActive() || (ImGui::IsItemHovered() && ImGui::IsMouseDown(ImGuiMouseButton_Left))) {
        view->row = std::clamp(any.height - 1 - int((mouse.y - tp.y) / thumb * float(H)), 0, any.height - 1);
        view->follow_scanline = false;
        edited = true;
    }
    const float ly = tp.y + (float(any.height - 1 - view->row) + 0.5f) * thumb / float(H);
    dl->AddLine(ImVec2(tp.x, ly), ImVec2(tp.x + tw, ly), IM_COL32(220, 0, 90, 255), 2.0f);
    return edited;
}

// Beside the thumbnail: along the row or a line, and what is plotted.
bool mach_along(MachView* view, Language lang) {
    bool edited = false;
    ImGui::BeginGroup();
    if (ImGui::RadioButton(tr(lang, Text::mach_along_row), !view->along_line)) {
        view->along_line = false;
        edited = true;
    }
    const ImGuiStyle& st = ImGui::GetStyle();
    SameLineIfFits(ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_along_line), nullptr, true).x);
    if (ImGui::RadioButton(tr(lang, Text::mach_along_line), view->along_line)) {
        view->along_line = true;
        edited = true;
    }
    const ProfileLine& L = view->line;
    if (view->along_line) WrappedText(localized(format(tr(lang, Text::mach_line_text), L.ax, L.ay, L.bx, L.by, L.length()), lang));
    else WrappedTextF(tr(lang, Text::mach_row_text), view->row);
    ImGui::EndGroup();
    return edited;
}

// The profiles of the methods shown, their derivatives and perceived brightness, and the edges.
struct Profiles {
    std::array<std::vector<double>, 3> prof, der, seen;
    std::vector<Series> top, slope;
    std::vector<int> edges;
};
void mach_profiles(const MachData& d, const Framebuffer& any, const MachView& view, Profiles* out) {
    const Snapshot& snap = *d.snapshot;
    bool first_perceived = true;
    for (std::size_t i = 0; i < 3; ++i) {
        if (!view.methods[i] || !snap.images[i]) continue;
        out->prof[i] = view.along_line ? line_profile(*snap.images[i], view.line, view.channel) : row_profile(*snap.images[i], view.row, view.channel);
        out->der[i] = derivative(out->prof[i]);
        const char* name = method_label(kCompareMethods[i], d.lang);
        out->top.push_back(Series{&out->prof[i], nullptr, mach_curve_style(MachCurve::intensity, kCompareMethods[i]), 0.5, name});
        out->slope.push_back(Series{&out->der[i], nullptr, mach_curve_style(MachCurve::derivative, kCompareMethods[i]), 1.0, name});
    }
    for (std::size_t i = 0; i < 3 && view.perceived; ++i) {
        if (out->prof[i].empty()) continue;
        out->seen[i] = perceived_brightness(out->prof[i], view.model);
        // One legend entry for the perceived curves, dashed in the text colour: each is dashed in its method's colour.
        out->top.push_back(Series{&out->seen[i], nullptr, mach_curve_style(MachCurve::perceived, kCompareMethods[i]), 0.5,
                                  first_perceived ? tr(d.lang, Text::mach_perceived_dashed) : "", true});
        first_perceived = false;
    }
    if (view.edges && snap.traced) {
        out->edges = view.along_line ? line_polygon_edges(snap.traced->recording, view.line, any.width, any.height)
                                     : polygon_edges(snap.traced->recording, view.row, any.width);
    }
}

// The profile and its derivative, over the chosen columns (a line: all of it, x = distance along
// it in samples, about pixels), with the note on the perceived curve's range.
void mach_plots(const MachData& d, const Framebuffer& any, const MachView& view) {
    const Language lang = d.lang;
    Profiles pr;
    mach_profiles(d, any, view, &pr);
    const int x0 = view.along_line ? 0 : view.x_min;
    const int x1 = view.along_line ? int(line_pixels(view.line, any.width, any.height).size()) : view.x_max;
    double lo = 0, hi = 1;
    range_of(pr.top, &lo, &hi, x0, x1);
    const float avail = std::max(ImGui::GetContentRegionAvail().y, ImGui::GetFontSize() * 24.0f);
    const float w = ImGui::GetContentRegionAvail().x;
    WrappedText(tr(lang, view.along_line ? Text::mach_plot_line : Text::mach_plot_row));
    Plot("##profile", ImVec2(w, std::max(ImGui::GetFontSize() * 9.0f, avail * 0.36f)), pr.top, x0, x1, lo, hi, &pr.edges, lang);
    if (view.perceived) DimWrappedText(tr(lang, Text::mach_perceived_range));
    WrappedText(tr(lang, view.along_line ? Text::mach_derivative_line : Text::mach_derivative_row));
    range_of(pr.slope, &lo, &hi, x0, x1);
    Plot("##derivative", ImVec2(w, std::max(ImGui::GetFontSize() * 7.0f, avail * 0.22f)), pr.slope, x0, x1, lo, hi, &pr.edges, lang);
}

}  // namespace

bool MachPanel(const MachData& d, MachView* view) {
    bool edited = false;
    KeyboardScroll(&view->scroll_lines, &view->scroll_y);
    const Snapshot* snap = d.snapshot;
    const Framebuffer* any = nullptr;
    if (snap) {
        for (const auto& img : snap->images) {
            if (img) any = img.get();
        }
    }
    const Language lang = d.lang;
    if (any == nullptr) {
        ImGui::TextDisabled("%s", tr(lang, Text::rendering));
        BandsDemo(view, lang);
        return false;
    }
    if (view->follow_scanline && d.current_row) view->row = *d.current_row;
    view->row = std::clamp(view->row, 0, any->height - 1);
    edited |= mach_selectors(*any, view, lang);
    if (view->x_max <= view->x_min || view->x_max > any->width) {
        view->x_min = 0;
        view->x_max = any->width;
    }
    if (WrappedCollapsingHeader(tr(lang, Text::mach_model_and_range), view->compact ? ImGuiTreeNodeFlags_None : ImGuiTreeNodeFlags_DefaultOpen))
        edited |= mach_model_and_range(d, *any, view);
    edited |= mach_thumbnail(d, *any, view);
    ImGui::SameLine();
    edited |= mach_along(view, lang);
    mach_plots(d, *any, *view);
    ImGui::Separator();
    edited |= BandsDemo(view, lang);
    return edited;
}

}  // namespace shadestep::ui
