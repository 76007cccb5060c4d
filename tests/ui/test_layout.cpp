// The window's layout in a classroom (presentation) and at a desk. From the
// ImGui draw lists of real frames: no glyph of any text lies outside the clip rectangle of its
// panel (a label cut at a panel's edge), no panel scrolls sideways, the presentation stage takes
// at least half the window, and its cells do not shrink when the text grows.
#include "headless_suite.hpp"
#include "png.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::ui {
namespace {

// Glyph quads drawn (even partly) outside the clip rectangle they were drawn with: text cut at a
// panel's edge. Across every window; vertically only in windows that cannot scroll (a scrolling
// panel's last line may be half in view). Returns one description per window with cut text.
std::vector<std::string> cut_text() {
    std::map<std::array<float, 4>, unsigned> glyphs;
    for (ImFont* font : ImGui::GetIO().Fonts->Fonts)
        for (const ImFontGlyph& g : font->Glyphs)
            if (g.Visible) glyphs[{g.U0, g.V0, g.U1, g.V1}] = g.Codepoint;
    std::vector<std::string> out;
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
        if (!w->WasActive || w->Hidden || w->DrawList == nullptr) continue;
        const ImDrawList& dl = *w->DrawList;
        const bool scrolls_y = w->ScrollMax.y > 0.0f;
        std::string cut;
        int count = 0;
        for (const ImDrawCmd& cmd : dl.CmdBuffer) {
            const ImVec4 c = cmd.ClipRect;
            for (unsigned i = cmd.IdxOffset; i + 5 < cmd.IdxOffset + cmd.ElemCount;) {
                const ImDrawIdx* idx = dl.IdxBuffer.Data + i;
                const unsigned v0 = unsigned(idx[0]) + cmd.VtxOffset;
                const bool quad = idx[1] == idx[0] + 1 && idx[2] == idx[0] + 2 && idx[3] == idx[0] && idx[4] == idx[0] + 2 &&
                                  idx[5] == idx[0] + 3 && v0 + 3 < unsigned(dl.VtxBuffer.Size);
                if (!quad) {
                    i += 3;
                    continue;
                }
                const ImDrawVert* v = dl.VtxBuffer.Data + v0;
                const auto g = glyphs.find({v[0].uv.x, v[0].uv.y, v[2].uv.x, v[2].uv.y});
                if (g == glyphs.end()) {
                    // A font-atlas quad that is not a whole glyph: a glyph cut on the CPU to a
                    // widget's frame (ImGui's RenderTextClipped), i.e. a label that does not fit.
                    // (The atlas's white pixel has one uv for all four corners.)
                    if (cmd.TextureId == ImGui::GetIO().Fonts->TexID && (v[0].uv.x != v[2].uv.x || v[0].uv.y != v[2].uv.y)) {
                        if (count < 40) cut += '~';
                        ++count;
                    }
                    i += 6;
                    continue;
                }
                const float x0 = v[0].pos.x, x1 = v[2].pos.x, y0 = v[0].pos.y, y1 = v[2].pos.y;
                const float slack = 0.5f;
                const bool out_x = x0 < c.x - slack || x1 > c.z + slack;
                const bool out_y = !scrolls_y && (y0 < c.y - slack || y1 > c.w + slack);
                if ((out_x || out_y) && g->second > ' ') {
                    if (count < 40) cut += char(g->second < 0x80 ? g->second : '?');
                    ++count;
                }
                i += 6;
            }
        }
        if (count > 0) out.push_back(std::string(w->Name) + ": " + std::to_string(count) + " glyphs cut (\"" + cut + "\")");
    }
    return out;
}

