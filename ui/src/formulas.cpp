#include "shadestep/ui/formulas.hpp"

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

std::string vec(const glm::vec3& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }

std::string vertex_name(const WindowVertex& v) { return v.label == 0 ? std::string("c") : std::to_string(v.label); }

namespace {

constexpr const char* kChannel[3] = {"R", "G", "B"};
constexpr const char* kAxis[3] = {"x", "y", "z"};

bool uses_normals(Method m) { return m == Method::phong; }

FormulaLine line(LineKind k, std::string t) { return FormulaLine{k, std::move(t)}; }

// "a x P + b x Q = R" for one channel.
std::string weighted(const char* channel, double wa, double a, double wb, double b, double result) {
    return std::string(channel) + ":  " + num(wa) + " x " + num(a) + " + " + num(wb) + " x " + num(b) + " = " + num(result);
}

}  // namespace

Formula edge_point_formula(const Recording& rec, std::uint32_t scanline, int which) {
    Formula f;
    const auto verts = rec.polygon_vertices(rec.scanline_polygon(scanline));
    const ScanlineTrace sl = rec.scanline(scanline, verts);
    const EdgePoint& e = which == 4 ? sl.p4 : sl.p5;
    const WindowVertex& top = verts[e.top];
    const WindowVertex& bot = verts[e.bottom];
    const std::string P = std::to_string(which);
    const std::string t = vertex_name(top), b = vertex_name(bot);
    const double y = sl.y + 0.5;
    const bool normals = uses_normals(rec.method);
    const std::string Q = normals ? "N" : "I";

    f.push_back(line(LineKind::heading, "Point " + P + " on edge " + t + "-" + b));
    f.push_back(line(LineKind::substitution, "x" + P + " = " + num(e.x) + "   y" + P + " = " + num(y)));
    f.push_back(line(LineKind::formula, Q + P + " = (y" + P + " - y" + b + ")/(y" + t + " - y" + b + ") " + Q + t +
                                            " + (y" + t + " - y" + P + ")/(y" + t + " - y" + b + ") " + Q + b));
    f.push_back(line(LineKind::substitution, "(y" + P + " - y" + b + ")/(y" + t + " - y" + b + ")"));
    f.push_back(line(LineKind::substitution, "   = (" + num(y) + " - " + num(bot.y) + ")/(" + num(top.y) + " - " + num(bot.y) +
                                                 ") = " + num(e.s_top)));
    f.push_back(line(LineKind::substitution, "(y" + t + " - y" + P + ")/(y" + t + " - y" + b + ")"));
    f.push_back(line(LineKind::substitution, "   = (" + num(top.y) + " - " + num(y) + ")/(" + num(top.y) + " - " + num(bot.y) +
                                                 ") = " + num(e.s_bottom)));
    if (std::abs(e.w_top - e.s_top) > 1e-12 || std::abs(e.w_bottom - e.s_bottom) > 1e-12) {
        f.push_back(line(LineKind::note, "perspective-correct (as OpenGL): weights applied " + num(e.w_top) + " and " +
                                             num(e.w_bottom)));
    }
    if (rec.method == Method::flat) {
        f.push_back(line(LineKind::note, "flat shading interpolates nothing: every pixel takes the polygon's one colour"));
        return f;
    }
    for (int c = 0; c < 3; ++c) {
        const double a = normals ? double(top.N[c]) : double(top.I[c]);
        const double bb = normals ? double(bot.N[c]) : double(bot.I[c]);
        const double r = normals ? double(e.N[c]) : double(e.I[c]);
        const std::string label = normals ? std::string(kAxis[c]) : std::string(kChannel[c]);
        f.push_back(line(LineKind::channel, weighted(label.c_str(), e.w_top, a, e.w_bottom, bb, r)));
    }
    return f;
}

