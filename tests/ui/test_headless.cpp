// Every panel rendered headless (OSMesa + ImGui's OpenGL 2 backend) for the deck's triangle and
// the 40x40 Gaussian, checked for real content: the stage's cells are the core's pixels.
#include "png.hpp"
#include "shadestep/headless_ui/headless_ui.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/workspace.hpp"
#include "headless_suite.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

namespace shadestep::ui {
namespace {

constexpr int kW = 1280, kH = 800;

using testing::distinct_colours;
using testing::out_dir;

class UiHeadless : public testing::HeadlessSuite<kW, kH> {
protected:
    static void save(const Framebuffer& f, const std::string& name) {
        const Result<bool> w = io::write_png(out_dir() / name, f);
        EXPECT_TRUE(w.ok());
    }
    // The frame's pixel under a screen position (screen y down, frame rows bottom-up).
    static Rgba8 at_screen(const Framebuffer& f, ImVec2 p) {
        const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
        return f.at(x, f.height - 1 - y);
    }
};

// Compare every written pixel whose cell centre is on the canvas with the core's framebuffer.
struct CellCheck {
    std::size_t checked = 0, equal = 0;
};
CellCheck check_cells(const Framebuffer& frame, const Traced& t, const Framebuffer& partial, const StageView& v, int stride = 1) {
    CellCheck r;
    for (int y = 0; y < t.image.height; y += stride) {
        for (int x = 0; x < t.image.width; x += stride) {
            if (partial.at(x, y).a == 0) continue;
            const ImVec2 c = v.transform.cell_center(x, y);
            if (c.x < v.canvas_min.x + 1 || c.y < v.canvas_min.y + 1 || c.x >= v.canvas_max.x - 1 || c.y >= v.canvas_max.y - 1) continue;
            const Rgba8 got = frame.at(int(std::floor(c.x)), frame.height - 1 - int(std::floor(c.y)));
            const Rgba8 want = t.image.at(x, y);
            ++r.checked;
            if (got.r == want.r && got.g == want.g && got.b == want.b) ++r.equal;
        }
    }
    return r;
}

TEST_F(UiHeadless, StageCellsAreTheCoreFramebufferForTheDeckTriangle) {
    Session session(headless_ui::gl_reference_renderer());
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_TRUE(session.view().traced);
    const Traced& t = *session.view().traced;
    AppState state;
    WorkspaceCache cache;
    state.view.step = t.recording.step_count() - 1;  // End: every pixel drawn
    state.view.stage.overlays = false;
    const Framebuffer f = frames(session, state, cache);
    save(f, "triangle-stage-end-clean.png");
    EXPECT_GE(state.view.stage.zoom, 20.0f);  // the deck's coarse grid: each pixel a big cell
    const CellCheck c = check_cells(f, t, cache.partial.image(), state.view.stage);
    EXPECT_GT(c.checked, 40u);
    EXPECT_EQ(c.equal, c.checked);

    // With the overlays, at a step in the middle: filled cells in their colours, pending ones empty.
    state.view.stage.overlays = true;
    state.view.step = 0;
    for (int i = 0; i < 4; ++i) handle_key(Key::up, &state, &t.recording);
    handle_key(Key::right, &state, &t.recording);
    handle_key(Key::right, &state, &t.recording);
    const Framebuffer g = frames(session, state, cache);
    save(g, "triangle-stage-step.png");
    const CellCheck d = check_cells(g, t, cache.partial.image(), state.view.stage);
    EXPECT_GT(d.checked, 3u);
    // The rest are under the outline, the p marker and the current scanline's band, which runs
    // through the centres of that row's cells (ui/figures/stage_overlay.cpp).
    EXPECT_GE(double(d.equal), 0.5 * double(d.checked));
    const ImU32 bg = ImGui::GetColorU32(ImGuiCol_WindowBg);
    std::size_t pending = 0, pending_empty = 0;
    for (int y = 0; y < t.image.height; ++y) {
        for (int x = 0; x < t.image.width; ++x) {
            if (cache.partial.image().at(x, y).a != 0) continue;
            if (t.recording.steps_at_pixel(x, y).empty()) continue;  // only the triangle's pending pixels
            ++pending;
            // Off the centre: the centre carries the pixel's sample-point dot.
            const ImVec2 centre = state.view.stage.transform.cell_center(x, y);
            const Rgba8 px = at_screen(g, ImVec2(centre.x + 0.3f * state.view.stage.transform.scale, centre.y));
            const ImU32 got = IM_COL32(px.r, px.g, px.b, 255);
            pending_empty += got == (bg | IM_COL32_A_MASK);
        }
    }
    EXPECT_GT(pending, 10u);
    EXPECT_GE(double(pending_empty), 0.6 * double(pending));
}

TEST_F(UiHeadless, StageCellsAndTextureAreTheCoreFramebufferForTheGaussian) {
    Session session(headless_ui::gl_reference_renderer());
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    ASSERT_TRUE(session.view().traced);
    const Traced& t = *session.view().traced;
    AppState state;
    WorkspaceCache cache;
    state.view.step = t.recording.step_count() - 1;
    state.view.stage.overlays = false;
    state.view.stage.mode = StageMode::mesh;
    state.view.stage.follow = false;
    state.view.stage.zoom = 9.0f;  // cells
    state.view.stage.center = ImVec2(420.0f, 380.0f);
    Framebuffer f = frames(session, state, cache);
    save(f, "gaussian-stage-cells.png");
    CellCheck c = check_cells(f, t, cache.partial.image(), state.view.stage);
    EXPECT_GT(c.checked, 1000u);
    EXPECT_EQ(c.equal, c.checked);
    state.view.stage.zoom = 1.0f;  // the texture, one texel per screen pixel
    state.view.stage.center = ImVec2(400.0f, 400.0f);
    f = frames(session, state, cache);
    save(f, "gaussian-stage-texture.png");
    c = check_cells(f, t, cache.partial.image(), state.view.stage, 3);
    EXPECT_GT(c.checked, 5000u);
    EXPECT_EQ(c.equal, c.checked);
}

TEST_F(UiHeadless, EveryPanelRendersForBothScenesAtDeskAndPresentationScale) {
    for (const char* scene : {"deck-triangle.json", "deck-gaussian-40.json"}) {
        Session session(headless_ui::gl_reference_renderer());
        ASSERT_TRUE(testing::open_scene(session, scene));
        ASSERT_TRUE(session.view().complete);
        for (bool presentation : {false, true}) {
            AppState state;
            WorkspaceCache cache;
            if (presentation) handle_key(Key::presentation, &state, nullptr);
            // A pixel in the middle of the recording, so every section of the inspector is on.
            const Recording& rec = session.view().traced->recording;
            state.view.step = step_forward(rec, rec.step_count() / 2, StepUnit::pixel);
            for (Tab tab : {Tab::step, Tab::compare, Tab::mach}) {
                state.view.tab = tab;
                const Framebuffer f = frames(session, state, cache, 3);
                const std::string name = std::string(scene).substr(0, std::string(scene).size() - 5) + "-" +
                                         (tab == Tab::step ? "step" : tab == Tab::compare ? "compare" : "mach") +
                                         (presentation ? "-2x" : "") + ".png";
                save(f, name);
                EXPECT_GT(distinct_colours(f), 20u) << name;
            }
            state.modes.show_help = true;
            save(frames(session, state, cache, 2), std::string(scene).substr(0, 8) + (presentation ? "-help-2x.png" : "-help.png"));
        }
    }
}

TEST_F(UiHeadless, InspectorRendersAtEveryKindOfStepForEveryMethod) {
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        Session session;
        ASSERT_TRUE(session.open(testing::lesson("deck-triangle.json")).ok());
        SceneControls c = session.controls();
        c.method = m;
        if (m == Method::phong) c.lighting = LightingForm::deck_shader;
        session.set_controls(c);
        session.wait_idle();
        ASSERT_TRUE(session.view().traced);
        const Recording& rec = session.view().traced->recording;
        AppState state;
        WorkspaceCache cache;
        for (std::size_t step : {std::size_t(0), step_forward(rec, 0, StepUnit::scanline), step_forward(rec, 0, StepUnit::pixel)}) {
            state.view.step = step;
            const Framebuffer f = frames(session, state, cache, 1);
            EXPECT_GT(distinct_colours(f), 20u);
        }
        save(frames(session, state, cache, 1), std::string("triangle-inspector-") + to_string(m) + ".png");
    }
}

TEST_F(UiHeadless, ClickingACellJumpsToItsStepAndHoverLinksTheCompareImages) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    const Recording& rec = session.view().traced->recording;
    AppState state;
    WorkspaceCache cache;
    frames(session, state, cache, 1);  // the layout is right on the first frame
    const PixelRecord& target = rec.pixels[20];
    const int ty = rec.scanline_row(target.scanline);
    const ImVec2 c = state.view.stage.transform.cell_center(target.x, ty);
    ui_->set_mouse(c.x, c.y, true);
    frames(session, state, cache, 1);
    ui_->set_mouse(c.x, c.y, false);
    frames(session, state, cache, 1);
    ASSERT_EQ(rec.step(state.view.step).kind, StepKind::pixel);
    EXPECT_EQ(rec.step(state.view.step).index, 20u);
    EXPECT_TRUE(state.view.stage.hovered_valid);
    EXPECT_EQ(state.view.stage.hovered_x, int(target.x));
    // Compare: hovering the Gouraud image lists that pixel for every image.
    state.view.tab = Tab::compare;
    ui_->set_mouse(-1, -1, false);
    frames(session, state, cache, 6);
    const float sc = state.view.compare.scale;
    const int h = session.view().traced->image.height;
    ui_->set_mouse(state.view.compare.first_origin.x + (float(target.x) + 0.5f) * sc, state.view.compare.first_origin.y + (float(h - ty) - 0.5f) * sc,
                   false);
    save(frames(session, state, cache, 2), "triangle-compare-hover.png");
    EXPECT_TRUE(state.view.compare.hover_valid);
    EXPECT_EQ(state.view.compare.hover_x, int(target.x));
    EXPECT_EQ(state.view.compare.hover_y, ty);
    ui_->set_mouse(-1, -1, false);
}

