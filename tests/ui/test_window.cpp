// The real window under Xvfb: shadestep-view with injected keys takes a screenshot of its own
// back buffer; the picture must be a real UI with the triangle's colours on the stage.
#include "cli_runner.hpp"
#include "png.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/stepping.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace shadestep::ui {
namespace {

const cli_runner::Scratch kScratch("window");

// xvfb-run on a 1280x800x24 screen, running `args` (shadestep-view, or bash with a session
// script), through the tests' runner: the exit code in *status, stdout then stderr returned.
std::vector<std::string> xvfb_args(std::vector<std::string> args) {
    args.insert(args.begin(), {"-a", "-s", "-screen 0 1280x800x24"});
    return args;
}
std::string run_in_xvfb(const std::vector<std::string>& args, int* status) {
    const cli_runner::Run r = cli_runner::run_installed("xvfb-run", xvfb_args(args), kScratch.root());
    *status = r.code;
    return r.out + r.err;
}

std::uint32_t key(const Rgba8& c) { return std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b; }

// Why a test that sends real X key presses cannot run here ("" = it can).
std::string no_x_session() {
    if (!cli_runner::on_path("xvfb-run")) return "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    if (!cli_runner::on_path("xdotool")) return "xdotool is not installed (apt-get install xdotool): no real X events";
    return "";
}

// A session script (tests/ui/*_session.sh) run under xvfb-run on `file` with its output in a
// fresh scratch folder `name`: the script's exit code, its stdout + stderr, and the app's log.
struct XSession {
    std::filesystem::path out;
    int status = 0;
    std::string run_out, log;
};
XSession run_x_session(const char* script, const std::filesystem::path& file, const std::string& name,
                       const std::vector<std::string>& extra = {}) {
    XSession x;
    x.out = kScratch.fresh_dir(name);
    std::vector<std::string> args = {"bash", script, SHADESTEP_VIEW, file.string(), x.out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    x.run_out = run_in_xvfb(args, &x.status);
    std::ifstream log_in(x.out / "log.txt");
    x.log.assign(std::istreambuf_iterator<char>(log_in), std::istreambuf_iterator<char>());
    return x;
}

TEST(UiWindow, XvfbScreenshotShowsTheStepperWithTheTrianglesColours) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const std::filesystem::path shot = kScratch.fresh("screenshot.png");
    const std::vector<std::string> args = {SHADESTEP_VIEW, testing::lesson("deck-triangle.json").string(), "--keys",
                                           "Up,Up,Up,Up,Right,Right,End", "--frames", "12", "--screenshot", shot.string()};
    const std::string cmd = cli_runner::command_line("xvfb-run", xvfb_args(args));
    int status = 0;
    const std::string out = run_in_xvfb(args, &status);
    ASSERT_EQ(status, 0) << cmd << "\n" << out;
    Result<Framebuffer> img = io::read_png(shot);
    ASSERT_TRUE(img.ok()) << out;
    EXPECT_EQ(img->width, 1280);
    EXPECT_EQ(img->height, 800);
    std::set<std::uint32_t> colours;
    for (const Rgba8& c : img->color) colours.insert(key(c));
    EXPECT_GT(colours.size(), 30u) << "a blank or nearly blank screenshot";
    // The stage shows the core's triangle: most of its pixel colours appear as cells.
    const Framebuffer core = render(deck_triangle_scene(Method::gouraud));
    const Rgba8 clear = core.at(0, 0);
    std::set<std::uint32_t> triangle;
    for (const Rgba8& c : core.color) {
        if (!(c == clear)) triangle.insert(key(c));
    }
    std::size_t shown = 0;
    for (std::uint32_t c : triangle) shown += colours.count(c);
    EXPECT_GE(double(shown), 0.9 * double(triangle.size())) << shown << " of " << triangle.size() << " triangle colours on screen";
    // The keys went through the app's handler: End is the last step.
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    EXPECT_NE(out.find("step " + std::to_string(t.recording.step_count() - 1) + ")"), std::string::npos) << out;
    std::filesystem::remove(shot);
}

TEST(UiWindow, TheStateFileIsSavedWithSAndReopened) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const std::filesystem::path state = kScratch.fresh("state.json"), shot = kScratch.fresh("state.png");
    int status = 0;
    std::string out = run_in_xvfb({SHADESTEP_VIEW, testing::lesson("deck-triangle.json").string(), "--state", state.string(), "--keys",
                                   "Up,Up,Right,G,3,S", "--frames", "8", "--screenshot", shot.string()},
                                  &status);
    ASSERT_EQ(status, 0) << out;
    ASSERT_TRUE(std::filesystem::exists(state)) << out;
    std::ifstream in(state);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("tab"), "mach");
    EXPECT_EQ(j.at("stage").at("grid"), false);
    const std::size_t step = j.at("step").get<std::size_t>();
    EXPECT_GT(step, 0u);
    // Reopened without a scene argument: the state's scene, step and tab come back.
    out = run_in_xvfb({SHADESTEP_VIEW, "--state", state.string(), "--frames", "3", "--screenshot", shot.string()}, &status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_NE(out.find("step " + std::to_string(step) + ")"), std::string::npos) << out;
    std::filesystem::remove(state);
    std::filesystem::remove(shot);
}

