// Ask before tell (TEACHING.md): while a lesson step's exercise is open, the value it asks for is
// nowhere on the screen: not in the step's text, the exercise's prompt and hints (all unfolded),
// the inspector's formulas, or the stage's hovered value. Every exercise of every lesson, at seed
// 0 and three other seeds, in both languages, drawn headless at 1280x800; the drawn characters are
// scanned for every number within the exercise's tolerance of its answer. The view follows the
// seed: the recording step shown is the exercise's own pixel or scanline. Solved or revealed (R),
// the answer is shown.
#include "headless_suite.hpp"
#include "text_numbers.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/stepping.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

namespace fs = std::filesystem;

using testing::lesson_files;


// Where the window prints an integer the exercises ask for: the 8-bit value after "->", a
// column after "x=" or "..".
bool integer_drawn(const std::string& drawn, long value) {
    const std::string v = std::to_string(value);
    for (const std::string& before : {std::string("->"), std::string("x="), std::string("..")}) {
        for (std::size_t at = drawn.find(before + v); at != std::string::npos; at = drawn.find(before + v, at + 1)) {
            const std::size_t end = at + before.size() + v.size();
            if (end >= drawn.size() || !std::isdigit(static_cast<unsigned char>(drawn[end]))) return true;
        }
    }
    return false;
}

using AskBeforeTell = testing::HeadlessSuite<1280, 800>;

TEST_F(AskBeforeTell, NoExercisesAnswerIsOnTheScreenBeforeItIsAnsweredAtAnySeed) {
    std::size_t checked = 0;
    for (const fs::path& file : lesson_files()) {
        Result<Lesson> lesson = load_lesson(file);
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        for (std::size_t k = 0; k < lesson->steps.size(); ++k) {
            if (!lesson->steps[k].exercise) continue;
            for (const std::uint64_t seed : {std::uint64_t(0), std::uint64_t(7), std::uint64_t(42), std::uint64_t(1234)}) {
                for (const Language lang : {Language::pt, Language::en}) {
                    Session session;
                    AppState state;
                    WorkspaceCache cache;
                    LessonPlayer player;
                    state.view.lang = lang;
                    state.view.exercise_seed = seed;
                    ASSERT_TRUE(player.open(file, k, session, &state.view).ok()) << file;
                    session.wait_idle();
                    frames(session, state, cache, 2, &player);
                    ASSERT_TRUE(player.exercise.instance) << file.filename() << " step " << k + 1 << ": " << player.exercise.error;
                    player.exercise.hints_shown = kMaxExerciseHints + 1;  // every hint unfolded
                    frames(session, state, cache, 2, &player);
                    const std::string drawn = drawn_text();
                    const ExerciseInstance& ex = *player.exercise.instance;
                    const std::string where = file.filename().string() + " step " + std::to_string(k + 1) + " (" + ex.answer +
                                              ") seed " + std::to_string(seed) + (lang == Language::pt ? " pt" : " en");
                    // The view follows the seed: the recording shows the exercise's own place.
                    if (ex.focus.kind == FocusKind::pixel) {
                        ASSERT_TRUE(session.view().traced);
                        const StepContext c = context_of(session.view().traced->recording, state.view.step);
                        ASSERT_TRUE(c.pixel) << where;
                        const PixelTrace px = explain_pixel(session.view().traced->recording, *c.pixel);
                        EXPECT_EQ(px.sample.x, ex.focus.x) << where;
                        EXPECT_EQ(px.sample.y, ex.focus.y) << where;
                    }
                    // A choice shows its options, the right one among them: the drawn text without them.
                    std::string shown = drawn;
                    for (const ExerciseInstance::Option& o : ex.options) {
                        std::string option = exercise_option_text(ex, o);
                        option.erase(std::remove(option.begin(), option.end(), ' '), option.end());
                        for (std::size_t at = shown.find(option); at != std::string::npos; at = shown.find(option)) shown.erase(at, option.size());
                    }
                    if (ex.integer) {
                        EXPECT_FALSE(integer_drawn(shown, std::lround(ex.expected))) << where << " shows " << ex.expected << ":\n" << drawn;
                    } else {
                        for (const double v : testing_text::numbers_in(shown, lang, testing_text::Numbers::with_decimals)) {
                            EXPECT_GT(std::fabs(v - ex.expected), ex.tolerance + 1e-9)
                                << where << ": " << v << " is on the screen, the answer is " << ex.expected << "\n" << drawn;
                        }
                    }
                    ++checked;
                }
            }
        }
    }
    EXPECT_GE(checked, 8u * 21u);
}

TEST_F(AskBeforeTell, SolvedOrRevealedTheAnswerIsShown) {
    Session session;
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    const fs::path file = fs::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json";
    ASSERT_TRUE(player.open(file, 1, session, &state.view).ok());
    session.wait_idle();
    frames(session, state, cache, 2, &player);
    ASSERT_TRUE(player.exercise.instance);
    ASSERT_NE(player.concealment(state.view), nullptr);
    const std::string answer = format_number(player.exercise.instance->expected, 3, Language::pt);
    EXPECT_FALSE(testing::contains(drawn_text(), answer));
    keys_.push_back(Key::reveal_answer);
    frames(session, state, cache, 2, &player);
    EXPECT_EQ(player.concealment(state.view), nullptr);
    EXPECT_EQ(state.view.revealed_exercises.count(player.exercise.instance->key), 1u);
    EXPECT_EQ(state.view.solved_exercises.count(player.exercise.instance->key), 0u) << "revealed is not solved";
    EXPECT_TRUE(testing::contains(drawn_text(), answer)) << drawn_text();
}

}  // namespace
}  // namespace shadestep::ui
