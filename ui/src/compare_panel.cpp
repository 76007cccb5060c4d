#include "shadestep/ui/compare_panel.hpp"

#include "shadestep/compare.hpp"

#include "shadestep/ui/error_words.hpp"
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


// The core's flat, Gouraud and Phong images, titled by their method.
std::vector<Tile> method_tiles(const CompareData& d) {
    std::vector<Tile> tiles;
    for (std::size_t i = 0; i < kCompareMethods.size(); ++i) {
        tiles.push_back(Tile{method_label(kCompareMethods[i], d.lang), d.images[i], d.snapshot->images[i].get()});
    }
    return tiles;
}

// The reference's line: which OpenGL image, for what method, and how it compares; or why there
// is none (no renderer, still rendering, or its reason).
void reference_line(const CompareData& d, bool have_ref) {
    const Language lang = d.lang;
    const Snapshot& snap = *d.snapshot;
    if (have_ref) {
        const std::string for_what = format(tr(lang, Text::compare_reference_for), snap.reference.label.c_str(), method_label(snap.controls.method, lang));
        SameLineIfFits(ImGui::CalcTextSize(for_what.c_str()).x);
        WrappedText(for_what);
        WrappedText(localized(diff_summary_text(d), lang));
    } else {
        ImGui::PushTextWrapPos(0.0f);
        const char* why = !snap.reference_renderer       ? tr(lang, Text::compare_no_renderer)
                          : snap.reference.reason.empty() ? tr(lang, snap.complete ? Text::compare_none : Text::rendering_lower)
                                                          : nullptr;
        const std::string reason = why == nullptr ? reason_words(snap.reference.reason, lang) : why;
        ImGui::TextDisabled(tr(lang, Text::compare_not_available), reason.c_str());
        ImGui::PopTextWrapPos();
    }
}

struct TileGrid {
    int cols = 1;          // images a row
    float scale = 0.0f;    // screen pixels per image pixel
    float cell_w = 0.0f;   // a column's width
    ImVec2 img_size;       // every image's size on screen
};

// As many columns as make the images largest in the space there is (the images fill the width
// or the height, in desk and presentation alike), above the value list (list_h high).
TileGrid fit_tiles(int n, const Framebuffer& any, ImVec2 avail, float list_h, float line) {
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    TileGrid g;
    g.cell_w = avail.x;
    for (int c = 1; c <= n; ++c) {
        const int r = (n + c - 1) / c;
        const float w = (avail.x - gap * float(c - 1)) / float(c);
        const float h = std::max(ImGui::GetFontSize() * 4.0f, (avail.y - list_h) / float(r) - line - gap);
        const float sc = std::min(w / float(any.width), h / float(any.height));
        if (sc > g.scale) {
            g.scale = sc;
            g.cols = c;
            g.cell_w = w;
        }
    }
    g.scale = std::max(0.01f, g.scale);
    g.img_size = ImVec2(std::floor(float(any.width) * g.scale), std::floor(float(any.height) * g.scale));
    return g;
}

// The image row: each image under its title ("rendering" until it is there); hovering one moves
// the linked cursor to its pixel unless pinned, a click pins or unpins it. Each image's top-left
// corner on screen in `origins`; whether a click edited the view.
bool image_row(const std::vector<Tile>& tiles, const TileGrid& g, const Framebuffer& any, Language lang, CompareView* view,
               std::vector<ImVec2>* origins) {
    bool edited = false;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const int n = int(tiles.size());
    for (int i = 0; i < n; ++i) {
        if (i % g.cols != 0) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + std::max(g.cell_w, g.img_size.x));  // a long title wraps in its column
        ImGui::TextUnformatted(tiles[std::size_t(i)].title.c_str());
        ImGui::PopTextWrapPos();
        const ImVec2 p = ImGui::GetCursorScreenPos();
        origins->push_back(p);
        if (tiles[std::size_t(i)].texture) {
            ImGui::Image(tiles[std::size_t(i)].texture.id, g.img_size);
        } else {
            ImGui::Dummy(g.img_size);
            dl->AddText(ImVec2(p.x + 6, p.y + 6), ImGui::GetColorU32(ImGuiCol_TextDisabled), tr(lang, Text::rendering_lower));
        }
        if (ImGui::IsItemHovered()) {
            const int x = int(std::floor((mouse.x - p.x) / g.scale));
            const int y = any.height - 1 - int(std::floor((mouse.y - p.y) / g.scale));
            if (x >= 0 && y >= 0 && x < any.width && y < any.height) {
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
        ImGui::Dummy(ImVec2(g.cell_w - g.img_size.x > 0 ? 0.0f : 0.0f, 0.0f));
        ImGui::EndGroup();
    }
    return edited;
}

// The difference map's colour scale: black is equal, then 1, 2, 4 ... 128 levels of 255 (a
// plain black map is an image identical to OpenGL's, not a blank one).
void difference_scale(Language lang, float avail_w) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float bar_w = std::min(avail_w, ImGui::GetFontSize() * 24.0f), bar_h = ImGui::GetFontSize() * 0.8f;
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

// The linked cursor: the same pixel outlined in every image, in black and white only: no colour
// of the difference map's scale (a magenta ring on the map would read as "128 levels off").
void linked_cursor(const std::vector<ImVec2>& origins, float scale, const Framebuffer& any, const CompareView& view) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float cell = std::max(scale, 6.0f);
    for (const ImVec2& o : origins) {
        const float cx = o.x + (float(view.hover_x) + 0.5f) * scale;
        const float cy = o.y + (float(any.height - 1 - view.hover_y) + 0.5f) * scale;
        dl->AddRect(ImVec2(cx - cell / 2 - 2, cy - cell / 2 - 2), ImVec2(cx + cell / 2 + 2, cy + cell / 2 + 2),
                    IM_COL32(0, 0, 0, 255), 0.0f, 0, 3.0f);
        dl->AddRect(ImVec2(cx - cell / 2, cy - cell / 2), ImVec2(cx + cell / 2, cy + cell / 2), IM_COL32(255, 255, 255, 255),
                    0.0f, 0, 2.0f);
    }
}