TEST(UiWindow, ALessonOpensInItsPanelAndTheStateKeepsLessonStepAndLanguage) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const std::filesystem::path state = kScratch.fresh("lesson-state.json"), shot = kScratch.fresh("lesson.png");
    int status = 0;
    // No argument: the first lesson.
    std::string out = run_in_xvfb({SHADESTEP_VIEW, "--frames", "3", "--screenshot", shot.string()}, &status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_NE(out.find("lesson 01-illumination.json step 1 of"), std::string::npos) << out;
    // A lesson file: its panel; Enter twice is step 3, E switches to English, S saves.
    const std::string lesson = (std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json").string();
    out = run_in_xvfb(
        {SHADESTEP_VIEW, lesson, "--state", state.string(), "--keys", "Enter,Enter,E,S", "--frames", "8", "--screenshot", shot.string()},
        &status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_NE(out.find("lesson 06-gouraud-scanline.json step 3 of 5"), std::string::npos) << out;
    std::ifstream in(state);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("lesson_step"), 2);
    EXPECT_EQ(j.at("lang"), "en");
    // Reopened from the state alone: the same lesson and step.
    out = run_in_xvfb({SHADESTEP_VIEW, "--state", state.string(), "--frames", "3", "--screenshot", shot.string()}, &status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_NE(out.find("lesson 06-gouraud-scanline.json step 3 of 5"), std::string::npos) << out;
    // A scene file is still a bare scene.
    out = run_in_xvfb({SHADESTEP_VIEW, testing::lesson("deck-triangle.json").string(), "--frames", "3", "--screenshot", shot.string()},
                      &status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_EQ(out.find("lesson "), std::string::npos) << out;
    std::filesystem::remove(state);
    std::filesystem::remove(shot);
}

// The size of a PNG from its IHDR chunk.
std::pair<int, int> png_size(const std::filesystem::path& p) {
    Result<Framebuffer> img = io::read_png(p);
    return img ? std::pair<int, int>(img->width, img->height) : std::pair<int, int>(0, 0);
}

TEST(UiWindow, RealKeyPressesAResizeAndAHiddenWindowThroughTheXServer) {
    if (const std::string why = no_x_session(); !why.empty()) GTEST_SKIP() << why;
    const XSession x = run_x_session(SHADESTEP_WINDOW_SESSION, testing::lesson("deck-triangle.json"), "window-session");
    const std::filesystem::path& out = x.out;
    const std::string& run_out = x.run_out;
    const std::string& log = x.log;
    ASSERT_EQ(x.status, 0) << run_out << log;
    EXPECT_NE(log.find("exit 0"), std::string::npos) << log;

    // Up Up Up Right Right from the first step, as the toolbar numbers it (from 1).
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    std::size_t step = 0;
    for (StepMove m : {StepMove::next_scanline, StepMove::next_scanline, StepMove::next_scanline, StepMove::next, StepMove::next})
        step = move_step(t.recording, step, m);
    const auto name = [&](std::size_t shown, const char* suffix) {
        return out / ("shadestep-deck-triangle-step-" + std::to_string(shown) + suffix + ".png");
    };
    const std::filesystem::path first = name(step + 1, ""), resized = name(step + 1, "-2"),
                                after = name(move_step(t.recording, step, StepMove::next) + 1, "");
    for (const auto& p : {first, resized, after}) {
        ASSERT_TRUE(std::filesystem::exists(p)) << p << "\n" << log;
        EXPECT_NE(log.find("screenshot saved to " + p.string()), std::string::npos) << log;
    }
    EXPECT_EQ(png_size(first), std::make_pair(1280, 800));
    EXPECT_EQ(png_size(resized), std::make_pair(900, 560)) << "the UI follows the window's new size";
    EXPECT_EQ(png_size(after), std::make_pair(900, 560)) << "hidden and shown again, the window keeps drawing";
    // Each picture is the stepper with the triangle's colours (not a blank or stale frame).
    const Framebuffer core = render(deck_triangle_scene(Method::gouraud));
    std::set<std::uint32_t> triangle;
    for (const Rgba8& c : core.color)
        if (!(c == core.at(0, 0))) triangle.insert(key(c));
    for (const auto& p : {first, resized, after}) {
        Result<Framebuffer> img = io::read_png(p);
        ASSERT_TRUE(img.ok()) << p;
        std::set<std::uint32_t> colours;
        for (const Rgba8& c : img->color) colours.insert(key(c));
        std::size_t filled = 0;  // the pixels filled so far, at least, show as cells
        for (std::uint32_t c : triangle) filled += colours.count(c);
        EXPECT_GT(colours.size(), 30u) << p;
        EXPECT_GE(filled, std::size_t(4)) << p;
    }
    std::filesystem::remove_all(out);
}

// Tab, Tab, Right steps (the second Tab does not start editing a field), Esc
// leaves widget mode, and no key typed in widget mode or after it edits a control.
TEST(UiWindow, TheKeyboardIsNeverTrappedInTheWidgets) {
    if (const std::string why = no_x_session(); !why.empty()) GTEST_SKIP() << why;
    const XSession x = run_x_session(SHADESTEP_KEYBOARD_SESSION, testing::lesson("deck-triangle.json"), "keyboard-session");
    const std::filesystem::path& out = x.out;
    const std::string& run_out = x.run_out;
    const std::string& log = x.log;
    ASSERT_EQ(x.status, 0) << run_out << log;
    EXPECT_NE(log.find("exit 0"), std::string::npos) << log;
    std::ifstream before_in(out / "state-before.json"), after_in(out / "state.json");
    const nlohmann::json before = nlohmann::json::parse(before_in), after = nlohmann::json::parse(after_in);
    const std::size_t first = before.at("step").get<std::size_t>();
    const auto shot = [&](std::size_t step) { return out / ("shadestep-deck-triangle-step-" + std::to_string(step + 1) + ".png"); };
    EXPECT_TRUE(std::filesystem::exists(shot(first))) << log;
    EXPECT_TRUE(std::filesystem::exists(shot(first + 1))) << "Tab, Tab, Right did not step\n" << log;
    EXPECT_TRUE(std::filesystem::exists(shot(first + 2))) << "Tab, Esc, Right did not step\n" << log;
    EXPECT_EQ(after.at("step").get<std::size_t>(), first + 2) << "a key typed in widget mode stepped";
    EXPECT_EQ(after.at("controls"), before.at("controls")) << "a key edited a control";
    EXPECT_EQ(after.at("tab"), before.at("tab")) << "1 2 3 in widget mode switched the tab";
    std::filesystem::remove_all(out);
}

// The answer field, F11 and Ctrl+A with every frame slowed to 200 ms (each chord lands within
// one frame): the window aborted on ImGui's modifier assertion; now it lives to Ctrl+Q.
TEST(UiWindow, CtrlAInTheAnswerFieldAroundAFullscreenSwitchOnASlowFrameDoesNotAbort) {
    if (const std::string why = no_x_session(); !why.empty()) GTEST_SKIP() << why;
    const XSession x = run_x_session(SHADESTEP_MODIFIER_SESSION, std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json",
                                     "modifier-session");
    const std::filesystem::path& out = x.out;
    const std::string& run_out = x.run_out;
    const std::string& log = x.log;
    ASSERT_EQ(x.status, 0) << run_out << log;
    EXPECT_NE(log.find("exit 0"), std::string::npos) << log;
    EXPECT_EQ(log.find("Assertion"), std::string::npos) << log;
    std::filesystem::remove_all(out);
}

// Every key counts. 40 Right presses in one burst (xdotool --delay 0: they
// share a dozen X timestamps), every frame slowed to 200 ms: the step advances by exactly 40.
// Before the fix GLFW dropped every press that had the previous one's timestamp (40 -> 9 steps).
TEST(UiWindow, FortyRightPressesInOneBurstOnASlowFrameAreFortySteps) {
    if (const std::string why = no_x_session(); !why.empty()) GTEST_SKIP() << why;
    const XSession x = run_x_session(SHADESTEP_BURST_SESSION, std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json",
                                     "burst-session", {"40"});
    const std::filesystem::path& out = x.out;
    const std::string& run_out = x.run_out;
    const std::string& log = x.log;
    ASSERT_EQ(x.status, 0) << run_out << log;
    EXPECT_NE(log.find("exit 0"), std::string::npos) << log;
    std::ifstream before_in(out / "state-before.json"), after_in(out / "state.json");
    const nlohmann::json before = nlohmann::json::parse(before_in), after = nlohmann::json::parse(after_in);
    const std::size_t first = before.at("step").get<std::size_t>();
    // Lesson 06 is the deck's triangle: 40 steps on from the lesson's pixel stay inside it.
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    ASSERT_LE(first + 40, t.recording.step_count() - 1) << "the burst would run into the last step";
    EXPECT_EQ(after.at("step").get<std::size_t>(), first + 40) << log;
    std::filesystem::remove_all(out);
}

// 2,000 random real key presses (the key table's keys, Ctrl / Shift / Alt
// chords, F11, Tab, X and typed text; L / K through the lessons, 1 2 3 through the tabs) with
// every frame slowed to 40 ms: the window lives to Ctrl+Q, no assertion fired, and the state
// file S wrote after them loads. The seed is in the log (tests/ui/random_keys_session.sh).
TEST(UiWindow, TwoThousandRandomKeyPressesLeaveTheWindowAliveAndItsStateFileValid) {
    if (const std::string why = no_x_session(); !why.empty()) GTEST_SKIP() << why;
    const XSession x = run_x_session(SHADESTEP_RANDOM_KEYS_SESSION, std::filesystem::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json",
                                     "random-keys-session", {"25", "2000"});
    const std::filesystem::path& out = x.out;
    const std::string& run_out = x.run_out;
    const std::string& log = x.log;
    ASSERT_EQ(x.status, 0) << run_out << log;
    EXPECT_NE(run_out.find("random_keys_session: seed 25, 2000 presses"), std::string::npos) << run_out;
    EXPECT_NE(log.find("exit 0"), std::string::npos) << log;
    EXPECT_EQ(log.find("Assertion"), std::string::npos) << log;
    ViewState view;
    const Result<LoadedState> state = load_state_file(out / "state.json", &view, SceneControls{});
    EXPECT_TRUE(state.ok()) << (state ? "" : state.error().message());
    std::filesystem::remove_all(out);
}

TEST(UiWindow, WithoutADisplayItSaysWhereTheHeadlessPathIs) {
    const cli_runner::Run r = cli_runner::run(SHADESTEP_VIEW, {}, kScratch.root(), {{"DISPLAY", std::nullopt}, {"WAYLAND_DISPLAY", std::nullopt}});
    const int status = r.code;
    const std::string out = r.out + r.err;
    EXPECT_EQ(status, 2) << out;
    EXPECT_NE(out.find("no display"), std::string::npos) << out;
    EXPECT_NE(out.find("shadestep export"), std::string::npos) << out;
    EXPECT_NE(out.find("--out DIR"), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
}

}  // namespace
}  // namespace shadestep::ui
