// The exercise kinds beside a typed number: a choice among the right value and the known
// mistakes (the wrong options are the mistakes the core recognises), a pixel the student clicks
// (the span's first or last), a vertex's value (I1, N1), and the span's slope dI/dx (lesson 08:
// where Gouraud's profile bends). Expected values recomputed here from the deck's formulas.
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

namespace shadestep {
namespace {

const std::filesystem::path kLessons = std::filesystem::path(SHADESTEP_LESSONS);

// A one-step lesson on the deck's triangle with the given exercise (after its id and prompt).
Lesson mini(const std::string& show, const std::string& exercise, const std::string& method = "gouraud") {
    const std::string text = R"({"format": "shadestep-lesson", "title": {"pt": "Mini", "en": "Mini"},
      "scene": "scenes/deck-triangle.json",
      "steps": [{"title": {"pt": "Passo", "en": "Step"}, "text": {"pt": "PT", "en": "EN"}, "method": ")" + method + R"(",
                 "show": )" + show + R"(, "exercise": {"id": "e", "prompt": {"pt": "Quanto?", "en": "How much?"}, )" + exercise + "}}]}";
    Result<Lesson> l = parse_lesson(text, "mini.json", kLessons);
    EXPECT_TRUE(l.ok()) << (l.ok() ? "" : l.error().message());
    return l.ok() ? *l : Lesson{};
}

double value(const Lesson& l, const std::string& expr, std::uint64_t seed = 0) {
    const Scene scene = step_scene(l, 0);
    const Focus focus = exercise_focus(l, 0, seed);
    Result<Traced> t = render_traced(scene, focus_filter(focus));
    EXPECT_TRUE(t.ok());
    Result<double> v = placeholder_value(l, 0, focus, expr, scene, t->recording);
    EXPECT_TRUE(v.ok()) << expr << ": " << (v.ok() ? "" : v.error().message());
    return v.ok() ? *v : std::nan("");
}

TEST(ExerciseKinds, AChoiceOffersTheRightValueAndTheKnownMistakesAndTakesALetter) {
    const Lesson l = mini(R"({"pixel": [7, 4]})", R"("answer": "Ip.r", "choice": true, "vary": {"pixels": [[9, 4], [6, 4]]})");
    ASSERT_EQ(l.steps.size(), 1u);
    for (const std::uint64_t seed : {0ull, 1ull, 2ull, 3ull}) {
        Result<ExerciseInstance> ex = make_exercise(l, 0, seed, Language::pt);
        ASSERT_TRUE(ex.ok()) << ex.error().message();
        ASSERT_GE(ex->options.size(), 2u);
        // The right value once, each wrong option a known mistake's value.
        const double w4 = value(l, "w4", seed), w5 = value(l, "w5", seed), i4 = value(l, "I4.r", seed), i5 = value(l, "I5.r", seed);
        int right = 0;
        std::set<char> letters;
        for (const ExerciseInstance::Option& o : ex->options) {
            letters.insert(o.letter);
            if (o.mistake == ExerciseMistake::none) {
                ++right;
                EXPECT_NEAR(o.value, w4 * i4 + w5 * i5, 1e-5);
                EXPECT_EQ(check_answer(*ex, std::string(1, o.letter)).verdict, Verdict::right);
                EXPECT_EQ(check_answer(*ex, std::string("(") + char(std::toupper(o.letter)) + ")").verdict, Verdict::right);
            } else {
                EXPECT_EQ(o.mistake, ExerciseMistake::swapped_weights);
                EXPECT_NEAR(o.value, w5 * i4 + w4 * i5, 1e-5);
                const ExerciseCheck c = check_answer(*ex, std::string(1, o.letter));
                EXPECT_EQ(c.verdict, Verdict::wrong);
                EXPECT_EQ(c.mistake, ExerciseMistake::swapped_weights) << c.message;
            }
        }
        EXPECT_EQ(right, 1);
        EXPECT_EQ(letters.size(), ex->options.size());
        EXPECT_EQ(check_answer(*ex, "z").verdict, Verdict::malformed);
    }
}

TEST(ExerciseKinds, AColumnChoiceOffersBothOffByOneNeighbours) {
    const Lesson l = mini(R"({"pixel": [8, 4]})", R"("answer": "x_begin", "choice": true, "vary": {"pixels": [[9, 4]]})");
    Result<ExerciseInstance> ex = make_exercise(l, 0, 0, Language::en);
    ASSERT_TRUE(ex.ok()) << ex.error().message();
    EXPECT_EQ(ex->options.size(), 3u);  // x_begin, x_begin - 1, x_begin + 1
}

