// Lesson steps built on the term maps and the pixel history, asked before told: a step with a
// "map" opens the Maps tab on its quantity; while its exercise ("hides": ["map"]) is open the tab
// shows one line instead of the map (and no control to make it), and once answered (here: R,
// revealed) the map is the core's compute_term_map of the step's scene, value for value. A step
// whose exercise hides the pixel's history shows the inspector's history header with one line,
// and the history's lines (the fill rule's verdicts) once answered. Every such step of every
// lesson, in both languages.
#include "headless_suite.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/pixel_history.hpp"
#include "shadestep/term_map.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/strings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

namespace fs = std::filesystem;

using testing::lesson_files;

std::string no_spaces(std::string s) {
    s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
    return s;
}

using LessonMapsAndHistory = testing::HeadlessSuite<1280, 800>;

TEST_F(LessonMapsAndHistory, AStepsMapWaitsForTheAnswerAndIsThenTheCoresMap) {
    std::size_t steps = 0;
    for (const fs::path& file : lesson_files()) {
        Result<Lesson> lesson = load_lesson(file);
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        for (std::size_t k = 0; k < lesson->steps.size(); ++k) {
            const LessonStep& step = lesson->steps[k];
            if (!step.map) continue;
            ASSERT_TRUE(step.panels.maps);
            const Result<TermMap> want = compute_term_map(step_scene(*lesson, k), *step.map);
            ASSERT_TRUE(want.ok()) << file.filename() << " step " << k + 1 << ": " << want.error().message();
            for (const Language lang : {Language::pt, Language::en}) {
                const std::string where = file.filename().string() + " step " + std::to_string(k + 1) + (lang == Language::pt ? " pt" : " en");
                Session session;
                AppState state;
                WorkspaceCache cache;
                LessonPlayer player;
                state.view.lang = lang;
                ASSERT_TRUE(player.open(file, k, session, &state.view).ok()) << where;
                session.wait_idle();
                frames(session, state, cache, 3, &player);
                EXPECT_EQ(state.view.tab, Tab::maps) << where;
                EXPECT_TRUE(state.view.maps.spec == *step.map) << where;
                const bool hidden = step.exercise && step.exercise->hides_map;
                const std::string notice = no_spaces(tr(lang, Text::maps_after_answer));
                if (hidden) {
                    ASSERT_NE(player.concealment(state.view), nullptr) << where;
                    const std::string drawn = drawn_text();
                    EXPECT_TRUE(testing::contains(drawn, notice)) << where << ": no \"" << notice << "\" in\n" << drawn;
                    EXPECT_FALSE(cache.maps.map || cache.maps.pending) << where << ": the map was made before the answer";
                    keys_.push_back(Key::reveal_answer);
                    frames(session, state, cache, 2, &player);
                    EXPECT_EQ(player.concealment(state.view), nullptr) << where;
                }
                cache.maps.wait();
                frames(session, state, cache, 2, &player);
                ASSERT_TRUE(cache.maps.map) << where << ": " << cache.maps.error;
                EXPECT_EQ(cache.maps.map->value, want->value) << where;
                EXPECT_FALSE(testing::contains(drawn_text(), notice)) << where;
                ++steps;
            }
        }
    }
    EXPECT_GE(steps, 2u * 3u);  // lessons 07, 10 and 15
}

TEST_F(LessonMapsAndHistory, APixelsHistoryWaitsForTheAnswerOnASharedEdge) {
    std::size_t steps = 0;
    for (const fs::path& file : lesson_files()) {
        Result<Lesson> lesson = load_lesson(file);
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        for (std::size_t k = 0; k < lesson->steps.size(); ++k) {
            const LessonStep& step = lesson->steps[k];
            if (!step.exercise || !step.exercise->hides_history) continue;
            ASSERT_EQ(step.show.kind, FocusKind::pixel);
            // The step is about a centre two polygons share: one draws it, the other's fill rule leaves it out.
            const Result<PixelHistory> h = pixel_history(step_scene(*lesson, k), step.show.x, step.show.y);
            ASSERT_TRUE(h.ok()) << h.error().message();
            EXPECT_EQ(h->covering(), 1u) << file.filename() << " step " << k + 1;
            ASSERT_GE(h->entries.size(), 2u) << file.filename() << " step " << k + 1;
            for (const Language lang : {Language::pt, Language::en}) {
                const std::string where = file.filename().string() + " step " + std::to_string(k + 1) + (lang == Language::pt ? " pt" : " en");
                Session session;
                AppState state;
                WorkspaceCache cache;
                LessonPlayer player;
                state.view.lang = lang;
                ASSERT_TRUE(player.open(file, k, session, &state.view).ok()) << where;
                session.wait_idle();
                frames(session, state, cache, 3, &player);
                state.view.inspector.scroll_lines = 200;  // the history closes the inspector: to its end (J)
                frames(session, state, cache, 2, &player);
                const std::string notice = no_spaces(tr(lang, Text::history_after_answer));
                // The history's first line: how many polygons cover the centre.
                const std::string rule = lang == Language::pt ? "cobremocentro" : "coverthecentre";
                EXPECT_TRUE(testing::contains(drawn_text(), notice)) << where << "\n" << drawn_text();
                EXPECT_FALSE(testing::contains(drawn_text(), rule)) << where << ": the history is shown before the answer";
                keys_.push_back(Key::reveal_answer);
                frames(session, state, cache, 3, &player);
                state.view.inspector.scroll_lines = 200;
                frames(session, state, cache, 2, &player);
                EXPECT_FALSE(testing::contains(drawn_text(), notice)) << where;
                EXPECT_TRUE(testing::contains(drawn_text(), rule)) << where << "\n" << drawn_text();
                ++steps;
            }
        }
    }
    EXPECT_GE(steps, 2u);  // lesson 14
}

// R reveals a choice of statements that hides nothing on screen too (it said "this step has no
// exercise"), and says so once it is answered.
TEST_F(LessonMapsAndHistory, RRevealsAChoiceOfStatementsAndSaysWhenItIsAnswered) {
    const fs::path file = fs::path(SHADESTEP_LESSONS) / "17-deck-programs.json";
    Result<Lesson> lesson = load_lesson(file);
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    std::size_t k = 0;
    while (k < lesson->steps.size() && !(lesson->steps[k].exercise && lesson->steps[k].exercise->answer == "choice")) ++k;
    ASSERT_LT(k, lesson->steps.size());
    for (const Language lang : {Language::pt, Language::en}) {
        Session session;
        AppState state;
        WorkspaceCache cache;
        LessonPlayer player;
        state.view.lang = lang;
        ASSERT_TRUE(player.open(file, k, session, &state.view).ok());
        session.wait_idle();
        frames(session, state, cache, 3, &player);
        ASSERT_TRUE(player.exercise.instance);
        EXPECT_EQ(player.concealment(state.view), nullptr) << "a choice of statements hides nothing on screen";
        keys_.push_back(Key::reveal_answer);
        frames(session, state, cache, 1, &player);
        EXPECT_EQ(state.view.revealed_exercises.count(player.exercise.instance->key), 1u);
        EXPECT_EQ(state.message, format(tr(lang, Text::message_revealed), player.exercise.instance->answer.c_str()));
        keys_.push_back(Key::reveal_answer);
        frames(session, state, cache, 1, &player);
        EXPECT_EQ(state.message, tr(lang, Text::message_exercise_answered));
    }
}

}  // namespace
}  // namespace shadestep::ui
