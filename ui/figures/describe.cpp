#include "figures/describe.hpp"

#include "figures/common.hpp"

#include <algorithm>

namespace shadestep::fig {

namespace {

// The description's own sentences, pt and en ({} filled by subst).
enum class D {
    stage_pixel, stage_scanline, stage_polygon, stage_image, wireframe, vectors, vectors_unlit, profile_row, profile_line,
    profile_perceived, mach_ramp, mach_staircase, image_size, title_pixel, title_scanline,
    title_polygon, title_image, title_vectors, title_profile_row, title_profile_line, title_ramp, title_staircase,
    title_wireframe, polygons, one_polygon, count
};

struct Phrase {
    D id;
    const char* pt;
    const char* en;
};

constexpr Phrase kPhrases[] = {
    {D::stage_pixel, "{}: a grade de pixels em torno do polígono com os vértices 1, 2 e 3, a scanline y = {} com os pontos 4 e 5 e o pixel p.",
     "{}: the pixel grid around the polygon with vertices 1, 2 and 3, scanline y = {} with points 4 and 5, and pixel p."},
    {D::stage_scanline, "{}: a grade de pixels em torno do polígono com os vértices 1, 2 e 3 e a scanline y = {} com os pontos 4 e 5.",
     "{}: the pixel grid around the polygon with vertices 1, 2 and 3, and scanline y = {} with points 4 and 5."},
    {D::stage_polygon, "{}: a grade de pixels em torno do polígono com os vértices 1, 2 e 3 e o valor em cada vértice.",
     "{}: the pixel grid around the polygon with vertices 1, 2 and 3, and the value at each vertex."},
    {D::stage_image, "{}: a imagem inteira, pixel a pixel.", "{}: the whole image, pixel by pixel."},
    {D::wireframe, "As arestas dos polígonos da malha, projetadas pela câmera da cena.",
     "The edges of the mesh's polygons, projected by the scene's camera."},
    {D::vectors, "{}: os vetores N, L, V e H {}, no plano de N e L, com os produtos escalares e cada termo da iluminação.",
     "{}: the vectors N, L, V and H {}, in the plane of N and L, with the dot products and each lighting term."},
    {D::vectors_unlit, "{}: nenhum ponto iluminado para mostrar os vetores.", "{}: no lit point to show the vectors at."},
    {D::profile_row, "{}: a intensidade ao longo da linha y = {}, e a sua derivada abaixo.",
     "{}: the intensity along row y = {}, and its derivative below."},
    {D::profile_line, "{}: a intensidade ao longo da linha de ({}, {}) a ({}, {}), e a sua derivada abaixo.",
     "{}: the intensity along the line from ({}, {}) to ({}, {}), and its derivative below."},
    {D::profile_perceived, "A curva tracejada é o brilho percebido (inibição lateral).",
     "The dashed curve is the perceived brightness (lateral inhibition)."},
    {D::mach_ramp, "Bandas de Mach: a rampa do deck (patamar escuro, rampa linear, patamar claro) e, abaixo, a intensidade e o brilho percebido.",
     "Mach bands: the deck's ramp (dark plateau, linear ramp, bright plateau) and, below, its intensity and perceived brightness."},
    {D::mach_staircase, "Bandas de Mach: a escada do deck (6 degraus) e, abaixo, a intensidade e o brilho percebido.",
     "Mach bands: the deck's staircase (6 steps) and, below, its intensity and perceived brightness."},
    {D::image_size, "Imagem de {} x {} pixels", "Image of {} x {} pixels"},
    {D::title_pixel, "{}: pixel p = ({}, {}) na scanline y = {}", "{}: pixel p = ({}, {}) on scanline y = {}"},
    {D::title_scanline, "{}: scanline y = {}", "{}: scanline y = {}"},
    {D::title_polygon, "{}: os vértices 1, 2 e 3", "{}: vertices 1, 2 and 3"},
    {D::title_image, "{}: a imagem", "{}: the image"},
    {D::title_vectors, "{}: N, L, V e H {}", "{}: N, L, V and H {}"},
    {D::title_profile_row, "Perfil de intensidade na linha y = {}", "Intensity profile along row y = {}"},
    {D::title_profile_line, "Perfil de intensidade de ({}, {}) a ({}, {})", "Intensity profile from ({}, {}) to ({}, {})"},
    {D::title_ramp, "Bandas de Mach: a rampa", "Mach bands: the ramp"},
    {D::title_staircase, "Bandas de Mach: a escada", "Mach bands: the staircase"},
    {D::title_wireframe, "Wireframe da malha", "The mesh's wireframe"},
    {D::polygons, "Malha de {} polígonos", "A mesh of {} polygons"},
    {D::one_polygon, "Malha de {} polígono", "A mesh of {} polygon"},
};

const char* phrase(Language lang, D id) {
    for (const Phrase& p : kPhrases)
        if (p.id == id) return lang == Language::pt ? p.pt : p.en;
    return "";
}

// A canvas that draws nothing (the description only fills placeholders).
class NoCanvas final : public Canvas {
public:
    void polyline(std::span<const Point>, const Stroke&, bool) override {}
    void fill_polygon(std::span<const Point>, Color) override {}
    void circle(Point, double, const Color*, const Stroke*) override {}
    void text(Point, std::string_view, const TextStyle&) override {}
    double text_width(std::string_view, const Font&) override { return 0; }
    double ascent(const Font&) override { return 0; }
    double descent(const Font&) override { return 0; }
    void image(const Framebuffer&, Rect) override {}
    void push_clip(Rect) override {}
    void pop_clip() override {}
};

// A count with the language's thousands separator ("3.200" in pt, "3,200" in en).
std::string count_text(std::size_t n, Language lang) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += lang == Language::pt ? '.' : ',';
        out += digits[i];
    }
    return out;
}

