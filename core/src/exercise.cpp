// Exercises: the answer kinds, their formulas with the numbers substituted, the values of known
// mistakes, the seed's variant, and the check of a typed answer.
//
//   1. Answer kinds        parse "Ip.r", "N.L@1"... into a kind, a component and a site
//   2. Values at the focus  every number comes from the recording through placeholder_value
//   3. Formulas, mistakes   per kind: the expected value's formula, the mistakes it can tell
//   4. What an answer hides  its vocabulary name and site; vocabulary::gives_away does the rest
//   5. Seed and variant     seed 0 = the step's focus; else a hash of (seed, id) picks one
//   6. Checking             parse_answer ("0,726" = "0.726"), verdict and message
#include "shadestep/exercise.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace shadestep {

namespace {

// --- 1. Answer kinds -------------------------------------------------------------------------------

enum class Kind { edge_I, edge_N, Ip, Np, weight, NL, NHns, rgba8, x_begin, x_last };

struct Answer {
    Kind kind = Kind::Ip;
    std::string base;   // "I4", "Ip", "w4", "N.L", "rgba8", "x_begin"...
    char component = 0; // 'r', 'g', 'b' / 'x', 'y', 'z'; 0 when none
    std::string site;   // "@1", "@p"... or "" (the step's default site)
};

int component_index(char c) {
    switch (c) {
        case 'r': case 'x': return 0;
        case 'g': case 'y': return 1;
        case 'b': case 'z': return 2;
        default: return -1;
    }
}

// Parses an answer expression, or why it is not one an exercise can ask for (reason only).
Result<Answer> read_answer(const std::string& answer) {
    Answer out;
    std::string rest = answer;
    if (const std::size_t at = rest.find('@'); at != std::string::npos) {
        out.site = rest.substr(at);
        rest.resize(at);
    }
    static const char* kSupported =
        " (an exercise asks for I4.c, I5.c, Ip.c, N4.c, N5.c, Np.c, w4, w5, N.L, N.H^ns, rgba8.c, x_begin or x_last)";
    auto with_component = [&](const char* letters) -> Result<bool> {
        const std::size_t dot = rest.rfind('.');
        if (dot == std::string::npos || dot + 2 != rest.size() || std::string(letters).find(rest[dot + 1]) == std::string::npos) {
            return reason_only("\"" + answer + "\": name one component (" + std::string(letters).substr(0, 1) + ", " +
                               std::string(letters).substr(1, 1) + " or " + std::string(letters).substr(2, 1) + "), e.g. \"" +
                               rest.substr(0, dot) + "." + letters[0] + "\"");
        }
        out.component = rest[dot + 1];
        out.base = rest.substr(0, dot);
        return true;
    };
    if (rest == "N.L" || rest == "N.H^ns") {
        out.kind = rest == "N.L" ? Kind::NL : Kind::NHns;
        out.base = rest;
    } else if (rest == "w4" || rest == "w5") {
        out.kind = Kind::weight;
        out.base = rest;
    } else if (rest == "x_begin" || rest == "x_last") {
        out.kind = rest == "x_begin" ? Kind::x_begin : Kind::x_last;
        out.base = rest;
    } else {
        const std::string head = rest.substr(0, rest.find('.'));
        if (head == "I4" || head == "I5" || head == "Ip" || head == "rgba8") {
            if (const Result<bool> named = with_component("rgb"); !named) return named.error();
            out.kind = head == "Ip" ? Kind::Ip : head == "rgba8" ? Kind::rgba8 : Kind::edge_I;
        } else if (head == "N4" || head == "N5" || head == "Np") {
            if (const Result<bool> named = with_component("xyz"); !named) return named.error();
            out.kind = head == "Np" ? Kind::Np : Kind::edge_N;
        } else {
            return reason_only("\"" + answer + "\" is not an exercise answer" + kSupported);
        }
    }
    const bool lighting = out.kind == Kind::NL || out.kind == Kind::NHns;
    if (!out.site.empty() && !lighting) return reason_only("\"" + answer + "\": only N.L and N.H^ns take a site");
    return out;
}

std::string comp(const Answer& a) { return a.component ? std::string(".") + a.component : std::string(); }

// --- 2. Values at the focus ------------------------------------------------------------------------

struct At {
    const Lesson& lesson;
    std::size_t step;
    const Focus& focus;
    const Scene& scene;
    const Recording& recording;
    Result<double> operator()(const std::string& expr) const {
        return placeholder_value(lesson, step, focus, expr, scene, recording);
    }
};

// A number as the lessons print it: `decimals` places, the decimal comma in Portuguese.
std::string num(double d, int decimals, Language lang) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, d);
    std::string s = buffer;
    if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
    if (lang == Language::pt) std::replace(s.begin(), s.end(), '.', ',');
    if (!s.empty() && s[0] == '-') s.replace(0, 1, "−");  // a true minus sign (U+2212)
    return s;
}

