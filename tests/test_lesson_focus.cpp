// locate_focus (shadestep/lesson.hpp): a focus found again in a recording, as the placeholders,
// the figures and the panels read it, on the deck's Gouraud triangle.
#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"

#include <gtest/gtest.h>

namespace shadestep {
namespace {

Traced traced_for(const Scene& scene, const Focus& focus) {
    Result<Traced> t = render_traced(scene, focus_filter(focus));
    EXPECT_TRUE(t) << (t ? "" : t.error().message());
    return std::move(t).value();
}

TEST(LessonFocus, APixelFocusFindsItsScanlineItsPolygonAndThePixelAsExplained) {
    const Scene scene = deck_triangle_scene(Method::gouraud);
    Focus f;
    f.kind = FocusKind::pixel;
    f.x = 8;
    f.y = 4;
    const Traced t = traced_for(scene, f);
    Result<FocusTrace> at = locate_focus(f, t.recording);
    ASSERT_TRUE(at) << at.error().message();
    ASSERT_TRUE(at->pixel && at->scanline && at->polygon);
    EXPECT_EQ(at->pixel->sample.x, 8);
    EXPECT_EQ(at->pixel->sample.y, 4);
    EXPECT_EQ(at->scanline->y, 4);
    EXPECT_EQ(at->vertices.size(), 3u);
    EXPECT_EQ(at->polygon->source_polygon, 0u);
    // The one fragment at (8, 4), exactly as explain_pixel re-derives it, and what the image holds.
    const std::vector<std::size_t> steps = t.recording.steps_at_pixel(8, 4);
    ASSERT_EQ(steps.size(), 1u);
    const PixelTrace expected = explain_pixel(t.recording, t.recording.step(steps[0]).index);
    EXPECT_EQ(at->pixel->sample.w4, expected.sample.w4);
    EXPECT_EQ(at->pixel->sample.w5, expected.sample.w5);
    EXPECT_EQ(at->pixel->sample.rgba, t.image.at(8, 4));
}

TEST(LessonFocus, AFocusTheRecordingDoesNotHoldIsNamed) {
    const Scene scene = deck_triangle_scene(Method::gouraud);
    Focus corner;
    corner.kind = FocusKind::pixel;  // the window's corner: outside the triangle
    corner.x = 0;
    corner.y = 0;
    Result<FocusTrace> missed = locate_focus(corner, traced_for(scene, corner).recording);
    ASSERT_FALSE(missed);
    EXPECT_EQ(missed.error().message(), "no polygon covers pixel (0, 0)");

    Focus polygon;
    polygon.kind = FocusKind::polygon;
    polygon.polygon = 7;  // the scene has one polygon
    Result<FocusTrace> none = locate_focus(polygon, traced_for(scene, Focus{}).recording);
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().message(), "polygon 7 is not in the recording");

    // No focus finds nothing, and that is no error.
    Result<FocusTrace> empty = locate_focus(Focus{}, traced_for(scene, Focus{}).recording);
    ASSERT_TRUE(empty);
    EXPECT_FALSE(empty->polygon || empty->scanline || empty->pixel);
}

}  // namespace
}  // namespace shadestep
