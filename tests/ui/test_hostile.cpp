// The visualizer in hostile states, driven headless: a display resized to 1x1
// and back, a minimised (0x0) display, a click on a pixel outside every polygon, a missing or
// broken font file, a scene whose mesh is empty or draws nothing. Dear ImGui from Debian is built
// with its assertions on (IM_ASSERT = assert), so an assertion aborts the test binary: the first
// test proves that, which is what makes "the other tests pass" mean "no assertion fired".
#include "shadestep/headless_ui/headless_ui.hpp"
#include "shadestep/ui/workspace.hpp"
#include "headless_suite.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace shadestep::ui {
namespace {

constexpr int kW = 1280, kH = 800;

std::filesystem::path scratch(const std::string& name) {
    const std::filesystem::path d = std::filesystem::path(SHADESTEP_UI_TEST_OUT) / "hostile";
    std::filesystem::create_directories(d);
    return d / name;
}

void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}

// A user error ImGui catches with IM_ASSERT_USER_ERROR inside libimgui.a.
void end_one_too_many() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.DisplaySize = ImVec2(100, 100);
    io.DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    ImGui::End();
}

TEST(UiHostileDeathTest, ImGuiAssertionsAbortSoTheyCannotPassSilently) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(end_one_too_many(), "End\\(\\) too many times|Assertion");
}

using testing::distinct_colours;

class UiHostile : public testing::HeadlessSuite<kW, kH> {
protected:
    void TearDown() override {
        ui_->set_mouse(-1, -1, false);
        ui_->set_fonts(FontOptions{});
        fonts_changed();
    }

    // One frame of the workspace at w x h (the fonts as they are), with the keys queued in keys_.
    static Result<Framebuffer> frame(Session& session, AppState& state, WorkspaceCache& cache, int w, int h) {
        const std::vector<Key> keys = std::exchange(keys_, {});
        return ui_->frame(w, h, [&] { requests_ = Workspace(session, &state, keys, ui_->textures(), &cache); });
    }
};

TEST_F(UiHostile, ResizedTo1x1AndBackOnEveryTabAndMode) {
    for (const char* scene : {"deck-triangle.json", "deck-gaussian-40.json"}) {
        Session session;
        ASSERT_TRUE(testing::open_scene(session, scene));
        for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
            for (StageMode mode : {StageMode::polygon, StageMode::mesh}) {
                AppState state;
                state.view.tab = tab;
                state.view.stage.mode = mode;
                state.view.step = 40;
                WorkspaceCache cache;
                Result<Framebuffer> before = frame(session, state, cache, kW, kH);
                ASSERT_TRUE(before.ok()) << before.error().message();
                const float zoom_before = state.view.stage.zoom;
                // Shrink step by step to a single pixel, stay there a few frames, come back.
                for (const auto& [w, h] : {std::pair{640, 400}, {64, 40}, {3, 2}, {1, 1}, {1, 1}, {1, 1}, {2, 1}, {kW, kH}, {kW, kH}}) {
                    Result<Framebuffer> f = frame(session, state, cache, w, h);
                    ASSERT_TRUE(f.ok()) << scene << " " << w << "x" << h << ": " << f.error().message();
                    EXPECT_EQ(f->width, w);
                }
                Result<Framebuffer> after = frame(session, state, cache, kW, kH);
                ASSERT_TRUE(after.ok());
                // Back at full size the UI is whole again: as many colours as before, the same step.
                EXPECT_GT(distinct_colours(*after), distinct_colours(*before) * 9 / 10) << scene;
                EXPECT_EQ(state.view.step, 40u);
                if (tab == Tab::step) {
                    // The stage refitted to the restored canvas, not left at the 1x1 window's zoom.
                    EXPECT_FLOAT_EQ(state.view.stage.zoom, zoom_before) << scene;
                }
                EXPECT_TRUE(std::isfinite(state.view.stage.center.x) && std::isfinite(state.view.stage.center.y));
            }
        }
    }
}

// A minimised window has a 0x0 framebuffer. The headless renderer refuses such a frame with an
// error (the window app skips it); the UI code itself must also survive a 0x0 display size, which
// this drives without drawing: NewFrame, the workspace, Render.
TEST_F(UiHostile, MinimisedZeroDisplaySizeNeitherAssertsNorDraws) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    AppState state;
    WorkspaceCache cache;
    ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
    Result<Framebuffer> zero = frame(session, state, cache, 0, 0);
    ASSERT_FALSE(zero.ok());
    EXPECT_TRUE(testing::contains(zero.error().message(), "0x0")) << zero.error().message();
    for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
        state.view.tab = tab;
        for (int i = 0; i < 3; ++i) {
            ImGui::SetCurrentContext(ui_->imgui());
            ImGuiIO& io = ImGui::GetIO();
            io.DisplaySize = ImVec2(0, 0);
            io.DeltaTime = 1.0f / 60.0f;
            state.view.playback.playing = true;
            ImGui::NewFrame();
            (void)Workspace(session, &state, {}, ui_->textures(), &cache);
            ImGui::Render();
        }
    }
    state.view.playback.playing = false;
    // Restored: a full frame again.
    for (int i = 0; i < 2; ++i) {
        Result<Framebuffer> f = frame(session, state, cache, kW, kH);
        ASSERT_TRUE(f.ok()) << f.error().message();
        EXPECT_GT(distinct_colours(*f), 30u);
    }
}