const char* pick(Language lang, const char* pt, const char* en) { return lang == Language::pt ? pt : en; }

// --- 3. Formulas and mistakes ----------------------------------------------------------------------

struct Worked {
    double expected = 0;
    std::string formula;  // "" when the kind has none
    std::vector<std::pair<ExerciseMistake, double>> mistakes;
};

// Every kind reads its inputs through `at`; a failed read is an error (the focus does not hold it).
#define SHADESTEP_READ(var, expr)              \
    double var = 0;                            \
    {                                          \
        Result<double> r_ = at(expr);          \
        if (!r_) return r_.error();            \
        var = *r_;                             \
    }

// Points 4 and 5: I4 (or N4) from the edge's two ends, the deck's edge weights.
Result<Worked> work_edge(const Answer& a, const At& at, Language lang) {
    Worked w;
    const std::string c = comp(a);
    auto n3 = [&](double d) { return num(d, 3, lang); };
    // The deck: I4 = (y4 - y2)/(y1 - y2) I1 + (y1 - y4)/(y1 - y2) I2, 1 the edge's top end, 2 its bottom.
    const std::string p = a.base.substr(1);  // "4" or "5"
    const std::string v = a.base.substr(0, 1);  // "I" or "N"
    SHADESTEP_READ(value, a.base + c);
    SHADESTEP_READ(top, "top" + p);
    SHADESTEP_READ(bottom, "bottom" + p);
    SHADESTEP_READ(w_top, "w" + p + "_top");
    SHADESTEP_READ(w_bottom, "w" + p + "_bottom");
    const std::string t = std::to_string(int(top)), b = std::to_string(int(bottom));
    SHADESTEP_READ(v_top, v + t + c);
    SHADESTEP_READ(v_bottom, v + b + c);
    w.expected = value;
    w.formula = a.base + c + " = (y" + p + " − y" + b + ")/(y" + t + " − y" + b + ") · " + v + t + c + " + (y" + t +
                " − y" + p + ")/(y" + t + " − y" + b + ") · " + v + b + c + " = " + n3(w_top) + " · " + n3(v_top) +
                " + " + n3(w_bottom) + " · " + n3(v_bottom) + " = ?";
    w.mistakes.push_back({ExerciseMistake::swapped_weights, w_bottom * v_top + w_top * v_bottom});
    return w;
}

// Gouraud's pixel p: Ip = w4 I4 + w5 I5.
Result<Worked> work_pixel_I(const Answer& a, const At& at, Language lang) {
    Worked w;
    const std::string c = comp(a);
    auto n3 = [&](double d) { return num(d, 3, lang); };
    SHADESTEP_READ(value, "Ip" + c);
    SHADESTEP_READ(w4, "w4");
    SHADESTEP_READ(w5, "w5");
    SHADESTEP_READ(i4, "I4" + c);
    SHADESTEP_READ(i5, "I5" + c);
    w.expected = value;
    w.formula = "Ip" + c + " = (x5 − xp)/(x5 − x4) · I4" + c + " + (xp − x4)/(x5 − x4) · I5" + c + " = " + n3(w4) +
                " · " + n3(i4) + " + " + n3(w5) + " · " + n3(i5) + " = ?";
    w.mistakes.push_back({ExerciseMistake::swapped_weights, w5 * i4 + w4 * i5});
    return w;
}

