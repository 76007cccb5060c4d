// Smaller defects seen in the window, each with the test that would have caught
// it: an empty scanline says it covers no pixel; a JSON syntax error in a scene or lesson opened
// in the window names line:column; a lesson file without "format" says "format" is missing; the
// "p" label does not cover pixel p; the difference map is amplified and has a scale.
#include "headless_suite.hpp"
#include "test_util.hpp"

#include "shadestep/compare.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/stepping.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <array>
#include <filesystem>
#include <map>
#include <fstream>
#include <optional>
#include <string>

namespace shadestep::ui {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path d = testing::out_dir() / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

fs::path write(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

// Line 3, column 17 is the second ',' of "[1, 2,,]": where the syntax breaks.
constexpr const char* kBrokenJson = "{\n  \"name\": \"broken\",\n  \"mesh\": [1, 2,,]\n}\n";

TEST(WindowFileMessages, AJsonSyntaxErrorInASceneOpenedInTheWindowNamesLineAndColumn) {
    const fs::path file = write(fresh_dir("syntax-scene") / "broken.json", kBrokenJson);
    // The window's route: not a lesson, so opened as a scene.
    EXPECT_FALSE(is_lesson_file(file));
    Session session;
    const Result<bool> opened = session.open(file);
    ASSERT_FALSE(opened.ok());
    const std::string message = opened.error().message();
    // The core's strict reader's words after the place, as the CLI prints them.
    EXPECT_EQ(message.rfind(file.string() + ":3:17: invalid JSON: syntax error", 0), 0u) << message;
}

// The window once read scene files through a lenient reader of its own, and a number beyond a
// double's range (1e309) escaped it as an uncaught exception (an abort, exit 134) where
// `shadestep render` of the same file gives one line. Now both go through the core's strict reader.
TEST(WindowFileMessages, ANumberBeyondADoubleInASceneOrStateFileIsOneLineNamingItsPlace) {
    const fs::path dir = fresh_dir("huge-number");
    const fs::path scene = write(dir / "huge.json", "{\n  \"mesh\": {\"type\": \"deck-triangle\"},\n  \"material\": {\"shininess\": 1e309}\n}\n");
    Session session;
    const Result<bool> opened = session.open(scene);
    ASSERT_FALSE(opened.ok());
    EXPECT_EQ(opened.error().message(), scene.string() + ":/material/shininess: expected a finite number, got 1e309 (beyond the range of a double)");
    const fs::path state_file = write(dir / "state.json", "{\"step\": 1e400}");
    ViewState view;
    const Result<LoadedState> loaded = load_state_file(state_file, &view, SceneControls{});
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().message(), state_file.string() + ":/step: expected a finite number, got 1e400 (beyond the range of a double)");
}

// A folder, an OBJ mesh or an image given where a scene is expected says what it is and what to give.
TEST(WindowFileMessages, AFolderOrAnObjGivenAsASceneSaysWhatItIs) {
    const fs::path dir = fresh_dir("not-a-scene");
    Session session;
    const Result<bool> folder = session.open(dir);
    ASSERT_FALSE(folder.ok());
    EXPECT_EQ(folder.error().message(), dir.string() + ": is a folder, not a file; give a scene file (.json)");
    const fs::path obj = write(dir / "mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const Result<bool> mesh = session.open(obj);
    ASSERT_FALSE(mesh.ok());
    EXPECT_TRUE(testing::contains(mesh.error().message(), "is an OBJ mesh, not a scene file")) << mesh.error().message();
}

TEST(WindowFileMessages, AJsonSyntaxErrorInALessonNamesLineAndColumnWhenOpenedAndInTheLessonList) {
    const fs::path dir = fresh_dir("syntax-lesson");
    const fs::path file = write(dir / "01-broken.json", kBrokenJson);
    Session session;
    AppState state;
    LessonPlayer player;
    const Result<bool> opened = player.open(file, 0, session, &state.view);
    ASSERT_FALSE(opened.ok());
    // The lesson reader's own words after the place: "invalid JSON: syntax error while parsing ...".
    const std::string place = file.string() + ":3:17: ";
    const std::string message = opened.error().message();
    EXPECT_EQ(message.rfind(place, 0), 0u) << message;
    EXPECT_TRUE(testing::contains(message, "syntax error")) << message;
    EXPECT_FALSE(testing::contains(message, "not a JSON object")) << message;
    // The lesson list (L / K, the combo) names the same place.
    const std::vector<LessonEntry> list = list_lessons(dir);
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].error, message);
}