// Numbers drawn with a decimal point ("0.50": a digit, '.', a digit, side by side on one line),
// in any window's draw list or the foreground list: in Portuguese every number is written with
// the decimal comma. Each hit names the window and the text around it.
std::vector<std::string> decimal_points() {
    std::map<std::array<float, 4>, unsigned> glyphs;
    for (ImFont* font : ImGui::GetIO().Fonts->Fonts)
        for (const ImFontGlyph& g : font->Glyphs)
            if (g.Visible) glyphs[{g.U0, g.V0, g.U1, g.V1}] = g.Codepoint;
    struct Glyph {
        unsigned c;
        float x0, x1, y0;
    };
    std::vector<std::string> out;
    const ImDrawData* data = ImGui::GetDrawData();
    if (data == nullptr) return {"no draw data"};
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList& dl = *data->CmdLists[l];
        std::vector<Glyph> seen;
        for (int i = 0; i + 3 < dl.VtxBuffer.Size; ++i) {
            const ImDrawVert* v = dl.VtxBuffer.Data + i;
            const auto it = glyphs.find({v[0].uv.x, v[0].uv.y, v[2].uv.x, v[2].uv.y});
            if (it == glyphs.end() || v[1].uv.y != v[0].uv.y || v[3].uv.x != v[0].uv.x) continue;
            seen.push_back(Glyph{it->second, v[0].pos.x, v[2].pos.x, v[0].pos.y});
            i += 3;
        }
        const float near = ImGui::GetFontSize() * 0.2f;
        const auto digit = [](unsigned c) { return c >= '0' && c <= '9'; };
        for (std::size_t i = 0; i + 2 < seen.size(); ++i) {
            // Side by side: each glyph starts right after the one before, the two digits on one line.
            if (!digit(seen[i].c) || seen[i + 1].c != '.' || !digit(seen[i + 2].c)) continue;
            if (seen[i + 1].x0 - seen[i].x1 > near || seen[i + 2].x0 - seen[i + 1].x1 > near || seen[i + 2].x0 < seen[i].x0) continue;
            if (std::abs(seen[i + 2].y0 - seen[i].y0) > near) continue;
            std::string around;
            for (std::size_t k = i >= 6 ? i - 6 : 0; k < std::min(seen.size(), i + 9); ++k) around += char(seen[k].c < 0x80 ? seen[k].c : '?');
            out.push_back(std::string(dl._OwnerName ? dl._OwnerName : "?") + ": \"" + around + "\"");
        }
    }
    return out;
}

// The inspector's term table (the illumination model's terms, per channel): its header, the
// word "termo" / "term" then R, G, B, drawn on one line, each letter over its column of the first
// row's values (the emission row, its three numbers). "" when it is, else what is wrong.
std::string term_header(std::string_view word) {
    std::map<std::array<float, 4>, unsigned> glyphs;
    for (ImFont* font : ImGui::GetIO().Fonts->Fonts)
        for (const ImFontGlyph& g : font->Glyphs)
            if (g.Visible) glyphs[{g.U0, g.V0, g.U1, g.V1}] = g.Codepoint;
    struct Glyph {
        unsigned c;
        float x0, x1, y0, y1;
    };
    const ImDrawData* data = ImGui::GetDrawData();
    if (data == nullptr) return "no draw data";
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList& dl = *data->CmdLists[l];
        std::vector<Glyph> seen;
        for (int i = 0; i + 3 < dl.VtxBuffer.Size; ++i) {
            const ImDrawVert* v = dl.VtxBuffer.Data + i;
            const auto it = glyphs.find({v[0].uv.x, v[0].uv.y, v[2].uv.x, v[2].uv.y});
            if (it == glyphs.end() || v[1].uv.y != v[0].uv.y || v[3].uv.x != v[0].uv.x) continue;
            seen.push_back(Glyph{it->second, v[0].pos.x, v[2].pos.x, v[0].pos.y, v[2].pos.y});
            i += 3;
        }
        for (std::size_t i = 0; i + word.size() + 3 <= seen.size(); ++i) {
            bool match = true;
            for (std::size_t k = 0; k < word.size() && match; ++k) match = seen[i + k].c == unsigned(word[k]);
            const std::size_t r = i + word.size();
            if (!match || seen[r].c != 'R' || seen[r + 1].c != 'G' || seen[r + 2].c != 'B') continue;
            const float line = seen[i].y1 - seen[i].y0;
            std::string problems;
            for (std::size_t k = r; k < r + 3; ++k)
                if (std::abs(seen[k].y0 - seen[i].y0) > line * 0.3f)
                    problems += std::string(1, char(seen[k].c)) + " is on another line than \"" + std::string(word) + "\"; ";
            // The first row: its glyphs on the line under the header, its numbers the runs of
            // digits (with their sign, comma, point and parentheses) at least a glyph apart.
            std::vector<std::pair<float, float>> columns;  // x0, x1 of each number
            float row_y = -1;  // the first glyph below the header's line starts the row
            for (std::size_t k = r + 3; k < seen.size(); ++k) {
                if (seen[k].y0 <= seen[r + 2].y0 + line * 0.5f) continue;
                if (row_y < 0) row_y = seen[k].y0;
                if (seen[k].y0 > row_y + line * 1.2f) break;
                const unsigned c = seen[k].c;
                if (!((c >= '0' && c <= '9') || c == ',' || c == '.' || c == '-' || c == '(' || c == ')' || c == '?')) continue;
                if (!columns.empty() && seen[k].x0 - columns.back().second < line * 0.5f) columns.back().second = seen[k].x1;
                else columns.emplace_back(seen[k].x0, seen[k].x1);
            }
            if (columns.size() < 3) return problems + "the first row has " + std::to_string(columns.size()) + " numbers";
            // The three values are the last three runs (a label may hold digits: "luz 0").
            columns.erase(columns.begin(), columns.end() - 3);
            for (std::size_t k = 0; k < 3; ++k) {
                const float x = 0.5f * (seen[r + k].x0 + seen[r + k].x1);
                if (x < columns[k].first - line || x > columns[k].second + line)
                    problems += std::string(1, char(seen[r + k].c)) + " (x " + std::to_string(int(x)) + ") is not over its column (" +
                                std::to_string(int(columns[k].first)) + " to " + std::to_string(int(columns[k].second)) + "); ";
            }
            return problems;
        }
    }
    return "no \"" + std::string(word) + " R G B\" drawn";
}

