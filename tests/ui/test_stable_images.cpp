// Stable images. While the deck's Gaussian switches from 40x40 to 400x400 (or
// re-renders after a light change), the stage never goes blank: it keeps the last image (dimmed,
// with the progress bar, once the re-render takes a while), then shows the fast path's new image
// where the recording's will be (same framing and scale, the same background: the clear colour's
// pixels transparent as the recording's partial image leaves them), then the recording's. And the
// labels 1 2 3 4 5 p do not pile up on the 400x400 Gaussian's tiny polygons.
#include "headless_suite.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <chrono>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

using StableImages = testing::HeadlessSuite<1280, 720>;

bool same_framing(const StageTransform& a, const StageTransform& b) {
    return a.scale == b.scale && a.origin.x == b.origin.x && a.origin.y == b.origin.y;
}

TEST_F(StableImages, TheStageKeepsAnImageWhileThe400GaussianRenders) {
    for (bool presentation : {true, false}) {
        const std::string name = presentation ? "presentation" : "desk";
        Session session;
        AppState state;
        WorkspaceCache cache;
        ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
        if (presentation) handle_key(Key::presentation, &state, nullptr);
        state.view.stage.mode = StageMode::mesh;  // the whole image: a framing both meshes share
        state.view.step = ~std::size_t(0) >> 1;    // End
        frames(session, state, cache, 3);
        const StageTransform framing = state.view.stage.transform;
        const std::uint64_t old_generation = session.view().generation;
        ASSERT_NE(state.view.stage.shown_texture, nullptr) << name << ": zoomed out, the stage draws its image as a texture";
        EXPECT_EQ(state.view.stage.shown_texture, cache.partial_texture.id) << name;

        SceneControls c = session.controls();
        c.mesh_size = 400;
        session.set_controls(c);
        // A slow frame while the worker makes the new mesh: the old image stays, dimmed, in its place.
        Result<Framebuffer> slow = ui_->frame(1280, 720, [&] { requests_ = Workspace(session, &state, {}, ui_->textures(), &cache); }, 0.3f);
        ASSERT_TRUE(slow.ok());
        if (session.view().generation == old_generation) {
            EXPECT_TRUE(state.view.stage.shown_dimmed) << name;
            EXPECT_EQ(state.view.stage.shown_texture, cache.partial_texture.id) << name;
            EXPECT_EQ(cache.partial_generation, old_generation) << name;
        }
        std::size_t old_frames = 0, pending_frames = 0, landed_frames = 0;
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(90);
        while (landed_frames < 3 && std::chrono::steady_clock::now() < until) {
            frames(session, state, cache, 1);
            const Snapshot& snap = session.view();  // what this frame drew
            const StageView& stage = state.view.stage;
            EXPECT_FALSE(stage.shown_blank) << name << ": a blank stage during the re-render";
            EXPECT_TRUE(same_framing(stage.transform, framing)) << name << ": the image moved or changed scale";
            if (snap.generation == old_generation) {
                ++old_frames;
                EXPECT_EQ(stage.shown_texture, cache.partial_texture.id) << name;
                EXPECT_EQ(cache.partial_generation, old_generation) << name << ": the previous image while the new one is made";
            } else if (!snap.traced && snap.recording_pending) {
                ++pending_frames;
                EXPECT_EQ(stage.shown_texture, cache.still.id) << name << ": the fast path's image while the recording is made";
                EXPECT_EQ(cache.still_generation, snap.generation) << name;
                EXPECT_FALSE(stage.shown_dimmed) << name << ": the new image is not dimmed";
            } else if (snap.traced) {
                ++landed_frames;
                EXPECT_EQ(stage.shown_texture, cache.partial_texture.id) << name;
                EXPECT_EQ(cache.partial_generation, snap.generation) << name << ": the recording's own image from its first frame";
            }
        }
        ASSERT_EQ(landed_frames, 3u) << name << ": the 400x400 recording did not land";
        EXPECT_GT(pending_frames, 0u) << name << ": no frame showed the fast path's image before the recording";
        // The fast path's image and the recording's sit on the same background: every pixel the
        // recording leaves transparent (the background) is transparent in the stage's copy of the
        // fast path's image. (The other way, a lit pixel of exactly the clear colour, white, is
        // transparent in the copy: 3,725 of the Gaussian's 640,000, its saturated highlight, on a
        // white presentation background the same; at the desk they show the window's colour until
        // the recording lands.)
        const Framebuffer& still = cache.still_buffer;
        const Framebuffer& partial = cache.partial.image();
        ASSERT_EQ(still.color.size(), partial.color.size());
        std::size_t background_shown = 0, transparent = 0, white = 0;
        for (std::size_t i = 0; i < still.color.size(); ++i) {
            background_shown += partial.color[i].a == 0 && still.color[i].a != 0;
            white += partial.color[i].a != 0 && still.color[i].a == 0;
            transparent += partial.color[i].a == 0;
        }
        EXPECT_GT(transparent, still.color.size() / 10) << name;
        EXPECT_EQ(background_shown, 0u) << name << ": the fast path's background drawn where the recording's is the stage's";
        EXPECT_LE(white, still.color.size() / 100) << name;
    }
}