TEST(WindowFileMessages, ALessonFileWithoutFormatSaysFormatIsMissing) {
    const fs::path dir = fresh_dir("no-format");
    const fs::path file = write(dir / "01-no-format.json",
                                "{\n  \"title\": {\"pt\": \"Sem formato\", \"en\": \"No format\"},\n"
                                "  \"scene\": \"../../../../lessons/scenes/deck-triangle.json\",\n"
                                "  \"steps\": [{\"title\": {\"pt\": \"a\", \"en\": \"a\"}, \"text\": {\"pt\": \"a\", \"en\": \"a\"}}]\n}\n");
    // Read as a lesson (it has "steps"), not as a scene that reports an unknown key "steps".
    EXPECT_TRUE(is_lesson_file(file));
    Session session;
    AppState state;
    LessonPlayer player;
    const Result<bool> opened = player.open(file, 0, session, &state.view);
    ASSERT_FALSE(opened.ok());
    const std::string message = opened.error().message();
    EXPECT_TRUE(testing::contains(message, "format")) << message;
    EXPECT_TRUE(testing::contains(message, "missing")) << message;
    EXPECT_FALSE(testing::contains(message, "unknown key")) << message;
    EXPECT_TRUE(testing::contains(message, file.string())) << message;
}

using PanelDetails = testing::HeadlessSuite<1366, 800>;

// The first scanline of `rec` that covers no pixel centre (x_end <= x_begin).
std::optional<std::uint32_t> empty_scanline(const Recording& rec) {
    for (std::uint32_t i = 0; i < rec.scanline_count(); ++i) {
        const ScanlineSpan sl = rec.scanline_span(i);
        if (sl.x_end <= sl.x_begin) return i;
    }
    return std::nullopt;
}

TEST_F(PanelDetails, AnEmptyScanlineSaysItCoversNoPixel) {
    // A sliver triangle between the pixel centres x = 3.5 and 4.5 (it spans x = 4.08 .. 4.32 of
    // the 16-pixel-wide viewport): its scanlines cover no pixel.
    const fs::path dir = fresh_dir("empty-scanline");
    const fs::path scene = write(dir / "sliver.json", R"({
  "name": "sliver",
  "viewport": {"x": 0, "y": 0, "width": 16, "height": 12},
  "camera": {"look_at": {"eye": [0, 0, 0], "center": [0, 0, -1], "up": [0, 1, 0]},
             "ortho": {"left": 0, "right": 1, "bottom": 0, "top": 1, "near": -1, "far": 1}},
  "mesh": {"type": "polygons", "positions": [[0.255, 0.1, 0], [0.27, 0.1, 0], [0.26, 0.9, 0]], "polygons": [[0, 1, 2]]},
  "shading": {"method": "gouraud"}
})");
    Session session;
    ASSERT_TRUE(testing::open_file(session, scene));
    ASSERT_TRUE(session.view().traced);
    const Recording& rec = session.view().traced->recording;
    const std::optional<std::uint32_t> sl = empty_scanline(rec);
    ASSERT_TRUE(sl) << "the sliver has no empty scanline: the test needs one";
    for (Language lang : {Language::pt, Language::en}) {
        AppState state;
        WorkspaceCache cache;
        state.view.lang = lang;
        state.view.step = rec.step_of(StepKind::scanline, *sl);
        frames(session, state, cache, 2);
        const std::string text = drawn_text();  // without spaces
        EXPECT_TRUE(testing::contains(text, lang == Language::pt ? "nãocobrenenhumpixel" : "coversnopixel")) << text.substr(0, 600);
        EXPECT_FALSE(testing::contains(text, "..")) << "an empty range (\"x = 9 .. 8\") is printed";
    }
}

// The "p" badge lies outside pixel p's cell, at every zoom the stage fits to (polygon view,
// whole mesh) on the deck triangle's pixels.
TEST_F(PanelDetails, ThePLabelDoesNotCoverThePixel) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_TRUE(session.view().traced);
    const Recording& rec = session.view().traced->recording;
    ImGui::SetCurrentContext(ui_->imgui());
    std::map<std::array<float, 4>, unsigned> glyphs;
    for (ImFont* font : ImGui::GetIO().Fonts->Fonts)
        for (const ImFontGlyph& g : font->Glyphs)
            if (g.Visible) glyphs[{g.U0, g.V0, g.U1, g.V1}] = g.Codepoint;
    std::size_t checked = 0;
    for (StageMode mode : {StageMode::polygon, StageMode::mesh}) {
        for (std::size_t k : {std::size_t(0), rec.pixel_count() / 2, rec.pixel_count() - 1}) {
            AppState state;
            WorkspaceCache cache;
            state.view.stage.mode = mode;
            state.view.step = rec.step_of(StepKind::pixel, std::uint32_t(k));
            frames(session, state, cache, 2);
            const PixelRecord& px = rec.pixels[k];
            const int y = rec.scanline_row(px.scanline);
            const StageTransform& t = state.view.stage.transform;
            const ImVec2 a = t.to_screen(px.x, y + 1), b = t.to_screen(px.x + 1, y);  // the cell's corners
            ImGuiWindow* stage = ImGui::FindWindowByName("###Stage");
            ASSERT_NE(stage, nullptr);
            const ImDrawList& dl = *stage->DrawList;
            bool found = false;
            for (int i = 0; i + 3 < dl.VtxBuffer.Size; ++i) {
                const ImDrawVert* v = dl.VtxBuffer.Data + i;
                const auto g = glyphs.find({v[0].uv.x, v[0].uv.y, v[2].uv.x, v[2].uv.y});
                if (g == glyphs.end() || g->second != 'p') continue;
                const ImVec2 g0 = v[0].pos, g1 = v[2].pos;
                // Only glyphs on the canvas (the header's "px/cell" lies above it).
                if (g0.y < state.view.stage.canvas_min.y || g1.y > state.view.stage.canvas_max.y) continue;
                found = true;
                ++checked;
                const bool overlaps = g0.x < b.x && g1.x > a.x && g0.y < b.y && g1.y > a.y;
                EXPECT_FALSE(overlaps) << "pixel " << k << " (" << px.x << ", " << y << "), mode " << int(mode) << ": the p label ("
                                       << g0.x << ", " << g0.y << ")-(" << g1.x << ", " << g1.y << ") covers the cell (" << a.x << ", "
                                       << a.y << ")-(" << b.x << ", " << b.y << ")";
                i += 3;
            }
            EXPECT_TRUE(found) << "no p label on the canvas for pixel " << k << ", mode " << int(mode);
        }
    }
    EXPECT_GE(checked, 6u);
}

