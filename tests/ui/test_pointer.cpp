// The pointer: the queue's share of the pointer for ImGui 1.86 (a tap's move, press and release
// in three frames; one tap, one click, on what is under the finger), the wheel's zoom about the
// pointer (one notch 10-25%; a browser's raw 100-pixel delta cannot jump the zoom from end to
// end), and the wheel scrolling the lesson text and the inspector, in the workspace both hosts
// draw.
#include "headless_suite.hpp"

#include "shadestep/ui/input_queue.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/stage.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace shadestep::ui {
namespace {

TEST(PointerQueue, ATapIsAMoveThenAPressThenAReleaseInThreeFrames) {
    InputQueue q;
    ImGuiContext* ctx = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    q.pointer_move(40, 50);
    q.pointer_button(0, true);
    q.pointer_button(0, false);
    q.feed(io);
    EXPECT_EQ(io.MousePos.x, 40.0f);
    EXPECT_EQ(io.MousePos.y, 50.0f);
    EXPECT_FALSE(io.MouseDown[0]);  // the place first
    q.feed(io);
    EXPECT_TRUE(io.MouseDown[0]);
    q.feed(io);
    EXPECT_FALSE(io.MouseDown[0]);
    EXPECT_TRUE(q.empty());
    // The backend's values (set before feed) do not come back: the queue owns the pointer now.
    io.MousePos = ImVec2(1, 1);
    io.MouseDown[0] = true;
    io.MouseWheel = -100.0f;
    q.feed(io);
    EXPECT_EQ(io.MousePos.x, 40.0f);
    EXPECT_FALSE(io.MouseDown[0]);
    EXPECT_EQ(io.MouseWheel, 0.0f);
    ImGui::DestroyContext(ctx);
}

TEST(PointerQueue, MovesInARowAreOneChangeAndTheWheelGoesWithItsFrame) {
    InputQueue q;
    ImGuiContext* ctx = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    q.pointer_move(1, 1);
    q.pointer_move(2, 2);
    q.wheel(0.0f, 1.0f);
    q.pointer_move(3, 3);
    q.pointer_button(1, true);
    q.pointer_move(9, 9);  // a drag: after the press, its own frame
    q.pointer_button(1, false);
    q.feed(io);
    EXPECT_EQ(io.MousePos.x, 3.0f);
    EXPECT_EQ(io.MouseWheel, 1.0f);
    EXPECT_FALSE(io.MouseDown[1]);
    q.feed(io);
    EXPECT_TRUE(io.MouseDown[1]);
    EXPECT_EQ(io.MousePos.x, 3.0f);
    EXPECT_EQ(io.MouseWheel, 0.0f);  // a frame's notches are that frame's
    q.feed(io);
    EXPECT_EQ(io.MousePos.x, 9.0f);
    EXPECT_TRUE(io.MouseDown[1]);
    q.feed(io);
    EXPECT_FALSE(io.MouseDown[1]);
    q.pointer_leave();
    q.feed(io);
    EXPECT_EQ(io.MousePos.x, -FLT_MAX);
    ImGui::DestroyContext(ctx);
}

// Two buttons, one above the other; taps queued between frames as a touch screen sends them
// (the finger's place, then its press and release, often within one frame).
class Buttons {
public:
    Buttons() {
        ctx_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(400, 400);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    }
    ~Buttons() { ImGui::DestroyContext(ctx_); }
    Buttons(const Buttons&) = delete;
    Buttons& operator=(const Buttons&) = delete;
    void frame(InputQueue& q) {
        q.feed(ImGui::GetIO());
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(400, 400));
        ImGui::Begin("taps", nullptr, ImGuiWindowFlags_NoDecoration);
        ImGui::SetCursorScreenPos(ImVec2(20, 20));
        if (ImGui::Button("top", ImVec2(100, 40))) ++top;
        ImGui::SetCursorScreenPos(ImVec2(20, 200));
        if (ImGui::Button("bottom", ImVec2(100, 40))) ++bottom;
        ImGui::End();
        ImGui::Render();
    }
    void until_empty(InputQueue& q) {
        for (int i = 0; i < 50 && !q.empty(); ++i) frame(q);
        frame(q);
    }
    int top = 0, bottom = 0;

private:
    ImGuiContext* ctx_ = nullptr;
};

