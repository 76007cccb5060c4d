// The exercise in the lesson panel, headless: right, wrong (the swapped weights named)
// and malformed answers typed into the answer field character by character and confirmed with
// Enter, in both languages and with both decimal separators; the verdict read back from the
// screen; the solved exercise kept in the state file and read back; the stepping keys untouched
// while the field has the keyboard.
#include "png.hpp"
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/exercise_panel.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/workspace.hpp"
#include "glfw_keys.hpp"  // GLFW's key codes and the page's key table (nothing of GLFW is linked)
#include "headless_suite.hpp"
#include "shadestep/ui/input_queue.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

namespace shadestep::ui {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 1280, kH = 800;

class ExercisePanelHeadless : public testing::HeadlessSuite<1920, 1080> {
protected:
    std::string frames(Session& session, AppState& state, WorkspaceCache& cache, LessonPlayer& player, int n = 1) {
        HeadlessSuite::frames(session, state, cache, n, &player, kW, kH);
        return drawn_text();
    }
    // Types `text` into the answer field and presses Enter, as a student at the keyboard.
    // With `key`, the keyboard reaches the field as a student's does: X (Key::answer_field).
    std::string type_answer(Session& session, AppState& state, WorkspaceCache& cache, LessonPlayer& player, const std::string& text,
                            bool key = false) {
        enum { kEnter = 7, kBackspace = 8 };
        ImGui::SetCurrentContext(ui_->imgui());
        ImGuiIO& io = ImGui::GetIO();
        io.KeyMap[ImGuiKey_Enter] = kEnter;
        io.KeyMap[ImGuiKey_Backspace] = kBackspace;
        if (key) keys_.push_back(Key::answer_field);
        else player.exercise.focus_input = true;
        frames(session, state, cache, player, 1);
        // Clear what the field holds (Backspace, as a student would).
        for (int i = 0; i < 40; ++i) {
            ImGui::SetCurrentContext(ui_->imgui());
            io.KeysDown[kBackspace] = true;
            frames(session, state, cache, player, 1);
            ImGui::SetCurrentContext(ui_->imgui());
            io.KeysDown[kBackspace] = false;
            frames(session, state, cache, player, 1);
            if (player.exercise.input[0] == '\0') break;
        }
        for (const char c : text) {
            ImGui::SetCurrentContext(ui_->imgui());
            io.AddInputCharacter(static_cast<unsigned char>(c));
            frames(session, state, cache, player, 1);
        }
        EXPECT_EQ(std::string(player.exercise.input.data()), text);
        ImGui::SetCurrentContext(ui_->imgui());
        io.KeysDown[kEnter] = true;
        frames(session, state, cache, player, 1);
        ImGui::SetCurrentContext(ui_->imgui());
        io.KeysDown[kEnter] = false;
        const std::string log = frames(session, state, cache, player, 1);
        ImGui::SetCurrentContext(ui_->imgui());
        io.KeyMap[ImGuiKey_Enter] = io.KeyMap[ImGuiKey_Backspace] = -1;
        return log;
    }
};

std::string no_spaces(const std::string& s) {
    std::string out;
    for (char c : s)
        if (c != ' ') out += c;
    return out;
}

std::string printed(double v, int decimals, char mark) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    std::replace(s.begin(), s.end(), '.', mark);
    return s;
}

