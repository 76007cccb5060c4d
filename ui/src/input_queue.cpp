#include "shadestep/ui/input_queue.hpp"

#include <imgui_internal.h>  // ImTextCharFromUtf8

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <vector>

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

void InputQueue::pointer_move(float x, float y) {
    Event e;
    e.kind = Kind::move;
    e.x = x;
    e.y = y;
    events_.push_back(e);
}

void InputQueue::pointer_leave() { pointer_move(-FLT_MAX, -FLT_MAX); }

void InputQueue::pointer_button(int button, bool down) {
    if (button < 0 || button >= kButtons) return;
    Event e;
    e.kind = Kind::button;
    e.code = button;
    e.down = down;
    events_.push_back(e);
}

void InputQueue::wheel(float horizontal, float vertical) {
    Event e;
    e.kind = Kind::wheel;
    e.x = horizontal;
    e.y = vertical;
    events_.push_back(e);
}

bool InputQueue::feed_pointer(const Event& e, bool* pointer_changed) {
    pointer_owned_ = true;
    if (e.kind == Kind::wheel) {
        wheel_h_ += e.x;
        wheel_ += e.y;
        return true;
    }
    if (e.kind == Kind::move) {
        // Consecutive moves are one change (the last place); a move after a press or release
        // in this frame waits (a drag's first move is the next frame's).
        if (*pointer_changed && !moved_this_frame_) return false;
        pointer_ = ImVec2(e.x, e.y);
        *pointer_changed = true;
        moved_this_frame_ = true;
        return true;
    }
    if (*pointer_changed) return false;  // a press or release a frame after the move to its place
    buttons_[e.code] = e.down;
    *pointer_changed = true;
    return true;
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
        for (bool& b : buttons_) b = false;
        io.AddFocusEvent(false);  // ImGui clears its own key state at NewFrame
    }
    std::vector<int> changed;  // the keys this frame already changed
    bool pointer_changed = false;
    moved_this_frame_ = false;
    wheel_ = wheel_h_ = 0.0f;
    constexpr int kKeys = int(IM_ARRAYSIZE(io.KeysDown));
    while (!events_.empty()) {
        const Event e = events_.front();
        if (e.kind == Kind::move || e.kind == Kind::button || e.kind == Kind::wheel) {
            if (!feed_pointer(e, &pointer_changed)) break;  // it and everything after: the next frame's
            events_.pop_front();
            continue;
        }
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
    if (pointer_owned_) {
        io.MousePos = pointer_;
        for (int b = 0; b < kButtons; ++b) io.MouseDown[b] = buttons_[b];
        io.MouseWheel = wheel_;
        io.MouseWheelH = wheel_h_;
    }
}

namespace {

// The code points of a label as ImGui draws it: up to "##", without spaces (a space draws no quad).
std::vector<unsigned> drawn_code_points(std::string_view label) {
    std::vector<unsigned> out;
    const char* p = label.data();
    const char* end = p + label.size();
    while (p < end && !(p + 1 < end && p[0] == '#' && p[1] == '#')) {
        unsigned c = 0;
        const int n = ImTextCharFromUtf8(&c, p, end);
        p += std::max(1, n);
        if (c != ' ') out.push_back(c);
    }
    return out;
}

}  // namespace

std::optional<ImVec2> find_drawn_label(const ImDrawData* draw, std::string_view window, std::string_view label) {
    if (draw == nullptr || !draw->Valid) return std::nullopt;
    const std::vector<unsigned> wanted = drawn_code_points(label);
    if (wanted.empty()) return std::nullopt;
    // A glyph quad is known by its texture coordinates (ImFont::RenderText's four vertices).
    std::map<std::array<float, 4>, unsigned> glyphs;
    for (const ImFont* font : ImGui::GetIO().Fonts->Fonts)
        for (const ImFontGlyph& g : font->Glyphs)
            if (g.Visible) glyphs[{g.U0, g.V0, g.U1, g.V1}] = g.Codepoint;
    struct Quad {
        unsigned c;
        ImVec2 min, max;
    };
    for (int l = 0; l < draw->CmdListsCount; ++l) {
        const ImDrawList* list = draw->CmdLists[l];
        if (!window.empty() && (list->_OwnerName == nullptr || std::string_view(list->_OwnerName).find(window) == std::string_view::npos)) continue;
        std::vector<Quad> quads;
        const ImVector<ImDrawVert>& v = list->VtxBuffer;
        for (int i = 0; i + 3 < v.Size; ++i) {
            const auto it = glyphs.find({v[i].uv.x, v[i].uv.y, v[i + 2].uv.x, v[i + 2].uv.y});
            if (it == glyphs.end() || v[i + 1].uv.y != v[i].uv.y || v[i + 3].uv.x != v[i].uv.x) continue;
            quads.push_back(Quad{it->second, v[i].pos, v[i + 2].pos});
            i += 3;
        }
        for (std::size_t i = 0; i + wanted.size() <= quads.size(); ++i) {
            bool match = true;
            for (std::size_t k = 0; k < wanted.size() && match; ++k) match = quads[i + k].c == wanted[k];
            if (!match) continue;
            const Quad& a = quads[i];
            const Quad& b = quads[i + wanted.size() - 1];
            return ImVec2((a.min.x + b.max.x) / 2, (std::min(a.min.y, b.min.y) + std::max(a.max.y, b.max.y)) / 2);
        }
    }
    return std::nullopt;
}

}  // namespace shadestep::ui
