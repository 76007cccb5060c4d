#include "figures/common.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace shadestep::fig {

std::string subst(std::string_view pattern, std::initializer_list<std::string_view> args) {
    std::string out;
    auto it = args.begin();
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] == '{' && i + 1 < pattern.size() && pattern[i + 1] == '}' && it != args.end()) {
            out += *it++;
            ++i;
        } else {
            out += pattern[i];
        }
    }
    return out;
}

const char* method_word(Method m, Language lang) {
    switch (m) {
        case Method::flat: return word(lang, W::method_flat);
        case Method::gouraud: return word(lang, W::method_gouraud);
        case Method::phong: return word(lang, W::method_phong);
        case Method::color: return word(lang, W::method_color);
    }
    return "";
}

std::string count_text(long long n, Language lang) {
    const std::string digits = std::to_string(n < 0 ? -n : n);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += lang == Language::pt ? '.' : ',';
        out += digits[i];
    }
    return n < 0 ? "−" + out : out;
}

const char* lighting_word(LightingForm f, Language lang) {
    switch (f) {
        case LightingForm::fixed_function: return word(lang, W::form_fixed);
        case LightingForm::deck_shader: return word(lang, W::form_deck);
        case LightingForm::deck_shader_clamped: return word(lang, W::form_deck_clamped);
        case LightingForm::phong_reflection: return word(lang, W::form_phong_reflection);
    }
    return "";
}

bool viewer_local(const Scene& s) {
    return s.light_model.local_viewer || !fixed_equation(s.shading.lighting);
}

std::string true_minus(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
        const bool digit_next = i + 1 < text.size() && std::isdigit(at(i + 1));
        const bool word_before = i > 0 && (std::isalnum(at(i - 1)) || text[i - 1] == '-');
        if (text[i] == '-' && digit_next && !word_before) out += "−";
        else out += text[i];
    }
    return out;
}

std::string Ctx::fill(const std::string& text) {
    Result<std::string> r = render_text_at(*in.lesson, in.step, in.lesson->steps.at(in.step).show, text, in.lang, scene(), rec(), "", in.hidden);
    if (!r) {
        if (error.empty()) error = r.error().message();
        return "";
    }
    return true_minus(*r);
}

std::string Ctx::try_fill(const std::string& text) {
    Result<std::string> r = render_text_at(*in.lesson, in.step, in.lesson->steps.at(in.step).show, text, in.lang, scene(), rec(), "", in.hidden);
    return r ? true_minus(*r) : std::string();
}

std::string Ctx::model_sum(const std::string& ch, const std::string& site) {
    const std::string terms = fill("{kaIa" + ch + site + "} + {diffuse" + ch + site + "} + {specular" + ch + site + "}");
    const std::string sum = fill("{I" + ch + site + "}"), raw = try_fill("{Iraw" + ch + site + "}");
    return terms + " = " + (raw.empty() || raw == sum ? sum : raw + " → " + sum);
}

