// The one key table (ui/keys.hpp) against the Key enum, parsing, its error and the key
// help; the windows' GLFW table (app/common/glfw_keys.hpp) against it; and what a frame asks of
// the host (FrameRequests), which comes back from Workspace instead of flags in the state.
#include "glfw_keys.hpp"  // GLFW's key codes (macros only: nothing of GLFW is linked)
#include "headless_suite.hpp"
#include "test_util.hpp"

#include "shadestep/ui/keys.hpp"
#include "shadestep/ui/strings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

std::vector<Key> every_key() {
    std::vector<Key> keys;
    for (std::size_t i = 0; i < std::size_t(Key::count); ++i) keys.push_back(Key(i));
    return keys;
}

TEST(Keys, EveryKeyHasExactlyOneRowWithItsOwnNameAndAHelpText) {
    std::map<Key, int> rows;
    std::set<std::string> names;
    for (const KeyRow& row : key_table()) {
        ++rows[row.key];
        const std::string name = row.name;
        EXPECT_TRUE(names.insert(name).second) << "the name " << name << " is used twice";
        EXPECT_FALSE(name.empty());
        EXPECT_EQ(name.find(','), std::string::npos) << name << ": --keys could not list it";
        EXPECT_EQ(name.find(' '), std::string::npos) << name;
        if (row.label != nullptr) {
            EXPECT_NE(std::string(row.label), "") << name;
        }
        ASSERT_LT(std::size_t(row.help), std::size_t(Text::count)) << name;
        for (const Language lang : {Language::pt, Language::en}) EXPECT_NE(std::string(tr(lang, row.help)), "") << name;
    }
    for (const Key k : every_key()) EXPECT_EQ(rows[k], 1) << "Key " << int(k);
    EXPECT_EQ(key_table().size(), std::size_t(Key::count));
}

TEST(Keys, EveryNameParsesBackToItsKeyAloneAndInAList) {
    std::string list;
    std::vector<Key> in_order;
    for (const KeyRow& row : key_table()) {
        EXPECT_EQ(parse_key_name(row.name), row.key) << row.name;
        list += (list.empty() ? "" : ", ") + std::string(row.name);
        in_order.push_back(row.key);
    }
    const Result<std::vector<Key>> all = parse_key_list(list);
    ASSERT_TRUE(all.ok()) << all.error().message();
    EXPECT_EQ(*all, in_order);
    // The names the README and the tests use.
    EXPECT_EQ(parse_key_name("Plus"), Key::zoom_in);
    EXPECT_EQ(parse_key_name("Comma"), Key::slower);
    EXPECT_EQ(parse_key_name("."), Key::faster);
    EXPECT_EQ(parse_key_name("?"), Key::help);
    EXPECT_EQ(parse_key_name("A"), Key::answers);
    EXPECT_EQ(parse_key_name("right"), std::nullopt) << "names are case-sensitive";
    EXPECT_EQ(parse_key_name(","), std::nullopt);
}

TEST(Keys, AnUnknownNameIsNamedWithEveryKnownOne) {
    const Result<std::vector<Key>> r = parse_key_list("Right, Sideways,Left");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "--keys");
    // Every name of the table, in its order (a key added to the table shows here).
    EXPECT_EQ(r.error().reason,
              "unknown key \"Sideways\" (known: Right, Left, Up, Down, PageDown, PageUp, N, B, Home, End, Space, ., Comma, 1, 2, 3, "
              "4, G, O, F, Plus, Minus, V, Z, 0, P, ], [, C, I, T, Enter, Backspace, A, X, R, L, K, E, H, S, F11, F12, J, U, D, W, Tab, Esc, ?)");
}

TEST(Keys, TheKeyHelpListsEveryKeyOnceWithItsText) {
    for (const Language lang : {Language::pt, Language::en}) {
        const std::vector<KeyHelp> help = key_help(lang);
        std::map<std::string, std::string> by_keys;
        for (const KeyHelp& h : help) by_keys[h.keys] = h.action;
        EXPECT_EQ(by_keys.size(), help.size()) << "a line of the key table twice";
        // Rows with the same text share a line, in the table's order, as the label reads.
        EXPECT_EQ(by_keys["Right / Left"], tr(lang, Text::key_pixel));
        EXPECT_EQ(by_keys["+ / -"], tr(lang, Text::key_zoom));
        EXPECT_EQ(by_keys[". / ,"], tr(lang, Text::key_speed));
        EXPECT_EQ(by_keys["1 / 2 / 3 / 4"], tr(lang, Text::key_tabs));
        EXPECT_EQ(by_keys["Enter / Backspace"], tr(lang, Text::key_lesson_step));
        EXPECT_EQ(by_keys["A"], tr(lang, Text::key_answers));
        EXPECT_EQ(by_keys["Esc"], tr(lang, Text::key_escape));
        EXPECT_EQ(by_keys["? / F1"], tr(lang, Text::key_help_table));
        // The window's own: Ctrl+Q and the mouse, last.
        ASSERT_GE(help.size(), 2u);
        EXPECT_EQ(help[help.size() - 2].keys, "Ctrl+Q");
        EXPECT_EQ(help.back().keys, "mouse");
        // Every key's label is on exactly one line, the one with its text.
        for (const KeyRow& row : key_table()) {
            const std::string label = row.label != nullptr ? row.label : row.name;
            int lines = 0;
            for (const KeyHelp& h : help) {
                std::vector<std::string> parts;
                for (std::size_t at = 0;;) {
                    const std::size_t bar = h.keys.find(" / ", at);
                    parts.push_back(h.keys.substr(at, bar == std::string::npos ? std::string::npos : bar - at));
                    if (bar == std::string::npos) break;
                    at = bar + 3;
                }
                if (label == "? / F1" ? h.keys == label : std::count(parts.begin(), parts.end(), label) == 1) {
                    ++lines;
                    EXPECT_EQ(std::string(h.action), tr(lang, row.help)) << label;
                }
            }
            EXPECT_EQ(lines, 1) << label;
        }
    }
}

