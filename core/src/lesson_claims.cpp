// The lesson engine's claims: at load, that every number a text writes is a placeholder or
// covered by a claim of its step (check_numbers, check_text); at run time, that each claim holds
// for the step's render (check_claims), and the OpenGL versions a gl_version claim names.
#include "shadestep/lesson.hpp"

#include "lesson_internal.hpp"

#include <glm/geometric.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace shadestep {

namespace lesson_detail {

namespace {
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

}  // namespace

// Every number written in `literal_text` (the text without its placeholders) must be a deck name,
// a point label, or lie inside an occurrence of a claim's text. True, or why not (reason only).
Result<bool> check_numbers(const std::string& literal_text, const std::vector<Claim>& claims) {
    std::vector<std::pair<std::size_t, std::size_t>> covered;  // [begin, end) of claim texts and code spans
    // A code span `...` quotes code (a listing's literal 0.0 or 1.0f): its digits are code, not numbers.
    for (std::size_t open = literal_text.find('`'); open != std::string::npos;) {
        const std::size_t close = literal_text.find('`', open + 1);
        if (close == std::string::npos) return reason_only("a code span \"`\" is never closed");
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
                return reason_only("the number \"" + word +
                                   "\" is typed by hand: use a placeholder, or list it in a claim of this step (\"text\": \"" +
                                   word + "\")");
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
    return true;
}

// Validates one text of a step: placeholders parse, exist for this step, numbers are covered.
void check_text(const std::string& text, const strict_json::Node& where, const LessonStep& step) {
    const Result<std::vector<Piece>> pieces = split_text(text);
    if (!pieces) where.fail(pieces.error().reason);
    std::string literal_text;
    for (const Piece& p : *pieces) {
        if (!p.is_placeholder) {
            literal_text += p.literal;
            continue;
        }
        literal_text += ' ';
        if (const Result<bool> available = check_available(p.placeholder, step); !available) {
            where.fail("placeholder " + p.source + ": " + available.error().reason);
        }
    }
    if (const Result<bool> numbers = check_numbers(literal_text, step.claims); !numbers) where.fail(numbers.error().reason);
}

}  // namespace lesson_detail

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
        case ClaimQuantity::model_scale: return "model_scale";
    }
    return "";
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
            case ClaimQuantity::model_scale:
                actual = {scene.model.scale.x, scene.model.scale.y, scene.model.scale.z};
                break;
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

}  // namespace shadestep
