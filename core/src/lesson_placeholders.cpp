// The lesson engine's placeholders: the quantities a text may name (the deck's vocabulary,
// shadestep/vocabulary.hpp, and its former spellings), a placeholder parsed ({NAME.COMPONENT@SITE:.Nf}), whether a step can provide it, and its value at the step's
// focus (resolve), formatted as the text prints it.
#include "lesson_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadestep {

namespace lesson_detail {

const QuantityInfo* find_quantity(std::string_view name, int* vertex_label) {
    if (const QuantityInfo* q = vocabulary::find(name, vertex_label)) return q;
    return vocabulary::find_former_placeholder(name);
}

int component_index(Type type, std::string_view c) {
    if (type == Type::vec3) {
        if (c == "x") return 0;
        if (c == "y") return 1;
        if (c == "z") return 2;
    } else if (type == Type::rgb || type == Type::rgba || type == Type::rgba8) {
        if (c == "r") return 0;
        if (c == "g") return 1;
        if (c == "b") return 2;
        if (c == "a") return 3;
    }
    return -1;
}

// The placeholder's quantity as the text spells it ("x2" for a vertex's x).
std::string spelled(const Placeholder& p) {
    if (p.quantity->level == Level::vertex) return vocabulary::vertex_name(p.quantity->id, p.vertex);
    return p.quantity->name;
}

// Parses one placeholder body (between the braces), or why it does not parse (reason only).
Result<Placeholder> parse_placeholder(const std::string& body) {
    Placeholder out;
    std::string rest = body;
    std::string format;
    if (const std::size_t colon = rest.find(':'); colon != std::string::npos) {
        format = rest.substr(colon + 1);
        rest.resize(colon);
    }
    if (const std::size_t at = rest.find('@'); at != std::string::npos) {
        out.site = rest.substr(at + 1);
        rest.resize(at);
        if (out.site != "p" && out.site != "flat" && out.site != "1" && out.site != "2" && out.site != "3") {
            return reason_only("unknown site \"@" + out.site + "\" (sites: @p, @flat, @1, @2, @3)");
        }
    }
    out.quantity = find_quantity(rest, &out.vertex);
    if (out.quantity == nullptr) {
        const std::size_t dot = rest.rfind('.');
        if (dot != std::string::npos) {
            const QuantityInfo* q = find_quantity(std::string_view(rest).substr(0, dot), &out.vertex);
            if (q != nullptr) {
                const int c = component_index(q->type, std::string_view(rest).substr(dot + 1));
                if (c < 0) {  // appended, not "\"" + substr: gcc 12 -O3's false -Wrestrict (scene_io.cpp vec_text)
                    std::string reason = "\"";
                    reason.append(rest, dot + 1, std::string::npos);
                    return reason_only(reason + "\" is not a component of " + q->name);
                }
                out.quantity = q;
                out.component = c;
            }
        }
    }
    if (out.quantity == nullptr) return reason_only("unknown quantity \"" + rest + "\"");
    if (out.quantity->read == nullptr || out.quantity->level == Level::mesh) {
        return reason_only(std::string("\"") + out.quantity->name +
                           "\" is not in a recording (a lesson text cannot print it)");
    }
    if (out.quantity->type == Type::flag) {
        return reason_only(std::string("\"") + out.quantity->name +
                           "\" is true or false, not a number (a lesson text cannot print it)");
    }
    if (!out.site.empty() && out.quantity->level != Level::lighting) {
        return reason_only("\"" + spelled(out) + "\" takes no site (only lighting quantities do)");
    }
    if (!format.empty()) {
        const bool shaped = format.size() == 3 && format[0] == '.' && format[1] >= '0' && format[1] <= '9' && format[2] == 'f';
        if (!shaped) return reason_only("unknown format \":" + format + "\" (expected :.Nf, N = 0 to 9 decimals)");
        const bool integer = out.quantity->type == Type::integer || out.quantity->type == Type::rgba8;
        if (integer) return reason_only("\"" + spelled(out) + "\" is an integer; it takes no format");
        out.decimals = format[1] - '0';
    }
    return out;
}

// Splits a text into pieces, or why it cannot (reason only).
Result<std::vector<Piece>> split_text(const std::string& text) {
    std::vector<Piece> pieces;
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
            return reason_only("a lone \"}\" (write \"}}\" for a brace)");
        } else if (c == '{') {
            const std::size_t end = text.find('}', i);
            if (end == std::string::npos) return reason_only("a placeholder \"{\" is never closed");
            const std::string body = text.substr(i + 1, end - i - 1);
            Piece p;
            p.is_placeholder = true;
            p.source = "{" + body + "}";
            const Result<Placeholder> parsed = parse_placeholder(body);
            if (!parsed) return reason_only("placeholder " + p.source + ": " + parsed.error().reason);
            p.placeholder = *parsed;
            if (++count > kMaxPlaceholdersPerText) {
                return reason_only("more than " + std::to_string(kMaxPlaceholdersPerText) + " placeholders in one text");
            }
            if (!literal.empty()) pieces.push_back(Piece{false, std::move(literal), {}, {}});
            literal.clear();
            pieces.push_back(std::move(p));
            i = end;
        } else {
            literal += c;
        }
    }
    if (!literal.empty()) pieces.push_back(Piece{false, std::move(literal), {}, {}});
    return pieces;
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