// Phong's pixel p: Np = normalize(w4 N4 + w5 N5).
Result<Worked> work_pixel_N(const Answer& a, const At& at, Language lang) {
    Worked w;
    const std::string c = comp(a);
    auto n3 = [&](double d) { return num(d, 3, lang); };
    SHADESTEP_READ(value, "Np" + c);
    SHADESTEP_READ(raw, "Np_raw" + c);
    SHADESTEP_READ(w4, "w4");
    SHADESTEP_READ(w5, "w5");
    glm::dvec3 n4(0.0), n5(0.0);
    for (int k = 0; k < 3; ++k) {
        const std::string xyz(1, "xyz"[k]);
        SHADESTEP_READ(a4, "N4." + xyz);
        SHADESTEP_READ(a5, "N5." + xyz);
        n4[k] = a4;
        n5[k] = a5;
    }
    const int k = component_index(a.component);
    const glm::dvec3 sum = w4 * n4 + w5 * n5;
    const glm::dvec3 swapped = w5 * n4 + w4 * n5;
    w.expected = value;
    w.formula = "Np = normalize(w4 · N4 + w5 · N5); w4 · N4" + c + " + w5 · N5" + c + " = " + n3(w4) + " · " +
                n3(n4[k]) + " + " + n3(w5) + " · " + n3(n5[k]) + " = " + n3(raw) + pick(lang, "; comprimento ", "; length ") +
                n3(glm::length(sum)) + "; Np" + c + " = " + n3(raw) + " / " + n3(glm::length(sum)) + " = ?";
    w.mistakes.push_back({ExerciseMistake::not_renormalized, raw});
    if (glm::length(swapped) > 0) w.mistakes.push_back({ExerciseMistake::swapped_weights, glm::normalize(swapped)[k]});
    return w;
}

// The span weights w4 = (x5 - xp)/(x5 - x4) and w5 = (xp - x4)/(x5 - x4).
Result<Worked> work_weight(const Answer& a, const At& at, Language lang) {
    Worked w;
    auto n3 = [&](double d) { return num(d, 3, lang); };
    SHADESTEP_READ(value, a.base);
    SHADESTEP_READ(x4, "x4");
    SHADESTEP_READ(x5, "x5");
    SHADESTEP_READ(xp, "xp");
    SHADESTEP_READ(other, a.base == "w4" ? "w5" : "w4");
    w.expected = value;
    if (a.base == "w4") {
        w.formula = "w4 = (x5 − xp)/(x5 − x4) = (" + n3(x5) + " − " + n3(xp) + ")/(" + n3(x5) + " − " + n3(x4) + ") = ?";
    } else {
        w.formula = "w5 = (xp − x4)/(x5 − x4) = (" + n3(xp) + " − " + n3(x4) + ")/(" + n3(x5) + " − " + n3(x4) + ") = ?";
    }
    w.mistakes.push_back({ExerciseMistake::other_weight, other});
    return w;
}

// The diffuse term's N.L.
Result<Worked> work_n_dot_l(const Answer& a, const At& at, Language lang) {
    Worked w;
    auto n3 = [&](double d) { return num(d, 3, lang); };
    SHADESTEP_READ(value, "N.L" + a.site);
    std::array<double, 3> n{}, l{};
    for (int k = 0; k < 3; ++k) {
        const std::string xyz(1, "xyz"[k]);
        SHADESTEP_READ(nk, "N." + xyz + a.site);
        SHADESTEP_READ(lk, "L." + xyz + a.site);
        n[std::size_t(k)] = nk;
        l[std::size_t(k)] = lk;
    }
    w.expected = value;
    w.formula = "N·L = Nx·Lx + Ny·Ly + Nz·Lz = " + n3(n[0]) + " · " + n3(l[0]) + " + " + n3(n[1]) + " · " + n3(l[1]) +
                " + " + n3(n[2]) + " · " + n3(l[2]) + " = ?";
    return w;
}

// The specular term's (N.H)^ns.
Result<Worked> work_specular_power(const Answer& a, const At& at, Language lang) {
    Worked w;
    SHADESTEP_READ(value, "N.H^ns" + a.site);
    SHADESTEP_READ(nh, "N.H" + a.site);
    SHADESTEP_READ(ns, "ns");
    w.expected = value;
    w.formula = "(N·H)^ns = " + num(nh, 4, lang) + "^" + num(ns, 0, lang) + " = ?";
    w.mistakes.push_back({ExerciseMistake::no_power, nh});
    w.mistakes.push_back({ExerciseMistake::times_ns, nh * ns});
    return w;
}

