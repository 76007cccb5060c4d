// The lesson engine's placeholders: the quantities a text may name (the table), a placeholder
// parsed ({NAME.COMPONENT@SITE:.Nf}), whether a step can provide it, and its value at the step's
// focus (resolve), formatted as the text prints it.
#include "lesson_internal.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadestep {

namespace lesson_detail {

constexpr QuantityInfo kQuantities[] = {
    // Scene: no focus needed.
    {"triangles", Level::scene, Type::integer, Only::any},
    {"polygons", Level::scene, Type::integer, Only::any},
    {"width", Level::scene, Type::integer, Only::any},
    {"height", Level::scene, Type::integer, Only::any},
    {"lights", Level::scene, Type::integer, Only::any},
    {"ns", Level::scene, Type::real, Only::any},
    {"ka", Level::scene, Type::color, Only::any},
    {"kd", Level::scene, Type::color, Only::any},
    {"ks", Level::scene, Type::color, Only::any},
    {"ke", Level::scene, Type::color, Only::any},
    {"Ia", Level::scene, Type::color, Only::any},
    {"Il", Level::scene, Type::color, Only::any},
    {"Lpos", Level::scene, Type::vec3, Only::any},
    // Polygon: the focused polygon's vertices 1, 2, 3 (4 and 5 are the scanline's points, as in the deck).
    {"x1", Level::polygon, Type::real, Only::any}, {"x2", Level::polygon, Type::real, Only::any},
    {"x3", Level::polygon, Type::real, Only::any}, {"y1", Level::polygon, Type::real, Only::any},
    {"y2", Level::polygon, Type::real, Only::any}, {"y3", Level::polygon, Type::real, Only::any},
    {"z1", Level::polygon, Type::real, Only::any}, {"z2", Level::polygon, Type::real, Only::any},
    {"z3", Level::polygon, Type::real, Only::any}, {"I1", Level::polygon, Type::color, Only::any},
    {"I2", Level::polygon, Type::color, Only::any}, {"I3", Level::polygon, Type::color, Only::any},
    {"N1", Level::polygon, Type::vec3, Only::any}, {"N2", Level::polygon, Type::vec3, Only::any},
    {"N3", Level::polygon, Type::vec3, Only::any}, {"P1", Level::polygon, Type::vec3, Only::any},
    {"P2", Level::polygon, Type::vec3, Only::any}, {"P3", Level::polygon, Type::vec3, Only::any},
    {"If", Level::polygon, Type::color, Only::any},  // the polygon's flat colour
    // Scanline: points 4 and 5.
    {"row", Level::scanline, Type::integer, Only::any},
    {"y4", Level::scanline, Type::real, Only::any}, {"y5", Level::scanline, Type::real, Only::any},
    {"x4", Level::scanline, Type::real, Only::any}, {"x5", Level::scanline, Type::real, Only::any},
    {"I4", Level::scanline, Type::color, Only::not_phong}, {"I5", Level::scanline, Type::color, Only::not_phong},
    {"N4", Level::scanline, Type::vec3, Only::phong}, {"N5", Level::scanline, Type::vec3, Only::phong},
    {"q4", Level::scanline, Type::real, Only::any}, {"q5", Level::scanline, Type::real, Only::any},
    {"top4", Level::scanline, Type::integer, Only::any}, {"bottom4", Level::scanline, Type::integer, Only::any},
    {"top5", Level::scanline, Type::integer, Only::any}, {"bottom5", Level::scanline, Type::integer, Only::any},
    {"s4_top", Level::scanline, Type::real, Only::any}, {"s4_bottom", Level::scanline, Type::real, Only::any},
    {"s5_top", Level::scanline, Type::real, Only::any}, {"s5_bottom", Level::scanline, Type::real, Only::any},
    {"w4_top", Level::scanline, Type::real, Only::any}, {"w4_bottom", Level::scanline, Type::real, Only::any},
    {"w5_top", Level::scanline, Type::real, Only::any}, {"w5_bottom", Level::scanline, Type::real, Only::any},
    {"x_begin", Level::scanline, Type::integer, Only::any}, {"x_end", Level::scanline, Type::integer, Only::any},
    // Pixel p.
    {"x", Level::pixel, Type::integer, Only::any}, {"y", Level::pixel, Type::integer, Only::any},
    {"xp", Level::pixel, Type::real, Only::any}, {"yp", Level::pixel, Type::real, Only::any},
    {"t", Level::pixel, Type::real, Only::any},
    {"w4", Level::pixel, Type::real, Only::any}, {"w5", Level::pixel, Type::real, Only::any},
    {"Ip", Level::pixel, Type::color, Only::not_phong},
    {"Np_raw", Level::pixel, Type::vec3, Only::phong}, {"Np", Level::pixel, Type::vec3, Only::phong},
    {"Pp", Level::pixel, Type::vec3, Only::phong},
    {"color", Level::pixel, Type::color, Only::any}, {"rgba8", Level::pixel, Type::rgba8, Only::any},
    {"z", Level::pixel, Type::real, Only::any}, {"depth", Level::pixel, Type::integer, Only::any},
    // The illumination model at a site (@p, @flat, @1, @2, @3); light 0's terms.
    {"N", Level::lighting, Type::vec3, Only::any}, {"L", Level::lighting, Type::vec3, Only::any},
    {"V", Level::lighting, Type::vec3, Only::any}, {"H", Level::lighting, Type::vec3, Only::any},
    {"P", Level::lighting, Type::vec3, Only::any},
    {"N.L", Level::lighting, Type::real, Only::any}, {"N.H", Level::lighting, Type::real, Only::any},
    {"N.H^ns", Level::lighting, Type::real, Only::any}, {"f", Level::lighting, Type::real, Only::any},
    {"att", Level::lighting, Type::real, Only::any}, {"dist", Level::lighting, Type::real, Only::any},
    {"emission", Level::lighting, Type::color, Only::any}, {"kaIa", Level::lighting, Type::color, Only::any},
    {"ambient", Level::lighting, Type::color, Only::any}, {"diffuse", Level::lighting, Type::color, Only::any},
    {"specular", Level::lighting, Type::color, Only::any}, {"I", Level::lighting, Type::color, Only::any},
    {"Iraw", Level::lighting, Type::color, Only::any},
    // Phong's original specular (lighting "phong-reflection"): R = 2 (N.L) N - L against V.
    {"R", Level::lighting, Type::vec3, Only::any}, {"R.V", Level::lighting, Type::real, Only::any},
    {"R.V^ns", Level::lighting, Type::real, Only::any},
};

const QuantityInfo* find_quantity(std::string_view name) {
    for (const QuantityInfo& q : kQuantities)
        if (name == q.name) return &q;
    return nullptr;
}

int component_index(Type type, std::string_view c) {
    if (type == Type::vec3) {
        if (c == "x") return 0;
        if (c == "y") return 1;
        if (c == "z") return 2;
    } else if (type == Type::color || type == Type::rgba8) {
        if (c == "r") return 0;
        if (c == "g") return 1;
        if (c == "b") return 2;
        if (c == "a") return 3;
    }
    return -1;
}

// Parses one placeholder body (between the braces); returns an error reason or "".
std::string parse_placeholder(const std::string& body, Placeholder* out) {
    std::string rest = body;
    std::string format;
    if (const std::size_t colon = rest.find(':'); colon != std::string::npos) {
        format = rest.substr(colon + 1);
        rest.resize(colon);
    }
    if (const std::size_t at = rest.find('@'); at != std::string::npos) {
        out->site = rest.substr(at + 1);
        rest.resize(at);
        if (out->site != "p" && out->site != "flat" && out->site != "1" && out->site != "2" && out->site != "3") {
            return "unknown site \"@" + out->site + "\" (sites: @p, @flat, @1, @2, @3)";
        }
    }
    out->quantity = find_quantity(rest);
    if (out->quantity == nullptr) {
        const std::size_t dot = rest.rfind('.');
        if (dot != std::string::npos) {
            const QuantityInfo* q = find_quantity(std::string_view(rest).substr(0, dot));
            if (q != nullptr) {
                const int c = component_index(q->type, std::string_view(rest).substr(dot + 1));
                if (c < 0) {  // appended, not "\"" + substr: gcc 12 -O3's false -Wrestrict (scene_io.cpp vec_text)
                    std::string reason = "\"";
                    reason.append(rest, dot + 1, std::string::npos);
                    return reason + "\" is not a component of " + q->name;
                }
                out->quantity = q;
                out->component = c;
            }
        }
    }
    if (out->quantity == nullptr) return "unknown quantity \"" + rest + "\"";
    if (!out->site.empty() && out->quantity->level != Level::lighting) {
        return std::string("\"") + out->quantity->name + "\" takes no site (only lighting quantities do)";
    }
    if (!format.empty()) {
        const bool shaped = format.size() == 3 && format[0] == '.' && format[1] >= '0' && format[1] <= '9' && format[2] == 'f';
        if (!shaped) return "unknown format \":" + format + "\" (expected :.Nf, N = 0 to 9 decimals)";
        const bool integer = out->quantity->type == Type::integer || out->quantity->type == Type::rgba8;
        if (integer) return std::string("\"") + out->quantity->name + "\" is an integer; it takes no format";
        out->decimals = format[1] - '0';
    }
    return "";
}

// Splits a text into pieces; returns an error reason or "".
std::string split_text(const std::string& text, std::vector<Piece>* pieces) {
    std::string literal;
    std::size_t count = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '{' && i + 1 < text.size() && text[i + 1] == '{') {
            literal += '{';
            ++i;
        } else if (c == '}' && i + 1 < text.size() && text[i + 1] == '}') {
            literal += '}';
            ++i;
        } else if (c == '}') {
            return "a lone \"}\" (write \"}}\" for a brace)";
        } else if (c == '{') {
            const std::size_t end = text.find('}', i);
            if (end == std::string::npos) return "a placeholder \"{\" is never closed";
            const std::string body = text.substr(i + 1, end - i - 1);
            Piece p;
            p.is_placeholder = true;
            p.source = "{" + body + "}";
            if (std::string reason = parse_placeholder(body, &p.placeholder); !reason.empty()) {
                return "placeholder " + p.source + ": " + reason;
            }
            if (++count > kMaxPlaceholdersPerText) {
                return "more than " + std::to_string(kMaxPlaceholdersPerText) + " placeholders in one text";
            }
            if (!literal.empty()) pieces->push_back(Piece{false, std::move(literal), {}, {}});
            literal.clear();
            pieces->push_back(std::move(p));
            i = end;
        } else {
            literal += c;
        }
    }
    if (!literal.empty()) pieces->push_back(Piece{false, std::move(literal), {}, {}});
    return "";
}

