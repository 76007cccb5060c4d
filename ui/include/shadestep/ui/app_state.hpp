// What the window shows and how: the view (step, playback, stage view, panels, presentation
// scale, the lesson), saved and reopened as JSON (written atomically) so a figure can be
// reproduced; the UI's keyboard modes, not saved; and what one key does to them (handle_key).
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/ui/compare_panel.hpp"
#include "shadestep/ui/inspector.hpp"
#include "shadestep/ui/keys.hpp"
#include "shadestep/ui/mach_panel.hpp"
#include "shadestep/ui/maps_panel.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/stage.hpp"
#include "shadestep/ui/stepping.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

namespace shadestep::ui {

enum class Tab { step, compare, mach, maps };
// The panes of the one-column layout on a narrow screen (a phone): one at a time, by its tab.
enum class Pane { stage, lesson, inspector, compare, mach, maps, controls };

struct Panels {
    bool toolbar = true;    // play / step / timeline (T)
    bool controls = true;   // scene controls (C)
    bool inspector = true;  // formulas (I)
    bool lesson = true;     // the lesson's text and navigation, when a lesson is open (H)
};

// What the view shows, and what the state file keeps of it (state_to_json / state_from_json: the
// step, tab, playback speed and unit, stage, panels, presentation, scale, Mach view, the lesson,
// its step, the language and the exercise progress). The panels' own views (the inspector's and
// the Compare list's scroll, the stage's hovered pixel) live here too, unsaved.
struct ViewState {
    std::size_t step = 0;           // current step of the recording
    Playback playback;
    StageView stage;
    InspectorView inspector;
    CompareView compare;
    MachView mach;
    MapsView maps;
    Tab tab = Tab::step;
    Panels panels;
    bool presentation = false;      // light high-contrast theme
    // Clicker mode (`--clicker`): a presenter remote's keys drive the lesson.
    // PageDown / PageUp are the lesson's next / previous step, B and '.' blank the screen
    // (clicker_meaning, keys.hpp). Saved in the state file ("clicker").
    bool clicker = false;
    float scale = 1.0f;             // font/UI scale 1..3 (the host rebuilds the fonts at this size)
    // The lesson (LessonPlayer keeps these current).
    std::filesystem::path lesson;   // "" = a bare scene
    std::size_t lesson_step = 0;
    Language lang = Language::pt;   // the lesson's and the UI's language (E switches)
    // Exercise progress: the solved exercises' keys ("06-gouraud-scanline.json#ip-red")
    // and the student's seed (0: each step's own pixel).
    std::set<std::string> solved_exercises;
    std::set<std::string> revealed_exercises;  // shown with R (or the panel's button) before being solved
    std::uint64_t exercise_seed = 0;
    // D / W: pages the lesson panel scrolls by on its next frame (+ down, - up); the workspace
    // applies and clears it. Not saved.
    int lesson_scroll_pages = 0;
};

// How the UI takes the keyboard, and what it has unfolded, from frame to frame. Not saved, and
// not the host's: handle_key and the panels set and clear these.
struct UiModes {
    bool show_help = false;         // the key table (?)
    // Tab: the keyboard drives the panels' widgets (ImGui's keyboard navigation: arrows move
    // between widgets and change a slider, Space / Enter activate) instead of the stepping keys,
    // which are ignored until Tab or Esc returns the keyboard to stepping (always: Tab and Esc
    // never reach a widget, and leaving ends any field's edit). A badge says so. The host reads
    // it to know which keys go to ImGui.
    bool keyboard_controls = false;
    bool show_answers = false;      // A: the lesson's answers unfolded (the panel applies it once: answers_changed)
    bool answers_changed = false;   // set by A, cleared by the workspace after the frame
    // X (and Return in the field, to keep typing): the exercise's answer field takes the keyboard
    // when the lesson panel next draws it (LessonExercise clears it; Esc and Tab cancel it).
    bool focus_answer = false;
    // Esc and Tab: the answer field gives the keyboard back even when a focus request already on
    // its way (Return's) would make it active this frame (LessonExercise clears it).
    bool release_answer = false;
    // Clicker mode's B or '.': the screen is black until the next key, which does nothing else.
    bool blank = false;
    // Narrow screens (Workspace's one-column layout): the pane its tab row shows.
    Pane pane = Pane::stage;
};

// What Workspace draws from and changes. The host owns it; what the host is asked to do in a
// frame comes back from Workspace as FrameRequests (workspace.hpp), and the keys go in as a
// parameter of the frame.
struct AppState {
    ViewState view;                    // saved in the state file
    UiModes modes;                     // not saved
    std::string message;               // the status line (saved to..., errors): set by the UI and the host, shown by the toolbar
    std::filesystem::path state_path;  // where S saves ("" = shadestep-state.json in the cwd)
    // Screen pixels at the bottom that the host's own controls cover (the page's Open and PNG
    // buttons): no panel is laid out there.
    float reserved_bottom = 0.0f;
};

// Apply one key (moves the step with the recording's structure, toggles, zooms...). The lesson
// navigation keys need the lesson, S the session, F11 and F12 the host: Workspace handles them
// (here they do nothing).
void handle_key(Key key, AppState* state, const Recording* recording);

// State files: scene path, controls, method, step, view, zoom/pan, scale, panels; the lesson,
// its step and the language.
nlohmann::json state_to_json(const ViewState& state, const std::filesystem::path& scene, const SceneControls& controls);
struct LoadedState {
    std::filesystem::path scene;             // "" when the file names none
    std::optional<SceneControls> controls;   // null: keep the scene file's
    std::filesystem::path lesson;            // "" when the file names none
    std::size_t lesson_step = 0;
    bool has_step = false;                   // the file sets the recording step
};
// Reads into *state what the file sets; errors name the file and the JSON pointer.
Result<LoadedState> state_from_json(const nlohmann::json& j, const std::string& file, ViewState* state,
                                    const SceneControls& defaults);
Result<bool> save_state_file(const std::filesystem::path& path, const ViewState& state, const std::filesystem::path& scene,
                             const SceneControls& controls);
Result<LoadedState> load_state_file(const std::filesystem::path& path, ViewState* state, const SceneControls& defaults);

}  // namespace shadestep::ui