// Panels that scroll sideways.
std::vector<std::string> sideways() {
    std::vector<std::string> out;
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
        if (!w->WasActive || w->Hidden) continue;
        if (w->ScrollMax.x > 0.0f) out.push_back(std::string(w->Name) + " scrolls sideways by " + std::to_string(w->ScrollMax.x) + " px");
    }
    return out;
}

std::string joined(const std::vector<std::string>& v) {
    std::ostringstream o;
    for (const std::string& s : v) o << "\n  " << s;
    return o.str();
}

template <int W, int H>
class Layout : public testing::HeadlessSuite<W, H> {
protected:
    using Base = testing::HeadlessSuite<W, H>;
    // A lesson at a pixel step (every inspector section on), in presentation or at the desk, at
    // w x h and text scale `scale`, on tab `tab`: the frame's problems, and the stage's cell size.
    struct Seen {
        std::vector<std::string> cut, sideways, decimal_points;
        std::string term_header;  // term_header(): "" when the term table's header is one line over its columns
        float zoom = 0, stage_w = 0;
    };
    static Seen look(const char* lesson_file, bool presentation, float scale, int w, int h, Tab tab, Language lang,
                     const std::string& png = "") {
        Session session(headless_ui::gl_reference_renderer());  // Compare shows OpenGL's image and the difference map
        AppState state;
        LessonPlayer player;
        WorkspaceCache cache;
        const Result<bool> opened = player.open(std::filesystem::path(SHADESTEP_LESSONS) / lesson_file, 0, session, &state.view);
        EXPECT_TRUE(opened.ok()) << (opened ? "" : opened.error().message());
        session.wait_idle();
        if (presentation) handle_key(Key::presentation, &state, nullptr);
        state.view.scale = scale;
        state.view.lang = lang;
        Base::frames(session, state, cache, 1, &player, w, h);
        // A pixel step in the middle of the recording.
        const Recording& rec = session.view().traced->recording;
        state.view.step = step_forward(rec, rec.step_count() / 2, StepUnit::pixel);
        state.view.tab = tab;
        // The layout is right on the first frame (Desk.TheLayoutIsRightOnTheFirstFrame), but ImGui
        // computes a window's scroll range and scrollbar at Begin from the previous frame's
        // content, so the checks read the third frame. Compare and Mach bands also wait for their
        // images, which reach the GPU one a frame.
        const Framebuffer f = Base::frames(session, state, cache, tab == Tab::step ? 3 : 7, &player, w, h);
        if (!png.empty()) {
            EXPECT_TRUE(io::write_png(testing::out_dir() / png, f).ok());
        }
        ImGui::SetCurrentContext(Base::ui_->imgui());
        Seen seen;
        seen.cut = cut_text();
        seen.sideways = sideways();
        seen.decimal_points = decimal_points();
        seen.term_header = term_header(lang == Language::pt ? "termo" : "term");
        seen.zoom = state.view.stage.zoom;
        if (ImGuiWindow* stage = ImGui::FindWindowByName("###Stage")) seen.stage_w = stage->Size.x;
        return seen;
    }
    // Presentation at w x h, scale 1 to 3: the stage at least half the window and its cells as
    // large at 3x as at 1x. `strict`: also nothing cut and nothing sideways, on the Step and
    // Compare tabs.
    static void presentation_at(int w, int h, bool strict) {
        float previous_zoom = 0;
        for (float scale : {1.0f, 2.0f, 3.0f}) {
            const std::string name = "layout-presentation-" + std::to_string(w) + "x" + std::to_string(h) + "-" +
                                     std::to_string(int(scale)) + "x";
            const Seen step = look("06-gouraud-scanline.json", true, scale, w, h, Tab::step, Language::pt, name + ".png");
            EXPECT_GE(step.stage_w, 0.5f * float(w)) << name;
            EXPECT_GE(step.zoom, previous_zoom - 1e-3f) << name << ": the stage's cells shrank as the text grew";
            previous_zoom = step.zoom;
            if (!strict) continue;
            EXPECT_TRUE(step.cut.empty()) << name << joined(step.cut);
            EXPECT_TRUE(step.sideways.empty()) << name << joined(step.sideways);
            const Seen compare = look("06-gouraud-scanline.json", true, scale, w, h, Tab::compare, Language::pt, name + "-compare.png");
            EXPECT_TRUE(compare.cut.empty()) << name << " compare" << joined(compare.cut);
            EXPECT_TRUE(compare.sideways.empty()) << name << " compare" << joined(compare.sideways);
        }
    }
    // The key table (the "?" key) on a w x h display, at text scale 1 to 3 in presentation (1 at
    // the desk), in both languages: read whole (no scroll range either way, no glyph cut, inside
    // the display), its text never under 13 px, and at least `min_px` (or the whole text size,
    // when that is smaller).
    static void key_table_at(int w, int h, bool presentation, float min_px) {
        for (float scale : {1.0f, 2.0f, 3.0f}) {
            if (!presentation && scale > 1.0f) continue;
            for (Language lang : {Language::pt, Language::en}) {
              for (bool clicker : {false, true}) {  // the table shows the clicker mapping in force
                Session session;
                AppState state;
                WorkspaceCache cache;
                EXPECT_TRUE(session.open(testing::lesson("deck-triangle.json")).ok());
                session.wait_idle();
                if (presentation) handle_key(Key::presentation, &state, nullptr);
                state.view.scale = scale;
                state.view.lang = lang;
                state.modes.show_help = true;
                state.view.clicker = clicker;
                const std::string name = std::string(presentation ? "presentation-" : "desk-") + std::to_string(w) + "x" +
                                         std::to_string(h) + "-" + std::to_string(int(scale)) + "x-" +
                                         (lang == Language::pt ? "pt" : "en") + (clicker ? "-clicker" : "");
                // The window sizes itself to its table a frame after it opens (ImGui's auto-fit).
                const Framebuffer f = Base::frames(session, state, cache, 4, nullptr, w, h);
                EXPECT_TRUE(io::write_png(testing::out_dir() / ("key-table-" + name + ".png"), f).ok());
                ImGui::SetCurrentContext(Base::ui_->imgui());
                const ImGuiWindow* keys = ImGui::FindWindowByName("###Keys");
                ASSERT_NE(keys, nullptr) << name;
                EXPECT_TRUE(keys->Active) << name;
                EXPECT_EQ(keys->ScrollMax.y, 0.0f) << name << ": the key table scrolls";
                EXPECT_EQ(keys->ScrollMax.x, 0.0f) << name << ": the key table scrolls sideways";
                EXPECT_GE(keys->Pos.x, 0.0f) << name;
                EXPECT_GE(keys->Pos.y, 0.0f) << name;
                EXPECT_LE(keys->Pos.x + keys->Size.x, float(w)) << name;
                EXPECT_LE(keys->Pos.y + keys->Size.y, float(h)) << name;
                const float px = keys->FontWindowScale * ImGui::GetCurrentContext()->FontBaseSize;
                EXPECT_GE(px, 13.0f - 1e-3f) << name;
                EXPECT_GE(px, std::min(min_px, 16.0f * scale) - 1e-3f) << name;
                for (const std::string& cut : cut_text())
                    EXPECT_EQ(cut.find("###Keys"), std::string::npos) << name << ": " << cut;
              }
            }
        }
    }
    // The inspector's term table at a Phong pixel, at the desk (scale 1) or in presentation
    // (scale 1 to 3), in both languages: its header on one line over its columns (the inspector
    // scrolled until the header and its first row are in view).
    static void term_table_at(int w, int h, bool presentation) {
        for (float scale : {1.0f, 2.0f, 3.0f}) {
            if (!presentation && scale > 1.0f) continue;
            for (Language lang : {Language::pt, Language::en}) {
                const std::string name = std::string("term-table-") + (presentation ? "presentation-" : "desk-") + std::to_string(w) + "x" +
                                         std::to_string(h) + "-" + std::to_string(int(scale)) + "x-" + (lang == Language::pt ? "pt" : "en");
                Session session;
                AppState state;
                LessonPlayer player;
                WorkspaceCache cache;
                ASSERT_TRUE(player.open(std::filesystem::path(SHADESTEP_LESSONS) / "09-phong.json", 0, session, &state.view).ok());
                session.wait_idle();
                if (presentation) handle_key(Key::presentation, &state, nullptr);
                state.view.scale = scale;
                state.view.lang = lang;
                Base::frames(session, state, cache, 1, &player, w, h);
                const Recording& rec = session.view().traced->recording;
                state.view.step = step_forward(rec, rec.step_count() / 2, StepUnit::pixel);
                Framebuffer f = Base::frames(session, state, cache, 3, &player, w, h);
                ImGui::SetCurrentContext(Base::ui_->imgui());
                std::string header = term_header(lang == Language::pt ? "termo" : "term");
                // A line at a time (a presentation panel may show only a few) until the header and the first row are in view.
                // (A panel that shows fewer lines than the header and its row, at 3x, checks the header alone.)
                bool header_seen = header.rfind("the first row has", 0) == 0;
                for (int i = 0; i < 200 && (header.rfind("no ", 0) == 0 || header.find("the first row has") != std::string::npos); ++i) {
                    ++state.view.inspector.scroll_lines;
                    f = Base::frames(session, state, cache, 2, &player, w, h);
                    ImGui::SetCurrentContext(Base::ui_->imgui());
                    header = term_header(lang == Language::pt ? "termo" : "term");
                    if (header.rfind("the first row has", 0) == 0) header_seen = true;
                    else if (header.rfind("no ", 0) != 0 && header != "") break;  // a problem of the header itself
                }
                EXPECT_TRUE(io::write_png(testing::out_dir() / (name + ".png"), f).ok());
                if (!(header_seen && header.rfind("no ", 0) == 0)) {
                    EXPECT_EQ(header, "") << name;
                }
            }
        }
    }
};