int focus_level(FocusKind k) {
    switch (k) {
        case FocusKind::none:
        case FocusKind::profile: return 0;
        case FocusKind::polygon: return 1;
        case FocusKind::scanline: return 2;
        case FocusKind::pixel: return 3;
    }
    return 0;
}

const char* focus_name(FocusKind k) {
    switch (k) {
        case FocusKind::none: return "no focus";
        case FocusKind::profile: return "a profile line";
        case FocusKind::polygon: return "a polygon";
        case FocusKind::scanline: return "a scanline";
        case FocusKind::pixel: return "a pixel";
    }
    return "";
}

// The site a lighting placeholder uses ("" when it has none and none applies).
std::string effective_site(const Placeholder& p, const LessonStep& step) {
    if (!p.site.empty()) return p.site;
    if (step.method == Method::phong && step.show.kind == FocusKind::pixel) return "p";
    if (step.method == Method::flat && focus_level(step.show.kind) >= 1) return "flat";
    return "";
}

// Can this step provide this placeholder? Returns an error reason or "".
std::string check_available(const Placeholder& p, const LessonStep& step) {
    const QuantityInfo& q = *p.quantity;
    const int have = focus_level(step.show.kind);
    const char* m = to_string(step.method);
    if (q.only == Only::phong && step.method != Method::phong) {
        return std::string(q.name) + " exists only under method \"phong\" (this step: \"" + m + "\")";
    }
    if (q.only == Only::not_phong && step.method == Method::phong) {
        return std::string(q.name) + " does not exist under method \"phong\" (intensities are not interpolated)";
    }
    int need = 0;
    switch (q.level) {
        case Level::scene: need = 0; break;
        case Level::polygon: need = 1; break;
        case Level::scanline: need = 2; break;
        case Level::pixel: need = 3; break;
        case Level::lighting: {
            if (step.method == Method::color) return std::string("no lighting under method \"color\"");
            const std::string site = effective_site(p, step);
            if (site.empty()) {
                return std::string(q.name) + " needs a site: @p (phong, pixel), @flat (flat) or a vertex @1, @2, @3";
            }
            if (site == "p") {
                if (step.method != Method::phong) return "@p: the model is evaluated at the pixel only under \"phong\"";
                need = 3;
            } else if (site == "flat") {
                if (step.method != Method::flat) return "@flat: there is a flat evaluation only under \"flat\"";
                need = 1;
            } else {
                need = 1;
            }
            break;
        }
    }
    if (have < need) {
        static constexpr const char* kNeed[] = {"", "a polygon, scanline or pixel", "a scanline or pixel", "a pixel"};
        return std::string(q.name) + " needs the step to show " + kNeed[need] + " (it shows " + focus_name(step.show.kind) + ")";
    }
    return "";
}


