// The term map figure (figures/map_figure.hpp): the map's image on the left, its colour bar
// and what it shows on the right.
#include "figures/map_figure.hpp"

#include "figures/common.hpp"

#include "shadestep/vocabulary.hpp"

#include <algorithm>
#include <cmath>

namespace shadestep::fig {

namespace {

const char* channel_name(MapChannel ch) {
    switch (ch) {
        case MapChannel::r: return "r";
        case MapChannel::g: return "g";
        case MapChannel::b: return "b";
        case MapChannel::mean: break;
    }
    return "";
}

std::string base_label(const MapSpec& spec, Language lang) {
    namespace v = vocabulary;
    switch (spec.quantity) {
        case MapQuantity::N_dot_L: return v::typeset(v::Name::N_dot_L);
        case MapQuantity::N_dot_H: return v::typeset(v::Name::N_dot_H);
        case MapQuantity::N_dot_H_ns: return v::typeset(v::Name::N_dot_H_ns);
        case MapQuantity::diffuse: return word(lang, W::term_diffuse);
        case MapQuantity::specular: return word(lang, W::term_specular);
        case MapQuantity::kaIa: return word(lang, W::term_ambient);
        case MapQuantity::clamp: return word(lang, W::map_clamp);
        case MapQuantity::w4: return word(lang, W::map_weight_w4);
        case MapQuantity::difference:
            return subst(word(lang, W::map_difference), {method_word(spec.a, lang), method_word(spec.b, lang)});
    }
    return "";
}

std::vector<double> tick_values(const MapScale& s) {
    if (!(s.hi > s.lo)) return {s.lo};
    std::vector<double> out;
    for (int i = 0; i <= 4; ++i) out.push_back(s.lo + (s.hi - s.lo) * i / 4.0);
    return out;
}

}  // namespace

std::string map_label(const MapSpec& spec, Language lang) {
    std::string out = base_label(spec, lang);
    if (!colour_quantity(spec.quantity)) return out;
    out += ", ";
    out += spec.channel == MapChannel::mean ? word(lang, W::map_channel_mean) : subst(word(lang, W::map_channel), {channel_name(spec.channel)});
    return out;
}

std::string map_note(const MapSpec& spec, Language lang) {
    if (spec.quantity == MapQuantity::w4) return word(lang, W::map_w4_note);
    if (spec.quantity == MapQuantity::difference)
        return subst(word(lang, W::map_difference_note), {method_word(spec.a, lang), method_word(spec.b, lang)});
    std::string out = word(lang, W::map_per_pixel);
    if (spec.quantity == MapQuantity::clamp) out += "; " + std::string(word(lang, W::map_clamp_note));
    return out;
}

int map_decimals(const MapScale& scale) {
    const double span = std::max(std::abs(scale.hi - scale.lo), std::max(std::abs(scale.lo), std::abs(scale.hi)) * 1e-3);
    if (!(span > 0) || !std::isfinite(span)) return 2;
    return std::clamp(int(std::ceil(-std::log10(span))) + 2, 2, 6);
}

std::string map_number(double v, const MapScale& scale, Language lang) { return format_number(v, map_decimals(scale), lang); }

double color_bar_labels_width(Canvas& c, const MapScale& scale, Language lang, const Font& font) {
    double w = 0;
    for (double v : tick_values(scale)) w = std::max(w, c.text_width(map_number(v, scale, lang), font));
    return w + font.size * 0.6;
}

void draw_color_bar(Canvas& c, Rect bar, const MapScale& scale, Language lang, const Font& font, Color ink) {
    constexpr int kBands = 96;
    for (int i = 0; i < kBands; ++i) {
        const double v = scale.lo + (scale.hi - scale.lo) * (i + 0.5) / kBands;
        const Rgba8 col = scale.color(v);
        const double y1 = bar.bottom() - bar.h * i / kBands, y0 = bar.bottom() - bar.h * (i + 1) / kBands;
        c.fill_rect(Rect{bar.x, y0, bar.w, y1 - y0 + 0.5}, Color{col.r, col.g, col.b, 255});
    }
    const Stroke s{ink, std::max(1.0, font.size / 14.0), false};
    c.stroke_rect(bar, s);
    const std::vector<double> ticks = tick_values(scale);
    for (double v : ticks) {
        const double t = scale.hi > scale.lo ? (v - scale.lo) / (scale.hi - scale.lo) : 0.5;
        const double y = bar.bottom() - bar.h * t;
        c.line({bar.right(), y}, {bar.right() + font.size * 0.3, y}, s);
        c.text({bar.right() + font.size * 0.45, y}, map_number(v, scale, lang), TextStyle{font, ink, HAlign::left, VAlign::middle});
    }
}

Result<bool> draw_map_figure(Canvas& canvas, const MapFigureInput& input, const FigureSize& size) {
    const TermMap& map = *input.map;
    FigureInput fi;
    fi.lang = input.lang;
    fi.title = input.title.empty() ? input.scene_name : input.title;
    Ctx x{canvas, fi, size, {}};
    const Language lang = input.lang;
    canvas.fill_rect(Rect{0, 0, size.width, size.height}, kPaper);
    const std::string label = map_label(map.spec, lang);
    const double top = x.title(subst(x.w(W::map_title), {base_label(map.spec, lang)}));
    const double m = x.u() * 0.8;
    // The image: as large as the height allows, left; the scale and the words right of it.
    const double right_w = std::max(size.width * 0.32, x.u() * 12.0);
    const double avail_w = size.width - right_w - 3 * m, avail_h = size.height - top - m;
    const double aspect = map.height > 0 ? double(map.width) / double(map.height) : 1.0;
    const double img_h = std::min(avail_h, avail_w / aspect), img_w = img_h * aspect;
    const Rect img{m, top, img_w, img_h};
    const MapScale scale = map_scale(map);
    canvas.begin_group("map");
    canvas.image(term_map_image(map, scale, kMapBackground), img);
    canvas.end_group();
    canvas.stroke_rect(img, x.stroke(kGrid, 0.5));
    // The colour bar, its ticks and the words.
    const double col_x = img.right() + m * 1.5, col_w = size.width - m - col_x;
    const Font f = x.font(0.85), bold = x.font(0.95, true);
    double y = top;
    y += x.paragraph(Rect{col_x, y, col_w, 0}, label, TextStyle{bold, kInk, HAlign::left, VAlign::top}, 1.2) + x.u() * 0.4;
    const double bar_h = std::max(x.u() * 6.0, (top + img_h - y) * 0.5);
    canvas.begin_group("color-bar");
    draw_color_bar(canvas, Rect{col_x, y, x.u() * 1.3, bar_h}, scale, lang, f, kInk);
    canvas.end_group();
    y += bar_h + x.u() * 0.8;
    std::vector<std::string> lines;
    lines.push_back(subst(x.w(W::map_range), {map_number(map.min, scale, lang), map_number(map.max, scale, lang)}));
    lines.push_back(subst(x.w(W::map_covered, (long long)map.covered_count), {std::to_string(map.covered_count)}));
    if (lighting_quantity(map.spec.quantity))
        lines.push_back(subst(x.w(W::map_saturated, (long long)map.saturated_count), {std::to_string(map.saturated_count)}));
    lines.push_back(map_note(map.spec, lang));
    lines.push_back(x.w(W::map_background));
    const TextStyle body{f, kInk, HAlign::left, VAlign::top};
    for (const std::string& l : lines) y += x.paragraph(Rect{col_x, y, col_w, 0}, l, body, 1.25) + x.u() * 0.3;
    return true;
}

}  // namespace shadestep::fig
