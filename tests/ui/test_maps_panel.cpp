// The Maps tab: the core's term map of the scene on screen ((N.H)^ns over the 40x40 Gaussian by
// default) with its colour bar's ticks in the UI's language, the counts, and under the cursor
// the value compute_term_map gives at that pixel, printed as the scale prints it.
#include "headless_suite.hpp"

#include "figures/map_figure.hpp"
#include "shadestep/term_map.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shadestep::ui {
namespace {

using MapsPanelSuite = testing::HeadlessSuite<1366, 768>;

TEST_F(MapsPanelSuite, TheGaussiansNdotHnsWithItsScaleAndTheValueUnderTheCursor) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    const Result<TermMap> want = compute_term_map(*session.view().scene, *parse_map_quantity("N.H^ns"));
    ASSERT_TRUE(want.ok());
    for (Language lang : {Language::pt, Language::en}) {
        const bool pt = lang == Language::pt;
        AppState state;
        WorkspaceCache cache;
        state.view.lang = lang;
        state.view.tab = Tab::maps;
        frames(session, state, cache, 2);
        cache.maps.wait();
        ui_->set_mouse(700.0f, 420.0f, false);  // over the surface, left of the highlight
        frames(session, state, cache, 3);
        ui_->set_mouse(-1.0f, -1.0f, false);
        ASSERT_TRUE(cache.maps.map) << cache.maps.error;
        EXPECT_EQ(cache.maps.map->value, want->value);  // the panel's map is the core's, pixel for pixel
        const std::string text = drawn_text();          // without spaces
        EXPECT_NE(text.find("(N.H)^ns"), std::string::npos) << text;
        EXPECT_NE(text.find(pt ? "0,000" : "0.000"), std::string::npos) << text;
        EXPECT_NE(text.find(pt ? "0,500" : "0.500"), std::string::npos) << text;
        EXPECT_NE(text.find(pt ? "143386pixelscobertos" : "143386pixelscovered"), std::string::npos) << text;
        ASSERT_TRUE(state.view.maps.hover_valid) << "the cursor is not over the map";
        const int x = state.view.maps.hover_x, y = state.view.maps.hover_y;
        ASSERT_TRUE(want->at(x, y).has_value()) << x << "," << y << " is not covered";
        const std::string value = fig::map_number(*want->at(x, y), map_scale(*want), lang);
        const std::string line = "Pixel(" + std::to_string(x) + "," + std::to_string(y) + "):" + value;
        EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
    }
}

}  // namespace
}  // namespace shadestep::ui
