// A large scene's image is shown before its recording, the recording then
// fills in and ends identical to the one render_traced makes, and the view's place survives the
// time in between (no stale recording is shown meanwhile).
#include "headless_suite.hpp"
#include "shadestep/headless_ui/headless_ui.hpp"
#include "shadestep/render.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/stepping.hpp"
#include "shadestep/ui/workspace.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

using namespace shadestep;
using ui::Session;
using ui::SessionThreading;
using shadestep::ui::testing::open_scene;

// The scene the session renders now, made the old way: the core's reader on the session's document.
Scene scene_of(const Session& session) {
    Result<Scene> scene = ui::scene_from_doc(session.document(), session.path().string(), session.base_dir());
    EXPECT_TRUE(scene) << (scene ? "" : scene.error().message());
    return scene ? *scene : Scene{};
}

// A completed recording equals render_traced's: the same counts and bytes, the image bit for
// bit, and for a few scanlines spread over the recording their points 4 and 5 (x, I4 / I5,
// N4 / N5) and every pixel's weights, Ip and 8-bit value.
void expect_recording_as_the_old_way(const Traced& got, const Traced& old) {
    ASSERT_EQ(got.image.width, old.image.width);
    EXPECT_TRUE(got.image.color == old.image.color);
    EXPECT_TRUE(got.image.depth == old.image.depth);
    const Recording& a = got.recording;
    const Recording& b = old.recording;
    ASSERT_EQ(a.step_count(), b.step_count());
    ASSERT_EQ(a.scanline_count(), b.scanline_count());
    ASSERT_EQ(a.pixel_count(), b.pixel_count());
    EXPECT_EQ(a.bytes(), b.bytes());
    ASSERT_GT(a.scanline_count(), 8u);
    int compared_pixels = 0;
    for (std::uint32_t k = 1; k <= 8; ++k) {
        const std::uint32_t i = std::uint32_t(a.scanline_count() * k / 9);
        const ScanlineTrace sa = a.scanline(i), sb = b.scanline(i);
        EXPECT_EQ(sa.y, sb.y) << i;
        EXPECT_EQ(sa.x_begin, sb.x_begin) << i;
        EXPECT_EQ(sa.x_end, sb.x_end) << i;
        EXPECT_EQ(sa.p4.x, sb.p4.x) << i;
        EXPECT_EQ(sa.p5.x, sb.p5.x) << i;
        EXPECT_TRUE(sa.p4.I == sb.p4.I) << "I4 of scanline " << i;
        EXPECT_TRUE(sa.p5.I == sb.p5.I) << "I5 of scanline " << i;
        EXPECT_TRUE(sa.p4.N == sb.p4.N) << "N4 of scanline " << i;
        EXPECT_TRUE(sa.p5.N == sb.p5.N) << "N5 of scanline " << i;
        const ScanlineSpan span = a.scanline_span(i);
        for (std::uint32_t p = span.first_pixel; p < span.first_pixel + span.pixel_count; ++p) {
            const PixelTrace pa = explain_pixel(a, p), pb = explain_pixel(b, p);
            ASSERT_EQ(pa.sample.x, pb.sample.x) << p;
            EXPECT_EQ(pa.sample.w4, pb.sample.w4) << p;
            EXPECT_EQ(pa.sample.w5, pb.sample.w5) << p;
            EXPECT_TRUE(pa.sample.I == pb.sample.I) << "Ip of pixel " << p;
            EXPECT_TRUE(pa.sample.rgba == pb.sample.rgba) << "8-bit value of pixel " << p;
            ++compared_pixels;
        }
    }
    EXPECT_GT(compared_pixels, 0);
}

ui::SceneControls moved_light(const Session& session) {
    ui::SceneControls c = session.controls();
    c.light_position.x += 0.25f;
    return c;
}