void tap(InputQueue& q, float x, float y) {
    q.pointer_move(x, y);
    q.pointer_button(0, true);
    q.pointer_button(0, false);
}

TEST(PointerQueue, EachTapClicksWhatIsUnderTheFingerOnce) {
    InputQueue q;
    Buttons b;
    b.frame(q);
    tap(q, 60, 40);  // top
    b.until_empty(q);
    EXPECT_EQ(b.top, 1);
    EXPECT_EQ(b.bottom, 0);
    for (int i = 0; i < 4; ++i) tap(q, 60, 220);  // four taps on bottom, all between two frames
    b.until_empty(q);
    EXPECT_EQ(b.top, 1);
    EXPECT_EQ(b.bottom, 4);
    tap(q, 60, 40);
    tap(q, 60, 220);
    tap(q, 300, 300);  // nothing there
    b.until_empty(q);
    EXPECT_EQ(b.top, 2);
    EXPECT_EQ(b.bottom, 5);
}

// Without the queue, a press in the frame of its move, as emscripten's GLFW hands a tap to
// ImGui's backend (the press at the place of the tap before): the tap on "bottom" clicks "top".
TEST(PointerQueue, APressReportedAtThePreviousPlaceClicksThePreviousControl) {
    Buttons b;
    InputQueue none;  // nothing queued: ImGui's io as the backend left it
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(60, 40);
    b.frame(none);
    io.MouseDown[0] = true;  // the tap on bottom, reported where the last tap was
    b.frame(none);
    io.MouseDown[0] = false;
    b.frame(none);
    EXPECT_EQ(b.top, 1);
    EXPECT_EQ(b.bottom, 0);
}

TEST(WheelZoom, ANotchIsTenToTwentyFivePercentAndARawPixelDeltaCannotJumpTheZoom) {
    const float notch = wheel_zoom_factor(1.0f);
    EXPECT_GE(notch, 1.10f);
    EXPECT_LE(notch, 1.25f);
    EXPECT_FLOAT_EQ(wheel_zoom_factor(-1.0f), 1.0f / notch);
    EXPECT_FLOAT_EQ(wheel_zoom_factor(0.25f), std::pow(notch, 0.25f));  // a touchpad's fraction
    EXPECT_LE(wheel_zoom_factor(100.0f), 3.0f);  // a browser's deltaY handed on raw
    EXPECT_GE(wheel_zoom_factor(-100.0f), 1.0f / 3.0f);
}

// Lesson 01 step 1 at the desk, 1366x768, as a window shows it.
struct Desk {
    Session session;
    AppState state;
    LessonPlayer player;
    WorkspaceCache cache;
    Desk() {
        player.set_catalog(list_lessons(SHADESTEP_LESSONS));
        EXPECT_TRUE(player.open(std::filesystem::path(SHADESTEP_LESSONS) / "01-illumination.json", 0, session, &state.view).ok());
        session.wait_idle();
    }
};

class Pointer1366 : public testing::HeadlessSuite<1366, 768> {
protected:
    static void wheel_scrolls(Desk& d, const char* window_id);
};

TEST_F(Pointer1366, OneWheelNotchZoomsTheStageAboutThePointer) {
    Desk d;
    ui_->set_mouse(-1, -1, false);
    frames(d.session, d.state, d.cache, 3, &d.player);
    const StageView& v = d.state.view.stage;
    ASSERT_GT(v.canvas_max.x, v.canvas_min.x);
    // A point off the canvas's centre: the zoom keeps the image point under it.
    const ImVec2 at(v.canvas_min.x + (v.canvas_max.x - v.canvas_min.x) * 0.3f, v.canvas_min.y + (v.canvas_max.y - v.canvas_min.y) * 0.6f);
    ui_->set_mouse(at.x, at.y, false);
    frames(d.session, d.state, d.cache, 1, &d.player);
    for (const float notches : {1.0f, -1.0f, 1.0f, 1.0f}) {
        const float zoom = v.zoom;
        const ImVec2 under = v.transform.to_image(at);
        ImGui::SetCurrentContext(ui_->imgui());
        ImGui::GetIO().MouseWheel = notches;
        frames(d.session, d.state, d.cache, 1, &d.player);
        const float ratio = notches > 0 ? v.zoom / zoom : zoom / v.zoom;
        EXPECT_GE(ratio, 1.10f) << notches;
        EXPECT_LE(ratio, 1.25f) << notches;
        const ImVec2 after = v.transform.to_image(at);
        // Within a screen pixel (the origin is rounded to whole pixels).
        EXPECT_NEAR(after.x, under.x, 1.0 / v.zoom) << notches;
        EXPECT_NEAR(after.y, under.y, 1.0 / v.zoom) << notches;
    }
    ui_->set_mouse(-1, -1, false);
}

