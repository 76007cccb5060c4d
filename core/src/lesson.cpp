// The lesson reader, the placeholder filler and the claim checker.
//
// Reading uses the scene reader's strict JSON (strict_json.hpp: the DOM built with every error
// at its place, the walker with allowed keys), then validates the DOM against the format in
// lessons/README.md. Every text is checked when the lesson loads: its placeholders must name
// known quantities that the step's focus and method can provide, and every number written in it
// must be a placeholder or covered by one of the step's claims. Errors are thrown as
// strict_json::Failure inside this file and come back as InputError.
#include "shadestep/lesson.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/scene_io.hpp"

#include "strict_json.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <map>
#include <string_view>
#include <utility>

namespace shadestep {

namespace fs = std::filesystem;

namespace {

using json = nlohmann::json;

using strict_json::Context;
using strict_json::Failure;
using strict_json::Fields;
using strict_json::Node;
using strict_json::describe;
using strict_json::read_bool;
using strict_json::read_enum;
using strict_json::read_integer;
using strict_json::read_number;
using strict_json::read_string;

// A text or path, quoted whole for a message.
std::string json_text(const std::string& s) { return strict_json::json_quoted(s, std::string::npos); }

// A text in both languages: {"pt": "...", "en": "..."}.
LocalText read_local_text(const Node& n, std::size_t max_bytes) {
    const Fields f(n, {"pt", "en"});
    LocalText t;
    for (const char* lang : {"pt", "en"}) {
        const Node s = f.required(lang, std::string(lang) == "pt" ? "the Brazilian Portuguese text" : "the English text");
        std::string value = read_string(s);
        if (value.find_first_not_of(" \t\r\n") == std::string::npos) s.fail("expected a non-empty text");
        if (value.size() > max_bytes) {
            s.fail("the text is " + std::to_string(value.size()) + " bytes; the limit is " + std::to_string(max_bytes));
        }
        (std::string(lang) == "pt" ? t.pt : t.en) = std::move(value);
    }
    return t;
}

// --- Placeholders ---------------------------------------------------------------------------------
//
//   {NAME}  {NAME.COMPONENT}  {NAME@SITE}  {NAME:.Nf}  (and combinations, in that order)
//   "{{" and "}}" are literal braces.

enum class Level { scene, polygon, scanline, pixel, lighting };
enum class Type { real, integer, vec3, color, rgba8 };
enum class Only { any, not_phong, phong };

struct QuantityInfo {
    const char* name;
    Level level;
    Type type;
    Only only;
};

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

struct Placeholder {
    const QuantityInfo* quantity = nullptr;
    int component = -1;   // 0..3, -1: the whole value
    std::string site;     // "", "p", "flat", "1", "2", "3"
    int decimals = -1;    // -1: default
};

// A text as literal pieces and placeholders.
struct Piece {
    bool is_placeholder = false;
    std::string literal;
    std::string source;  // the placeholder as written
    Placeholder placeholder;
};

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
                if (c < 0) return "\"" + rest.substr(dot + 1) + "\" is not a component of " + q->name;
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

// Names containing digits that the deck uses as names, not as numbers.
constexpr const char* kNamesWithDigits[] = {
    "I1", "I2", "I3", "I4", "I5", "N1", "N2", "N3", "N4", "N5", "x1", "x2", "x3", "x4", "x5",
    "y1", "y2", "y3", "y4", "y5", "w4", "w5", "V1", "V2", "V3", "P1", "P2", "P3",
    "glNormal3f", "glNormal3fv", "glVertex3f", "glVertex3fv", "GL_LIGHT0", "LIGHT0", "vec3", "vec4", "exp2", "log2",
};

// UTF-8 continuation and lead bytes count as letters, so "vértice" is one word.
bool word_char(char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalnum(u) != 0 || c == '_' || u >= 0x80;
}

// Words after which a single digit 1 to 5 is one of the deck's point labels ("vértice 1",
// "pontos 4 e 5", "edge 1-2"), not a number.
constexpr const char* kLabelWords[] = {"vértice", "vértices", "vertex", "vertices", "ponto", "pontos",
                                       "point", "points", "aresta", "arestas", "edge", "edges"};
constexpr const char* kLabelJoiners[] = {"e", "and", "a", "to", "ou", "or"};

// Every number written in `literal_text` (the text without its placeholders) must be a deck name,
// a point label, or lie inside an occurrence of a claim's text. Returns an error reason or "".
std::string check_numbers(const std::string& literal_text, const std::vector<Claim>& claims) {
    std::vector<std::pair<std::size_t, std::size_t>> covered;  // [begin, end) of claim texts and code spans
    // A code span `...` quotes code (a listing's literal 0.0 or 1.0f): its digits are code, not numbers.
    for (std::size_t open = literal_text.find('`'); open != std::string::npos;) {
        const std::size_t close = literal_text.find('`', open + 1);
        if (close == std::string::npos) return "a code span \"`\" is never closed";
        covered.emplace_back(open, close + 1);
        open = literal_text.find('`', close + 1);
    }
    for (const Claim& c : claims) {
        if (c.text.empty()) continue;
        for (std::size_t at = literal_text.find(c.text); at != std::string::npos; at = literal_text.find(c.text, at + 1)) {
            covered.emplace_back(at, at + c.text.size());
        }
    }
    bool label_context = false;
    for (std::size_t i = 0; i < literal_text.size();) {
        if (!word_char(literal_text[i])) {
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < literal_text.size() && word_char(literal_text[end])) ++end;
        const std::string word = literal_text.substr(i, end - i);
        const bool has_digit = std::any_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; });
        const bool label = label_context && word.size() == 1 && word[0] >= '1' && word[0] <= '5';
        if (has_digit && !label) {
            const bool name = std::any_of(std::begin(kNamesWithDigits), std::end(kNamesWithDigits),
                                          [&](const char* n) { return word == n; }) ||
                              find_quantity(word) != nullptr;  // a quantity's name (q4, rgba8) in prose
            const bool claimed = std::any_of(covered.begin(), covered.end(),
                                             [&](const auto& r) { return r.first <= i && end <= r.second; });
            if (!name && !claimed) {
                return "the number \"" + word +
                       "\" is typed by hand: use a placeholder, or list it in a claim of this step (\"text\": \"" +
                       word + "\")";
            }
        }
        std::string lower = word;
        for (char& c : lower)
            if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');  // "Vértices" at the start of a sentence
        const bool label_word = std::any_of(std::begin(kLabelWords), std::end(kLabelWords),
                                            [&](const char* w) { return lower == w; });
        const bool joiner = std::any_of(std::begin(kLabelJoiners), std::end(kLabelJoiners),
                                        [&](const char* w) { return word == w; });
        label_context = label_word || label || (label_context && joiner);
        i = end;
    }
    return "";
}

