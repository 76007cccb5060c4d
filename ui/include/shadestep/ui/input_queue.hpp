// The keyboard's events for Dear ImGui, one change per key per frame. ImGui 1.86 has no input
// queue: it reads io.KeysDown and io.KeyCtrl/Shift/Alt/Super as they stand at NewFrame, and
// InputText asserts that the modifiers it reads then still match io.KeyMods (computed in
// NewFrame). So a host must (1) change io only between frames, never between NewFrame and
// Render, or Ctrl's release lands mid-frame and InputText aborts (`io.KeyMods ==
// GetMergedKeyModFlags()`, imgui_widgets.cpp), and (2) not press and release a key within one
// frame, or ImGui never sees it (a quick Backspace, a Ctrl+A typed faster than a frame).
//
// The host pushes every key, character and focus change as it comes (from its window callbacks),
// and calls feed() just before ImGui::NewFrame. feed() hands ImGui the events in their order
// until one would change a key already changed in this frame; that one and everything after it
// (characters too, so text and Backspace keep their order) wait for the next frame. A lost focus
// releases every key and drops the key events queued before it (their releases went to another
// window); the characters stay. Codes are the host's
// key codes, the ones io.KeyMap maps (GLFW's in both hosts). No window code: testable headless.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <deque>
#include <vector>

namespace shadestep::ui {

class InputQueue {
public:
    // A key went down or up. `modifier`: which of ImGuiKeyModFlags_Ctrl/Shift/Alt/Super the key
    // is (either side's), 0 for any other key.
    void key(int code, bool down, ImGuiKeyModFlags modifier = 0);
    void character(unsigned int c);
    void focus(bool focused);

    // Before ImGui::NewFrame: this frame's share of the events, into `io`.
    void feed(ImGuiIO& io);

    bool empty() const { return events_.empty(); }
    std::size_t waiting() const { return events_.size(); }

private:
    enum class Kind { key, character, focus };
    struct Event {
        Kind kind = Kind::key;
        int code = 0;             // key
        bool down = false;        // key: pressed; focus: focused
        ImGuiKeyModFlags modifier = 0;
        unsigned int c = 0;       // character
    };
    void apply_modifiers(ImGuiIO& io) const;

    std::deque<Event> events_;
    std::vector<int> modifiers_down_[4];  // the codes of each modifier kind held now (Ctrl, Shift, Alt, Super)
};

}  // namespace shadestep::ui
