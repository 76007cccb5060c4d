// One headless renderer (OSMesa or EGL + ImGui's OpenGL 2 backend) shared by a test suite,
// frames of the visualizer's workspace through it, and a scene opened into a Session the way a
// window opens it before its first frame.
#pragma once

#include "test_util.hpp"

#include "shadestep/headless_ui/headless_ui.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/theme.hpp"
#include "shadestep/ui/workspace.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>  // ImTextCharFromUtf8

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace shadestep::ui::testing {

// Where UI tests write their PNGs and files (created on first use).
inline std::filesystem::path out_dir() {
    const std::filesystem::path d(SHADESTEP_UI_TEST_OUT);
    std::filesystem::create_directories(d);
    return d;
}

inline std::size_t distinct_colours(const Framebuffer& f) {
    std::set<std::uint32_t> s;
    for (const Rgba8& c : f.color) s.insert(std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b);
    return s.size();
}

// The file opened into `session` and its first image and recording made (wait_idle), as a window
// has them before its first frame; or the failure with the reader's message (file and place).
//   Session session;                                      // or session(headless_ui::gl_reference_renderer())
//   ASSERT_TRUE(testing::open_file(session, dir / "scene.json"));
inline ::testing::AssertionResult open_file(Session& session, const std::filesystem::path& file) {
    const Result<bool> opened = session.open(file);
    if (!opened) return ::testing::AssertionFailure() << opened.error().message();
    session.wait_idle();
    return ::testing::AssertionSuccess();
}
// The same for a scene of lessons/scenes/ by its file name ("deck-triangle.json").
inline ::testing::AssertionResult open_scene(Session& session, const std::string& scene) { return open_file(session, lesson(scene)); }

// A suite whose tests share one W x H headless renderer with the default fonts.
template <int W, int H>
class HeadlessSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto h = headless_ui::HeadlessUi::create(W, H);
        ASSERT_TRUE(h.ok()) << h.error().message();
        ui_ = std::move(*h).release();
        EXPECT_EQ(ui_->set_fonts(FontOptions{}), "");
        fonts_for_.reset();  // the theme is applied on the first frame
        keys_.clear();
    }
    static void TearDownTestSuite() {
        delete ui_;
        ui_ = nullptr;
    }

    // n frames of the workspace at w x h (with the lesson player, if any), as a window draws them:
    // the keys queued in keys_ go to the first frame, and before each frame the theme and fonts
    // follow the state's presentation and scale when they are not what was built last (which is
    // what a frame's FrameRequests::rebuild_fonts asks of a host). The last frame's pixels; its
    // requests in requests_.
    static Framebuffer frames(Session& session, AppState& state, WorkspaceCache& cache, int n = 2,
                              LessonPlayer* player = nullptr, int w = W, int h = H) {
        Framebuffer last;
        for (int i = 0; i < n; ++i) {
            const std::pair<bool, float> theme{state.view.presentation, state.view.scale};
            if (fonts_for_ != theme) {
                apply_theme(theme.first, theme.second);
                FontOptions fo;
                fo.scale = theme.second;
                EXPECT_EQ(ui_->set_fonts(fo), "");
                fonts_for_ = theme;
            }
            const std::vector<Key> keys = std::exchange(keys_, {});
            Result<Framebuffer> f = ui_->frame(w, h, [&] { requests_ = Workspace(session, &state, keys, ui_->textures(), &cache, player); });
            EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error().message());
            if (f.ok()) last = std::move(*f);
        }
        return last;
    }

    // The characters drawn in the last frame, without spaces (a space draws no quad), in order.
    static std::string drawn_text() {
        ImGui::SetCurrentContext(ui_->imgui());
        std::map<std::array<float, 4>, unsigned> glyphs;
        for (ImFont* font : ImGui::GetIO().Fonts->Fonts)
            for (const ImFontGlyph& g : font->Glyphs)
                if (g.Visible) glyphs[{g.U0, g.V0, g.U1, g.V1}] = g.Codepoint;
        std::string out;
        const ImDrawData* data = ImGui::GetDrawData();
        if (data == nullptr) return out;
        for (int l = 0; l < data->CmdListsCount; ++l) {
            const ImVector<ImDrawVert>& v = data->CmdLists[l]->VtxBuffer;
            for (int i = 0; i + 3 < v.Size; ++i) {
                // ImFont::RenderText: (x0, y0, U0, V0), (x1, y0, U1, V0), (x1, y1, U1, V1), (x0, y1, U0, V1).
                const auto it = glyphs.find({v[i].uv.x, v[i].uv.y, v[i + 2].uv.x, v[i + 2].uv.y});
                if (it == glyphs.end() || v[i + 1].uv.y != v[i].uv.y || v[i + 3].uv.x != v[i].uv.x) continue;
                const unsigned c = it->second;
                if (c < 0x80) out += char(c);
                else if (c < 0x800) out += {char(0xC0 | (c >> 6)), char(0x80 | (c & 0x3F))};
                else out += {char(0xE0 | (c >> 12)), char(0x80 | ((c >> 6) & 0x3F)), char(0x80 | (c & 0x3F))};
                i += 3;
            }
            out += '\n';
        }
        return out;
    }

    // Every non-ASCII character of `text` has a glyph in both fonts (ImGui draws '?' for a code
    // point outside the atlas's ranges); `what` names the text's source in a failure. Returns how
    // many characters were checked.
    static std::size_t expect_glyphs(const std::string& text, const std::string& what) {
        ImGui::SetCurrentContext(ui_->imgui());
        const ImGuiIO& io = ImGui::GetIO();
        std::size_t checked = 0;
        for (const char* p = text.c_str(); *p != 0;) {
            unsigned int c = 0;
            p += ImTextCharFromUtf8(&c, p, nullptr);
            if (c < 0x80) continue;
            ++checked;
            for (int font = 0; font < 2 && font < io.Fonts->Fonts.Size; ++font)
                EXPECT_NE(io.Fonts->Fonts[font]->FindGlyphNoFallback(ImWchar(c)), nullptr)
                    << what << ": U+" << std::hex << c << " is not in font " << font;
        }
        return checked;
    }

    inline static headless_ui::HeadlessUi* ui_ = nullptr;
    // The keys pressed before the next frame (a host's queue; frames() hands them to its first
    // frame), and the last frame's requests.
    inline static std::vector<Key> keys_;
    inline static FrameRequests requests_;
    // A test that builds fonts of its own (ui_->set_fonts) calls this: the next frames() builds
    // the state's again.
    static void fonts_changed() { fonts_for_.reset(); }

private:
    inline static std::optional<std::pair<bool, float>> fonts_for_;  // the theme and scale the fonts were built for
};

}  // namespace shadestep::ui::testing
