// Clicker mode. A presenter remote sends PageDown / PageUp for "next / previous
// slide" and B or '.' for a black screen: with ViewState::clicker (the key table's switch, the
// state file's "clicker", `shadestep-view --clicker`) they step the lesson and blank the screen
// until the next key; without it they keep their stepping meanings. The key table shows the
// mapping in force.
#include "cli_runner.hpp"
#include "headless_suite.hpp"
#include "test_util.hpp"

#include "shadestep/ui/key_table.hpp"
#include "shadestep/ui/keys.hpp"
#include "shadestep/ui/lesson_panel.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace shadestep::ui {
namespace {

std::map<std::string, std::string> help_lines(Language lang, bool clicker) {
    std::map<std::string, std::string> out;
    for (const KeyHelp& h : key_help(lang, clicker)) out[h.keys] = h.action;
    return out;
}

TEST(Clicker, TheKeysMeanTheRemotesOnlyInClickerMode) {
    EXPECT_EQ(clicker_meaning(Key::page_down, true), ClickerMeaning::next_lesson_step);
    EXPECT_EQ(clicker_meaning(Key::page_up, true), ClickerMeaning::previous_lesson_step);
    EXPECT_EQ(clicker_meaning(Key::previous_polygon, true), ClickerMeaning::blank);  // B
    EXPECT_EQ(clicker_meaning(Key::faster, true), ClickerMeaning::blank);            // .
    EXPECT_EQ(clicker_meaning(Key::next_polygon, true), ClickerMeaning::itself);
    EXPECT_EQ(clicker_meaning(Key::right, true), ClickerMeaning::itself);
    for (std::size_t i = 0; i < std::size_t(Key::count); ++i) EXPECT_EQ(clicker_meaning(Key(i), false), ClickerMeaning::itself) << i;
}

// handle_key alone (no lesson): B and '.' blank the screen and move nothing; the next key, whatever
// it is, only brings the picture back; PageDown / PageUp leave the recording's step alone.
TEST(Clicker, BAndDotBlankTheScreenUntilTheNextKey) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    AppState state;
    state.view.clicker = true;
    state.view.step = 5;
    const float speed = state.view.playback.speed;
    handle_key(Key::previous_polygon, &state, &rec);
    EXPECT_TRUE(state.modes.blank);
    EXPECT_EQ(state.view.step, 5u);
    handle_key(Key::right, &state, &rec);  // brings the picture back, and does not step
    EXPECT_FALSE(state.modes.blank);
    EXPECT_EQ(state.view.step, 5u);
    handle_key(Key::faster, &state, &rec);
    EXPECT_TRUE(state.modes.blank);
    EXPECT_EQ(state.view.playback.speed, speed);
    handle_key(Key::help, &state, &rec);
    EXPECT_FALSE(state.modes.blank);
    EXPECT_FALSE(state.modes.show_help);
    handle_key(Key::page_down, &state, &rec);
    handle_key(Key::page_up, &state, &rec);
    EXPECT_EQ(state.view.step, 5u) << "PageDown / PageUp are the lesson's in clicker mode";
    // Out of clicker mode they are what they were: B the previous polygon, PageDown the next scanline.
    state.view.clicker = false;
    handle_key(Key::page_down, &state, &rec);
    EXPECT_EQ(state.view.step, move_step(rec, 5, StepMove::next_scanline));
    const std::size_t at = state.view.step;
    handle_key(Key::previous_polygon, &state, &rec);
    EXPECT_FALSE(state.modes.blank);
    EXPECT_EQ(state.view.step, move_step(rec, at, StepMove::previous_polygon));
}

TEST(Clicker, TheStateFileKeepsIt) {
    ViewState s;
    s.clicker = true;
    const nlohmann::json j = state_to_json(s, "", SceneControls{});
    EXPECT_EQ(j.at("clicker"), true);
    ViewState back;
    ASSERT_TRUE(state_from_json(j, "state.json", &back, SceneControls{}).ok());
    EXPECT_TRUE(back.clicker);
    nlohmann::json bad = j;
    bad["clicker"] = "yes";
    const Result<LoadedState> r = state_from_json(bad, "state.json", &back, SceneControls{});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "/clicker");
}

// The key table's lines follow the mode: the remote's keys say what they do now.
TEST(Clicker, TheKeyTableShowsTheMappingInForce) {
    for (Language lang : {Language::pt, Language::en}) {
        const auto plain = help_lines(lang, false), clicker = help_lines(lang, true);
        EXPECT_EQ(plain.at("PageDown / PageUp"), tr(lang, Text::key_clickers));
        EXPECT_EQ(plain.at("N / B"), tr(lang, Text::key_polygon));
        EXPECT_EQ(plain.at(". / ,"), tr(lang, Text::key_speed));
        EXPECT_EQ(plain.at("D / W"), tr(lang, Text::key_lesson_page));
        EXPECT_EQ(plain.count("B / ."), 0u);
        EXPECT_EQ(clicker.at("PageDown / PageUp"), tr(lang, Text::key_clicker_steps));
        EXPECT_EQ(clicker.at("B / ."), tr(lang, Text::key_blank));
        EXPECT_EQ(clicker.at("N"), tr(lang, Text::key_next_polygon_only));
        EXPECT_EQ(clicker.at(","), tr(lang, Text::key_slower_only));
        EXPECT_EQ(clicker.at("D / W"), tr(lang, Text::key_lesson_page));
        EXPECT_EQ(clicker.count("N / B"), 0u);
        EXPECT_EQ(clicker.count(". / ,"), 0u);
    }
}

using ClickerFrames = testing::HeadlessSuite<1280, 720>;

