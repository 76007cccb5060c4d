#include "shadestep/ui/compare_panel.hpp"

#include "shadestep/ui/inspector.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shadestep::ui {

namespace {

struct Tile {
    std::string title;
    Texture texture;
    const Framebuffer* image = nullptr;
};

}  // namespace

bool ComparePanel(const CompareData& d, CompareView* view) {
    bool edited = false;
    KeyboardScroll(&view->scroll_lines, &view->scroll_y);
    if (d.snapshot == nullptr || !d.snapshot->scene) {
        ImGui::TextDisabled("Rendering...");
        return false;
    }
    const Snapshot& snap = *d.snapshot;
    std::vector<Tile> tiles;
    for (std::size_t i = 0; i < kCompareMethods.size(); ++i) {
        tiles.push_back(Tile{method_label(kCompareMethods[i]), d.images[i], snap.images[i].get()});
    }
    const bool have_ref = d.reference && snap.reference.image;
    ImGui::Checkbox("OpenGL reference", &view->show_reference);
    ImGui::SameLine();
    if (have_ref) {
        ImGui::Text("%s for %s", snap.reference.label.c_str(), to_string(snap.controls.method));
        ImGui::TextWrapped("%s", d.diff_summary.c_str());
    } else {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("not available (%s)",
                            snap.reference.reason.empty() ? (snap.complete ? "none" : "rendering...") : snap.reference.reason.c_str());
        ImGui::PopTextWrapPos();
    }
    if (have_ref && view->show_reference) {
        tiles.push_back(Tile{"OpenGL " + snap.reference.label, d.reference, snap.reference.image.get()});
        if (d.diff) tiles.push_back(Tile{"|" + std::string(to_string(snap.controls.method)) + " - OpenGL| (black = equal)", d.diff, d.diff_image});
    }

    const float line = ImGui::GetTextLineHeightWithSpacing();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float list_h = line * 6.5f;  // the value list under the images
    const int n = int(tiles.size());
    const int cols = n <= 3 ? n : 3;
    const int rows = (n + cols - 1) / cols;
    const Framebuffer* any = nullptr;
    for (const Tile& t : tiles) {
        if (t.image) any = t.image;
    }
    if (any == nullptr) {
        ImGui::TextDisabled("Rendering...");
        return false;
    }
    const float gap = ImGui::GetStyle().ItemSpacing.x;
    const float cell_w = (avail.x - gap * float(cols - 1)) / float(cols);
    const float cell_h = std::max(ImGui::GetFontSize() * 7.0f, (avail.y - list_h) / float(rows) - line - gap);
    const float scale = std::max(0.01f, std::min(cell_w / float(any->width), cell_h / float(any->height)));
    const ImVec2 img_size(std::floor(float(any->width) * scale), std::floor(float(any->height) * scale));

    if (!view->pinned) view->hover_valid = false;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    std::vector<ImVec2> origins;
    for (int i = 0; i < n; ++i) {
        if (i % cols != 0) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::TextUnformatted(tiles[std::size_t(i)].title.c_str());
        const ImVec2 p = ImGui::GetCursorScreenPos();
        origins.push_back(p);
        if (tiles[std::size_t(i)].texture) {
            ImGui::Image(tiles[std::size_t(i)].texture.id, img_size);
        } else {
            ImGui::Dummy(img_size);
            dl->AddText(ImVec2(p.x + 6, p.y + 6), ImGui::GetColorU32(ImGuiCol_TextDisabled), "rendering...");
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
        ImGui::Text("Pixel (%d, %d)%s", view->hover_x, view->hover_y, view->pinned ? "  (pinned: click to release)" : "  (click to pin)");
        if (ImGui::BeginTable("values", 5, ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
            ImGui::TableSetupColumn("image");
            ImGui::TableSetupColumn("R");
            ImGui::TableSetupColumn("G");
            ImGui::TableSetupColumn("B");
            ImGui::TableSetupColumn("luminance");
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
                ImGui::Text("%.1f", (0.299 * c.r + 0.587 * c.g + 0.114 * c.b));
            }
            ImGui::EndTable();
        }
    } else {
        ImGui::Separator();
        ImGui::TextDisabled("Hover a pixel in any image: it is outlined in all of them and its values listed here.");
    }
    return edited;
}

}  // namespace shadestep::ui