std::vector<std::string> Ctx::wrap(const std::string& text, const Font& f, double width) {
    // Break points: spaces at parenthesis depth 0.
    std::vector<std::string> words;
    std::string cur;
    int depth = 0;
    for (char ch : text) {
        if (ch == '(') ++depth;
        if (ch == ')') depth = std::max(0, depth - 1);
        if (ch == ' ' && depth == 0) {
            words.push_back(cur);
            cur.clear();
        } else {
            cur += ch;
        }
    }
    words.push_back(cur);
    // No break after "=": it goes with its right-hand side, and a short right-hand side ("120",
    // "5,267") with its left-hand side too, so "y = 120" is never split.
    for (std::size_t i = 0; i + 1 < words.size();) {
        if (words[i] != "=") {
            ++i;
            continue;
        }
        const bool short_rhs = words[i + 1].size() <= 6;
        words[i] += " " + words[i + 1];
        words.erase(words.begin() + std::ptrdiff_t(i) + 1);
        if (short_rhs && i > 0) {
            words[i - 1] += " " + words[i];
            words.erase(words.begin() + std::ptrdiff_t(i));
        } else {
            ++i;
        }
    }
    std::vector<std::string> lines;
    std::string line;
    for (const std::string& wd : words) {
        const std::string candidate = line.empty() ? wd : line + " " + wd;
        if (!line.empty() && c.text_width(candidate, f) > width) {
            lines.push_back(line);
            line = wd;
        } else {
            line = candidate;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

double Ctx::paragraph(Rect r, const std::string& text, const TextStyle& style, double leading) {
    const std::vector<std::string> lines = wrap(text, style.font, r.w);
    const double step = style.font.size * leading;
    double y = r.y + c.ascent(style.font), extra = 0;
    TextStyle s = style;
    s.v = VAlign::baseline;
    for (const std::string& l : lines) {
        const RunReach reach = run_reach(l, style.font);  // a line with superscripts or subscripts takes their room
        const double x = style.h == HAlign::left ? r.x : style.h == HAlign::center ? r.x + r.w / 2 : r.right();
        c.text({x, y + reach.above}, l, s);
        y += step + reach.above + reach.below;
        extra += reach.above + reach.below;
    }
    return double(lines.size()) * step + extra;
}

double Ctx::title(const std::string& extra) {
    const double m = u() * 0.8;
    std::string t = in.title;
    if (!extra.empty()) t += (t.empty() ? "" : " — ") + extra;
    if (t.empty()) return m;
    TextStyle s{font(1.25, true), kInk, HAlign::left, VAlign::top};
    return m + paragraph(Rect{m, m, size.width - 2 * m, 0}, t, s, 1.2) + u() * 0.4;
}

double Ctx::caption_box(const std::vector<std::string>& lines, bool mono) {
    const double m = u() * 0.8, pad = u() * 0.5;
    if (!in.caption) return size.height - m;
    const double width = size.width - 2 * m - 2 * pad;
    struct L {
        std::string text;
        Font f;
    };
    std::vector<L> all;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        const Font f = font(1.0, false, mono);
        for (const std::string& l : wrap(lines[i], f, width)) all.push_back(L{l, f});
    }
    if (all.empty()) return size.height - m;
    // Each line's height, with the room its superscripts and subscripts reach into.
    auto line_h = [](const L& l) {
        const RunReach r = run_reach(l.text, l.f);
        return l.f.size * 1.35 + r.above + r.below;
    };
    double h = 2 * pad;
    for (const L& l : all) h += line_h(l);
    const double top = size.height - m - h;
    c.fill_rect(Rect{m, top, size.width - 2 * m, h}, kBoxFill);
    c.stroke_rect(Rect{m, top, size.width - 2 * m, h}, stroke(kGrid, 1.0));
    double y = top + pad;
    for (const L& l : all) {
        c.text({m + pad, y + run_reach(l.text, l.f).above + c.ascent(l.f)}, l.text, TextStyle{l.f, kInk, HAlign::left, VAlign::baseline});
        y += line_h(l);
    }
    return top;
}

void Ctx::badge(Point at, const std::string& text, Color fg, Color bg, double scale) {
    const Font f = font(scale, true);
    const double tw = c.text_width(text, f), pad = f.size * 0.3;
    const double h = c.ascent(f) + c.descent(f);
    c.fill_rect(Rect{at.x - tw / 2 - pad, at.y - h / 2 - pad * 0.5, tw + 2 * pad, h + pad}, bg);
    c.text({at.x, at.y}, text, TextStyle{f, fg, HAlign::center, VAlign::middle});
}

Where locate(const Ctx& x) {
    Where w;
    Result<FocusTrace> found = locate_focus(x.step().show, x.rec());
    if (!found) return w;  // the recording does not hold the focus: the figure draws without it
    const FocusTrace& t = found.value();
    if (t.polygon) w.polygon = t.polygon_index;
    w.verts = t.vertices;
    w.scanline = t.scanline;
    w.pixel = t.pixel;
    return w;
}

std::size_t vertex_with_label(const std::vector<WindowVertex>& verts, int label) {
    for (std::size_t i = 0; i < verts.size(); ++i)
        if (verts[i].label == label) return i;
    return verts.size();
}

Framebuffer sharp(const Framebuffer& image, double target_width) {
    const int k = std::clamp(int(std::floor(target_width / std::max(1, image.width))), 1, 16);
    if (k == 1 || image.width * k > 4096) return image;
    Framebuffer out(image.width * k, image.height * k, Rgba8{});
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) out.at(x, y) = image.at(x / k, y / k);
    return out;
}

}  // namespace shadestep::fig
