#include "shadestep/ui/key_table.hpp"

#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/theme.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace shadestep::ui {

namespace {

// The smallest text the table is drawn with, in pixels (ImGui's own default size): below it a
// projected table cannot be read from the room's back rows, and at the desk it scrolls instead.
constexpr float kSmallestTextPx = 13.0f;
// The share of the display the window may take.
constexpr float kDisplayShare = 0.96f;

float text_width(std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; }

// Lines of `text` in a column `width` pixels wide at `fit` times the current font (theme.hpp's
// wrap_at_spaces, as WrappedText draws it).
std::size_t line_count(std::string_view text, float width, float fit) {
    const auto measure = [fit](std::string_view t) { return text_width(t) * fit; };
    return std::max<std::size_t>(1, wrap_at_spaces(text, width, measure).size());
}

// Rows per pair of columns: the first half of the table goes down the first pair, the rest down
// the second (row i of the table is row i % per_pair of pair i / per_pair).
std::size_t rows_per_pair(std::size_t rows, int pairs) { return (rows + std::size_t(pairs) - 1) / std::size_t(pairs); }

// The style's spacings inside the table's window at `fit` of their size, in whole pixels (as the
// text: a fraction of a pixel would leave ImGui's auto-fit short of the content).
struct TableSpacing {
    ImVec2 window_padding, cell_padding, item_spacing;
};
TableSpacing spacing_at(float fit) {
    const ImGuiStyle& st = ImGui::GetStyle();
    const auto at = [fit](ImVec2 v) { return ImVec2(std::round(v.x * fit), std::round(v.y * fit)); };
    return TableSpacing{at(st.WindowPadding), at(st.CellPadding), at(st.ItemSpacing)};
}

// The layout with `pairs` column pairs at `fit`, or fits = false when it is wider or taller than
// the display allows.
KeyTableLayout try_layout(const std::vector<KeyHelp>& rows, ImVec2 display, int pairs, float fit) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const TableSpacing st = spacing_at(fit);
    KeyTableLayout l;
    l.pairs = pairs;
    l.fit = fit;
    float keys_natural = 0, action_natural = 0;
    for (const KeyHelp& k : rows) {
        keys_natural = std::max(keys_natural, text_width(k.keys) * fit);
        action_natural = std::max(action_natural, text_width(k.action) * fit);
    }
    l.keys_width = std::ceil(keys_natural) + 1.0f;
    // Each column has its cell padding on both sides and an inner border line between columns.
    const float columns = float(2 * pairs);
    const float chrome_x = st.window_padding.x * 2 + columns * (st.cell_padding.x * 2 + 1.0f) + style.ScrollbarSize;
    const float room = display.x * kDisplayShare - chrome_x - float(pairs) * l.keys_width;
    l.action_width = std::floor(std::min(std::ceil(action_natural) + 1.0f, room / float(pairs)));
    // An action column narrower than its keys column reads as a list of fragments.
    if (l.action_width < std::max(l.keys_width, 12.0f * ImGui::GetFontSize() * fit)) {
        l.fits = false;
        return l;
    }
    const float line = ImGui::GetTextLineHeight() * fit;
    l.table_height = 0;
    const std::size_t per_pair = rows_per_pair(rows.size(), pairs);
    for (std::size_t r = 0; r < per_pair; ++r) {
        std::size_t lines = 1;
        for (int p = 0; p < pairs; ++p) {
            const std::size_t i = std::size_t(p) * per_pair + r;
            if (i < rows.size()) lines = std::max(lines, line_count(rows[i].action, l.action_width, fit));
        }
        l.table_height += float(lines) * line + float(lines - 1) * st.item_spacing.y + st.cell_padding.y * 2;
    }
    const float title = ImGui::GetFontSize() + style.FramePadding.y * 2;  // the title bar keeps the full size
    const float chrome_y = title + st.window_padding.y * 2 + st.item_spacing.y + 2.0f;
    l.fits = l.table_height + chrome_y <= display.y * kDisplayShare;
    return l;
}

}  // namespace

KeyTableLayout key_table_layout(const std::vector<KeyHelp>& rows, ImVec2 display) {
    // The largest text that fits, a whole pixel size at a time (a fractional line height makes
    // ImGui's auto-fit a fraction of a pixel short, and a scrollbar appears), first as one pair of
    // columns, then as two: two pairs are taken only when they give larger text (one pair reads
    // down without a jump).
    const float font = ImGui::GetFontSize();
    const int largest = int(std::floor(font)), smallest = std::min(largest, int(kSmallestTextPx));
    KeyTableLayout best;
    bool found = false;
    for (int pairs : {1, 2}) {
        for (int px = largest; px >= smallest; --px) {
            const KeyTableLayout l = try_layout(rows, display, pairs, px == largest ? 1.0f : float(px) / font);
            if (!l.fits) continue;
            if (!found || l.fit > best.fit + 1e-4f) best = l;
            found = true;
            break;
        }
    }
    if (found) return best;
    // Nothing fits even at the smallest text: two pairs if they are not too narrow, and it scrolls.
    const float fit = float(smallest) / font;
    best = try_layout(rows, display, 2, fit);
    if (best.action_width < best.keys_width) best = try_layout(rows, display, 1, fit);
    best.fits = false;
    return best;
}

void KeyTableWindow(AppState* state) {
    if (!state->modes.show_help) return;
    const Language lang = state->view.lang;
    const ImVec2 ds = ImGui::GetIO().DisplaySize;
    const std::vector<KeyHelp> rows = key_help(lang, state->view.clicker);
    const KeyTableLayout l = key_table_layout(rows, ds);
    ImGui::SetNextWindowPos(ImVec2(ds.x / 2, ds.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(ds.x * kDisplayShare, ds.y * kDisplayShare));
    ImGui::SetNextWindowBgAlpha(0.97f);
    // The spacings shrink with the text (at 3x they are three times the desk's).
    const TableSpacing st = spacing_at(l.fit);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, st.window_padding);
    const bool open = ImGui::Begin(tr(lang, Text::window_keys), &state->modes.show_help,
                                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::PopStyleVar();
    if (open) {
        ImGui::SetWindowFontScale(l.fit);
        ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, st.cell_padding);
        ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, st.item_spacing);
        if (ImGui::BeginTable("keys", 2 * l.pairs, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit)) {
            for (int p = 0; p < l.pairs; ++p) {
                ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, l.keys_width);
                ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthFixed, l.action_width);
            }
            const std::size_t per_pair = rows_per_pair(rows.size(), l.pairs);
            for (std::size_t r = 0; r < per_pair; ++r) {
                ImGui::TableNextRow();
                for (int p = 0; p < l.pairs; ++p) {
                    const std::size_t i = std::size_t(p) * per_pair + r;
                    ImGui::TableNextColumn();
                    if (i < rows.size()) ImGui::TextUnformatted(rows[i].keys.c_str());
                    ImGui::TableNextColumn();
                    if (i < rows.size()) WrappedText(rows[i].action);
                }
            }
            ImGui::EndTable();
        }
        ImGui::PopStyleVar(2);
    }
    ImGui::End();
}

}  // namespace shadestep::ui
