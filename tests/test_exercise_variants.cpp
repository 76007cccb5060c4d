// Exercise variants: every exercise varies with the seed, or its file says why
// it cannot ("fixed"); every variant a seed can pick builds, sits at a valid place (a pixel
// strictly between points 4 and 5, a row the step's polygon covers), and keeps every known
// mistake recognisable: the value each mistake gives, recomputed here from the deck's formulas
// with the variant's recorded inputs, lies more than twice the tolerance from the right answer
// (at w4 = w5 = 0,5 the swapped weights give the right answer and could never be diagnosed).
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace shadestep {
namespace {

namespace fs = std::filesystem;

const std::vector<Lesson>& lessons() {
    static const std::vector<Lesson> all = [] {
        std::vector<fs::path> files;
        for (const fs::directory_entry& e : fs::directory_iterator(fs::path(SHADESTEP_LESSONS)))
            if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        std::vector<Lesson> out;
        for (const fs::path& f : files) {
            Result<Lesson> r = load_lesson(f);
            EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
            if (r) out.push_back(std::move(r).value());
        }
        return out;
    }();
    return all;
}

// A seed that picks each variant of the exercise (seed 0 picks variant 0); ~0 where none does.
std::vector<std::uint64_t> seeds_for_every_variant(const Lesson& lesson, std::size_t step) {
    const ExerciseSpec& e = *lesson.steps[step].exercise;
    std::vector<std::uint64_t> seeds(1 + e.pixels.size() + e.rows.size(), ~std::uint64_t(0));
    seeds[0] = 0;
    for (std::uint64_t s = 1; s < 5000; ++s) {
        const std::size_t v = exercise_variant(lesson, step, s);
        if (seeds[v] == ~std::uint64_t(0)) seeds[v] = s;
    }
    return seeds;
}

// The recorded inputs at one variant's focus.
struct Inputs {
    const Lesson& lesson;
    std::size_t step;
    const Focus& focus;
    const Scene& scene;
    const Recording& recording;
    std::string* missing;  // the first expression that did not resolve
    double operator()(const std::string& expr) const {
        Result<double> r = placeholder_value(lesson, step, focus, expr, scene, recording);
        if (!r && missing->empty()) *missing = expr + ": " + r.error().reason;
        return r ? *r : std::nan("");
    }
};

struct Split {
    std::string base, c, site;  // "Ip", ".r", "" / "N.H^ns", "", "@p"
};
Split split(const std::string& answer) {
    Split s;
    const std::size_t at = answer.find('@');
    std::string name = answer.substr(0, at);
    if (at != std::string::npos) s.site = answer.substr(at);
    if (name.size() > 2 && name[name.size() - 2] == '.' && name.find('^') == std::string::npos && name != "N.L") {
        s.c = name.substr(name.size() - 2);
        name.resize(name.size() - 2);
    }
    s.base = name;
    return s;
}

int component(const std::string& c) { return c == ".x" || c == ".r" ? 0 : c == ".y" || c == ".g" ? 1 : 2; }

// The known mistakes for the answer, from the deck's formulas (not from the core's list).
std::vector<std::pair<std::string, double>> known_mistakes(const std::string& answer, const Inputs& v) {
    const Split a = split(answer);
    std::vector<std::pair<std::string, double>> out;
    if (a.base == "I4" || a.base == "I5" || a.base == "N4" || a.base == "N5") {
        // I4 = (y4 − y2)/(y1 − y2) I1 + (y1 − y4)/(y1 − y2) I2; swapped: each end by its own distance.
        const std::string p = a.base.substr(1), q = a.base.substr(0, 1);
        const int top = int(v("top" + p)), bottom = int(v("bottom" + p));
        const double y = v("y" + p), y_top = v("y" + std::to_string(top)), y_bottom = v("y" + std::to_string(bottom));
        const double w_top = (y - y_bottom) / (y_top - y_bottom);
        out.push_back({"swapped weights", (1 - w_top) * v(q + std::to_string(top) + a.c) + w_top * v(q + std::to_string(bottom) + a.c)});
    } else if (a.base == "Ip") {
        const double x4 = v("x4"), x5 = v("x5"), xp = v("xp");
        const double w4 = (x5 - xp) / (x5 - x4), w5 = (xp - x4) / (x5 - x4);
        out.push_back({"swapped weights", w5 * v("I4" + a.c) + w4 * v("I5" + a.c)});
    } else if (a.base == "Np") {
        const double x4 = v("x4"), x5 = v("x5"), xp = v("xp");
        const double w4 = (x5 - xp) / (x5 - x4), w5 = (xp - x4) / (x5 - x4);
        const glm::dvec3 n4(v("N4.x"), v("N4.y"), v("N4.z")), n5(v("N5.x"), v("N5.y"), v("N5.z"));
        const int k = component(a.c);
        out.push_back({"not renormalized", (w4 * n4 + w5 * n5)[k]});
        out.push_back({"swapped weights", glm::normalize(w5 * n4 + w4 * n5)[k]});
    } else if (a.base == "w4" || a.base == "w5") {
        const double x4 = v("x4"), x5 = v("x5"), xp = v("xp");
        out.push_back({"the other weight", a.base == "w4" ? (xp - x4) / (x5 - x4) : (x5 - xp) / (x5 - x4)});
    } else if (a.base == "N.H^ns") {
        const double nh = v("N.H" + a.site);
        out.push_back({"no power (N·H)", nh});
        out.push_back({"N·H times ns", nh * v("ns")});
    } else if (a.base == "rgba8") {
        const double c = std::clamp(v("color" + a.c), 0.0, 1.0);
        out.push_back({"truncated", std::floor(255 * c)});
        out.push_back({"times 256", std::floor(256 * c)});
    } else if (a.base == "x_begin") {
        const double x = std::ceil(v("x4") - 0.5);
        out.push_back({"one column left", x - 1});
        out.push_back({"one column right", x + 1});
    } else if (a.base == "x_last") {
        out.push_back({"x_end itself", std::ceil(v("x5") - 0.5)});
    }
    // N.L has no known mistake today.
    return out;
}

std::string where(const Lesson& lesson, const ExerciseSpec& e, const Focus& f, std::size_t variant) {
    std::ostringstream s;
    s << fs::path(lesson.file).filename().string() << "#" << e.id << " variant " << variant << " at ";
    if (f.kind == FocusKind::pixel) s << "pixel (" << f.x << ", " << f.y << ")";
    else if (f.kind == FocusKind::scanline) s << "row " << f.y;
    else s << "polygon " << (f.polygon ? long(*f.polygon) : -1L);
    return s.str();
}

// One variant: it builds, its place is valid, every known mistake is told apart. Returns the
// expected value (NaN when the variant failed).
double check_variant(const Lesson& lesson, std::size_t k, std::uint64_t seed, std::size_t variant) {
    const ExerciseSpec& e = *lesson.steps[k].exercise;
    const Scene scene = step_scene(lesson, k);
    const Focus focus = exercise_focus(lesson, k, seed);
    const std::string at = where(lesson, e, focus, variant);
    Result<Traced> traced = render_traced(scene, focus_filter(focus));
    if (!traced) {
        ADD_FAILURE() << at << ": " << traced.error().message();
        return std::nan("");
    }
    Result<ExerciseInstance> ex = make_exercise(lesson, k, seed, Language::pt, scene, traced->recording);
    if (!ex) {
        ADD_FAILURE() << at << ": " << ex.error().message();
        return std::nan("");
    }
    std::string missing;
    const Inputs v{lesson, k, focus, scene, traced->recording, &missing};
    if (focus.kind == FocusKind::pixel && lesson.steps[k].method != Method::flat && e.answer != "choice") {
        // Strictly between points 4 and 5: each end weighs something. (A choice of statements is
        // about the place itself, a pixel centre on an edge among them: no weight is asked.)
        const double w4 = v("w4");
        EXPECT_TRUE(w4 > 1e-6 && w4 < 1 - 1e-6) << at << ": w4 = " << w4 << " (the pixel must lie strictly between points 4 and 5)";
    }
    for (const auto& [mistake, value] : known_mistakes(e.answer, v)) {
        EXPECT_GT(std::fabs(value - ex->expected), 2 * ex->tolerance + 1e-9)
            << at << ": the mistake \"" << mistake << "\" gives " << value << ", the answer is " << ex->expected
            << " (tolerance " << ex->tolerance << "): a student who makes it would be told right, or not told why";
    }
    EXPECT_TRUE(missing.empty()) << at << ": " << missing;
    return ex->expected;
}

TEST(ExerciseVariants, EveryVariantBuildsAndKeepsEveryKnownMistakeRecognisable) {
    std::size_t exercises = 0, variants = 0;
    for (const Lesson& lesson : lessons()) {
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            if (!lesson.steps[k].exercise) continue;
            const ExerciseSpec& e = *lesson.steps[k].exercise;
            ++exercises;
            const std::vector<std::uint64_t> seeds = seeds_for_every_variant(lesson, k);
            std::set<long long> values;  // the expected values, to the printed precision
            for (std::size_t i = 0; i < seeds.size(); ++i) {
                ASSERT_NE(seeds[i], ~std::uint64_t(0)) << lesson.file << e.place << ": no seed picks variant " << i;
                ASSERT_EQ(exercise_variant(lesson, k, seeds[i]), i);
                const double expected = check_variant(lesson, k, seeds[i], i);
                if (std::isfinite(expected)) values.insert(std::llround(expected * 1000));
                ++variants;
            }
            if (!e.fixed) {
                EXPECT_GE(seeds.size(), 3u) << lesson.file << "#" << e.id << ": at least three variants (the step's own and two from \"vary\")";
                EXPECT_GE(values.size(), 2u) << lesson.file << "#" << e.id << ": classmates with different seeds get the same number";
            }
        }
    }
    EXPECT_GE(exercises, 30u);
    EXPECT_GE(variants, 3 * exercises);
}

TEST(ExerciseVariants, NoVariantRepeatsAPlace) {
    for (const Lesson& lesson : lessons()) {
        for (const LessonStep& s : lesson.steps) {
            if (!s.exercise) continue;
            const ExerciseSpec& e = *s.exercise;
            std::set<std::pair<int, int>> seen;
            if (s.show.kind == FocusKind::pixel || s.show.kind == FocusKind::scanline) seen.insert({s.show.x, s.show.y});
            for (const auto& p : e.pixels) EXPECT_TRUE(seen.insert({p[0], p[1]}).second) << lesson.file << "#" << e.id << ": pixel (" << p[0] << ", " << p[1] << ") twice";
            for (const int y : e.rows) EXPECT_TRUE(seen.insert({s.show.x, y}).second) << lesson.file << "#" << e.id << ": row " << y << " twice";
        }
    }
}

TEST(ExerciseVariants, AnExerciseThatCannotVarySaysWhy) {
    for (const Lesson& lesson : lessons()) {
        for (const LessonStep& s : lesson.steps) {
            if (!s.exercise) continue;
            const ExerciseSpec& e = *s.exercise;
            EXPECT_TRUE(e.fixed.has_value() != (!e.pixels.empty() || !e.rows.empty()))
                << lesson.file << "#" << e.id << ": \"vary\" or \"fixed\", exactly one";
            if (e.fixed) {
                EXPECT_FALSE(e.fixed->pt.empty());
                EXPECT_FALSE(e.fixed->en.empty());
            }
        }
    }
}

TEST(ExerciseVariants, TheReaderRefusesAnExerciseWithNeitherVaryNorFixedOrWithBoth) {
    const std::string head = R"({"format": "shadestep-lesson", "title": {"pt": "Mini", "en": "Mini"},
      "scene": "scenes/deck-triangle.json",
      "steps": [{"title": {"pt": "Passo", "en": "Step"}, "text": {"pt": "PT", "en": "EN"}, "method": "gouraud",
                 "show": {"pixel": [8, 4]}, "exercise": {"id": "a", "answer": "Ip.r", "prompt": {"pt": "Quanto?", "en": "How much?"})";
    auto parse = [&](const std::string& rest) { return parse_lesson(head + rest + "}}]}", "mini.json", fs::path(SHADESTEP_LESSONS)); };
    const std::string fixed = R"("fixed": {"pt": "O enunciado fala deste pixel.", "en": "The question is about this pixel."})";
    EXPECT_TRUE(parse(R"(, "vary": {"pixels": [[7, 4], [9, 4]]})").ok());
    const Result<Lesson> with_fixed = parse(", " + fixed);
    ASSERT_TRUE(with_fixed.ok()) << with_fixed.error().message();
    ASSERT_TRUE(with_fixed->steps[0].exercise->fixed.has_value());
    EXPECT_EQ(with_fixed->steps[0].exercise->fixed->en, "The question is about this pixel.");

    const Result<Lesson> neither = parse("");
    ASSERT_FALSE(neither.ok());
    EXPECT_EQ(neither.error().place, "/steps/0/exercise") << neither.error().message();
    EXPECT_NE(neither.error().reason.find("\"fixed\""), std::string::npos) << neither.error().message();

    const Result<Lesson> both = parse(R"(, "vary": {"pixels": [[7, 4]]}, )" + fixed);
    ASSERT_FALSE(both.ok());
    EXPECT_EQ(both.error().place, "/steps/0/exercise/fixed") << both.error().message();
    EXPECT_NE(both.error().reason.find("not both"), std::string::npos) << both.error().message();

    const Result<Lesson> number = parse(R"(, "fixed": {"pt": "Só 255.", "en": "Only one."})");
    ASSERT_FALSE(number.ok()) << "the number rule applies to the reason too";
    EXPECT_EQ(number.error().place, "/steps/0/exercise/fixed/pt") << number.error().message();

    const Result<Lesson> empty = parse(R"(, "fixed": {"pt": " ", "en": "x"})");
    EXPECT_FALSE(empty.ok());
}

}  // namespace
}  // namespace shadestep
