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
//
// The pointer too, for a host whose pointer events ImGui's backend does not see as they happen
// (the page: a touch screen's tap reaches emscripten's GLFW as a press at the previous tap's
// place, and its wheel as raw pixels). Once a pointer event was queued, feed() owns io.MousePos,
// io.MouseDown and io.MouseWheel(H) (the backend's values, set before it, are overwritten), and
// hands ImGui one pointer change per frame: a move (consecutive moves count as one, the last
// place), or a button's press or release; the wheel's notches go with the frame they reach.
// So a press always comes a frame after the move to its place (ImGui 1.86 decides what is
// hovered from the position at NewFrame; a press in the frame of its move would land on what
// was hovered before), and a tap's press and release are two frames: one tap, one click.
#pragma once

#include <imgui.h>

#include <cfloat>
#include <cstddef>
#include <deque>
#include <optional>
#include <string_view>
#include <vector>

namespace shadestep::ui {

class InputQueue {
public:
    // A key went down or up. `modifier`: which of ImGuiKeyModFlags_Ctrl/Shift/Alt/Super the key
    // is (either side's), 0 for any other key.
    void key(int code, bool down, ImGuiKeyModFlags modifier = 0);
    void character(unsigned int c);
    void focus(bool focused);
    // The pointer (host's window coordinates, ImGui's: top-left origin; off the window:
    // pointer_leave). `button`: ImGui's (0 left, 1 right, 2 middle). Wheel in notches (one notch
    // of a mouse wheel = 1; up and left positive, as ImGui's io.MouseWheel / MouseWheelH).
    void pointer_move(float x, float y);
    void pointer_leave();
    void pointer_button(int button, bool down);
    void wheel(float horizontal, float vertical);

    // Before ImGui::NewFrame: this frame's share of the events, into `io`.
    void feed(ImGuiIO& io);

    bool empty() const { return events_.empty(); }
    std::size_t waiting() const { return events_.size(); }

private:
    enum class Kind { key, character, focus, move, button, wheel };
    struct Event {
        Kind kind = Kind::key;
        int code = 0;             // key; button: which
        bool down = false;        // key, button: pressed; focus: focused
        ImGuiKeyModFlags modifier = 0;
        unsigned int c = 0;       // character
        float x = 0, y = 0;       // move: where; wheel: horizontal, vertical notches
    };
    void apply_modifiers(ImGuiIO& io) const;
    // The pointer's share of this frame from the queue's front; false: the event waits.
    bool feed_pointer(const Event& e, bool* pointer_changed);

    static constexpr int kButtons = 5;
    bool pointer_owned_ = false;        // a pointer event came: feed() sets ImGui's pointer
    bool moved_this_frame_ = false;
    ImVec2 pointer_{-FLT_MAX, -FLT_MAX};
    bool buttons_[kButtons] = {};
    float wheel_ = 0, wheel_h_ = 0;     // this frame's notches

    std::deque<Event> events_;
    std::vector<int> modifiers_down_[4];  // the codes of each modifier kind held now (Ctrl, Shift, Alt, Super)
};

// Where a label was drawn in the last frame (`draw`: ImGui::GetDrawData()), what a finger taps
// to reach that control: the centre of its glyphs (the label up to "##", spaces left out, as
// ImGui draws them), in the first window whose name contains `window` ("" any). None when it is
// not on screen. The page's touch test and the UI tests tap named controls through it.
std::optional<ImVec2> find_drawn_label(const ImDrawData* draw, std::string_view window, std::string_view label);

}  // namespace shadestep::ui
