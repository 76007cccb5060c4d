// Dragging a vertex on the stage (StagePanel's grab and drag, apply_vertex_request, the session's
// SceneControls::moved_vertices) and its keys (V picks a vertex, the arrows move it 0.1 pixel, Z
// snaps it to its pixel's centre, 0 takes the moves back): the deck's triangle, vertex 2 dragged
// across the grid; the recording, the inspector's x4 and x5 follow in the frame after the drag.
#include "headless_suite.hpp"

#include "shadestep/ui/stage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace shadestep::ui {
namespace {

class VertexDrag1280 : public testing::HeadlessSuite<1280, 720> {};

// x4 and x5 on the row through y = row + 0.5 of the triangle (x1,y1) (x2,y2) (x3,y3), below
// vertex 3: on edges 1-2 and 3-2 (the deck's formulas).
std::pair<double, double> deck_x4_x5(glm::vec2 v1, glm::vec2 v2, glm::vec2 v3, int row) {
    const double y = row + 0.5;
    const double s4 = (y - v2.y) / (double(v1.y) - v2.y), s5 = (y - v2.y) / (double(v3.y) - v2.y);
    return {s4 * v1.x + (1 - s4) * v2.x, s5 * v3.x + (1 - s5) * v2.x};
}

// The recording's scanline of the current step (a pixel step) and its polygon's vertices.
ScanlineTrace shown_scanline(const Session& session, const AppState& state, std::vector<WindowVertex>* verts) {
    const Recording& rec = session.view().traced->recording;
    const PixelTrace p = explain_pixel(rec, rec.step(state.view.step).index);
    *verts = rec.polygon_vertices(p.polygon);
    return rec.scanline(p.scanline);
}

std::size_t pixel_step(const Session& session, int x, int y) {
    const Recording& rec = session.view().traced->recording;
    const auto steps = rec.steps_at_pixel(x, y);
    EXPECT_EQ(steps.size(), 1u);
    return steps.empty() ? 0 : steps[0];
}

// The pixel of a pixel step.
std::pair<int, int> rec_pixel(const Session& session, std::size_t step) {
    const Recording& rec = session.view().traced->recording;
    const Step s = rec.step(step);
    if (s.kind != StepKind::pixel) return {-1, -1};
    return {int(rec.pixels[s.index].x), rec.scanline_row(rec.pixels[s.index].scanline)};
}

TEST_F(VertexDrag1280, DraggingVertexTwoMovesPointsFourAndFiveInTheFrameAfterTheDrag) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    AppState state;
    WorkspaceCache cache;
    state.view.step = pixel_step(session, 8, 4);
    frames(session, state, cache, 2);
    std::vector<WindowVertex> before;
    const ScanlineTrace sl0 = shown_scanline(session, state, &before);
    ASSERT_EQ(before.size(), 3u);
    EXPECT_NEAR(sl0.p4.x, 5.2674, 1e-4);
    const std::string text0 = drawn_text();

    // Press on vertex 2, drag it in three moves to (9.3, 1.6), release.
    const StageTransform T = state.view.stage.transform;
    const ImVec2 from = T.to_screen(before[1].x, before[1].y);
    ui_->set_mouse(from.x, from.y, false);
    frames(session, state, cache, 1);
    ui_->set_mouse(from.x, from.y, true);
    frames(session, state, cache, 1);
    EXPECT_EQ(state.view.stage.selected_vertex, 2);
    EXPECT_TRUE(state.view.stage.dragging_vertex);
    const glm::vec2 target(9.3f, 1.6f);
    for (int k = 1; k <= 3; ++k) {
        const ImVec2 at = T.to_screen(before[1].x + (target.x - before[1].x) * float(k) / 3.0f,
                                      before[1].y + (target.y - before[1].y) * float(k) / 3.0f);
        ui_->set_mouse(at.x, at.y, true);
        frames(session, state, cache, 1);
    }
    ui_->set_mouse(T.to_screen(target.x, target.y).x, T.to_screen(target.x, target.y).y, false);
    session.wait_idle();  // the worker's re-render of the last move (a triangle: well within a frame)
    frames(session, state, cache, 1);
    ASSERT_EQ(session.controls().moved_vertices.size(), 1u);
    const WindowOverride moved = session.controls().moved_vertices[0];
    EXPECT_NEAR(moved.x, target.x, 0.05);
    EXPECT_NEAR(moved.y, target.y, 0.05);

