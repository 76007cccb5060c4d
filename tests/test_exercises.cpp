// Exercises: every shipped exercise's expected value equals the core's value
// recomputed from the deck's formula with the step's own recorded inputs, for every variant a seed
// can pick; the verdicts are right (both decimal separators, both languages), wrong, wrong with
// the mistake named (I4's weights swapped, Np not renormalized...), and malformed; a seed always
// gives the same exercise; lessons 01-13 and 17 each have one.
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace shadestep {
namespace {

namespace fs = std::filesystem;

const fs::path kLessons = fs::path(SHADESTEP_LESSONS);

struct Loaded {
    std::vector<Lesson> lessons;
};
const Loaded& loaded() {
    static const Loaded l = [] {
        Loaded out;
        std::vector<fs::path> files;
        for (const fs::directory_entry& e : fs::directory_iterator(kLessons))
            if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            Result<Lesson> r = load_lesson(f);
            EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
            if (r) out.lessons.push_back(std::move(r).value());
        }
        return out;
    }();
    return l;
}

// A seed that picks each variant of the exercise (seed 0 picks variant 0).
std::vector<std::uint64_t> seeds_for_every_variant(const Lesson& lesson, std::size_t step) {
    const ExerciseSpec& e = *lesson.steps[step].exercise;
    const std::size_t n = 1 + e.pixels.size() + e.rows.size();
    std::vector<std::uint64_t> seeds(n, ~std::uint64_t(0));
    seeds[0] = 0;
    for (std::uint64_t s = 1; s < 5000; ++s) {
        const std::size_t v = exercise_variant(lesson, step, s);
        if (seeds[v] == ~std::uint64_t(0)) seeds[v] = s;
    }
    return seeds;
}

// A value printed as a student would type it.
std::string typed(double v, int decimals, char mark) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    std::replace(s.begin(), s.end(), '.', mark);
    return s;
}

// The deck's formula for the answer, recomputed here from the step's recorded inputs.
double deck_formula(const Lesson& lesson, std::size_t step, const Focus& focus, const Scene& scene, const Recording& rec,
                    const std::string& answer) {
    auto v = [&](const std::string& expr) {
        Result<double> r = placeholder_value(lesson, step, focus, expr, scene, rec);
        EXPECT_TRUE(r.ok()) << expr << ": " << (r.ok() ? "" : r.error().message());
        return r.ok() ? *r : std::nan("");
    };
    const std::string site = answer.find('@') == std::string::npos ? "" : answer.substr(answer.find('@'));
    const std::string name = answer.substr(0, answer.find('@'));
    const std::string c = name.size() > 2 && name[name.size() - 2] == '.' ? name.substr(name.size() - 2) : "";
    const std::string base = name.substr(0, name.size() - c.size());
    if (base == "I4" || base == "I5" || base == "N4" || base == "N5") {
        // I4 = (y4 - y2)/(y1 - y2) I1 + (y1 - y4)/(y1 - y2) I2, with the edge's top and bottom vertices.
        const std::string p = base.substr(1), q = base.substr(0, 1);
        const int top = int(v("top" + p)), bottom = int(v("bottom" + p));
        const double y = v("y" + p);
        const double y_top = v("y" + std::to_string(top)), y_bottom = v("y" + std::to_string(bottom));
        const double w_top = (y - y_bottom) / (y_top - y_bottom);
        return w_top * v(q + std::to_string(top) + c) + (1 - w_top) * v(q + std::to_string(bottom) + c);
    }
    if (base == "Ip") {
        const double x4 = v("x4"), x5 = v("x5"), xp = v("xp");
        return (x5 - xp) / (x5 - x4) * v("I4" + c) + (xp - x4) / (x5 - x4) * v("I5" + c);
    }
    if (base == "Np") {
        const double x4 = v("x4"), x5 = v("x5"), xp = v("xp");
        const double w4 = (x5 - xp) / (x5 - x4), w5 = (xp - x4) / (x5 - x4);
        const glm::dvec3 n = w4 * glm::dvec3(v("N4.x"), v("N4.y"), v("N4.z")) + w5 * glm::dvec3(v("N5.x"), v("N5.y"), v("N5.z"));
        return glm::normalize(n)[c == ".x" ? 0 : c == ".y" ? 1 : 2];
    }
    if (name == "w4" || name == "w5") {
        const double x4 = v("x4"), x5 = v("x5"), xp = v("xp");
        return name == "w4" ? (x5 - xp) / (x5 - x4) : (xp - x4) / (x5 - x4);
    }
    if (name == "N.L") {
        return v("N.x" + site) * v("L.x" + site) + v("N.y" + site) * v("L.y" + site) + v("N.z" + site) * v("L.z" + site);
    }
    if (name == "N.H^ns") return std::pow(std::max(v("N.H" + site), 0.0), v("ns"));
    if (base == "rgba8") return std::round(255.0 * std::clamp(v("color" + c), 0.0, 1.0));
    if (name == "x_begin") return std::ceil(v("x4") - 0.5);
    if (name == "x_last") return std::ceil(v("x5") - 0.5) - 1;
    // The pixel kinds: the span's first and last column (its row is the focus's).
    if (name == "pixel:first") return std::ceil(v("x4") - 0.5);
    if (name == "pixel:last") return std::ceil(v("x5") - 0.5) - 1;
    // The slope along the span: (I5 - I4)/(x5 - x4).
    if (base == "dIdx") return (v("I5" + c) - v("I4" + c)) / (v("x5") - v("x4"));
    // A vertex's value is the vertex stage's own (read, not recomputed: tests/test_vertex_stage covers it).
    if (base.size() == 2 && (base[0] == 'I' || base[0] == 'N') && base[1] >= '1' && base[1] <= '3') return v(base + c);
    ADD_FAILURE() << "no deck formula for " << answer;
    return std::nan("");
}