// Validates one text of a step: placeholders parse, exist for this step, numbers are covered.
void check_text(const std::string& text, const Node& where, const LessonStep& step) {
    std::vector<Piece> pieces;
    if (std::string reason = split_text(text, &pieces); !reason.empty()) where.fail(reason);
    std::string literal_text;
    for (const Piece& p : pieces) {
        if (!p.is_placeholder) {
            literal_text += p.literal;
            continue;
        }
        literal_text += ' ';
        if (std::string reason = check_available(p.placeholder, step); !reason.empty()) {
            where.fail("placeholder " + p.source + ": " + reason);
        }
    }
    if (std::string reason = check_numbers(literal_text, step.claims); !reason.empty()) where.fail(reason);
}

// --- Scenes ---------------------------------------------------------------------------------------

bool within(const fs::path& folder, const fs::path& p) {
    auto f = folder.begin();
    auto q = p.begin();
    for (; f != folder.end(); ++f) {
        if (f->empty()) continue;
        if (q == p.end() || *f != *q) return false;
        ++q;
    }
    return true;
}

Scene read_scene_ref(const Node& n, const fs::path& base_dir) {
    if (n.value().is_object()) {
        // An inline scene: the scene reader reads it; its places are put under this pointer.
        Result<Scene> r = parse_scene(n.value().dump(), n.file(), base_dir);
        if (!r) {
            InputError e = r.error();
            e.file = n.file();
            e.place = n.pointer() + (e.place.rfind('/', 0) == 0 ? e.place : std::string());
            throw Failure{std::move(e)};
        }
        return std::move(r).value();
    }
    if (!n.value().is_string()) n.fail("expected a scene: a path to a scene file or a scene object, got " + describe(n.value()));
    const std::string text = n.value().get<std::string>();
    if (text.empty()) n.fail("expected a path to a scene file, got an empty string");
    const fs::path p(text);
    if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) {
        n.fail("the scene path " + json_text(text) + " is absolute; it must be relative to the lesson's folder");
    }
    for (const fs::path& part : p) {
        if (part == "..") n.fail("the scene path " + json_text(text) + " contains \"..\"; it must stay inside the lesson's folder");
    }
    const fs::path full = base_dir / p;
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(base_dir, ec);
    const fs::path resolved = fs::weakly_canonical(full, ec);
    if (!ec && !within(folder, resolved)) {
        n.fail("the scene path " + json_text(text) + " resolves outside the lesson's folder (a symbolic link?)");
    }
    Result<Scene> r = load_scene(full);
    if (!r) {
        InputError e = r.error();
        e.reason += " (the scene of " + n.file() + n.pointer() + ")";
        throw Failure{std::move(e)};
    }
    return std::move(r).value();
}

// --- Steps ----------------------------------------------------------------------------------------

ShadingOverride read_shading_override(const Node& n, bool with_method = false) {
    const Fields f = with_method ? Fields(n, {"method", "flat_vertex", "interpolation", "lighting", "polygon_fill", "local_viewer", "normalize"})
                                 : Fields(n, {"flat_vertex", "interpolation", "lighting", "polygon_fill", "local_viewer", "normalize"});
    ShadingOverride o;
    if (auto v = f.get("flat_vertex")) o.flat_vertex = read_enum(*v, parse_flat_vertex, {"last", "first", "centroid"});
    if (auto v = f.get("interpolation")) o.interpolation = read_enum(*v, parse_interpolation, {"perspective", "screen-linear"});
    if (auto v = f.get("lighting")) {
        o.lighting = read_enum(*v, parse_lighting_form, {"fixed-function", "deck-shader", "deck-shader-clamped", "phong-reflection"});
    }
    if (auto v = f.get("polygon_fill")) o.polygon_fill = read_enum(*v, parse_polygon_fill, {"fan", "scanline"});
    if (auto v = f.get("local_viewer")) o.local_viewer = read_bool(*v);
    if (auto v = f.get("normalize")) o.normalize = read_bool(*v);
    return o;
}

Method read_method(const Node& n) {
    return read_enum(n, parse_method, {"flat", "gouraud", "phong", "color"});
}

void read_point(const Node& n, const Viewport& vp, int* x, int* y) {
    if (!n.value().is_array() || n.value().size() != 2) n.fail("expected a pixel [x, y], got " + describe(n.value()));
    *x = int(read_integer(n.element(0), vp.x, vp.x + vp.width - 1));
    *y = int(read_integer(n.element(1), vp.y, vp.y + vp.height - 1));
}

Focus read_focus(const Node& n, const Scene& scene) {
    const Fields keys(n, {"polygon", "scanline", "pixel", "profile"});
    const Viewport& vp = scene.viewport;
    Focus f;
    const int kinds = int(keys.has("scanline")) + int(keys.has("pixel")) + int(keys.has("profile")) +
                      int(keys.has("polygon") && !keys.has("scanline"));
    if (kinds > 1) n.fail("show one thing: \"polygon\", \"scanline\" (optionally with \"polygon\"), \"pixel\" or \"profile\"");
    if (auto v = keys.get("polygon")) {
        const long long count = static_cast<long long>(scene.mesh.polygons.size());
        if (count == 0) v->fail("the scene's mesh has no polygon");
        f.polygon = std::uint32_t(read_integer(*v, 0, count - 1));
        f.kind = FocusKind::polygon;
    }
    if (auto v = keys.get("scanline")) {
        f.kind = FocusKind::scanline;
        f.y = int(read_integer(*v, vp.y, vp.y + vp.height - 1));
    }
    if (auto v = keys.get("pixel")) {
        f.kind = FocusKind::pixel;
        read_point(*v, vp, &f.x, &f.y);
    }
    if (auto v = keys.get("profile")) {
        f.kind = FocusKind::profile;
        const Fields line(*v, {"from", "to"});
        read_point(line.required("from", "the line's first pixel [x, y]"), vp, &f.x, &f.y);
        read_point(line.required("to", "the line's last pixel [x, y]"), vp, &f.x1, &f.y1);
        if (f.x == f.x1 && f.y == f.y1) v->fail("a profile needs two different end pixels");
    }
    return f;
}

