// ui::Session's on_poll mode (the browser page's: no threads, the render in slices inside
// poll()) gives the same snapshot as the worker thread, and really is cut into slices.
#include "shadestep/ui/session.hpp"
#include "trace_format.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace {

using namespace shadestep;
using ui::Session;
using ui::SessionThreading;

const std::string kGaussian40 = std::string(SHADESTEP_LESSONS) + "/scenes/deck-gaussian-40.json";

void expect_same_snapshot(const ui::Snapshot& a, const ui::Snapshot& b) {
    ASSERT_TRUE(a.complete);
    ASSERT_TRUE(b.complete);
    ASSERT_TRUE(a.traced && b.traced);
    EXPECT_TRUE(a.traced->image.color == b.traced->image.color);
    EXPECT_TRUE(a.traced->image.depth == b.traced->image.depth);
    // The recording: its size and counts, and every 97th pixel re-derived (a JSON of a whole
    // 800x800 recording takes minutes under the sanitizers; tests/test_sliced_render.cpp compares
    // the JSON of the sliced core render for smaller recordings).
    const Recording& ra = a.traced->recording;
    const Recording& rb = b.traced->recording;
    EXPECT_EQ(ra.bytes(), rb.bytes());
    EXPECT_EQ(ra.step_count(), rb.step_count());
    ASSERT_EQ(ra.pixel_count(), rb.pixel_count());
    for (std::uint32_t k = 0; k < std::uint32_t(ra.pixel_count()); k += 97) {
        const PixelTrace pa = explain_pixel(ra, k), pb = explain_pixel(rb, k);
        ASSERT_EQ(pa.polygon, pb.polygon) << k;
        ASSERT_EQ(pa.scanline, pb.scanline) << k;
        ASSERT_EQ(pa.sample.x, pb.sample.x) << k;
        ASSERT_EQ(pa.sample.y, pb.sample.y) << k;
        ASSERT_EQ(pa.sample.t, pb.sample.t) << k;
        ASSERT_TRUE(pa.sample.rgba == pb.sample.rgba) << k;
    }
    EXPECT_EQ(a.trace_error, b.trace_error);
    EXPECT_EQ(a.scene_error, b.scene_error);
    EXPECT_EQ(a.controls, b.controls);
    for (std::size_t i = 0; i < a.images.size(); ++i) {
        ASSERT_TRUE(a.images[i] && b.images[i]) << i;
        EXPECT_TRUE(a.images[i]->color == b.images[i]->color) << i;
    }
    EXPECT_EQ(a.reference_renderer, b.reference_renderer);
    EXPECT_EQ(a.reference.reason, b.reference.reason);
}

TEST(SessionOnPoll, SameSnapshotAsTheWorkerThread) {
    Session worker;
    Session inline_session({}, SessionThreading::on_poll);
    ASSERT_TRUE(worker.open(kGaussian40));
    ASSERT_TRUE(inline_session.open(kGaussian40));
    worker.wait_idle();
    inline_session.wait_idle();
    expect_same_snapshot(worker.view(), inline_session.view());
    EXPECT_FALSE(inline_session.status().busy);

    // Another method: the recording and the three images again.
    ui::SceneControls c = worker.controls();
    c.method = Method::phong;
    worker.set_controls(c);
    inline_session.set_controls(c);
    worker.wait_idle();
    inline_session.wait_idle();
    expect_same_snapshot(worker.view(), inline_session.view());
}

TEST(SessionOnPoll, RendersInSlicesWithinTheBudget) {
    Session reference;
    ASSERT_TRUE(reference.open(kGaussian40));
    reference.wait_idle();

    Session s({}, SessionThreading::on_poll);
    s.set_poll_budget(std::chrono::microseconds(1));  // one slice of polygons per poll
    ASSERT_TRUE(s.open(kGaussian40));
    EXPECT_TRUE(s.status().busy);
    int polls = 0, busy_with_progress = 0;
    while (!s.view().complete && polls < 100000) {
        s.poll();
        ++polls;
        const ui::RenderStatus st = s.status();
        if (st.busy) {
            EXPECT_GE(st.progress, 0.0f);
            EXPECT_LE(st.progress, 1.0f);
            if (st.progress > 0.0f && st.progress < 1.0f) ++busy_with_progress;
        }
    }
    // 40x40 Gaussian: 1521 quads, 256 per slice, two passes for the recording and one per image.
    EXPECT_GT(polls, 10);
    EXPECT_GT(busy_with_progress, 5);
    expect_same_snapshot(reference.view(), s.view());
}

TEST(SessionOnPoll, NewControlsReplaceTheRenderInProgress) {
    Session s({}, SessionThreading::on_poll);
    s.set_poll_budget(std::chrono::microseconds(1));
    ASSERT_TRUE(s.open(kGaussian40));
    for (int k = 0; k < 3; ++k) s.poll();
    ui::SceneControls c = s.controls();
    c.method = Method::flat;
    s.set_controls(c);
    s.wait_idle();
    EXPECT_EQ(s.view().generation, s.generation());
    EXPECT_EQ(s.view().controls.method, Method::flat);

    Session worker;
    ASSERT_TRUE(worker.open(kGaussian40));
    worker.set_controls(c);
    worker.wait_idle();
    expect_same_snapshot(worker.view(), s.view());
}

}  // namespace