TEST(Exercises, EveryExpectedValueEqualsTheDecksFormulaAtEveryVariant) {
    std::size_t checked = 0;
    for (const Lesson& lesson : loaded().lessons) {
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            if (!lesson.steps[k].exercise) continue;
            const ExerciseSpec& e = *lesson.steps[k].exercise;
            if (e.answer == "choice") continue;  // the lesson's statements: tests/test_exercise_kinds.cpp
            const Scene scene = step_scene(lesson, k);
            for (const std::uint64_t seed : seeds_for_every_variant(lesson, k)) {
                ASSERT_NE(seed, ~std::uint64_t(0)) << lesson.file << e.place << ": a variant no seed picks";
                const Focus focus = exercise_focus(lesson, k, seed);
                Result<Traced> traced = render_traced(scene, focus_filter(focus));
                ASSERT_TRUE(traced.ok()) << traced.error().message();
                for (const Language lang : {Language::pt, Language::en}) {
                    Result<ExerciseInstance> ex = make_exercise(lesson, k, seed, lang, scene, traced->recording);
                    ASSERT_TRUE(ex.ok()) << lesson.file << e.place << " seed " << seed << ": " << ex.error().message();
                    const double formula = deck_formula(lesson, k, focus, scene, traced->recording, e.answer);
                    const double slack = ex->integer ? 0.0 : 1e-5 + 1e-5 * std::fabs(formula);
                    EXPECT_NEAR(ex->expected, formula, slack) << lesson.file << e.place << " seed " << seed << " " << e.answer;
                    EXPECT_LE(ex->hints.size(), kMaxExerciseHints);
                    ASSERT_FALSE(ex->hints.empty());
                    // The last hint is the formula with the numbers, up to the final value, which the
                    // student computes (TEACHING.md: the worked formula, not the answer).
                    const int decimals = ex->integer ? 0 : std::max(3, int(std::ceil(-std::log10(ex->tolerance) - 1e-9)));
                    const std::string printed = typed(ex->expected, decimals, lang == Language::pt ? ',' : '.');
                    if (exercise_has_formula(e.answer)) {  // a vertex's value has the lesson's hints only
                        EXPECT_EQ(ex->hints.back().substr(ex->hints.back().size() - 1), "?") << ex->hints.back();
                        if (!ex->integer) {
                            EXPECT_EQ(ex->hints.back().find(printed), std::string::npos) << ex->hints.back() << " / " << printed;
                        }
                        EXPECT_NE(ex->hints.back().find('='), std::string::npos);
                    }
                    EXPECT_EQ(ex->prompt.find('{'), std::string::npos) << ex->prompt;
                    ++checked;
                }
            }
        }
    }
    EXPECT_GE(checked, 40u);
}

