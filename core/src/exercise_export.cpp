#include "shadestep/exercise_export.hpp"

#include <algorithm>
#include <cmath>

namespace shadestep {

std::vector<std::size_t> exercise_steps(const Lesson& lesson) {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < lesson.steps.size(); ++k)
        if (lesson.steps[k].exercise) out.push_back(k);
    return out;
}

int answer_decimals(const ExerciseInstance& ex) {
    if (ex.integer) return 0;
    int decimals = 3;  // check_answer's "Certo: Ip.r = 0,460"
    // A tolerance finer than 0.0005 needs the next decimal to say which values are right.
    while (decimals < kMaxDecimals && ex.tolerance > 0 && ex.tolerance < 0.5 * std::pow(10.0, -decimals)) ++decimals;
    return decimals;
}

std::string answer_text(const ExerciseInstance& ex) { return format_number(ex.expected, answer_decimals(ex), ex.lang); }

std::string tolerance_text(const ExerciseInstance& ex) {
    if (ex.tolerance <= 0) return "";
    return "±" + format_number(ex.tolerance, std::max(3, answer_decimals(ex)), ex.lang);
}

std::string worked_formula(const ExerciseInstance& ex) {
    if (!exercise_has_formula(ex.answer) || ex.hints.empty()) return "";
    std::string f = ex.hints.back();
    const std::size_t q = f.rfind('?');
    if (q == std::string::npos) return f + " = " + answer_text(ex);
    return f.replace(q, 1, answer_text(ex));
}

}  // namespace shadestep