using Layout720 = Layout<1280, 720>;
using Layout768 = Layout<1366, 768>;
using Layout1080 = Layout<1920, 1080>;
using Layout2160 = Layout<3840, 2160>;
using Desk = Layout<1366, 800>;

TEST_F(Layout720, PresentationGivesTheRoomTheStage) { presentation_at(1280, 720, false); }
TEST_F(Layout768, PresentationGivesTheRoomTheStage) { presentation_at(1366, 768, false); }
TEST_F(Layout1080, PresentationGivesTheRoomTheStage) { presentation_at(1920, 1080, false); }
TEST_F(Layout2160, PresentationGivesTheRoomTheStage) { presentation_at(3840, 2160, false); }

// At 1280x720, 1366x768, 1920x1080 and 3840x2160, scale 1 to 3: nothing cut, nothing sideways.
// (1280x720 and 1366x768 caught the wrap that widened a panel by its item spacing: a row's item
// that did not fit went to the next line by SameLine() then NewLine(), and ImGui's NewLine
// counts the cursor after SameLine, the last item's end plus the spacing, as content: the lesson
// panel's exercise buttons at 3x scrolled it sideways by 24 px, the toolbar's tabs at 1366x768
// by 3-4 px. SameLineIfFits decides before SameLine.)
TEST_F(Layout720, PresentationCutsNoLabelAndNothingScrollsSideways) { presentation_at(1280, 720, true); }
TEST_F(Layout768, PresentationCutsNoLabelAndNothingScrollsSideways) { presentation_at(1366, 768, true); }
TEST_F(Layout1080, PresentationCutsNoLabelAndNothingScrollsSideways) { presentation_at(1920, 1080, true); }
TEST_F(Layout2160, PresentationCutsNoLabelAndNothingScrollsSideways) { presentation_at(3840, 2160, true); }

