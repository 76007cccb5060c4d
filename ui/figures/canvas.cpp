#include "figures/canvas.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace shadestep::fig {

void Canvas::fill_rect(Rect r, Color c) {
    const Point p[4] = {{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
    fill_polygon(p, c);
}

void Canvas::stroke_rect(Rect r, const Stroke& s) {
    const Point p[4] = {{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
    polyline(p, s, true);
}

void Canvas::arrow(Point a, Point b, const Stroke& s, double head) {
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len < 1e-9) return;
    if (head <= 0) head = std::max(12.0, s.width * 5.0);
    head = std::min(head, len * 0.6);
    const double ux = dx / len, uy = dy / len;
    const Point base{b.x - ux * head, b.y - uy * head};
    line(a, base, s);
    const double w = head * 0.45;
    const Point tip[3] = {b, {base.x - uy * w, base.y + ux * w}, {base.x + uy * w, base.y - ux * w}};
    fill_polygon(tip, s.color);
}

std::vector<TextRun> text_runs(std::string_view s) {
    std::vector<TextRun> runs(1);
    auto add = [&](std::string_view t, int shift) {
        if (t.empty()) return;
        if (runs.back().shift != shift && !runs.back().text.empty()) runs.emplace_back();
        runs.back().shift = shift;
        runs.back().text += t;
    };
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char ch = s[i];
        if ((ch == '^' || ch == '_') && i + 1 < s.size() && s[i + 1] == '[') {
            const std::size_t close = s.find(']', i + 2);
            if (close != std::string_view::npos && close > i + 2) {
                add(s.substr(i + 2, close - i - 2), ch == '^' ? 1 : -1);
                i = close;
                continue;
            }
        }
        if (ch == '^' && i + 1 < s.size() && std::isalnum(static_cast<unsigned char>(s[i + 1]))) {
            std::size_t end = i + 1;
            while (end < s.size() && std::isalnum(static_cast<unsigned char>(s[end]))) ++end;
            add(s.substr(i + 1, end - i - 1), 1);
            i = end - 1;
            continue;
        }
        add(s.substr(i, 1), 0);
    }
    return runs;
}

Font run_font(const Font& f, int shift, double min_size) {
    Font r = f;
    if (shift != 0) r.size = std::max(min_size, f.size * 0.7);
    return r;
}

RunReach run_reach(std::string_view utf8, const Font& f) {
    RunReach r;
    if (utf8.find_first_of("^_") == std::string_view::npos) return r;
    for (const TextRun& run : text_runs(utf8)) {
        if (run.shift > 0) r.above = f.size * kSuperscriptRaise;
        if (run.shift < 0) r.below = f.size * kSubscriptDrop;
    }
    return r;
}

double RunCanvas::text_width(std::string_view utf8, const Font& font) {
    if (utf8.find_first_of("^_") == std::string_view::npos) return in_.text_width(utf8, font);
    double w = 0;
    for (const TextRun& r : text_runs(utf8)) w += in_.text_width(r.text, run_font(font, r.shift, min_));
    return w;
}

void RunCanvas::text(Point at, std::string_view utf8, const TextStyle& style) {
    const std::vector<TextRun> runs = text_runs(utf8);
    if (runs.size() == 1 && runs[0].shift == 0) {
        in_.text(at, runs[0].text, style);
        return;
    }
    // The whole line's baseline-left point, then each run from there.
    const double w = text_width(utf8, style.font), asc = in_.ascent(style.font), desc = in_.descent(style.font);
    double x = at.x - (style.h == HAlign::center ? w / 2 : style.h == HAlign::right ? w : 0);
    const double y = at.y + (style.v == VAlign::top ? asc : style.v == VAlign::middle ? (asc - desc) / 2 : style.v == VAlign::bottom ? -desc : 0);
    for (const TextRun& r : runs) {
        TextStyle rs = style;
        rs.font = run_font(style.font, r.shift, min_);
        rs.h = HAlign::left, rs.v = VAlign::baseline;
        const double dy = r.shift > 0 ? -style.font.size * kSuperscriptRaise : r.shift < 0 ? style.font.size * kSubscriptDrop : 0;
        in_.text({x, y + dy}, r.text, rs);
        x += in_.text_width(r.text, rs.font);
    }
}

}  // namespace shadestep::fig