TEST_F(UiHeadless, InspectorExplainsTheGaussiansDeckVertexNormals) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    ASSERT_EQ(session.controls().normals, NormalOption::deck_vertex);
    const Recording& rec = session.view().traced->recording;
    AppState state;
    WorkspaceCache cache;
    // A polygon step in the middle of the mesh, each of its vertices explained in turn.
    for (int i = 0; i < 1700; ++i) handle_key(Key::next_polygon, &state, &rec);
    ASSERT_EQ(rec.step(state.view.step).kind, StepKind::polygon);
    for (int v = 0; v < 3; ++v) {
        state.view.inspector.vertex = v;
        const Framebuffer f = frames(session, state, cache, 2);
        if (v == 0) save(f, "gaussian-inspector-deck-vertex.png");
        EXPECT_GT(distinct_colours(f), 30u);
    }
}

TEST_F(UiHeadless, JAndUScrollTheInspectorAndTheMachPanelFromTheKeyboard) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    const Recording& rec = session.view().traced->recording;
    AppState state;
    state.view.scale = 2.0f;  // a projector's text: the panels overflow
    WorkspaceCache cache;
    for (int i = 0; i < 1700; ++i) handle_key(Key::next_polygon, &state, &rec);
    ASSERT_EQ(parse_key_name("J"), Key::scroll_down);
    ASSERT_EQ(parse_key_name("U"), Key::scroll_up);
    for (Tab tab : {Tab::step, Tab::mach}) {
        state.view.tab = tab;
        frames(session, state, cache, 3);
        const float& y = tab == Tab::step ? state.view.inspector.scroll_y : state.view.mach.scroll_y;
        EXPECT_EQ(y, 0.0f);
        const std::size_t step = state.view.step;
        for (int i = 0; i < 3; ++i) keys_.push_back(Key::scroll_down);
        frames(session, state, cache, 3);
        EXPECT_GT(y, 0.0f) << (tab == Tab::step ? "inspector" : "mach");
        EXPECT_EQ(state.view.step, step) << "scrolling is not stepping";
        const float down = y;
        keys_.push_back(Key::scroll_up);
        frames(session, state, cache, 3);
        EXPECT_LT(y, down);
        for (int i = 0; i < 20; ++i) keys_.push_back(Key::scroll_up);
        frames(session, state, cache, 3);
        EXPECT_EQ(y, 0.0f);
    }
}

