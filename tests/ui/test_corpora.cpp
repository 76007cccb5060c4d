// No bad file can abort the window: every file of the fuzzers' corpora (their
// regressions and seed folders, tests/fuzz/CMakeLists.txt) and of the hardening tests' bad
// inputs (tests/data: scenes/bad, bad_lessons, bad_obj) opened through each of the window's open
// paths, headless: ui::Session::open (a scene), LessonPlayer::open (a lesson), ui::load_state_file
// (--state) and ui::load_settings_file (the remembered settings). Whatever a file is, each path
// either opens it or refuses it with one line that starts with the file's path (a scene whose
// OBJ mesh is bad: the mesh's path, beside it); no exception escapes.
#include "headless_suite.hpp"
#include "test_util.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/settings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

namespace fs = std::filesystem;

struct Tally {
    std::size_t opened = 0, refused = 0;
};

// One open path on one file: opened, or refused with one line starting with the file's path.
void check_path(const char* what, const fs::path& file, Tally* tally, const std::function<Result<bool>()>& open) {
    try {
        const Result<bool> r = open();
        if (r) {
            ++tally->opened;
            return;
        }
        ++tally->refused;
        const std::string m = r.error().message();
        // Its path, or (a scene naming a bad OBJ mesh) the path of the file it names beside it.
        const bool names_it = m.rfind(file.string(), 0) == 0 || m.rfind(file.parent_path().string() + "/", 0) == 0;
        EXPECT_TRUE(names_it) << what << " of " << file << ": the message does not start with the path: " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << what << " of " << file << ": more than one line: " << m;
        EXPECT_GT(m.size(), file.string().size() + 2) << what << " of " << file << ": no reason given";
    } catch (const std::exception& e) {
        ADD_FAILURE() << what << " of " << file << " threw " << e.what();
    } catch (...) {
        ADD_FAILURE() << what << " of " << file << " threw something that is not a std::exception";
    }
}

TEST(Corpora, EveryFuzzAndHardeningInputOpensOrIsOneLineNamingIt) {
    const std::vector<fs::path> files = testing::input_corpus();
    ASSERT_GT(files.size(), 40u) << "the corpora moved?";
    Tally scene, lesson, state, settings;
    for (const fs::path& f : files) {
        check_path("Session::open", f, &scene, [&] {
            Session session({}, SessionThreading::on_poll);  // no worker: the open's reading is what is tested
            return session.open(f);
        });
        check_path("LessonPlayer::open", f, &lesson, [&] {
            Session session({}, SessionThreading::on_poll);
            LessonPlayer player;
            ViewState view;
            return player.open(f, 0, session, &view);
        });
        check_path("load_state_file", f, &state, [&]() -> Result<bool> {
            ViewState view;
            Result<LoadedState> s = load_state_file(f, &view, SceneControls{});
            if (!s) return s.error();
            return true;
        });
        check_path("load_settings_file", f, &settings, [&]() -> Result<bool> {
            Result<std::optional<Settings>> s = load_settings_file(f, Settings{});
            if (!s) return s.error();
            return true;
        });
    }
    // Most of the corpora are bad for each reader; the good ones open.
    EXPECT_GT(scene.refused, 30u);
    EXPECT_GT(scene.opened, 5u);
    EXPECT_GT(lesson.refused, 30u);
    EXPECT_GT(state.refused, 30u);
    EXPECT_GT(state.opened, 2u) << "the state seeds";
    EXPECT_GT(settings.opened, 1u) << "the settings seeds";
    std::printf("%zu files: scene %zu opened / %zu refused, lesson %zu / %zu, state %zu / %zu, settings %zu / %zu\n", files.size(),
                scene.opened, scene.refused, lesson.opened, lesson.refused, state.opened, state.refused, settings.opened,
                settings.refused);
}

}  // namespace
}  // namespace shadestep::ui