Panels read_panels(const Node& n) {
    if (!n.value().is_array()) n.fail("expected an array of panel names, got " + describe(n.value()));
    Panels p{false, false, false, false, false};
    for (std::size_t i = 0; i < n.value().size(); ++i) {
        const Node e = n.element(i);
        const std::string name = read_string(e);
        bool* slot = name == "stage" ? &p.stage
                     : name == "inspector" ? &p.inspector
                     : name == "compare" ? &p.compare
                     : name == "profile" ? &p.profile
                     : name == "lesson" ? &p.lesson
                     : nullptr;
        if (slot == nullptr) e.fail("expected one of \"stage\", \"inspector\", \"compare\", \"profile\", \"lesson\", got " + json_text(name));
        if (*slot) e.fail("the panel " + json_text(name) + " is listed twice");
        *slot = true;
    }
    return p;
}

// "figures": a list of figure kind names, each once (issue 13).
std::vector<FigureKind> read_figures(const Node& n) {
    if (!n.value().is_array()) n.fail("expected an array of figure names, got " + describe(n.value()));
    std::vector<FigureKind> out;
    for (std::size_t i = 0; i < n.value().size(); ++i) {
        const Node e = n.element(i);
        const std::string name = read_string(e);
        FigureKind k;
        if (!parse_figure_kind(name, &k))
            e.fail("expected one of \"stage\", \"wireframe\", \"vectors\", \"profile\", \"compare\", \"mach-ramp\", "
                   "\"mach-staircase\", got " + json_text(name));
        if (std::find(out.begin(), out.end(), k) != out.end()) e.fail("the figure " + json_text(name) + " is listed twice");
        out.push_back(k);
    }
    return out;
}

bool parse_claim_quantity(const std::string& s, ClaimQuantity* out) {
    static const std::pair<const char*, ClaimQuantity> kNames[] = {
        {"triangles", ClaimQuantity::triangles},
        {"polygons", ClaimQuantity::polygons},
        {"gaussian_size", ClaimQuantity::gaussian_size},
        {"viewport", ClaimQuantity::viewport},
        {"shininess", ClaimQuantity::shininess},
        {"material_diffuse", ClaimQuantity::material_diffuse},
        {"material_specular", ClaimQuantity::material_specular},
        {"light_position_world", ClaimQuantity::light_position_world},
        {"rgba8", ClaimQuantity::rgba8},
        {"gl_version", ClaimQuantity::gl_version},
    };
    for (const auto& [name, q] : kNames) {
        if (s == name) {
            *out = q;
            return true;
        }
    }
    return false;
}

Claim read_claim(const Node& n, const Viewport& vp) {
    const Fields f(n, {"quantity", "value", "at", "feature", "text"});
    Claim c;
    c.place = n.pointer();
    c.quantity = read_enum(f.required("quantity", "what is claimed"), parse_claim_quantity,
                           {"triangles", "polygons", "gaussian_size", "viewport", "shininess", "material_diffuse",
                            "material_specular", "light_position_world", "rgba8", "gl_version"});
    const Node value = f.required("value", "the claimed value");
    auto numbers = [&](std::size_t lo, std::size_t hi, bool integer, long long min, long long max, const char* what) {
        if (!value.value().is_array() || value.value().size() < lo || value.value().size() > hi) {
            value.fail(std::string("expected ") + what + ", got " + describe(value.value()));
        }
        for (std::size_t i = 0; i < value.value().size(); ++i) {
            c.value.push_back(integer ? double(read_integer(value.element(i), min, max)) : read_number(value.element(i)));
        }
    };
    switch (c.quantity) {
        case ClaimQuantity::triangles:
        case ClaimQuantity::polygons:
        case ClaimQuantity::gaussian_size: c.value.push_back(double(read_integer(value, 0, 1LL << 40))); break;
        case ClaimQuantity::shininess: c.value.push_back(read_number(value)); break;
        case ClaimQuantity::viewport: numbers(2, 2, true, 1, 16384, "[width, height]"); break;
        case ClaimQuantity::material_diffuse:
        case ClaimQuantity::material_specular:
        case ClaimQuantity::light_position_world: numbers(4, 4, false, 0, 0, "an array of 4 numbers"); break;
        case ClaimQuantity::rgba8: numbers(3, 4, true, 0, 255, "[r, g, b] or [r, g, b, a], each in [0, 255]"); break;
        case ClaimQuantity::gl_version: numbers(2, 2, true, 0, 9, "[major, minor]"); break;
    }
    if (auto v = f.get("feature")) {
        if (c.quantity != ClaimQuantity::gl_version) v->fail("only a \"gl_version\" claim takes \"feature\"");
        c.feature = read_string(*v);
        if (!gl_feature_version(c.feature)) {
            std::string known;
            for (const GlFeatureVersion& g : gl_feature_versions()) known += (known.empty() ? "" : ", ") + json_text(g.feature);
            v->fail("unknown feature " + json_text(c.feature) + " (known: " + known + ")");
        }
    }
    if (c.quantity == ClaimQuantity::rgba8) {
        read_point(f.required("at", "the pixel [x, y] whose colour is claimed"), vp, &c.at_x, &c.at_y);
    } else if (f.has("at")) {
        n.member("at").fail("only an \"rgba8\" claim takes \"at\"");
    }
    if (auto t = f.get("text")) {
        c.text = read_string(*t);
        if (c.text.empty()) t->fail("expected the literal as it appears in the text, got an empty string");
    }
    return c;
}

