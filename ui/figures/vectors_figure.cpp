// The vectors figure: N, L, V and H at the step's point (pixel p under Phong, the flat evaluation
// point under flat, vertex 1 otherwise), drawn in the plane of N and L, with N·L, N·H, (N·H)^ns
// and each term of the model, all from the lesson engine's placeholders at that site.
#include "figures/common.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shadestep::fig {

namespace {

// The numbers at the site (N, L, V, H, the dot products, each term and their sum) in a column
// from (tx, top) down to `bottom`; its leading tightens (down to 1.2 lines) when the column would
// run below it (a slide-sized figure).
void draw_numbers(Ctx& x, const std::string& site, const std::string& ch, bool reflection, double tx, double top, double bottom) {
    Canvas& c = x.c;
    const Font f = x.font(0.95, false, true);
    struct Row {
        std::string text;
        Color col;
        bool bold;
        double gap;  // space above, in lines
    };
    std::vector<Row> rows;
    double gap = 0;
    auto row = [&](const std::string& text, Color col = kInk, bool bold = false) {
        Font ff = f;
        ff.bold = bold;
        for (const std::string& l : x.wrap(text, ff, x.size.width - x.u() * 0.8 - tx)) {
            rows.push_back(Row{l, col, bold, gap});
            gap = 0;
        }
    };
    auto space = [&] { gap = 0.3; };
    row(x.fill("N = {N" + site + "}"), kInk);
    row(x.fill("L = {L" + site + "}"), okabe_ito::vermillion);
    row(x.fill("V = {V" + site + "}"), okabe_ito::blue);
    if (reflection) {
        row(x.fill("R = {R" + site + "}"), okabe_ito::bluish_green);
        space();
        row(x.fill("N·L = {N.L" + site + "}   R·V = {R.V" + site + "}"));
        row(x.fill("(R·V)^ns = {R.V^ns" + site + "}   ns = {ns:.0f}"));
        space();
        row(x.w(W::vectors_terms_reflection), kInk, true);
    } else {
        row(x.fill("H = {H" + site + "}"), okabe_ito::bluish_green);
        space();
        row(x.fill("N·L = {N.L" + site + "}   N·H = {N.H" + site + "}"));
        row(x.fill("(N·H)^ns = {N.H^ns" + site + "}   ns = {ns:.0f}"));
        space();
        row(x.w(W::vectors_terms), kInk, true);
    }
    row(std::string(x.w(W::term_ambient)) + " = " + x.fill("{kaIa" + ch + site + "}"));
    row(std::string(x.w(W::term_diffuse)) + " = " + x.fill("{diffuse" + ch + site + "}"));
    row(std::string(x.w(reflection ? W::term_specular_reflection : W::term_specular)) + " = " + x.fill("{specular" + ch + site + "}"));
    // The sum, and what [0, 1] keeps of it when it saturates ("1,132 → 1,000").
    const std::string sum = x.fill("{I" + ch + site + "}"), raw = x.try_fill("{Iraw" + ch + site + "}");
    row(std::string(x.w(W::term_sum)) + " = " + (raw.empty() || raw == sum ? sum : raw + " → " + sum), kInk, true);
    // The room the rows' superscripts and subscripts reach into, added to their leading.
    double lines = 0, reach = 0;
    for (const Row& r : rows) {
        lines += 1 + r.gap;
        const RunReach k = run_reach(r.text, f);
        reach += k.above + k.below;
    }
    const double room = bottom - top - c.ascent(f) - c.descent(f) - reach;
    const double lead = std::clamp(room / std::max(1.0, lines - 1), f.size * 1.2, f.size * 1.45);
    double y = top + c.ascent(f);
    for (const Row& r : rows) {
        Font ff = f;
        ff.bold = r.bold;
        const RunReach k = run_reach(r.text, ff);
        y += r.gap * lead + k.above;
        c.text({tx, y}, r.text, TextStyle{ff, r.col, HAlign::left, VAlign::baseline});
        y += lead + k.below;
    }
}

}  // namespace

