// The compare figure: flat, Gouraud and Phong of the step's scene (core renders) and OpenGL's
// image of the step's method, each labelled with its lighting form and viewer; the difference
// between the core and OpenGL amplified on a colour scale with a legend; the statistics as a caption.
#include "figures/common.hpp"

#include "shadestep/compare.hpp"

#include <algorithm>
#include <cmath>

namespace shadestep::fig {

namespace {

// The amplified difference scale: (upper bound of the largest channel difference, colour).
struct Band {
    int upto;
    Color color;
    const char* label;  // "" = the number range
};
constexpr Band kBands[] = {
    {0, Color{235, 235, 235}, ""},      {1, okabe_ito::sky_blue, "1"},     {2, okabe_ito::bluish_green, "2"},
    {4, okabe_ito::yellow, "3–4"},      {8, okabe_ito::orange, "5–8"},     {16, okabe_ito::vermillion, "9–16"},
    {255, okabe_ito::reddish_purple, "> 16"},
};
constexpr Color kOneOnly{0, 0, 0};

Color band_color(int e) {
    for (const Band& b : kBands)
        if (e <= b.upto) return b.color;
    return kBands[6].color;
}

}  // namespace

void draw_compare(Ctx& x) {
    Canvas& c = x.c;
    const LessonStep& step = x.step();
    const Scene& scene = x.scene();
    const Language lang = x.lang();
    // 1. The tiles: the methods, then OpenGL, then the difference.
    std::vector<Method> methods;
    if (step.method == Method::color) methods.push_back(Method::color);
    else methods = {Method::flat, Method::gouraud, Method::phong};
    if (step.compare_method && std::find(methods.begin(), methods.end(), *step.compare_method) == methods.end())
        methods.push_back(*step.compare_method);
    const std::string form = std::string(lighting_word(scene.shading.lighting, lang)) + ", " +
                             x.w(viewer_local(scene) ? W::viewer_local : W::viewer_infinite);
    struct Tile {
        std::string title, sub;
        Framebuffer image;
        Color accent;
        bool legend = false;
    };
    std::vector<Tile> tiles;
    for (Method m : methods) {
        Scene s2 = scene;
        s2.shading.method = m;
        tiles.push_back(Tile{method_word(m, lang), m == Method::color ? "" : form, m == step.method ? x.image() : render(s2),
                             method_color(m)});
    }
    std::optional<Reference> ref = x.in.reference ? x.in.reference(scene) : std::nullopt;
    std::vector<std::string> caption;
    const Rgba8 clear = to_rgba8(scene.clear_color);
    if (ref && (ref->image.width != x.image().width || ref->image.height != x.image().height)) {
        caption.push_back(x.w(W::compare_same_size));
        ref.reset();
    }
    if (ref) {
        tiles.push_back(Tile{std::string(x.w(W::opengl)) + " " + ref->label, step.method == Method::color ? "" : form, ref->image, kOpenGlColor});
        const Framebuffer& core = x.image();
        const CompareStats st = compare_images(core, ref->image, clear);
        const PixelMask ca = coverage_from_clear(core, clear), cb = coverage_from_clear(ref->image, clear);
        Framebuffer diff(core.width, core.height, Rgba8{255, 255, 255, 255});
        for (int yy = 0; yy < core.height; ++yy)
            for (int xx = 0; xx < core.width; ++xx) {
                const bool a = ca.at(xx, yy), b = cb.at(xx, yy);
                if (!a && !b) continue;
                Color col = kOneOnly;
                if (a && b) {
                    const Rgba8 p = core.at(xx, yy), q = ref->image.at(xx, yy);
                    const int e = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
                    col = band_color(e);
                }
                diff.at(xx, yy) = Rgba8{col.r, col.g, col.b, 255};
            }
        tiles.push_back(Tile{subst(x.w(W::compare_diff_title), {method_word(step.method, lang)}), x.w(W::compare_scale), diff, kInk, true});
        caption.push_back(subst(x.w(W::compare_stats, (long long)st.pixels_compared),
                                {method_word(step.method, lang), std::to_string(st.pixels_compared), x.num(100.0 * st.equal_fraction(), 2),
                                 std::to_string(st.max_abs_error), x.num(st.mean_abs_error, 4)}));
    } else {
        // Why there is none: OpenGL has no such method or equation.
        const W why = scene.shading.lighting == LightingForm::phong_reflection ? W::compare_no_reflection
                      : step.method == Method::phong && scene.shading.lighting == LightingForm::fixed_function ? W::compare_no_fixed_phong
                                                                                                                : W::compare_no_reference;
        caption.push_back(subst(x.w(why), {method_word(step.method, lang)}));
    }

    // 2. Layout: up to three tiles a row, each with two title lines; the legend under the diff.
    const double top = x.title();
    const double cap_top = x.caption_box(caption);
    const double mg = x.u() * 0.8, gap = x.u() * 0.8;
    const int n = int(tiles.size()), cols = std::min(n, 3), rows = (n + cols - 1) / cols;
    const Font tf = x.font(1.0, true), sf = x.font(0.8);
    const double cell_w0 = (x.size.width - 2 * mg - gap * (cols - 1)) / cols;
    // Each tile's second line (lighting form, viewer) wrapped to its column, never past it.
    // And its title (after the swatch) wrapped the same way.
    std::size_t sub_lines = 1, title_lines = 1;
    std::vector<std::vector<std::string>> subs, titles;
    for (const Tile& t : tiles) {
        subs.push_back(t.sub.empty() ? std::vector<std::string>{} : x.wrap(t.sub, sf, cell_w0));
        titles.push_back(x.wrap(t.title, tf, cell_w0 - tf.size * 1.2));
        sub_lines = std::max(sub_lines, subs.back().size());
        title_lines = std::max(title_lines, titles.back().size());
    }
    const double head = tf.size * 1.3 * double(title_lines) + sf.size * 1.3 * double(sub_lines);
    const bool has_legend = std::any_of(tiles.begin(), tiles.end(), [](const Tile& t) { return t.legend; });
    const double legend_h = has_legend ? x.u() * 2.6 : 0;
    const double cell_w = cell_w0;
    const double cell_h = (cap_top - top - mg - gap * (rows - 1) - legend_h) / rows - head;
    const Framebuffer& any = tiles.front().image;
    const double k = std::max(0.01, std::min(cell_w / any.width, cell_h / any.height));
    const double iw = any.width * k, ih = any.height * k;
    // The rows as tall as their images, the block centred between the title and the caption.
    const double block = rows * (head + ih) + (rows - 1) * gap + legend_h;
    const double y0 = top + std::max(0.0, (cap_top - mg - top - block) / 2);
    for (int i = 0; i < n; ++i) {
        const Tile& t = tiles[std::size_t(i)];
        const int col = i % cols, row = i / cols;
        const double cx = mg + col * (cell_w + gap);
        const double tx = cx + (cell_w - iw) / 2;
        // The text starts where the image does, or further left when it would not fit.
        double text_w = 0;
        for (const std::string& l : titles[std::size_t(i)]) text_w = std::max(text_w, c.text_width(l, tf) + tf.size * 1.2);
        for (const std::string& l : subs[std::size_t(i)]) text_w = std::max(text_w, c.text_width(l, sf));
        const double text_x = std::max(cx, std::min(tx, cx + cell_w - text_w));
        const double ty = y0 + row * (head + ih + gap);
        // A swatch of the method's colour, the title in ink (yellow-orange text reads badly on white).
        const double sw = tf.size * 0.8;
        c.fill_rect(Rect{text_x, ty + c.ascent(tf) - sw, sw, sw}, t.accent);
        double sy = ty + c.ascent(tf);
        for (const std::string& l : titles[std::size_t(i)]) {
            c.text({text_x + sw * 1.4, sy}, l, TextStyle{tf, kInk, HAlign::left, VAlign::baseline});
            sy += tf.size * 1.3;
        }
        sy = ty + tf.size * 1.3 * double(title_lines) + c.ascent(sf);
        for (const std::string& l : subs[std::size_t(i)]) {
            c.text({text_x, sy}, l, TextStyle{sf, kInk, HAlign::left, VAlign::baseline});
            sy += sf.size * 1.3;
        }
        const Rect r{tx, ty + head, iw, ih};
        c.image(sharp(t.image, iw), r);
        c.stroke_rect(r, x.stroke(kGrid, 0.6));
        if (t.legend) {
            // Swatches with their ranges, then "drawn by one only".
            const Font lf = x.font(0.75);
            double lx = tx, ly = r.bottom() + x.u() * 0.5;
            auto swatch = [&](Color sc, const std::string& label) {
                const double box = lf.size * 1.1;
                c.fill_rect(Rect{lx, ly, box, box}, sc);
                c.stroke_rect(Rect{lx, ly, box, box}, Stroke{kGrid, 2.0, false});
                c.text({lx + box * 1.25, ly + box / 2}, label, TextStyle{lf, kInk, HAlign::left, VAlign::middle});
                lx += box * 1.25 + c.text_width(label, lf) + lf.size * 0.7;
                if (lx > x.size.width - mg - lf.size * 6) lx = tx, ly += box * 1.5;
            };
            for (const Band& b : kBands) swatch(b.color, b.label[0] ? b.label : x.w(W::compare_equal));
            swatch(kOneOnly, x.w(W::compare_differs_by));
        }
    }
}

}  // namespace shadestep::fig