Formula pixel_formula(const Recording& rec, const PixelTrace& px) {
    Formula f;
    const ScanlineTrace sl = rec.scanline(px.scanline);
    const PixelSample& s = px.sample;
    f.push_back(line(LineKind::heading, "Pixel p = (" + std::to_string(s.x) + ", " + std::to_string(s.y) + ")"));
    f.push_back(line(LineKind::substitution, "xp = " + num(px.xp) + "   x4 = " + num(sl.p4.x) + "   x5 = " + num(sl.p5.x)));
    if (rec.method == Method::flat) {
        const PolygonTrace poly = rec.polygon(px.polygon);
        const std::string where = poly.flat_source == FlatSource::centroid
                                      ? std::string("the centroid")
                                      : "vertex " + std::to_string(poly.flat_corner + 1);
        f.push_back(line(LineKind::formula, "Ip = I (flat: the model evaluated once, at " + where + ")"));
        for (int c = 0; c < 3; ++c) {
            f.push_back(line(LineKind::channel, std::string(kChannel[c]) + ":  " + num(s.I[c])));
        }
        return f;
    }
    const bool normals = uses_normals(rec.method);
    const std::string Q = normals ? "N" : "I";
    f.push_back(line(LineKind::formula, Q + "p = (x5 - xp)/(x5 - x4) " + Q + "4 + (xp - x4)/(x5 - x4) " + Q + "5"));
    f.push_back(line(LineKind::substitution, "(x5 - xp)/(x5 - x4)"));
    f.push_back(line(LineKind::substitution, "   = (" + num(sl.p5.x) + " - " + num(px.xp) + ")/(" + num(sl.p5.x) + " - " +
                                                 num(sl.p4.x) + ") = " + num(1.0 - s.t)));
    f.push_back(line(LineKind::substitution, "(xp - x4)/(x5 - x4)"));
    f.push_back(line(LineKind::substitution, "   = (" + num(px.xp) + " - " + num(sl.p4.x) + ")/(" + num(sl.p5.x) + " - " +
                                                 num(sl.p4.x) + ") = " + num(s.t)));
    if (std::abs(s.w4 - (1.0 - s.t)) > 1e-9 || std::abs(s.w5 - s.t) > 1e-9) {
        f.push_back(line(LineKind::note, "weights applied " + num(s.w4) + " and " + num(s.w5) +
                                             (sl.p5.x == sl.p4.x ? " (x5 = x4: point 4's values)" : " (perspective-correct, as OpenGL)")));
    }
    for (int c = 0; c < 3; ++c) {
        if (normals) {
            const std::string label = kAxis[c];
            f.push_back(line(LineKind::channel, weighted(label.c_str(), s.w4, sl.p4.N[c], s.w5, sl.p5.N[c], s.N[c])));
        } else {
            const std::string label = kChannel[c];
            f.push_back(line(LineKind::channel, weighted(label.c_str(), s.w4, sl.p4.I[c], s.w5, sl.p5.I[c], s.I[c])));
        }
    }
    if (normals) {
        const double len = std::sqrt(double(s.N.x) * s.N.x + double(s.N.y) * s.N.y + double(s.N.z) * s.N.z);
        f.push_back(line(LineKind::formula, "renormalized: Np = Np / |Np|,  |Np| = " + num(len)));
        f.push_back(line(LineKind::substitution, "   before " + vec(s.N)));
        f.push_back(line(LineKind::substitution, "   after  " + vec(px.Np)));
    }
    return f;
}

Formula lighting_formula(const Recording& rec, const Illumination& lit) {
    Formula f;
    const Material& m = rec.material;
    f.push_back(line(LineKind::heading, "Illumination model at the point"));
    f.push_back(line(LineKind::formula, "I = ka Ia + sum_l Il [kd (N.L) + ks (N.H)^ns]"));
    f.push_back(line(LineKind::note, "(OpenGL adds the emission and each light's ambient term)"));
    f.push_back(line(LineKind::substitution, "N = " + vec(lit.N) + "   V = " + vec(lit.V)));
    for (std::size_t i = 0; i < lit.lights.size(); ++i) {
        const LightTerms& l = lit.lights[i];
        const std::string li = "light " + std::to_string(i) + ": ";
        f.push_back(line(LineKind::substitution, li + "L = " + vec(l.L) + "   H = " + vec(l.H)));
        f.push_back(line(LineKind::substitution, "   N.L = " + num(l.N_dot_L) + "   N.H = " + num(l.N_dot_H) + "   ns = " +
                                                     num(m.shininess) + "   (N.H)^ns = " + num(l.specular_power) +
                                                     (l.f == 0.0f ? "   (N.L <= 0: no highlight)" : "")));
        if (l.attenuation != 1.0f || l.spot != 1.0f) {
            f.push_back(line(LineKind::substitution, "   attenuation = " + num(l.attenuation) + "   spot = " + num(l.spot)));
        }
    }
    auto row = [&](const std::string& name, const glm::vec4& v) {
        f.push_back(line(LineKind::channel, name + ":  " + num(v.r) + "  " + num(v.g) + "  " + num(v.b)));
    };
    f.push_back(line(LineKind::note, "term                      R        G        B"));
    row("emission               ", lit.emission);
    row("ka Ia (global ambient) ", lit.global_ambient);
    for (std::size_t i = 0; i < lit.lights.size(); ++i) {
        const LightTerms& l = lit.lights[i];
        const std::string k = std::to_string(i);
        row("light " + k + " ambient        ", l.ambient);
        row("light " + k + " kd (N.L) Il    ", l.diffuse);
        row("light " + k + " ks (N.H)^ns Il ", l.specular);
    }
    row("sum                    ", lit.unclamped);
    row("clamped to [0, 1]      ", lit.color);
    return f;
}