    // The recording on screen has vertex 2 there and the deck's x4, x5 for it; the step is still pixel (8, 4).
    std::vector<WindowVertex> after;
    const ScanlineTrace sl = shown_scanline(session, state, &after);
    EXPECT_EQ(after[1].x, moved.x);
    EXPECT_EQ(after[1].y, moved.y);
    const auto [x4, x5] = deck_x4_x5({after[0].x, after[0].y}, {moved.x, moved.y}, {after[2].x, after[2].y}, 4);
    EXPECT_NEAR(sl.p4.x, x4, 1e-5);
    EXPECT_NEAR(sl.p5.x, x5, 1e-5);
    EXPECT_GT(sl.p4.x, sl0.p4.x + 2.0);
    const Recording& rec = session.view().traced->recording;
    EXPECT_EQ(rec_pixel(session, state.view.step), std::make_pair(8, 4));  // the step stays on pixel p
    (void)rec;
    // The inspector prints the new x4 (decimal comma), no longer the old one.
    const std::string text = drawn_text();
    char want[32], old[32];
    std::snprintf(want, sizeof want, "x4=%.4f", sl.p4.x);
    std::snprintf(old, sizeof old, "x4=%.4f", sl0.p4.x);
    for (char* c : {want, old})
        for (char* q = c; *q; ++q)
            if (*q == '.') *q = ',';
    EXPECT_NE(text.find(want), std::string::npos) << want << "\n" << text;
    EXPECT_EQ(text.find(old), std::string::npos) << old;
    EXPECT_NE(text0.find(old), std::string::npos) << old << "\n" << text0;
    ui_->set_mouse(-1, -1, false);
    frames(session, state, cache, 1);
    EXPECT_FALSE(state.view.stage.dragging_vertex);
}

TEST_F(VertexDrag1280, VPicksAVertexTheArrowsMoveItZSnapsItZeroTakesTheMovesBack) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    AppState state;
    WorkspaceCache cache;
    state.view.step = pixel_step(session, 8, 4);
    frames(session, state, cache, 2);
    keys_ = {Key::select_vertex, Key::select_vertex};  // vertex 1, then 2
    frames(session, state, cache, 1);
    EXPECT_EQ(state.view.stage.selected_vertex, 2);
    const std::size_t step = state.view.step;
    keys_ = {Key::right};
    frames(session, state, cache, 1);
    session.wait_idle();
    keys_ = {Key::right, Key::up};  // a move per frame: the second starts from the first
    frames(session, state, cache, 1);
    session.wait_idle();
    frames(session, state, cache, 1);
    EXPECT_EQ(rec_pixel(session, state.view.step), std::make_pair(8, 4));  // the arrows moved the vertex, not the step
    (void)step;
    ASSERT_EQ(session.controls().moved_vertices.size(), 1u);
    EXPECT_NEAR(session.controls().moved_vertices[0].x, 6.4f + 0.2f, 1e-5);
    EXPECT_NEAR(session.controls().moved_vertices[0].y, 0.72f + 0.1f, 1e-5);
    keys_ = {Key::snap_vertex};
    frames(session, state, cache, 1);
    session.wait_idle();
    frames(session, state, cache, 1);
    ASSERT_EQ(session.controls().moved_vertices.size(), 1u);
    EXPECT_EQ(session.controls().moved_vertices[0].x, 6.5f);
    EXPECT_EQ(session.controls().moved_vertices[0].y, 0.5f);
    std::vector<WindowVertex> verts;
    shown_scanline(session, state, &verts);
    EXPECT_EQ(verts[1].x, 6.5f);
    const std::size_t at = state.view.step;  // pixel (8, 4) of the moved triangle's recording
    EXPECT_EQ(rec_pixel(session, at), std::make_pair(8, 4));
    keys_ = {Key::escape, Key::right};  // Esc lets go: Right steps again
    frames(session, state, cache, 1);
    EXPECT_FALSE(state.view.stage.selected_vertex);
    EXPECT_EQ(state.view.step, at + 1);
    keys_ = {Key::reset_vertices};
    frames(session, state, cache, 1);
    session.wait_idle();
    frames(session, state, cache, 1);
    EXPECT_TRUE(session.controls().moved_vertices.empty());
    shown_scanline(session, state, &verts);
    EXPECT_NEAR(verts[1].x, 6.4f, 1e-5);
}

TEST(VertexDragState, TheMovedVerticesAreSavedInTheStateFileAndReadBackChecked) {
    ViewState view;
    SceneControls controls;
    controls.moved_vertices = {WindowOverride{1, 9.3f, 1.6f}, WindowOverride{2, -0.25f, 11.5f}};
    const nlohmann::json j = state_to_json(view, "scene.json", controls);
    ViewState back;
    const Result<LoadedState> loaded = state_from_json(j, "state.json", &back, SceneControls{});
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    ASSERT_TRUE(loaded->controls);
    EXPECT_EQ(loaded->controls->moved_vertices, controls.moved_vertices);
    for (const auto& [bad, place] : {std::pair<const char*, const char*>{R"([[1, "x", 2]])", "/controls/moved_vertices/0/1"},
                                     {R"([[1, 2]])", "/controls/moved_vertices/0"},
                                     {R"([[-1, 2, 3]])", "/controls/moved_vertices/0/0"},
                                     {R"([[1, 2, 1e9]])", "/controls/moved_vertices/0/2"},
                                     {R"({"a": 1})", "/controls/moved_vertices"}}) {
        nlohmann::json broken = j;
        broken["controls"]["moved_vertices"] = nlohmann::json::parse(bad);
        const Result<LoadedState> r = state_from_json(broken, "state.json", &back, SceneControls{});
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_EQ(r.error().place, place) << bad;
    }
}

}  // namespace
}  // namespace shadestep::ui
