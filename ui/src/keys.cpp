#include "shadestep/ui/keys.hpp"

#include <algorithm>
#include <iterator>

namespace shadestep::ui {

namespace {

// The key table's order: stepping, playback, the tabs, the stage, presentation, the panels, the
// lesson, files and the window, then the keyboard's own keys.
constexpr KeyRow kKeys[] = {
    {Key::right, "Right", nullptr, Text::key_pixel},
    {Key::left, "Left", nullptr, Text::key_pixel},
    {Key::up, "Up", nullptr, Text::key_scanline},
    {Key::down, "Down", nullptr, Text::key_scanline},
    {Key::page_down, "PageDown", nullptr, Text::key_clickers, Text::key_clicker_steps},
    {Key::page_up, "PageUp", nullptr, Text::key_clickers, Text::key_clicker_steps},
    {Key::next_polygon, "N", nullptr, Text::key_polygon, Text::key_next_polygon_only},
    {Key::previous_polygon, "B", nullptr, Text::key_polygon, Text::key_blank},
    {Key::home, "Home", nullptr, Text::key_first_last},
    {Key::end, "End", nullptr, Text::key_first_last},
    {Key::space, "Space", nullptr, Text::key_play},
    {Key::faster, ".", nullptr, Text::key_speed, Text::key_blank},
    {Key::slower, "Comma", ",", Text::key_speed, Text::key_slower_only},  // "," would split a --keys list
    {Key::tab_step, "1", nullptr, Text::key_tabs},
    {Key::tab_compare, "2", nullptr, Text::key_tabs},
    {Key::tab_mach, "3", nullptr, Text::key_tabs},
    {Key::tab_maps, "4", nullptr, Text::key_tabs},
    {Key::grid, "G", nullptr, Text::key_grid},
    {Key::overlays, "O", nullptr, Text::key_overlays},
    {Key::fit, "F", nullptr, Text::key_stage_mode},
    {Key::zoom_in, "Plus", "+", Text::key_zoom},
    {Key::zoom_out, "Minus", "-", Text::key_zoom},
    {Key::select_vertex, "V", nullptr, Text::key_vertex},
    {Key::snap_vertex, "Z", nullptr, Text::key_vertex},
    {Key::reset_vertices, "0", nullptr, Text::key_vertex},
    {Key::presentation, "P", nullptr, Text::key_presentation},
    {Key::scale_up, "]", nullptr, Text::key_text_size},
    {Key::scale_down, "[", nullptr, Text::key_text_size},
    {Key::toggle_controls, "C", nullptr, Text::key_panels},
    {Key::toggle_inspector, "I", nullptr, Text::key_panels},
    {Key::toggle_toolbar, "T", nullptr, Text::key_panels},
    {Key::next_lesson_step, "Enter", nullptr, Text::key_lesson_step},
    {Key::previous_lesson_step, "Backspace", nullptr, Text::key_lesson_step},
    {Key::answers, "A", nullptr, Text::key_answers},
    {Key::answer_field, "X", nullptr, Text::key_answer_field},
    {Key::reveal_answer, "R", nullptr, Text::key_answer_field},
    {Key::next_lesson, "L", nullptr, Text::key_lesson},
    {Key::previous_lesson, "K", nullptr, Text::key_lesson},
    {Key::language, "E", nullptr, Text::key_language},
    {Key::toggle_lesson, "H", nullptr, Text::key_lesson_panel},
    {Key::save_state, "S", nullptr, Text::key_save},
    {Key::fullscreen, "F11", nullptr, Text::key_fullscreen},
    {Key::screenshot, "F12", nullptr, Text::key_screenshot},
    {Key::scroll_down, "J", nullptr, Text::key_scroll},
    {Key::scroll_up, "U", nullptr, Text::key_scroll},
    {Key::lesson_page_down, "D", nullptr, Text::key_lesson_page},
    {Key::lesson_page_up, "W", nullptr, Text::key_lesson_page},
    {Key::keyboard_controls, "Tab", nullptr, Text::key_keyboard},
    {Key::escape, "Esc", nullptr, Text::key_escape},
    {Key::help, "?", "? / F1", Text::key_help_table},
};
static_assert(std::size(kKeys) == std::size_t(Key::count), "every Key has its row in kKeys");

}  // namespace

std::span<const KeyRow> key_table() { return kKeys; }

std::optional<Key> parse_key_name(std::string_view name) {
    for (const KeyRow& k : kKeys) {
        if (name == k.name) return k.key;
    }
    return std::nullopt;
}

Result<std::vector<Key>> parse_key_list(std::string_view list) {
    std::vector<Key> keys;
    std::size_t start = 0;
    while (start <= list.size()) {
        std::size_t end = list.find(',', start);
        if (end == std::string_view::npos) end = list.size();
        std::string_view item = list.substr(start, end - start);
        while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
        while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
        if (!item.empty()) {
            const std::optional<Key> k = parse_key_name(item);
            if (!k) {
                std::string known;
                for (const KeyRow& row : kKeys) known += (known.empty() ? "" : ", ") + std::string(row.name);
                return InputError{"", "--keys", "unknown key \"" + std::string(item) + "\" (known: " + known + ")"};
            }
            keys.push_back(*k);
        }
        start = end + 1;
    }
    return keys;
}

std::vector<KeyHelp> key_help(Language lang, bool clicker) {
    std::vector<KeyHelp> out;
    std::vector<Text> texts;  // out's texts, by id
    for (const KeyRow& row : kKeys) {
        const std::string label = row.label != nullptr ? row.label : row.name;
        const Text help = clicker && row.clicker != Text::count ? row.clicker : row.help;
        // A line per text, at its first key's place ("B / ." in clicker mode).
        const auto line = std::find(texts.begin(), texts.end(), help);
        if (line != texts.end()) {
            out[std::size_t(line - texts.begin())].keys += " / " + label;
        } else {
            out.push_back(KeyHelp{label, tr(lang, help)});
            texts.push_back(help);
        }
    }
    out.push_back(KeyHelp{"Ctrl+Q", tr(lang, Text::key_quit)});
    out.push_back(KeyHelp{"mouse", tr(lang, Text::key_mouse)});
    return out;
}

ClickerMeaning clicker_meaning(Key key, bool clicker) {
    if (!clicker) return ClickerMeaning::itself;
    switch (key) {
        case Key::page_down: return ClickerMeaning::next_lesson_step;
        case Key::page_up: return ClickerMeaning::previous_lesson_step;
        case Key::previous_polygon:  // B
        case Key::faster: return ClickerMeaning::blank;  // '.'
        default: return ClickerMeaning::itself;
    }
}

}  // namespace shadestep::ui