Question read_question(const Node& n) {
    const Fields f(n, {"prompt", "answer"});
    return Question{read_local_text(f.required("prompt", "the question, {\"pt\", \"en\"}"), kMaxLessonTextBytes),
                    read_local_text(f.required("answer", "the answer, {\"pt\", \"en\"}"), kMaxLessonTextBytes)};
}

// "exercise": {"id", "prompt", "answer", "tolerance", "hints", "vary"} (lessons/README.md, "Exercises").
ExerciseSpec read_exercise(const Node& n, const LessonStep& step, const Scene& scene) {
    const Fields f(n, {"id", "prompt", "answer", "tolerance", "hints", "vary"});
    ExerciseSpec e;
    e.place = n.pointer();
    const Node id = f.required("id", "the exercise's id, [a-z0-9-]+ (its key in the saved progress)");
    e.id = read_string(id);
    const bool id_ok = !e.id.empty() && e.id.size() <= 64 &&
                       std::all_of(e.id.begin(), e.id.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
    if (!id_ok) id.fail("expected an id of 1 to 64 characters a-z, 0-9 and -, got " + json_text(e.id));
    e.prompt = read_local_text(f.required("prompt", "the question, {\"pt\", \"en\"}"), kMaxLessonTextBytes);
    const Node answer = f.required("answer", "the quantity the student types, e.g. \"Ip.r\"");
    e.answer = read_string(answer);
    if (std::string reason = exercise_answer_problem(e.answer); !reason.empty()) answer.fail(reason);
    // The answer's quantities must be available at this step (its focus and method).
    for (const std::string& needed : exercise_answer_needs(e.answer)) {
        Placeholder p;
        if (std::string reason = parse_placeholder(needed, &p); !reason.empty()) answer.fail(reason);
        if (std::string reason = check_available(p, step); !reason.empty()) answer.fail("\"" + e.answer + "\": " + reason);
    }
    if (auto v = f.get("tolerance")) {
        const double tol = read_number(*v);
        if (!(tol >= 0.0 && tol <= 1000.0)) v->fail("expected a tolerance in [0, 1000]");
        e.tolerance = tol;
    }
    if (auto v = f.get("hints")) {
        if (!v->value().is_array()) v->fail("expected an array of hints, got " + describe(v->value()));
        const std::size_t max = exercise_has_formula(e.answer) ? kMaxExerciseHints - 1 : kMaxExerciseHints;
        if (v->value().size() > max) {
            v->fail("at most " + std::to_string(max) + " hints" +
                    (max < kMaxExerciseHints ? " (the core adds the formula with the numbers as the last one)" : ""));
        }
        for (std::size_t i = 0; i < v->value().size(); ++i) e.hints.push_back(read_local_text(v->element(i), kMaxLessonTextBytes));
    }
    if (auto v = f.get("vary")) {
        const Fields vary(*v, {"pixels", "rows"});
        if (auto px = vary.get("pixels")) {
            if (step.show.kind != FocusKind::pixel) px->fail("\"pixels\" varies a step that shows a pixel");
            if (!px->value().is_array() || px->value().empty() || px->value().size() > kMaxExerciseVariants) {
                px->fail("expected 1 to " + std::to_string(kMaxExerciseVariants) + " pixels [x, y]");
            }
            for (std::size_t i = 0; i < px->value().size(); ++i) {
                std::array<int, 2> p{};
                read_point(px->element(i), scene.viewport, &p[0], &p[1]);
                e.pixels.push_back(p);
            }
        }
        if (auto rows = vary.get("rows")) {
            if (step.show.kind != FocusKind::scanline) rows->fail("\"rows\" varies a step that shows a scanline");
            if (!rows->value().is_array() || rows->value().empty() || rows->value().size() > kMaxExerciseVariants) {
                rows->fail("expected 1 to " + std::to_string(kMaxExerciseVariants) + " rows");
            }
            for (std::size_t i = 0; i < rows->value().size(); ++i) {
                e.rows.push_back(int(read_integer(rows->element(i), scene.viewport.y, scene.viewport.y + scene.viewport.height - 1)));
            }
        }
    }
    return e;
}

Scene apply_override(Scene s, Method method, const ShadingOverride& o) {
    s.shading.method = method;
    if (o.flat_vertex) s.shading.flat_vertex = *o.flat_vertex;
    if (o.interpolation) s.shading.interpolation = *o.interpolation;
    if (o.lighting) s.shading.lighting = *o.lighting;
    if (o.polygon_fill) s.shading.polygon_fill = *o.polygon_fill;
    if (o.local_viewer) s.light_model.local_viewer = *o.local_viewer;
    if (o.normalize) s.normalize = *o.normalize;
    return s;
}

Scene apply_step(const Scene& base, const LessonStep& step) { return apply_override(base, step.method, step.shading); }

LessonStep read_step(const Node& n, Lesson* lesson, std::map<std::string, std::size_t>* scene_paths, const fs::path& base_dir) {
    const Fields f(n, {"title", "text", "method", "shading", "scene", "show", "panels", "compare", "claims", "questions", "exercise", "figures"});
    LessonStep step;
    step.place = n.pointer();
    step.title = read_local_text(f.required("title", "the step's title, {\"pt\", \"en\"}"), kMaxLessonTitleBytes);
    const Node text = f.required("text", "the step's narrative, {\"pt\", \"en\"}");
    step.text = read_local_text(text, kMaxLessonTextBytes);
    step.method = read_method(f.required("method", "\"flat\", \"gouraud\", \"phong\" or \"color\""));
    if (auto v = f.get("shading")) step.shading = read_shading_override(*v);
    if (auto v = f.get("scene")) {
        const std::string key = v->value().is_string() ? v->value().get<std::string>() : std::string();
        if (!key.empty() && scene_paths->count(key)) {
            step.scene = scene_paths->at(key);
        } else {
            lesson->scenes.push_back(read_scene_ref(*v, base_dir));
            step.scene = lesson->scenes.size() - 1;
            if (!key.empty()) (*scene_paths)[key] = step.scene;
        }
    }
    const Scene& scene = lesson->scenes[step.scene];
    if (auto v = f.get("show")) step.show = read_focus(*v, scene);
    if (auto v = f.get("panels")) step.panels = read_panels(*v);
    if (auto v = f.get("figures")) step.figures = read_figures(*v);
    if (step.show.kind == FocusKind::profile && !step.panels.profile) {
        n.fail_at("panels", "a step that shows a profile line must list the \"profile\" panel");
    }
    if (auto v = f.get("compare")) {
        const Fields compare(*v, {"method", "flat_vertex", "interpolation", "lighting", "polygon_fill", "local_viewer", "normalize"});
        step.compare_method = read_method(compare.required("method", "the method shown next to the step's"));
        // The compare side's own shading (the deck's Gouraud figure is fixed function with an
        // infinite viewer even when the step's Phong uses the shader): the same keys as "shading".
        step.compare_shading = read_shading_override(*v, true);
        if (!step.panels.compare && f.has("panels")) n.fail_at("panels", "\"compare\" is given: list the \"compare\" panel");
        step.panels.compare = true;
    }
    if (auto v = f.get("claims")) {
        if (!v->value().is_array()) v->fail("expected an array of claims, got " + describe(v->value()));
        if (v->value().size() > kMaxStepClaims) v->fail("more than " + std::to_string(kMaxStepClaims) + " claims in one step");
        for (std::size_t i = 0; i < v->value().size(); ++i) step.claims.push_back(read_claim(v->element(i), scene.viewport));
    }
    if (auto v = f.get("questions")) {
        if (!v->value().is_array()) v->fail("expected an array of questions, got " + describe(v->value()));
        if (v->value().size() > kMaxStepQuestions) v->fail("more than " + std::to_string(kMaxStepQuestions) + " questions in one step");
        for (std::size_t i = 0; i < v->value().size(); ++i) step.questions.push_back(read_question(v->element(i)));
    }

    if (auto v = f.get("exercise")) step.exercise = read_exercise(*v, step, scene);

    // Every text of the step: placeholders this step can fill, no number typed by hand.
    auto check_local = [&](const LocalText& t, const Node& where) {
        check_text(t.pt, where.member("pt"), step);
        check_text(t.en, where.member("en"), step);
    };
    check_local(step.title, n.member("title"));
    check_local(step.text, text);
    if (step.exercise) {
        const Node e = n.member("exercise");
        check_local(step.exercise->prompt, e.member("prompt"));
        for (std::size_t i = 0; i < step.exercise->hints.size(); ++i) check_local(step.exercise->hints[i], e.member("hints").element(i));
    }
    for (std::size_t i = 0; i < step.questions.size(); ++i) {
        const Node q = n.member("questions").element(i);
        check_local(step.questions[i].prompt, q.member("prompt"));
        check_local(step.questions[i].answer, q.member("answer"));
    }
    // A claim's text must be in the step's words.
    for (std::size_t i = 0; i < step.claims.size(); ++i) {
        const Claim& c = step.claims[i];
        if (c.text.empty()) continue;
        bool found = step.text.pt.find(c.text) != std::string::npos || step.text.en.find(c.text) != std::string::npos ||
                     step.title.pt.find(c.text) != std::string::npos || step.title.en.find(c.text) != std::string::npos;
        for (const Question& q : step.questions) {
            for (const LocalText* t : {&q.prompt, &q.answer})
                found = found || t->pt.find(c.text) != std::string::npos || t->en.find(c.text) != std::string::npos;
        }
        if (!found) {
            n.member("claims").element(i).member("text").fail(
                "the claim's text " + json_text(c.text) + " does not appear in the step's texts");
        }
    }
    return step;
}

Lesson read_lesson(const json& root, const std::string& file, const fs::path& base_dir) {
    const Context ctx{file, base_dir, {}};
    const Node n(root, "", ctx);
    const Fields f(n, {"format", "title", "summary", "slides", "scene", "steps"});
    const Node format = f.required("format", "\"shadestep-lesson\"");
    if (read_string(format) != "shadestep-lesson") format.fail("expected \"shadestep-lesson\", got " + describe(format.value()));
    Lesson lesson;
    lesson.file = file;
    lesson.title = read_local_text(f.required("title", "the lesson's title, {\"pt\", \"en\"}"), kMaxLessonTitleBytes);
    if (auto v = f.get("summary")) lesson.summary = read_local_text(*v, kMaxLessonTextBytes);
    // The lesson's own title and summary: no step, so no placeholder and no claim to cover a number.
    for (const char* key : {"title", "summary"}) {
        if (!f.has(key)) continue;
        for (const char* lang : {"pt", "en"}) {
            const Node where = n.member(key).member(lang);
            const std::string& t = where.value().get_ref<const std::string&>();
            std::vector<Piece> pieces;
            if (std::string reason = split_text(t, &pieces); !reason.empty()) where.fail(reason);
            std::string literal_text;
            for (const Piece& p : pieces) {
                if (p.is_placeholder) where.fail("placeholder " + p.source + ": the lesson's " + key + " takes no placeholders");
                literal_text += p.literal;
            }
            if (std::string reason = check_numbers(literal_text, {}); !reason.empty()) where.fail(reason);
        }
    }
    if (auto v = f.get("slides")) {
        if (!v->value().is_array() || v->value().size() > 16) v->fail("expected an array of the lecture's slide titles");
        for (std::size_t i = 0; i < v->value().size(); ++i) {
            const Node e = v->element(i);
            const std::string title = read_string(e);
            const auto& known = deck_slide_titles();
            if (std::find(known.begin(), known.end(), title) == known.end()) {
                std::string list;
                for (const std::string& k : known) list += (list.empty() ? "" : ", ") + json_text(k);
                e.fail("not a slide title of the lecture: " + json_text(title) + " (titles: " + list + ")");
            }
            lesson.slides.push_back(title);
        }
    }
    const Node scene = f.required("scene", "a scene file path or an inline scene object");
    std::map<std::string, std::size_t> scene_paths;
    lesson.scenes.push_back(read_scene_ref(scene, base_dir));
    if (scene.value().is_string()) scene_paths[scene.value().get<std::string>()] = 0;
    const Node steps = f.required("steps", "the ordered list of steps");
    if (!steps.value().is_array() || steps.value().empty()) steps.fail("expected a non-empty array of steps, got " + describe(steps.value()));
    if (steps.value().size() > kMaxLessonSteps) {
        steps.fail("the lesson has " + std::to_string(steps.value().size()) + " steps; the limit is " +
                   std::to_string(kMaxLessonSteps));
    }
    for (std::size_t i = 0; i < steps.value().size(); ++i) {
        lesson.steps.push_back(read_step(steps.element(i), &lesson, &scene_paths, base_dir));
        const LessonStep& added = lesson.steps.back();
        if (!added.exercise) continue;
        for (std::size_t k = 0; k + 1 < lesson.steps.size(); ++k) {
            if (lesson.steps[k].exercise && lesson.steps[k].exercise->id == added.exercise->id) {
                steps.element(i).member("exercise").member("id").fail("the exercise id " + json_text(added.exercise->id) +
                                                                       " is already used at " + lesson.steps[k].place);
            }
        }
    }
    return lesson;
}

// --- Filling placeholders -------------------------------------------------------------------------

struct Value {
    Type type = Type::real;
    std::array<double, 4> v{};
};

Value real(double d) { return Value{Type::real, {d, 0, 0, 0}}; }
Value integer(long long i) { return Value{Type::integer, {double(i), 0, 0, 0}}; }
Value vec3(const glm::vec3& a) { return Value{Type::vec3, {a.x, a.y, a.z, 0}}; }
Value color(const glm::vec4& a) { return Value{Type::color, {a.r, a.g, a.b, a.a}}; }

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

// The focus found in a recording (its values re-derived from the recording once).
struct Located {
    std::optional<PolygonTrace> polygon;
    std::uint32_t polygon_index = 0;
    std::vector<WindowVertex> vertices;  // the polygon's
    std::optional<ScanlineTrace> scanline;
    std::optional<PixelTrace> pixel;
};

// Returns an error reason or "".
std::string locate(const LessonStep& step, const Recording& rec, Located* out) {
    const Focus& f = step.show;
    auto take_polygon = [&](std::uint32_t i) {
        out->polygon = rec.polygon(i);
        out->polygon_index = i;
        out->vertices = rec.polygon_vertices(i);
    };
    switch (f.kind) {
        case FocusKind::none:
        case FocusKind::profile: return "";
        case FocusKind::polygon: {
            for (std::uint32_t i = 0; i < rec.polygon_count(); ++i) {
                if (rec.source_polygon(i) == *f.polygon) {
                    take_polygon(i);
                    return "";
                }
            }
            return "polygon " + std::to_string(*f.polygon) + " is not in the recording";
        }
        case FocusKind::scanline: {
            for (std::uint32_t i = 0; i < rec.scanline_count(); ++i) {
                const ScanlineSpan s = rec.scanline_span(i);
                if (s.y != f.y) continue;
                if (f.polygon && rec.source_polygon(s.polygon) != *f.polygon) continue;
                take_polygon(s.polygon);
                out->scanline = rec.scanline(i, out->vertices);
                return "";
            }
            return "no polygon crosses scanline " + std::to_string(f.y) +
                   (f.polygon ? " (polygon " + std::to_string(*f.polygon) + ")" : std::string());
        }
        case FocusKind::pixel: {
            const std::vector<std::size_t> steps = rec.steps_at_pixel(f.x, f.y);
            if (steps.empty()) return "no polygon covers pixel (" + std::to_string(f.x) + ", " + std::to_string(f.y) + ")";
            // The visible fragment: the last one that passed the depth test (else the last one).
            std::uint32_t chosen = rec.step(steps.back()).index;
            for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
                const std::uint32_t p = rec.step(*it).index;
                if (rec.pixels[p].depth_passed) {
                    chosen = p;
                    break;
                }
            }
            out->pixel = explain_pixel(rec, chosen);
            take_polygon(out->pixel->polygon);
            out->scanline = rec.scanline(out->pixel->scanline, out->vertices);
            return "";
        }
    }
    return "";
}

