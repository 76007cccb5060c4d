#include "exercise_cmd.hpp"

#include "export.hpp"
#include "exercise_words.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/exercise_export.hpp"

#include <iostream>

namespace shadestep::cli {

namespace {

// "06-gouraud-scanline.json: the lesson has 5 steps (--step 1 to 5), got --step 9", or the step
// (0-based) the options name: the one asked, or the first with an exercise.
Result<std::size_t> chosen_step(const Lesson& lesson, const ExerciseOptions& opt) {
    const std::vector<std::size_t> with = exercise_steps(lesson);
    if (with.empty()) return InputError{lesson.file, "/steps", "the lesson has no exercise"};
    if (!opt.step) return with.front();
    const std::size_t n = lesson.steps.size();
    if (*opt.step < 1 || *opt.step > n)
        return InputError{lesson.file, "", "--step " + std::to_string(*opt.step) + ": the lesson has " + std::to_string(n) +
                                               " steps (--step 1 to " + std::to_string(n) + ")"};
    const std::size_t k = *opt.step - 1;
    if (!lesson.steps[k].exercise) {
        std::string at;
        for (std::size_t s : with) at += (at.empty() ? "" : ", ") + std::to_string(s + 1);
        return InputError{lesson.file, lesson.steps[k].place,
                          "step " + std::to_string(k + 1) + " has no exercise (the lesson's exercises are at --step " + at + ")"};
    }
    return k;
}

std::string step_heading(const Lesson& lesson, std::size_t k, Language lang) {
    return lesson.title.in(lang) + " — " + words(lang, XW::step_of, k + 1, lesson.steps.size()) + ": " + lesson.steps[k].title.in(lang);
}

int list_exercises(const Lesson& lesson, const ExerciseOptions& opt) {
    const Language lang = opt.lang;
    std::cout << words(lang, XW::list_heading, lesson.title.in(lang).c_str()) << " (" << lesson.file << ", " << word(lang, XW::seed)
              << " " << opt.seed << ")\n";
    for (std::size_t k : exercise_steps(lesson)) {
        Result<ExerciseInstance> ex = make_exercise(lesson, k, opt.seed, lang);
        if (!ex) return fail(ex.error());
        std::cout << "--step " << (k + 1) << "  " << ex->id << ": " << ex->prompt << "\n";
    }
    return 0;
}

}  // namespace

int run_exercise(const ExerciseOptions& opt) {
    Result<Lesson> lesson = load_lesson(opt.lesson);
    if (!lesson) return fail(lesson.error());
    if (opt.list) {
        if (opt.step || opt.answer || opt.key || opt.hints)
            return fail("exercise: --list prints every exercise; it takes none of --step, --answer, --key, --hints");
        if (exercise_steps(*lesson).empty()) return fail(InputError{lesson->file, "/steps", "the lesson has no exercise"});
        return list_exercises(*lesson, opt);
    }
    Result<std::size_t> k = chosen_step(*lesson, opt);
    if (!k) return fail(k.error());
    Result<ExerciseInstance> ex = make_exercise(*lesson, *k, opt.seed, opt.lang);
    if (!ex) return fail(ex.error());
    const Language lang = opt.lang;

    // 1. An answer: the window's verdict and message, nothing else.
    if (opt.answer) {
        const ExerciseCheck c = check_answer(*ex, *opt.answer);
        std::cout << c.message << "\n";
        switch (c.verdict) {
            case Verdict::right: return 0;
            case Verdict::wrong: return kExitWrong;
            case Verdict::malformed: return kExitMalformed;
        }
        return kExitMalformed;
    }
    // 2. The question: where it is, the prompt with this seed's numbers, the tolerance.
    std::cout << step_heading(*lesson, *k, lang) << "\n"
              << word(lang, XW::exercise) << " " << ex->id << ", " << word(lang, XW::seed) << " " << ex->seed << " (" << ex->key << ")\n"
              << ex->prompt << "\n";
    for (const ExerciseInstance::Option& o : ex->options) std::cout << exercise_option_text(*ex, o) << "\n";
    const std::string tol = tolerance_text(*ex);
    if (ex->options.empty()) std::cout << (tol.empty() ? word(lang, XW::exact) : words(lang, XW::tolerance, tol.c_str())) << "\n";
    // 3. On request: the hints (the last is the formula up to "= ?"), the answer and its working.
    if (opt.hints)
        for (std::size_t i = 0; i < ex->hints.size(); ++i) std::cout << words(lang, XW::hint_n, i + 1) << ": " << ex->hints[i] << "\n";
    if (opt.key) {
        std::cout << word(lang, XW::answer) << ": " << answer_text(*ex) << "\n";
        if (const std::string w = worked_formula(*ex); !w.empty()) std::cout << word(lang, XW::worked) << ": " << w << "\n";
    }
    return 0;
}

}  // namespace shadestep::cli