TEST(Exercises, LessonsOneToThirteenAndSeventeenHaveAnExercise) {
    std::set<int> with;
    std::size_t total = 0;
    for (const Lesson& lesson : loaded().lessons) {
        const int number = std::stoi(fs::path(lesson.file).filename().string().substr(0, 2));
        for (const LessonStep& s : lesson.steps) {
            if (s.exercise) {
                with.insert(number);
                ++total;
            }
        }
    }
    for (int n = 1; n <= 13; ++n) EXPECT_TRUE(with.count(n)) << "lesson " << n << " has no exercise";
    EXPECT_TRUE(with.count(17));
    EXPECT_GE(total, 14u);
}

// The lesson and step of a shipped exercise by id.
std::pair<const Lesson*, std::size_t> find(const std::string& file, const std::string& id) {
    for (const Lesson& lesson : loaded().lessons) {
        if (fs::path(lesson.file).filename() != file) continue;
        for (std::size_t k = 0; k < lesson.steps.size(); ++k)
            if (lesson.steps[k].exercise && lesson.steps[k].exercise->id == id) return {&lesson, k};
    }
    ADD_FAILURE() << file << "#" << id << " not found";
    return {nullptr, 0};
}

ExerciseInstance instance(const std::string& file, const std::string& id, std::uint64_t seed, Language lang) {
    const auto [lesson, k] = find(file, id);
    if (lesson == nullptr) return {};
    Result<ExerciseInstance> ex = make_exercise(*lesson, k, seed, lang);
    EXPECT_TRUE(ex.ok()) << (ex.ok() ? "" : ex.error().message());
    return ex.ok() ? *ex : ExerciseInstance{};
}

TEST(Exercises, RightAnswersWithEitherDecimalSeparatorInBothLanguages) {
    for (const Language lang : {Language::pt, Language::en}) {
        const ExerciseInstance ex = instance("06-gouraud-scanline.json", "ip-red", 0, lang);
        EXPECT_EQ(ex.key, "06-gouraud-scanline.json#ip-red");
        for (const char mark : {',', '.'}) {
            const ExerciseCheck c = check_answer(ex, typed(ex.expected, 3, mark));
            EXPECT_EQ(c.verdict, Verdict::right) << typed(ex.expected, 3, mark) << ": " << c.message;
            EXPECT_EQ(c.mistake, ExerciseMistake::none);
        }
        // Within the stated tolerance, and just outside it.
        EXPECT_EQ(check_answer(ex, typed(ex.expected + 0.9 * ex.tolerance, 4, '.')).verdict, Verdict::right);
        EXPECT_EQ(check_answer(ex, typed(ex.expected + 0.01, 3, ',')).verdict, Verdict::wrong);
        EXPECT_EQ(check_answer(ex, "  " + typed(ex.expected, 3, ',') + " ").verdict, Verdict::right);
        EXPECT_NE(check_answer(ex, typed(ex.expected, 3, '.')).message.find(lang == Language::pt ? "Certo" : "Right"), std::string::npos);
    }
}

