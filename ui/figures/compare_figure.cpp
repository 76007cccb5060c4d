// The compare figure: what the step compares (its method and its compare side, each with its own
// lighting and viewer; or the asked methods; or flat, Gouraud and Phong), each tile labelled with
// how its image was lit, and OpenGL's image of the step's method with the difference amplified on
// a colour scale with a legend and the statistics as a caption.
#include "figures/common.hpp"

#include "shadestep/compare.hpp"
#include "shadestep/lesson.hpp"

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

struct Tile {
    std::string title, sub;
    Framebuffer image;
    Color accent;
    bool legend = false;
};

// The difference of the core's image and OpenGL's, amplified on kBands' scale.
Framebuffer difference_image(const Framebuffer& core, const Framebuffer& gl, Rgba8 clear) {
    const PixelMask ca = coverage_from_clear(core, clear), cb = coverage_from_clear(gl, clear);
    Framebuffer diff(core.width, core.height, Rgba8{255, 255, 255, 255});
    for (int yy = 0; yy < core.height; ++yy)
        for (int xx = 0; xx < core.width; ++xx) {
            const bool a = ca.at(xx, yy), b = cb.at(xx, yy);
            if (!a && !b) continue;
            Color col = kOneOnly;
            if (a && b) {
                const Rgba8 p = core.at(xx, yy), q = gl.at(xx, yy);
                const int e = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
                col = band_color(e);
            }
            diff.at(xx, yy) = Rgba8{col.r, col.g, col.b, 255};
        }
    return diff;
}

// What a tile's image was computed with, in the deck's words: the lighting form as the method
// evaluates it (Phong evaluates OpenGL's fixed-function model at every pixel; flat and Gouraud
// evaluate the lecture shader's model once per polygon or at the vertices), then the viewer.
std::string tile_form(const Scene& s, Method m, Language lang) {
    const LightingForm f = s.shading.lighting;
    W id = W::count;
    if (f == LightingForm::fixed_function && m == Method::phong) id = W::form_fixed_per_pixel;
    if ((f == LightingForm::deck_shader || f == LightingForm::deck_shader_clamped) && m == Method::gouraud) id = W::form_deck_vertices;
    if ((f == LightingForm::deck_shader || f == LightingForm::deck_shader_clamped) && m == Method::flat) id = W::form_deck_once;
    const std::string form = id == W::count ? lighting_word(f, lang) : word(lang, id);
    return form + ", " + word(lang, viewer_local(s) ? W::viewer_local : W::viewer_infinite);
}

// OpenGL's tile title from the GL method's name ("gl-smooth" -> "OpenGL, GL_SMOOTH").
std::string opengl_title(const std::string& gl, Language lang) {
    const std::pair<const char*, W> names[] = {{"gl-flat", W::opengl_flat},
                                               {"gl-smooth", W::opengl_smooth},
                                               {"gl-phong", W::opengl_shader},
                                               {"gl-phong-clamped", W::opengl_shader_clamped},
                                               {"gl-vertex-color", W::opengl_vertex_color}};
    for (const auto& [name, id] : names)
        if (gl == name) return word(lang, id);
    return word(lang, W::opengl);
}

// The scenes the figure compares: the asked methods on the step's scene; else the step's scene
// and its compare side (compare_scene: its own method, lighting and viewer); else flat, Gouraud
// and Phong on the step's scene (colour alone under the colour method).
std::vector<Scene> compared_scenes(const FigureInput& in) {
    const LessonStep& step = in.lesson->steps.at(in.step);
    std::vector<Method> methods = in.methods;
    std::vector<Scene> out;
    if (methods.empty() && step.compare_method) {
        out.push_back(in.render->scene);
        if (std::optional<Scene> other = compare_scene(*in.lesson, in.step)) out.push_back(*other);
        return out;
    }
    if (methods.empty()) methods = step.method == Method::color ? std::vector<Method>{Method::color}
                                                                 : std::vector<Method>{Method::flat, Method::gouraud, Method::phong};
    for (Method m : methods) {
        Scene s = in.render->scene;
        s.shading.method = m;
        out.push_back(s);
    }
    return out;
}

// A tile's title: its method, and its specular term when another tile has the same method.
std::string tile_title(const std::vector<Scene>& scenes, const Scene& s, Language lang) {
    const Method m = s.shading.method;
    std::string title = method_word(m, lang);
    if (std::count_if(scenes.begin(), scenes.end(), [&](const Scene& o) { return o.shading.method == m; }) > 1)
        title += s.shading.lighting == LightingForm::phong_reflection ? ", (R·V)^ns" : ", (N·H)^ns";
    return title;
}

// OpenGL's method for the step's scene, as the reference draws it (gl_plan's rules: no twin for
// Phong under the fixed function or for Phong's original specular).
std::optional<W> opengl_twin(const Scene& s) {
    const LightingForm f = s.shading.lighting;
    if (f == LightingForm::phong_reflection) return std::nullopt;
    switch (s.shading.method) {
        case Method::flat: return W::opengl_flat;
        case Method::gouraud: return W::opengl_smooth;
        case Method::color: return W::opengl_vertex_color;
        case Method::phong:
            if (f == LightingForm::fixed_function) return std::nullopt;
            return f == LightingForm::deck_shader_clamped ? W::opengl_shader_clamped : W::opengl_shader;
    }
    return std::nullopt;
}

