#include "shadestep/ui/mach_panel.hpp"

#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/inspector.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>

namespace shadestep::ui {

namespace {

struct Series {
    const std::vector<double>* v = nullptr;
    ImU32 color = 0;
    float thickness = 2.0f;
    double x_offset = 0.0;  // sample i is drawn at x = i + x_offset (0.5: pixel centres, 1.0: derivative)
    const char* name = "";
    bool dashed = false;    // the perceived curves: dashed, so they are not mistaken for the intensity
};

// The plot's data area inside its box (the strip above a plot uses the same, so they line up).
float plot_left() { return ImGui::GetFontSize() * 4.0f; }
constexpr float kPlotRight = 6.0f;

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

const ImU32 kMethodColor[3] = {IM_COL32(230, 120, 0, 255), IM_COL32(0, 150, 70, 255), IM_COL32(40, 80, 230, 255)};

// A line plot drawn with ImDrawList: x over [x0, x1), y over [y0, y1], vertical markers at `edges`.
void Plot(const char* id, ImVec2 size, const std::vector<Series>& series, double x0, double x1, double y0, double y1,
          const std::vector<int>* edges, Language lang) {
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton(id, size);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float font = ImGui::GetFontSize();
    const float left = plot_left(), bottom = font * 1.4f;
    const ImVec2 a(p0.x + left, p0.y + 4), b(p0.x + size.x - kPlotRight, p0.y + size.y - bottom);
    dl->AddRectFilled(a, b, ImGui::GetColorU32(ImGuiCol_FrameBg));
    if (!(y1 > y0)) y1 = y0 + 1;
    if (!(x1 > x0)) x1 = x0 + 1;
    auto X = [&](double x) { return a.x + float((x - x0) / (x1 - x0)) * (b.x - a.x); };
    auto Y = [&](double y) { return b.y - float((y - y0) / (y1 - y0)) * (b.y - a.y); };
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
    const ImU32 grid = ImGui::GetColorU32(ImGuiCol_Border);
    const int yticks = std::clamp(int((b.y - a.y) / (font * 1.6f)), 1, 4);
    // As many decimals as the tick step needs, so that neighbouring labels differ.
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
    for (int i = 0; i <= 4; ++i) {
        const double x = x0 + (x1 - x0) * i / 4.0;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%d", int(std::lround(x)));
        const ImVec2 ts = ImGui::CalcTextSize(buf);
        dl->AddText(ImVec2(X(x) - ts.x / 2, b.y + 2), text, buf);
    }
    dl->PushClipRect(a, b, true);
    if (edges) {
        std::size_t visible = 0;
        for (int e : *edges) visible += (e >= x0 && e <= x1);
        // Few edges: full-height lines; many: ticks along the bottom, so the curves stay readable.
        const float top = visible > 60 ? b.y - font * 0.6f : a.y;
        for (int e : *edges) {
            if (e < x0 || e > x1) continue;
            dl->AddLine(ImVec2(X(e), top), ImVec2(X(e), b.y), IM_COL32(150, 150, 150, 150), 1.0f);
        }
    }
    std::vector<PlotPoint> curve;
    std::vector<ImVec2> pts;
    for (const Series& s : series) {
        if (s.v == nullptr || s.v->empty()) continue;
        curve.clear();
        const int n = int(s.v->size());
        const int i0 = std::max(0, int(std::floor(x0 - s.x_offset)) - 1);
        const int i1 = std::min(n, int(std::ceil(x1 - s.x_offset)) + 1);
        for (int i = i0; i < i1; ++i) curve.push_back(PlotPoint{X(i + s.x_offset), Y((*s.v)[std::size_t(i)])});
        // Within a quarter of a screen pixel of every sample: the same picture, far fewer triangles.
        simplify_polyline(&curve, 0.25f);
        pts.resize(curve.size());
        for (std::size_t i = 0; i < curve.size(); ++i) pts[i] = ImVec2(curve[i].x, curve[i].y);
        if (pts.size() >= 2 && s.dashed) dashed_polyline(dl, pts, s.color, s.thickness, std::max(4.0f, font * 0.45f));
        else if (pts.size() >= 2) dl->AddPolyline(pts.data(), int(pts.size()), s.color, ImDrawFlags_None, s.thickness);
    }
    dl->PopClipRect();
    // Legend.
    float lx = a.x + 6;
    for (const Series& s : series) {
        if (s.v == nullptr || s.v->empty() || s.name[0] == 0) continue;
        const float sw = font * 1.6f;
        if (lx + sw + ImGui::CalcTextSize(s.name).x > b.x) break;  // no legend entry runs off the plot
        if (s.dashed) dashed_polyline(dl, {ImVec2(lx, a.y + font * 0.6f), ImVec2(lx + sw, a.y + font * 0.6f)}, s.color, s.thickness + 1, font * 0.3f);
        else dl->AddLine(ImVec2(lx, a.y + font * 0.6f), ImVec2(lx + sw, a.y + font * 0.6f), s.color, s.thickness + 1);
        dl->AddText(ImVec2(lx + sw + font * 0.2f, a.y + 1), text, s.name);
        lx += sw + font * 0.6f + ImGui::CalcTextSize(s.name).x + font;
    }
}

// The y range of the samples drawn in columns [x0, x1).
void range_of(const std::vector<Series>& series, double* lo, double* hi, double x0 = -1e300, double x1 = 1e300) {
    *lo = 1e300;
    *hi = -1e300;
    for (const Series& s : series) {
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

}  // namespace

bool BandsDemo(MachView* view, Language lang) {
    bool edited = false;
    WrappedText(tr(lang, Text::mach_synthetic));
    edited |= ImGui::RadioButton(tr(lang, Text::mach_ramp), &view->demo, 0);
    ImGui::SameLine();
    edited |= ImGui::RadioButton(tr(lang, Text::mach_staircase), &view->demo, 1);
    if (view->demo == 1) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
        edited |= ImGui::SliderInt(tr(lang, Text::mach_steps), &view->demo_steps, 2, 12);
    }
    const float w = ImGui::GetContentRegionAvail().x;
    // A fixed number of samples (not one per two screen pixels): the surround's sigma, in
    // samples, is then a visible part of the strip and the ramp's knees show their bands.
    const int n = 96;
    const std::vector<double> signal = view->demo == 0 ? bands_ramp(n) : bands_steps(n, view->demo_steps);
    const std::vector<double> seen = perceived_brightness(signal, view->model);
    // The strip itself, over the plot's data area below (sample i at the same x in both), and
    // under it the model's perceived brightness as grey.
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetFontSize() * 2.2f;
    ImGui::Dummy(ImVec2(w, h * 1.5f));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float x0 = p.x + plot_left(), cw = (w - plot_left() - kPlotRight) / float(n);
    for (int i = 0; i < n; ++i) {
        const int g = int(std::lround(std::clamp(signal[std::size_t(i)], 0.0, 1.0) * 255));
        const int q = int(std::lround(std::clamp(seen[std::size_t(i)], 0.0, 1.0) * 255));
        const float xa = x0 + float(i) * cw, xb = x0 + float(i + 1) * cw + 0.5f;
        dl->AddRectFilled(ImVec2(xa, p.y), ImVec2(xb, p.y + h), IM_COL32(g, g, g, 255));
        dl->AddRectFilled(ImVec2(xa, p.y + h), ImVec2(xb, p.y + h * 1.5f), IM_COL32(q, q, q, 255));
    }
    std::vector<Series> s = {{&signal, IM_COL32(120, 120, 120, 255), 2.0f, 0.5, tr(lang, Text::mach_intensity)},
                             {&seen, IM_COL32(200, 0, 120, 255), 2.5f, 0.5, tr(lang, Text::mach_perceived_model), true}};
    double lo = 0, hi = 1;
    range_of(s, &lo, &hi);
    Plot("##demo", ImVec2(w, std::max(ImGui::GetFontSize() * 7.0f, ImGui::GetContentRegionAvail().y - ImGui::GetTextLineHeightWithSpacing() * 3)), s, 0, n,
         lo, hi, nullptr, lang);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    WrappedText(tr(lang, Text::mach_perceived_range));
    ImGui::PopStyleColor();
    return edited;
}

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

