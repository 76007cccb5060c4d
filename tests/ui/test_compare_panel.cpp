// The Compare tab's pixel table and linked cursor: every channel's level is printed whole at any
// width the tab is drawn at (the image's name gives way, never a digit), and the cursor that
// outlines the pixel in every image adds no colour of the difference map's scale (a coloured
// ring on the map reads as a difference of so many levels).
#include "headless_suite.hpp"
#include "test_util.hpp"

#include "shadestep/compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace shadestep::ui {
namespace {

using ComparePanelSuite = testing::HeadlessSuite<1280, 768>;

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// Pixels with a hue of their own (max - min channel > 100): the scale's and the images' colours,
// not the black, white and greys of the cursor, the frame and the text.
std::size_t coloured_pixels(const Framebuffer& f) {
    std::size_t n = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            const Rgba8 c = f.at(x, y);
            const int hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
            if (hi - lo > 100) ++n;
        }
    return n;
}

TEST_F(ComparePanelSuite, EveryChannelLevelIsPrintedWholeAtEveryWidth) {
    Session session(headless_ui::gl_reference_renderer());
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_TRUE(session.view().diff) << session.view().reference.reason;
    for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1024, 768}, std::pair{800, 600}, std::pair{640, 720}}) {
        for (Language lang : {Language::pt, Language::en}) {
            AppState state;
            WorkspaceCache cache;
            state.view.lang = lang;
            state.view.tab = Tab::compare;
            state.view.compare.pinned = state.view.compare.hover_valid = true;
            state.view.compare.hover_x = 11;  // outside the triangle: 255 in every image
            state.view.compare.hover_y = 10;
            frames(session, state, cache, 7, nullptr, w, h);
            const std::string text = drawn_text();
            // flat, Gouraud, Phong and OpenGL: three channels of 255 each, then the luminance.
            EXPECT_GE(count(text, "255"), 12u + 4u) << w << "x" << h << ": a channel's level is cut\n" << text;
            EXPECT_GE(count(text, lang == Language::pt ? "255,0" : "255.0"), 4u) << w << "x" << h;
        }
    }
}

TEST_F(ComparePanelSuite, TheLinkedCursorAddsNoColourOfTheDifferenceScale) {
    Session session(headless_ui::gl_reference_renderer());
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_TRUE(session.view().diff) << session.view().reference.reason;
    AppState state;
    WorkspaceCache cache;
    state.view.tab = Tab::compare;
    const Framebuffer without = frames(session, state, cache, 7);
    ASSERT_TRUE(cache.diff) << "the difference map is not on screen";
    state.view.compare.pinned = state.view.compare.hover_valid = true;
    state.view.compare.hover_x = 11;  // on the white background and the black difference map
    state.view.compare.hover_y = 10;
    const Framebuffer with = frames(session, state, cache, 3);
    EXPECT_LE(coloured_pixels(with), coloured_pixels(without))
        << "the cursor ring drew coloured pixels (on the difference map they read as a difference)";
}

}  // namespace
}  // namespace shadestep::ui
