// What the window shows and how: step, playback, stage view, panels, presentation scale. Saved
// and reopened as JSON (written atomically) so a figure can be reproduced, and changed by keys.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/ui/compare_panel.hpp"
#include "shadestep/ui/inspector.hpp"
#include "shadestep/ui/mach_panel.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/stage.hpp"
#include "shadestep/ui/stepping.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::ui {

enum class Tab { step, compare, mach };

struct Panels {
    bool toolbar = true;    // play / step / timeline (T)
    bool controls = true;   // scene controls (C)
    bool inspector = true;  // formulas (I)
    bool lesson = true;     // the lesson's text and navigation, when a lesson is open (H)
};

// The keys the app understands (the window maps GLFW keys to these; --keys names them).
enum class Key {
    space, left, right, up, down, page_up, page_down, home, end,
    next_polygon, previous_polygon,    // N, B
    grid, fit, presentation, overlays, // G, F, P, O
    toggle_controls, toggle_inspector, toggle_toolbar,  // C, I, T
    tab_step, tab_compare, tab_mach,   // 1, 2, 3
    zoom_in, zoom_out,                 // + (=), -
    scale_up, scale_down,              // ] [ : presentation font scale
    faster, slower,                    // . ,
    save_state,                        // S
    fullscreen,                        // F11
    scroll_down, scroll_up,            // J, U: scroll the tab's text panel (inspector, compare list, Mach)
    next_lesson_step, previous_lesson_step,  // Enter, Backspace: the lesson's next / previous step
    next_lesson, previous_lesson,      // L, K: the next / previous lesson in lessons/
    language,                          // E: pt-BR <-> English
    toggle_lesson,                     // H: show / hide the lesson panel
    keyboard_controls,                 // Tab: the keyboard drives the panels' widgets, or stepping
    screenshot,                        // F12: the window app saves what is on screen as a PNG
    escape,                            // Esc: closes the key table and returns the keyboard to stepping
    answers,                           // A: unfold / fold the lesson's answers
    answer_field,                      // X: the keyboard into the exercise's answer field (issue 15)
};
// "Right", "Left", "Up", "Down", "Space", "PageUp", "PageDown", "Home", "End", "N", "B", "G",
// "F", "P", "O", "C", "I", "T", "1", "2", "3", "Plus", "Minus", "]", "[", ".", ",", "S", "F11",
// "J", "U", "Enter", "Backspace", "L", "K", "E", "H", "Tab", "F12", "Esc", "A", "X".
std::optional<Key> parse_key_name(std::string_view name);
// "Right,Right,Space": every name must parse (error names the bad one).
Result<std::vector<Key>> parse_key_list(std::string_view list);
// The key table for the help overlay: the keys (their own names) and what they do, in `lang`.
struct KeyHelp {
    const char* keys;
    const char* action;
};
std::vector<KeyHelp> key_help(Language lang);

struct AppState {
    std::size_t step = 0;           // current step of the recording
    Playback playback;
    StageView stage;
    InspectorView inspector;
    CompareView compare;
    MachView mach;
    Tab tab = Tab::step;
    Panels panels;
    bool presentation = false;      // light high-contrast theme
    float scale = 1.0f;             // font/UI scale 1..3 (fonts rebuilt at this size)
    bool fullscreen = false;        // the window app follows it (F11)
    bool show_help = false;         // key table
    // Tab: the keyboard drives the panels' widgets (ImGui's keyboard navigation: arrows move
    // between widgets and change a slider, Space / Enter activate) instead of the stepping keys,
    // which are ignored until Tab or Esc returns the keyboard to stepping (always: Tab and Esc
    // never reach a widget, and leaving ends any field's edit). A badge says so. Not saved.
    bool keyboard_controls = false;
    bool show_answers = false;      // A: the lesson's answers unfolded (the panel applies it once: answers_changed)
    bool answers_changed = false;   // set by A, cleared by the workspace after the frame
    // X (and Return in the field, to keep typing): the exercise's answer field takes the keyboard
    // when the lesson panel next draws it (LessonExercise clears it; Esc and Tab cancel it). Not saved.
    bool focus_answer = false;
    // Esc and Tab: the answer field gives the keyboard back even when a focus request already on
    // its way (Return's) would make it active this frame (LessonExercise clears it). Not saved.
    bool release_answer = false;
    std::filesystem::path state_path;  // where S saves ("" = shadestep-state.json in the cwd)
    std::string message;            // one status line (saved to..., errors)
    bool screenshot_requested = false;  // F12: the window app writes the next frame to a PNG and clears this
    std::vector<Key> pending_keys;  // queued by the app, consumed by Workspace
    bool fonts_dirty = true;        // scale changed: the app rebuilds fonts and their texture
    // The lesson (LessonPlayer keeps these current; saved in the state file and reopened).
    std::filesystem::path lesson;   // "" = a bare scene
    std::size_t lesson_step = 0;
    Language lang = Language::pt;   // the lesson's language (E switches)
    // Issue 15: exercise progress (saved): the solved exercises' keys ("06-gouraud-scanline.json#ip-red")
    // and the student's seed (0: each step's own pixel).
    std::set<std::string> solved_exercises;
    std::uint64_t exercise_seed = 0;
};

// Apply one key (moves the step with the recording's structure, toggles, zooms...). The lesson
// navigation keys need the lesson: Workspace handles them (here they do nothing).
void handle_key(Key key, AppState* state, const Recording* recording);

// State files: scene path, controls, method, step, view, zoom/pan, scale, panels; the lesson,
// its step and the language.
nlohmann::json state_to_json(const AppState& state, const std::filesystem::path& scene, const SceneControls& controls);
struct LoadedState {
    std::filesystem::path scene;             // "" when the file names none
    std::optional<SceneControls> controls;   // null: keep the scene file's
    std::filesystem::path lesson;            // "" when the file names none
    std::size_t lesson_step = 0;
    bool has_step = false;                   // the file sets the recording step
};
// Reads into *state what the file sets; errors name the file and the JSON pointer.
Result<LoadedState> state_from_json(const nlohmann::json& j, const std::string& file, AppState* state,
                                    const SceneControls& defaults);
Result<bool> save_state_file(const std::filesystem::path& path, const AppState& state, const std::filesystem::path& scene,
                             const SceneControls& controls);
Result<LoadedState> load_state_file(const std::filesystem::path& path, AppState* state, const SceneControls& defaults);

}  // namespace shadestep::ui