void draw_vectors(Ctx& x) {
    Canvas& c = x.c;
    const Where w = locate(x);
    const Method m = x.step().method;
    const Language lang = x.lang();
    // 1. The site and its evaluation.
    Illumination ill;
    std::string site, where;
    bool have = false;
    if (m == Method::phong && w.pixel && w.pixel->lit_here) {
        ill = w.pixel->lighting, site = "@p", have = true;
        where = subst(x.w(W::vectors_at_p), {std::to_string(w.pixel->sample.x), std::to_string(w.pixel->sample.y)});
    } else if (m == Method::flat && w.polygon) {
        ill = explain_flat(x.rec(), *w.polygon), site = "@flat", have = true;
        where = x.w(W::vectors_at_flat);
    } else if (m != Method::color && w.polygon) {
        const std::size_t k = vertex_with_label(w.verts, 1);
        if (k < w.verts.size() && explain_vertex(x.rec(), *w.polygon, std::uint32_t(k), &ill)) {
            site = "@1", have = true;
            where = subst(x.w(W::vectors_at_vertex), {"1"});
        }
    }
    const double top = x.title(std::string(method_word(m, lang)) + (where.empty() ? "" : ", " + where));
    if (!have || ill.lights.empty()) {
        x.caption_box({x.w(W::no_pixel_lit)});
        return;
    }
    const LightTerms& l0 = ill.lights[0];
    auto grey3 = [](const glm::vec4& v) { return v.r == v.g && v.g == v.b; };
    bool grey_all = grey3(ill.color) && grey3(ill.global_ambient);
    for (const LightTerms& t : ill.lights) grey_all = grey_all && grey3(t.ambient) && grey3(t.diffuse) && grey3(t.specular);
    const std::string ch = grey_all ? ".r" : "";
    std::vector<std::string> caption = {x.w(W::vectors_projection)};
    if (l0.N_dot_L <= 0) caption.push_back(x.w(W::vectors_unlit));
    if (grey_all) caption.push_back(x.w(W::grey_note));
    const double cap_top = x.caption_box(caption);

    // 2. The drawing: N up, L to the left in the plane of N and L, V and H projected onto it.
    const double mg = x.u() * 0.8;
    const Rect area{mg, top, x.size.width * 0.48, cap_top - top - mg};
    const glm::vec3 n = glm::normalize(ill.N);
    glm::vec3 side = l0.L - glm::dot(l0.L, n) * n;
    if (glm::length(side) < 1e-4f) side = ill.V - glm::dot(ill.V, n) * n;
    if (glm::length(side) < 1e-4f) side = glm::vec3(1, 0, 0);
    side = -glm::normalize(side);  // L points left
    const double R = std::min(area.w * 0.42, area.h * 0.75);
    // The drawing (the vectors reach at most R above the surface, their names 1.5u more) centred
    // in its area's height.
    const Point o{area.x + area.w / 2, std::min(area.y + area.h - x.u() * 1.2, area.y + (area.h + R + x.u() * 1.5) / 2)};
    auto to2d = [&](const glm::vec3& v) { return Point{o.x + double(glm::dot(v, side)) * R, o.y - double(glm::dot(v, n)) * R}; };
    c.line({area.x + area.w * 0.08, o.y}, {area.right() - area.w * 0.08, o.y}, x.stroke(kInk, 2.0));
    c.circle(o, x.u() * 0.22, &kInk, nullptr);
    struct Vec {
        const char* name;
        glm::vec3 v;
        Color col;
    };
    // Phong's original specular (R.V)^ns draws R where OpenGL's equation draws H.
    const bool reflection = x.scene().shading.lighting == LightingForm::phong_reflection;
    const Vec vecs[] = {{"N", n, kInk},
                        {"L", l0.L, okabe_ito::vermillion},
                        {"V", ill.V, okabe_ito::blue},
                        {reflection ? "R" : "H", reflection ? l0.R : l0.H, okabe_ito::bluish_green}};
    // Each name beyond its arrow's tip; a name that would touch one already placed (V next to N)
    // moves sideways, away from it, until it does not.
    const Font nf = x.font(1.2, true);
    std::vector<Point> names;
    for (const Vec& v : vecs) {
        const Point tip = to2d(v.v);
        c.arrow(o, tip, x.stroke(v.col, 2.0), x.u() * 0.7);
        const double dx = tip.x - o.x, dy = tip.y - o.y, len = std::max(1e-6, std::hypot(dx, dy));
        Point at{tip.x + dx / len * x.u() * 0.8, tip.y + dy / len * x.u() * 0.8};
        const double room = nf.size * 1.1;
        for (const Point& q : names)
            if (std::fabs(at.x - q.x) < room && std::fabs(at.y - q.y) < room) at.x = q.x + (at.x < q.x ? -room : room);
        names.push_back(at);
        c.text(at, v.name, TextStyle{nf, v.col, HAlign::center, VAlign::middle});
    }

    // 3. The numbers at the site, one column right of the drawing.
    draw_numbers(x, site, ch, reflection, area.right() + mg, top, cap_top - mg);
}

}  // namespace shadestep::fig