// The method's name as the deck writes it ("Flat", "Gouraud", "Phong", "Cor (posição)").
std::string method_name(Method m, Language lang) {
    std::string s = method_word(m, lang);
    if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
    return s;
}

// A figure's line as plain text: a subscript run joins its letter ("k_[a]" reads "ka", as the deck
// writes it), a superscript keeps its caret ("(N·H)^ns").
std::string plain(const std::string& line) {
    std::string out;
    for (const TextRun& r : text_runs(line)) {
        const bool group = r.text.find_first_of(" +-") != std::string::npos;
        out += r.shift > 0 ? (group ? "^(" + r.text + ")" : "^" + r.text) : r.text;
    }
    return out;
}

// The key numbers, each "name = {placeholder}" filled at the step's focus; one the step cannot
// fill is left out.
void add(Ctx& x, std::vector<std::string>* out, std::initializer_list<const char*> patterns) {
    for (const char* p : patterns)
        if (std::string s = x.try_fill(p); !s.empty()) out->push_back(plain(s));
}

void describe_stage(Ctx& x, FigureDescription* d) {
    const Where w = locate(x);
    const Method m = x.step().method;
    const Language l = x.lang();
    const std::string name = method_name(m, l);
    const bool phong = m == Method::phong, flat = m == Method::flat;
    if (w.pixel && w.scanline) {
        const std::string px = std::to_string(w.pixel->sample.x), py = std::to_string(w.pixel->sample.y), row = std::to_string(w.scanline->y);
        d->title = subst(phrase(l, D::title_pixel), {name, px, py, row});
        d->summary = subst(phrase(l, D::stage_pixel), {name, row});
        add(x, &d->numbers, {"p = ({x}, {y})"});
        if (flat) return add(x, &d->numbers, {"I = {color}", "RGBA 8 bits = {rgba8}"});
        add(x, &d->numbers, {"x4 = {x4}", "x5 = {x5}", "w4 = {w4}", "w5 = {w5}"});
        if (phong) {
            add(x, &d->numbers, {"N4 = {N4}", "N5 = {N5}", "Np = {Np}"});
            if (w.pixel->lit_here) add(x, &d->numbers, {"I = {I}"});
        } else {
            add(x, &d->numbers, {"I4 = {I4}", "I5 = {I5}", "Ip = {Ip}"});
        }
        return add(x, &d->numbers, {"RGBA 8 bits = {rgba8}"});
    }
    if (w.scanline) {
        const std::string row = std::to_string(w.scanline->y);
        d->title = subst(phrase(l, D::title_scanline), {name, row});
        d->summary = subst(phrase(l, D::stage_scanline), {name, row});
        add(x, &d->numbers, {"x4 = {x4}", "x5 = {x5}"});
        if (phong) return add(x, &d->numbers, {"N4 = {N4}", "N5 = {N5}"});
        if (!flat) add(x, &d->numbers, {"I4 = {I4}", "I5 = {I5}"});
        return;
    }
    if (w.polygon) {
        d->title = subst(phrase(l, D::title_polygon), {name});
        d->summary = subst(phrase(l, D::stage_polygon), {name});
        if (flat) return add(x, &d->numbers, {"I = {If}"});
        if (phong) return add(x, &d->numbers, {"N1 = {N1}", "N2 = {N2}", "N3 = {N3}"});
        if (m != Method::color) add(x, &d->numbers, {"I1 = {I1}", "I2 = {I2}", "I3 = {I3}"});
        return;
    }
    d->title = subst(phrase(l, D::title_image), {name});
    d->summary = subst(phrase(l, D::stage_image), {name});
    d->numbers.push_back(subst(phrase(l, D::image_size), {std::to_string(x.image().width), std::to_string(x.image().height)}));
}