TEST(Keys, TheWindowsSendEveryKeyFromAKeyboardKey) {
    std::set<int> codes;
    for (const app::GlfwKey& g : app::glfw_keys()) {
        EXPECT_TRUE(codes.insert(g.code).second) << "GLFW key " << g.code << " sends two keys";
        EXPECT_LT(std::size_t(g.key), std::size_t(Key::count));
    }
    for (const KeyRow& row : key_table()) {
        const int code = app::glfw_code_of(row.key);
        EXPECT_NE(code, GLFW_KEY_UNKNOWN) << row.name << " has no keyboard key";
        EXPECT_EQ(app::key_of_glfw(code), row.key) << row.name;  // --keys presses the key that sends it
    }
    // The keys the two hosts used to map differently (the page had no A, Esc or ?), and the
    // second keyboard keys.
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_A), Key::answers);
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_ESCAPE), Key::escape);
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_SLASH), Key::help);
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_F1), Key::help);
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_KP_ADD), Key::zoom_in);
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_KP_ENTER), Key::next_lesson_step);
    EXPECT_EQ(app::glfw_code_of(Key::zoom_in), GLFW_KEY_EQUAL);
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_Q), std::nullopt) << "Ctrl+Q is the window's";
    EXPECT_EQ(app::key_of_glfw(GLFW_KEY_LEFT_SHIFT), std::nullopt);
}

// What a frame asks of the host comes back from Workspace; the state holds no request.
class UiFrameRequests : public testing::HeadlessSuite<1280, 800> {};

TEST_F(UiFrameRequests, F12F11AndTheTextSizeAreAskedOfTheHostForOneFrame) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    AppState state;
    WorkspaceCache cache;
    frames(session, state, cache, 2);
    auto none = [&] { return !requests_.rebuild_fonts && !requests_.screenshot && !requests_.toggle_fullscreen; };
    EXPECT_TRUE(none());
    keys_ = {Key::right};
    frames(session, state, cache, 1);
    EXPECT_TRUE(none()) << "a stepping key asks nothing of the host";
    EXPECT_EQ(state.view.step, 1u);

    keys_ = {Key::screenshot};
    frames(session, state, cache, 1);
    EXPECT_TRUE(requests_.screenshot);
    EXPECT_FALSE(requests_.rebuild_fonts || requests_.toggle_fullscreen);
    frames(session, state, cache, 1);
    EXPECT_TRUE(none()) << "the next frame asks again only when F12 is pressed again";

    keys_ = {Key::fullscreen};
    frames(session, state, cache, 1);
    EXPECT_TRUE(requests_.toggle_fullscreen);
    keys_ = {Key::fullscreen, Key::fullscreen};
    frames(session, state, cache, 1);
    EXPECT_FALSE(requests_.toggle_fullscreen) << "twice in one frame: back where it was";

    // P changes the theme and the scale, ] and [ the scale: the fonts are rebuilt by the host.
    keys_ = {Key::presentation};
    frames(session, state, cache, 1);
    EXPECT_TRUE(requests_.rebuild_fonts);
    EXPECT_TRUE(state.view.presentation);
    EXPECT_FLOAT_EQ(state.view.scale, 2.0f);
    frames(session, state, cache, 1);
    EXPECT_TRUE(none());
    keys_ = {Key::scale_up};
    frames(session, state, cache, 1);
    EXPECT_TRUE(requests_.rebuild_fonts);
    EXPECT_FLOAT_EQ(state.view.scale, 2.25f);
    keys_ = {Key::scale_up, Key::scale_down};
    frames(session, state, cache, 1);
    EXPECT_FALSE(requests_.rebuild_fonts) << "up and down in one frame: the same size";

    // In widget mode (Tab) F11 and F12 still reach the host; the stepping keys do not step.
    keys_ = {Key::keyboard_controls};
    frames(session, state, cache, 1);
    ASSERT_TRUE(state.modes.keyboard_controls);
    const std::size_t step = state.view.step;
    keys_ = {Key::right, Key::screenshot, Key::fullscreen};
    frames(session, state, cache, 1);
    EXPECT_TRUE(requests_.screenshot);
    EXPECT_TRUE(requests_.toggle_fullscreen);
    EXPECT_EQ(state.view.step, step);
    keys_ = {Key::escape};
    frames(session, state, cache, 1);
    EXPECT_FALSE(state.modes.keyboard_controls);
}

TEST_F(UiFrameRequests, QuestionMarkOpensTheKeyTableWithEveryKeyAndEscClosesIt) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    AppState state;
    state.view.lang = Language::en;
    WorkspaceCache cache;
    keys_ = {Key::help};
    frames(session, state, cache, 2);
    EXPECT_TRUE(state.modes.show_help);
    const std::string text = drawn_text();
    for (const KeyHelp& h : key_help(Language::en)) {
        std::string keys;
        for (char c : h.keys)
            if (c != ' ') keys += c;
        EXPECT_TRUE(testing::contains(text, keys)) << keys << " is not in the key table:\n" << text;
    }
    EXPECT_TRUE(testing::contains(text, "thiskeytable")) << text;
    keys_ = {Key::escape};
    frames(session, state, cache, 2);
    EXPECT_FALSE(state.modes.show_help);
    EXPECT_FALSE(testing::contains(drawn_text(), "thiskeytable"));
}

}  // namespace
}  // namespace shadestep::ui
