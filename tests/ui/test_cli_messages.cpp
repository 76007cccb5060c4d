// The command line says what a wrong file is: `shadestep --help` lists every
// subcommand, `view` included; a folder, an OBJ mesh or a lesson where a scene is expected is
// one line saying what it is and what to give instead (core's load_scene, shared by render,
// trace, compare and figure), exit 2.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace shadestep {
namespace {

const cli_runner::Scratch kScratch("cli-messages");

TEST(CliMessages, HelpListsEverySubcommandViewIncluded) {
    const cli_runner::Run r = cli_runner::run_cli({"--help"}, kScratch.root());
    ASSERT_EQ(r.code, 0) << r.err;
    const std::size_t list = r.out.find("Subcommands:");
    ASSERT_NE(list, std::string::npos) << r.out;
    for (const char* cmd : {"view", "render", "trace", "compare", "export", "figure", "exercise"})
        EXPECT_NE(r.out.find(std::string("\n  ") + cmd + " ", list), std::string::npos) << cmd << " is not listed:\n" << r.out;
}

TEST(CliMessages, AFolderAnObjOrALessonWhereASceneIsExpectedSaysWhatItIsAndWhatToGive) {
    const std::filesystem::path lessons = SHADESTEP_LESSONS, data = SHADESTEP_TEST_DATA;
    const std::string png = kScratch.fresh("out.png").string();
    struct Case {
        std::vector<std::string> args;
        std::string line;
    };
    const std::string lesson = (lessons / "06-gouraud-scanline.json").string();
    const std::string obj = (data / "quad_tri.obj").string();
    const Case cases[] = {
        {{"render", lessons.string() + "/", "-o", png}, lessons.string() + "/: is a folder, not a file; give a scene file (.json)"},
        {{"render", obj, "-o", png},
         obj + ": is an OBJ mesh, not a scene file; a scene file (.json) names it as its mesh (\"mesh\": {\"type\": \"obj\", \"path\": \"quad_tri.obj\"})"},
        {{"render", lesson, "-o", png},
         lesson + ": is a lesson, not a scene file; give its scene, " + (lessons / "scenes" / "deck-triangle.json").string() +
             ", or open the lesson with `shadestep view " + lesson + "`"},
        {{"trace", lesson, "--pixel", "8,4"},
         lesson + ": is a lesson, not a scene file; give its scene, " + (lessons / "scenes" / "deck-triangle.json").string() +
             ", or open the lesson with `shadestep view " + lesson + "`"},
    };
    for (const Case& c : cases) {
        const cli_runner::Run r = cli_runner::run_cli(c.args, kScratch.root());
        EXPECT_EQ(r.code, 2) << cli_runner::command_line("shadestep", c.args) << "\n" << r.err;
        EXPECT_EQ(r.err, "shadestep: " + c.line + "\n") << cli_runner::command_line("shadestep", c.args);
        EXPECT_FALSE(std::filesystem::exists(png));
    }
}

// Launched without a terminal (the desktop entry: `shadestep view --error-window %f`, stdin
// and stdout not a TTY), a start-up error is a window titled "shadestep: error" with the message
// and OK; OK ends the app with exit 2, the line on stderr as before.
TEST(ErrorWindow, AStartUpErrorFromTheDesktopEntryIsAWindow) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    if (!cli_runner::on_path("xdotool")) GTEST_SKIP() << "xdotool is not installed (apt-get install xdotool): no real X events";
    const std::filesystem::path out = kScratch.fresh_dir("error-window");
    const cli_runner::Run r = cli_runner::run_installed(
        "xvfb-run", {"-a", "-s", "-screen 0 1280x800x24", "bash", SHADESTEP_ERROR_WINDOW_SESSION, SHADESTEP_VIEW, out.string()},
        kScratch.root(), {{"LC_ALL", std::nullopt}, {"LC_MESSAGES", "en_US.UTF-8"}});
    const std::string log = cli_runner::slurp(out / "log.txt"), err = cli_runner::slurp(out / "stderr.txt");
    ASSERT_EQ(r.code, 0) << r.out << r.err << log;
    EXPECT_NE(log.find("title: shadestep: error\n"), std::string::npos) << log;
    EXPECT_NE(log.find("alive with the window open"), std::string::npos) << log;
    EXPECT_NE(log.find("exit 2"), std::string::npos) << log;
    EXPECT_EQ(err.rfind("shadestep-view: " + (out / "no-such-lesson.json").string() + ": ", 0), 0u) << err;
}

TEST(CliMessages, TheDesktopEntryAsksForTheErrorWindow) {
    const std::string entry = cli_runner::slurp(std::filesystem::path(SHADESTEP_LESSONS).parent_path() / "packaging" / "shadestep.desktop");
    EXPECT_NE(entry.find("\nExec=shadestep view --error-window %f\n"), std::string::npos) << entry;
    EXPECT_NE(entry.find("\nTerminal=false\n"), std::string::npos) << entry;
}

}  // namespace
}  // namespace shadestep