// The colour written: round(255 c).
Result<Worked> work_rgba8(const Answer& a, const At& at, Language lang) {
    Worked w;
    const std::string c = comp(a);
    SHADESTEP_READ(value, "rgba8" + c);
    SHADESTEP_READ(color, "color" + c);
    const double scaled = 255.0 * std::clamp(color, 0.0, 1.0);
    w.expected = value;
    w.formula = pick(lang, "rgba8", "rgba8") + c + " = round(255 · " + num(color, 4, lang) + ") = round(" +
                num(scaled, 2, lang) + ") = ?";
    w.mistakes.push_back({ExerciseMistake::truncated, std::floor(scaled)});
    w.mistakes.push_back({ExerciseMistake::times_256, std::floor(256.0 * std::clamp(color, 0.0, 1.0))});
    return w;
}

// The span's first covered column (x_begin) or its last (x_end - 1).
Result<Worked> work_span_column(const Answer& a, const At& at, Language lang) {
    Worked w;
    auto n3 = [&](double d) { return num(d, 3, lang); };
    const bool begin = a.kind == Kind::x_begin;
    SHADESTEP_READ(edge, begin ? "x4" : "x5");
    SHADESTEP_READ(end, begin ? "x_begin" : "x_end");
    w.expected = begin ? end : end - 1;
    if (begin) {
        w.formula = pick(lang, "o primeiro pixel desenhado é o primeiro cujo centro, x + 0,5, não fica à esquerda de x4: o menor inteiro x com x ≥ x4 − 0,5 = ",
                         "the first pixel drawn is the first whose centre, x + 0.5, is not left of x4: the least whole x with x ≥ x4 − 0.5 = ") +
                    n3(edge - 0.5) + pick(lang, "; x = ?", "; x = ?");
        w.mistakes.push_back({ExerciseMistake::off_by_one, w.expected - 1});
        w.mistakes.push_back({ExerciseMistake::off_by_one, w.expected + 1});
    } else {
        w.formula = pick(lang, "o último pixel desenhado é o último cujo centro, x + 0,5, fica à esquerda de x5: o maior inteiro x com x < x5 − 0,5 = ",
                         "the last pixel drawn is the last whose centre, x + 0.5, is left of x5: the greatest whole x with x < x5 − 0.5 = ") +
                    n3(edge - 0.5) + pick(lang, "; x = ?", "; x = ?");
        w.mistakes.push_back({ExerciseMistake::off_by_one, end});
    }
    return w;
}

// The expected value, the formula with the numbers, and the known mistakes of an answer.
Result<Worked> work(const Answer& a, const At& at, Language lang) {
    switch (a.kind) {
        case Kind::edge_I: return work_edge(a, at, lang);
        case Kind::edge_N: return work_edge(a, at, lang);
        case Kind::Ip: return work_pixel_I(a, at, lang);
        case Kind::Np: return work_pixel_N(a, at, lang);
        case Kind::weight: return work_weight(a, at, lang);
        case Kind::NL: return work_n_dot_l(a, at, lang);
        case Kind::NHns: return work_specular_power(a, at, lang);
        case Kind::rgba8: return work_rgba8(a, at, lang);
        case Kind::x_begin: return work_span_column(a, at, lang);
        case Kind::x_last: return work_span_column(a, at, lang);
    }
    return Worked{};
}

#undef SHADESTEP_READ

