// Remembered settings: ui/settings.hpp's path, locale, reading and writing
// (headless), and the window remembering its language, modes and size across launches (Xvfb).
//
// Every test of this binary starts on a first launch: XDG_CONFIG_HOME points at a fresh scratch
// folder and the locale asks for Portuguese (the window's language before settings existed), so
// no test reads the settings another test (or the user's own ~/.config) left behind.
#include "cli_runner.hpp"
#include "png.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/settings.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace shadestep::ui {
namespace {

const cli_runner::Scratch kScratch("settings");

// Before each test of the binary: a first launch in Portuguese for every window it starts.
class FirstLaunchForEveryTest : public ::testing::EmptyTestEventListener {
    void OnTestStart(const ::testing::TestInfo&) override {
        const std::filesystem::path config = kScratch.fresh_dir("config");
        ::setenv("XDG_CONFIG_HOME", config.c_str(), 1);
        ::unsetenv("LC_ALL");
        ::setenv("LC_MESSAGES", "pt_BR.UTF-8", 1);
    }
};
const bool kFirstLaunchRegistered = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new FirstLaunchForEveryTest);
    return true;
}();

std::filesystem::path the_settings_file() { return settings_path(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME")); }

TEST(Settings, TheFileIsInXdgConfigHomeElseInHomesConfig) {
    EXPECT_EQ(settings_path("/x/cfg", "/home/ana"), std::filesystem::path("/x/cfg/shadestep/settings.json"));
    EXPECT_EQ(settings_path(nullptr, "/home/ana"), std::filesystem::path("/home/ana/.config/shadestep/settings.json"));
    EXPECT_EQ(settings_path("", "/home/ana"), std::filesystem::path("/home/ana/.config/shadestep/settings.json"));
    EXPECT_EQ(settings_path("relative/cfg", "/home/ana"), std::filesystem::path("/home/ana/.config/shadestep/settings.json"))
        << "the XDG spec ignores a relative XDG_CONFIG_HOME";
    EXPECT_EQ(settings_path(nullptr, nullptr), std::filesystem::path());
}

TEST(Settings, TheFirstLaunchsLanguageFollowsTheLocale) {
    EXPECT_EQ(language_of_locale(nullptr, nullptr, "pt_BR.UTF-8"), Language::pt);
    EXPECT_EQ(language_of_locale(nullptr, nullptr, "pt_PT"), Language::pt);
    EXPECT_EQ(language_of_locale(nullptr, nullptr, "C.UTF-8"), Language::en);
    EXPECT_EQ(language_of_locale(nullptr, nullptr, "en_US.UTF-8"), Language::en);
    EXPECT_EQ(language_of_locale(nullptr, nullptr, nullptr), Language::en);
    // POSIX's order: LC_ALL, then LC_MESSAGES, then LANG; an empty one does not count.
    EXPECT_EQ(language_of_locale("en_GB.UTF-8", "pt_BR.UTF-8", "pt_BR.UTF-8"), Language::en);
    EXPECT_EQ(language_of_locale("", "pt_BR.UTF-8", "en_US.UTF-8"), Language::pt);
    EXPECT_EQ(language_of_locale(nullptr, "de_DE.UTF-8", "pt_BR.UTF-8"), Language::en);
    EXPECT_EQ(first_launch_settings(Language::en), (Settings{Language::en, false, false, 0, 0}));
}

TEST(Settings, WrittenAtomicallyAndReadBack) {
    const std::filesystem::path dir = kScratch.fresh_dir("write");
    const std::filesystem::path file = dir / "new" / "shadestep" / "settings.json";  // the folders are made
    const Settings s{Language::en, true, true, 1024, 700};
    ASSERT_TRUE(save_settings_file(file, s).ok());
    EXPECT_EQ(nlohmann::json::parse(cli_runner::slurp(file)),
              nlohmann::json::parse(R"({"shadestep_settings": 1, "lang": "en", "presentation": true, "clicker": true,
                                        "window": {"width": 1024, "height": 700}})"));
    std::size_t others = 0;
    for (const auto& e : std::filesystem::directory_iterator(file.parent_path())) others += e.path() != file;
    EXPECT_EQ(others, 0u) << "a temporary file was left beside it";
    const Result<std::optional<Settings>> back = load_settings_file(file, Settings{});
    ASSERT_TRUE(back.ok()) << back.error().message();
    ASSERT_TRUE(back->has_value());
    EXPECT_EQ(**back, s);
    // Keys left out keep the defaults given.
    cli_runner::write_file(file, R"({"shadestep_settings": 1, "clicker": true})");
    const Settings defaults{Language::en, false, false, 0, 0};
    EXPECT_EQ(**load_settings_file(file, defaults), (Settings{Language::en, false, true, 0, 0}));
}

TEST(Settings, NoFileIsAFirstLaunch) {
    const Result<std::optional<Settings>> r = load_settings_file(kScratch.fresh("none/settings.json"), Settings{});
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r->has_value());
}

TEST(Settings, ABadFileIsOneLineThatNamesItAndThePlace) {
    const std::filesystem::path dir = kScratch.fresh_dir("bad");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"{\"shadestep_settings\": 1,", "bad-syntax.json:1:"},
        {"[1, 2]", "bad-array.json: not a settings file: the file holds a JSON array, not an object"},
        {"{\"lang\": \"en\"}", "bad-no-version.json:/shadestep_settings: missing: not a shadestep settings file"},
        {"{\"shadestep_settings\": 1, \"lang\": \"fr\"}", "bad-lang.json:/lang: expected \"pt\" or \"en\""},
        {"{\"shadestep_settings\": 1, \"presentation\": 1}", "bad-presentation.json:/presentation: expected true or false"},
        {"{\"shadestep_settings\": 1, \"window\": {\"width\": 100, \"height\": 600}}",
         "bad-width.json:/window/width: expected a whole number of pixels from 320 to 8192"},
        {"{\"shadestep_settings\": 1, \"window\": {\"width\": 800, \"height\": 1e309}}", "bad-huge.json:/window/height: expected a finite number, got 1e309 (beyond the range of a double)"},
    };
    const char* names[] = {"bad-syntax.json", "bad-array.json", "bad-no-version.json", "bad-lang.json",
                           "bad-presentation.json", "bad-width.json", "bad-huge.json"};
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::filesystem::path f = dir / names[i];
        cli_runner::write_file(f, cases[i].first);
        const Result<std::optional<Settings>> r = load_settings_file(f, Settings{});
        ASSERT_FALSE(r.ok()) << names[i];
        const std::string m = r.error().message();
        EXPECT_EQ(m.rfind((dir / cases[i].second).string(), 0), 0u) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    // A folder where the file should be.
    const std::filesystem::path folder = kScratch.fresh_dir("folder/settings.json");
    const Result<std::optional<Settings>> r = load_settings_file(folder, Settings{});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message(), folder.string() + ": is a folder, not a file; give a settings file (.json)");
}

