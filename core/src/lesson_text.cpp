// The lesson engine's texts: a step's text with its placeholders filled from a recording
// (render_text, render_text_at), and one placeholder's number (placeholder_value).
#include "shadestep/lesson.hpp"

#include "shadestep/exercise.hpp"

#include "lesson_internal.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace shadestep {

namespace {

using namespace lesson_detail;

// Where a placeholder's value is, as a Concealment names it: a lighting quantity's site, a
// vertex quantity's label, else "" (the focus's scanline or pixel).
std::string concealment_site(const Placeholder& p, const LessonStep& step) {
    if (p.quantity->level == Level::lighting) return effective_site(p, step);
    if (p.quantity->level == Level::vertex) return std::to_string(p.vertex);
    return "";
}

// "—" and why, for a quantity the recording's method does not compute.
std::string not_computed(Method m, Language lang) {
    const bool pt = lang == Language::pt;
    switch (m) {
        case Method::phong: return pt ? "— (o Phong não interpola intensidades)" : "— (Phong does not interpolate intensities)";
        case Method::flat: return pt ? "— (o flat não interpola nada)" : "— (flat interpolates nothing)";
        case Method::gouraud: return pt ? "— (o Gouraud não interpola normais)" : "— (Gouraud does not interpolate normals)";
        case Method::color: return pt ? "— (sem iluminação: a cor é a posição)" : "— (no lighting: the colour is the position)";
    }
    return "—";
}

Result<std::string> fill_text(const std::string& file, const LessonStep& step, const std::string& text, Language lang,
                              const Scene& scene, const Recording& recording, const std::string& where,
                              const Concealment* hidden = nullptr) {
    const bool concealing = hidden != nullptr && hidden->active() && hidden->at(step.show);
    const std::string place = step.place + where;
    const Result<std::vector<Piece>> pieces = split_text(text);
    if (!pieces) return InputError{file, place, pieces.error().reason};
    FocusTrace at;
    bool located = false;
    std::string out;
    for (const Piece& piece : *pieces) {
        if (!piece.is_placeholder) {
            out += piece.literal;
            continue;
        }
        const Placeholder& p = piece.placeholder;
        if (const Result<bool> available = check_available(p, step); !available) {
            return InputError{file, place, "placeholder " + piece.source + ": " + available.error().reason};
        }
        // The recording shown may be of another method than the step's (the controls changed it):
        // a quantity that method does not compute is "—" with the reason, never a 0.
        if (!vocabulary::exists_for(p.quantity->methods, recording.method) ||
            (p.quantity->level == Level::lighting && recording.method == Method::color)) {
            out += not_computed(recording.method, lang);
            continue;
        }
        if (p.quantity->level == Level::lighting) {
            const std::string site = effective_site(p, step);
            if ((site == "p" && recording.method != Method::phong) || (site == "flat" && recording.method != Method::flat)) {
                out += lang == Language::pt ? (site == "p" ? "— (só o Phong calcula o modelo em cada pixel)" : "— (só o flat calcula o modelo uma vez por polígono)")
                                            : (site == "p" ? "— (only Phong evaluates the model at each pixel)" : "— (only flat evaluates the model once per polygon)");
                continue;
            }
        }
        if (!located && p.quantity->level != Level::scene) {
            Result<FocusTrace> found = locate_focus(step.show, recording);
            if (!found) return InputError{file, place, "placeholder " + piece.source + ": " + found.error().reason};
            at = std::move(found).value();
            located = true;
        }
        const Result<Value> v = resolve(p, step, scene, recording, at);
        if (!v) return InputError{file, place, "placeholder " + piece.source + ": " + v.error().reason};
        if (concealing && hidden->hides(p.quantity->id, concealment_site(p, step))) {
            out += "?";  // the open exercise's answer, or what gives it away
            continue;
        }
        out += format_value(*v, p.component, p.decimals, lang);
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
                                   Language lang, const Scene& scene, const Recording& recording, const std::string& where,
                                   const Concealment* hidden) {
    return fill_text(lesson.file, focused_copy(lesson.steps.at(step), focus), text, lang, scene, recording, where, hidden);
}

Result<double> placeholder_value(const Lesson& lesson, std::size_t step_index, const Focus& focus, const std::string& expr,
                                 const Scene& scene, const Recording& recording) {
    const LessonStep step = focused_copy(lesson.steps.at(step_index), focus);
    const Result<Placeholder> parsed = parse_placeholder(expr);
    if (!parsed) return InputError{lesson.file, step.place, parsed.error().reason};
    const Placeholder& p = *parsed;
    const Result<bool> available = check_available(p, step);
    if (!available) return InputError{lesson.file, step.place, available.error().reason};
    FocusTrace at;
    if (p.quantity->level != Level::scene) {
        Result<FocusTrace> found = locate_focus(step.show, recording);
        if (!found) return InputError{lesson.file, step.place, found.error().reason};
        at = std::move(found).value();
    }
    const Result<Value> v = resolve(p, step, scene, recording, at);
    if (!v) return InputError{lesson.file, step.place, v.error().reason};
    const bool whole_vector = p.component < 0 && v->type != Type::scalar && v->type != Type::integer;
    if (whole_vector) return InputError{lesson.file, step.place, "\"" + expr + "\" is not one number (name a component)"};
    return v->v[std::size_t(std::max(p.component, 0))];
}

Result<std::string> render_text(const Lesson& lesson, std::size_t step, Language lang, const StepRender& render) {
    const LessonStep& s = lesson.steps.at(step);
    return render_text(lesson, step, s.text.in(lang), lang, render.scene, render.traced.recording,
                       lang == Language::pt ? "/text/pt" : "/text/en");
}

}  // namespace shadestep