std::string mistake_message(ExerciseMistake m, const Answer& a, Language lang) {
    const bool pt = lang == Language::pt;
    switch (m) {
        case ExerciseMistake::none: return "";
        case ExerciseMistake::swapped_weights:
            if (a.kind == Kind::Ip || a.kind == Kind::Np) {
                return pt ? "Os pesos estão trocados: I4 (ou N4) é multiplicado por w4 = (x5 − xp)/(x5 − x4), a distância de p até o ponto 5, o outro extremo, dividida pelo comprimento do intervalo."
                          : "The weights are swapped: I4 (or N4) is multiplied by w4 = (x5 − xp)/(x5 − x4), the distance from p to point 5, the other end, divided by the span's length.";
            }
            return pt ? "Os pesos estão trocados: o vértice de cima da aresta é multiplicado pela distância vertical do ponto ao vértice de baixo dividida pela altura da aresta, (y4 − y2)/(y1 − y2), e não pela distância até ele mesmo."
                      : "The weights are swapped: the edge's top vertex is multiplied by the point's vertical distance to the bottom vertex divided by the edge's height, (y4 − y2)/(y1 − y2), not by the distance to itself.";
        case ExerciseMistake::not_renormalized:
            return pt ? "Faltou normalizar de novo: w4·N4 + w5·N5 tem comprimento menor que um; divida pelo comprimento."
                      : "You did not renormalize: w4·N4 + w5·N5 is shorter than one; divide by its length.";
        case ExerciseMistake::other_weight:
            return a.base == "w4" ? (pt ? "Esse é w5, o peso do ponto 5. w4 = (x5 − xp)/(x5 − x4): quanto mais perto do ponto 4, maior."
                                        : "That is w5, the weight of point 5. w4 = (x5 − xp)/(x5 − x4): the closer to point 4, the larger.")
                                  : (pt ? "Esse é w4, o peso do ponto 4. w5 = (xp − x4)/(x5 − x4): quanto mais perto do ponto 5, maior."
                                        : "That is w4, the weight of point 4. w5 = (xp − x4)/(x5 − x4): the closer to point 5, the larger.");
        case ExerciseMistake::no_power:
            return pt ? "Esse é N·H. Falta elevar à potência ns: (N·H)^ns." : "That is N·H. It still has to be raised to the power ns: (N·H)^ns.";
        case ExerciseMistake::times_ns:
            return pt ? "N·H foi multiplicado por ns; o termo é uma potência, (N·H)^ns." : "N·H was multiplied by ns; the term is a power, (N·H)^ns.";
        case ExerciseMistake::truncated:
            return pt ? "O valor foi truncado. O OpenGL arredonda para o inteiro mais próximo: round(255 · c)."
                      : "The value was truncated. OpenGL rounds to the nearest integer: round(255 · c).";
        case ExerciseMistake::times_256:
            return pt ? "O canal de oito bits vai de zero a 255: multiplique por 255, não por 256."
                      : "An eight-bit channel runs from zero to 255: multiply by 255, not by 256.";
        case ExerciseMistake::off_by_one:
            return a.kind == Kind::x_last
                       ? (pt ? "Um pixel a mais: esse é o primeiro pixel depois do intervalo (o seu centro já não fica à esquerda de x5); o último desenhado é o anterior."
                             : "One pixel too many: that is the first pixel after the span (its centre is no longer left of x5); the last one drawn is the one before.")
                       : (pt ? "Um pixel de diferença: um pixel entra quando o seu centro, x + 0,5, não fica à esquerda de x4."
                             : "Off by one pixel: a pixel is in when its centre, x + 0.5, is not left of x4.");
    }
    return "";
}

// --- 4. What an answer hides ------------------------------------------------------------------------

// The answer's vocabulary name and site ("p", "flat", "1".."3" for N.L and (N.H)^ns).
vocabulary::Placed answer_name(const Answer& a, const LessonStep& step, const Focus& focus) {
    using vocabulary::Name;
    vocabulary::Placed out;
    switch (a.kind) {
        case Kind::edge_I:
        case Kind::edge_N: out.name = vocabulary::find(a.base)->id; break;
        case Kind::Ip: out.name = Name::Ip; break;
        case Kind::Np: out.name = Name::Np; break;
        case Kind::weight: out.name = a.base == "w4" ? Name::w4 : Name::w5; break;
        case Kind::NL: out.name = Name::N_dot_L; break;
        case Kind::NHns: out.name = Name::N_dot_H_ns; break;
        case Kind::rgba8: out.name = Name::rgba8; break;
        case Kind::x_begin: out.name = Name::x_begin; break;
        case Kind::x_last: out.name = Name::x_end; break;
    }
    if (a.kind == Kind::NL || a.kind == Kind::NHns) {
        // The placeholders' default site (lesson_placeholders.cpp effective_site).
        if (!a.site.empty()) out.site = a.site.substr(1);
        else if (step.method == Method::phong && focus.kind == FocusKind::pixel) out.site = "p";
        else if (step.method == Method::flat) out.site = "flat";
    }
    return out;
}