TEST(ExerciseKinds, APixelIsClickedOrTypedAndAnOffByOneIsNamed) {
    const Lesson l = mini(R"({"pixel": [8, 4]})", R"("answer": "pixel:first", "vary": {"pixels": [[8, 5], [8, 3]]})");
    for (const std::uint64_t seed : {0ull, 5ull}) {
        Result<ExerciseInstance> ex = make_exercise(l, 0, seed, Language::pt);
        ASSERT_TRUE(ex.ok()) << ex.error().message();
        EXPECT_TRUE(ex->pixel);
        const int x = int(value(l, "x_begin", seed)), y = exercise_focus(l, 0, seed).y;
        // The deck's rule: the first pixel whose centre x + 0.5 is not left of x4.
        EXPECT_EQ(x, int(std::ceil(value(l, "x4", seed) - 0.5)));
        EXPECT_EQ(ex->pixel_y, y);
        for (const std::string& typed : {std::to_string(x) + ", " + std::to_string(y), "(" + std::to_string(x) + "; " + std::to_string(y) + ")",
                                         std::to_string(x) + " " + std::to_string(y)})
            EXPECT_EQ(check_answer(*ex, typed).verdict, Verdict::right) << typed;
        const ExerciseCheck early = check_answer(*ex, std::to_string(x - 1) + ", " + std::to_string(y));
        EXPECT_EQ(early.verdict, Verdict::wrong);
        EXPECT_EQ(early.mistake, ExerciseMistake::off_by_one);
        EXPECT_EQ(check_answer(*ex, std::to_string(x) + ", " + std::to_string(y + 1)).verdict, Verdict::wrong);
        for (const char* bad : {"", "5", "5, 4, 3", "a, b", "5.5, 4"}) EXPECT_EQ(check_answer(*ex, bad).verdict, Verdict::malformed) << bad;
    }
    const Lesson last = mini(R"({"pixel": [8, 4]})", R"("answer": "pixel:last", "vary": {"pixels": [[8, 5]]})");
    Result<ExerciseInstance> ex = make_exercise(last, 0, 0, Language::en);
    ASSERT_TRUE(ex.ok());
    const int x_end = int(value(last, "x_end"));
    EXPECT_EQ(int(ex->expected), x_end - 1);
    EXPECT_EQ(check_answer(*ex, std::to_string(x_end) + ", 4").mistake, ExerciseMistake::off_by_one);
    EXPECT_EQ(exercise_answer_label(*ex), "the span's last pixel");
}

TEST(ExerciseKinds, AVertexsValueAndTheSpansSlope) {
    const Lesson vertex = mini(R"({"polygon": 0})", R"("answer": "I1.g", "fixed": {"pt": "um vértice só", "en": "one vertex"})");
    Result<ExerciseInstance> i1 = make_exercise(vertex, 0, 0, Language::pt);
    ASSERT_TRUE(i1.ok()) << i1.error().message();
    EXPECT_NEAR(i1->expected, value(vertex, "I1.g"), 1e-9);
    EXPECT_TRUE(i1->concealment.hides(vocabulary::Name::vertex_I, "1"));
    EXPECT_FALSE(i1->concealment.hides(vocabulary::Name::vertex_I, "2"));

    const Lesson slope = mini(R"({"scanline": 4})", R"("answer": "dIdx.r", "vary": {"rows": [3, 5]})");
    Result<ExerciseInstance> s = make_exercise(slope, 0, 0, Language::en);
    ASSERT_TRUE(s.ok()) << s.error().message();
    const double i4 = value(slope, "I4.r"), i5 = value(slope, "I5.r"), x4 = value(slope, "x4"), x5 = value(slope, "x5");
    EXPECT_NEAR(s->expected, (i5 - i4) / (x5 - x4), 1e-9);
    EXPECT_EQ(check_answer(*s, std::to_string(i5 - i4)).mistake, ExerciseMistake::not_divided);
    EXPECT_EQ(exercise_answer_label(*s), "dI/dx.r");
    EXPECT_EQ(s->hints.back().substr(s->hints.back().size() - 1), "?");
}

