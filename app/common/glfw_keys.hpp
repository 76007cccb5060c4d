// The keyboard keys that send the visualizer's keys (ui/keys.hpp), as GLFW codes: one table for
// the window app (app/view) and the page (app/web, whose emscripten GLFW has the same codes).
// Shift-free keys, so --keys can name every one. Window code: it stays out of ui/.
#pragma once

#include "shadestep/ui/keys.hpp"

#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>

#include <optional>
#include <span>

namespace shadestep::app {

struct GlfwKey {
    int code;     // GLFW_KEY_...
    ui::Key key;
};

// A key with two keyboard keys has two rows; the first is the one --keys presses.
inline constexpr GlfwKey kGlfwKeys[] = {
    {GLFW_KEY_SPACE, ui::Key::space},
    {GLFW_KEY_LEFT, ui::Key::left},
    {GLFW_KEY_RIGHT, ui::Key::right},
    {GLFW_KEY_UP, ui::Key::up},
    {GLFW_KEY_DOWN, ui::Key::down},
    {GLFW_KEY_PAGE_UP, ui::Key::page_up},
    {GLFW_KEY_PAGE_DOWN, ui::Key::page_down},
    {GLFW_KEY_HOME, ui::Key::home},
    {GLFW_KEY_END, ui::Key::end},
    {GLFW_KEY_N, ui::Key::next_polygon},
    {GLFW_KEY_B, ui::Key::previous_polygon},
    {GLFW_KEY_G, ui::Key::grid},
    {GLFW_KEY_F, ui::Key::fit},
    {GLFW_KEY_P, ui::Key::presentation},
    {GLFW_KEY_O, ui::Key::overlays},
    {GLFW_KEY_C, ui::Key::toggle_controls},
    {GLFW_KEY_I, ui::Key::toggle_inspector},
    {GLFW_KEY_T, ui::Key::toggle_toolbar},
    {GLFW_KEY_1, ui::Key::tab_step},
    {GLFW_KEY_2, ui::Key::tab_compare},
    {GLFW_KEY_3, ui::Key::tab_mach},
    {GLFW_KEY_4, ui::Key::tab_maps},
    {GLFW_KEY_EQUAL, ui::Key::zoom_in},
    {GLFW_KEY_KP_ADD, ui::Key::zoom_in},
    {GLFW_KEY_MINUS, ui::Key::zoom_out},
    {GLFW_KEY_V, ui::Key::select_vertex},
    {GLFW_KEY_Z, ui::Key::snap_vertex},
    {GLFW_KEY_0, ui::Key::reset_vertices},
    {GLFW_KEY_KP_0, ui::Key::reset_vertices},
    {GLFW_KEY_KP_SUBTRACT, ui::Key::zoom_out},
    {GLFW_KEY_RIGHT_BRACKET, ui::Key::scale_up},
    {GLFW_KEY_LEFT_BRACKET, ui::Key::scale_down},
    {GLFW_KEY_PERIOD, ui::Key::faster},
    {GLFW_KEY_COMMA, ui::Key::slower},
    {GLFW_KEY_S, ui::Key::save_state},
    {GLFW_KEY_F11, ui::Key::fullscreen},
    {GLFW_KEY_F12, ui::Key::screenshot},
    {GLFW_KEY_J, ui::Key::scroll_down},
    {GLFW_KEY_U, ui::Key::scroll_up},
    {GLFW_KEY_D, ui::Key::lesson_page_down},
    {GLFW_KEY_W, ui::Key::lesson_page_up},
    {GLFW_KEY_ENTER, ui::Key::next_lesson_step},
    {GLFW_KEY_KP_ENTER, ui::Key::next_lesson_step},
    {GLFW_KEY_BACKSPACE, ui::Key::previous_lesson_step},
    {GLFW_KEY_L, ui::Key::next_lesson},
    {GLFW_KEY_K, ui::Key::previous_lesson},
    {GLFW_KEY_E, ui::Key::language},
    {GLFW_KEY_H, ui::Key::toggle_lesson},
    {GLFW_KEY_TAB, ui::Key::keyboard_controls},
    {GLFW_KEY_ESCAPE, ui::Key::escape},
    {GLFW_KEY_A, ui::Key::answers},
    {GLFW_KEY_X, ui::Key::answer_field},
    {GLFW_KEY_R, ui::Key::reveal_answer},
    {GLFW_KEY_SLASH, ui::Key::help},  // "?"
    {GLFW_KEY_F1, ui::Key::help},
};

inline std::span<const GlfwKey> glfw_keys() { return kGlfwKeys; }

// GLFW key -> the app's key (nothing for a key the table does not hold).
inline std::optional<ui::Key> key_of_glfw(int code) {
    for (const GlfwKey& k : kGlfwKeys)
        if (k.code == code) return k.key;
    return std::nullopt;
}

// The app's key -> the GLFW key that sends it (its first row), so --keys goes through the same
// handler as the keyboard; GLFW_KEY_UNKNOWN for none.
inline int glfw_code_of(ui::Key key) {
    for (const GlfwKey& k : kGlfwKeys)
        if (k.key == key) return k.code;
    return GLFW_KEY_UNKNOWN;
}

// Which modifier a GLFW key is, as ImGui names it (ImGuiKeyModFlags_Ctrl...); 0 for other keys.
inline int glfw_modifier(int code) {
    switch (code) {
        case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL: return 1 << 0;  // ImGuiKeyModFlags_Ctrl
        case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT: return 1 << 1;      // ImGuiKeyModFlags_Shift
        case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT: return 1 << 2;          // ImGuiKeyModFlags_Alt
        case GLFW_KEY_LEFT_SUPER: case GLFW_KEY_RIGHT_SUPER: return 1 << 3;      // ImGuiKeyModFlags_Super
        default: return 0;
    }
}

}  // namespace shadestep::app