std::string number(double d, int decimals, Language lang) {
    if (std::isnan(d)) return "NaN";
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, d);
    std::string s = buffer;
    if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.000"
    if (lang == Language::pt) std::replace(s.begin(), s.end(), '.', ',');
    return s;
}

std::string format_value(const Value& value, int component, int decimals, Language lang) {
    const int d = decimals >= 0 ? decimals : kDefaultDecimals;
    const bool integral = value.type == Type::integer || value.type == Type::rgba8;
    auto one = [&](double x) { return integral ? number(x, 0, lang) : number(x, d, lang); };
    if (component >= 0 || value.type == Type::real || value.type == Type::integer) return one(value.v[std::size_t(std::max(component, 0))]);
    const std::size_t n = value.type == Type::vec3 || value.type == Type::color ? 3 : 4;
    const char* sep = lang == Language::pt && !integral ? "; " : ", ";  // pt: the comma is the decimal mark
    std::string out = "(";
    for (std::size_t i = 0; i < n; ++i) out += (i ? sep : "") + one(value.v[i]);
    return out + ")";
}


namespace {

Value real(double d) { return Value{Type::real, {d, 0, 0, 0}}; }
Value integer(long long i) { return Value{Type::integer, {double(i), 0, 0, 0}}; }
Value vec3(const glm::vec3& a) { return Value{Type::vec3, {a.x, a.y, a.z, 0}}; }
Value color(const glm::vec4& a) { return Value{Type::color, {a.r, a.g, a.b, a.a}}; }

// The scene's own numbers: the mesh, the viewport, the material, the light.
std::string resolve_scene(const std::string& name, const Scene& scene, Value* out) {
    const Light* light0 = scene.lights.empty() ? nullptr : &scene.lights[0];
    if (name == "triangles") *out = integer((long long)scene.mesh.triangle_count());
    else if (name == "polygons") *out = integer((long long)scene.mesh.polygons.size());
    else if (name == "width") *out = integer(scene.viewport.width);
    else if (name == "height") *out = integer(scene.viewport.height);
    else if (name == "lights") *out = integer((long long)scene.lights.size());
    else if (name == "ns") *out = real(scene.material.shininess);
    else if (name == "ka") *out = color(scene.material.ambient);
    else if (name == "kd") *out = color(scene.material.diffuse);
    else if (name == "ks") *out = color(scene.material.specular);
    else if (name == "ke") *out = color(scene.material.emission);
    else if (name == "Ia") *out = color(scene.light_model.ambient);
    else if (light0 == nullptr) return "the scene has no light";
    else if (name == "Il") *out = color(light0->diffuse);
    else if (name == "Lpos") *out = vec3(glm::vec3(light0->position));
    return "";
}

// The polygon's flat colour, or one of its vertices 1, 2, 3 (x1, I2, N3, P1...).
std::string resolve_polygon(const std::string& name, const FocusTrace& at, Value* out) {
    if (!at.polygon) return "no polygon in focus";
    if (name == "If") {
        *out = color(at.polygon->flat_I);
        return "";
    }
    const int label = name[1] - '0';
    const std::vector<WindowVertex>& vs = at.vertices;
    const auto v = std::find_if(vs.begin(), vs.end(), [&](const WindowVertex& w) { return w.label == label; });
    if (v == vs.end()) return "the polygon has no vertex " + std::to_string(label) + " (clipped or culled)";
    switch (name[0]) {
        case 'x': *out = real(v->x); break;
        case 'y': *out = real(v->y); break;
        case 'z': *out = real(v->z); break;
        case 'I': *out = color(v->I); break;
        case 'N': *out = vec3(v->N); break;
        default: *out = vec3(v->P); break;
    }
    return "";
}

// The scanline: its row, points 4 and 5 and their edges, the covered columns.
std::string resolve_scanline(const std::string& name, const FocusTrace& at, Value* out) {
    if (!at.scanline) return "no scanline in focus";
    const ScanlineTrace& s = *at.scanline;
    const std::vector<WindowVertex>& vs = at.vertices;
    const bool five = name.find('5') != std::string::npos;
    const EdgePoint& e = five ? s.p5 : s.p4;
    if (name == "row") *out = integer(s.y);
    else if (name == "y4" || name == "y5") *out = real(double(s.y) + 0.5);
    else if (name == "x4" || name == "x5") *out = real(e.x);
    else if (name == "I4" || name == "I5") *out = color(e.I);
    else if (name == "N4" || name == "N5") *out = vec3(e.N);
    else if (name == "q4" || name == "q5") *out = real(e.q);
    else if (name == "top4" || name == "top5") *out = integer(vs[e.top].label);
    else if (name == "bottom4" || name == "bottom5") *out = integer(vs[e.bottom].label);
    else if (name == "s4_top" || name == "s5_top") *out = real(e.s_top);
    else if (name == "s4_bottom" || name == "s5_bottom") *out = real(e.s_bottom);
    else if (name == "w4_top" || name == "w5_top") *out = real(e.w_top);
    else if (name == "w4_bottom" || name == "w5_bottom") *out = real(e.w_bottom);
    else if (name == "x_begin") *out = integer(s.x_begin);
    else if (name == "x_end") *out = integer(s.x_end);
    return "";
}

// The pixel p: its centre, the weights w4 and w5, Ip or Np, what was written.
std::string resolve_pixel(const std::string& name, const FocusTrace& at, Value* out) {
    if (!at.pixel) return "no pixel in focus";
    const PixelTrace& t = *at.pixel;
    const PixelSample& s = t.sample;
    if (name == "x") *out = integer(s.x);
    else if (name == "y") *out = integer(s.y);
    else if (name == "xp") *out = real(t.xp);
    else if (name == "yp") *out = real(t.yp);
    else if (name == "t") *out = real(s.t);
    else if (name == "w4") *out = real(s.w4);
    else if (name == "w5") *out = real(s.w5);
    else if (name == "Ip") *out = color(s.I);
    else if (name == "Np_raw") *out = vec3(s.N);
    else if (name == "Np") *out = vec3(t.Np);
    else if (name == "Pp") *out = vec3(s.P);
    else if (name == "color") *out = color(s.color);
    else if (name == "rgba8") *out = Value{Type::rgba8, {double(s.rgba.r), double(s.rgba.g), double(s.rgba.b), double(s.rgba.a)}};
    else if (name == "z") *out = real(s.z);
    else if (name == "depth") *out = integer(s.depth);
    return "";
}

// The illumination model's evaluation at the placeholder's site: p, the flat evaluation, or a
// vertex 1, 2, 3; returns an error reason or "".
std::string lighting_at(const std::string& site, const Recording& rec, const FocusTrace& at, Illumination* ill) {
    if (site == "p") {
        if (!at.pixel || !at.pixel->lit_here) return "the model is not evaluated at this pixel";
        *ill = at.pixel->lighting;
        return "";
    }
    if (!at.polygon) return "no polygon in focus";
    if (site == "flat") {
        *ill = explain_flat(rec, at.polygon_index);
        return "";
    }
    const int label = site[0] - '0';
    const std::vector<WindowVertex>& vs = at.vertices;
    std::uint32_t k = 0;
    while (k < vs.size() && vs[k].label != label) ++k;
    if (k == vs.size() || !explain_vertex(rec, at.polygon_index, k, ill)) {
        return "the polygon has no vertex " + site + " (clipped or culled)";
    }
    return "";
}

// One term of the illumination model (N, L, V, H, N.L, N.H^ns, each light's terms...).
std::string resolve_lighting(const std::string& name, const Illumination& ill, Value* out) {
    if (name == "N") *out = vec3(ill.N);
    else if (name == "P") *out = vec3(ill.P);
    else if (name == "V") *out = vec3(ill.V);
    else if (name == "emission") *out = color(ill.emission);
    else if (name == "kaIa") *out = color(ill.global_ambient);
    else if (name == "I") *out = color(ill.color);
    else if (name == "Iraw") *out = color(ill.unclamped);
    else if (ill.lights.empty()) return "the scene has no light";
    else {
        const LightTerms& l = ill.lights[0];
        if (name == "L") *out = vec3(l.L);
        else if (name == "H") *out = vec3(l.H);
        else if (name == "N.L") *out = real(l.N_dot_L);
        else if (name == "N.H") *out = real(l.N_dot_H);
        else if (name == "N.H^ns" || name == "R.V^ns") *out = real(l.specular_power);
        else if (name == "R") *out = vec3(l.R);
        else if (name == "R.V") *out = real(l.R_dot_V);
        else if (name == "f") *out = real(l.f);
        else if (name == "att") *out = real(l.attenuation);
        else if (name == "dist") *out = real(l.distance);
        else if (name == "ambient") *out = color(l.ambient);
        else if (name == "diffuse") *out = color(l.diffuse);
        else if (name == "specular") *out = color(l.specular);
    }
    return "";
}

}  // namespace

std::string resolve(const Placeholder& p, const LessonStep& step, const Scene& scene, const Recording& rec,
                    const FocusTrace& at, Value* out) {
    const std::string name = p.quantity->name;
    switch (p.quantity->level) {
        case Level::scene: return resolve_scene(name, scene, out);
        case Level::polygon: return resolve_polygon(name, at, out);
        case Level::scanline: return resolve_scanline(name, at, out);
        case Level::pixel: return resolve_pixel(name, at, out);
        case Level::lighting: {
            Illumination ill;
            if (std::string reason = lighting_at(effective_site(p, step), rec, at, &ill); !reason.empty()) return reason;
            return resolve_lighting(name, ill, out);
        }
    }
    return "";
}

}  // namespace lesson_detail

std::string format_number(double value, int decimals, Language lang) { return lesson_detail::number(value, decimals, lang); }

std::vector<std::string> placeholder_names() {
    std::vector<std::string> out;
    for (const lesson_detail::QuantityInfo& q : lesson_detail::kQuantities) out.emplace_back(q.name);
    return out;
}

}  // namespace shadestep