// The window's case: the 400x400 Gaussian on the worker thread, a light move. The new image
// lands while the recording is still being made (the recording takes several times the fast
// path, so the UI thread's polls every millisecond see the image alone first).
TEST(SessionPreview, TheImageLandsBeforeTheRecordingOnThe400Gaussian) {
    Session session;
    ASSERT_TRUE(open_scene(session, "deck-gaussian-400.json"));
    ASSERT_TRUE(session.view().traced);
    EXPECT_FALSE(session.view().recording_pending);

    session.set_controls(moved_light(session));
    const std::uint64_t wanted = session.generation();
    bool saw_image_alone = false, image_alone_had_recording = false;
    std::shared_ptr<const Framebuffer> preview;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < give_up) {
        session.poll();
        const ui::Snapshot& v = session.view();
        if (v.generation == wanted && v.image && !preview) {
            preview = v.image;
            saw_image_alone = v.recording_pending;
            image_alone_had_recording = v.traced != nullptr;
        }
        if (v.generation == wanted && v.traced) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(saw_image_alone) << "the image came with its recording, not before it";
    EXPECT_FALSE(image_alone_had_recording) << "a recording was shown beside the new image while its own was made";
    session.wait_idle();
    const ui::Snapshot& done = session.view();
    ASSERT_TRUE(done.traced);
    EXPECT_FALSE(done.recording_pending);
    ASSERT_TRUE(preview);

    const Scene scene = scene_of(session);
    const Framebuffer fast = render(scene);
    EXPECT_TRUE(preview->color == fast.color) << "the preview is not the fast path's image";
    const Result<Traced> old = render_traced(scene);
    ASSERT_TRUE(old);
    expect_recording_as_the_old_way(*done.traced, *old);
}

// A light or material change relights the previous preview's fragments (relight_into): the
// same image as the fast path's, bit for bit; a change that moves the polygons draws them again.
TEST(SessionPreview, ALightChangeRelightsTheKeptFragmentsAMeshChangeDrawsAgain) {
    Session session;
    session.set_preview_min_polygons(0);  // the 40x40 Gaussian previews too
    ASSERT_TRUE(open_scene(session, "deck-gaussian-40.json"));
    EXPECT_FALSE(session.view().image_relit) << "the first image has nothing to relight";
    auto expect_image = [&](const ui::SceneControls& controls, bool relit, const char* what) {
        session.set_controls(controls);
        session.wait_idle();
        const ui::Snapshot& v = session.view();
        ASSERT_TRUE(v.image) << what;
        EXPECT_EQ(v.image_relit, relit) << what;
        const Framebuffer fast = render(scene_of(session));
        EXPECT_TRUE(v.image->color == fast.color) << what << ": not the fast path's image";
        EXPECT_TRUE(v.image->depth == fast.depth) << what;
    };
    expect_image(moved_light(session), true, "the light moved");
    ui::SceneControls c = session.controls();
    c.ks = glm::vec3(0.3f);
    c.ns = 12.0f;
    expect_image(c, true, "the material");
    c.method = Method::phong;
    expect_image(c, false, "Phong: other fragments");
    c.light_position.y -= 0.5f;
    expect_image(c, true, "Phong, the light moved");
    c.mesh_size = 41;
    expect_image(c, false, "another mesh");
    // A new mesh's first image is drawn without keeping its fragments (sooner); they are kept
    // once its recording has landed, so the next light change relights them.
    c.light_position.x += 0.25f;
    expect_image(c, true, "the new mesh's light moved");
}

// The same in the browser page's mode: the preview drawn in slices keeps its fragments, and a
// light change relights them within one poll.
TEST(SessionPreview, OnPollALightChangeRelightsTheKeptFragments) {
    Session session({}, SessionThreading::on_poll);
    session.set_preview_min_polygons(0);
    ASSERT_TRUE(open_scene(session, "deck-gaussian-40.json"));
    session.wait_idle();
    EXPECT_FALSE(session.view().image_relit);
    session.set_controls(moved_light(session));
    const std::uint64_t wanted = session.generation();
    session.set_poll_budget(std::chrono::microseconds(1));  // one slice per poll: a relight is one
    session.poll();
    ASSERT_EQ(session.view().generation, wanted) << "the relit image did not land in the first poll";
    ASSERT_TRUE(session.view().image);
    EXPECT_TRUE(session.view().image_relit);
    EXPECT_TRUE(session.view().recording_pending);
    const std::shared_ptr<const Framebuffer> relit = session.view().image;
    session.wait_idle();
    const Framebuffer fast = render(scene_of(session));
    EXPECT_TRUE(relit->color == fast.color);
    EXPECT_TRUE(relit->depth == fast.depth);
    ui::SceneControls c = session.controls();
    c.mesh_size = 41;
    session.set_controls(c);
    session.wait_idle();
    EXPECT_FALSE(session.view().image_relit) << "another mesh is drawn again";
    EXPECT_TRUE(session.view().image->color == render(scene_of(session)).color);
}

