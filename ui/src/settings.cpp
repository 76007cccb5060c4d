// The remembered settings (shadestep/ui/settings.hpp).
#include "shadestep/ui/settings.hpp"

#include "shadestep/atomic_file.hpp"
#include "shadestep/json_file.hpp"

#include <string_view>
#include <system_error>

namespace shadestep::ui {

using nlohmann::json;

namespace {

constexpr const char* kWhat = "settings file";

bool usable(const char* v) { return v != nullptr && *v != 0; }

}  // namespace

std::filesystem::path settings_path(const char* xdg_config_home, const char* home) {
    // The XDG Base Directory spec: a relative XDG_CONFIG_HOME is invalid and ignored.
    if (usable(xdg_config_home) && std::filesystem::path(xdg_config_home).is_absolute())
        return std::filesystem::path(xdg_config_home) / "shadestep" / "settings.json";
    if (usable(home)) return std::filesystem::path(home) / ".config" / "shadestep" / "settings.json";
    return {};
}

Language language_of_locale(const char* lc_all, const char* lc_messages, const char* lang) {
    for (const char* v : {lc_all, lc_messages, lang}) {
        if (!usable(v)) continue;
        return std::string_view(v).starts_with("pt") ? Language::pt : Language::en;
    }
    return Language::en;
}

Settings first_launch_settings(Language locale_language) {
    Settings s;
    s.lang = locale_language;
    return s;
}

json settings_to_json(const Settings& s) {
    json j = {{"shadestep_settings", 1},
              {"lang", s.lang == Language::pt ? "pt" : "en"},
              {"presentation", s.presentation},
              {"clicker", s.clicker}};
    if (s.window_width > 0 && s.window_height > 0) j["window"] = {{"width", s.window_width}, {"height", s.window_height}};
    return j;
}

Result<Settings> settings_from_json(const json& j, const std::string& file, const Settings& defaults) {
    Settings s = defaults;
    const auto bad = [&](std::string place, std::string reason) { return InputError{file, std::move(place), std::move(reason)}; };
    if (!j.is_object()) return bad("", "expected a JSON object");
    if (!j.contains("shadestep_settings")) return bad("/shadestep_settings", "missing: not a shadestep settings file");
    if (const json& v = j.at("shadestep_settings"); !v.is_number_integer() || v.get<long long>() != 1)
        return bad("/shadestep_settings", "expected 1 (the settings file's version)");
    if (j.contains("lang")) {
        const json& v = j.at("lang");
        if (v == "pt") s.lang = Language::pt;
        else if (v == "en") s.lang = Language::en;
        else return bad("/lang", "expected \"pt\" or \"en\"");
    }
    for (const auto& [name, into] : {std::pair<const char*, bool*>{"presentation", &s.presentation}, {"clicker", &s.clicker}}) {
        if (!j.contains(name)) continue;
        const json& v = j.at(name);
        if (!v.is_boolean()) return bad(std::string("/") + name, "expected true or false");
        *into = v.get<bool>();
    }
    if (j.contains("window")) {
        const json& w = j.at("window");
        if (!w.is_object()) return bad("/window", "expected an object {\"width\": W, \"height\": H}");
        int size[2] = {0, 0};
        const char* names[2] = {"width", "height"};
        const int least[2] = {kMinWindowWidth, kMinWindowHeight};
        for (int i = 0; i < 2; ++i) {
            const std::string place = std::string("/window/") + names[i];
            if (!w.contains(names[i])) return bad(place, "missing");
            const json& v = w.at(names[i]);
            if (!v.is_number_integer() || v.get<long long>() < least[i] || v.get<long long>() > kMaxWindowSide)
                return bad(place, "expected a whole number of pixels from " + std::to_string(least[i]) + " to " +
                                      std::to_string(kMaxWindowSide));
            size[i] = int(v.get<long long>());
        }
        s.window_width = size[0];
        s.window_height = size[1];
    }
    return s;
}

Result<std::optional<Settings>> load_settings_file(const std::filesystem::path& path, const Settings& defaults) {
    std::error_code ec;
    if (path.empty() || (!std::filesystem::exists(path, ec) && !ec)) return std::optional<Settings>();  // a first launch
    Result<json> j = read_json_object_file(path, kWhat);
    if (!j) return j.error();
    Result<Settings> s = settings_from_json(*j, path.string(), defaults);
    if (!s) return s.error();
    return std::optional<Settings>(*s);
}

Result<bool> save_settings_file(const std::filesystem::path& path, const Settings& s) {
    if (path.empty()) return reason_only("no settings file: neither XDG_CONFIG_HOME nor HOME is set");
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return InputError{path.parent_path().string(), "", "cannot create the settings folder: " + ec.message()};
    return io::write_file_atomic(path, settings_to_json(s).dump(2) + "\n");
}

}  // namespace shadestep::ui