// The inspector's term table at a Phong pixel: its header ("termo R G B") wrapped its "B" onto a
// line of its own at 1280 wide; now it is one line, each letter over its column, at the desk at
// 1280x720 and 1366x768 and in presentation there at text scale 1 to 3, in both languages.
TEST_F(Layout720, TheTermTablesHeaderIsOneLineOverItsColumns) {
    term_table_at(1280, 720, false);
    term_table_at(1280, 720, true);
}
TEST_F(Layout768, TheTermTablesHeaderIsOneLineOverItsColumns) {
    term_table_at(1366, 768, false);
    term_table_at(1366, 768, true);
}

// Item 1's key table: at 1280x720 in presentation its 27 rows were drawn at half the text size
// and its last two rows were cut off (a scroll bar, the last row half shown). Now the rows go into
// two pairs of columns when that gives larger text, at the largest whole pixel size that fits.
// The smallest text sizes below are what the layout gives at 2x and 3x with every key's row (the
// lesson text's pages D / W, the clicker mode's mapping and the vertex keys V / Z / 0 among them):
// 16 px at 1280x720, 17 at 1366x768, 25 at 1920x1080; at 1x presentation text is the desk's 16 px.
TEST_F(Layout720, TheKeyTableIsReadWholeWithoutScrolling) { key_table_at(1280, 720, true, 16.0f); }
TEST_F(Layout768, TheKeyTableIsReadWholeWithoutScrolling) { key_table_at(1366, 768, true, 17.0f); }
TEST_F(Layout1080, TheKeyTableIsReadWholeWithoutScrolling) { key_table_at(1920, 1080, true, 25.0f); }
TEST_F(Layout2160, TheKeyTableIsReadWholeWithoutScrolling) { key_table_at(3840, 2160, true, 32.0f); }
TEST_F(Desk, TheKeyTableIsReadWholeWithoutScrolling) { key_table_at(1024, 768, false, 16.0f); }