TEST_F(UiHeadless, TabHandsTheKeyboardToTheWidgetsAndBack) {
    // A lecturer with only a keyboard: Tab, then ImGui's navigation reaches the scene controls and
    // changes one; the stepping keys wait meanwhile; Tab again gives them back.
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    AppState state;
    WorkspaceCache cache;
    frames(session, state, cache, 2);
    ASSERT_EQ(parse_key_name("Tab"), Key::keyboard_controls);
    // ImGui's keys, as its GLFW backend maps them in the window app (without a map, keyboard
    // navigation stays off: ImGui would assert). Down to the next widget, Space to activate it,
    // Right to change a slider, Esc to leave it.
    ImGui::SetCurrentContext(ui_->imgui());
    ImGuiIO& io = ImGui::GetIO();
    enum { kDown = 1, kSpace, kRight, kEscape };
    io.KeyMap[ImGuiKey_DownArrow] = kDown;
    io.KeyMap[ImGuiKey_Space] = kSpace;
    io.KeyMap[ImGuiKey_RightArrow] = kRight;
    io.KeyMap[ImGuiKey_Escape] = kEscape;
    state.view.panels.controls = false;
    keys_.push_back(Key::keyboard_controls);
    frames(session, state, cache, 2);
    ImGui::SetCurrentContext(ui_->imgui());
    EXPECT_TRUE(state.modes.keyboard_controls);
    EXPECT_TRUE(state.view.panels.controls) << "Tab shows the controls it hands the keyboard to";
    EXPECT_NE(io.ConfigFlags & ImGuiConfigFlags_NavEnableKeyboard, 0);
    ASSERT_NE(ImGui::GetCurrentContext()->NavWindow, nullptr);
    // The window's ID is the same in both languages ("Controles da cena###Scene controls").
    EXPECT_EQ(ImGui::GetCurrentContext()->NavWindow, ImGui::FindWindowByName("###Scene controls"));

    // The stepping keys are ignored while the widgets have the keyboard.
    const std::size_t step = state.view.step;
    keys_ = {Key::right, Key::right, Key::down, Key::end};
    frames(session, state, cache, 2);
    EXPECT_EQ(state.view.step, step);

    auto press = [&](int key) {
        io.KeysDown[key] = true;
        frames(session, state, cache, 1);
        ImGui::SetCurrentContext(ui_->imgui());
        io.KeysDown[key] = false;
        frames(session, state, cache, 1);
        ImGui::SetCurrentContext(ui_->imgui());
    };
    const SceneControls before = session.controls();
    std::set<ImGuiID> visited;
    for (int i = 0; i < 40 && session.controls() == before; ++i) {
        press(kDown);
        visited.insert(ImGui::GetCurrentContext()->NavId);
        press(kSpace);
        for (int r = 0; r < 3; ++r) press(kRight);
        press(kEscape);
    }
    EXPECT_GE(visited.size(), 2u) << "Down moves between widgets";
    EXPECT_FALSE(session.controls() == before) << "a control changed from the keyboard alone";
    EXPECT_EQ(state.view.step, step);

    // Tab again: stepping is back, ImGui's navigation is off.
    keys_ = {Key::keyboard_controls, Key::right};
    frames(session, state, cache, 2);
    ImGui::SetCurrentContext(ui_->imgui());
    EXPECT_FALSE(state.modes.keyboard_controls);
    EXPECT_EQ(io.ConfigFlags & ImGuiConfigFlags_NavEnableKeyboard, 0);
    io.KeyMap[ImGuiKey_DownArrow] = io.KeyMap[ImGuiKey_Space] = io.KeyMap[ImGuiKey_RightArrow] = io.KeyMap[ImGuiKey_Escape] = -1;
    session.wait_idle();
    frames(session, state, cache, 1);
    EXPECT_GT(state.view.step, step) << "Right steps again";
}