TEST(Exercises, MalformedAnswersAreToldApartFromWrongOnes) {
    const ExerciseInstance ex = instance("06-gouraud-scanline.json", "ip-red", 0, Language::pt);
    for (const char* bad : {"", "   ", "abc", "0,7,2", "0.7.2", "1e3", "0,7x", "-", ",", "0;7"}) {
        const ExerciseCheck c = check_answer(ex, bad);
        EXPECT_EQ(c.verdict, Verdict::malformed) << "\"" << bad << "\"";
        EXPECT_NE(c.message.find("vírgula"), std::string::npos) << c.message;
    }
    EXPECT_EQ(parse_answer("0,726"), 0.726);
    EXPECT_EQ(parse_answer("0.726"), 0.726);
    EXPECT_EQ(parse_answer(",5"), 0.5);
    EXPECT_EQ(parse_answer("-1.25"), -1.25);
    EXPECT_EQ(parse_answer("+7"), 7.0);
    EXPECT_EQ(parse_answer("−0,5"), -0.5);  // the minus sign the hints print
    EXPECT_FALSE(parse_answer("1 000").has_value());
}

// Ask before tell: what an answer hides comes from the vocabulary's derivation table, not from a
// list per lesson: the answer, the weights that sum to one with it, and what is computed from it.
bool hides(const std::vector<vocabulary::Placed>& h, vocabulary::Name n, const std::string& site = "") {
    return std::find(h.begin(), h.end(), vocabulary::Placed{n, site}) != h.end();
}

TEST(Concealment, IpHidesItsColourAndEightBitsButShowsItsInputs) {
    using vocabulary::Name;
    const std::vector<vocabulary::Placed> h = vocabulary::gives_away(Name::Ip, "");
    for (const Name n : {Name::Ip, Name::color, Name::rgba8}) EXPECT_TRUE(hides(h, n)) << vocabulary::name(n);
    for (const Name n : {Name::I4, Name::I5, Name::w4, Name::w5, Name::x4, Name::x5, Name::xp, Name::t})
        EXPECT_FALSE(hides(h, n)) << vocabulary::name(n) << " is what the student needs";
}

TEST(Concealment, AWeightHidesTheOtherWeightAndWhatItWeighs) {
    using vocabulary::Name;
    const std::vector<vocabulary::Placed> h = vocabulary::gives_away(Name::w4, "");
    for (const Name n : {Name::w4, Name::w5, Name::t, Name::Ip, Name::Np_raw, Name::Np, Name::color, Name::rgba8})
        EXPECT_TRUE(hides(h, n)) << vocabulary::name(n);
    EXPECT_TRUE(hides(h, Name::N_dot_L, "p")) << "under Phong the model at p takes Np";
    for (const Name n : {Name::x4, Name::x5, Name::xp, Name::I4, Name::I5}) EXPECT_FALSE(hides(h, n)) << vocabulary::name(n);
}

TEST(Concealment, NDotLAtAVertexHidesThatVertexsColourAndTheIntensitiesInterpolatedFromIt) {
    using vocabulary::Name;
    const std::vector<vocabulary::Placed> h = vocabulary::gives_away(Name::N_dot_L, "1");
    for (const Name n : {Name::N_dot_L, Name::diffuse, Name::Iraw, Name::I}) EXPECT_TRUE(hides(h, n, "1")) << vocabulary::name(n);
    EXPECT_TRUE(hides(h, Name::vertex_I, "1"));
    EXPECT_FALSE(hides(h, Name::vertex_I, "2")) << "another vertex's colour is not computed from it";
    EXPECT_FALSE(hides(h, Name::N_dot_L, "2"));
    for (const Name n : {Name::I4, Name::I5, Name::Ip, Name::color, Name::rgba8}) EXPECT_TRUE(hides(h, n)) << vocabulary::name(n);
    for (const Name n : {Name::N, Name::L, Name::N_dot_H}) EXPECT_FALSE(hides(h, n, "1")) << vocabulary::name(n);
}

TEST(Concealment, AnEightBitChannelHidesOnlyItselfAndShowsTheFloatColour) {
    using vocabulary::Name;
    const std::vector<vocabulary::Placed> h = vocabulary::gives_away(Name::rgba8, "");
    EXPECT_TRUE(hides(h, Name::rgba8));
    EXPECT_FALSE(hides(h, Name::color));
    EXPECT_EQ(h.size(), 1u);
}

