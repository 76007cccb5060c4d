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
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <filesystem>

namespace shadestep {

namespace {

// --- 1. Answer kinds -------------------------------------------------------------------------------

enum class Kind { edge_I, edge_N, Ip, Np, weight, NL, NHns, rgba8, x_begin, x_last, vertex_I, vertex_N, slope, pixel_first, pixel_last,
                  statement };  // statement: one of the lesson's authored options ("choice")

bool is_pixel(Kind k) { return k == Kind::pixel_first || k == Kind::pixel_last; }
bool is_integer(Kind k) { return k == Kind::rgba8 || k == Kind::x_begin || k == Kind::x_last || is_pixel(k); }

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
        " (an exercise asks for I4.c, I5.c, Ip.c, N4.c, N5.c, Np.c, I1.c..I3.c, N1.c..N3.c, w4, w5, N.L, N.H^ns, rgba8.c, dIdx.c, "
        "x_begin, x_last, pixel:first or pixel:last)";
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
    } else if (rest == "choice") {
        out.kind = Kind::statement;
        out.base = rest;
    } else if (rest == "pixel:first" || rest == "pixel:last") {
        out.kind = rest == "pixel:first" ? Kind::pixel_first : Kind::pixel_last;
        out.base = rest;
    } else {
        const std::string head = rest.substr(0, rest.find('.'));
        const bool vertex = head.size() == 2 && head[1] >= '1' && head[1] <= '3';
        if (head == "I4" || head == "I5" || head == "Ip" || head == "rgba8" || head == "dIdx" || (vertex && head[0] == 'I')) {
            if (const Result<bool> named = with_component("rgb"); !named) return named.error();
            out.kind = head == "Ip" ? Kind::Ip : head == "rgba8" ? Kind::rgba8 : head == "dIdx" ? Kind::slope : vertex ? Kind::vertex_I : Kind::edge_I;
        } else if (head == "N4" || head == "N5" || head == "Np" || (vertex && head[0] == 'N')) {
            if (const Result<bool> named = with_component("xyz"); !named) return named.error();
            out.kind = head == "Np" ? Kind::Np : vertex ? Kind::vertex_N : Kind::edge_N;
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

// A vertex's value as the vertex stage made it: I1 (the model at vertex 1, Gouraud) or N1 (the
// eye-space normal: gl_NormalMatrix times the object's normal). No formula: the lesson's hints say how.
Result<Worked> work_vertex(const Answer& a, const At& at, Language) {
    Worked w;
    SHADESTEP_READ(value, a.base + comp(a));
    w.expected = value;
    if (a.kind == Kind::vertex_N) {
        // The lecture's warning: gl_ModelViewMatrix in place of gl_NormalMatrix. The object's
        // normal n = NM⁻¹ N, then the modelview's 3x3 applied to it (renormalized as the vertex
        // stage does). Under a rotation and translation only the two agree, and the mistake is
        // not told apart (make_exercise drops it).
        glm::dvec3 N(0.0);
        for (int k = 0; k < 3; ++k) {
            SHADESTEP_READ(nk, a.base + "." + std::string(1, "xyz"[k]));
            N[k] = nk;
        }
        const glm::dmat3 NM(at.recording.normal_matrix), MV(glm::mat3(at.recording.modelview));
        if (std::fabs(glm::determinant(NM)) > 1e-12) {
            glm::dvec3 wrong = MV * (glm::inverse(NM) * N);
            if (at.recording.normalize && at.recording.method != Method::phong && glm::length(wrong) > 0) wrong = glm::normalize(wrong);
            w.mistakes.push_back({ExerciseMistake::modelview_normal, wrong[component_index(a.component)]});
        }
    }
    return w;
}

// The span's slope, one channel: dI/dx = (I5 − I4)/(x5 − x4), what Gouraud adds per pixel along
// the scanline (the Mach bands are where it jumps from one polygon to the next).
Result<Worked> work_slope(const Answer& a, const At& at, Language lang) {
    Worked w;
    const std::string c = comp(a);
    auto n3 = [&](double d) { return num(d, 3, lang); };
    SHADESTEP_READ(i4, "I4" + c);
    SHADESTEP_READ(i5, "I5" + c);
    SHADESTEP_READ(x4, "x4");
    SHADESTEP_READ(x5, "x5");
    if (!(x5 > x4)) return reason_only("the span has no width (x5 = x4): no slope");
    w.expected = (i5 - i4) / (x5 - x4);
    w.formula = "dI/dx" + c + " = (I5" + c + " − I4" + c + ")/(x5 − x4) = (" + n3(i5) + " − " + n3(i4) + ")/(" + n3(x5) + " − " +
                n3(x4) + ") = ?";
    w.mistakes.push_back({ExerciseMistake::not_divided, i5 - i4});
    w.mistakes.push_back({ExerciseMistake::wrong_sign, (i4 - i5) / (x5 - x4)});
    return w;
}

// The pixel the student clicks: the span's first drawn pixel or its last, on the focus's row.
Result<Worked> work_pixel(const Answer& a, const At& at, Language lang) {
    Answer column = a;
    column.kind = a.kind == Kind::pixel_first ? Kind::x_begin : Kind::x_last;
    return work_span_column(column, at, lang);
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
        case Kind::vertex_I:
        case Kind::vertex_N: return work_vertex(a, at, lang);
        case Kind::slope: return work_slope(a, at, lang);
        case Kind::pixel_first:
        case Kind::pixel_last: return work_pixel(a, at, lang);
        case Kind::statement: return Worked{};  // the options are the lesson's (make_exercise)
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
        case ExerciseMistake::authored: return "";  // the option's own "why" (check_answer)
        case ExerciseMistake::modelview_normal:
            return pt ? "Essa é a normal transformada pela gl_ModelViewMatrix. A normal vai pela gl_NormalMatrix, a inversa transposta da modelview: sob uma escala não uniforme as duas diferem (com glScalef(2, 1, 1) o x da normal é dividido por dois, não multiplicado)."
                      : "That is the normal transformed by gl_ModelViewMatrix. The normal goes through gl_NormalMatrix, the modelview's inverse transpose: under a non-uniform scale the two differ (with glScalef(2, 1, 1) the normal's x is divided by two, not multiplied).";
        case ExerciseMistake::not_divided:
            return pt ? "Essa é a diferença I5 − I4 inteira; a inclinação é por pixel: divida pela largura do intervalo, x5 − x4."
                      : "That is the whole difference I5 − I4; the slope is per pixel: divide by the span's width, x5 − x4.";
        case ExerciseMistake::wrong_sign:
            return pt ? "O sinal está trocado: ao longo da scanline x cresce do ponto 4 para o ponto 5, e a inclinação é (I5 − I4)/(x5 − x4)."
                      : "The sign is wrong: along the scanline x grows from point 4 to point 5, and the slope is (I5 − I4)/(x5 − x4).";
        case ExerciseMistake::off_by_one:
            return a.kind == Kind::x_last || a.kind == Kind::pixel_last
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
        case Kind::pixel_first: out.name = Name::x_begin; break;
        case Kind::pixel_last: out.name = Name::x_end; break;
        case Kind::vertex_I: out.name = Name::vertex_I, out.site = a.base.substr(1); break;
        case Kind::vertex_N: out.name = Name::vertex_N, out.site = a.base.substr(1); break;
        case Kind::slope:
        case Kind::statement: out.name = Name::count; break;  // shown nowhere: nothing to hide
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

// A choice's options in the seed's order (Fisher-Yates, the same on every platform), lettered a, b, c...
void shuffle_options(std::vector<ExerciseInstance::Option>* options, std::uint64_t seed, const std::string& id) {
    std::uint64_t state = mix(seed ^ hash_id(id) ^ 0x636869636Full);  // "choic"
    for (std::size_t i = options->size(); i > 1; --i) {
        state = mix(state);
        std::swap((*options)[i - 1], (*options)[std::size_t(state % i)]);
    }
    for (std::size_t i = 0; i < options->size(); ++i) (*options)[i].letter = char('a' + i);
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
    if (answer.name != vocabulary::Name::count) out.hidden = vocabulary::gives_away(answer.name, answer.site);
    out.map = s.exercise->hides_map;
    out.history = s.exercise->hides_history;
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
        case Kind::pixel_first: return {"x_begin", "x4", "row"};
        case Kind::pixel_last: return {"x_end", "x5", "row"};
        case Kind::vertex_I:
        case Kind::vertex_N: return {a.base + c};
        case Kind::slope: return {"I4" + c, "I5" + c, "x4", "x5"};
        case Kind::statement: return {};
    }
    return {};
}

bool exercise_has_formula(const std::string& answer) {
    const Result<Answer> a = read_answer(answer);
    return a.ok() && a->kind != Kind::vertex_I && a->kind != Kind::vertex_N && a->kind != Kind::statement;
}

double exercise_default_tolerance(const std::string& answer) {
    const Result<Answer> a = read_answer(answer);
    if (!a) return 0;
    switch (a->kind) {
        case Kind::rgba8:
        case Kind::x_begin:
        case Kind::x_last:
        case Kind::pixel_first:
        case Kind::pixel_last:
        case Kind::statement: return 0;  // integers: exact
        case Kind::slope: return 0.0005;  // a difference of printed values over a few pixels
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
        case ExerciseMistake::not_divided: return "not_divided";
        case ExerciseMistake::modelview_normal: return "modelview_normal";
        case ExerciseMistake::authored: return "authored";
        case ExerciseMistake::wrong_sign: return "wrong_sign";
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
    out.integer = is_integer(a->kind);
    out.pixel = is_pixel(a->kind);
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
    out.pixel_y = out.focus.y;
    if (a->kind == Kind::statement) {
        // The lesson's statements, in the seed's order; the value of an option is its index in
        // the file, the expected value the right one's.
        for (std::size_t i = 0; i < e.options.size(); ++i) {
            ExerciseInstance::Option o;
            o.value = double(i);
            o.text = e.options[i].text.in(lang);
            if (e.options[i].right) out.expected = double(i);
            else o.mistake = ExerciseMistake::authored, o.why = e.options[i].why->in(lang);
            out.options.push_back(std::move(o));
        }
        out.integer = true;
        shuffle_options(&out.options, seed, e.id);
        return out;
    }
    if (e.choice) {
        // The right value and each distinguishable mistake, once each, in the seed's order.
        const auto option = [](double value, ExerciseMistake m) {
            ExerciseInstance::Option o;
            o.value = value;
            o.mistake = m;
            return o;
        };
        std::vector<ExerciseInstance::Option> options{option(out.expected, ExerciseMistake::none)};
        const double apart = std::max(2 * out.tolerance, out.integer ? 0.5 : 0.002);
        for (const std::pair<ExerciseMistake, double>& mistake : out.mistakes) {  // (no structured binding: clang 14 cannot capture one)
            const double value = mistake.second;
            const bool seen = std::any_of(options.begin(), options.end(), [&](const auto& o) { return std::fabs(o.value - value) <= apart; });
            if (!seen) options.push_back(option(value, mistake.first));
        }
        if (options.size() < 2)
            return InputError{lesson.file, e.place, "a choice needs at least one known mistake that this variant tells from the answer"};
        shuffle_options(&options, seed, e.id);
        out.options = std::move(options);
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

std::optional<std::array<int, 2>> parse_pixel_answer(std::string_view typed) {
    std::string t(typed);
    for (char& c : t)
        if (c == '(' || c == ')' || c == ',' || c == ';' || c == '\t') c = ' ';
    std::array<int, 2> out{};
    std::size_t i = 0;
    int count = 0;
    while (i < t.size()) {
        while (i < t.size() && t[i] == ' ') ++i;
        if (i == t.size()) break;
        const std::size_t start = i;
        bool negative = false;
        if (t[i] == '-') negative = true, ++i;
        long v = 0;
        int digits = 0;
        while (i < t.size() && t[i] >= '0' && t[i] <= '9' && digits < 6) v = v * 10 + (t[i] - '0'), ++i, ++digits;
        if (digits == 0 || (i < t.size() && t[i] != ' ') || count == 2 || (negative && i == start + 1)) return std::nullopt;
        out[std::size_t(count++)] = int(negative ? -v : v);
    }
    if (count != 2) return std::nullopt;
    return out;
}

std::string exercise_answer_label(const ExerciseInstance& ex) {
    const bool pt = ex.lang == Language::pt;
    const std::string& a = ex.answer;
    if (a == "x_begin") return pt ? "a primeira coluna desenhada" : "the first column drawn";
    if (a == "x_last") return pt ? "a última coluna desenhada" : "the last column drawn";
    if (a == "pixel:first") return pt ? "o primeiro pixel do intervalo" : "the span's first pixel";
    if (a == "pixel:last") return pt ? "o último pixel do intervalo" : "the span's last pixel";
    std::string out = a.substr(0, a.find('@'));
    if (out.rfind("dIdx", 0) == 0) out = "dI/dx" + out.substr(4);
    if (out.rfind("N.H^ns", 0) == 0) out = "(N·H)^ns";
    if (out == "N.L") out = "N·L";
    return out;
}

// Decimals that show an answer to its tolerance: 3, or more for a finer one (a slope: 0,0026).
int answer_decimals(const ExerciseInstance& ex) {
    if (ex.integer) return 0;
    if (ex.tolerance <= 0) return 3;
    return std::clamp(int(std::ceil(-std::log10(ex.tolerance) - 1e-9)), 3, 6);
}

std::string exercise_option_text(const ExerciseInstance& ex, const ExerciseInstance::Option& o) {
    return std::string(1, o.letter) + ") " + (o.text.empty() ? num(o.value, answer_decimals(ex), ex.lang) : o.text);
}

std::string exercise_answer_text(const ExerciseInstance& ex) {
    if (ex.pixel) return exercise_answer_label(ex) + " = (" + std::to_string(int(ex.expected)) + ", " + std::to_string(ex.pixel_y) + ")";
    if (ex.answer == "choice") {
        for (const ExerciseInstance::Option& o : ex.options)
            if (o.mistake == ExerciseMistake::none) return exercise_option_text(ex, o);
    }
    std::string out = exercise_answer_label(ex) + " = " + num(ex.expected, answer_decimals(ex), ex.lang);
    for (const ExerciseInstance::Option& o : ex.options)
        if (o.mistake == ExerciseMistake::none) out += " (" + exercise_option_text(ex, o) + ")";
    return out;
}

ExerciseCheck check_answer(const ExerciseInstance& ex, std::string_view typed) {
    const bool pt = ex.lang == Language::pt;
    ExerciseCheck out;
    const Result<Answer> read = read_answer(ex.answer);  // an instance's answer was read by make_exercise
    const Answer a = read ? *read : Answer{};
    const auto wrong = [&](ExerciseMistake m, const std::string& why = "") {
        out.verdict = Verdict::wrong;
        out.mistake = m;
        if (m == ExerciseMistake::authored) {
            out.message = std::string(pt ? "Errado. " : "Wrong. ") + why;
            return out;
        }
        out.message = m == ExerciseMistake::none
                          ? (pt ? "Errado. Confira as contas, ou peça uma dica." : "Wrong. Check your arithmetic, or ask for a hint.")
                          : std::string(pt ? "Errado. " : "Wrong. ") + mistake_message(m, a, ex.lang);
        return out;
    };
    if (ex.pixel) {  // a pixel, clicked or typed
        const std::optional<std::array<int, 2>> p = parse_pixel_answer(typed);
        if (!p) {
            out.verdict = Verdict::malformed;
            out.message = pt ? "Não é um pixel. Clique no pixel na tela, ou escreva x e y: 5, 4."
                             : "That is not a pixel. Click the pixel on the stage, or type x and y: 5, 4.";
            return out;
        }
        out.typed = (*p)[0];
        if ((*p)[0] == int(ex.expected) && (*p)[1] == ex.pixel_y) {
            out.verdict = Verdict::right;
            out.message = std::string(pt ? "Certo: " : "Right: ") + exercise_answer_text(ex) + ".";
            return out;
        }
        if ((*p)[1] != ex.pixel_y) {
            out.verdict = Verdict::wrong;
            out.message = pt ? "Errado: esse pixel não está na scanline do exercício (y = " + std::to_string(ex.pixel_y) + ")."
                             : "Wrong: that pixel is not on the exercise's scanline (y = " + std::to_string(ex.pixel_y) + ").";
            return out;
        }
        for (const auto& [m, value] : ex.mistakes)
            if (int(value) == (*p)[0]) return wrong(m);
        return wrong(ExerciseMistake::none);
    }
    std::optional<double> v = parse_answer(typed);
    if (!ex.options.empty()) {  // a choice: its letter (or its value)
        std::string_view t = typed;
        while (!t.empty() && (t.front() == ' ' || t.front() == '(')) t.remove_prefix(1);
        while (!t.empty() && (t.back() == ' ' || t.back() == ')')) t.remove_suffix(1);
        if (t.size() == 1) {
            const char letter = char(std::tolower(static_cast<unsigned char>(t[0])));
            for (const ExerciseInstance::Option& o : ex.options)
                if (o.letter == letter) v = o.value;
        }
    }
    if (!v) {
        out.verdict = Verdict::malformed;
        out.message = !ex.options.empty()
                          ? (pt ? "Escolha uma das opções: a letra (a, b, c...) ou o valor." : "Pick one of the options: its letter (a, b, c...) or its value.")
                          : (pt ? "Não é um número. Escreva só o valor, com vírgula ou ponto decimal: 0,726 ou 0.726."
                                : "That is not a number. Type the value alone, with a decimal point or comma: 0.726 or 0,726.");
        return out;
    }
    out.typed = *v;
    if (ex.answer == "choice") {  // a statement: only its letter answers
        const bool lettered = std::any_of(ex.options.begin(), ex.options.end(), [&](const auto& o) { return o.value == *v; }) &&
                              parse_answer(typed) == std::nullopt;
        if (!lettered) {
            out.verdict = Verdict::malformed;
            out.message = pt ? "Escolha uma das opções pela letra (a, b, c...)." : "Pick one of the options by its letter (a, b, c...).";
            return out;
        }
        for (const ExerciseInstance::Option& o : ex.options) {
            if (o.value != *v) continue;
            if (o.mistake == ExerciseMistake::none) {
                out.verdict = Verdict::right;
                out.message = std::string(pt ? "Certo: " : "Right: ") + exercise_option_text(ex, o);
                return out;
            }
            return wrong(ExerciseMistake::authored, o.why);
        }
    }
    if (std::fabs(*v - ex.expected) <= ex.tolerance + 1e-12) {
        out.verdict = Verdict::right;
        out.message = std::string(pt ? "Certo: " : "Right: ") + exercise_answer_text(ex) +
                      (ex.tolerance > 0 ? std::string(pt ? " (tolerância ±" : " (tolerance ±") + num(ex.tolerance, 3, ex.lang) + ")" : "") + ".";
        return out;
    }
    const double slack = std::max(ex.tolerance, ex.integer ? 0.0 : 0.002);
    for (const auto& [m, value] : ex.mistakes)
        if (std::fabs(*v - value) <= slack + 1e-12) return wrong(m);
    return wrong(ExerciseMistake::none);
}

}  // namespace shadestep