TEST_F(UiHostile, ClickingAPixelOutsideEveryPolygonIsExplainedAndChangesNothing) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    const Traced& traced = *session.view().traced;
    const Recording& rec = traced.recording;
    // A pixel of the image that no step writes (the triangle leaves corners uncovered).
    int mx = -1, my = -1;
    for (int y = 0; y < traced.image.height && mx < 0; ++y) {
        for (int x = 0; x < traced.image.width; ++x) {
            if (!step_for_pixel(rec, x, y)) {
                mx = x, my = y;
                break;
            }
        }
    }
    ASSERT_GE(mx, 0) << "the deck triangle covers its whole viewport?";
    AppState state;
    state.view.lang = Language::en;  // the notices below are read in English
    state.view.stage.mode = StageMode::mesh;  // the whole viewport on the stage
    state.view.step = 7;
    WorkspaceCache cache;
    // One frame places the stage (the layout is right on the first frame).
    ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
    auto click = [&](ImVec2 at) {
        ui_->set_mouse(at.x, at.y, true);
        ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
        ui_->set_mouse(at.x, at.y, false);
        ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
        Result<Framebuffer> f = frame(session, state, cache, kW, kH);
        ASSERT_TRUE(f.ok()) << f.error().message();
    };
    const std::string& text = state.view.inspector.notice;
    click(state.view.stage.transform.cell_center(mx, my));
    ASSERT_TRUE(state.view.stage.picked.has_value());
    EXPECT_EQ(state.view.stage.picked->x, mx);
    EXPECT_EQ(state.view.stage.picked->y, my);
    EXPECT_FALSE(state.view.stage.picked->step.has_value());
    EXPECT_EQ(state.view.step, 7u) << "a click outside every polygon must not move the step";
    const std::string expect = "Pixel (" + std::to_string(mx) + ", " + std::to_string(my) + ") is outside every polygon";
    EXPECT_TRUE(testing::contains(text, expect)) << text;
    // Outside the image altogether (the canvas margin around it).
    click(state.view.stage.transform.to_screen(-0.5, -0.5));
    ASSERT_TRUE(state.view.stage.picked.has_value());
    EXPECT_FALSE(state.view.stage.picked->in_image);
    EXPECT_EQ(state.view.step, 7u);
    EXPECT_TRUE(testing::contains(text, "is outside the 16 x 12 image")) << text;
    // Stepping on: the note goes, the step's own explanation is back.
    keys_.push_back(Key::right);
    ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
    EXPECT_EQ(text, "");
    // A covered pixel still jumps to its step.
    const PixelRecord& p = rec.pixels[3];
    click(state.view.stage.transform.cell_center(int(p.x), rec.scanline_row(p.scanline)));
    EXPECT_EQ(state.view.step, *step_for_pixel(rec, int(p.x), rec.scanline_row(p.scanline)));
}

TEST_F(UiHostile, AMissingOrBrokenFontFallsBackToTheBuiltInFontWithAWarning) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    const std::filesystem::path missing = scratch("no-such-font.ttf");
    std::filesystem::remove(missing);
    const std::filesystem::path garbage = scratch("garbage.ttf");
    write(garbage, std::string(4096, 'x'));
    const std::filesystem::path empty = scratch("empty.ttf");
    write(empty, "");
    const std::filesystem::path dir = scratch("a-folder.ttf");
    std::filesystem::create_directories(dir);
    const std::filesystem::path fake_magic = scratch("fake-magic.ttf");  // right tag, garbage tables
    write(fake_magic, std::string("\x00\x01\x00\x00", 4) + std::string(4092, '\x7f'));
    // A real font cut in half: its directory lists tables past the end of the file.
    const std::filesystem::path truncated = scratch("truncated.ttf");
    {
        std::ifstream in(FontOptions{}.sans, std::ios::binary);
        const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_GT(whole.size(), 100000u);
        write(truncated, whole.substr(0, whole.size() / 2));
    }
    struct Case {
        std::filesystem::path sans, mono;
        const char* expect;
    };
    const Case cases[] = {
        {missing, FontOptions{}.mono, "not found"},
        {FontOptions{}.sans, garbage, "is not a TrueType/OpenType font"},
        {empty, empty, "implausible size"},
        {dir, missing, "not found"},
        {fake_magic, FontOptions{}.mono, "is not a TrueType/OpenType font"},
        {FontOptions{}.sans, truncated, "is not a TrueType/OpenType font"},
    };
    for (const Case& c : cases) {
        for (float scale : {1.0f, 2.5f}) {
            FontOptions fo;
            fo.sans = c.sans.string();
            fo.mono = c.mono.string();
            fo.scale = scale;
            const std::string warning = ui_->set_fonts(fo);
            EXPECT_TRUE(testing::contains(warning, c.expect)) << warning;
            EXPECT_TRUE(testing::contains(warning, "using ImGui's built-in font")) << warning;
            ImGui::SetCurrentContext(ui_->imgui());
            EXPECT_GE(ImGui::GetIO().Fonts->Fonts.Size, 1);
            EXPECT_TRUE(ImGui::GetIO().Fonts->IsBuilt());
            // The app puts the warning in the status line: it must render, in the built-in font.
            AppState state;
            state.message = warning;
            WorkspaceCache cache;
            for (int i = 0; i < 2; ++i) {
                Result<Framebuffer> f = frame(session, state, cache, kW, kH);
                ASSERT_TRUE(f.ok()) << f.error().message();
                EXPECT_GT(distinct_colours(*f), 30u);
            }
        }
    }
    // Both fonts fine again: no warning.
    EXPECT_EQ(ui_->set_fonts(FontOptions{}), "");
}