// --- The window --------------------------------------------------------------------------------

struct Launch {
    int status = 0;
    std::string out;
};
Launch launch(const std::vector<std::string>& view_args, const std::string& screen = "1280x800x24",
              const std::vector<cli_runner::EnvChange>& env = {}) {
    std::vector<std::string> args = {"-a", "-s", "-screen 0 " + screen, SHADESTEP_VIEW};
    args.insert(args.end(), view_args.begin(), view_args.end());
    const cli_runner::Run r = cli_runner::run_installed("xvfb-run", args, kScratch.root(), env);
    return {r.code, r.out + r.err};
}

nlohmann::json settings_json() {
    const std::string text = cli_runner::slurp(the_settings_file());
    return text.empty() ? nlohmann::json() : nlohmann::json::parse(text);
}

TEST(SettingsWindow, TheLanguageSwitchedWithEAndTheWindowsSizeAreTheNextLaunchs) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const std::string scene = (std::filesystem::path(SHADESTEP_LESSONS) / "scenes" / "deck-triangle.json").string();
    const std::filesystem::path shot = kScratch.fresh("shot.png"), state = kScratch.fresh("state.json");
    // First launch (the locale says pt): E switches to English; the window is 900x600.
    Launch l = launch({scene, "--keys", "E", "--frames", "6", "--size", "900x600", "--screenshot", shot.string()});
    ASSERT_EQ(l.status, 0) << l.out;
    const nlohmann::json after_e = settings_json();
    ASSERT_TRUE(after_e.is_object()) << "no settings file at " << the_settings_file() << "\n" << l.out;
    EXPECT_EQ(after_e.at("lang"), "en");
    EXPECT_EQ(after_e.at("window"), nlohmann::json::parse(R"({"width": 900, "height": 600})"));
    // Relaunched without S and without --size: English and 900x600; S saves a state that says so.
    l = launch({scene, "--state", state.string(), "--keys", "S", "--frames", "6", "--screenshot", shot.string()});
    ASSERT_EQ(l.status, 0) << l.out;
    EXPECT_EQ(nlohmann::json::parse(cli_runner::slurp(state)).at("lang"), "en") << l.out;
    Result<Framebuffer> img = io::read_png(shot);
    ASSERT_TRUE(img.ok());
    EXPECT_EQ(std::make_pair(img->width, img->height), std::make_pair(900, 600));
    // E again: Portuguese is remembered as soon as it changes.
    l = launch({scene, "--keys", "E", "--frames", "6", "--screenshot", shot.string()});
    ASSERT_EQ(l.status, 0) << l.out;
    EXPECT_EQ(settings_json().at("lang"), "pt");
}