// The per-image list of the cursor's pixel: R, G, B and luminance in every image that has it.
void pixel_values(const std::vector<Tile>& tiles, Language lang, const CompareView& view) {
    ImGui::Separator();
    WrappedText(format(tr(lang, Text::compare_pixel), view.hover_x, view.hover_y,
                       tr(lang, view.pinned ? Text::compare_pinned : Text::compare_click_to_pin)));
    // The channels' columns are as wide as "255" and the luminance's as "255,0" whatever the
    // panel's width: the image's name takes what is left (and is cut, never a channel's digits).
    if (ImGui::BeginTable("values", 5, ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        const float level_w = ImGui::CalcTextSize("255").x, lum_w = ImGui::CalcTextSize(tr(lang, Text::column_luminance)).x;
        ImGui::TableSetupColumn(tr(lang, Text::column_image), ImGuiTableColumnFlags_WidthStretch);
        ImGui::TableSetupColumn("R", ImGuiTableColumnFlags_WidthFixed, level_w);
        ImGui::TableSetupColumn("G", ImGuiTableColumnFlags_WidthFixed, level_w);
        ImGui::TableSetupColumn("B", ImGuiTableColumnFlags_WidthFixed, level_w);
        ImGui::TableSetupColumn(tr(lang, Text::column_luminance), ImGuiTableColumnFlags_WidthFixed,
                                std::max(lum_w, ImGui::CalcTextSize("255,0").x));
        ImGui::TableHeadersRow();
        for (const Tile& t : tiles) {
            if (t.image == nullptr || view.hover_x >= t.image->width || view.hover_y >= t.image->height) continue;
            const Rgba8 c = t.image->at(view.hover_x, view.hover_y);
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
}

}  // namespace

bool ComparePanel(const CompareData& d, CompareView* view) {
    KeyboardScroll(&view->scroll_lines, &view->scroll_y);
    const Language lang = d.lang;
    if (d.snapshot == nullptr || !d.snapshot->scene) {
        ImGui::TextDisabled("%s", tr(lang, Text::rendering));
        return false;
    }
    const Snapshot& snap = *d.snapshot;

    // The tiles: the core's three methods; OpenGL's image and the difference map when shown.
    std::vector<Tile> tiles = method_tiles(d);
    const bool have_ref = d.reference && snap.reference.image;
    ImGui::Checkbox(tr(lang, Text::compare_reference), &view->show_reference);
    reference_line(d, have_ref);
    const bool show_diff = have_ref && view->show_reference && d.diff;
    if (have_ref && view->show_reference) {
        tiles.push_back(Tile{"OpenGL " + snap.reference.label, d.reference, snap.reference.image.get()});
        if (d.diff) tiles.push_back(Tile{format(tr(lang, Text::compare_diff_title), method_label(snap.controls.method, lang)), d.diff, d.diff_image});
    }

    // Their grid, above the value list (header, a row per image, the pixel line; the scale).
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int n = int(tiles.size());
    const float list_h = line * (float(n) + 3.5f) + (show_diff ? line * 2.5f : 0.0f);
    const Framebuffer* any = nullptr;
    for (const Tile& t : tiles) {
        if (t.image) any = t.image;
    }
    if (any == nullptr) {
        ImGui::TextDisabled("%s", tr(lang, Text::rendering));
        return false;
    }
    const TileGrid grid = fit_tiles(n, *any, avail, list_h, line);

    // The image row, the difference map's scale, the linked cursor and the per-image list.
    if (!view->pinned) view->hover_valid = false;
    std::vector<ImVec2> origins;
    const bool edited = image_row(tiles, grid, *any, lang, view, &origins);
    if (show_diff) difference_scale(lang, avail.x);
    if (!origins.empty()) {
        view->first_origin = origins[0];
        view->scale = grid.scale;
    }
    if (view->hover_valid) {
        linked_cursor(origins, grid.scale, *any, *view);
        pixel_values(tiles, lang, *view);
    } else {
        ImGui::Separator();
        DimWrappedText(tr(lang, Text::compare_hover_hint));
    }
    return edited;
}

}  // namespace shadestep::ui
