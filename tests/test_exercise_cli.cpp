// `shadestep exercise`: the exercise on the command line is the core's
// make_exercise for that step, seed and language, and --answer gives check_answer's verdict and
// message, the window's: exit 0 right, 1 wrong, 2 malformed. Every expectation is computed here
// from the core (make_exercise, check_answer, exercise_export.hpp) on the shipped lesson 06, the
// issue's example: `shadestep exercise lessons/06-gouraud-scanline.json --step 2 --seed 7 --answer 0,5`.
#include "cli_runner.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/exercise_export.hpp"
#include "shadestep/lesson.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace shadestep {
namespace {

const cli_runner::Scratch kScratch("exercise-cli");
const std::string kLesson06 = std::string(SHADESTEP_LESSONS) + "/06-gouraud-scanline.json";

cli_runner::Run run(const std::vector<std::string>& args) {
    std::vector<std::string> all{"exercise"};
    all.insert(all.end(), args.begin(), args.end());
    return cli_runner::run_cli(all, kScratch.root());
}

const Lesson& lesson06() {
    static const Lesson l = [] {
        Result<Lesson> r = load_lesson(kLesson06);
        EXPECT_TRUE(r.ok()) << (r ? "" : r.error().message());
        return r ? *r : Lesson{};
    }();
    return l;
}

ExerciseInstance instance(std::size_t step, std::uint64_t seed, Language lang) {
    Result<ExerciseInstance> ex = make_exercise(lesson06(), step, seed, lang);
    EXPECT_TRUE(ex.ok()) << (ex ? "" : ex.error().message());
    return ex ? *ex : ExerciseInstance{};
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

int exit_code(Verdict v) { return v == Verdict::right ? 0 : v == Verdict::wrong ? 1 : 2; }

TEST(ExerciseCli, TheIssuesExampleGivesTheWindowsVerdictMessageAndExitCode) {
    ASSERT_FALSE(lesson06().steps.empty());
    const ExerciseInstance ex = instance(1, 7, Language::pt);
    ASSERT_EQ(ex.id, "ip-red");
    const ExerciseCheck c = check_answer(ex, "0,5");
    const cli_runner::Run r = run({kLesson06, "--step", "2", "--seed", "7", "--answer", "0,5"});
    EXPECT_EQ(r.out, c.message + "\n");
    EXPECT_EQ(r.code, exit_code(c.verdict)) << r.err;
    EXPECT_EQ(r.err, "");
    // 0,5 is not Ip.r at any pixel of this step: wrong, exit 1.
    EXPECT_EQ(c.verdict, Verdict::wrong);
    EXPECT_EQ(r.code, 1);
}

TEST(ExerciseCli, TheRightAnswerExitsZeroAndAKnownMistakeIsNamed) {
    for (const Language lang : {Language::pt, Language::en}) {
        const ExerciseInstance ex = instance(1, 7, lang);
        const std::string lang_arg = lang == Language::pt ? "pt" : "en";
        const cli_runner::Run right = run({kLesson06, "--step", "2", "--seed", "7", "--lang", lang_arg, "--answer", answer_text(ex)});
        EXPECT_EQ(right.code, 0) << right.out << right.err;
        EXPECT_EQ(right.out, check_answer(ex, answer_text(ex)).message + "\n");
        EXPECT_EQ(right.out.rfind(lang == Language::pt ? "Certo: " : "Right: ", 0), 0u) << right.out;
        ASSERT_FALSE(ex.mistakes.empty()) << "Ip.r has the swapped-weights mistake";
        const std::string swapped = format_number(ex.mistakes.front().second, 3, Language::en);
        const ExerciseCheck c = check_answer(ex, swapped);
        ASSERT_EQ(c.mistake, ExerciseMistake::swapped_weights);
        const cli_runner::Run wrong = run({kLesson06, "--step", "2", "--seed", "7", "--lang", lang_arg, "--answer", swapped});
        EXPECT_EQ(wrong.code, 1);
        EXPECT_EQ(wrong.out, c.message + "\n");
    }
}

TEST(ExerciseCli, AMalformedAnswerExitsTwoWithTheWindowsMessage) {
    const ExerciseInstance ex = instance(1, 0, Language::pt);
    for (const std::string typed : {"abc", "0,7,2", "1e3", ""}) {
        const cli_runner::Run r = run({kLesson06, "--step", "2", "--answer", typed});
        EXPECT_EQ(r.code, 2) << typed;
        EXPECT_EQ(r.out, check_answer(ex, typed).message + "\n") << typed;
        EXPECT_EQ(check_answer(ex, typed).verdict, Verdict::malformed) << typed;
    }
}

TEST(ExerciseCli, TheQuestionShowsPromptAndToleranceButHintsAndAnswerOnlyWhenAsked) {
    const ExerciseInstance ex = instance(1, 7, Language::pt);
    ASSERT_GE(ex.hints.size(), 2u);
    const std::vector<std::string> expected_head = {
        lesson06().title.pt + " — passo 2 de " + std::to_string(lesson06().steps.size()) + ": " + lesson06().steps[1].title.pt,
        "Exercício ip-red, semente 7 (06-gouraud-scanline.json#ip-red)",
        ex.prompt,
        "tolerância ±0,002",
    };
    const cli_runner::Run plain = run({kLesson06, "--step", "2", "--seed", "7"});
    EXPECT_EQ(plain.code, 0) << plain.err;
    EXPECT_EQ(lines(plain.out), expected_head);
    EXPECT_EQ(plain.out.find(answer_text(ex)), std::string::npos) << "the answer is printed without --key";

    std::vector<std::string> with_hints = expected_head;
    for (std::size_t i = 0; i < ex.hints.size(); ++i) with_hints.push_back("Dica " + std::to_string(i + 1) + ": " + ex.hints[i]);
    const cli_runner::Run hints = run({kLesson06, "--step", "2", "--seed", "7", "--hints"});
    EXPECT_EQ(lines(hints.out), with_hints);
    EXPECT_EQ(ex.hints.back().substr(ex.hints.back().size() - 3), "= ?") << "the last hint stops before the value";
    EXPECT_EQ(hints.out.find(answer_text(ex)), std::string::npos) << "the answer is printed with --hints";

    std::vector<std::string> with_key = expected_head;
    with_key.push_back("Resposta: " + answer_text(ex));
    with_key.push_back("Conta: " + worked_formula(ex));
    const cli_runner::Run key = run({kLesson06, "--step", "2", "--seed", "7", "--key"});
    EXPECT_EQ(lines(key.out), with_key);
    // The worked formula is the last hint with the value in place of its "?".
    EXPECT_EQ(worked_formula(ex), ex.hints.back().substr(0, ex.hints.back().size() - 1) + answer_text(ex));
}

TEST(ExerciseCli, TheSeedPicksTheVariantAndEnglishUsesTheDecimalPoint) {
    const ExerciseInstance seed0 = instance(1, 0, Language::en), seed7 = instance(1, 7, Language::en);
    ASSERT_NE(seed0.prompt, seed7.prompt) << "seed 7 picks another pixel than the step's own";
    const cli_runner::Run r0 = run({kLesson06, "--step", "2", "--lang", "en"});
    const cli_runner::Run r7 = run({kLesson06, "--step", "2", "--seed", "7", "--lang", "en"});
    ASSERT_EQ(lines(r0.out).size(), 4u);
    ASSERT_EQ(lines(r7.out).size(), 4u);
    EXPECT_EQ(lines(r0.out)[2], seed0.prompt);
    EXPECT_EQ(lines(r7.out)[2], seed7.prompt);
    EXPECT_EQ(lines(r7.out)[3], "tolerance ±0.002");
}

TEST(ExerciseCli, WithoutStepTheFirstExerciseAndListNamesEveryOne) {
    const std::vector<std::size_t> steps = exercise_steps(lesson06());
    ASSERT_FALSE(steps.empty());
    const ExerciseInstance first = instance(steps.front(), 0, Language::pt);
    const cli_runner::Run r = run({kLesson06});
    ASSERT_GE(lines(r.out).size(), 2u) << r.err;
    EXPECT_EQ(lines(r.out)[1], "Exercício " + first.id + ", semente 0 (06-gouraud-scanline.json#" + first.id + ")");

    const cli_runner::Run list = run({kLesson06, "--list", "--seed", "7"});
    EXPECT_EQ(list.code, 0) << list.err;
    std::vector<std::string> expected{"Exercícios de " + lesson06().title.pt + " (" + kLesson06 + ", semente 7)"};
    for (std::size_t k : steps) {
        const ExerciseInstance ex = instance(k, 7, Language::pt);
        expected.push_back("--step " + std::to_string(k + 1) + "  " + ex.id + ": " + ex.prompt);
    }
    EXPECT_EQ(lines(list.out), expected);
}

TEST(ExerciseCli, BadInputIsOneLineNamingTheFileAndThePlace) {
    std::string at;
    std::size_t without = 0;
    for (std::size_t k : exercise_steps(lesson06())) at += (at.empty() ? "" : ", ") + std::to_string(k + 1);
    while (without < lesson06().steps.size() && lesson06().steps[without].exercise) ++without;
    ASSERT_LT(without, lesson06().steps.size()) << "lesson 06 has a step without an exercise";
    const std::string n = std::to_string(lesson06().steps.size());
    const struct {
        std::vector<std::string> args;
        std::string err;
    } cases[] = {
        {{kLesson06, "--step", std::to_string(without + 1)},
         "shadestep: " + kLesson06 + ":" + lesson06().steps[without].place + ": step " + std::to_string(without + 1) +
             " has no exercise (the lesson's exercises are at --step " + at + ")\n"},
        {{kLesson06, "--step", "0"}, "shadestep: " + kLesson06 + ": --step 0: the lesson has " + n + " steps (--step 1 to " + n + ")\n"},
        {{kLesson06, "--step", "99"}, "shadestep: " + kLesson06 + ": --step 99: the lesson has " + n + " steps (--step 1 to " + n + ")\n"},
        {{kLesson06, "--lang", "fr"}, "shadestep: exercise: --lang must be pt or en, got 'fr'\n"},
        {{kLesson06, "--list", "--step", "2"}, "shadestep: exercise: --list prints every exercise; it takes none of --step, --answer, --key, --hints\n"},
    };
    for (const auto& c : cases) {
        const cli_runner::Run r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.err;
        EXPECT_EQ(r.err, c.err);
        EXPECT_EQ(r.out, "");
    }
    const std::string missing = kScratch.path("no-such-lesson.json").string();
    const cli_runner::Run r = run({missing, "--answer", "1"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("shadestep: " + missing + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace shadestep