// on_poll: a new mesh's first image is drawn without keeping its fragments (30 MiB at 800x800,
// more than the image's own work); a light change before its recording landed draws the polygons
// again, one after it relights (the fragments kept behind the recording).
TEST(SessionPreview, OnPollANewMeshKeepsItsFragmentsAfterItsRecording) {
    Session session({}, SessionThreading::on_poll);
    session.set_preview_min_polygons(0);
    ASSERT_TRUE(open_scene(session, "deck-gaussian-40.json"));
    ui::SceneControls c = session.controls();
    c.mesh_size = 41;  // a new mesh
    session.set_controls(c);
    const std::uint64_t sized = session.generation();
    session.set_poll_budget(std::chrono::microseconds(1));  // one slice of polygons per poll
    for (int polls = 0; !(session.view().generation == sized && session.view().image) && polls < 100000; ++polls) session.poll();
    ASSERT_EQ(session.view().generation, sized);
    ASSERT_TRUE(session.view().image);
    ASSERT_TRUE(session.view().recording_pending) << "the first image landed before its recording";
    session.set_controls(moved_light(session));
    const std::uint64_t moved = session.generation();
    for (int polls = 0; !(session.view().generation == moved && session.view().image) && polls < 100000; ++polls) session.poll();
    ASSERT_EQ(session.view().generation, moved);
    EXPECT_FALSE(session.view().image_relit) << "the first image kept its fragments";
    EXPECT_TRUE(session.view().image->color == render(scene_of(session)).color);
    session.wait_idle();  // this light's recording, then its fragments kept
    session.set_controls(moved_light(session));
    session.poll();
    ASSERT_TRUE(session.view().image);
    EXPECT_TRUE(session.view().image_relit) << "no fragments kept after the recording";
    EXPECT_TRUE(session.view().image->color == render(scene_of(session)).color);
}

// on_poll: a poll returns as soon as a result landed, however long its budget, so the page's
// frame shows it before the next stage's render is even made; a budget of 0 renders nothing.
TEST(SessionPreview, OnPollAPollEndsWhereAResultLanded) {
    Session session({}, SessionThreading::on_poll);
    session.set_preview_min_polygons(0);
    ASSERT_TRUE(open_scene(session, "deck-gaussian-40.json"));
    ui::SceneControls c = session.controls();
    c.mesh_size = 41;
    session.set_controls(c);
    const std::uint64_t wanted = session.generation();
    session.set_poll_budget(std::chrono::microseconds(0));
    EXPECT_FALSE(session.poll());
    EXPECT_NE(session.view().generation, wanted) << "a poll with no budget rendered";
    EXPECT_TRUE(session.status().busy);
    session.set_poll_budget(std::chrono::seconds(100));
    ASSERT_TRUE(session.poll());
    ASSERT_EQ(session.view().generation, wanted);
    ASSERT_TRUE(session.view().image);
    EXPECT_TRUE(session.view().recording_pending) << "the poll went on past the first image";
    EXPECT_EQ(session.status().progress, 2.0f / 7.0f) << "the recording's render was begun in the image's poll";
    ASSERT_TRUE(session.poll());
    EXPECT_TRUE(session.view().traced) << "the next poll lands the recording";
    EXPECT_FALSE(session.view().complete);
    session.wait_idle();
    EXPECT_TRUE(session.view().complete);
    EXPECT_TRUE(session.view().traced->image.color == render(scene_of(session)).color);
}

// on_poll (the browser page's mode), slice by slice: deterministic order of what lands.
TEST(SessionPreview, OnPollTheImageLandsFirstAndTheRecordingEndsAsTheOldWay) {
    Session session({}, SessionThreading::on_poll);
    session.set_preview_min_polygons(0);  // the 40x40 Gaussian previews too
    ASSERT_TRUE(open_scene(session, "deck-gaussian-40.json"));
    session.set_poll_budget(std::chrono::microseconds(1));  // one slice of polygons per poll
    session.set_controls(moved_light(session));
    const std::uint64_t wanted = session.generation();
    int polls = 0;
    while (!(session.view().generation == wanted && session.view().image) && polls < 100000) {
        session.poll();
        ++polls;
    }
    ASSERT_EQ(session.view().generation, wanted);
    EXPECT_TRUE(session.view().recording_pending);
    EXPECT_FALSE(session.view().traced) << "no recording while this one fills (not the old light's)";
    EXPECT_TRUE(session.status().busy);
    const std::shared_ptr<const Framebuffer> preview = session.view().image;
    // The recording fills over the following polls.
    int more = 0;
    while (!session.view().traced && more < 100000) {
        session.poll();
        ++more;
    }
    EXPECT_GT(more, 1) << "the recording landed with the image";
    ASSERT_TRUE(session.view().traced);
    EXPECT_FALSE(session.view().recording_pending);
    session.wait_idle();

    const Scene scene = scene_of(session);
    EXPECT_TRUE(preview->color == render(scene).color);
    const Result<Traced> old = render_traced(scene);
    ASSERT_TRUE(old);
    expect_recording_as_the_old_way(*session.view().traced, *old);
    // The Compare tab's image of the current method is the preview itself.
    EXPECT_EQ(session.view().images[1].get(), preview.get());
}

