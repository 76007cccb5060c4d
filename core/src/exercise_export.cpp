#include "shadestep/exercise_export.hpp"

#include <algorithm>

namespace shadestep {

std::vector<std::size_t> exercise_steps(const Lesson& lesson) {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < lesson.steps.size(); ++k)
        if (lesson.steps[k].exercise) out.push_back(k);
    return out;
}

// answer_decimals is exercise.cpp's (the window prints an answer with it: the key prints the same).

std::string answer_text(const ExerciseInstance& ex) {
    if (ex.pixel) return "(" + std::to_string(int(ex.expected)) + ", " + std::to_string(ex.pixel_y) + ")";
    for (const ExerciseInstance::Option& o : ex.options)
        if (o.mistake == ExerciseMistake::none) return exercise_option_text(ex, o);
    return format_number(ex.expected, answer_decimals(ex), ex.lang);
}

std::string typed_answer(const ExerciseInstance& ex) {
    if (ex.pixel) return std::to_string(int(ex.expected)) + ", " + std::to_string(ex.pixel_y);
    for (const ExerciseInstance::Option& o : ex.options)
        if (o.mistake == ExerciseMistake::none) return std::string(1, o.letter);
    return format_number(ex.expected, answer_decimals(ex), ex.lang);
}

std::string option_body(const ExerciseInstance& ex, const ExerciseInstance::Option& o) {
    return o.text.empty() ? format_number(o.value, answer_decimals(ex), ex.lang) : o.text;
}

std::string tolerance_text(const ExerciseInstance& ex) {
    if (ex.tolerance <= 0) return "";
    return "±" + format_number(ex.tolerance, std::max(3, answer_decimals(ex)), ex.lang);
}

std::string worked_formula(const ExerciseInstance& ex) {
    if (ex.answer == "choice" || !exercise_has_formula(ex.answer) || ex.hints.empty()) return "";  // statements have no formula
    std::string f = ex.hints.back();
    const std::size_t q = f.rfind('?');
    if (q == std::string::npos || q + 1 != f.size()) return "";  // the last hint is not the formula up to "?"
    // The value alone in place of "?": a column for a pixel, the number for a choice among values.
    const std::string value = ex.pixel ? std::to_string(int(ex.expected)) : format_number(ex.expected, answer_decimals(ex), ex.lang);
    return f.replace(q, 1, value);
}

}  // namespace shadestep