TEST(Concealment, TheStepsTextPrintsAQuestionMarkForTheAnswerAtItsPlaceOnly) {
    const ExerciseInstance ex = instance("06-gouraud-scanline.json", "ip-red", 0, Language::pt);
    ASSERT_TRUE(ex.concealment.active());
    EXPECT_TRUE(ex.concealment.at_pixel(ex.focus.x, ex.focus.y));
    EXPECT_FALSE(ex.concealment.at_pixel(ex.focus.x + 1, ex.focus.y));
    const Lesson& lesson = *std::find_if(loaded().lessons.begin(), loaded().lessons.end(),
                                         [](const Lesson& l) { return fs::path(l.file).filename() == "06-gouraud-scanline.json"; });
    std::size_t step = 0;
    while (!lesson.steps[step].exercise || lesson.steps[step].exercise->id != "ip-red") ++step;
    const Scene scene = step_scene(lesson, step);
    Result<Traced> traced = render_traced(scene, focus_filter(ex.focus));
    ASSERT_TRUE(traced.ok());
    const std::string text = "Ip = {Ip.r}; I4 = {I4.r}; w4 = {w4}; rgba8 = {rgba8.r}";
    Result<std::string> open = render_text_at(lesson, step, ex.focus, text, Language::pt, scene, traced->recording, "", &ex.concealment);
    ASSERT_TRUE(open.ok()) << open.error().message();
    Result<std::string> shown = render_text_at(lesson, step, ex.focus, text, Language::pt, scene, traced->recording, "");
    ASSERT_TRUE(shown.ok());
    EXPECT_EQ(open->substr(0, 8), "Ip = ?; ") << *open;
    EXPECT_NE(open->find("rgba8 = ?"), std::string::npos) << *open;
    EXPECT_EQ(open->find("I4 = ?"), std::string::npos) << *open;
    EXPECT_EQ(open->find("w4 = ?"), std::string::npos) << *open;
    EXPECT_EQ(shown->find('?'), std::string::npos) << *shown;
}

TEST(Exercises, SwappedWeightsAreNamed) {
    for (const auto& [file, id] : {std::pair<const char*, const char*>{"05-gouraud-edges.json", "i4-red"},
                                   {"05-gouraud-edges.json", "i5-green"},
                                   {"06-gouraud-scanline.json", "ip-red"},
                                   {"09-phong.json", "n4-x"}}) {
        for (const Language lang : {Language::pt, Language::en}) {
            const ExerciseInstance ex = instance(file, id, 0, lang);
            const auto m = std::find_if(ex.mistakes.begin(), ex.mistakes.end(),
                                        [](const auto& p) { return p.first == ExerciseMistake::swapped_weights; });
            ASSERT_NE(m, ex.mistakes.end()) << file << "#" << id << ": the weights are not equal, so swapping them shows";
            const ExerciseCheck c = check_answer(ex, typed(m->second, 3, lang == Language::pt ? ',' : '.'));
            EXPECT_EQ(c.verdict, Verdict::wrong);
            EXPECT_EQ(c.mistake, ExerciseMistake::swapped_weights) << file << "#" << id << ": " << c.message;
            EXPECT_NE(c.message.find(lang == Language::pt ? "pesos estão trocados" : "weights are swapped"), std::string::npos) << c.message;
        }
    }
}

TEST(Exercises, OtherMistakesAreNamed) {
    struct Case {
        const char* file;
        const char* id;
        ExerciseMistake mistake;
    };
    for (const Case& k : {Case{"09-phong.json", "np-y", ExerciseMistake::not_renormalized},
                          Case{"06-gouraud-scanline.json", "w4", ExerciseMistake::other_weight},
                          Case{"01-illumination.json", "vertex1-power", ExerciseMistake::no_power},
                          Case{"08-mach-bands.json", "last-column", ExerciseMistake::off_by_one}}) {
        const ExerciseInstance ex = instance(k.file, k.id, 0, Language::en);
        const auto m = std::find_if(ex.mistakes.begin(), ex.mistakes.end(), [&](const auto& p) { return p.first == k.mistake; });
        ASSERT_NE(m, ex.mistakes.end()) << k.file << "#" << k.id << " " << to_string(k.mistake);
        // A pixel exercise's mistake is a column on the exercise's row.
        const std::string answer = ex.pixel ? typed(m->second, 0, '.') + ", " + std::to_string(ex.pixel_y) : typed(m->second, ex.integer ? 0 : 4, '.');
        const ExerciseCheck c = check_answer(ex, answer);
        EXPECT_EQ(c.verdict, Verdict::wrong);
        EXPECT_EQ(c.mistake, k.mistake) << k.id << ": " << c.message;
    }
}

