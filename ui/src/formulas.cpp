#include "shadestep/ui/formulas.hpp"

#include "shadestep/ui/strings.hpp"
#include "shadestep/vocabulary.hpp"

#include <cmath>
#include <cstdio>

namespace shadestep::ui {

std::string num(double v) {
    if (std::isnan(v)) return "NaN";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    if (std::string(buf) == "-0.0000") return "0.0000";
    return buf;
}

std::string localized(std::string_view text, Language lang) {
    std::string out(text);
    if (lang != Language::pt) return out;
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    std::string sep;
    sep.reserve(out.size() + 8);
    for (std::size_t i = 0; i < out.size(); ++i) {
        // ", " between numbers: "; " (before the decimal points turn into commas).
        if (out[i] == ',' && i > 0 && digit(out[i - 1]) && i + 2 < out.size() && out[i + 1] == ' ' &&
            (digit(out[i + 2]) || out[i + 2] == '-')) {
            sep += ';';
            continue;
        }
        sep += out[i];
    }
    for (std::size_t i = 1; i + 1 < sep.size(); ++i) {
        if (sep[i] == '.' && digit(sep[i - 1]) && digit(sep[i + 1])) sep[i] = ',';
    }
    return sep;
}

std::string vec(const glm::vec3& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }

std::string vertex_name(const WindowVertex& v) { return vocabulary::vertex_label(v.label); }

namespace {

using vocabulary::Name;
// A name of the deck's vocabulary as the formulas show it (N.H^ns typeset "(N.H)^ns").
std::string n(Name id) { return vocabulary::typeset(id); }
// A vertex's name: the stem and the vertex's label ("y1", "Ic").
std::string n(Name stem, const WindowVertex& v) { return vocabulary::vertex_name(stem, v.label); }

constexpr const char* kChannel[3] = {"R", "G", "B"};
constexpr const char* kAxis[3] = {"x", "y", "z"};

bool uses_normals(Method m) { return m == Method::phong; }

FormulaLine line(LineKind k, std::string t) { return FormulaLine{k, std::move(t)}; }

// What a formula prints of a quantity: its number, or "?" while an open exercise hides it
// (the caller passes the Concealment only when the formula is about the exercise's place).
struct Shown {
    const Concealment* hidden = nullptr;
    std::string site;  // a lighting formula's site ("p", "flat", "1".."3"); "" elsewhere
    bool hides(Name id) const { return hidden != nullptr && hidden->hides(id, site); }
    std::string operator()(Name id, double v) const { return hides(id) ? "?" : num(v); }
    std::string vec3(Name id, const glm::vec3& v) const { return hides(id) ? "?" : vec(v); }
};

// "a x P + b x Q = R" for one channel; each number "?" when hidden.
std::string weighted(const char* channel, const std::string& wa, const std::string& a, const std::string& wb, const std::string& b,
                     const std::string& result) {
    return std::string(channel) + ":  " + wa + " x " + a + " + " + wb + " x " + b + " = " + result;
}

}  // namespace

Formula edge_point_formula(const Recording& rec, std::uint32_t scanline, int which, Language lang, const Concealment* hidden) {
    Formula f;
    const Shown show{hidden, ""};
    const auto verts = rec.polygon_vertices(rec.scanline_polygon(scanline));
    const ScanlineTrace sl = rec.scanline(scanline, verts);
    const EdgePoint& e = which == 4 ? sl.p4 : sl.p5;
    const WindowVertex& top = verts[e.top];
    const WindowVertex& bot = verts[e.bottom];
    const bool four = which == 4;
    const double y = sl.y + 0.5;
    const bool normals = uses_normals(rec.method);
    const Name Q = normals ? Name::vertex_N : Name::vertex_I;
    const std::string QP = n(normals ? (four ? Name::N4 : Name::N5) : (four ? Name::I4 : Name::I5));
    const std::string yP = n(four ? Name::y4 : Name::y5), yt = n(Name::vertex_y, top), yb = n(Name::vertex_y, bot);

    f.push_back(line(LineKind::heading, subst(tr(lang, Text::f_point_on_edge), {std::to_string(which), vertex_name(top), vertex_name(bot)})));
    f.push_back(line(LineKind::substitution, n(four ? Name::x4 : Name::x5) + " = " + show(four ? Name::x4 : Name::x5, e.x) + "   " + yP + " = " + num(y)));
    f.push_back(line(LineKind::formula, QP + " = (" + yP + " - " + yb + ")/(" + yt + " - " + yb + ") " + n(Q, top) + " + (" + yt +
                                            " - " + yP + ")/(" + yt + " - " + yb + ") " + n(Q, bot)));
    f.push_back(line(LineKind::substitution, "(" + yP + " - " + yb + ")/(" + yt + " - " + yb + ")"));
    f.push_back(line(LineKind::substitution, "   = (" + num(y) + " - " + num(bot.y) + ")/(" + num(top.y) + " - " + num(bot.y) +
                                                 ") = " + show(four ? Name::s4_top : Name::s5_top, e.s_top)));
    f.push_back(line(LineKind::substitution, "(" + yt + " - " + yP + ")/(" + yt + " - " + yb + ")"));
    f.push_back(line(LineKind::substitution, "   = (" + num(top.y) + " - " + num(y) + ")/(" + num(top.y) + " - " + num(bot.y) +
                                                 ") = " + show(four ? Name::s4_bottom : Name::s5_bottom, e.s_bottom)));
    if (std::abs(e.w_top - e.s_top) > 1e-12 || std::abs(e.w_bottom - e.s_bottom) > 1e-12) {
        f.push_back(line(LineKind::note, subst(tr(lang, Text::f_perspective_weights),
                                               {show(four ? Name::w4_top : Name::w5_top, e.w_top), show(four ? Name::w4_bottom : Name::w5_bottom, e.w_bottom)})));
    }
    if (rec.method == Method::flat) {
        f.push_back(line(LineKind::note, tr(lang, Text::f_flat_interpolates_nothing)));
        return f;
    }
    for (int c = 0; c < 3; ++c) {
        const double a = normals ? double(top.N[c]) : double(top.I[c]);
        const double bb = normals ? double(bot.N[c]) : double(bot.I[c]);
        const double r = normals ? double(e.N[c]) : double(e.I[c]);
        const std::string label = normals ? std::string(kAxis[c]) : std::string(kChannel[c]);
        const Name result = normals ? (four ? Name::N4 : Name::N5) : (four ? Name::I4 : Name::I5);
        f.push_back(line(LineKind::channel, weighted(label.c_str(), show(four ? Name::w4_top : Name::w5_top, e.w_top), num(a),
                                                     show(four ? Name::w4_bottom : Name::w5_bottom, e.w_bottom), num(bb), show(result, r))));
    }
    return f;
}

Formula pixel_formula(const Recording& rec, const PixelTrace& px, Language lang, const Concealment* hidden) {
    Formula f;
    const Shown show{hidden, ""};
    const ScanlineTrace sl = rec.scanline(px.scanline);
    const PixelSample& s = px.sample;
    f.push_back(line(LineKind::heading, "Pixel p = (" + std::to_string(s.x) + ", " + std::to_string(s.y) + ")"));
    const std::string xp = n(Name::xp), x4 = n(Name::x4), x5 = n(Name::x5);
    f.push_back(line(LineKind::substitution, xp + " = " + num(px.xp) + "   " + x4 + " = " + num(sl.p4.x) + "   " + x5 + " = " + num(sl.p5.x)));
    if (rec.method == Method::flat) {
        const PolygonTrace poly = rec.polygon(px.polygon);
        const std::string where = poly.flat_source == FlatSource::centroid
                                      ? std::string(tr(lang, Text::f_the_centroid))
                                      : subst(tr(lang, Text::f_vertex_n), {std::to_string(poly.flat_corner + 1)});
        f.push_back(line(LineKind::formula, subst(tr(lang, Text::f_flat_pixel), {where})));
        for (int c = 0; c < 3; ++c) {
            f.push_back(line(LineKind::channel, std::string(kChannel[c]) + ":  " + show(Name::Ip, s.I[c])));
        }
        return f;
    }
    const bool normals = uses_normals(rec.method);
    const std::string w4 = "(" + x5 + " - " + xp + ")/(" + x5 + " - " + x4 + ")", w5 = "(" + xp + " - " + x4 + ")/(" + x5 + " - " + x4 + ")";
    f.push_back(line(LineKind::formula, n(normals ? Name::Np : Name::Ip) + " = " + w4 + " " + n(normals ? Name::N4 : Name::I4) + " + " + w5 +
                                            " " + n(normals ? Name::N5 : Name::I5)));
    f.push_back(line(LineKind::substitution, w4));
    f.push_back(line(LineKind::substitution, "   = (" + num(sl.p5.x) + " - " + num(px.xp) + ")/(" + num(sl.p5.x) + " - " +
                                                 num(sl.p4.x) + ") = " + show(Name::w4, 1.0 - s.t)));
    f.push_back(line(LineKind::substitution, w5));
    f.push_back(line(LineKind::substitution, "   = (" + num(px.xp) + " - " + num(sl.p4.x) + ")/(" + num(sl.p5.x) + " - " +
                                                 num(sl.p4.x) + ") = " + show(Name::w5, s.t)));
    if (std::abs(s.w4 - (1.0 - s.t)) > 1e-9 || std::abs(s.w5 - s.t) > 1e-9) {
        f.push_back(line(LineKind::note, subst(tr(lang, Text::f_weights_applied),
                                               {show(Name::w4, s.w4), show(Name::w5, s.w5),
                                                tr(lang, sl.p5.x == sl.p4.x ? Text::f_x5_equals_x4 : Text::f_perspective_as_gl)})));
    }
    for (int c = 0; c < 3; ++c) {
        if (normals) {
            const std::string label = kAxis[c];
            f.push_back(line(LineKind::channel, weighted(label.c_str(), show(Name::w4, s.w4), num(sl.p4.N[c]), show(Name::w5, s.w5),
                                                         num(sl.p5.N[c]), show(Name::Np_raw, s.N[c]))));
        } else {
            const std::string label = kChannel[c];
            f.push_back(line(LineKind::channel, weighted(label.c_str(), show(Name::w4, s.w4), num(sl.p4.I[c]), show(Name::w5, s.w5),
                                                         num(sl.p5.I[c]), show(Name::Ip, s.I[c]))));
        }
    }
    if (normals) {
        const double len = std::sqrt(double(s.N.x) * s.N.x + double(s.N.y) * s.N.y + double(s.N.z) * s.N.z);
        f.push_back(line(LineKind::formula, subst(tr(lang, Text::f_renormalized), {show(Name::Np_raw, len)})));
        f.push_back(line(LineKind::substitution, subst(tr(lang, Text::f_before), {show.vec3(Name::Np_raw, s.N)})));
        f.push_back(line(LineKind::substitution, subst(tr(lang, Text::f_after), {show.vec3(Name::Np, px.Np)})));
    }
    return f;
}

Formula lighting_formula(const Recording& rec, const Illumination& lit, Language lang, const Concealment* hidden, const std::string& site) {
    Formula f;
    const Shown show{hidden, site};
    const Material& m = rec.material;
    f.push_back(line(LineKind::heading, tr(lang, Text::f_illumination_heading)));
    f.push_back(line(LineKind::formula, n(Name::I) + " = " + n(Name::ka) + " " + n(Name::Ia) + " + sum_l " + n(Name::Il) + " [" +
                                            n(Name::kd) + " (" + n(Name::N_dot_L) + ") + " + n(Name::ks) + " " + n(Name::N_dot_H_ns) + "]"));
    f.push_back(line(LineKind::note, tr(lang, Text::f_opengl_adds)));
    f.push_back(line(LineKind::substitution, n(Name::N) + " = " + show.vec3(Name::N, lit.N) + "   " + n(Name::V) + " = " + show.vec3(Name::V, lit.V)));
    for (std::size_t i = 0; i < lit.lights.size(); ++i) {
        const LightTerms& l = lit.lights[i];
        const std::string li = subst(tr(lang, Text::f_light_n), {std::to_string(i)});
        f.push_back(line(LineKind::substitution, li + n(Name::L) + " = " + show.vec3(Name::L, l.L) + "   " + n(Name::H) + " = " + show.vec3(Name::H, l.H)));
        f.push_back(line(LineKind::substitution, "   " + n(Name::N_dot_L) + " = " + show(Name::N_dot_L, l.N_dot_L) + "   " + n(Name::N_dot_H) + " = " +
                                                     show(Name::N_dot_H, l.N_dot_H) + "   " + n(Name::ns) + " = " + num(m.shininess) + "   " +
                                                     n(Name::N_dot_H_ns) + " = " + show(Name::N_dot_H_ns, l.specular_power) +
                                                     (l.f == 0.0f && !show.hides(Name::f) ? tr(lang, Text::f_no_highlight) : "")));
        if (l.attenuation != 1.0f || l.spot != 1.0f) {
            f.push_back(line(LineKind::substitution, subst(tr(lang, Text::f_attenuation), {show(Name::attenuation, l.attenuation), num(l.spot)})));
        }
    }
    // The term names padded to one column (in characters: the formula font is monospaced).
    auto padded = [](std::string name, std::size_t width) {
        std::size_t chars = 0;
        for (const char c : name) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
        if (chars < width) name.append(width - chars, ' ');
        return name;
    };
    auto row = [&](const std::string& name, const glm::vec4& v, Name id) {
        f.push_back(line(LineKind::channel, padded(name, 23) + ":  " + show(id, v.r) + "  " + show(id, v.g) + "  " + show(id, v.b)));
    };
    f.push_back(line(LineKind::note, padded(tr(lang, Text::f_term), 26) + "R        G        B"));
    row(tr(lang, Text::f_emission), lit.emission, Name::emission);
    row(tr(lang, Text::f_global_ambient), lit.global_ambient, Name::kaIa);
    for (std::size_t i = 0; i < lit.lights.size(); ++i) {
        const LightTerms& l = lit.lights[i];
        const std::string k = std::to_string(i);
        row(subst(tr(lang, Text::f_light_ambient), {k}), l.ambient, Name::ambient);
        row(subst(tr(lang, Text::f_light_diffuse), {k}), l.diffuse, Name::diffuse);
        row(subst(tr(lang, Text::f_light_specular), {k}), l.specular, Name::specular);
    }
    row(tr(lang, Text::f_sum), lit.unclamped, Name::Iraw);
    row(tr(lang, Text::f_clamped), lit.color, Name::I);
    return f;
}

Formula final_color_formula(const glm::vec4& color, const Rgba8& w, Language lang, const Concealment* hidden) {
    Formula f;
    const Shown show{hidden, ""};
    f.push_back(line(LineKind::heading, tr(lang, Text::f_colour_heading)));
    const std::uint8_t b8[3] = {w.r, w.g, w.b};
    for (int c = 0; c < 3; ++c) {
        const std::string written = show.hides(Name::rgba8) ? "?" : std::to_string(int(b8[c]));
        f.push_back(line(LineKind::channel, std::string(kChannel[c]) + ":  " + show(Name::color, color[c]) + "  ->  " + written));
    }
    return f;
}

Formula vertex_normal_formula(const VertexNormalExplain& e, NormalOption option, Language lang) {
    Formula f;
    const bool weighted_sum = option == NormalOption::area_weighted || option == NormalOption::angle_weighted;
    f.push_back(line(LineKind::heading,
                     subst(tr(lang, Text::f_vertex_normal_heading), {std::to_string(e.position), std::to_string(e.faces.size())})));
    const std::string Nk = weighted_sum ? n(Name::w_k) + " " + n(Name::N_k) : n(Name::N_k);
    f.push_back(line(LineKind::formula, n(Name::N_V) + " = sum " + Nk + " / |sum " + Nk + "|"));
    for (std::size_t k = 0; k < e.faces.size(); ++k) {
        std::string t = "   face " + std::to_string(e.faces[k]) + ":  " + n(Name::N_k) + " = " + vec(e.face_normals[k]);
        if (weighted_sum) t += "   " + n(Name::w_k) + " = " + num(e.weights[k]);
        f.push_back(line(LineKind::substitution, t));
    }
    const double len = std::sqrt(double(e.sum.x) * e.sum.x + double(e.sum.y) * e.sum.y + double(e.sum.z) * e.sum.z);
    f.push_back(line(LineKind::channel, subst(tr(lang, Text::f_sum_is), {vec(e.sum), num(len)})));
    f.push_back(line(LineKind::channel, n(Name::N_V) + " = " + vec(e.N_V)));
    return f;
}

Formula deck_normal_formula(const DeckCalculateNormal& d, NormalOption option, GaussianPoint vertex, const glm::vec3& used,
                            Language lang) {
    Formula f;
    const auto m2 = [](int i, int j) { return n(Name::m) + "[" + std::to_string(i) + "][" + std::to_string(j) + "]"; };
    const auto m = [&](GaussianPoint p) { return m2(p.i, p.j); };
    const std::string V1 = n(Name::V1), V2 = n(Name::V2), V3 = n(Name::V3), N = n(Name::N);
    if (option == NormalOption::deck_face) {
        f.push_back(line(LineKind::heading, subst(tr(lang, Text::f_deck_face_heading), {m(d.at), m(vertex)})));
    } else {
        f.push_back(line(LineKind::heading, subst(tr(lang, Text::f_deck_vertex_heading), {m(vertex)})));
    }
    if (d.exists) {
        f.push_back(line(LineKind::formula, "calculateNormal: " + N + " = normalize((" + V2 + " - " + V1 + ") x (" + V1 + " - " + V3 + "))"));
        f.push_back(line(LineKind::substitution, "   " + V1 + " = " + m(d.at) + " = " + vec(d.V1)));
        f.push_back(line(LineKind::substitution, "   " + V2 + " = " + m2(d.at.i, d.at.j + 1) + " = " + vec(d.V2)));
        f.push_back(line(LineKind::substitution, "   " + V3 + " = " + m2(d.at.i + 1, d.at.j) + " = " + vec(d.V3)));
        f.push_back(line(LineKind::channel, N + " = " + vec(d.N)));
    } else {
        f.push_back(line(LineKind::note, subst(tr(lang, Text::f_last_row_or_column), {m(d.at)})));
        f.push_back(line(LineKind::note, tr(lang, Text::f_normal_kept)));
    }
    f.push_back(line(LineKind::channel, subst(tr(lang, Text::f_sent_with_glnormal), {vec(used)})));
    return f;
}

Formula polygon_formula(const Recording& rec, std::uint32_t polygon, Language lang, const Concealment* hidden) {
    Formula f;
    const PolygonTrace p = rec.polygon(polygon);
    const bool normals = uses_normals(rec.method);
    f.push_back(line(LineKind::heading, subst(tr(lang, Text::f_polygon_heading),
                                              {std::to_string(p.polygon), std::to_string(p.source_polygon), std::to_string(p.vertex_count)}) +
                                            (p.zero_area ? tr(lang, Text::f_zero_area) : "") + (p.culled ? tr(lang, Text::f_culled) : "") +
                                            (p.clipped ? tr(lang, Text::f_clipped) : "")));
    for (const WindowVertex& v : rec.polygon_vertices(polygon)) {
        std::string t = subst(tr(lang, Text::f_vertex_line), {vertex_name(v), num(v.x), num(v.y)});
        if (normals) t += "   " + n(Name::vertex_N) + " = " + Shown{hidden, vertex_name(v)}.vec3(Name::vertex_N, v.N);
        else t += "   " + n(Name::vertex_I) + " = " + Shown{hidden, vertex_name(v)}.vec3(Name::vertex_I, glm::vec3(v.I));
        f.push_back(line(LineKind::channel, t));
    }
    if (rec.method == Method::flat) {
        const std::string where = p.flat_source == FlatSource::centroid
                                      ? std::string(tr(lang, Text::f_the_centroid))
                                      : subst(tr(lang, Text::f_vertex_n), {std::to_string(p.flat_corner + 1)});
        f.push_back(line(LineKind::note, subst(tr(lang, Text::f_flat_one_evaluation), {where, Shown{hidden, ""}.vec3(Name::If, glm::vec3(p.flat_I))})));
    }
    return f;
}

}  // namespace shadestep::ui
