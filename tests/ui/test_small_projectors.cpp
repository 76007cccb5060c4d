// Small projectors. In presentation at 1280x720 and 1024x768, lesson 06 step 1:
// the lesson's text (its narrative, not the title, the counter or the controls above it) is
// visible over at least 40% of the right-hand column's height (the display's), read from the
// lesson window's draw list; D scrolls it a page down and W back; the "off the lesson step"
// notice is one line.
#include "headless_suite.hpp"
#include "png.hpp"
#include "test_util.hpp"

#include "shadestep/ui/lesson_panel.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

// A line of glyphs drawn in one window: its characters without spaces (a space draws no quad),
// the top and bottom of its glyph quads.
struct DrawnLine {
    std::string text;
    float top = 0, bottom = 0;
};

// The lines of text `window` drew in the last frame, in drawing order: a glyph left of the one
// drawn before it, or a line lower, starts a new line (ImGui draws a text line left to right).
std::vector<DrawnLine> drawn_lines(const ImGuiWindow& window) {
    std::map<std::array<float, 4>, unsigned> glyphs;
    for (ImFont* font : ImGui::GetIO().Fonts->Fonts)
        for (const ImFontGlyph& g : font->Glyphs)
            if (g.Visible) glyphs[{g.U0, g.V0, g.U1, g.V1}] = g.Codepoint;
    std::vector<DrawnLine> out;
    float last_x = 0, last_bottom = 0;
    const ImVector<ImDrawVert>& v = window.DrawList->VtxBuffer;
    for (int i = 0; i + 3 < v.Size; ++i) {
        const auto it = glyphs.find({v[i].uv.x, v[i].uv.y, v[i + 2].uv.x, v[i + 2].uv.y});
        if (it == glyphs.end() || v[i + 1].uv.y != v[i].uv.y || v[i + 3].uv.x != v[i].uv.x) continue;
        const float x = v[i].pos.x, top = v[i].pos.y, bottom = v[i + 2].pos.y;
        if (out.empty() || x < last_x || top >= last_bottom) out.emplace_back(DrawnLine{"", top, bottom});
        DrawnLine& line = out.back();
        line.top = std::min(line.top, top);
        line.bottom = std::max(line.bottom, bottom);
        const unsigned c = it->second;
        if (c < 0x80) line.text += char(c);
        else if (c < 0x800) line.text += {char(0xC0 | (c >> 6)), char(0x80 | (c & 0x3F))};
        else line.text += {char(0xE0 | (c >> 12)), char(0x80 | ((c >> 6) & 0x3F)), char(0x80 | (c & 0x3F))};
        last_x = x;
        last_bottom = line.bottom;
        i += 3;
    }
    return out;
}

std::string without_spaces(const std::string& s) {
    std::string out;
    for (char c : s)
        if (c != ' ' && c != '\n') out += c;
    return out;
}

// Where the lesson's narrative starts on screen and how much of the panel is left for it.
struct LessonText {
    bool found = false;
    float first_line_top = 0;  // the narrative's first line
    float visible = 0;         // from there to the bottom of the lesson window's view
    float scroll = 0;
};
LessonText lesson_text(const std::string& narrative) {
    LessonText t;
    const ImGuiWindow* w = ImGui::FindWindowByName("###Lesson");
    if (w == nullptr) return t;
    const std::string wanted = without_spaces(narrative);
    for (const DrawnLine& line : drawn_lines(*w)) {
        if (line.text.size() < 10 || wanted.rfind(line.text, 0) != 0) continue;  // the narrative's first line
        t.found = true;
        t.first_line_top = line.top;
        t.visible = w->InnerClipRect.Max.y - std::max(line.top, w->InnerClipRect.Min.y);
        break;
    }
    t.scroll = w->Scroll.y;
    if (!t.found && std::getenv("SHADESTEP_DEBUG_LINES")) {
        for (const DrawnLine& line : drawn_lines(*w)) std::fprintf(stderr, "  [%.0f] %s\n", line.top, line.text.c_str());
        std::fprintf(stderr, "  wanted %s\n", wanted.substr(0, 60).c_str());
    }
    return t;
}