// --- 5. Seed and variant ---------------------------------------------------------------------------

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finalizer
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

std::uint64_t hash_id(const std::string& id) {  // FNV-1a: the same on every platform
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (const char c : id) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001B3ull;
    return h;
}

}  // namespace

// --- Public API ------------------------------------------------------------------------------------

bool Concealment::hides(vocabulary::Name name, const std::string& site) const {
    for (const vocabulary::Placed& h : hidden)
        if (h.name == name && (h.site == site || h.site.empty() || site.empty())) return true;
    return false;
}

bool Concealment::at_pixel(int x, int y) const {
    if (!active()) return false;
    if (place.kind == FocusKind::pixel) return place.x == x && place.y == y;
    if (place.kind == FocusKind::scanline) return place.y == y;  // a pixel on the exercise's scanline
    return place.kind == FocusKind::polygon;
}

bool Concealment::at_row(int y) const {
    if (!active()) return false;
    if (place.kind == FocusKind::pixel || place.kind == FocusKind::scanline) return place.y == y;
    return place.kind == FocusKind::polygon;
}

bool Concealment::at(const Focus& f) const {
    switch (f.kind) {
        case FocusKind::pixel: return at_pixel(f.x, f.y);
        case FocusKind::scanline: return at_row(f.y);
        case FocusKind::polygon: return active() && place.kind == FocusKind::polygon && place.polygon == f.polygon;
        default: return false;
    }
}

Result<Concealment> exercise_concealment(const Lesson& lesson, std::size_t step, std::uint64_t seed) {
    const LessonStep& s = lesson.steps.at(step);
    if (!s.exercise) return Concealment{};
    const Result<Answer> a = read_answer(s.exercise->answer);
    if (!a) return InputError{lesson.file, s.exercise->place + "/answer", a.error().reason};
    Concealment out;
    out.place = exercise_focus(lesson, step, seed);
    const vocabulary::Placed answer = answer_name(*a, s, out.place);
    out.hidden = vocabulary::gives_away(answer.name, answer.site);
    return out;
}

Result<bool> check_exercise_answer(const std::string& answer) {
    const Result<Answer> a = read_answer(answer);
    if (!a) return a.error();
    return true;
}

std::vector<std::string> exercise_answer_needs(const std::string& answer) {
    const Result<Answer> read = read_answer(answer);
    if (!read) return {};
    const Answer& a = *read;
    const std::string c = comp(a);
    switch (a.kind) {
        case Kind::edge_I:
        case Kind::edge_N: return {a.base + c, "top" + a.base.substr(1), "w" + a.base.substr(1) + "_top", a.base.substr(0, 1) + "1" + c};
        case Kind::Ip: return {"Ip" + c, "w4", "I4" + c, "I5" + c};
        case Kind::Np: return {"Np" + c, "Np_raw" + c, "w4", "N4", "N5"};
        case Kind::weight: return {a.base, "x4", "x5", "xp"};
        case Kind::NL: return {"N.L" + a.site, "N" + a.site, "L" + a.site};
        case Kind::NHns: return {"N.H^ns" + a.site, "N.H" + a.site, "ns"};
        case Kind::rgba8: return {"rgba8" + c, "color" + c};
        case Kind::x_begin: return {"x_begin", "x4"};
        case Kind::x_last: return {"x_end", "x5"};
    }
    return {};
}

bool exercise_has_formula(const std::string& answer) { return check_exercise_answer(answer).ok(); }

double exercise_default_tolerance(const std::string& answer) {
    const Result<Answer> a = read_answer(answer);
    if (!a) return 0;
    switch (a->kind) {
        case Kind::rgba8:
        case Kind::x_begin:
        case Kind::x_last: return 0;  // integers: exact
        case Kind::NHns: return 0.005;  // a power amplifies the rounding of the printed N·H
        default: return 0.002;          // inputs printed with three decimals, a product or two
    }
}