// Returns an error reason or "" and sets *out.
std::string resolve(const Placeholder& p, const LessonStep& step, const Scene& scene, const Recording& rec,
                    const Located& at, Value* out) {
    const std::string name = p.quantity->name;
    const Light* light0 = scene.lights.empty() ? nullptr : &scene.lights[0];
    switch (p.quantity->level) {
        case Level::scene: {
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
        case Level::polygon: {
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
        case Level::scanline: {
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
        case Level::pixel: {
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
        case Level::lighting: {
            const std::string site = effective_site(p, step);
            Illumination ill;
            if (site == "p") {
                if (!at.pixel || !at.pixel->lit_here) return "the model is not evaluated at this pixel";
                ill = at.pixel->lighting;
            } else if (site == "flat") {
                if (!at.polygon) return "no polygon in focus";
                ill = explain_flat(rec, at.polygon_index);
            } else {
                if (!at.polygon) return "no polygon in focus";
                const int label = site[0] - '0';
                const std::vector<WindowVertex>& vs = at.vertices;
                std::uint32_t k = 0;
                while (k < vs.size() && vs[k].label != label) ++k;
                if (k == vs.size() || !explain_vertex(rec, at.polygon_index, k, &ill)) {
                    return "the polygon has no vertex " + site + " (clipped or culled)";
                }
            }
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
    }
    return "";
}

}  // namespace

// --- Public API -----------------------------------------------------------------------------------

const char* to_string(ClaimQuantity q) {
    switch (q) {
        case ClaimQuantity::triangles: return "triangles";
        case ClaimQuantity::polygons: return "polygons";
        case ClaimQuantity::gaussian_size: return "gaussian_size";
        case ClaimQuantity::viewport: return "viewport";
        case ClaimQuantity::shininess: return "shininess";
        case ClaimQuantity::material_diffuse: return "material_diffuse";
        case ClaimQuantity::material_specular: return "material_specular";
        case ClaimQuantity::light_position_world: return "light_position_world";
        case ClaimQuantity::rgba8: return "rgba8";
        case ClaimQuantity::gl_version: return "gl_version";
    }
    return "";
}

Result<Lesson> parse_lesson(const std::string& text, const std::string& file, const fs::path& base_dir) {
    try {
        if (text.size() > kMaxLessonFileBytes) {
            return InputError{file, "", "the lesson is " + std::to_string(text.size()) + " bytes; the limit is " +
                                            std::to_string(kMaxLessonFileBytes)};
        }
        const json root = strict_json::parse(text, file);
        return read_lesson(root, file, base_dir);
    } catch (Failure& f) {
        return std::move(f.error);
    } catch (const std::exception& e) {
        return InputError{file, "", std::string("unexpected error while reading the lesson: ") + e.what()};
    }
}

Result<Lesson> load_lesson(const fs::path& path) {
    const std::string file = path.string();
    Result<std::string> text =
        strict_json::read_text_file(path, "lesson", kMaxLessonFileBytes, std::to_string(kMaxLessonFileBytes) + " bytes");
    if (!text) return text.error();
    const fs::path folder = path.parent_path();
    return parse_lesson(*text, file, folder.empty() ? fs::path(".") : folder);
}

Scene step_scene(const Lesson& lesson, std::size_t step) {
    const LessonStep& s = lesson.steps.at(step);
    return apply_step(lesson.scenes.at(s.scene), s);
}

std::optional<Scene> compare_scene(const Lesson& lesson, std::size_t step) {
    const LessonStep& s = lesson.steps.at(step);
    if (!s.compare_method) return std::nullopt;
    // The step's scene with its own overrides, then the compare side's.
    return apply_override(apply_step(lesson.scenes.at(s.scene), s), *s.compare_method, s.compare_shading);
}

TraceFilter step_filter(const Lesson& lesson, std::size_t step) { return focus_filter(lesson.steps.at(step).show); }

TraceFilter focus_filter(const Focus& f) {
    TraceFilter filter;
    switch (f.kind) {
        case FocusKind::none:
        case FocusKind::profile: filter.polygon = 0xFFFFFFFFu; break;  // no polygon has this index: record nothing
        case FocusKind::polygon: filter.polygon = f.polygon; break;
        case FocusKind::scanline:
            filter.row = f.y;
            filter.polygon = f.polygon;
            break;
        case FocusKind::pixel:
            filter.row = f.y;
            filter.column = f.x;
            break;
    }
    return filter;
}

Result<StepRender> render_step(const Lesson& lesson, std::size_t step) {
    StepRender out{step_scene(lesson, step), {}};
    Result<Traced> traced = render_traced(out.scene, step_filter(lesson, step));
    if (!traced) {
        InputError e = traced.error();
        e.file = lesson.file;
        e.place = lesson.steps.at(step).place;
        return e;
    }
    out.traced = std::move(traced).value();
    return out;
}

namespace {

// render_text for a step (possibly a copy whose focus is an exercise's variant).
Result<std::string> fill_text(const std::string& file, const LessonStep& step, const std::string& text, Language lang,
                              const Scene& scene, const Recording& recording, const std::string& where) {
    const std::string place = step.place + where;
    std::vector<Piece> pieces;
    if (std::string reason = split_text(text, &pieces); !reason.empty()) return InputError{file, place, reason};
    Located at;
    bool located = false;
    std::string out;
    for (const Piece& piece : pieces) {
        if (!piece.is_placeholder) {
            out += piece.literal;
            continue;
        }
        const Placeholder& p = piece.placeholder;
        if (std::string reason = check_available(p, step); !reason.empty()) {
            return InputError{file, place, "placeholder " + piece.source + ": " + reason};
        }
        if (!located && p.quantity->level != Level::scene) {
            if (std::string reason = locate(step, recording, &at); !reason.empty()) {
                return InputError{file, place, "placeholder " + piece.source + ": " + reason};
            }
            located = true;
        }
        Value v;
        if (std::string reason = resolve(p, step, scene, recording, at, &v); !reason.empty()) {
            return InputError{file, place, "placeholder " + piece.source + ": " + reason};
        }
        out += format_value(v, p.component, p.decimals, lang);
    }
    return out;
}

LessonStep focused_copy(const LessonStep& step, const Focus& focus) {
    LessonStep s;
    s.method = step.method;
    s.shading = step.shading;
    s.scene = step.scene;
    s.show = focus;
    s.place = step.place;
    return s;
}

}  // namespace

Result<std::string> render_text(const Lesson& lesson, std::size_t step, const std::string& text, Language lang,
                                const Scene& scene, const Recording& recording, const std::string& where) {
    return fill_text(lesson.file, lesson.steps.at(step), text, lang, scene, recording, where);
}

Result<std::string> render_text_at(const Lesson& lesson, std::size_t step, const Focus& focus, const std::string& text,
                                   Language lang, const Scene& scene, const Recording& recording, const std::string& where) {
    return fill_text(lesson.file, focused_copy(lesson.steps.at(step), focus), text, lang, scene, recording, where);
}

Result<double> placeholder_value(const Lesson& lesson, std::size_t step_index, const Focus& focus, const std::string& expr,
                                 const Scene& scene, const Recording& recording) {
    const LessonStep step = focused_copy(lesson.steps.at(step_index), focus);
    Placeholder p;
    if (std::string reason = parse_placeholder(expr, &p); !reason.empty()) return InputError{lesson.file, step.place, reason};
    if (std::string reason = check_available(p, step); !reason.empty()) return InputError{lesson.file, step.place, reason};
    Located at;
    if (p.quantity->level != Level::scene) {
        if (std::string reason = locate(step, recording, &at); !reason.empty()) return InputError{lesson.file, step.place, reason};
    }
    Value v;
    if (std::string reason = resolve(p, step, scene, recording, at, &v); !reason.empty()) {
        return InputError{lesson.file, step.place, reason};
    }
    const bool whole_vector = p.component < 0 && v.type != Type::real && v.type != Type::integer;
    if (whole_vector) return InputError{lesson.file, step.place, "\"" + expr + "\" is not one number (name a component)"};
    return v.v[std::size_t(std::max(p.component, 0))];
}

Result<std::string> render_text(const Lesson& lesson, std::size_t step, Language lang, const StepRender& render) {
    const LessonStep& s = lesson.steps.at(step);
    return render_text(lesson, step, s.text.in(lang), lang, render.scene, render.traced.recording,
                       lang == Language::pt ? "/text/pt" : "/text/en");
}

std::vector<InputError> check_claims(const Lesson& lesson, std::size_t step, const Scene& scene, const Framebuffer& image) {
    std::vector<InputError> failures;
    for (const Claim& c : lesson.steps.at(step).claims) {
        std::vector<double> actual;
        double tolerance = 0.0;
        switch (c.quantity) {
            case ClaimQuantity::triangles: actual = {double(scene.mesh.triangle_count())}; break;
            case ClaimQuantity::polygons: actual = {double(scene.mesh.polygons.size())}; break;
            case ClaimQuantity::gaussian_size: {
                // An n x n grid of cells: (n+1)^2 drawn points and 2 n^2 triangles.
                const double n = c.value[0];
                const bool grid = double(scene.mesh.positions.size()) == (n + 1) * (n + 1) &&
                                  double(scene.mesh.triangle_count()) == 2 * n * n;
                actual = {grid ? n : -1.0};
                break;
            }
            case ClaimQuantity::viewport: actual = {double(scene.viewport.width), double(scene.viewport.height)}; break;
            case ClaimQuantity::shininess: actual = {double(scene.material.shininess)}; break;
            case ClaimQuantity::material_diffuse:
            case ClaimQuantity::material_specular: {
                const glm::vec4 m = c.quantity == ClaimQuantity::material_diffuse ? scene.material.diffuse : scene.material.specular;
                actual = {m.r, m.g, m.b, m.a};
                tolerance = 1e-6;
                break;
            }
            case ClaimQuantity::light_position_world: {
                // glLightfv multiplies the position by the modelview current at the call.
                if (scene.lights.empty()) {
                    failures.push_back(InputError{lesson.file, c.place, "the claim does not hold: the scene has no light"});
                    continue;
                }
                const glm::vec4 world(float(c.value[0]), float(c.value[1]), float(c.value[2]), float(c.value[3]));
                const glm::vec4 eye = scene.camera.modelview() * world;
                const glm::vec4 stored = scene.lights[0].position;
                const bool same = glm::length(eye - stored) <= 1e-5f;
                actual = same ? c.value : std::vector<double>{stored.x, stored.y, stored.z, stored.w};
                break;
            }
            case ClaimQuantity::gl_version: {
                const std::optional<GlFeatureVersion> g = gl_feature_version(c.feature);
                actual = {double(g->major), double(g->minor)};
                break;
            }
            case ClaimQuantity::rgba8: {
                const Rgba8 px = image.at(c.at_x, c.at_y);
                actual = {double(px.r), double(px.g), double(px.b), double(px.a)};
                actual.resize(c.value.size());
                break;
            }
        }
        bool holds = actual.size() == c.value.size();
        for (std::size_t i = 0; holds && i < actual.size(); ++i) holds = std::fabs(actual[i] - c.value[i]) <= tolerance;
        if (!holds) {
            auto list = [](const std::vector<double>& v) {
                std::string s = v.size() == 1 ? "" : "[";
                for (std::size_t i = 0; i < v.size(); ++i) {
                    char b[32];
                    std::snprintf(b, sizeof b, "%.9g", v[i]);
                    s += (i ? ", " : "") + std::string(b);
                }
                return s + (v.size() == 1 ? "" : "]");
            };
            std::string got = c.quantity == ClaimQuantity::gaussian_size ? "the mesh is not that grid (" +
                                  std::to_string(scene.mesh.triangle_count()) + " triangles)" : list(actual);
            failures.push_back(InputError{lesson.file, c.place,
                                          std::string("the claim does not hold: ") + to_string(c.quantity) + " is " + got +
                                              ", the lesson says " + list(c.value)});
        }
    }
    return failures;
}

const std::vector<GlFeatureVersion>& gl_feature_versions() {
    // The OpenGL version each feature a lesson names appeared in (the OpenGL specifications' own
    // version histories). "" is the version shadestep reproduces (GL-FACTS.md: OpenGL 2.1).
    static const std::vector<GlFeatureVersion> kTable = {
        {"", 2, 1},                   // the fixed-function pipeline and GLSL 1.20 that shadestep computes
        {"GLSL", 2, 0},               // OpenGL 2.0 added the OpenGL Shading Language (the lecture: "Incluída na versão 2.0")
        {"glProvokingVertex", 3, 2},  // ARB_provoking_vertex, core in OpenGL 3.2
    };
    return kTable;
}

std::optional<GlFeatureVersion> gl_feature_version(const std::string& feature) {
    for (const GlFeatureVersion& g : gl_feature_versions())
        if (g.feature == feature) return g;
    return std::nullopt;
}

const std::vector<std::string>& deck_slide_titles() {
    // The distinct slide titles of the lecture (SCC0250, "Métodos para Rendering de Superfície"),
    // without the italics; the program slides are all titled "Rendering de Superfície".
    static const std::vector<std::string> kTitles = {
        "Introdução",
        "Métodos de Rendering de Superfície",
        "Rendering de Superfície: Flat shading",
        "Rendering de Superfície: Gouraud shading",
        "Rendering de Superfície: Phong shading",
        "Funções de Rendering de Superfície",
        "Rendering de Superfície",
        "OpenGL Shading Language",
        "Vertex Shader (Phong Shading)",
        "Fragment Shader (Phong Shading)",
        "Usando Shaders",
        "Carregando Shaders",
        "Lendo Arquivo de Shading",
        "Phong Shader GLSL",
        "Shaders",
        "Resultado",
    };
    return kTitles;
}

std::string format_number(double value, int decimals, Language lang) { return number(value, decimals, lang); }

std::vector<std::string> placeholder_names() {
    std::vector<std::string> out;
    for (const QuantityInfo& q : kQuantities) out.emplace_back(q.name);
    return out;
}

}  // namespace shadestep