// 1. The tiles: the compared scenes, then OpenGL and the difference; the caption's lines beside them.
std::vector<Tile> compare_tiles(Ctx& x, std::vector<std::string>& caption) {
    const LessonStep& step = x.step();
    const Scene& scene = x.scene();
    const Language lang = x.lang();
    const std::vector<Scene> scenes = compared_scenes(x.in);
    std::vector<Tile> tiles;
    for (const Scene& s : scenes) {
        const Method m = s.shading.method;
        // Two tiles of one method (Phong's (R·V)^ns beside Blinn's (N·H)^ns) say their specular term.
        const std::string title = tile_title(scenes, s, lang);
        const bool same = m == step.method && s.shading.lighting == scene.shading.lighting && viewer_local(s) == viewer_local(scene);
        tiles.push_back(Tile{title, m == Method::color ? "" : tile_form(s, m, lang), same ? x.image() : render(s), method_color(m)});
    }
    if (!x.in.opengl) return tiles;
    std::optional<Reference> ref = x.in.reference ? x.in.reference(scene) : std::nullopt;
    const Rgba8 clear = to_rgba8(scene.clear_color);
    if (ref && (ref->image.width != x.image().width || ref->image.height != x.image().height)) {
        caption.push_back(x.w(W::compare_same_size));
        ref.reset();
    }
    if (ref) {
        const std::string gl = opengl_title(ref->label, lang);
        tiles.push_back(Tile{gl, x.w(viewer_local(scene) ? W::viewer_local : W::viewer_infinite), ref->image, kOpenGlColor});
        const CompareStats st = compare_images(x.image(), ref->image, clear);
        tiles.push_back(Tile{subst(x.w(W::compare_diff_title), {method_word(step.method, lang)}), x.w(W::compare_scale),
                             difference_image(x.image(), ref->image, clear), kInk, true});
        caption.push_back(subst(x.w(W::compare_stats, (long long)st.pixels_compared),
                                {method_word(step.method, lang), gl, count_text((long long)st.pixels_compared, lang),
                                 x.num(100.0 * st.equal_fraction(), 2), std::to_string(st.max_abs_error), x.num(st.mean_abs_error, 4)}));
    } else {
        // Why there is none: OpenGL has no such method or equation.
        const W why = scene.shading.lighting == LightingForm::phong_reflection ? W::compare_no_reflection
                      : step.method == Method::phong && scene.shading.lighting == LightingForm::fixed_function ? W::compare_no_fixed_phong
                                                                                                                : W::compare_no_reference;
        caption.push_back(subst(x.w(why), {method_word(step.method, lang)}));
    }
    return tiles;
}

// 2. The grid: up to three tiles a row, each with its wrapped title and second line.
struct TileGrid {
    int cols = 1, rows = 1;
    double mg = 0, gap = 0, cell_w = 0, iw = 0, ih = 0, head = 0, y0 = 0, reach = 0;
    std::size_t title_lines = 1;
    Font tf, sf;
    std::vector<std::vector<std::string>> subs, titles;
};

TileGrid lay_out(Ctx& x, const std::vector<Tile>& tiles, double top, double cap_top) {
    TileGrid g;
    g.mg = x.u() * 0.8, g.gap = x.u() * 0.8;
    const int n = int(tiles.size());
    g.cols = std::min(n, 3), g.rows = (n + g.cols - 1) / g.cols;
    g.tf = x.font(1.0, true), g.sf = x.font(0.8);
    g.cell_w = (x.size.width - 2 * g.mg - g.gap * (g.cols - 1)) / g.cols;
    // Each tile's second line (lighting form, viewer) wrapped to its column, never past it.
    // And its title (after the swatch) wrapped the same way.
    std::size_t sub_lines = 1;
    for (const Tile& t : tiles) {
        g.subs.push_back(t.sub.empty() ? std::vector<std::string>{} : x.wrap(t.sub, g.sf, g.cell_w));
        g.titles.push_back(x.wrap(t.title, g.tf, g.cell_w - g.tf.size * 1.2));
        sub_lines = std::max(sub_lines, g.subs.back().size());
        g.title_lines = std::max(g.title_lines, g.titles.back().size());
    }
    // The title and second lines, with the room their superscripts take ("Phong, (R·V)^ns").
    double reach = 0;
    for (const Tile& t : tiles) reach = std::max(reach, run_reach(t.title, g.tf).above + run_reach(t.sub, g.sf).above);
    g.reach = reach;
    g.head = g.tf.size * 1.3 * double(g.title_lines) + g.sf.size * 1.3 * double(sub_lines) + reach;
    const bool has_legend = std::any_of(tiles.begin(), tiles.end(), [](const Tile& t) { return t.legend; });
    const double legend_h = has_legend ? x.u() * 2.6 : 0;
    const double cell_h = (cap_top - top - g.mg - g.gap * (g.rows - 1) - legend_h) / g.rows - g.head;
    const Framebuffer& any = tiles.front().image;
    const double k = std::max(0.01, std::min(g.cell_w / any.width, cell_h / any.height));
    g.iw = any.width * k, g.ih = any.height * k;
    // The rows as tall as their images, the block centred between the title and the caption.
    const double block = g.rows * (g.head + g.ih) + (g.rows - 1) * g.gap + legend_h;
    g.y0 = top + std::max(0.0, (cap_top - g.mg - top - block) / 2);
    return g;
}