void describe_vectors(Ctx& x, FigureDescription* d) {
    const Where w = locate(x);
    const Method m = x.step().method;
    const Language l = x.lang();
    const std::string name = method_name(m, l);
    std::string site, where;
    if (m == Method::phong && w.pixel && w.pixel->lit_here) {
        site = "@p", where = subst(x.w(W::vectors_at_p), {std::to_string(w.pixel->sample.x), std::to_string(w.pixel->sample.y)});
    } else if (m == Method::flat && w.polygon) {
        site = "@flat", where = x.w(W::vectors_at_flat);
    } else if (m != Method::color && w.polygon) {
        site = "@1", where = subst(x.w(W::vectors_at_vertex), {"1"});
    }
    d->title = subst(phrase(l, D::title_vectors), {name, where});
    if (site.empty()) {
        d->summary = subst(phrase(l, D::vectors_unlit), {name});
        return;
    }
    d->summary = subst(phrase(l, D::vectors), {name, where});
    const bool reflection = x.scene().shading.lighting == LightingForm::phong_reflection;
    const std::string s = site;
    for (const std::string& p : {"N = {N" + s + "}", "L = {L" + s + "}", "V = {V" + s + "}", std::string(reflection ? "R = {R" : "H = {H") + s + "}",
                                 "N.L = {N.L" + s + "}", std::string(reflection ? "R.V = {R.V" : "N.H = {N.H") + s + "}",
                                 std::string(reflection ? "(R.V)^ns = {R.V^ns" : "(N.H)^ns = {N.H^ns") + s + "}",
                                 std::string(x.w(W::term_ambient)) + " = {kaIa" + s + "}", std::string(x.w(W::term_diffuse)) + " = {diffuse" + s + "}",
                                 std::string(x.w(reflection ? W::term_specular_reflection : W::term_specular)) + " = {specular" + s + "}",
                                 std::string(x.w(W::term_sum)) + " = {I" + s + "}"})
        if (std::string f = x.try_fill(p); !f.empty()) d->numbers.push_back(plain(f));
}

