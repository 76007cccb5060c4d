// Narrow screens (a phone, 390x844): one column with a row of tabs (Stage, Lesson, Inspector,
// Compare, Mach, Maps, Scene controls), the tab's pane under it over the whole width, nothing in the
// strip the host's own buttons cover (AppState::reserved_bottom: the page's Open and PNG), no
// pane scrolled sideways, and lesson 01 followed to its end by taps on the drawn controls
// alone (the press a frame after the finger's place, as ui/input_queue.hpp hands a tap to ImGui).
#include "headless_suite.hpp"
#include "png.hpp"

#include "shadestep/ui/input_queue.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/strings.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

constexpr int kW = 390, kH = 844;
constexpr float kReserved = 34.0f;

// Where `label` is drawn in `window` in the last frame (and that window is shown).
std::optional<ImVec2> drawn_label(const char* window, const std::string& label) {
    const ImGuiWindow* w = ImGui::FindWindowByName(window);
    if (w == nullptr || !w->WasActive) return std::nullopt;
    return find_drawn_label(ImGui::GetDrawData(), window, label);
}

class Narrow390 : public testing::HeadlessSuite<kW, kH> {
protected:
    struct Page {
        Session session;
        AppState state;
        LessonPlayer player;
        WorkspaceCache cache;
    };
    static void open_lesson_01(Page& p) {
        p.player.set_catalog(list_lessons(SHADESTEP_LESSONS));
        ASSERT_TRUE(p.player.open(std::filesystem::path(SHADESTEP_LESSONS) / "01-illumination.json", 0, p.session, &p.state.view).ok());
        p.session.wait_idle();
        p.state.reserved_bottom = kReserved;
        ui_->set_mouse(-1, -1, false);
        frames(p.session, p.state, p.cache, 3, &p.player);
    }
    // A tap on `label` drawn in `window`: the finger's place, the press, the release, a frame each.
    static ::testing::AssertionResult tap(Page& p, const char* window, const char* label) {
        ImGui::SetCurrentContext(ui_->imgui());
        const std::optional<ImVec2> at = drawn_label(window, label);
        if (!at) return ::testing::AssertionFailure() << "\"" << label << "\" is not drawn in " << window;
        ui_->set_mouse(at->x, at->y, false);
        frames(p.session, p.state, p.cache, 1, &p.player);
        ui_->set_mouse(at->x, at->y, true);
        frames(p.session, p.state, p.cache, 1, &p.player);
        ui_->set_mouse(at->x, at->y, false);
        frames(p.session, p.state, p.cache, 1, &p.player);
        ui_->set_mouse(-1, -1, false);
        frames(p.session, p.state, p.cache, 1, &p.player);
        p.session.wait_idle();
        frames(p.session, p.state, p.cache, 1, &p.player);
        return ::testing::AssertionSuccess();
    }
    // The windows drawn in the last frame: inside the display above the reserved strip, none
    // overlapping another, none scrolled or scrollable sideways.
    static void expect_tiled(const std::string& what) {
        ImGui::SetCurrentContext(ui_->imgui());
        std::vector<const ImGuiWindow*> shown;
        for (const ImGuiWindow* w : GImGui->Windows)
            if (w->WasActive && !w->Hidden && (w->Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup)) == 0)
                shown.push_back(w);
        ASSERT_GE(shown.size(), 3u) << what;
        for (const ImGuiWindow* w : shown) {
            const ImRect r = w->Rect();
            EXPECT_GE(r.Min.x, 0.0f) << what << ": " << w->Name;
            EXPECT_GE(r.Min.y, 0.0f) << what << ": " << w->Name;
            EXPECT_LE(r.Max.x, float(kW)) << what << ": " << w->Name;
            EXPECT_LE(r.Max.y, float(kH) - kReserved) << what << ": " << w->Name << " reaches under the host's buttons";
            EXPECT_EQ(w->ScrollMax.x, 0.0f) << what << ": " << w->Name << " scrolls sideways";
            for (const ImGuiWindow* o : shown) {
                if (o == w) continue;
                const ImRect q = o->Rect();
                const float ox = std::min(r.Max.x, q.Max.x) - std::max(r.Min.x, q.Min.x);
                const float oy = std::min(r.Max.y, q.Max.y) - std::max(r.Min.y, q.Min.y);
                EXPECT_FALSE(ox > 0.5f && oy > 0.5f) << what << ": " << w->Name << " overlaps " << o->Name;
            }
        }
    }
};

