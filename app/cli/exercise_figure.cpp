#include "exercise_figure.hpp"

#include "exercise_words.hpp"
#include "figure_file.hpp"
#include "figures/describe.hpp"

namespace shadestep::cli {

Result<std::string> exercise_figure_png(const Lesson& lesson, const ExerciseInstance& ex, const fig::FigureSize& size) {
    // The step as the exercise's variant shows it: its pixel or row.
    Lesson at_variant = lesson;
    at_variant.steps.at(ex.step).show = ex.focus;
    Result<StepRender> r = render_step(at_variant, ex.step);
    if (!r) return r.error();
    fig::FigureInput in;
    in.lesson = &at_variant;
    in.step = ex.step;
    in.render = &*r;
    in.lang = ex.lang;
    in.hidden = &ex.concealment;  // ask before tell: the answer and what gives it away print "?"
    return figure::render_figure(figure::Format::png, size, ex.key,
                                 [&](fig::Canvas& c) { return fig::draw_figure(c, kExerciseFigure, in, size); });
}

std::string exercise_figure_alt(const Lesson& lesson, const ExerciseInstance& ex) {
    Lesson at_variant = lesson;
    at_variant.steps.at(ex.step).show = ex.focus;
    Result<StepRender> r = render_step(at_variant, ex.step);
    if (!r) return "";
    fig::FigureInput in;
    in.lesson = &at_variant;
    in.step = ex.step;
    in.render = &*r;
    in.lang = ex.lang;
    in.hidden = &ex.concealment;
    return fig::describe_figure(kExerciseFigure, in).text();
}

std::string exercise_figure_name(const ExerciseInstance& ex) {
    return "exercise-" + ex.id + "-" + language_code(ex.lang) + "-seed" + std::to_string(ex.seed) + ".png";
}

}  // namespace shadestep::cli