void describe_profile(Ctx& x, FigureDescription* d) {
    const Focus& f = x.step().show;
    const Language l = x.lang();
    std::vector<Method> methods = x.in.methods;
    if (methods.empty()) {
        methods.push_back(x.step().method);
        if (x.step().compare_method && *x.step().compare_method != x.step().method) methods.push_back(*x.step().compare_method);
    }
    std::string names;
    for (std::size_t i = 0; i < methods.size(); ++i)
        names += (i == 0 ? "" : i + 1 == methods.size() ? (l == Language::pt ? " e " : " and ") : ", ") + method_name(methods[i], l);
    if (f.kind == FocusKind::profile) {
        const std::string a = std::to_string(f.x), b = std::to_string(f.y), c = std::to_string(f.x1), e = std::to_string(f.y1);
        d->title = subst(phrase(l, D::title_profile_line), {a, b, c, e});
        d->summary = subst(phrase(l, D::profile_line), {names, a, b, c, e});
    } else {
        d->title = subst(phrase(l, D::title_profile_row), {std::to_string(f.y)});
        d->summary = subst(phrase(l, D::profile_row), {names, std::to_string(f.y)});
    }
    const bool mach = x.step().text.en.find("Mach") != std::string::npos;
    if (x.in.perceived.value_or(mach)) d->summary += std::string(" ") + phrase(l, D::profile_perceived);
    if (f.kind == FocusKind::scanline || f.kind == FocusKind::pixel) add(x, &d->numbers, {"x4 = {x4}", "x5 = {x5}"});
}

// The names of the numbers a caption names, by figure kind, method and focus.
std::vector<std::string> key_names(FigureKind kind, const LessonStep& step, const Where& w) {
    const Method m = step.method;
    if (kind == FigureKind::vectors) return {"N.L", "N.H", "(N.H)^ns", "R.V", "(R.V)^ns"};
    if (kind == FigureKind::profile) return {"x4", "x5"};
    if (kind != FigureKind::stage) return {};
    if (w.pixel && m == Method::phong) return {"p", "w4", "Np", "I"};
    if (w.pixel && m == Method::flat) return {"p", "I"};
    if (w.pixel) return {"p", "x4", "x5", "w4", "Ip"};
    if (w.scanline) return {"x4", "x5", "I4", "I5", "N4", "N5"};
    return {"I", "I1", "I2", "I3", "N1", "N2", "N3"};
}

std::string joined(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& n : parts) out += (out.empty() ? "" : "; ") + n;
    return out;
}

}  // namespace

std::string FigureDescription::numbers_text() const { return joined(numbers); }
std::string FigureDescription::key_text() const { return joined(key); }

std::string FigureDescription::text() const {
    const std::string n = numbers_text();
    return n.empty() ? summary : summary + " " + n + ".";
}

FigureDescription describe_figure(FigureKind kind, const FigureInput& input) {
    FigureDescription d;
    if (!input.lesson || !input.render) return d;
    NoCanvas none;  // the description draws and measures nothing
    const FigureSize size;
    Ctx x{none, input, size, {}};
    const Language l = input.lang;
    switch (kind) {
        case FigureKind::stage: describe_stage(x, &d); break;
        case FigureKind::vectors: describe_vectors(x, &d); break;
        case FigureKind::profile: describe_profile(x, &d); break;
        case FigureKind::wireframe: {
            d.title = phrase(l, D::title_wireframe);
            d.summary = phrase(l, D::wireframe);
            const std::size_t n = x.scene().mesh.polygons.size();
            d.numbers.push_back(subst(phrase(l, n == 1 ? D::one_polygon : D::polygons), {count_text(n, l)}));
            break;
        }
        case FigureKind::compare: {
            // The tiles the figure draws: the step's method and its compare side (or flat, Gouraud
            // and Phong), the OpenGL tile and the difference map where they are drawn.
            d.summary = compare_summary(input);
            d.title = d.summary.substr(0, d.summary.find_last_not_of('.') + 1);
            d.numbers.push_back(subst(phrase(l, D::image_size), {std::to_string(x.image().width), std::to_string(x.image().height)}));
            break;
        }
        case FigureKind::mach_ramp: d.title = phrase(l, D::title_ramp), d.summary = phrase(l, D::mach_ramp); break;
        case FigureKind::mach_staircase: d.title = phrase(l, D::title_staircase), d.summary = phrase(l, D::mach_staircase); break;
    }
    const std::vector<std::string> names = key_names(kind, x.step(), locate(x));
    for (const std::string& n : d.numbers)
        if (std::find(names.begin(), names.end(), n.substr(0, n.find(" = "))) != names.end()) d.key.push_back(n);
    return d;
}

}  // namespace shadestep::fig
