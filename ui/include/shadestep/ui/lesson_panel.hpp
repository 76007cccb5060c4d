// Lessons in the visualizer: the lesson set of a folder, a player that applies a lesson step to
// the session and the view (the step's scene with its method and overrides, the recording step
// of its polygon / scanline / pixel, its profile line, its panels), and the panel that shows the
// lesson's title, the step's narrative with its placeholders filled by the core, its questions,
// the navigation and the language switch. The same player drives the headless export.
#pragma once

#include "shadestep/lesson.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/exercise_panel.hpp"
#include "shadestep/ui/session.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::ui {

// One file of a lesson folder.
struct LessonEntry {
    std::filesystem::path file;
    LocalText title;        // empty when it did not load
    std::size_t steps = 0;
    std::string error;      // the loader's message ("" = it loads)
    InputError load_error;  // the same, for the panel's words in the student's language (error_words.hpp)
};
// Every *.json of `dir` in name order (the teaching order), loaded for its title. A file that
// does not load stays in the list with its error (the panel shows it; opening it says why).
std::vector<LessonEntry> list_lessons(const std::filesystem::path& dir);

// True when the file is a lesson ("format": "shadestep-lesson"), not a scene.
bool is_lesson_file(const std::filesystem::path& path);

// The scene document a step renders: the lesson's (or the step's own) scene, a path read from
// the lesson's folder or the inline object, with the step's method and shading overrides
// written in - so parse_scene of it equals step_scene(lesson, step).
struct StepDocument {
    nlohmann::json doc;
    std::string name;                 // for messages: the scene file, or "LESSON.json:/steps/3/scene"
    std::filesystem::path base_dir;   // where its OBJ paths resolve
};
Result<StepDocument> step_document(const Lesson& lesson, const nlohmann::json& lesson_json, const std::filesystem::path& lesson_file,
                                   std::size_t step);

// The step's texts with the placeholders filled, in one language.
struct StepTexts {
    std::string title;
    std::string text;
    struct QA {
        std::string prompt, answer;
    };
    std::vector<QA> questions;
    std::string error;  // why the numbers could not be filled ("" = filled)
    bool ready = false; // false while the step's render is still running
};

class LessonPlayer {
public:
    // Open a lesson at a step (clamped): loads and validates it, opens the step's scene in the
    // session and points the view at the step. On error the current lesson stays.
    Result<bool> open(const std::filesystem::path& file, std::size_t step, Session& session, ViewState* state);
    // Move to step k of the current lesson (clamped). False when there is no lesson.
    bool go_to(std::size_t step, Session& session, ViewState* state);
    bool next_step(Session& session, ViewState* state);      // false at the last step
    bool previous_step(Session& session, ViewState* state);  // false at the first
    // The next / previous lesson of the catalog that loads (false when there is none).
    bool next_lesson(Session& session, ViewState* state);
    bool previous_lesson(Session& session, ViewState* state);

    // Once a frame, after session.poll(): once the step's render has landed, move the view to
    // the step's polygon / scanline / pixel (once), and fill the texts for the recording shown.
    void update(Session& session, ViewState* state);

    bool has_lesson() const { return lesson_ != nullptr; }
    // A scene of the student's own was opened in the session (open_user_file): the lesson is set
    // aside - no focus, no texts, nothing hidden - until go_to (or another lesson) applies a step
    // again. `scene_name` is the scene's file name, for the panel's line.
    void detach(std::string scene_name);
    bool detached() const { return !detached_scene_.empty(); }
    const std::string& detached_scene() const { return detached_scene_; }
    const Lesson* lesson() const { return lesson_.get(); }
    const std::filesystem::path& file() const { return file_; }
    std::size_t step() const { return step_; }
    std::size_t step_count() const { return lesson_ ? lesson_->steps.size() : 0; }
    const StepTexts& texts() const { return texts_; }
    // The focus is waiting for the step's render.
    bool focus_pending() const { return pending_focus_; }
    // What the step shows: its exercise's variant for the student's seed (the view follows the
    // question), else the step's own focus.
    Focus shown_focus(const ViewState& state) const;
    // What the window hides while the step's exercise is open (built, neither solved nor
    // revealed): null when nothing is hidden.
    const Concealment* concealment(const ViewState& state) const;
    // Keep the saved recording step (a state file): the step's focus is not applied.
    void keep_recording_step() { pending_focus_ = false; }
    // The recording step the lesson step points at (its polygon, scanline or
    // pixel), once applied; the view has left it when the recording shows another step. Enter then
    // returns to it (return_to_step) instead of going on to the next lesson step.
    std::optional<std::size_t> focus_step() const { return focus_step_; }
    bool away(const ViewState& state) const { return focus_step_ && state.step != *focus_step_; }
    void return_to_step(ViewState* state) const;

    void set_catalog(std::vector<LessonEntry> catalog) { catalog_ = std::move(catalog); }
    const std::vector<LessonEntry>& catalog() const { return catalog_; }
    // Index of the current lesson in the catalog, if it is there.
    std::optional<std::size_t> catalog_index() const;

    std::string message;  // the last navigation problem (a lesson that does not load...), "" = none
    ExerciseView exercise;  // the current step's exercise (its answer field, hints, verdict)

private:
    bool apply(std::size_t step, Session& session, ViewState* state);
    void fill_texts(const Session& session, const ViewState& state);
    void refresh_step_exercise(const Session& session, const ViewState& state);

    std::shared_ptr<const Lesson> lesson_;
    nlohmann::json lesson_json_;
    std::filesystem::path file_;
    std::size_t step_ = 0;
    std::vector<LessonEntry> catalog_;
    std::uint64_t doc_generation_ = 0;  // the session request that renders this step's scene
    bool pending_focus_ = false;
    std::optional<std::size_t> focus_step_;  // see focus_step()
    StepTexts texts_;
    std::uint64_t texts_generation_ = ~std::uint64_t(0);
    std::size_t texts_step_ = ~std::size_t(0);
    Language texts_lang_ = Language::pt;
    const void* texts_lesson_ = nullptr;
    const Concealment* texts_concealment_ = nullptr;  // what the texts were filled hiding
    std::uint64_t focus_seed_ = 0;                    // the seed the applied focus is for
    std::uint64_t texts_seed_ = 0;                    // the seed the texts were filled for
    std::string detached_scene_;                      // see detach()
};

// A file the student picked (the page's Open button): a lesson opens in the player at its first
// step; any other file opens as a scene in the session and sets the lesson aside
// (LessonPlayer::detach). On error nothing changes.
Result<bool> open_user_file(const std::filesystem::path& file, Session& session, LessonPlayer& player, ViewState* state);
// The status line for it: "aberto: NAME" / "opened: NAME", or the reader's line (error_line).
std::string open_file_line(const std::filesystem::path& file, const Result<bool>& opened, Language lang);

// The lesson panel, drawn into the current window. Navigation acts through the player (which
// writes the view state only); the answers' folding and the answer field follow state->modes.
void LessonPanel(LessonPlayer& player, Session& session, AppState* state);

}  // namespace shadestep::ui
