// Moving through a recording and the image after a step.
#include "shadestep/ui/stepping.hpp"
#include "shadestep/ui/app_state.hpp"
#include "test_util.hpp"

#include <vector>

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


// The one stepping order, spelled out from the recording's records (not from its step index):
// each polygon, then each of its scanlines followed by that scanline's pixels.
std::vector<Step> order_of(const Recording& rec) {
    std::vector<Step> order;
    const auto& polygons = rec.polygon_records();
    const auto& scanlines = rec.scanline_records();
    for (std::size_t p = 0; p < polygons.size(); ++p) {
        order.push_back(Step{StepKind::polygon, std::uint32_t(p)});
        const std::size_t s_end = p + 1 < polygons.size() ? polygons[p + 1].first_scanline : scanlines.size();
        for (std::size_t s = polygons[p].first_scanline; s < s_end; ++s) {
            order.push_back(Step{StepKind::scanline, std::uint32_t(s)});
            const std::size_t px_end = s + 1 < scanlines.size() ? scanlines[s + 1].first_pixel : rec.pixels.size();
            for (std::size_t px = scanlines[s].first_pixel; px < px_end; ++px) order.push_back(Step{StepKind::pixel, std::uint32_t(px)});
        }
    }
    return order;
}

// Where each key must go from position i of `order`, as the key table says.
struct Expected {
    std::size_t right, left, up, down, n, b;
};
Expected expected_at(const Recording& rec, const std::vector<Step>& order, std::size_t i) {
    const std::size_t last = order.size() - 1;
    Expected e{std::min(i + 1, last), i == 0 ? 0 : i - 1, i, 0, i, 0};
    // The position of the scanline / polygon the step belongs to (itself when it is one).
    std::size_t own_scanline = i, own_polygon = i;
    while (own_polygon > 0 && order[own_polygon].kind != StepKind::polygon) --own_polygon;
    if (order[i].kind == StepKind::pixel) {
        own_scanline = i;
        while (order[own_scanline].kind != StepKind::scanline) --own_scanline;
    }
    for (std::size_t j = i + 1; j < order.size() && (e.up == i || e.n == i); ++j) {
        if (order[j].kind == StepKind::scanline && e.up == i) e.up = j;
        if (order[j].kind == StepKind::polygon && e.n == i) e.n = j;
    }
    for (std::size_t j = own_scanline; j-- > 0;) {
        if (order[j].kind == StepKind::scanline) {
            e.down = j;
            break;
        }
    }
    for (std::size_t j = own_polygon; j-- > 0;) {
        if (order[j].kind == StepKind::polygon) {
            e.b = j;
            break;
        }
    }
    (void)rec;
    return e;
}

void walk_with_every_key(const Recording& rec, std::size_t max_steps) {
    const std::vector<Step> order = order_of(rec);
    ASSERT_EQ(order.size(), rec.step_count());
    for (std::size_t i = 0; i < order.size(); ++i) {  // the recording's step i is the order's i-th
        ASSERT_EQ(rec.step(i).kind, order[i].kind) << i;
        ASSERT_EQ(rec.step(i).index, order[i].index) << i;
    }
    auto press = [&](Key k, std::size_t from) {
        AppState s;
        s.view.step = from;
        handle_key(k, &s, &rec);
        return s.view.step;
    };
    for (std::size_t i = 0; i < std::min(order.size(), max_steps); ++i) {
        const Expected e = expected_at(rec, order, i);
        ASSERT_EQ(press(Key::right, i), e.right) << "Right from step " << i;
        ASSERT_EQ(press(Key::left, i), e.left) << "Left from step " << i;
        ASSERT_EQ(press(Key::up, i), e.up) << "Up from step " << i;
        ASSERT_EQ(press(Key::page_down, i), e.up) << "PageDown from step " << i;
        ASSERT_EQ(press(Key::down, i), e.down) << "Down from step " << i;
        ASSERT_EQ(press(Key::page_up, i), e.down) << "PageUp from step " << i;
        ASSERT_EQ(press(Key::next_polygon, i), e.n) << "N from step " << i;
        ASSERT_EQ(press(Key::previous_polygon, i), e.b) << "B from step " << i;
        ASSERT_EQ(press(Key::home, i), 0u);
        ASSERT_EQ(press(Key::end, i), order.size() - 1);
    }
}

// The three cases on the deck's triangle (1-based in the issue: 1 -> 2, 18 -> 19, Down
// from a pixel of the third scanline to the second scanline), then every key from every step.
TEST(UiStepping, EveryKeyMovesInTheOneOrderOnTheTriangle) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    ASSERT_EQ(rec.polygon_count(), 1u);
    ASSERT_GE(rec.scanline_count(), 3u);
    AppState s;
    handle_key(Key::right, &s, &rec);  // the polygon step -> its first scanline, not its first pixel
    EXPECT_EQ(rec.step(s.view.step).kind, StepKind::scanline);
    EXPECT_EQ(rec.step(s.view.step).index, 0u);
    handle_key(Key::right, &s, &rec);  // -> that scanline's first pixel
    EXPECT_EQ(rec.step(s.view.step).kind, StepKind::pixel);
    EXPECT_EQ(rec.pixels[rec.step(s.view.step).index].scanline, 0u);
    // The last pixel of scanline 1 -> scanline 2's step, not scanline 2's first pixel.
    const std::size_t scan2 = rec.step_of(StepKind::scanline, 2);
    s.view.step = scan2 - 1;
    ASSERT_EQ(rec.step(s.view.step).kind, StepKind::pixel);
    handle_key(Key::right, &s, &rec);
    EXPECT_EQ(s.view.step, scan2);
    // Down from a pixel of scanline 2 -> scanline 1's step, not scanline 2's own.
    s.view.step = scan2 + 1;
    ASSERT_EQ(rec.step(s.view.step).kind, StepKind::pixel);
    handle_key(Key::down, &s, &rec);
    EXPECT_EQ(s.view.step, rec.step_of(StepKind::scanline, 1));
    handle_key(Key::up, &s, &rec);
    EXPECT_EQ(s.view.step, scan2);
    walk_with_every_key(rec, rec.step_count());
}

// Several polygons: N / B and the scanline keys across a polygon's boundary (the first 4000 steps
// of the 40x40 Gaussian, a few dozen polygons).
TEST(UiStepping, EveryKeyMovesInTheOneOrderAcrossPolygons) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    ASSERT_GT(t.recording.polygon_count(), 10u);
    walk_with_every_key(t.recording, 4000);
}

}  // namespace
}  // namespace shadestep::ui