// The difference map is amplified (1, 2, 4 ... 128 levels of 255 each a colour of its own, not
// a nearly black image) and the Compare tab draws its scale under it, in both languages.
TEST_F(PanelDetails, TheDifferenceMapIsAmplifiedAndHasAScale) {
    Session session(headless_ui::gl_reference_renderer());
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_TRUE(session.view().diff) << session.view().reference.reason;
    for (Language lang : {Language::pt, Language::en}) {
        AppState state;
        WorkspaceCache cache;
        state.view.lang = lang;
        state.view.tab = Tab::compare;
        frames(session, state, cache, 7);  // the five images reach the GPU one a frame
        EXPECT_TRUE(cache.diff) << "the difference map is not on screen";
        const std::string text = drawn_text();
        EXPECT_TRUE(testing::contains(text, lang == Language::pt ? "Escaladomapadediferenças" : "Differencemapscale")) << text.substr(0, 800);
        EXPECT_TRUE(testing::contains(text, "01248163264128")) << "the scale's levels 0 1 2 4 ... 128";
    }
    // Amplified: a difference of one level is drawn in a colour well away from black.
    const Rgba8 one = heat_color(1);
    EXPECT_GE(int(one.r) + int(one.g) + int(one.b), 150);
}

// While a large scene's recording fills (its image already shown),
// the toolbar's timeline said "trace: step 1 of 0". It now says the events are being recorded, and
// "event 1 of N" once they are. (on_poll: the recording fills one slice per frame, so the frame
// below is drawn while it is still pending.)
TEST_F(PanelDetails, TheTimelineSaysTheStepsAreBeingRecordedWhileTheRecordingFills) {
    Session session({}, SessionThreading::on_poll);
    session.set_preview_min_polygons(0);  // the 40x40 Gaussian's image comes first too
    ASSERT_TRUE(session.open(testing::lesson("deck-gaussian-40.json")).ok());
    session.wait_idle();
    session.set_poll_budget(std::chrono::microseconds(1));  // one slice of polygons per poll
    SceneControls c = session.controls();
    c.light_position.x += 1.0f;
    session.set_controls(c);
    const std::uint64_t wanted = session.generation();
    for (int polls = 0; polls < 100000 && !(session.view().generation == wanted && session.view().image); ++polls) session.poll();
    ASSERT_EQ(session.view().generation, wanted);
    ASSERT_TRUE(session.view().recording_pending);
    for (Language lang : {Language::pt, Language::en}) {
        AppState state;
        WorkspaceCache cache;
        state.view.lang = lang;
        frames(session, state, cache, 1);
        ASSERT_TRUE(session.view().recording_pending) << "the recording landed during the frame: the test needs it pending";
        const std::string text = drawn_text();  // without spaces
        EXPECT_TRUE(testing::contains(text, lang == Language::pt ? "traço:gravandooseventos" : "trace:recordingtheevents")) << text.substr(0, 600);
        EXPECT_FALSE(testing::contains(text, lang == Language::pt ? "de0" : "of0")) << text.substr(0, 600);
    }
    session.set_poll_budget(std::chrono::milliseconds(20));
    session.wait_idle();
    ASSERT_TRUE(session.view().traced);
    AppState state;
    WorkspaceCache cache;
    state.view.lang = Language::en;
    frames(session, state, cache, 1);
    const std::string done = drawn_text();
    EXPECT_TRUE(testing::contains(done, "trace:event1of" + std::to_string(session.view().traced->recording.step_count()))) << done.substr(0, 600);
    EXPECT_FALSE(testing::contains(done, "recordingtheevents"));
}

}  // namespace
}  // namespace shadestep::ui
