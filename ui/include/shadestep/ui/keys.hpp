// The keys the visualizer understands, in one table (ui/src/keys.cpp): each row is a Key, its
// --keys name, how the key table (?) writes it and its help text. parse_key_name, the error of
// parse_key_list and key_help are read from that table; what a key does is handle_key
// (app_state.hpp); which keyboard key sends it is the window's (app/common/glfw_keys.hpp).
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/ui/strings.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::ui {

enum class Key {
    space, left, right, up, down, page_up, page_down, home, end,
    next_polygon, previous_polygon,
    grid, fit, presentation, overlays,
    toggle_controls, toggle_inspector, toggle_toolbar,
    tab_step, tab_compare, tab_mach, tab_maps,
    zoom_in, zoom_out,
    scale_up, scale_down,          // presentation font scale
    faster, slower,
    save_state,
    fullscreen,
    scroll_down, scroll_up,        // scroll the tab's text panel (inspector, compare list, Mach)
    next_lesson_step, previous_lesson_step,
    next_lesson, previous_lesson,  // in lessons/
    language,                      // pt-BR <-> English
    toggle_lesson,                 // show / hide the lesson panel
    keyboard_controls,             // the keyboard drives the panels' widgets, or stepping
    screenshot,                    // the window app saves what is on screen as a PNG
    escape,                        // closes the key table and returns the keyboard to stepping
    answers,                       // unfold / fold the lesson's answers
    answer_field,                  // the keyboard into the exercise's answer field
    reveal_answer,                 // show the open exercise's answer (counted as revealed, not solved)
    help,                          // the key table
    lesson_page_down, lesson_page_up,  // scroll the lesson text by a page
    select_vertex,                 // V: the next vertex of the stage's polygon (the arrows then move it)
    snap_vertex,                   // Z: the selected vertex to its pixel's centre
    reset_vertices,                // 0: every moved vertex back (the lesson's or the file's geometry)
    count                          // not a key: how many there are
};

struct KeyRow {
    Key key;
    const char* name;   // for --keys ("Right", "Plus", "Comma"): no comma, no space
    const char* label;  // how the key table writes it ("+", ","), or null: the name
    Text help;          // what it does; rows with the same text share a line of the key table
    // What it does in clicker mode (ViewState::clicker: PageDown / PageUp step the lesson, B and
    // '.' blank the screen), or Text::count: the same as `help`.
    Text clicker = Text::count;
};
// Every key once, in the key table's order.
std::span<const KeyRow> key_table();

std::optional<Key> parse_key_name(std::string_view name);
// "Right,Right,Space": every name must parse (the error names the bad one and the known ones).
Result<std::vector<Key>> parse_key_list(std::string_view list);

// The key table for the help overlay: the keys (as the table writes them, "Right / Left") and
// what they do, in `lang`, in clicker mode or not (the mapping in force); then Ctrl+Q and the
// mouse, which are the window's, not keys of the table.
struct KeyHelp {
    std::string keys;
    const char* action;
};
std::vector<KeyHelp> key_help(Language lang, bool clicker = false);

// Clicker mode: what a presenter remote's keys mean. PageDown / PageUp are the
// lesson's next / previous step (Enter / Backspace); B and '.' blank the screen. Other keys, and
// every key outside clicker mode, mean themselves.
enum class ClickerMeaning { itself, next_lesson_step, previous_lesson_step, blank };
ClickerMeaning clicker_meaning(Key key, bool clicker);

}  // namespace shadestep::ui
