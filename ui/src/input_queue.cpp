#include "shadestep/ui/input_queue.hpp"

#include <algorithm>

namespace shadestep::ui {

namespace {

int modifier_slot(ImGuiKeyModFlags m) {
    switch (m) {
        case ImGuiKeyModFlags_Ctrl: return 0;
        case ImGuiKeyModFlags_Shift: return 1;
        case ImGuiKeyModFlags_Alt: return 2;
        case ImGuiKeyModFlags_Super: return 3;
        default: return -1;
    }
}

}  // namespace

void InputQueue::key(int code, bool down, ImGuiKeyModFlags modifier) {
    Event e;
    e.kind = Kind::key;
    e.code = code;
    e.down = down;
    e.modifier = modifier;
    events_.push_back(e);
}

void InputQueue::character(unsigned int c) {
    Event e;
    e.kind = Kind::character;
    e.c = c;
    events_.push_back(e);
}

void InputQueue::focus(bool focused) {
    Event e;
    e.kind = Kind::focus;
    e.down = focused;
    events_.push_back(e);
}

void InputQueue::apply_modifiers(ImGuiIO& io) const {
    io.KeyCtrl = !modifiers_down_[0].empty();
    io.KeyShift = !modifiers_down_[1].empty();
    io.KeyAlt = !modifiers_down_[2].empty();
    io.KeySuper = !modifiers_down_[3].empty();
}

void InputQueue::feed(ImGuiIO& io) {
    // A lost focus first: every key is up, and the key events before it are stale (their
    // releases went to another window). What came after it waits its turn as usual.
    const auto lost = std::find_if(events_.rbegin(), events_.rend(), [](const Event& x) { return x.kind == Kind::focus && !x.down; });
    if (lost != events_.rend()) {
        const auto at = lost.base() - 1;  // the last focus loss
        std::deque<Event> kept;
        for (auto it = events_.begin(); it != at; ++it)
            if (it->kind == Kind::character) kept.push_back(*it);
        kept.insert(kept.end(), at + 1, events_.end());
        events_ = std::move(kept);
        for (std::vector<int>& held : modifiers_down_) held.clear();
        for (bool& k : io.KeysDown) k = false;
        io.AddFocusEvent(false);  // ImGui clears its own key state at NewFrame
    }
    std::vector<int> changed;  // the keys this frame already changed
    constexpr int kKeys = int(IM_ARRAYSIZE(io.KeysDown));
    while (!events_.empty()) {
        const Event e = events_.front();
        if (e.kind == Kind::focus) {
            events_.pop_front();
            io.AddFocusEvent(e.down);
            continue;
        }
        if (e.kind == Kind::character) {
            events_.pop_front();
            io.AddInputCharacter(e.c);
            continue;
        }
        if (std::find(changed.begin(), changed.end(), e.code) != changed.end()) break;  // the next frame's
        events_.pop_front();
        if (e.code >= 0 && e.code < kKeys) {
            if (io.KeysDown[e.code] == e.down) continue;  // a release of a key ImGui never saw down
            io.KeysDown[e.code] = e.down;
            changed.push_back(e.code);
        }
        if (const int slot = modifier_slot(e.modifier); slot >= 0) {
            std::vector<int>& held = modifiers_down_[std::size_t(slot)];
            held.erase(std::remove(held.begin(), held.end(), e.code), held.end());
            if (e.down) held.push_back(e.code);
        }
    }
    apply_modifiers(io);
}

}  // namespace shadestep::ui