// The methods a quantity exists for, for a message: "\"phong\"", "\"flat\", \"gouraud\"".
std::string method_list(unsigned methods) {
    std::string out;
    for (const Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        if (!vocabulary::exists_for(methods, m)) continue;
        out += (out.empty() ? "\"" : ", \"") + std::string(to_string(m)) + "\"";
    }
    return out;
}

// Can this step provide this placeholder? True, or why not (reason only).
Result<bool> check_available(const Placeholder& p, const LessonStep& step) {
    const QuantityInfo& q = *p.quantity;
    const std::string n = spelled(p);
    const int have = focus_level(step.show.kind);
    const char* m = to_string(step.method);
    if (q.level == Level::lighting && step.method == Method::color) return reason_only("no lighting under method \"color\"");
    if (!vocabulary::exists_for(q.methods, step.method)) {
        if (q.methods == vocabulary::kNotPhong) {
            return reason_only(n + " does not exist under method \"phong\" (intensities are not interpolated)");
        }
        return reason_only(n + " exists only under method " + method_list(q.methods) + " (this step: \"" + m + "\")");
    }
    int need = 0;
    switch (q.level) {
        case Level::scene:
        case Level::mesh: need = 0; break;
        case Level::polygon:
        case Level::vertex: need = 1; break;
        case Level::scanline: need = 2; break;
        case Level::pixel: need = 3; break;
        case Level::lighting: {
            const std::string site = effective_site(p, step);
            if (site.empty()) {
                return reason_only(n + " needs a site: @p (phong, pixel), @flat (flat) or a vertex @1, @2, @3");
            }
            if (site == "p") {
                if (step.method != Method::phong) {
                    return reason_only("@p: the model is evaluated at the pixel only under \"phong\"");
                }
                need = 3;
            } else if (site == "flat") {
                if (step.method != Method::flat) return reason_only("@flat: there is a flat evaluation only under \"flat\"");
                need = 1;
            } else {
                need = 1;
            }
            break;
        }
    }
    if (have < need) {
        static constexpr const char* kNeed[] = {"", "a polygon, scanline or pixel", "a scanline or pixel", "a pixel"};
        return reason_only(n + " needs the step to show " + kNeed[need] + " (it shows " + focus_name(step.show.kind) + ")");
    }
    return true;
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
    if (component >= 0 || value.type == Type::scalar || value.type == Type::integer) return one(value.v[std::size_t(std::max(component, 0))]);
    const std::size_t n = value.type == Type::rgba8 ? 4 : 3;  // a colour prints r, g, b
    const char* sep = lang == Language::pt && !integral ? "; " : ", ";  // pt: the comma is the decimal mark
    std::string out = "(";
    for (std::size_t i = 0; i < n; ++i) out += (i ? sep : "") + one(value.v[i]);
    return out + ")";
}