template <int W, int H>
class SmallProjector : public testing::HeadlessSuite<W, H> {
protected:
    using Base = testing::HeadlessSuite<W, H>;
    // Lesson 06 step 1 in presentation at W x H and text scale `scale`: the narrative's share of
    // the column, then a page down (D) and back (W).
    static void lesson_text_is_read(float scale, Language lang) {
        Session session;
        AppState state;
        LessonPlayer player;
        WorkspaceCache cache;
        player.set_catalog(list_lessons(SHADESTEP_LESSONS));  // the lesson list, as the window has it
        ASSERT_TRUE(player.open(std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json", 0, session, &state.view).ok());
        session.wait_idle();
        handle_key(Key::presentation, &state, nullptr);
        state.view.scale = scale;
        state.view.lang = lang;
        const std::string name = std::to_string(W) + "x" + std::to_string(H) + " at " + std::to_string(scale) + "x " +
                                 (lang == Language::pt ? "pt" : "en");
        const Framebuffer f = Base::frames(session, state, cache, 3, &player);
        EXPECT_TRUE(io::write_png(testing::out_dir() / ("small-projector-" + std::to_string(W) + "x" + std::to_string(H) + "-" +
                                                        std::to_string(int(scale * 10)) + ".png"),
                                  f)
                        .ok());
        ImGui::SetCurrentContext(Base::ui_->imgui());
        ASSERT_TRUE(player.texts().ready) << name;
        const LessonText before = lesson_text(player.texts().text);
        ASSERT_TRUE(before.found) << name << ": the narrative's first line is not on screen";
        EXPECT_GE(before.visible, 0.4f * float(H)) << name << ": the lesson text gets " << before.visible << " px of a " << H
                                                   << " px column";
        EXPECT_EQ(before.scroll, 0.0f) << name;
        // D: a page down (the narrative's first line moves up by most of the panel's height).
        const ImGuiWindow* panel = ImGui::FindWindowByName("###Lesson");
        ASSERT_NE(panel, nullptr);
        const float page = panel->InnerRect.GetHeight();
        const float max_scroll = panel->ScrollMax.y;
        if (max_scroll <= 0.0f) {  // the whole step fits (1x): nothing to page
            EXPECT_LE(scale, 1.0f) << name << ": nothing to scroll";
            return;
        }
        Base::keys_ = {Key::lesson_page_down};
        Base::frames(session, state, cache, 2, &player);
        ImGui::SetCurrentContext(Base::ui_->imgui());
        const ImGuiWindow* after = ImGui::FindWindowByName("###Lesson");
        EXPECT_NEAR(after->Scroll.y, std::min(max_scroll, page - ImGui::GetTextLineHeightWithSpacing()), 1.0f) << name;
        EXPECT_EQ(state.view.lesson_scroll_pages, 0) << name;
        // W: back up to the top.
        Base::keys_ = {Key::lesson_page_up};
        Base::frames(session, state, cache, 2, &player);
        ImGui::SetCurrentContext(Base::ui_->imgui());
        EXPECT_EQ(ImGui::FindWindowByName("###Lesson")->Scroll.y, 0.0f) << name;
        const LessonText back = lesson_text(player.texts().text);
        EXPECT_TRUE(back.found) << name;
        EXPECT_NEAR(back.first_line_top, before.first_line_top, 0.5f) << name;
    }

    // Off the lesson step (Right from its pixel): the notice is one line of the lesson panel,
    // and the narrative still gets 35% of the column (40% without the notice).
    static void the_notice_is_one_line(float scale) {
        Session session;
        AppState state;
        LessonPlayer player;
        WorkspaceCache cache;
        player.set_catalog(list_lessons(SHADESTEP_LESSONS));  // the lesson list, as the window has it
        ASSERT_TRUE(player.open(std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json", 0, session, &state.view).ok());
        session.wait_idle();
        handle_key(Key::presentation, &state, nullptr);
        state.view.scale = scale;
        Base::frames(session, state, cache, 2, &player);
        Base::keys_ = {Key::right, Key::right};
        Base::frames(session, state, cache, 3, &player);
        ASSERT_TRUE(player.away(state.view));
        ImGui::SetCurrentContext(Base::ui_->imgui());
        const std::string notice =
            without_spaces(format(tr(state.view.lang, Text::lesson_left_step), state.view.step + 1, *player.focus_step() + 1));
        const ImGuiWindow* w = ImGui::FindWindowByName("###Lesson");
        ASSERT_NE(w, nullptr);
        int lines = 0;
        for (const DrawnLine& line : drawn_lines(*w)) lines += line.text == notice;
        EXPECT_EQ(lines, 1) << W << "x" << H << " at " << scale << "x: the notice \"" << notice << "\" is not one whole line";
        if (scale > 2.0f) return;  // at 3x a 720p column holds the title and a few lines (ui/README.md)
        const LessonText t = lesson_text(player.texts().text);
        ASSERT_TRUE(t.found);
        // Its one line (desk size, about 30 px with its spacing) comes out of the text's room.
        EXPECT_GE(t.visible, 0.35f * float(H)) << W << "x" << H << " at " << scale << "x with the notice";
    }
};

using SmallProjector720 = SmallProjector<1280, 720>;
using SmallProjector768 = SmallProjector<1024, 768>;

TEST_F(SmallProjector720, TheLessonTextGetsFortyPercentOfTheColumnAndPagesWithDAndW) {
    for (float scale : {1.0f, 2.0f})
        for (Language lang : {Language::pt, Language::en}) lesson_text_is_read(scale, lang);
}
TEST_F(SmallProjector768, TheLessonTextGetsFortyPercentOfTheColumnAndPagesWithDAndW) {
    for (float scale : {1.0f, 2.0f})
        for (Language lang : {Language::pt, Language::en}) lesson_text_is_read(scale, lang);
}
TEST_F(SmallProjector720, TheOffTheStepNoticeIsOneLine) {
    for (float scale : {1.0f, 2.0f, 3.0f}) the_notice_is_one_line(scale);
}
TEST_F(SmallProjector768, TheOffTheStepNoticeIsOneLine) {
    for (float scale : {1.0f, 2.0f, 3.0f}) the_notice_is_one_line(scale);
}

}  // namespace
}  // namespace shadestep::ui
