#include "shadestep/ui/compare_panel.hpp"

#include "shadestep/compare.hpp"

#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/inspector.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

namespace shadestep::ui {

namespace {

struct Tile {
    std::string title;
    Texture texture;
    const Framebuffer* image = nullptr;
};

// The core-vs-OpenGL comparison in the UI's language (the session's summary is English).
std::string diff_summary_text(const CompareData& d) {
    if (d.diff_stats) {
        const CompareStats& c = *d.diff_stats;
        return format(tr(d.lang, Text::compare_summary), c.pixels_in_region, c.pixels_compared, 100.0 * c.equal_fraction(),
                      c.max_abs_error, c.mean_abs_error, c.coverage_mismatches, 100.0 * c.coverage_mismatch_fraction(),
                      c.covered_either);
    }
    const Framebuffer* ref = d.snapshot->reference.image.get();
    const Framebuffer* core = d.snapshot->traced ? &d.snapshot->traced->image : nullptr;
    if (ref != nullptr && core != nullptr && (ref->width != core->width || ref->height != core->height)) {
        return format(tr(d.lang, Text::compare_size_mismatch), ref->width, ref->height, core->width, core->height);
    }
    return d.diff_summary;
}

}  // namespace

bool ComparePanel(const CompareData& d, CompareView* view) {
    bool edited = false;
    KeyboardScroll(&view->scroll_lines, &view->scroll_y);
    const Language lang = d.lang;
    if (d.snapshot == nullptr || !d.snapshot->scene) {
        ImGui::TextDisabled("%s", tr(lang, Text::rendering));
        return false;
    }
    const Snapshot& snap = *d.snapshot;
    std::vector<Tile> tiles;
    for (std::size_t i = 0; i < kCompareMethods.size(); ++i) {
        tiles.push_back(Tile{method_label(kCompareMethods[i], lang), d.images[i], snap.images[i].get()});
    }
    const bool have_ref = d.reference && snap.reference.image;
    ImGui::Checkbox(tr(lang, Text::compare_reference), &view->show_reference);
    if (have_ref) {
        const std::string for_what = format(tr(lang, Text::compare_reference_for), snap.reference.label.c_str(), method_label(snap.controls.method, lang));
        SameLineIfFits(ImGui::CalcTextSize(for_what.c_str()).x);
        WrappedText(for_what);
        WrappedText(localized(diff_summary_text(d), lang));
    } else {
        ImGui::PushTextWrapPos(0.0f);
        const char* why = !snap.reference_renderer       ? tr(lang, Text::compare_no_renderer)
                          : snap.reference.reason.empty() ? tr(lang, snap.complete ? Text::compare_none : Text::rendering_lower)
                                                          : snap.reference.reason.c_str();
        ImGui::TextDisabled(tr(lang, Text::compare_not_available), why);
        ImGui::PopTextWrapPos();
    }
    if (have_ref && view->show_reference) {
        tiles.push_back(Tile{"OpenGL " + snap.reference.label, d.reference, snap.reference.image.get()});
        if (d.diff) tiles.push_back(Tile{format(tr(lang, Text::compare_diff_title), method_label(snap.controls.method, lang)), d.diff, d.diff_image});
    }

    const float line = ImGui::GetTextLineHeightWithSpacing();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int n = int(tiles.size());
    const float list_h = line * (float(n) + 3.5f) + (have_ref && view->show_reference && d.diff ? line * 2.5f : 0.0f);  // the value list under the images: header, a row per image, the pixel line
    const Framebuffer* any = nullptr;
    for (const Tile& t : tiles) {
        if (t.image) any = t.image;
    }
    if (any == nullptr) {
        ImGui::TextDisabled("%s", tr(lang, Text::rendering));
        return false;
    }
    // As many columns as make the images largest in the space there is (the images fill the width
    // or the height, in desk and presentation alike).
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    int cols = 1;
    float scale = 0.0f, cell_w = avail.x;
    for (int c = 1; c <= n; ++c) {
        const int r = (n + c - 1) / c;
        const float w = (avail.x - gap * float(c - 1)) / float(c);
        const float h = std::max(ImGui::GetFontSize() * 4.0f, (avail.y - list_h) / float(r) - line - gap);
        const float sc = std::min(w / float(any->width), h / float(any->height));
        if (sc > scale) {
            scale = sc;
            cols = c;
            cell_w = w;
        }
    }
    scale = std::max(0.01f, scale);
    const ImVec2 img_size(std::floor(float(any->width) * scale), std::floor(float(any->height) * scale));

    if (!view->pinned) view->hover_valid = false;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    std::vector<ImVec2> origins;
    for (int i = 0; i < n; ++i) {
        if (i % cols != 0) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + std::max(cell_w, img_size.x));  // a long title wraps in its column
        ImGui::TextUnformatted(tiles[std::size_t(i)].title.c_str());
        ImGui::PopTextWrapPos();
        const ImVec2 p = ImGui::GetCursorScreenPos();
        origins.push_back(p);
        if (tiles[std::size_t(i)].texture) {
            ImGui::Image(tiles[std::size_t(i)].texture.id, img_size);
        } else {
            ImGui::Dummy(img_size);
            dl->AddText(ImVec2(p.x + 6, p.y + 6), ImGui::GetColorU32(ImGuiCol_TextDisabled), tr(lang, Text::rendering_lower));
        }
        if (ImGui::IsItemHovered()) {
            const int x = int(std::floor((mouse.x - p.x) / scale));
            const int y = any->height - 1 - int(std::floor((mouse.y - p.y) / scale));
            if (x >= 0 && y >= 0 && x < any->width && y < any->height) {
                if (!view->pinned) {
                    view->hover_valid = true;
                    view->hover_x = x;
                    view->hover_y = y;
                }
                if (ImGui::IsItemClicked()) {
                    view->pinned = !view->pinned;
                    view->hover_valid = true;
                    view->hover_x = x;
                    view->hover_y = y;
                    edited = true;
                }
            }
        }
        ImGui::Dummy(ImVec2(cell_w - img_size.x > 0 ? 0.0f : 0.0f, 0.0f));
        ImGui::EndGroup();
    }
    // The difference map's colour scale: black is equal, then 1, 2, 4 ... 128 levels of 255 (a
    // plain black map is an image identical to OpenGL's, not a blank one).
    if (have_ref && view->show_reference && d.diff) {
        const float bar_w = std::min(avail.x, ImGui::GetFontSize() * 24.0f), bar_h = ImGui::GetFontSize() * 0.8f;
        WrappedText(tr(lang, Text::compare_diff_scale));
        const ImVec2 b0 = ImGui::GetCursorScreenPos();
        ImGui::Dummy(ImVec2(bar_w, bar_h + ImGui::GetTextLineHeight()));
        const int levels[] = {0, 1, 2, 4, 8, 16, 32, 64, 128};
        const float seg = bar_w / float(std::size(levels));
        for (std::size_t k = 0; k < std::size(levels); ++k) {
            const Rgba8 c = heat_color(levels[k]);
            const float x = b0.x + float(k) * seg;
            dl->AddRectFilled(ImVec2(x, b0.y), ImVec2(x + seg, b0.y + bar_h), IM_COL32(c.r, c.g, c.b, 255));
            const std::string t = std::to_string(levels[k]);
            const float tw = ImGui::CalcTextSize(t.c_str()).x;
            dl->AddText(ImVec2(x + (seg - tw) / 2, b0.y + bar_h), ImGui::GetColorU32(ImGuiCol_Text), t.c_str());
        }
        dl->AddRect(b0, ImVec2(b0.x + bar_w, b0.y + bar_h), ImGui::GetColorU32(ImGuiCol_Border));
    }
    if (!origins.empty()) {
        view->first_origin = origins[0];
        view->scale = scale;
    }
    // The linked cursor: the same pixel outlined in every image.
    if (view->hover_valid) {
        const float cell = std::max(scale, 6.0f);
        for (const ImVec2& o : origins) {
            const float cx = o.x + (float(view->hover_x) + 0.5f) * scale;
            const float cy = o.y + (float(any->height - 1 - view->hover_y) + 0.5f) * scale;
            dl->AddRect(ImVec2(cx - cell / 2 - 2, cy - cell / 2 - 2), ImVec2(cx + cell / 2 + 2, cy + cell / 2 + 2),
                        IM_COL32(255, 255, 255, 255), 0.0f, 0, 3.0f);
            dl->AddRect(ImVec2(cx - cell / 2, cy - cell / 2), ImVec2(cx + cell / 2, cy + cell / 2), IM_COL32(220, 0, 90, 255),
                        0.0f, 0, 2.0f);
        }
        ImGui::Separator();
        WrappedText(format(tr(lang, Text::compare_pixel), view->hover_x, view->hover_y,
                           tr(lang, view->pinned ? Text::compare_pinned : Text::compare_click_to_pin)));
        if (ImGui::BeginTable("values", 5, ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
            ImGui::TableSetupColumn(tr(lang, Text::column_image));
            ImGui::TableSetupColumn("R");
            ImGui::TableSetupColumn("G");
            ImGui::TableSetupColumn("B");
            ImGui::TableSetupColumn(tr(lang, Text::column_luminance));
            ImGui::TableHeadersRow();
            for (const Tile& t : tiles) {
                if (t.image == nullptr || view->hover_x >= t.image->width || view->hover_y >= t.image->height) continue;
                const Rgba8 c = t.image->at(view->hover_x, view->hover_y);
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(t.title.c_str());
                ImGui::TableNextColumn();
                ImGui::Text("%d", c.r);
                ImGui::TableNextColumn();
                ImGui::Text("%d", c.g);
                ImGui::TableNextColumn();
                ImGui::Text("%d", c.b);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(localized(format("%.1f", 0.299 * c.r + 0.587 * c.g + 0.114 * c.b), lang).c_str());
            }
            ImGui::EndTable();
        }
    } else {
        ImGui::Separator();
        DimWrappedText(tr(lang, Text::compare_hover_hint));
    }
    return edited;
}

}  // namespace shadestep::ui