// In a lesson, through Workspace as the window hands it the keys: PageDown / PageUp step the
// lesson in clicker mode (and the scanline outside it); B blanks the whole frame until a key;
// the key table (?) draws the clicker lines and its switch turns the mode off and on.
TEST_F(ClickerFrames, ARemoteStepsTheLessonAndBlanksTheScreen) {
    Session session;
    AppState state;
    LessonPlayer player;
    WorkspaceCache cache;
    ASSERT_TRUE(player.open(std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json", 0, session, &state.view).ok());
    session.wait_idle();
    handle_key(Key::presentation, &state, nullptr);
    frames(session, state, cache, 2, &player);
    ASSERT_EQ(player.step(), 0u);
    // Not in clicker mode: PageDown is the next scanline; the lesson step stays.
    const std::size_t step = state.view.step;
    keys_ = {Key::page_down};
    frames(session, state, cache, 1, &player);
    EXPECT_EQ(player.step(), 0u);
    EXPECT_NE(state.view.step, step);
    // Clicker mode: PageDown is the lesson's next step (after returning to the step's pixel, as Enter).
    state.view.clicker = true;
    keys_ = {Key::page_down};
    frames(session, state, cache, 1, &player);
    EXPECT_EQ(player.step(), 0u) << "the first PageDown returns to the lesson step, as Enter does";
    EXPECT_FALSE(player.away(state.view));
    keys_ = {Key::page_down};
    frames(session, state, cache, 1, &player);
    session.wait_idle();
    frames(session, state, cache, 2, &player);
    EXPECT_EQ(player.step(), 1u);
    keys_ = {Key::page_up};
    frames(session, state, cache, 1, &player);
    session.wait_idle();
    frames(session, state, cache, 2, &player);
    EXPECT_EQ(player.step(), 0u);
    // B: the whole frame black, the step kept; any key brings the picture back.
    const std::size_t before_blank = state.view.step;
    keys_ = {Key::previous_polygon};
    const Framebuffer black = frames(session, state, cache, 1, &player);
    EXPECT_TRUE(state.modes.blank);
    std::size_t lit = 0;
    for (const Rgba8& c : black.color) lit += c.r != 0 || c.g != 0 || c.b != 0;
    EXPECT_EQ(lit, 0u) << "pixels not black on the blank screen";
    const Framebuffer still_black = frames(session, state, cache, 2, &player);
    EXPECT_EQ(still_black.color, black.color);
    keys_ = {Key::next_lesson_step};  // Enter: only brings the picture back
    const Framebuffer back = frames(session, state, cache, 1, &player);
    EXPECT_FALSE(state.modes.blank);
    EXPECT_EQ(player.step(), 0u);
    EXPECT_EQ(state.view.step, before_blank);
    EXPECT_GT(testing::distinct_colours(back), 10u);
    // '.' blanks it too.
    keys_ = {Key::faster};
    frames(session, state, cache, 1, &player);
    EXPECT_TRUE(state.modes.blank);
    keys_ = {Key::escape};
    frames(session, state, cache, 1, &player);
    EXPECT_FALSE(state.modes.blank);
    // The key table says what the remote's keys do now.
    state.modes.show_help = true;
    frames(session, state, cache, 3, &player);
    std::string seen = drawn_text();
    std::string clicker_line, plain_line;
    for (char c : std::string(tr(state.view.lang, Text::key_clicker_steps))) if (c != ' ') clicker_line += c;
    for (char c : std::string(tr(state.view.lang, Text::key_clickers))) if (c != ' ') plain_line += c;
    std::string flat;
    for (char c : seen) if (c != '\n') flat += c;
    EXPECT_NE(flat.find(clicker_line), std::string::npos) << "the key table does not show the clicker mapping";
    EXPECT_EQ(flat.find(plain_line), std::string::npos);
    state.view.clicker = false;
    frames(session, state, cache, 3, &player);
    flat.clear();
    for (char c : drawn_text()) if (c != '\n') flat += c;
    EXPECT_NE(flat.find(plain_line), std::string::npos);
    EXPECT_EQ(flat.find(clicker_line), std::string::npos);
}

// `shadestep-view --clicker` under Xvfb: the remote's PageDown (sent through the window's key
// handler by --keys) is the lesson's next step; without --clicker it is the next scanline.
TEST(ClickerWindow, TheClickerOptionMakesPageDownTheNextLessonStep) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const cli_runner::Scratch scratch("clicker");
    for (bool clicker : {true, false}) {
        const std::filesystem::path shot = scratch.fresh(clicker ? "clicker.png" : "plain.png");
        // Its own settings folder: the remembered settings (clicker mode among them) stay out of the user's.
        const std::filesystem::path config = scratch.fresh_dir(clicker ? "config-clicker" : "config-plain");
        std::vector<std::string> args = {"-a", "-s", "-screen 0 1280x720x24", SHADESTEP_VIEW,
                                         (std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json").string(),
                                         "--presentation", "--size", "1280x720", "--keys", "PageDown", "--frames", "8",
                                         "--screenshot", shot.string()};
        if (clicker) args.push_back("--clicker");
        const cli_runner::Run r =
            cli_runner::run_installed("xvfb-run", args, scratch.root(), {cli_runner::EnvChange{"XDG_CONFIG_HOME", config.string()}});
        ASSERT_EQ(r.code, 0) << r.out << r.err;
        const std::string expected = clicker ? "06-gouraud-scanline.json step 2 of " : "06-gouraud-scanline.json step 1 of ";
        EXPECT_NE((r.out + r.err).find(expected), std::string::npos) << (clicker ? "--clicker: " : "") << r.out << r.err;
    }
}

}  // namespace
}  // namespace shadestep::ui