TEST_F(ExercisePanelHeadless, RightWrongAndMalformedAnswersTypedInBothLanguages) {
    Session session;
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    const fs::path file = fs::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json";
    // Step 2, "The formula for Ip": the exercise ip-red.
    Result<bool> opened = player.open(file, 1, session, &state.view);
    ASSERT_TRUE(opened.ok()) << opened.error().message();
    session.wait_idle();
    frames(session, state, cache, player, 2);
    ASSERT_TRUE(player.exercise.instance.has_value()) << player.exercise.error;
    const ExerciseInstance ex = *player.exercise.instance;
    EXPECT_EQ(ex.key, "06-gouraud-scanline.json#ip-red");
    const std::size_t step = state.view.step;

    for (const Language lang : {Language::pt, Language::en}) {
        state.view.lang = lang;
        frames(session, state, cache, player, 2);
        ASSERT_TRUE(player.exercise.instance.has_value());
        const ExerciseInstance& now = *player.exercise.instance;
        EXPECT_EQ(now.expected, ex.expected) << "the language changes the words, not the value";
        const bool pt = lang == Language::pt;
        // The prompt is on screen.
        const std::string screen = frames(session, state, cache, player, 1);
        EXPECT_NE(screen.find(no_spaces(now.prompt.substr(0, 20))), std::string::npos) << now.prompt;

        // Malformed.
        std::string log = type_answer(session, state, cache, player, "0,4,6");
        ASSERT_TRUE(player.exercise.last.has_value());
        EXPECT_EQ(player.exercise.last->verdict, Verdict::malformed);
        EXPECT_NE(log.find(pt ? "Nãoéumnúmero" : "Thatisnotanumber"), std::string::npos);

        // Wrong, with the weights swapped: the step is named.
        const auto swapped = std::find_if(now.mistakes.begin(), now.mistakes.end(),
                                          [](const auto& m) { return m.first == ExerciseMistake::swapped_weights; });
        ASSERT_NE(swapped, now.mistakes.end());
        log = type_answer(session, state, cache, player, printed(swapped->second, 3, pt ? ',' : '.'));
        EXPECT_EQ(player.exercise.last->verdict, Verdict::wrong);
        EXPECT_EQ(player.exercise.last->mistake, ExerciseMistake::swapped_weights);
        EXPECT_NE(log.find(pt ? "Ospesosestãotrocados" : "Theweightsareswapped"), std::string::npos);

        // Wrong, plainly.
        type_answer(session, state, cache, player, printed(now.expected + 0.05, 3, '.'));
        EXPECT_EQ(player.exercise.last->verdict, Verdict::wrong);
        EXPECT_EQ(player.exercise.last->mistake, ExerciseMistake::none);

        // Right, with the other language's separator too.
        for (const char mark : {',', '.'}) {
            log = type_answer(session, state, cache, player, printed(now.expected, 3, mark));
            EXPECT_EQ(player.exercise.last->verdict, Verdict::right) << mark;
            EXPECT_NE(log.find(pt ? "Certo" : "Right"), std::string::npos);
        }
        // A picture of the panel with its verdict and every hint open, to look at.
        player.exercise.hints_shown = now.hints.size();
        const Framebuffer shot = HeadlessSuite::frames(session, state, cache, 2, &player, kW, kH);
        EXPECT_TRUE(io::write_png(testing::out_dir() / (pt ? "exercise-panel-pt.png" : "exercise-panel-en.png"), shot).ok());
    }
    EXPECT_EQ(state.view.step, step) << "Enter and Backspace in the field do not move the lesson";
    EXPECT_EQ(player.step(), 1u);
    EXPECT_TRUE(state.view.solved_exercises.count("06-gouraud-scanline.json#ip-red"));

    // The progress is in the state file and comes back.
    const nlohmann::json saved = state_to_json(state.view, {}, session.controls());
    AppState restored;
    Result<LoadedState> loaded = state_from_json(saved, "state.json", &restored.view, session.controls());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    EXPECT_EQ(restored.view.solved_exercises, state.view.solved_exercises);
    EXPECT_EQ(restored.view.exercise_seed, state.view.exercise_seed);
}

