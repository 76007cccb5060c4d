// The keyboard's way into Dear ImGui 1.86 (ui/input_queue.hpp): a burst of key events faster than
// the frames reaches ImGui one change per key per frame, in order, and only between frames, so
// an active text field sees Ctrl+A typed within one frame, every Backspace of a burst, and
// modifiers that never change between NewFrame and its InputText (the window aborted on
// `io.KeyMods == GetMergedKeyModFlags()` when a held-back Ctrl release was applied after NewFrame).
#include "glfw_keys.hpp"  // GLFW's key codes (macros only: nothing of GLFW is linked)

#include "shadestep/ui/input_queue.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstring>
#include <string>

namespace shadestep::ui {
namespace {

// An ImGui context with a built font atlas and GLFW's key map, drawing one text field per frame.
class Field {
public:
    Field() {
        ctx_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(800, 600);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
        io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
        io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
        io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
        io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
        std::strcpy(text_, "0,726");
    }
    ~Field() { ImGui::DestroyContext(ctx_); }
    Field(const Field&) = delete;
    Field& operator=(const Field&) = delete;

    // One frame as the hosts run it: the queue's share, NewFrame, the field (focused on the first
    // frame), Render. Returns the modifiers ImGui held at NewFrame and at the field.
    void frame(InputQueue& queue) {
        ImGuiIO& io = ImGui::GetIO();
        queue.feed(io);
        ImGui::NewFrame();
        const ImGuiKeyModFlags at_new_frame = io.KeyMods;
        ImGui::Begin("exercise");
        if (frames_ == 0) ImGui::SetKeyboardFocusHere();
        ImGui::InputText("answer", text_, sizeof text_);
        ImGui::End();
        ImGui::Render();
        mods_stayed_ = mods_stayed_ && at_new_frame == io.KeyMods;
        ++frames_;
    }
    void frames_until_empty(InputQueue& queue) {
        for (int i = 0; i < 200 && !queue.empty(); ++i) frame(queue);
        frame(queue);
    }
    std::string text() const { return text_; }
    bool mods_stayed() const { return mods_stayed_; }
    int frames() const { return frames_; }

private:
    ImGuiContext* ctx_ = nullptr;
    char text_[64] = {};
    int frames_ = 0;
    bool mods_stayed_ = true;
};

void tap(InputQueue& q, int code) {
    q.key(code, true, app::glfw_modifier(code));
    q.key(code, false, app::glfw_modifier(code));
}

TEST(InputQueue, CtrlATypedWithinOneFrameSelectsTheWholeFieldAndTheNextCharacterReplacesIt) {
    InputQueue q;
    Field f;
    f.frame(q);  // the field takes the keyboard
    // Ctrl+A and "5", all between two frames (a loaded machine: one frame takes 200 ms).
    q.key(GLFW_KEY_LEFT_CONTROL, true, app::glfw_modifier(GLFW_KEY_LEFT_CONTROL));
    tap(q, GLFW_KEY_A);
    q.key(GLFW_KEY_LEFT_CONTROL, false, app::glfw_modifier(GLFW_KEY_LEFT_CONTROL));
    q.character('5');
    f.frames_until_empty(q);
    EXPECT_EQ(f.text(), "5");
    EXPECT_TRUE(f.mods_stayed());
}

TEST(InputQueue, EveryBackspaceOfABurstCounts) {
    InputQueue q;
    Field f;
    f.frame(q);
    for (int i = 0; i < 5; ++i) tap(q, GLFW_KEY_BACKSPACE);  // "0,726": five characters
    for (const char c : std::string("0,5")) q.character(static_cast<unsigned char>(c));
    f.frames_until_empty(q);
    EXPECT_EQ(f.text(), "0,5");  // the characters typed after the Backspaces stay after them
}

TEST(InputQueue, AKeyPressedAndReleasedWaitsOneFrameForItsRelease) {
    InputQueue q;
    ImGuiContext* ctx = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    tap(q, GLFW_KEY_RIGHT);
    q.feed(io);
    EXPECT_TRUE(io.KeysDown[GLFW_KEY_RIGHT]);  // this frame sees it down
    EXPECT_EQ(q.waiting(), 1u);
    q.feed(io);
    EXPECT_FALSE(io.KeysDown[GLFW_KEY_RIGHT]);  // the next one sees it up
    EXPECT_TRUE(q.empty());
    ImGui::DestroyContext(ctx);
}

TEST(InputQueue, ModifiersFollowBothSidesAndALostFocusReleasesEverythingAndDropsWhatWaits) {
    InputQueue q;
    ImGuiContext* ctx = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    q.key(GLFW_KEY_LEFT_SHIFT, true, app::glfw_modifier(GLFW_KEY_LEFT_SHIFT));
    q.key(GLFW_KEY_RIGHT_SHIFT, true, app::glfw_modifier(GLFW_KEY_RIGHT_SHIFT));
    q.feed(io);
    EXPECT_TRUE(io.KeyShift);
    q.key(GLFW_KEY_LEFT_SHIFT, false, app::glfw_modifier(GLFW_KEY_LEFT_SHIFT));
    q.feed(io);
    EXPECT_TRUE(io.KeyShift);  // the right one is still held
    // F11: the fullscreen switch takes the focus while Ctrl is down and A is still on its way.
    q.key(GLFW_KEY_LEFT_CONTROL, true, app::glfw_modifier(GLFW_KEY_LEFT_CONTROL));
    q.feed(io);
    EXPECT_TRUE(io.KeyCtrl);
    q.key(GLFW_KEY_A, true);
    q.key(GLFW_KEY_A, false);
    q.key(GLFW_KEY_A, true);
    q.focus(false);
    q.feed(io);
    EXPECT_FALSE(io.KeyCtrl);
    EXPECT_FALSE(io.KeyShift);
    EXPECT_FALSE(io.KeysDown[GLFW_KEY_A]);
    // The press that came before the focus left was this frame's; what came after, nothing.
    EXPECT_TRUE(q.empty());
    ImGui::DestroyContext(ctx);
}

}  // namespace
}  // namespace shadestep::ui