TEST_F(UiHeadless, TheMachProfileFollowsALineDraggedOnThePictureAndIsSaved) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    AppState state;
    state.view.tab = Tab::mach;
    state.view.mach.along_line = true;
    WorkspaceCache cache;
    frames(session, state, cache, 6);  // every image uploaded
    const ImVec2 t0 = state.view.mach.thumb_min, t1 = state.view.mach.thumb_max;
    ASSERT_GT(t1.x - t0.x, 50.0f);
    // Drag from 10% / 80% down the picture to 90% / 20% down: a = (80, 160), b = (720, 640) in the
    // 800x800 image (window coordinates, y up).
    auto at = [&](float fx, float fy) { return ImVec2(t0.x + fx * (t1.x - t0.x), t0.y + fy * (t1.y - t0.y)); };
    const ImVec2 a = at(0.1f, 0.8f), b = at(0.9f, 0.2f), mid = at(0.5f, 0.5f);
    ui_->set_mouse(a.x, a.y, true);
    frames(session, state, cache, 1);
    ui_->set_mouse(mid.x, mid.y, true);
    frames(session, state, cache, 1);
    EXPECT_TRUE(state.view.mach.dragging_line);
    ui_->set_mouse(b.x, b.y, true);
    frames(session, state, cache, 1);
    ui_->set_mouse(b.x, b.y, false);
    const Framebuffer f = frames(session, state, cache, 2);
    save(f, "gaussian-mach-line.png");
    ui_->set_mouse(-1, -1, false);
    EXPECT_FALSE(state.view.mach.dragging_line);
    const double px = 800.0 / double(t1.x - t0.x) * 1.5;  // a screen pixel of the picture, with slack
    EXPECT_NEAR(state.view.mach.line.ax, 80.0, px);
    EXPECT_NEAR(state.view.mach.line.ay, 160.0, px);
    EXPECT_NEAR(state.view.mach.line.bx, 720.0, px);
    EXPECT_NEAR(state.view.mach.line.by, 640.0, px);
    // The profile line is drawn on the picture (its magenta, not the image's blue-grey, mid-way).
    const Rgba8 c = at_screen(f, mid);
    EXPECT_TRUE(c.r > 180 && c.g < 100 && c.b < 160) << int(c.r) << " " << int(c.g) << " " << int(c.b);
    // Saved and reopened.
    const std::filesystem::path file = out_dir() / "mach-line-state.json";
    ASSERT_TRUE(save_state_file(file, state.view, session.path(), session.controls()).ok());
    AppState back;
    ASSERT_TRUE(load_state_file(file, &back.view, SceneControls{}).ok());
    EXPECT_TRUE(back.view.mach.along_line);
    EXPECT_NEAR(back.view.mach.line.ax, state.view.mach.line.ax, 1e-3);
    EXPECT_NEAR(back.view.mach.line.by, state.view.mach.line.by, 1e-3);
}