// While the recording fills: the window's frames go on (keys included) with no
// recording to step in, and once it lands End is still End, a pixel step the same pixel.
class SessionPlace : public ::testing::Test {
protected:
    void SetUp() override {
        auto h = headless_ui::HeadlessUi::create(1280, 800);
        if (!h) GTEST_SKIP() << "no headless OpenGL: " << h.error().reason;
        hui_ = std::move(*h);
        hui_->set_fonts(ui::FontOptions{});
        session_.set_preview_min_polygons(0);
        ASSERT_TRUE(open_scene(session_, "deck-gaussian-40.json"));
        frame();
    }
    // One frame, with the keys pressed since the last one.
    void frame() {
        const std::vector<ui::Key> keys = std::exchange(keys_, {});
        ASSERT_TRUE(hui_->frame(1280, 800, [&] { (void)ui::Workspace(session_, &app_, keys, hui_->textures(), &cache_); }));
    }
    // Re-render with `c` and run frames, one slice per poll, until the preview alone is shown
    // (checked on the way), then until the recording landed.
    void rerender_through_the_preview(const ui::SceneControls& c) {
        session_.set_poll_budget(std::chrono::microseconds(1));
        const std::size_t step_before = app_.view.step;
        session_.set_controls(c);
        const std::uint64_t wanted = session_.generation();
        int frames = 0;
        while (!(session_.view().generation == wanted && session_.view().image) && frames < 20000) {
            frame();
            ++frames;
        }
        ASSERT_TRUE(session_.view().recording_pending);
        ASSERT_FALSE(session_.view().traced);
        keys_.push_back(ui::Key::right);  // a key while nothing can be stepped
        frame();
        frame();
        EXPECT_EQ(app_.view.step, step_before) << "the step moved while there was no recording to step in";
        session_.set_poll_budget(std::chrono::milliseconds(1000));
        for (int i = 0; i < 20000 && !(session_.view().traced && session_.view().generation == wanted); ++i) frame();
        ASSERT_TRUE(session_.view().traced);
        frame();  // the frame that sees the new recording places the view
    }
    std::unique_ptr<headless_ui::HeadlessUi> hui_;
    Session session_{{}, SessionThreading::on_poll};
    ui::AppState app_;
    std::vector<ui::Key> keys_;
    ui::WorkspaceCache cache_;
};

TEST_F(SessionPlace, EndStaysEndThroughTheFill) {
    app_.view.step = ui::last_step(session_.view().traced->recording);
    frame();
    ui::SceneControls c = session_.controls();
    c.mesh_size = 60;  // another geometry: another step count
    rerender_through_the_preview(c);
    const Recording& rec = session_.view().traced->recording;
    EXPECT_EQ(app_.view.step, ui::last_step(rec));
}

TEST_F(SessionPlace, APixelStepKeepsItsPixelThroughTheFill) {
    const Recording& before = session_.view().traced->recording;
    const std::optional<std::size_t> at = ui::step_for_pixel(before, 400, 400);
    ASSERT_TRUE(at);
    app_.view.step = *at;
    frame();
    ASSERT_EQ(app_.view.step, *at);
    ui::SceneControls c = session_.controls();
    c.mesh_size = 60;
    rerender_through_the_preview(c);
    const Recording& rec = session_.view().traced->recording;
    const ui::StepContext ctx = ui::context_of(rec, app_.view.step);
    ASSERT_TRUE(ctx.pixel);
    const PixelTrace p = explain_pixel(rec, *ctx.pixel);
    EXPECT_EQ(p.sample.x, 400);
    EXPECT_EQ(p.sample.y, 400);
}

}  // namespace
