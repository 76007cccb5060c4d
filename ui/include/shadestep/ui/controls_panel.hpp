// The transport bar (play, pause, speed, step one pixel / scanline / polygon, the timeline) and
// the scene controls that re-render live (light, material, viewer, flat point, mesh, normals).
#pragma once

#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/session.hpp"

#include <string>
#include <vector>

namespace shadestep::ui {

// The toolbar laid out before it is drawn, so the panels under it are placed in the same frame
// (no window is measured after the fact): its widgets in drawing order, the row each starts or
// follows on, and the rows' height.
struct ToolbarLayout {
    enum class Widget {
        first_step, previous_polygon, previous_line, previous_pixel, play, next_pixel, next_line, next_polygon, last_step,
        timeline, speed, unit, progress, tab_step, tab_compare, tab_mach, tab_maps, mode, keys, message
    };
    struct Item {
        Widget what;
        const char* label;  // the widget's label (ImGui's "##" / "###" rules)
        float width = 0;    // its width (the timeline's: the least it takes; it fills its row)
        bool new_row = false;
        std::string text = {};  // the progress bar's and the status line's text
    };
    std::vector<Item> items;
    float progress = 0;  // the progress bar's fraction
    bool busy = false;   // a render is running (the timeline without a recording says it is coming)
    float height = 0;    // from the first row's top to the last row's bottom (no window padding)
};
// The toolbar for `state` and `status` in a content width `width`, its widgets drawn at widget
// scale `scale` (PushWidgetScale). Call outside any window, before the toolbar's own.
ToolbarLayout LayOutTransportBar(const RenderStatus& status, const AppState& state, float width, float scale);
// Draws `layout` (from LayOutTransportBar, in a window of its width at its scale). Returns true
// when the step or playback changed.
bool TransportBar(const Recording* recording, AppState* state, const ToolbarLayout& layout);
// Returns true when a control changed (the caller passes the new controls to the session).
bool SceneControlsPanel(SceneControls* controls, const Snapshot& snapshot, Language lang);

}  // namespace shadestep::ui