namespace {

// The vertex labelled `label` of the polygon in focus, or nullptr (clipped or culled).
const WindowVertex* vertex_labelled(const FocusTrace& at, int label) {
    const auto v = std::find_if(at.vertices.begin(), at.vertices.end(), [&](const WindowVertex& w) { return w.label == label; });
    return v == at.vertices.end() ? nullptr : &*v;
}

InputError why(std::string reason) { return reason_only(std::move(reason)); }

// The illumination model's evaluation at the placeholder's site: p, the flat evaluation, or a
// vertex 1, 2, 3.
Result<Illumination> lighting_at(const std::string& site, const Recording& rec, const FocusTrace& at) {
    if (site == "p") {
        if (!at.pixel || !at.pixel->lit_here) return why("the model is not evaluated at this pixel");
        return at.pixel->lighting;
    }
    if (!at.polygon) return why("no polygon in focus");
    if (site == "flat") return explain_flat(rec, at.polygon_index);
    const int label = site[0] - '0';
    const std::vector<WindowVertex>& vs = at.vertices;
    std::uint32_t k = 0;
    while (k < vs.size() && vs[k].label != label) ++k;
    Illumination ill;
    if (k == vs.size() || !explain_vertex(rec, at.polygon_index, k, &ill)) return why("the polygon has no vertex " + site + " (clipped or culled)");
    return ill;
}

// The site the quantity's level needs, from the focus (its lighting not yet filled in).
Result<vocabulary::Site> site_of(const Placeholder& p, const Scene& scene, const FocusTrace& at) {
    vocabulary::Site site;
    site.scene = &scene;
    site.vertices = at.vertices;
    site.polygon_index = at.polygon_index;
    if (at.polygon) site.polygon = &*at.polygon;
    if (at.scanline) site.scanline = &*at.scanline;
    if (at.pixel) site.pixel = &*at.pixel;
    const vocabulary::Name id = p.quantity->id;
    switch (p.quantity->level) {
        case Level::scene:
            if ((id == vocabulary::Name::Il || id == vocabulary::Name::Lpos) && scene.lights.empty()) return why("the scene has no light");
            break;
        case Level::mesh: return why("not in a recording");
        case Level::polygon:
            if (!at.polygon) return why("no polygon in focus");
            break;
        case Level::vertex:
            if (!at.polygon) return why("no polygon in focus");
            site.vertex = vertex_labelled(at, p.vertex);
            if (site.vertex == nullptr) return why("the polygon has no vertex " + std::to_string(p.vertex) + " (clipped or culled)");
            break;
        case Level::scanline:
            if (!at.scanline) return why("no scanline in focus");
            break;
        case Level::pixel:
            if (!at.pixel) return why("no pixel in focus");
            break;
        case Level::lighting: break;
    }
    return site;
}

}  // namespace

Result<Value> resolve(const Placeholder& p, const LessonStep& step, const Scene& scene, const Recording& rec,
                      const FocusTrace& at) {
    const Result<vocabulary::Site> found = site_of(p, scene, at);
    if (!found) return found.error();
    vocabulary::Site site = found.value();
    if (p.quantity->level != Level::lighting) return p.quantity->read(site);
    const Result<Illumination> ill = lighting_at(effective_site(p, step), rec, at);
    if (!ill) return ill.error();
    site.lighting = &ill.value();
    if (p.quantity->per_light) {
        if (ill->lights.empty()) return why("the scene has no light");
        site.light = &ill->lights[0];  // texts name light 0's terms
    }
    return p.quantity->read(site);
}

}  // namespace lesson_detail

std::string format_number(double value, int decimals, Language lang) { return lesson_detail::number(value, decimals, lang); }

std::vector<std::string> placeholder_names() {
    std::vector<std::string> out;
    for (const vocabulary::Entry& q : vocabulary::entries()) {
        if (q.read == nullptr || q.level == vocabulary::Level::mesh || q.type == vocabulary::Type::flag) continue;
        if (q.level != vocabulary::Level::vertex) {
            out.emplace_back(q.name);
            continue;
        }
        for (int label = 1; label <= 3; ++label) out.push_back(vocabulary::vertex_name(q.id, label));
    }
    return out;
}

}  // namespace shadestep
