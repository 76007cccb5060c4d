// The exercise of a lesson step: the question filled at the seed's variant, an answer
// field that works from the keyboard (Enter checks), the verdict the core gives, hints one at a
// time (the last one: the formula with the numbers), the seed the student types or the app
// picks, and which exercises of the lesson were solved (ViewState::solved_exercises, saved in the
// state file). Data / View / Result: the panel changes only its view; the caller applies the
// result to the state.
#pragma once

#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/trace.hpp"
#include "shadestep/ui/stage.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

namespace shadestep::ui {

class LessonPlayer;
class Session;
struct AppState;

struct ExerciseData {
    const Lesson* lesson = nullptr;
    std::size_t step = 0;
    const Scene* scene = nullptr;          // the session's scene (the step's)
    const Recording* recording = nullptr;  // its full recording; null: not rendered yet
    std::uint64_t generation = 0;          // the session's snapshot generation (a new render rebuilds)
    Language lang = Language::pt;
    std::uint64_t seed = 0;                // ViewState::exercise_seed (0: the step's own pixel)
    const std::set<std::string>* solved = nullptr;    // ViewState::solved_exercises
    const std::set<std::string>* revealed = nullptr;  // ViewState::revealed_exercises
    // The stage's last click (ViewState::stage.picked): a pixel exercise takes it as the answer.
    const PixelPick* picked = nullptr;
};

struct ExerciseView {
    std::array<char, 64> input{};        // the answer as typed
    std::array<char, 24> seed_text{};    // the seed field
    std::size_t hints_shown = 0;
    std::optional<ExerciseCheck> last;   // the last verdict (cleared when the exercise changes)
    bool focus_input = false;            // put the keyboard in the answer field on the next frame
    bool release_input = false;          // this frame the field gives the keyboard back (Esc, Tab), whatever asked for it
    // The exercise built for (lesson, step, seed, language, generation).
    std::optional<ExerciseInstance> instance;
    std::string error;
    const Lesson* built_lesson = nullptr;
    std::size_t built_step = 0;
    std::uint64_t built_seed = 0;
    Language built_lang = Language::pt;
    std::uint64_t built_generation = ~std::uint64_t(0);
    std::optional<PixelPick> seen_pick;  // the click a pixel exercise last took (a new click answers)
};

struct ExerciseResult {
    std::optional<std::string> solved;   // this exercise's key, answered right just now
    std::optional<std::uint64_t> seed;   // the student typed or asked for another seed
    std::optional<std::string> revealed; // this exercise's key: the student asked to see the answer
};

// Without ImGui: rebuild the instance when the data changed; check the typed answer (a pixel
// exercise: a new click on the stage is typed as "x, y" and checked).
void refresh_exercise(const ExerciseData& data, ExerciseView* view);
ExerciseResult submit_answer(const ExerciseData& data, ExerciseView* view);
// The number of exercises in the lesson and how many of them `solved` holds.
std::pair<std::size_t, std::size_t> exercise_progress(const Lesson& lesson, const std::set<std::string>& solved);
// The exercise's answer as the panel shows it once solved or revealed: "Ip.r = 0,794".
std::string shown_answer(const ExerciseInstance& ex);

// Draws the exercise (nothing when the step has none) into the current window.
ExerciseResult ExercisePanel(const ExerciseData& data, ExerciseView* view);

// The lesson panel's one call: the current step's exercise from the player and the session,
// its result applied to the state.
void LessonExercise(LessonPlayer& player, const Session& session, AppState* state);

}  // namespace shadestep::ui