Formula final_color_formula(const glm::vec4& color, const Rgba8& w) {
    Formula f;
    f.push_back(line(LineKind::heading, "Colour: exact float -> 8-bit value written"));
    const std::uint8_t b8[3] = {w.r, w.g, w.b};
    for (int c = 0; c < 3; ++c) {
        f.push_back(line(LineKind::channel, std::string(kChannel[c]) + ":  " + num(color[c]) + "  ->  " + std::to_string(int(b8[c]))));
    }
    return f;
}

Formula vertex_normal_formula(const VertexNormalExplain& e, NormalOption option) {
    Formula f;
    const bool weighted_sum = option == NormalOption::area_weighted || option == NormalOption::angle_weighted;
    f.push_back(line(LineKind::heading, "Vertex normal N_V at position " + std::to_string(e.position) + " (" +
                                            std::to_string(e.faces.size()) + " faces share it)"));
    f.push_back(line(LineKind::formula, weighted_sum ? "N_V = sum w_k N_k / |sum w_k N_k|" : "N_V = sum N_k / |sum N_k|"));
    for (std::size_t k = 0; k < e.faces.size(); ++k) {
        std::string t = "   face " + std::to_string(e.faces[k]) + ":  N_k = " + vec(e.face_normals[k]);
        if (weighted_sum) t += "   w_k = " + num(e.weights[k]);
        f.push_back(line(LineKind::substitution, t));
    }
    const double len = std::sqrt(double(e.sum.x) * e.sum.x + double(e.sum.y) * e.sum.y + double(e.sum.z) * e.sum.z);
    f.push_back(line(LineKind::channel, "sum = " + vec(e.sum) + "   |sum| = " + num(len)));
    f.push_back(line(LineKind::channel, "N_V = " + vec(e.N_V)));
    return f;
}

Formula deck_normal_formula(const DeckCalculateNormal& d, NormalOption option, GaussianPoint vertex, const glm::vec3& used) {
    Formula f;
    const auto m = [](GaussianPoint p) { return "m[" + std::to_string(p.i) + "][" + std::to_string(p.j) + "]"; };
    const auto m2 = [](int i, int j) { return "m[" + std::to_string(i) + "][" + std::to_string(j) + "]"; };
    if (option == NormalOption::deck_face) {
        f.push_back(line(LineKind::heading, "deck-face (the deck's first program): glNormal3f(" + m(d.at) + ".n) once for the cell, vertex " +
                                                m(vertex)));
    } else {
        f.push_back(line(LineKind::heading, "deck-vertex (the deck's second program): glNormal3f(" + m(vertex) + ".n) per vertex"));
    }
    if (d.exists) {
        f.push_back(line(LineKind::formula, "calculateNormal: N = normalize((V2 - V1) x (V1 - V3))"));
        f.push_back(line(LineKind::substitution, "   V1 = " + m(d.at) + " = " + vec(d.V1)));
        f.push_back(line(LineKind::substitution, "   V2 = " + m2(d.at.i, d.at.j + 1) + " = " + vec(d.V2)));
        f.push_back(line(LineKind::substitution, "   V3 = " + m2(d.at.i + 1, d.at.j) + " = " + vec(d.V3)));
        f.push_back(line(LineKind::channel, "N = " + vec(d.N)));
    } else {
        f.push_back(line(LineKind::note, m(d.at) + " is on the last row or column: the deck computes no normal there, so no"));
        f.push_back(line(LineKind::note, "glNormal3f is sent and GL keeps its current normal (the previous vertex's)"));
    }
    f.push_back(line(LineKind::channel, "sent with glNormal3f (object space): " + vec(used)));
    return f;
}

Formula polygon_formula(const Recording& rec, std::uint32_t polygon) {
    Formula f;
    const PolygonTrace p = rec.polygon(polygon);
    const bool normals = uses_normals(rec.method);
    f.push_back(line(LineKind::heading, "Polygon " + std::to_string(p.polygon) + " (source " + std::to_string(p.source_polygon) +
                                            "), " + std::to_string(p.vertex_count) + " vertices" +
                                            (p.zero_area ? ", zero area: nothing drawn" : "") + (p.culled ? ", culled" : "") +
                                            (p.clipped ? ", clipped" : "")));
    for (const WindowVertex& v : rec.polygon_vertices(polygon)) {
        std::string t = "vertex " + vertex_name(v) + ":  x = " + num(v.x) + "  y = " + num(v.y);
        if (normals) t += "   N = " + vec(v.N);
        else t += "   I = " + vec(glm::vec3(v.I));
        f.push_back(line(LineKind::channel, t));
    }
    if (rec.method == Method::flat) {
        const std::string where = p.flat_source == FlatSource::centroid
                                      ? std::string("the centroid")
                                      : "vertex " + std::to_string(p.flat_corner + 1);
        f.push_back(line(LineKind::note, "flat: one evaluation at " + where + ", I = " + vec(glm::vec3(p.flat_I))));
    }
    return f;
}

}  // namespace shadestep::ui
