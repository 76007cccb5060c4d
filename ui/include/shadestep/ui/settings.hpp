// What the window remembers across launches without S: the language, the
// presentation and clicker modes and the window's size, in a small settings file
// ($XDG_CONFIG_HOME/shadestep/settings.json, else ~/.config/shadestep/settings.json), written
// atomically when one of them changes and at exit. On the first launch (no file) the language
// follows the system's locale. A state file (--state) and the command line override them.
// No window code and no environment reads here: the host passes the variables' values in.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/lesson.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace shadestep::ui {

inline constexpr int kMinWindowWidth = 320, kMinWindowHeight = 240, kMaxWindowSide = 8192;  // as --size

struct Settings {
    Language lang = Language::pt;  // E
    bool presentation = false;     // P
    bool clicker = false;          // clicker mode (--clicker, the key table's switch)
    int window_width = 0;          // the window's last windowed size; 0: none remembered
    int window_height = 0;
    bool operator==(const Settings&) const = default;
};

// The settings file for these environment values (nullptr or "" = unset): XDG_CONFIG_HOME (an
// absolute path, as the XDG spec wants) / shadestep/settings.json, else HOME/.config/...;
// "" when neither is usable.
std::filesystem::path settings_path(const char* xdg_config_home, const char* home);

// The first launch's language from the locale variables, in POSIX's order (the first of LC_ALL,
// LC_MESSAGES, LANG that is set and not empty): pt when it starts with "pt" (pt_BR.UTF-8,
// pt_PT, pt), else en (C.UTF-8, en_US, de_DE...; none set).
Language language_of_locale(const char* lc_all, const char* lc_messages, const char* lang);

// The defaults a first launch starts from: Settings{} in the locale's language.
Settings first_launch_settings(Language locale_language);

nlohmann::json settings_to_json(const Settings& s);
// Over `defaults`, what the object names: {"shadestep_settings": 1, "lang": "pt"|"en",
// "presentation": bool, "clicker": bool, "window": {"width": W, "height": H}} (every key but the
// first optional; others ignored). A wrong type or value is an InputError at its pointer.
Result<Settings> settings_from_json(const nlohmann::json& j, const std::string& file, const Settings& defaults);

// The file's settings over `defaults`; no file (a first launch): nullopt. A file that does not
// load (not JSON, a wrong value, a folder) is its reader's one-line InputError.
Result<std::optional<Settings>> load_settings_file(const std::filesystem::path& path, const Settings& defaults);
// Written atomically, its folder made first.
Result<bool> save_settings_file(const std::filesystem::path& path, const Settings& s);

}  // namespace shadestep::ui