// The wheel over a panel scrolls it (a notch down moves the text up; the way back up returns).
void Pointer1366::wheel_scrolls(Desk& d, const char* window_id) {
    const ImGuiWindow* w = ImGui::FindWindowByName(window_id);
    ASSERT_NE(w, nullptr) << window_id;
    ASSERT_GT(w->ScrollMax.y, 0.0f) << window_id << ": nothing to scroll at 1366x768";
    const ImVec2 at((w->InnerRect.Min.x + w->InnerRect.Max.x) / 2, (w->InnerRect.Min.y + w->InnerRect.Max.y) / 2);
    ui_->set_mouse(at.x, at.y, false);
    frames(d.session, d.state, d.cache, 1, &d.player);
    const float before = w->Scroll.y;
    ImGui::SetCurrentContext(ui_->imgui());
    ImGui::GetIO().MouseWheel = -1.0f;
    frames(d.session, d.state, d.cache, 2, &d.player);
    EXPECT_GT(w->Scroll.y, before) << window_id;
    ImGui::GetIO().MouseWheel = 1.0f;
    frames(d.session, d.state, d.cache, 2, &d.player);
    EXPECT_EQ(w->Scroll.y, before) << window_id;
    ui_->set_mouse(-1, -1, false);
}

TEST_F(Pointer1366, TheWheelScrollsTheLessonTextAndTheInspector) {
    Desk d;
    ui_->set_mouse(-1, -1, false);
    frames(d.session, d.state, d.cache, 3, &d.player);
    ImGui::SetCurrentContext(ui_->imgui());
    wheel_scrolls(d, "###Lesson");
    wheel_scrolls(d, "###Inspector");
}

// At the desk too, D pages the lesson text down and W back up: the keyboard alone (and a
// clicker's keys) read a step to its end.
TEST_F(Pointer1366, DAndWPageTheLessonTextAtTheDesk) {
    Desk d;
    ui_->set_mouse(-1, -1, false);
    frames(d.session, d.state, d.cache, 3, &d.player);
    ImGui::SetCurrentContext(ui_->imgui());
    const ImGuiWindow* w = ImGui::FindWindowByName("###Lesson");
    ASSERT_NE(w, nullptr);
    ASSERT_GT(w->ScrollMax.y, 0.0f);
    EXPECT_EQ(w->Scroll.y, 0.0f);
    float last = 0.0f;
    for (int i = 0; i < 20 && w->Scroll.y < w->ScrollMax.y; ++i) {
        keys_ = {Key::lesson_page_down};
        frames(d.session, d.state, d.cache, 2, &d.player);
        ASSERT_GT(w->Scroll.y, last) << "page " << i + 1;
        // A page keeps a line of the last one in view.
        EXPECT_LE(w->Scroll.y - last, w->InnerRect.GetHeight()) << "page " << i + 1;
        last = w->Scroll.y;
    }
    EXPECT_EQ(w->Scroll.y, w->ScrollMax.y) << "the step's end is reached";
    for (int i = 0; i < 20 && w->Scroll.y > 0.0f; ++i) {
        keys_ = {Key::lesson_page_up};
        frames(d.session, d.state, d.cache, 2, &d.player);
    }
    EXPECT_EQ(w->Scroll.y, 0.0f);
}

}  // namespace
}  // namespace shadestep::ui