TEST_F(UiHeadless, The400x400GaussianRendersOffTheUiThreadWithProgress) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    AppState state;
    WorkspaceCache cache;
    SceneControls c = session.controls();
    c.mesh_size = 400;
    session.set_controls(c);
    int frames_while_busy = 0;
    float max_progress = 0.0f;
    double slowest = 0.0;
    while (session.status().busy) {
        max_progress = std::max(max_progress, session.status().progress);
        frames(session, state, cache, 1);
        slowest = std::max(slowest, ui_->last_frame_ms());
        ++frames_while_busy;
    }
    session.wait_idle();
    std::printf("400x400: %d frames drawn while it rendered, progress seen up to %.2f, slowest frame %.1f ms\n", frames_while_busy,
                double(max_progress), slowest);
    EXPECT_GT(frames_while_busy, 5);  // the UI kept drawing
    EXPECT_GT(max_progress, 0.0f);
    ASSERT_TRUE(session.view().scene);
    EXPECT_EQ(session.view().scene->mesh.polygons.size(), 2u * 400u * 400u);
    EXPECT_TRUE(session.view().complete);
    for (const auto& img : session.view().images) EXPECT_TRUE(img);
    save(frames(session, state, cache, 2), "gaussian-400-step.png");
}

// A re-render with another recording keeps the place in the picture: End stays
// End, a pixel step stays on its pixel, and the scene's label names the mesh size shown.
TEST_F(UiHeadless, AReRenderKeepsThePlaceAndTheLabelsStayTrue) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    AppState state;
    WorkspaceCache cache;
    const Recording* rec = &session.view().traced->recording;
    handle_key(Key::end, &state, rec);
    frames(session, state, cache, 2);
    SceneControls c = session.controls();
    c.mesh_size = 60;
    session.set_controls(c);
    session.wait_idle();
    frames(session, state, cache, 2);
    rec = &session.view().traced->recording;
    EXPECT_EQ(state.view.step, last_step(*rec)) << "End stays End";
    const std::string text = drawn_text();
    EXPECT_NE(text.find("60x60"), std::string::npos) << text;
    EXPECT_EQ(text.find("40x40"), std::string::npos) << "the label still names the old mesh size";

    // A pixel step in the middle of the picture: after 60 -> 50 the view is on the same pixel.
    const std::size_t mid = step_forward(*rec, rec->step_count() / 2, StepUnit::pixel);
    state.view.step = mid;
    frames(session, state, cache, 1);
    const PixelRecord& p = rec->pixels[rec->step(mid).index];
    const int x = int(p.x), y = rec->scanline_row(p.scanline);
    c.mesh_size = 50;
    session.set_controls(c);
    session.wait_idle();
    frames(session, state, cache, 2);
    rec = &session.view().traced->recording;
    ASSERT_EQ(rec->step(state.view.step).kind, StepKind::pixel);
    const PixelRecord& q = rec->pixels[rec->step(state.view.step).index];
    EXPECT_EQ(int(q.x), x);
    EXPECT_EQ(rec->scanline_row(q.scanline), y);

    // The method changes the label's method word.
    c.method = Method::flat;
    session.set_controls(c);
    session.wait_idle();
    frames(session, state, cache, 2);
    const std::string flat = drawn_text();
    EXPECT_EQ(flat.find("gouraud"), std::string::npos) << flat;
}