TEST(SettingsWindow, PresentationModeIsRemembered) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const std::string scene = (std::filesystem::path(SHADESTEP_LESSONS) / "scenes" / "deck-triangle.json").string();
    const std::filesystem::path shot = kScratch.fresh("shot.png"), state = kScratch.fresh("state.json");
    Launch l = launch({scene, "--keys", "P", "--frames", "6", "--screenshot", shot.string()});
    ASSERT_EQ(l.status, 0) << l.out;
    EXPECT_EQ(settings_json().at("presentation"), true) << l.out;
    l = launch({scene, "--state", state.string(), "--keys", "S", "--frames", "6", "--screenshot", shot.string()});
    ASSERT_EQ(l.status, 0) << l.out;
    const nlohmann::json st = nlohmann::json::parse(cli_runner::slurp(state));
    EXPECT_EQ(st.at("presentation"), true) << l.out;
    EXPECT_GE(st.at("scale").get<double>(), 2.0) << "presentation's text size, as P gives it";
}

TEST(SettingsWindow, TheFirstLaunchFollowsTheLocaleAndFitsTheScreen) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const std::string scene = (std::filesystem::path(SHADESTEP_LESSONS) / "scenes" / "deck-triangle.json").string();
    const std::filesystem::path shot = kScratch.fresh("shot.png");
    // An English system (LANG=C.UTF-8, no LC_MESSAGES) on a 1024x768 projector: the default
    // 1280x800 window would not fit its work area.
    const Launch l = launch({scene, "--frames", "3", "--screenshot", shot.string()}, "1024x768x24",
                            {{"LC_MESSAGES", std::nullopt}, {"LANG", "C.UTF-8"}});
    ASSERT_EQ(l.status, 0) << l.out;
    Result<Framebuffer> img = io::read_png(shot);
    ASSERT_TRUE(img.ok());
    EXPECT_EQ(std::make_pair(img->width, img->height), std::make_pair(1024, 768));
    const nlohmann::json s = settings_json();
    ASSERT_TRUE(s.is_object()) << l.out;
    EXPECT_EQ(s.at("lang"), "en");
    EXPECT_EQ(s.at("window"), nlohmann::json::parse(R"({"width": 1024, "height": 768})"));
}

TEST(SettingsWindow, ABadSettingsFileIsOneLineAndTheDefaults) {
    if (!cli_runner::on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth): no real-window test";
    const std::string scene = (std::filesystem::path(SHADESTEP_LESSONS) / "scenes" / "deck-triangle.json").string();
    const std::filesystem::path shot = kScratch.fresh("shot.png"), state = kScratch.fresh("state.json");
    std::filesystem::create_directories(the_settings_file().parent_path());
    cli_runner::write_file(the_settings_file(), "{\"shadestep_settings\": 1, \"lang\": 7}");
    const Launch l = launch({scene, "--state", state.string(), "--keys", "S", "--frames", "6", "--screenshot", shot.string()});
    ASSERT_EQ(l.status, 0) << l.out;
    const std::string line = "shadestep-view: " + the_settings_file().string() + ":/lang: expected \"pt\" or \"en\"; using the default settings\n";
    EXPECT_NE(l.out.find(line), std::string::npos) << l.out;
    EXPECT_EQ(nlohmann::json::parse(cli_runner::slurp(state)).at("lang"), "pt") << "the locale's language (LC_MESSAGES=pt_BR)";
    EXPECT_EQ(settings_json().at("lang"), "pt") << "rewritten at exit";
}

}  // namespace
}  // namespace shadestep::ui