// Item 2: at the desk, from 1024x768 up, no panel scrolls sideways and no label is cut, in both
// languages, on every tab. (At 1024x768 the stage's header wrapped its last widget by SameLine
// then NewLine and was 5 px wider than the panel: the same cause as above.)
TEST_F(Desk, NoSidewaysScrollingFrom1024x768Up) {
    for (const auto& [w, h] : {std::pair{1024, 768}, std::pair{1280, 800}, std::pair{1366, 768}}) {
        for (Language lang : {Language::pt, Language::en}) {
            for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
                if (lang == Language::en && tab != Tab::step) continue;  // the Portuguese labels are the longer ones
                const std::string name = "layout-desk-" + std::to_string(w) + "x" + std::to_string(h) + "-" +
                                         (lang == Language::pt ? "pt" : "en") + "-" + std::to_string(int(tab));
                const Seen seen = look("06-gouraud-scanline.json", false, 1.0f, w, h, tab, lang, name + ".png");
                EXPECT_TRUE(seen.cut.empty()) << name << joined(seen.cut);
                EXPECT_TRUE(seen.sideways.empty()) << name << joined(seen.sideways);
            }
        }
    }
}

// In Portuguese no number drawn anywhere has a decimal point (the scene
// controls' fields, the Mach bands' axes and sliders, the inspector, the compare values), at the
// desk and in presentation, on every tab; in English the same frames do print "0.5000" (the
// check finds points where there are some).
TEST_F(Desk, PortugueseNumbersHaveTheDecimalCommaEverywhere) {
    for (bool presentation : {false, true}) {
        for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
            const std::string name = std::string(presentation ? "presentation" : "desk") + "-tab-" + std::to_string(int(tab));
            const Seen pt = look("06-gouraud-scanline.json", presentation, 1.0f, 1366, 800, tab, Language::pt, "decimal-pt-" + name + ".png");
            EXPECT_TRUE(pt.decimal_points.empty()) << name << joined(pt.decimal_points);
        }
    }
    const Seen en = look("06-gouraud-scanline.json", false, 1.0f, 1366, 800, Tab::step, Language::en);
    EXPECT_FALSE(en.decimal_points.empty()) << "English frames print decimal points: the check sees none";
}