TEST_F(ExercisePanelHeadless, ASeedGivesItsOwnNumbersAndIsSaved) {
    Session session;
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    Result<bool> opened = player.open(fs::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json", 1, session, &state.view);
    ASSERT_TRUE(opened.ok()) << opened.error().message();
    session.wait_idle();
    frames(session, state, cache, player, 2);
    ASSERT_TRUE(player.exercise.instance.has_value());
    const Focus own = player.exercise.instance->focus;
    // A seed whose variant is another pixel (seeds hash with the id).
    std::uint64_t seed = 1;
    while (exercise_variant(*player.lesson(), 1, seed) == 0) ++seed;
    state.view.exercise_seed = seed;
    frames(session, state, cache, player, 2);
    ASSERT_TRUE(player.exercise.instance.has_value()) << player.exercise.error;
    const ExerciseInstance& ex = *player.exercise.instance;
    EXPECT_EQ(ex.seed, seed);
    EXPECT_TRUE(ex.focus.x != own.x || ex.focus.y != own.y);
    // The value is the core's at that pixel (the same as building it without the window).
    Result<ExerciseInstance> core = make_exercise(*player.lesson(), 1, seed, state.view.lang);
    ASSERT_TRUE(core.ok()) << core.error().message();
    EXPECT_EQ(ex.expected, core->expected);
    EXPECT_EQ(ex.prompt, core->prompt);
    // Saved with the state.
    AppState restored;
    ASSERT_TRUE(state_from_json(state_to_json(state.view, {}, session.controls()), "s.json", &restored.view, session.controls()).ok());
    EXPECT_EQ(restored.view.exercise_seed, seed);
}

// A key puts the keyboard in the answer field (X; Tab's widget mode was the only
// way); Return checks and keeps the field; Esc gives the keys back to stepping.
TEST_F(ExercisePanelHeadless, XFocusesTheAnswerFieldReturnChecksEscGivesTheKeysBack) {
    Session session;
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    Result<bool> opened = player.open(fs::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json", 1, session, &state.view);
    ASSERT_TRUE(opened.ok()) << opened.error().message();
    session.wait_idle();
    frames(session, state, cache, player, 2);
    ASSERT_TRUE(player.exercise.instance.has_value()) << player.exercise.error;
    auto field_has_keyboard = [&] {
        ImGui::SetCurrentContext(ui_->imgui());
        return ImGui::GetActiveID() != 0 && ImGui::GetIO().WantTextInput;
    };
    EXPECT_FALSE(field_has_keyboard()) << "stepping is the default";
    for (const Language lang : {Language::pt, Language::en}) {
        state.view.lang = lang;
        frames(session, state, cache, player, 2);
        const ExerciseInstance now = *player.exercise.instance;
        const char mark = lang == Language::pt ? ',' : '.';
        // Malformed, wrong, right ("0,726" in pt, "0.726" in en), each reached with X.
        type_answer(session, state, cache, player, lang == Language::pt ? "0,7,2" : "0.7.2", true);
        EXPECT_EQ(player.exercise.last->verdict, Verdict::malformed);
        type_answer(session, state, cache, player, printed(now.expected + 0.05, 3, mark), true);
        EXPECT_EQ(player.exercise.last->verdict, Verdict::wrong);
        const std::string log = type_answer(session, state, cache, player, printed(now.expected, 3, mark), true);
        EXPECT_EQ(player.exercise.last->verdict, Verdict::right);
        EXPECT_NE(log.find(lang == Language::pt ? "Certo" : "Right"), std::string::npos);
        // Return kept the field: the next answer can be typed at once.
        frames(session, state, cache, player, 2);
        EXPECT_TRUE(field_has_keyboard()) << "Return checks and keeps the keyboard in the field";
        // Esc: back to stepping. No field has the keyboard, a character goes nowhere, Right steps.
        const std::string typed = player.exercise.input.data();
        keys_.push_back(Key::escape);
        frames(session, state, cache, player, 2);
        EXPECT_FALSE(field_has_keyboard());
        ImGui::SetCurrentContext(ui_->imgui());
        ImGui::GetIO().AddInputCharacter('7');
        frames(session, state, cache, player, 1);
        EXPECT_EQ(std::string(player.exercise.input.data()), typed);
        const std::size_t step = state.view.step;
        keys_.push_back(Key::right);
        frames(session, state, cache, player, 1);
        EXPECT_EQ(state.view.step, step + 1) << "Right is a stepping key again";
        keys_.push_back(Key::left);
        frames(session, state, cache, player, 1);
        EXPECT_EQ(state.view.step, step);
    }
    // Return then Esc before the next frame: the field does not take the keyboard back.
    type_answer(session, state, cache, player, "0", true);
    keys_.push_back(Key::escape);
    frames(session, state, cache, player, 2);
    EXPECT_FALSE(field_has_keyboard());
    // Tab's widget mode and back also leave the field.
    keys_ = {Key::answer_field};
    frames(session, state, cache, player, 3);  // the key, the focus, then ImGui's WantTextInput
    EXPECT_TRUE(field_has_keyboard());
    keys_ = {Key::keyboard_controls};
    frames(session, state, cache, player, 1);
    keys_ = {Key::keyboard_controls};
    frames(session, state, cache, player, 2);
    EXPECT_FALSE(field_has_keyboard());
    EXPECT_FALSE(state.modes.keyboard_controls);

    // A step without an exercise: X says so and nothing takes the keyboard.
    std::size_t plain = 0;
    while (plain < player.step_count() && player.lesson()->steps[plain].exercise) ++plain;
    ASSERT_LT(plain, player.step_count());
    ASSERT_TRUE(player.go_to(plain, session, &state.view));
    session.wait_idle();
    frames(session, state, cache, player, 2);
    state.message.clear();
    keys_ = {Key::answer_field};
    frames(session, state, cache, player, 2);
    EXPECT_EQ(state.message, tr(state.view.lang, Text::message_no_exercise));
    EXPECT_FALSE(field_has_keyboard());
    EXPECT_FALSE(state.modes.focus_answer);
}

// The page's keyboard (app/web/main.cpp's on_key / on_char): every key and character reaches
// ImGui through the InputQueue, between frames; a key pressed while no field has the keyboard
// (ImGui's WantTextInput as the last frame left it), without Ctrl, is the workspace's key too;
// Esc always is.
class PageKeyboard {
public:
    void key(int code, bool down) {
        queue_.key(code, down, app::glfw_modifier(code));
        if (code == GLFW_KEY_LEFT_CONTROL) ctrl_ = down;
        if (code == GLFW_KEY_ESCAPE && down) keys_->push_back(Key::escape);  // always the stepping's too
        ImGui::SetCurrentContext(imgui_);
        if (!down || ctrl_ || code == GLFW_KEY_LEFT_CONTROL || code == GLFW_KEY_ESCAPE || ImGui::GetIO().WantTextInput) return;
        if (const std::optional<Key> k = app::key_of_glfw(code)) keys_->push_back(*k);
    }
    void tap(int code) {
        key(code, true);
        key(code, false);
    }
    void type(const std::string& text) {
        for (const char c : text) queue_.character(static_cast<unsigned char>(c));
    }
    // Before a frame: its share of the events.
    void feed() {
        ImGui::SetCurrentContext(imgui_);
        queue_.feed(ImGui::GetIO());
    }
    bool empty() const { return queue_.empty(); }
    PageKeyboard(ImGuiContext* imgui, std::vector<Key>* keys) : imgui_(imgui), keys_(keys) {
        ImGui::SetCurrentContext(imgui_);
        ImGuiIO& io = ImGui::GetIO();
        io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
        io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
        io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
        io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
    }
    ~PageKeyboard() {
        ImGui::SetCurrentContext(imgui_);
        ImGuiIO& io = ImGui::GetIO();
        io.KeyMap[ImGuiKey_A] = io.KeyMap[ImGuiKey_Enter] = io.KeyMap[ImGuiKey_Backspace] = io.KeyMap[ImGuiKey_Escape] = -1;
        for (bool& down : io.KeysDown) down = false;
        io.KeyCtrl = false;
    }
    PageKeyboard(const PageKeyboard&) = delete;
    PageKeyboard& operator=(const PageKeyboard&) = delete;

private:
    InputQueue queue_;
    ImGuiContext* imgui_;
    std::vector<Key>* keys_;
    bool ctrl_ = false;
};

// A wrong answer, then Ctrl+A, the right one and Return: that Return gives the right answer's
// verdict (the field never lets go of the keyboard in between), however the keys fall between
// the frames: all within one frame (a loaded machine), or one, two or three frames each, right
// after the wrong answer's Return or some frames later.
TEST_F(ExercisePanelHeadless, CtrlAAndANewAnswerGiveTheNewAnswersVerdictAtTheFirstReturn) {
    Session session;
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    Result<bool> opened = player.open(fs::path(SHADESTEP_LESSONS) / "06-gouraud-scanline.json", 1, session, &state.view);
    ASSERT_TRUE(opened.ok()) << opened.error().message();
    session.wait_idle();
    frames(session, state, cache, player, 2);
    ASSERT_TRUE(player.exercise.instance.has_value()) << player.exercise.error;
    const double expected = player.exercise.instance->expected;
    const std::string wrong = printed(expected + 0.05, 3, ','), right = printed(expected, 3, ',');
    const std::size_t step = state.view.step, lesson_step = player.step();
    PageKeyboard kb(ui_->imgui(), &keys_);
    const auto frame = [&] {
        kb.feed();
        frames(session, state, cache, player, 1);
    };
    // Ctrl+A, `text` and Return as a student types them: each event followed by `per_event`
    // frames (0: all of them before the next frame), the last one (Return's release) by `after`.
    const auto answer = [&](const std::string& text, int per_event, int after) {
        std::vector<std::function<void()>> events = {[&] { kb.key(GLFW_KEY_LEFT_CONTROL, true); }, [&] { kb.key(GLFW_KEY_A, true); },
                                                     [&] { kb.key(GLFW_KEY_A, false); }, [&] { kb.key(GLFW_KEY_LEFT_CONTROL, false); }};
        for (const char c : text) events.push_back([&kb, c] { kb.type(std::string(1, c)); });
        events.push_back([&] { kb.key(GLFW_KEY_ENTER, true); });
        events.push_back([&] { kb.key(GLFW_KEY_ENTER, false); });
        for (std::size_t i = 0; i < events.size(); ++i) {
            events[i]();
            for (int k = 0; k < (i + 1 < events.size() ? per_event : after); ++k) frame();
        }
    };
    for (const int gap : {0, 1, 3}) {              // frames between the wrong answer's Return (its release) and Ctrl
        for (const int per_event : {0, 1, 2}) {
            SCOPED_TRACE("gap " + std::to_string(gap) + ", frames per event " + std::to_string(per_event));
            state.view.solved_exercises.clear();
            player.exercise.last.reset();
            keys_.push_back(Key::answer_field);
            frames(session, state, cache, player, 3);
            answer(wrong, 1, gap);
            ASSERT_TRUE(player.exercise.last.has_value());
            EXPECT_EQ(player.exercise.last->verdict, Verdict::wrong);
            answer(right, per_event, 0);
            for (int i = 0; i < 100 && !kb.empty(); ++i) frame();
            frame();
            EXPECT_EQ(std::string(player.exercise.input.data()), right);
            ASSERT_TRUE(player.exercise.last.has_value());
            EXPECT_EQ(player.exercise.last->verdict, Verdict::right);
            EXPECT_TRUE(state.view.solved_exercises.count("06-gouraud-scanline.json#ip-red"));
            EXPECT_EQ(state.view.step, step) << "no key of the answer stepped the recording";
            EXPECT_EQ(player.step(), lesson_step) << "no key of the answer stepped the lesson";
            if (player.step() != lesson_step) {  // the next case from the exercise again
                ASSERT_TRUE(player.go_to(lesson_step, session, &state.view));
                session.wait_idle();
                frames(session, state, cache, player, 2);
            }
            // Esc: the field lets go, and keeps what was typed.
            kb.tap(GLFW_KEY_ESCAPE);
            for (int k = 0; k < 3; ++k) frame();
            ImGui::SetCurrentContext(ui_->imgui());
            EXPECT_FALSE(ImGui::GetIO().WantTextInput);
            EXPECT_EQ(std::string(player.exercise.input.data()), right);
        }
    }
}

TEST(ExerciseKeys, XIsInTheKeyTableAndTheHelp) {
    EXPECT_EQ(parse_key_name("X"), Key::answer_field);
    EXPECT_EQ(parse_key_name("R"), Key::reveal_answer);
    for (const Language lang : {Language::pt, Language::en}) {
        bool listed = false;
        for (const KeyHelp& k : key_help(lang)) listed |= std::string(k.keys) == "X / R" && std::string(k.action) == tr(lang, Text::key_answer_field);
        EXPECT_TRUE(listed);
    }
    // Without a lesson there is no exercise: the status line says so, the panel stays as it is.
    AppState s;
    s.view.panels.lesson = false;
    handle_key(Key::answer_field, &s, nullptr);
    EXPECT_FALSE(s.modes.focus_answer);
    EXPECT_EQ(s.message, tr(s.view.lang, Text::message_no_exercise));
    // With one: the request, and the lesson panel shown; Esc and Tab cancel it.
    s.view.lesson = "lessons/06-gouraud-scanline.json";
    handle_key(Key::answer_field, &s, nullptr);
    EXPECT_TRUE(s.modes.focus_answer);
    EXPECT_TRUE(s.view.panels.lesson);
    EXPECT_FALSE(s.modes.release_answer);
    handle_key(Key::escape, &s, nullptr);
    EXPECT_FALSE(s.modes.focus_answer);
    EXPECT_TRUE(s.modes.release_answer);
    handle_key(Key::answer_field, &s, nullptr);
    EXPECT_FALSE(s.modes.release_answer);
    handle_key(Key::keyboard_controls, &s, nullptr);
    EXPECT_FALSE(s.modes.focus_answer);
    EXPECT_TRUE(s.modes.release_answer);
}

TEST(ExerciseState, BadProgressInAStateFileIsReportedAtItsPlace) {
    AppState s;
    nlohmann::json j = {{"shadestep_state", 1}, {"exercises", {{"solved", {"ok.json#a", 7}}}}};
    Result<LoadedState> r = state_from_json(j, "s.json", &s.view, SceneControls{});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "/exercises/solved/1");
}

}  // namespace
}  // namespace shadestep::ui