const char* to_string(ExerciseMistake m) {
    switch (m) {
        case ExerciseMistake::none: return "none";
        case ExerciseMistake::swapped_weights: return "swapped_weights";
        case ExerciseMistake::not_renormalized: return "not_renormalized";
        case ExerciseMistake::other_weight: return "other_weight";
        case ExerciseMistake::no_power: return "no_power";
        case ExerciseMistake::times_ns: return "times_ns";
        case ExerciseMistake::truncated: return "truncated";
        case ExerciseMistake::times_256: return "times_256";
        case ExerciseMistake::off_by_one: return "off_by_one";
    }
    return "";
}

const char* to_string(Verdict v) {
    switch (v) {
        case Verdict::right: return "right";
        case Verdict::wrong: return "wrong";
        case Verdict::malformed: return "malformed";
    }
    return "";
}

std::size_t exercise_variant(const Lesson& lesson, std::size_t step, std::uint64_t seed) {
    const LessonStep& s = lesson.steps.at(step);
    if (!s.exercise || seed == 0) return 0;
    const std::size_t n = 1 + s.exercise->pixels.size() + s.exercise->rows.size();
    return std::size_t(mix(seed ^ hash_id(s.exercise->id)) % n);
}

Focus exercise_focus(const Lesson& lesson, std::size_t step, std::uint64_t seed) {
    const LessonStep& s = lesson.steps.at(step);
    Focus f = s.show;
    const std::size_t v = exercise_variant(lesson, step, seed);
    if (v == 0) return f;
    const ExerciseSpec& e = *s.exercise;
    if (!e.pixels.empty()) {
        f.x = e.pixels[v - 1][0];
        f.y = e.pixels[v - 1][1];
    } else {
        f.y = e.rows[v - 1];
    }
    return f;
}

Result<ExerciseInstance> make_exercise(const Lesson& lesson, std::size_t step, std::uint64_t seed, Language lang,
                                       const Scene& scene, const Recording& recording) {
    const LessonStep& s = lesson.steps.at(step);
    if (!s.exercise) return InputError{lesson.file, s.place, "the step has no exercise"};
    const ExerciseSpec& e = *s.exercise;
    ExerciseInstance out;
    out.id = e.id;
    out.key = std::filesystem::path(lesson.file).filename().string() + "#" + e.id;
    out.step = step;
    out.seed = seed;
    out.variant = exercise_variant(lesson, step, seed);
    out.focus = exercise_focus(lesson, step, seed);
    out.lang = lang;
    out.answer = e.answer;
    const Result<Answer> a = read_answer(e.answer);
    if (!a) return InputError{lesson.file, e.place + "/answer", a.error().reason};
    Result<Concealment> hidden = exercise_concealment(lesson, step, seed);
    if (!hidden) return hidden.error();
    out.concealment = std::move(*hidden);
    out.integer = a->kind == Kind::rgba8 || a->kind == Kind::x_begin || a->kind == Kind::x_last;
    out.tolerance = e.tolerance ? *e.tolerance : exercise_default_tolerance(e.answer);
    const std::string l = lang == Language::pt ? "/pt" : "/en";
    // The prompt and the hints give the inputs, never the answer: placeholders it hides print "?".
    Result<std::string> prompt =
        render_text_at(lesson, step, out.focus, e.prompt.in(lang), lang, scene, recording, "/exercise/prompt" + l, &out.concealment);
    if (!prompt) return prompt.error();
    out.prompt = *prompt;
    for (std::size_t i = 0; i < e.hints.size(); ++i) {
        Result<std::string> h = render_text_at(lesson, step, out.focus, e.hints[i].in(lang), lang, scene, recording,
                                               "/exercise/hints/" + std::to_string(i) + l, &out.concealment);
        if (!h) return h.error();
        out.hints.push_back(*h);
    }
    const At at{lesson, step, out.focus, scene, recording};
    Result<Worked> w = work(*a, at, lang);
    if (!w) return w.error();
    out.expected = w->expected;
    if (!std::isfinite(out.expected)) return InputError{lesson.file, e.place, "the expected value is not a finite number"};
    if (!w->formula.empty()) out.hints.push_back(w->formula);
    // Only mistakes that the tolerance can tell from the right answer.
    for (const auto& [m, value] : w->mistakes) {
        if (std::isfinite(value) && std::fabs(value - out.expected) > 2 * out.tolerance + 1e-9) out.mistakes.emplace_back(m, value);
    }
    return out;
}