TEST(Exercises, TheSameSeedGivesTheSameExerciseAndSeedsVary) {
    const ExerciseInstance a = instance("06-gouraud-scanline.json", "ip-red", 1234, Language::pt);
    const ExerciseInstance b = instance("06-gouraud-scanline.json", "ip-red", 1234, Language::pt);
    EXPECT_EQ(a.prompt, b.prompt);
    EXPECT_EQ(a.expected, b.expected);
    EXPECT_EQ(a.focus.x, b.focus.x);
    std::set<double> values;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) values.insert(instance("06-gouraud-scanline.json", "ip-red", seed, Language::en).expected);
    EXPECT_GE(values.size(), 4u) << "classmates with different seeds get different numbers";
    // Seed 0 is the step's own pixel: the lesson's text and the exercise agree.
    const auto [lesson, k] = find("06-gouraud-scanline.json", "ip-red");
    ASSERT_NE(lesson, nullptr);
    EXPECT_EQ(exercise_focus(*lesson, k, 0).x, lesson->steps[k].show.x);
}

TEST(Exercises, ReadingRejectsBadExercisesAtTheirPlace) {
    const std::string head = R"({"format": "shadestep-lesson", "title": {"pt": "Mini", "en": "Mini"},
      "scene": "scenes/deck-triangle.json",
      "steps": [{"title": {"pt": "Passo", "en": "Step"}, "text": {"pt": "PT", "en": "EN"}, "method": "gouraud",
                 "show": {"pixel": [8, 4]}, "exercise": )";
    auto parse = [&](const std::string& exercise) { return parse_lesson(head + exercise + "}]}", "mini.json", kLessons); };
    const std::string prompt = R"("prompt": {"pt": "Quanto?", "en": "How much?"})";
    EXPECT_TRUE(parse(R"({"id": "a", "answer": "Ip.r", "vary": {"pixels": [[7, 4]]}, )" + prompt + "}").ok());
    struct Bad {
        std::string exercise, place, reason;
    };
    for (const Bad& b : std::vector<Bad>{
             {R"({"id": "A b", "answer": "Ip.r", )" + prompt + "}", "/steps/0/exercise/id", "expected an id"},
             {R"({"id": "a", "answer": "Ip", )" + prompt + "}", "/steps/0/exercise/answer", "name one component"},
             {R"({"id": "a", "answer": "Zz.r", )" + prompt + "}", "/steps/0/exercise/answer", "is not an exercise answer"},
             {R"({"id": "a", "answer": "Np.x", )" + prompt + "}", "/steps/0/exercise/answer", "exists only under method \"phong\""},
             {R"({"id": "a", "answer": "Ip.r", "vary": {"rows": [3]}, )" + prompt + "}", "/steps/0/exercise/vary/rows", "a step that shows a scanline"},
             {R"({"id": "a", "answer": "Ip.r", "hints": [{"pt": "a", "en": "a"}, {"pt": "b", "en": "b"}, {"pt": "c", "en": "c"}], )" + prompt + "}",
              "/steps/0/exercise/hints", "at most 2 hints"},
             {R"({"id": "a", "answer": "Ip.r", "prompt": {"pt": "Quanto vale 255?", "en": "How much?"}})", "/steps/0/exercise/prompt/pt", "typed by hand"},
         }) {
        const Result<Lesson> r = parse(b.exercise);
        ASSERT_FALSE(r.ok()) << b.exercise;
        EXPECT_EQ(r.error().place, b.place) << r.error().message();
        EXPECT_NE(r.error().reason.find(b.reason), std::string::npos) << r.error().message();
    }
}

}  // namespace
}  // namespace shadestep
