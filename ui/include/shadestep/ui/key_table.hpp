// The key table window (the "?" key, or the toolbar's button): every row of keys.hpp's table, the
// keys and what they do, laid out to be read whole on the display it is shown on. At presentation
// size on a 1280x720 projector the 27 rows do not fit one above the other: the table then goes
// into two pairs of columns side by side, the longer actions wrapped in their column, and only
// what still does not fit is drawn smaller (never below the desk's text size; past that it
// scrolls).
#pragma once

#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/keys.hpp"

#include <imgui.h>

#include <vector>

namespace shadestep::ui {

// Where the rows go: `pairs` (1 or 2) pairs of (keys, action) columns, the rows split in order
// down the first pair and then the second; the text drawn at `fit` times the current font;
// column widths and the table's height in pixels at that size.
struct KeyTableLayout {
    int pairs = 1;
    float fit = 1.0f;
    float keys_width = 0, action_width = 0;  // one column each (the same in both pairs)
    float table_height = 0;
    bool fits = true;  // false: even at the smallest size it is taller than the display (it scrolls)
};

// The layout for `rows` on a display of `display` pixels, with the current ImGui font and style
// (the window's title bar and padding counted).
KeyTableLayout key_table_layout(const std::vector<KeyHelp>& rows, ImVec2 display);

// The window itself, while state->modes.show_help (its close button clears it), in clicker mode
// (ViewState::clicker) or not: the mapping in force.
void KeyTableWindow(AppState* state);

}  // namespace shadestep::ui