// A light change on the 400x400 Gaussian: relit within a poll, and no blank stage either.
TEST_F(StableImages, ALightChangeOnThe400GaussianShowsNoBlankStage) {
    Session session;
    AppState state;
    WorkspaceCache cache;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-400.json"));
    handle_key(Key::presentation, &state, nullptr);
    state.view.stage.mode = StageMode::mesh;
    frames(session, state, cache, 3);
    const StageTransform framing = state.view.stage.transform;
    SceneControls c = session.controls();
    c.light_position.x += 2.0f;
    session.set_controls(c);
    const std::uint64_t wanted = session.generation();
    std::size_t landed = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (landed < 2 && std::chrono::steady_clock::now() < until) {
        frames(session, state, cache, 1);
        EXPECT_FALSE(state.view.stage.shown_blank);
        EXPECT_NE(state.view.stage.shown_texture, nullptr);
        EXPECT_TRUE(same_framing(state.view.stage.transform, framing));
        if (session.view().generation == wanted && session.view().traced) ++landed;
    }
    EXPECT_EQ(landed, 2u);
}

// The 400x400 Gaussian's polygons are a cell or two across: in polygon view its labels 1 2 3, 4 5
// and p would pile up. They declutter: no two label plates overlap, and the focus's own label is
// there (p on a pixel step, 4 and 5 on a scanline step, 1 2 3 on the polygon's step), under
// Gouraud and under Phong (whose normals' names are labels too), in presentation and at the desk.
TEST_F(StableImages, TheLabelsDoNotOverlapOnThe400Gaussian) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-400.json"));
    for (Method method : {Method::gouraud, Method::phong}) {
        SceneControls c = session.controls();
        c.method = method;
        session.set_controls(c);
        session.wait_idle();
        const Recording& rec = session.view().traced->recording;
        // A pixel in the middle of the recording, its scanline and its polygon.
        const std::size_t pixel = step_forward(rec, rec.step_count() / 2, StepUnit::pixel);
        const StepContext ctx = context_of(rec, pixel);
        ASSERT_TRUE(ctx.pixel && ctx.scanline && ctx.polygon);
        const std::size_t scanline = rec.step_of(StepKind::scanline, *ctx.scanline);
        const std::size_t polygon = rec.step_of(StepKind::polygon, *ctx.polygon);
        for (bool presentation : {true, false}) {
            for (const auto& [step, focus] : {std::pair{pixel, 1u}, std::pair{scanline, 2u}, std::pair{polygon, 3u}}) {
                AppState state;
                WorkspaceCache cache;
                if (presentation) handle_key(Key::presentation, &state, nullptr);
                state.view.step = step;
                frames(session, state, cache, 3);
                const std::string name = std::string(to_string(method)) + (presentation ? " presentation" : " desk") + " step " +
                                         std::to_string(step) + " cells of " + std::to_string(state.view.stage.zoom) + " px";
                const std::vector<std::array<float, 4>>& boxes = state.view.stage.label_boxes;
                EXPECT_GE(boxes.size(), std::size_t(focus)) << name << ": the focus's own labels";
                for (std::size_t i = 0; i < boxes.size(); ++i)
                    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
                        const auto& a = boxes[i];
                        const auto& b = boxes[j];
                        const bool overlap = a[0] < b[0] + b[2] - 0.5f && b[0] < a[0] + a[2] - 0.5f && a[1] < b[1] + b[3] - 0.5f &&
                                             b[1] < a[1] + a[3] - 0.5f;
                        EXPECT_FALSE(overlap) << name << ": labels " << i << " and " << j << " overlap";
                    }
            }
        }
    }
}

}  // namespace
}  // namespace shadestep::ui