TEST_F(UiHostile, AnEmptyMeshIsRefusedWithItsPlaceAndTheUiKeepsThePreviousScene) {
    const std::filesystem::path bad = scratch("empty-mesh.json");
    write(bad, R"({"mesh": {"type": "polygons", "positions": [], "polygons": []}})");
    Session session;
    // Never opened: the panels wait, nothing crashes.
    AppState state;
    WorkspaceCache cache;
    for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
        state.view.tab = tab;
        ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
    }
    Result<bool> opened = session.open(bad);
    ASSERT_FALSE(opened.ok());
    EXPECT_TRUE(testing::contains(opened.error().message(), "empty-mesh.json")) << opened.error().message();
    EXPECT_TRUE(testing::contains(opened.error().message(), "/mesh/positions")) << opened.error().message();
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_FALSE(session.open(bad).ok());
    EXPECT_EQ(session.path(), testing::lesson("deck-triangle.json"));
    for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
        state.view.tab = tab;
        Result<Framebuffer> f = frame(session, state, cache, kW, kH);
        ASSERT_TRUE(f.ok()) << f.error().message();
        EXPECT_GT(distinct_colours(*f), 30u);
    }
}

// A valid mesh that draws nothing (its one triangle lies outside the view volume): an empty
// recording and a blank image on every panel, at every step key.
TEST_F(UiHostile, AMeshThatDrawsNothingShowsEmptyPanels) {
    const std::filesystem::path scene = scratch("offscreen.json");
    write(scene, R"({"viewport": {"x": 0, "y": 0, "width": 16, "height": 12},
                     "mesh": {"type": "polygons", "positions": [[50, 50, 0], [51, 50, 0], [50, 51, 0]], "polygons": [[0, 1, 2]]},
                     "shading": {"method": "phong", "lighting": "deck-shader"}})");
    Session session;
    ASSERT_TRUE(testing::open_file(session, scene));
    ASSERT_TRUE(session.view().traced);
    EXPECT_TRUE(session.view().traced->recording.pixels.empty());
    const bool no_steps = session.view().traced->recording.empty();
    AppState state;
    state.view.lang = Language::en;  // the notice below is read in English
    WorkspaceCache cache;
    for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
        for (StageMode mode : {StageMode::polygon, StageMode::mesh}) {
            state.view.tab = tab;
            state.view.stage.mode = mode;
            keys_ = {Key::right, Key::up, Key::end, Key::page_down, Key::next_polygon, Key::home, Key::left,
                                  Key::space, Key::zoom_in, Key::fit};
            for (int i = 0; i < 3; ++i) {
                Result<Framebuffer> f = frame(session, state, cache, kW, kH);
                ASSERT_TRUE(f.ok()) << f.error().message();
            }
            if (no_steps) {
                EXPECT_EQ(state.view.step, 0u);
            }
            if (tab == Tab::step && no_steps) {
                EXPECT_TRUE(testing::contains(state.view.inspector.notice, "The recording is empty")) << state.view.inspector.notice;
            }
        }
    }
    // Clicking anywhere on the blank stage.
    state.view.tab = Tab::step;
    ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
    const ImVec2 c = state.view.stage.transform.cell_center(3, 3);
    ui_->set_mouse(c.x, c.y, true);
    ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
    ui_->set_mouse(c.x, c.y, false);
    ASSERT_TRUE(frame(session, state, cache, kW, kH).ok());
    ASSERT_TRUE(state.view.stage.picked.has_value());
    EXPECT_FALSE(state.view.stage.picked->step.has_value());
}

}  // namespace
}  // namespace shadestep::ui