// The difference scale under the difference tile: swatches with their ranges, then "drawn by one only".
void draw_legend(Ctx& x, const TileGrid& g, double tx, double bottom) {
    Canvas& c = x.c;
    const Font lf = x.font(0.75);
    double lx = tx, ly = bottom + x.u() * 0.5;
    auto swatch = [&](Color sc, const std::string& label) {
        const double box = lf.size * 1.1;
        c.fill_rect(Rect{lx, ly, box, box}, sc);
        c.stroke_rect(Rect{lx, ly, box, box}, Stroke{kGrid, 2.0, false});
        c.text({lx + box * 1.25, ly + box / 2}, label, TextStyle{lf, kInk, HAlign::left, VAlign::middle});
        lx += box * 1.25 + c.text_width(label, lf) + lf.size * 0.7;
        if (lx > x.size.width - g.mg - lf.size * 6) lx = tx, ly += box * 1.5;
    };
    for (const Band& b : kBands) swatch(b.color, b.label[0] ? b.label : x.w(W::compare_equal));
    swatch(kOneOnly, x.w(W::compare_differs_by));
}

// 3. One tile: the method's swatch and title, its second line, the image, the legend if any.
void draw_tile(Ctx& x, const TileGrid& g, const Tile& t, std::size_t i) {
    Canvas& c = x.c;
    const int col = int(i) % g.cols, row = int(i) / g.cols;
    const double cx = g.mg + col * (g.cell_w + g.gap);
    const double tx = cx + (g.cell_w - g.iw) / 2;
    // The text starts where the image does, or further left when it would not fit.
    double text_w = 0;
    for (const std::string& l : g.titles[i]) text_w = std::max(text_w, c.text_width(l, g.tf) + g.tf.size * 1.2);
    for (const std::string& l : g.subs[i]) text_w = std::max(text_w, c.text_width(l, g.sf));
    const double text_x = std::max(cx, std::min(tx, cx + g.cell_w - text_w));
    const double ty = g.y0 + row * (g.head + g.ih + g.gap);
    // A swatch of the method's colour, the title in ink (yellow-orange text reads badly on white).
    const double sw = g.tf.size * 0.8;
    const double title_reach = run_reach(t.title, g.tf).above;
    c.fill_rect(Rect{text_x, ty + title_reach + c.ascent(g.tf) - sw, sw, sw}, t.accent);
    double sy = ty + title_reach + c.ascent(g.tf);
    for (const std::string& l : g.titles[i]) {
        c.text({text_x + sw * 1.4, sy}, l, TextStyle{g.tf, kInk, HAlign::left, VAlign::baseline});
        sy += g.tf.size * 1.3;
    }
    sy = ty + g.reach + g.tf.size * 1.3 * double(g.title_lines) + c.ascent(g.sf);
    for (const std::string& l : g.subs[i]) {
        c.text({text_x, sy}, l, TextStyle{g.sf, kInk, HAlign::left, VAlign::baseline});
        sy += g.sf.size * 1.3;
    }
    const Rect r{tx, ty + g.head, g.iw, g.ih};
    c.image(sharp(t.image, g.iw), r);
    c.stroke_rect(r, x.stroke(kGrid, 0.6));
    if (t.legend) draw_legend(x, g, tx, r.bottom());
}

}  // namespace

std::string compare_summary(const FigureInput& in) {
    const Language lang = in.lang;
    const std::vector<Scene> scenes = compared_scenes(in);
    std::string tiles;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const Scene& s = scenes[i];
        if (i > 0) tiles += i + 1 == scenes.size() ? word(lang, W::compare_and) : ", ";
        tiles += tile_title(scenes, s, lang);
        if (s.shading.method != Method::color) tiles += " (" + tile_form(s, s.shading.method, lang) + ")";
    }
    const std::optional<W> gl = in.opengl && in.reference ? opengl_twin(in.render->scene) : std::nullopt;
    if (!gl) return subst(word(lang, scenes.size() == 1 ? W::compare_summary_one : W::compare_summary), {tiles});
    return subst(word(lang, W::compare_summary_gl), {tiles, word(lang, *gl), method_word(in.render->scene.shading.method, lang)});
}

void draw_compare(Ctx& x) {
    std::vector<std::string> caption;
    const std::vector<Tile> tiles = compare_tiles(x, caption);
    const double top = x.title();
    const double cap_top = x.caption_box(caption);
    const TileGrid g = lay_out(x, tiles, top, cap_top);
    for (std::size_t i = 0; i < tiles.size(); ++i) draw_tile(x, g, tiles[i], i);
}

}  // namespace shadestep::fig