TEST_F(Narrow390, EveryTabShowsItsPaneOverTheWholeWidthAndNothingUnderTheHostsButtons) {
    Page p;
    open_lesson_01(p);
    const Language lang = p.state.view.lang;
    struct Want {
        Text tab;
        const char* window;  // the pane's window
    };
    const Want panes[] = {{Text::window_lesson, "###Lesson"},       {Text::window_inspector, "###Inspector"},
                          {Text::window_compare, "###Compare"},     {Text::window_mach, "###Mach bands"},
                          {Text::window_maps, "###Maps"},
                          {Text::window_controls, "###Scene controls"}, {Text::window_stage, "###Stage"}};
    for (const Want& w : panes) {
        ASSERT_TRUE(tap(p, "###Panes", tr(lang, w.tab)));
        frames(p.session, p.state, p.cache, 2, &p.player);
        ImGui::SetCurrentContext(ui_->imgui());
        const ImGuiWindow* pane = ImGui::FindWindowByName(w.window);
        ASSERT_NE(pane, nullptr) << w.window;
        EXPECT_TRUE(pane->WasActive) << w.window << " is not shown after its tab";
        EXPECT_EQ(pane->Rect().GetWidth(), float(kW)) << w.window;
        EXPECT_EQ(pane->Rect().Max.y, float(kH) - kReserved) << w.window;
        expect_tiled(w.window);
        // The other panes are not drawn.
        for (const Want& o : panes)
            if (o.window != w.window) {
                const ImGuiWindow* other = ImGui::FindWindowByName(o.window);
                EXPECT_TRUE(other == nullptr || !other->WasActive) << o.window << " shown beside " << w.window;
            }
        const Framebuffer f = frames(p.session, p.state, p.cache, 1, &p.player);
        std::string file = std::string("narrow-390x844-") + (w.window + 3) + ".png";
        for (char& c : file)
            if (c == ' ') c = '-';
        EXPECT_TRUE(io::write_png(testing::out_dir() / file, f).ok());
    }
    // Keys still switch the tabs, and the pane follows: 2 Compare, 3 Mach, 1 the stage.
    keys_ = {Key::tab_compare};
    frames(p.session, p.state, p.cache, 2, &p.player);
    EXPECT_EQ(p.state.modes.pane, Pane::compare);
    keys_ = {Key::tab_step};
    frames(p.session, p.state, p.cache, 2, &p.player);
    EXPECT_EQ(p.state.modes.pane, Pane::stage);
}

TEST_F(Narrow390, LessonOneIsFollowedToItsEndByTapsAlone) {
    Page p;
    open_lesson_01(p);
    const Language lang = p.state.view.lang;
    ASSERT_TRUE(tap(p, "###Panes", tr(lang, Text::window_lesson)));
    ASSERT_EQ(p.state.modes.pane, Pane::lesson);
    const std::size_t n = p.player.step_count();
    ASSERT_GE(n, 2u);
    for (std::size_t k = 1; k < n; ++k) {
        ASSERT_EQ(p.player.step(), k - 1);
        // The step's "next" button, scrolled to by the lesson pane's wheel if it is below.
        for (int i = 0; i < 40 && !drawn_label("###Lesson", tr(lang, Text::lesson_next_step)); ++i) {
            ImGui::GetIO().MouseWheel = -1.0f;
            frames(p.session, p.state, p.cache, 1, &p.player);
        }
        ASSERT_TRUE(tap(p, "###Lesson", tr(lang, Text::lesson_next_step))) << "step " << k;
        EXPECT_EQ(p.player.step(), k) << "one tap, one step";
        EXPECT_EQ(p.state.modes.pane, Pane::lesson) << "the lesson's pane stays while the student taps through it";
        // In the frame the step's text is first laid out: the lesson pane keeps its vertical
        // scrollbar's room, so a text longer than the pane wraps to the same width as a short one
        // (ImGui brings a scrollbar in a frame after the content that needs it, and under load the
        // step's numbers arrive a frame later: a text wrapped to the width without it scrolled
        // sideways for a frame).
        expect_tiled("lesson 01 step " + std::to_string(k + 1));
    }
    const Framebuffer f = frames(p.session, p.state, p.cache, 1, &p.player);
    EXPECT_TRUE(io::write_png(testing::out_dir() / "narrow-390x844-lesson-end.png", f).ok());
    // The stage of the last step, a tap away.
    ASSERT_TRUE(tap(p, "###Panes", tr(lang, Text::window_stage)));
    EXPECT_TRUE(p.state.view.stage.shown);
}

// Wider than kNarrowWidth: the desk's columns, no tab row.
using Narrow1024 = testing::HeadlessSuite<1024, 768>;
TEST_F(Narrow1024, TheDeskKeepsItsColumnsAndTheReservedStrip) {
    Session session;
    AppState state;
    LessonPlayer player;
    WorkspaceCache cache;
    player.set_catalog(list_lessons(SHADESTEP_LESSONS));
    ASSERT_TRUE(player.open(std::filesystem::path(SHADESTEP_LESSONS) / "01-illumination.json", 0, session, &state.view).ok());
    session.wait_idle();
    state.reserved_bottom = kReserved;
    frames(session, state, cache, 3, &player);
    ImGui::SetCurrentContext(ui_->imgui());
    const ImGuiWindow* tabs = ImGui::FindWindowByName("###Panes");
    EXPECT_TRUE(tabs == nullptr || !tabs->WasActive);
    for (const char* name : {"###Stage", "###Inspector", "###Lesson", "###Scene controls"}) {
        const ImGuiWindow* w = ImGui::FindWindowByName(name);
        ASSERT_NE(w, nullptr) << name;
        EXPECT_TRUE(w->WasActive) << name;
        EXPECT_EQ(w->Rect().Max.y, 768.0f - kReserved) << name;
    }
}

}  // namespace
}  // namespace shadestep::ui
