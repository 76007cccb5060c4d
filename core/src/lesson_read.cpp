// The lesson reader: a lesson file (lessons/README.md) into a validated Lesson.
//
// Reading uses the scene reader's strict JSON (strict_json.hpp: the DOM built with every error
// at its place, the walker with allowed keys), then validates the DOM against the format in
// lessons/README.md. Every text is checked when the lesson loads (lesson_claims.cpp: check_text):
// its placeholders must name known quantities that the step's focus and method can provide, and
// every number written in it must be a placeholder or covered by one of the step's claims. Errors
// are thrown as strict_json::Failure inside this file and come back as InputError.
#include "shadestep/lesson.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/scene_io.hpp"

#include "lesson_internal.hpp"
#include "strict_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <map>
#include <string_view>
#include <utility>

namespace shadestep {

namespace fs = std::filesystem;

namespace {

using namespace lesson_detail;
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
                     : name == "maps" ? &p.maps
                     : nullptr;
        if (slot == nullptr)
            e.fail("expected one of \"stage\", \"inspector\", \"compare\", \"profile\", \"lesson\", \"maps\", got " + json_text(name));
        if (*slot) e.fail("the panel " + json_text(name) + " is listed twice");
        *slot = true;
    }
    return p;
}

// "figures": a list of figure kind names, each once.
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
        {"model_scale", ClaimQuantity::model_scale},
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
                            "material_specular", "light_position_world", "rgba8", "gl_version", "model_scale"});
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
        case ClaimQuantity::model_scale: numbers(3, 3, false, 0, 0, "[sx, sy, sz]"); break;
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

// "exercise": {"id", "prompt", "answer", "tolerance", "hints", "vary" or "fixed"} (lessons/README.md, "Exercises").
// "hides": what the step shows only once its exercise is answered (a prediction asked before the
// step's map or the pixel's history tells it): "map" (the step has one), "history" (a pixel step).
void read_exercise_hides(const Node& n, const LessonStep& step, ExerciseSpec* e) {
    if (!n.value().is_array() || n.value().empty()) n.fail("expected a non-empty array of \"map\", \"history\"");
    for (std::size_t i = 0; i < n.value().size(); ++i) {
        const Node h = n.element(i);
        const std::string name = read_string(h);
        bool* slot = name == "map" ? &e->hides_map : name == "history" ? &e->hides_history : nullptr;
        if (slot == nullptr) h.fail("expected \"map\" or \"history\", got " + json_text(name));
        if (*slot) h.fail(json_text(name) + " is listed twice");
        if (name == "map" && !step.map) h.fail("the step has no \"map\" to hide");
        if (name == "history" && step.show.kind != FocusKind::pixel) h.fail("a pixel's history is hidden on a step that shows a pixel");
        *slot = true;
    }
}

// "map": a term map's quantity (term_map.hpp's names), one the step's scene can have.
MapSpec read_step_map(const Node& n, const Scene& scene) {
    const Result<MapSpec> spec = parse_map_quantity(read_string(n));
    if (!spec) n.fail(spec.error().reason);
    if (lighting_quantity(spec->quantity) && spec->quantity != MapQuantity::kaIa && scene.lights.empty())
        n.fail("the scene has no light for " + json_text(map_quantity_name(*spec)));
    if (spec->quantity == MapQuantity::N_dot_H_ns && scene.shading.lighting == LightingForm::phong_reflection)
        n.fail("(N.H)^ns is not evaluated under lighting \"phong-reflection\"");
    return *spec;
}

ExerciseSpec read_exercise(const Node& n, const LessonStep& step, const Scene& scene) {
    const Fields f(n, {"id", "prompt", "answer", "tolerance", "hints", "vary", "fixed", "choice", "options", "hides"});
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
    if (const Result<bool> asked = check_exercise_answer(e.answer); !asked) answer.fail(asked.error().reason);
    // The answer's quantities must be available at this step (its focus and method).
    for (const std::string& needed : exercise_answer_needs(e.answer)) {
        const Result<Placeholder> p = parse_placeholder(needed);
        if (!p) answer.fail(p.error().reason);
        const Result<bool> available = check_available(*p, step);
        if (!available) answer.fail("\"" + e.answer + "\": " + available.error().reason);
    }
    if (auto v = f.get("choice")) e.choice = read_bool(*v);  // a choice among the right value and the known mistakes
    if (auto v = f.get("options")) {  // answer "choice": authored statements, one right
        if (e.answer != "choice") v->fail("\"options\" go with \"answer\": \"choice\"");
        if (!v->value().is_array() || v->value().size() < 2 || v->value().size() > kMaxExerciseOptions)
            v->fail("expected 2 to " + std::to_string(kMaxExerciseOptions) + " options {\"text\", \"right\" or \"why\"}");
        std::size_t right = 0;
        for (std::size_t i = 0; i < v->value().size(); ++i) {
            const Node o = v->element(i);
            const Fields of(o, {"text", "right", "why"});
            ExerciseOption opt;
            opt.text = read_local_text(of.required("text", "the statement, {\"pt\", \"en\"}"), kMaxLessonTextBytes);
            if (auto r = of.get("right")) opt.right = read_bool(*r);
            if (auto w = of.get("why")) {
                if (opt.right) w->fail("the right option needs no \"why\"");
                opt.why = read_local_text(*w, kMaxLessonTextBytes);
            } else if (!opt.right) {
                o.fail("a wrong option says why it is wrong (\"why\": {\"pt\", \"en\"}): the feedback a student who picks it reads");
            }
            right += opt.right ? 1 : 0;
            e.options.push_back(std::move(opt));
        }
        if (right != 1) v->fail("exactly one option is right (" + std::to_string(right) + " are)");
    } else if (e.answer == "choice") {
        answer.fail("\"choice\" needs \"options\": the statements to pick from");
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
    if (auto v = f.get("hides")) read_exercise_hides(*v, step, &e);
    // Every exercise varies with the seed, or says why it cannot.
    if (auto v = f.get("fixed")) {
        if (f.has("vary")) v->fail("give \"vary\" or \"fixed\", not both");
        e.fixed = read_local_text(*v, kMaxLessonTextBytes);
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
    const Fields f(n, {"title", "text", "method", "shading", "scene", "show", "panels", "compare", "map", "claims", "questions", "exercise", "figures"});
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
    if (auto v = f.get("map")) {
        step.map = read_step_map(*v, apply_step(scene, step));
        if (!step.panels.maps && f.has("panels")) n.fail_at("panels", "\"map\" is given: list the \"maps\" panel");
        step.panels.maps = true;
    } else if (step.panels.maps) {
        n.fail_at("panels", "the \"maps\" panel shows the step's \"map\": give one (\"N.H^ns\", \"gouraud-phong\", ...)");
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
        if (step.exercise->fixed) check_local(*step.exercise->fixed, e.member("fixed"));
        if (!step.exercise->fixed && step.exercise->pixels.empty() && step.exercise->rows.empty()) {
            e.fail("an exercise varies with the seed: give \"vary\" (other pixels or rows), or \"fixed\" with the reason it cannot, {\"pt\", \"en\"}");
        }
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
            const Result<std::vector<Piece>> pieces = split_text(t);
            if (!pieces) where.fail(pieces.error().reason);
            std::string literal_text;
            for (const Piece& p : *pieces) {
                if (p.is_placeholder) where.fail("placeholder " + p.source + ": the lesson's " + key + " takes no placeholders");
                literal_text += p.literal;
            }
            if (const Result<bool> numbers = check_numbers(literal_text, {}); !numbers) where.fail(numbers.error().reason);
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
}  // namespace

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

}  // namespace shadestep