// The mechanism under items 1 and 2: the toolbar is laid out before it is drawn and the panels
// under it are placed (LayOutTransportBar), so a fresh window (a new cache, the toolbar never
// drawn) has every panel in its place on the first frame: the second frame moves and resizes
// nothing, and the panels start right under the toolbar (at the desk) or beside the stage
// (presentation). The toolbar's window is as tall as the rows ImGui drew in it: no vertical
// scroll range, and its content ends at its bottom padding (within the pixel ImGui's floored
// content size loses), with a status line that wraps over several rows and without.
TEST_F(Desk, TheLayoutIsRightOnTheFirstFrame) {
    for (bool presentation : {false, true}) {
        for (float scale : {1.0f, 2.0f, 3.0f}) {
          float plain_rows = 0;  // the toolbar's content height without a status line
          for (bool message : {false, true}) {
            Session session;
            AppState state;
            LessonPlayer player;
            WorkspaceCache cache;
            ASSERT_TRUE(player.open(std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json", 0, session, &state.view).ok());
            session.wait_idle();
            if (presentation) handle_key(Key::presentation, &state, nullptr);
            state.view.scale = scale;
            if (message) {
                state.message = "captura salva em /tmp/uma/pasta/bem/comprida/para/que/a/linha/de/estado/quebre/em/varias/linhas/"
                                "shadestep-deck-triangle-gouraud-step-16.png (1366x800, passo 16, lição 06-gouraud-scanline.json passo 2 de 5)";
            }
            const auto boxes = [] {
                std::map<std::string, std::array<float, 4>> out;
                for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
                    if (w->Active && !w->Hidden && w->ParentWindow == nullptr && std::string(w->Name).rfind("##", 0) != 0)
                        out[w->Name] = {w->Pos.x, w->Pos.y, w->Size.x, w->Size.y};
                return out;
            };
            frames(session, state, cache, 1, &player, 1366, 800);
            ImGui::SetCurrentContext(ui_->imgui());
            const auto first = boxes();
            frames(session, state, cache, 1, &player, 1366, 800);
            ImGui::SetCurrentContext(ui_->imgui());
            const auto second = boxes();
            const std::string name = std::string(presentation ? "presentation " : "desk ") + std::to_string(int(scale)) + "x" +
                                     (message ? " with a status line" : "");
            ASSERT_TRUE(first.count("shadestep")) << name;
            EXPECT_EQ(first, second) << name << ": the second frame moved or resized a panel";
            // (ContentSize is the first frame's content, read at the second frame's Begin.)
            const ImGuiWindow* bar = ImGui::FindWindowByName("shadestep");
            ASSERT_NE(bar, nullptr) << name;
            EXPECT_EQ(bar->ScrollMax.y, 0.0f) << name << ": the toolbar's rows are taller than its window";
            const float room = bar->Size.y - 2.0f * bar->WindowPadding.y - bar->ContentSize.y;
            EXPECT_GE(room, 0.0f) << name;
            EXPECT_LT(room, 1.0f) << name << ": the toolbar's window is taller than its rows";
            // The status line wraps onto rows of its own: at least two more rows than without it.
            if (!message) plain_rows = bar->ContentSize.y;
            if (message) {
                const float bar_font = ImGui::GetFontSize() * (presentation ? 1.0f / scale : 1.0f);  // desk size in presentation
                EXPECT_GE(bar->ContentSize.y, plain_rows + 2.0f * bar_font)
                    << name << ": the status line did not wrap";
            }
            const float toolbar_bottom = first.at("shadestep")[1] + first.at("shadestep")[3];
            // (At least a row of its widgets, at desk size in presentation.)
            EXPECT_GT(toolbar_bottom, ImGui::GetFrameHeight() * (presentation ? 1.0f / scale : 1.0f)) << name;
            for (const auto& [window, box] : first) {
                if (window == "shadestep") continue;
                const bool beside_the_stage = presentation && box[0] < first.at("shadestep")[0];  // the stage, the controls
                if (!beside_the_stage) {
                    EXPECT_GE(box[1], toolbar_bottom - 0.5f) << name << ": " << window << " starts under the toolbar";
                }
            }
          }
        }
    }
}

}  // namespace
}  // namespace shadestep::ui