TEST_F(UiHeadless, FrameTimesWhilePlayingAndDraggingOnTheGaussian) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    AppState state;
    WorkspaceCache cache;
    frames(session, state, cache, 3);
    handle_key(Key::space, &state, &session.view().traced->recording);
    state.view.playback.speed = 2000.0f;
    std::vector<double> play, drag, play_cpu, drag_cpu;
    for (int i = 0; i < 60; ++i) {
        frames(session, state, cache, 1);
        play.push_back(ui_->last_frame_ms());
        play_cpu.push_back(ui_->last_frame_cpu_ms());
    }
    for (int i = 0; i < 60; ++i) {
        SceneControls c = session.controls();
        c.light_position.x = 1.0f + 0.5f * std::sin(float(i) * 0.1f);
        session.set_controls(c);
        frames(session, state, cache, 1);
        drag.push_back(ui_->last_frame_ms());
        drag_cpu.push_back(ui_->last_frame_cpu_ms());
    }
    session.wait_idle();
    auto report = [](const char* what, std::vector<double> v) {
        std::sort(v.begin(), v.end());
        double sum = 0;
        for (double x : v) sum += x;
        std::printf("headless frame times (%s, 1280x800, 40x40 Gaussian): mean %.2f ms, median %.2f ms, p95 %.2f ms, max %.2f ms\n",
                    what, sum / double(v.size()), v[v.size() / 2], v[std::size_t(0.95 * double(v.size() - 1))], v.back());
        ::testing::Test::RecordProperty(std::string("frame_ms_max_") + what, std::to_string(v.back()));
    };
    report("playing, wall", play);
    report("playing, UI-thread CPU", play_cpu);
    report("dragging the light, wall", drag);
    report("dragging the light, UI-thread CPU", drag_cpu);
    const auto t0 = std::chrono::steady_clock::now();
    const Result<Traced> traced = render_traced(*session.view().scene);
    const auto t1 = std::chrono::steady_clock::now();
    const Framebuffer plain = render(*session.view().scene);
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("40x40 Gaussian at 800x800 on this machine now: render_traced %.1f ms, render %.1f ms\n",
                std::chrono::duration<double, std::milli>(t1 - t0).count(), std::chrono::duration<double, std::milli>(t2 - t1).count());
    EXPECT_TRUE(traced.ok());
    EXPECT_EQ(plain.width, 800);
}

}  // namespace
}  // namespace shadestep::ui