TEST(ExerciseKinds, AStatementChoiceTakesOnlyALetterAndSaysWhyAWrongOneIsWrong) {
    const Lesson l = mini(R"({"pixel": [8, 4]})", R"("answer": "choice", "fixed": {"pt": "sem números", "en": "no numbers"},
        "options": [{"text": {"pt": "Certa", "en": "Right one"}, "right": true},
                    {"text": {"pt": "Errada", "en": "Wrong one"}, "why": {"pt": "Porque não.", "en": "Because not."}},
                    {"text": {"pt": "Outra", "en": "Another"}, "why": {"pt": "Também não.", "en": "Not either."}}])");
    ASSERT_EQ(l.steps.size(), 1u);
    std::set<std::string> orders;
    for (const std::uint64_t seed : {0ull, 1ull, 2ull, 3ull, 4ull, 5ull}) {
        Result<ExerciseInstance> ex = make_exercise(l, 0, seed, Language::en);
        ASSERT_TRUE(ex.ok()) << ex.error().message();
        ASSERT_EQ(ex->options.size(), 3u);
        std::string order;
        for (const ExerciseInstance::Option& o : ex->options) {
            order += o.text[0];
            const ExerciseCheck c = check_answer(*ex, std::string(1, o.letter));
            if (o.text == "Right one") {
                EXPECT_EQ(c.verdict, Verdict::right);
                EXPECT_EQ(exercise_answer_text(*ex), std::string(1, o.letter) + ") Right one");
            } else {
                EXPECT_EQ(c.verdict, Verdict::wrong);
                EXPECT_EQ(c.mistake, ExerciseMistake::authored);
                EXPECT_EQ(c.message, "Wrong. " + o.why);
            }
        }
        orders.insert(order);
        EXPECT_EQ(check_answer(*ex, "1").verdict, Verdict::malformed) << "an index is not a letter";
    }
    EXPECT_GE(orders.size(), 2u) << "the seed shuffles the options";
    // Reading: one right option, a reason for each wrong one.
    const std::string head = R"({"format": "shadestep-lesson", "title": {"pt": "Mini", "en": "Mini"}, "scene": "scenes/deck-triangle.json",
      "steps": [{"title": {"pt": "P", "en": "S"}, "text": {"pt": "PT", "en": "EN"}, "method": "gouraud", "show": {"pixel": [8, 4]},
                 "exercise": {"id": "e", "prompt": {"pt": "Q?", "en": "Q?"}, "answer": "choice", "fixed": {"pt": "x", "en": "x"}, "options": )";
    const auto parse = [&](const std::string& options) { return parse_lesson(head + options + "}}]}", "mini.json", kLessons); };
    const std::string right = R"({"text": {"pt": "a", "en": "a"}, "right": true})";
    const std::string wrong = R"({"text": {"pt": "b", "en": "b"}, "why": {"pt": "c", "en": "c"}})";
    EXPECT_TRUE(parse("[" + right + ", " + wrong + "]").ok());
    EXPECT_FALSE(parse("[" + wrong + ", " + wrong + "]").ok());
    EXPECT_FALSE(parse("[" + right + ", " + right + "]").ok());
    EXPECT_FALSE(parse("[" + right + "]").ok());
    EXPECT_FALSE(parse(R"([{"text": {"pt": "a", "en": "a"}, "right": true}, {"text": {"pt": "b", "en": "b"}}])").ok());
}

TEST(ExerciseKinds, ANormalUnderANonUniformScaleNamesTheModelviewMistake) {
    // Lesson 11's scaled sphere: the lecture's shader takes gl_NormalMatrix; the modelview's 3x3
    // scales the normal's x by two where the inverse transpose halves it.
    const std::string text = R"({"format": "shadestep-lesson", "title": {"pt": "Mini", "en": "Mini"}, "scene": "scenes/scaled-sphere.json",
      "steps": [{"title": {"pt": "P", "en": "S"}, "text": {"pt": "PT", "en": "EN"}, "method": "phong", "show": {"polygon": 472},
                 "exercise": {"id": "e", "prompt": {"pt": "Q?", "en": "Q?"}, "answer": "N1.x", "fixed": {"pt": "x", "en": "x"}}}]})";
    Result<Lesson> l = parse_lesson(text, "mini.json", kLessons);
    ASSERT_TRUE(l.ok()) << l.error().message();
    Result<ExerciseInstance> ex = make_exercise(*l, 0, 0, Language::pt);
    ASSERT_TRUE(ex.ok()) << ex.error().message();
    ASSERT_EQ(ex->mistakes.size(), 1u);
    EXPECT_EQ(ex->mistakes[0].first, ExerciseMistake::modelview_normal);
    const ExerciseCheck c = check_answer(*ex, format_number(ex->mistakes[0].second, 4, Language::pt));
    EXPECT_EQ(c.mistake, ExerciseMistake::modelview_normal) << c.message;
    EXPECT_NE(c.message.find("gl_NormalMatrix"), std::string::npos);
}

}  // namespace
}  // namespace shadestep