    edited |= ImGui::Checkbox(tr(lang, Text::mach_follow_scanline), &view->follow_scanline);
    const ImGuiStyle& st = ImGui::GetStyle();
    SameLineIfFits(ImGui::GetFontSize() * 10 + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_row), nullptr, true).x);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
    if (ImGui::SliderInt(tr(lang, Text::mach_row), &view->row, 0, any->height - 1)) {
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
    const float box = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::GetStyle().ItemSpacing.x;
    for (int i = 0; i < 3; ++i) {
        ImGui::SameLine();
        const std::string method = std::string(method_label(kCompareMethods[std::size_t(i)], lang)) + "###method" + std::to_string(i);
        if (ImGui::GetContentRegionAvail().x < box + ImGui::CalcTextSize(method.c_str(), nullptr, true).x) ImGui::NewLine();
        ImGui::PushStyleColor(ImGuiCol_CheckMark, ImGui::ColorConvertU32ToFloat4(kMethodColor[i]));
        edited |= ImGui::Checkbox(method.c_str(), &view->methods[std::size_t(i)]);
        ImGui::PopStyleColor();
    }
    if (view->x_max <= view->x_min || view->x_max > any->width) {
        view->x_min = 0;
        view->x_max = any->width;
    }
    if (WrappedCollapsingHeader(tr(lang, Text::mach_model_and_range), view->compact ? ImGuiTreeNodeFlags_None : ImGuiTreeNodeFlags_DefaultOpen)) {
        edited |= ImGui::Checkbox(tr(lang, Text::mach_edges), &view->edges);
        SameLineIfFits(ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_perceived), nullptr, true).x);
        edited |= ImGui::Checkbox(tr(lang, Text::mach_perceived), &view->perceived);
        const float slider = ImGui::GetFontSize() * 7 + ImGui::CalcTextSize(tr(lang, Text::mach_surround_sigma), nullptr, true).x;
        ImGui::SameLine();
        if (ImGui::GetContentRegionAvail().x < slider) ImGui::NewLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
        float sc = float(view->model.sigma_center), ss = float(view->model.sigma_surround), k = float(view->model.strength);
        if (LocalizedSliderFloat(lang, tr(lang, Text::mach_centre_sigma), &sc, 0.0f, 4.0f, "%.1f")) view->model.sigma_center = sc, edited = true;
        ImGui::SameLine();
        if (ImGui::GetContentRegionAvail().x < slider) ImGui::NewLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
        if (LocalizedSliderFloat(lang, tr(lang, Text::mach_surround_sigma), &ss, 1.0f, 40.0f, "%.1f")) view->model.sigma_surround = ss, edited = true;
        ImGui::SameLine();
        if (ImGui::GetContentRegionAvail().x < slider) ImGui::NewLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
        if (LocalizedSliderFloat(lang, "k", &k, 0.0f, 2.0f, "%.2f")) view->model.strength = k, edited = true;

        if (!view->along_line) {  // the columns of a row (a line is plotted whole)
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12);
            if (ImGui::DragIntRange2(tr(lang, Text::mach_columns), &view->x_min, &view->x_max, 1.0f, 0, any->width, tr(lang, Text::mach_from),
                                     tr(lang, Text::mach_to))) edited = true;
            SameLineIfFits(ImGui::CalcTextSize(tr(lang, Text::mach_whole_row), nullptr, true).x + st.FramePadding.x * 2);
            if (ImGui::Button(tr(lang, Text::mach_whole_row))) {
                view->x_min = 0;
                view->x_max = any->width;
                edited = true;
            }
            if (d.current_x) {
                SameLineIfFits(ImGui::CalcTextSize(tr(lang, Text::mach_around_p), nullptr, true).x + st.FramePadding.x * 2);
                if (ImGui::Button(tr(lang, Text::mach_around_p))) {
                    view->x_min = std::max(0, *d.current_x - 40);
                    view->x_max = std::min(any->width, *d.current_x + 40);
                    edited = true;
                }
            }
        }
    }
    // Thumbnail with the row or the line; drag on it to choose the row, or to draw the line.
    const float thumb = std::max(ImGui::GetFontSize() * 4.0f,
                                 std::min(ImGui::GetFontSize() * (view->along_line ? 12.0f : 9.0f), ImGui::GetContentRegionAvail().y * 0.3f));
    const float tw = thumb * float(any->width) / float(any->height);
    const ImVec2 tp = ImGui::GetCursorScreenPos();
    const int ti = view->methods[1] ? 1 : 0;
    ImGui::InvisibleButton("##thumbnail", ImVec2(tw, thumb));
    view->thumb_min = tp;
    view->thumb_max = ImVec2(tp.x + tw, tp.y + thumb);
    ImDrawList* tdl = ImGui::GetWindowDrawList();
    if (d.images[std::size_t(ti)]) tdl->AddImage(d.images[std::size_t(ti)].id, tp, ImVec2(tp.x + tw, tp.y + thumb));
    else tdl->AddRectFilled(tp, ImVec2(tp.x + tw, tp.y + thumb), ImGui::GetColorU32(ImGuiCol_FrameBg));
    const float W = float(any->width), H = float(any->height);
    // Screen <-> window coordinates of the picture (y up), clamped to the image.
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const double mx = std::clamp(double((mouse.x - tp.x) / tw * W), 0.0, double(W));
    const double my = std::clamp(double(H - (mouse.y - tp.y) / thumb * H), 0.0, double(H));
    auto on_thumb = [&](double x, double y) { return ImVec2(tp.x + float(x) / W * tw, tp.y + (H - float(y)) / H * thumb); };
    const bool pressed_here = ImGui::IsItemActive() || (ImGui::IsItemHovered() && ImGui::IsMouseDown(ImGuiMouseButton_Left));
    ProfileLine& L = view->line;
    // A line from a state file (or none yet) kept inside the image.
    if (!(std::isfinite(L.ax) && std::isfinite(L.ay) && std::isfinite(L.bx) && std::isfinite(L.by))) L = ProfileLine{};
    L.ax = std::clamp(L.ax, 0.0, double(W)), L.bx = std::clamp(L.bx, 0.0, double(W));
    L.ay = std::clamp(L.ay, 0.0, double(H)), L.by = std::clamp(L.by, 0.0, double(H));
    if (view->along_line) {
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
        if (L.length() < 1.0 && !view->dragging_line) L = ProfileLine{0, double(H) * 0.5, double(W), double(H) * 0.5};
        const ImVec2 a = on_thumb(L.ax, L.ay), b = on_thumb(L.bx, L.by);
        tdl->AddLine(a, b, IM_COL32(255, 255, 255, 230), 4.0f);
        tdl->AddLine(a, b, IM_COL32(220, 0, 90, 255), 2.0f);
        tdl->AddCircleFilled(a, 4.0f, IM_COL32(220, 0, 90, 255));
        tdl->AddText(ImVec2(a.x + 4, a.y - ImGui::GetFontSize()), IM_COL32(220, 0, 90, 255), "a");
        tdl->AddText(ImVec2(b.x + 4, b.y - ImGui::GetFontSize()), IM_COL32(220, 0, 90, 255), "b");
    } else {
        if (pressed_here) {
            view->row = std::clamp(any->height - 1 - int((mouse.y - tp.y) / thumb * H), 0, any->height - 1);
            view->follow_scanline = false;
            edited = true;
        }
        const float ly = tp.y + (float(any->height - 1 - view->row) + 0.5f) * thumb / H;
        tdl->AddLine(ImVec2(tp.x, ly), ImVec2(tp.x + tw, ly), IM_COL32(220, 0, 90, 255), 2.0f);
    }
    ImGui::SameLine();
    ImGui::BeginGroup();
    if (ImGui::RadioButton(tr(lang, Text::mach_along_row), !view->along_line)) {
        view->along_line = false;
        edited = true;
    }
    SameLineIfFits(ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize(tr(lang, Text::mach_along_line), nullptr, true).x);
    if (ImGui::RadioButton(tr(lang, Text::mach_along_line), view->along_line)) {
        view->along_line = true;
        edited = true;
    }
    if (view->along_line) {
        WrappedText(localized(format(tr(lang, Text::mach_line_text), L.ax, L.ay, L.bx, L.by, L.length()), lang));
    } else {
        WrappedTextF(tr(lang, Text::mach_row_text), view->row);
    }
    ImGui::EndGroup();

    std::array<std::vector<double>, 3> prof, der, seen;
    std::vector<Series> ps, ds;
    for (std::size_t i = 0; i < 3; ++i) {
        if (!view->methods[i] || !snap->images[i]) continue;
        prof[i] = view->along_line ? line_profile(*snap->images[i], L, view->channel) : row_profile(*snap->images[i], view->row, view->channel);
        der[i] = derivative(prof[i]);
        ps.push_back(Series{&prof[i], kMethodColor[i], 2.0f, 0.5, method_label(kCompareMethods[i], lang)});
        ds.push_back(Series{&der[i], kMethodColor[i], 2.0f, 1.0, method_label(kCompareMethods[i], lang)});
    }
    for (std::size_t i = 0; i < 3 && view->perceived; ++i) {
        if (prof[i].empty()) continue;
        seen[i] = perceived_brightness(prof[i], view->model);
        ImVec4 c = ImGui::ColorConvertU32ToFloat4(kMethodColor[i]);
        c.w = 0.8f;
        ps.push_back(Series{&seen[i], ImGui::ColorConvertFloat4ToU32(c), 2.5f, 0.5, "", true});
    }
    std::vector<int> edges;
    if (view->edges && snap->traced) {
        edges = view->along_line ? line_polygon_edges(snap->traced->recording, L, any->width, any->height)
                                 : polygon_edges(snap->traced->recording, view->row, any->width);
    }
    // Row: the chosen columns; line: all of it (x = distance along the line in samples, about pixels).
    const int x0 = view->along_line ? 0 : view->x_min;
    const int x1 = view->along_line ? int(line_pixels(L, any->width, any->height).size()) : view->x_max;
    double lo = 0, hi = 1;
    range_of(ps, &lo, &hi, x0, x1);
    const float avail = std::max(ImGui::GetContentRegionAvail().y, ImGui::GetFontSize() * 24.0f);
    const float w = ImGui::GetContentRegionAvail().x;
    WrappedText(tr(lang, view->along_line ? Text::mach_plot_line : Text::mach_plot_row));
    Plot("##profile", ImVec2(w, std::max(ImGui::GetFontSize() * 9.0f, avail * 0.36f)), ps, x0, x1, lo, hi, &edges, lang);
    if (view->perceived) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        WrappedText(tr(lang, Text::mach_perceived_range));
        ImGui::PopStyleColor();
    }
    WrappedText(tr(lang, view->along_line ? Text::mach_derivative_line : Text::mach_derivative_row));
    range_of(ds, &lo, &hi, x0, x1);
    Plot("##derivative", ImVec2(w, std::max(ImGui::GetFontSize() * 7.0f, avail * 0.22f)), ds, x0, x1, lo, hi, &edges, lang);
    ImGui::Separator();
    edited |= BandsDemo(view, lang);
    return edited;
}

}  // namespace shadestep::ui
