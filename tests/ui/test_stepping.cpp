// Moving through a recording and the image after a step.
#include "shadestep/ui/stepping.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace shadestep::ui {
namespace {

TEST(UiStepping, ForwardAndBackwardByKind) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    ASSERT_GT(rec.step_count(), 10u);
    EXPECT_EQ(rec.step(0).kind, StepKind::polygon);
    const std::size_t s1 = step_forward(rec, 0, StepUnit::scanline);
    EXPECT_EQ(rec.step(s1).kind, StepKind::scanline);
    const std::size_t p1 = step_forward(rec, s1, StepUnit::pixel);
    EXPECT_EQ(rec.step(p1).kind, StepKind::pixel);
    EXPECT_EQ(p1, s1 + 1);  // a scanline's pixels follow it
    const std::size_t s2 = step_forward(rec, p1, StepUnit::scanline);
    EXPECT_GT(s2, p1);
    EXPECT_EQ(step_backward(rec, s2, StepUnit::scanline), s1);
    EXPECT_EQ(step_backward(rec, s1, StepUnit::pixel), 0u);      // nothing before: the start
    EXPECT_EQ(step_forward(rec, last_step(rec), StepUnit::pixel), last_step(rec));  // stays at the end
    const StepContext c = context_of(rec, p1);
    ASSERT_TRUE(c.pixel && c.scanline && c.polygon);
    EXPECT_EQ(*c.scanline, rec.step(s1).index);
}

TEST(UiStepping, ClickingAPixelFindsItsStep) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    const PixelRecord& p = rec.pixels[5];
    const std::optional<std::size_t> s = step_for_pixel(rec, p.x, rec.scanline_row(p.scanline));
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(rec.step(*s).kind, StepKind::pixel);
    EXPECT_EQ(rec.step(*s).index, 5u);
    EXPECT_FALSE(step_for_pixel(rec, 0, 0).has_value());  // the corner is background
}

TEST(UiStepping, PlaybackAdvancesBySpeedAndStopsAtTheEnd) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    Playback pb;
    pb.playing = true;
    pb.speed = 4.0f;
    std::size_t s = 0;
    s = advance(rec, s, &pb, 0.5);  // two pixels
    std::size_t expect = step_forward(rec, step_forward(rec, 0, StepUnit::pixel), StepUnit::pixel);
    EXPECT_EQ(s, expect);
    pb.speed = 1e6f;
    s = advance(rec, s, &pb, 1.0);
    EXPECT_EQ(s, last_step(rec));
    EXPECT_FALSE(pb.playing);
}

TEST(UiStepping, PartialImageFillsInDrawingOrderAndEndsAsTheFramebuffer) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    const Recording& rec = t.recording;
    PartialImage partial;
    partial.update(t, 1, 0);
    std::size_t filled = 0;
    for (const Rgba8& c : partial.image().color) filled += c.a != 0;
    EXPECT_EQ(filled, 0u);  // step 0 is the first polygon: nothing drawn yet
    const std::size_t mid = rec.step_count() / 2;
    partial.update(t, 1, mid);
    partial.update(t, 1, last_step(rec));  // forward: incremental
    PartialImage fresh;
    fresh.update(t, 2, last_step(rec));
    EXPECT_EQ(partial.image().color, fresh.image().color);
    std::size_t covered = 0;
    for (int y = 0; y < t.image.height; ++y) {
        for (int x = 0; x < t.image.width; ++x) {
            const Rgba8 c = partial.image().at(x, y);
            if (c.a == 0) continue;
            ++covered;
            const Rgba8 f = t.image.at(x, y);
            ASSERT_EQ(c.r, f.r) << x << "," << y;
            ASSERT_EQ(c.g, f.g);
            ASSERT_EQ(c.b, f.b);
        }
    }
    EXPECT_GT(covered, 100000u);
    partial.update(t, 1, mid);  // backward: rebuilt
    std::size_t at_mid = 0;
    for (const Rgba8& c : partial.image().color) at_mid += c.a != 0;
    EXPECT_GT(at_mid, 0u);
    EXPECT_LT(at_mid, covered);
}

}  // namespace
}  // namespace shadestep::ui