Result<ExerciseInstance> make_exercise(const Lesson& lesson, std::size_t step, std::uint64_t seed, Language lang) {
    const Scene scene = step_scene(lesson, step);
    Result<Traced> traced = render_traced(scene, focus_filter(exercise_focus(lesson, step, seed)));
    if (!traced) {
        InputError err = traced.error();
        err.file = lesson.file;
        err.place = lesson.steps.at(step).place;
        return err;
    }
    return make_exercise(lesson, step, seed, lang, scene, traced->recording);
}

std::optional<double> parse_answer(std::string_view typed) {
    std::size_t i = 0, n = typed.size();
    auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (i < n && space(typed[i])) ++i;
    while (n > i && space(typed[n - 1])) --n;
    if (i == n) return std::nullopt;
    bool negative = false;
    if (typed[i] == '+' || typed[i] == '-') {
        negative = typed[i] == '-';
        ++i;
    } else if (typed.substr(i, 3) == "−") {  // the minus sign the hints print (U+2212)
        negative = true;
        i += 3;
    }
    // The digits as one integer and the number of decimals: 0,726 = 726 / 10^3, correctly rounded
    // (both exact in double), so "0,726" and "0.726" read as the literal 0.726 does.
    std::uint64_t mantissa = 0;
    int decimals = 0, digits = 0;
    bool mark = false;
    for (; i < n; ++i) {
        const char c = typed[i];
        if (c >= '0' && c <= '9') {
            if (++digits > 15) return std::nullopt;  // beyond any value an exercise asks for
            mantissa = mantissa * 10 + std::uint64_t(c - '0');
            if (mark) ++decimals;
        } else if ((c == '.' || c == ',') && !mark) {
            mark = true;
        } else {
            return std::nullopt;
        }
    }
    if (digits == 0) return std::nullopt;
    double scale = 1;
    for (int k = 0; k < decimals; ++k) scale *= 10;
    const double value = double(mantissa) / scale;
    return negative ? -value : value;
}

ExerciseCheck check_answer(const ExerciseInstance& ex, std::string_view typed) {
    const bool pt = ex.lang == Language::pt;
    ExerciseCheck out;
    const std::optional<double> v = parse_answer(typed);
    if (!v) {
        out.verdict = Verdict::malformed;
        out.message = pt ? "Não é um número. Escreva só o valor, com vírgula ou ponto decimal: 0,726 ou 0.726."
                         : "That is not a number. Type the value alone, with a decimal point or comma: 0.726 or 0,726.";
        return out;
    }
    out.typed = *v;
    const int decimals = ex.integer ? 0 : 3;
    if (std::fabs(*v - ex.expected) <= ex.tolerance + 1e-12) {
        out.verdict = Verdict::right;
        out.message = std::string(pt ? "Certo: " : "Right: ") + ex.answer + " = " + num(ex.expected, decimals, ex.lang) +
                      (ex.tolerance > 0 ? std::string(pt ? " (tolerância ±" : " (tolerance ±") + num(ex.tolerance, 3, ex.lang) + ")" : "") + ".";
        return out;
    }
    out.verdict = Verdict::wrong;
    const Result<Answer> read = read_answer(ex.answer);  // an instance's answer was read by make_exercise
    const Answer a = read ? *read : Answer{};
    const double slack = std::max(ex.tolerance, ex.integer ? 0.0 : 0.002);
    for (const auto& [m, value] : ex.mistakes) {
        if (std::fabs(*v - value) <= slack + 1e-12) {
            out.mistake = m;
            out.message = std::string(pt ? "Errado. " : "Wrong. ") + mistake_message(m, a, ex.lang);
            return out;
        }
    }
    out.message = pt ? "Errado. Confira as contas, ou peça uma dica." : "Wrong. Check your arithmetic, or ask for a hint.";
    return out;
}

}  // namespace shadestep
