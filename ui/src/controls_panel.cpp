#include "shadestep/ui/controls_panel.hpp"

#include "shadestep/ui/error_words.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // FindRenderedTextEnd

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <string>

namespace shadestep::ui {

namespace {

// The sizes ImGui gives the toolbar's widgets at a widget scale (PushWidgetScale's factor), from
// the public style and font: what the toolbar window will see once it has begun.
struct BarMetrics {
    ImFont* font = nullptr;
    float font_size = 0, frame_height = 0;
    ImVec2 frame_padding, spacing, inner_spacing;
    explicit BarMetrics(float scale) {
        const ImGuiStyle& st = ImGui::GetStyle();
        font = ImGui::GetFont();
        // A window's font size: the font's at the global scale, times the window's font scale.
        font_size = std::max(1.0f, ImGui::GetIO().FontGlobalScale * font->FontSize * font->Scale) * scale;
        const float f = scale;
        frame_padding = scale == 1.0f ? st.FramePadding : ImVec2(st.FramePadding.x * f, st.FramePadding.y * f);
        spacing = scale == 1.0f ? st.ItemSpacing : ImVec2(st.ItemSpacing.x * f, st.ItemSpacing.y * f);
        inner_spacing = scale == 1.0f ? st.ItemInnerSpacing : ImVec2(st.ItemInnerSpacing.x * f, st.ItemInnerSpacing.y * f);
        frame_height = font_size + frame_padding.y * 2.0f;
    }
    // ImGui::CalcTextSize's width (rounded up as it rounds), of the text before any "##".
    float text(std::string_view t) const {
        const std::size_t hidden = t.find("##");
        if (hidden != std::string_view::npos) t = t.substr(0, hidden);
        if (t.empty()) return 0.0f;
        return std::floor(font->CalcTextSizeA(font_size, FLT_MAX, 0.0f, t.data(), t.data() + t.size()).x + 0.95f);
    }
    float button(const char* label) const { return text(label) + frame_padding.x * 2.0f; }
    float radio(const char* label) const { return frame_height + inner_spacing.x + text(label); }
};

using W = ToolbarLayout::Widget;

// The toolbar's widgets in drawing order, with their widths (before the rows are decided).
std::vector<ToolbarLayout::Item> toolbar_items(const RenderStatus& status, const AppState& s, const BarMetrics& m) {
    const Language lang = s.view.lang;
    std::vector<ToolbarLayout::Item> items;
    const auto add = [&](W what, const char* label, float width) { items.push_back(ToolbarLayout::Item{what, label, width}); };
    const auto button = [&](W what, Text label) { add(what, tr(lang, label), m.button(tr(lang, label))); };
    add(W::first_step, "|<", m.button("|<"));
    button(W::previous_polygon, Text::button_previous_polygon);
    button(W::previous_line, Text::button_previous_line);
    button(W::previous_pixel, Text::button_previous_pixel);
    button(W::play, s.view.playback.playing ? Text::button_pause : Text::button_play);
    button(W::next_pixel, Text::button_next_pixel);
    button(W::next_line, Text::button_next_line);
    button(W::next_polygon, Text::button_next_polygon);
    add(W::last_step, ">|", m.button(">|"));
    // The timeline (its words, then the slider) fills the rest of its row (a row of its own when
    // less than its words and 8 letters of slider are left).
    add(W::timeline, "##timeline", m.text(tr(lang, Text::timeline_format)) + m.spacing.x + m.font_size * 8.0f);
    // Speed and unit (keys . and , change the speed; in presentation they give way to the tabs).
    if (!s.view.presentation) {
        add(W::speed, "##speed", std::floor(m.font_size * 7.0f));
        add(W::unit, "##unit", std::floor(m.font_size * 6.0f));
    }
    if (status.busy) {
        std::string stage;
        switch (status.stage_index) {
            case 0: stage = tr(lang, Text::stage_reading_scene); break;
            case 1: stage = format(tr(lang, Text::stage_recording), method_label(status.stage_method, lang)); break;
            case 4: stage = tr(lang, Text::stage_reference); break;
            default: stage = format(tr(lang, Text::stage_image), method_label(status.stage_method, lang)); break;
        }
        add(W::progress, "", m.font_size * 14.0f);
        items.back().text = stage;
    }
    const Text tabs[] = {Text::tab_step, Text::tab_compare, Text::tab_mach, Text::tab_maps};
    const W tab_widgets[] = {W::tab_step, W::tab_compare, W::tab_mach, W::tab_maps};
    for (int i = 0; i < 4; ++i) add(tab_widgets[i], tr(lang, tabs[i]), m.radio(tr(lang, tabs[i])));
    button(W::mode, s.view.presentation ? Text::button_desk_mode : Text::button_presentation);
    button(W::keys, Text::button_keys);
    if (!s.message.empty()) {
        add(W::message, "", m.text(s.message));
        items.back().text = s.message;
    }
    return items;
}

}  // namespace

ToolbarLayout LayOutTransportBar(const RenderStatus& status, const AppState& s, float width, float scale) {
    const BarMetrics m(scale);
    ToolbarLayout out;
    out.items = toolbar_items(status, s, m);
    out.progress = status.progress;
    out.busy = status.busy;
    // Rows as ImGui places them: an item follows the one before (after the item spacing) when it
    // fits before the right edge, else starts a row; each row's top is the one before's bottom
    // plus the spacing, floored (ImGui's ItemSize).
    float x = 0.0f, row_top = 0.0f, row_height = 0.0f, bottom = 0.0f;
    bool row_open = false;
    const auto close_row = [&] {
        if (!row_open) return;
        bottom = row_top + row_height;
        row_top = std::floor(row_top + row_height + m.spacing.y);
        row_open = false;
    };
    for (ToolbarLayout::Item& item : out.items) {
        item.new_row = !row_open || x + m.spacing.x + item.width > width;
        if (item.new_row) {
            close_row();
            x = 0.0f;
        } else {
            x += m.spacing.x;
        }
        row_open = true;
        row_height = std::max(item.new_row ? 0.0f : row_height, m.frame_height);
        if (item.what == W::timeline) {
            x = width;  // it fills the row
        } else if (item.what == W::message && item.new_row) {
            // On rows of its own, wrapped at spaces (WrappedText): a text line each.
            const auto lines = wrap_at_spaces(item.text, width, [&](std::string_view t) { return m.text(t); });
            row_height = m.font_size;
            for (std::size_t k = 1; k < lines.size(); ++k) {
                close_row();
                row_open = true;
            }
            x = width;
        } else {
            x += item.width;
        }
    }
    close_row();
    out.height = bottom;
    return out;
}

bool TransportBar(const Recording* rec, AppState* s, const ToolbarLayout& layout) {
    bool edited = false;
    const std::size_t n = rec ? rec->step_count() : 0;
    const Language lang = s->view.lang;
    const auto key_button = [&](const ToolbarLayout::Item& item, Key key, Text tip) {
        if (ImGui::Button(item.label)) {
            handle_key(key, s, rec);
            edited = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(lang, tip));
    };
    for (const ToolbarLayout::Item& item : layout.items) {
        if (!item.new_row) ImGui::SameLine();
        switch (item.what) {
            case W::first_step:
                ImGui::BeginDisabled(n == 0);
                key_button(item, Key::home, Text::tip_first_step);
                break;
            case W::previous_polygon: key_button(item, Key::previous_polygon, Text::tip_previous_polygon); break;
            case W::previous_line: key_button(item, Key::down, Text::tip_previous_line); break;
            case W::previous_pixel: key_button(item, Key::left, Text::tip_previous_pixel); break;
            case W::play: key_button(item, Key::space, Text::tip_play_pause); break;
            case W::next_pixel: key_button(item, Key::right, Text::tip_next_pixel); break;
            case W::next_line: key_button(item, Key::up, Text::tip_next_line); break;
            case W::next_polygon: key_button(item, Key::next_polygon, Text::tip_next_polygon); break;
            case W::last_step:
                key_button(item, Key::end, Text::tip_last_step);
                ImGui::EndDisabled();
                break;
            case W::timeline: {
                int step = int(std::min(s->view.step, n == 0 ? 0 : n - 1)) + 1;  // shown 1-based, as the inspector
                char fmt[96];
                if (n > 0) {
                    std::snprintf(fmt, sizeof fmt, tr(lang, Text::timeline_format), n);
                } else {  // no "step 1 of 0": the recording is coming (its image may be shown), or there is none
                    std::snprintf(fmt, sizeof fmt, "%s", tr(lang, layout.busy ? Text::timeline_recording : Text::timeline_empty));
                }
                // The words beside the slider, not on it: its handle would cover them half the way.
                char words[128];
                std::snprintf(words, sizeof words, fmt, step);
                ImGui::AlignTextToFramePadding();
                ImGui::TextUnformatted(words);
                ImGui::SameLine();
                ImGui::SetNextItemWidth(-1.0f);
                ImGui::BeginDisabled(n == 0);
                if (ImGui::SliderInt(item.label, &step, 1, n == 0 ? 1 : int(n), "", ImGuiSliderFlags_AlwaysClamp)) {
                    s->view.step = std::size_t(step - 1);
                    s->view.playback.playing = false;
                    edited = true;
                }
                ImGui::EndDisabled();
                break;
            }
            case W::speed:
                ImGui::SetNextItemWidth(item.width);
                if (LocalizedSliderFloat(lang, item.label, &s->view.playback.speed, 0.25f, 100000.0f, "%.4g /s", ImGuiSliderFlags_Logarithmic)) {
                    edited = true;
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(lang, Text::tip_speed));
                break;
            case W::unit: {
                ImGui::SetNextItemWidth(item.width);
                int unit = int(s->view.playback.unit);
                if (ImGui::Combo(item.label, &unit, tr(lang, Text::unit_items))) {
                    s->view.playback.unit = StepUnit(unit);
                    edited = true;
                }
                break;
            }
            case W::progress: ImGui::ProgressBar(layout.progress, ImVec2(item.width, 0), item.text.c_str()); break;
            case W::tab_step:
            case W::tab_compare:
            case W::tab_mach:
            case W::tab_maps: {
                const int i = int(item.what) - int(W::tab_step);
                if (ImGui::RadioButton(item.label, int(s->view.tab) == i)) {
                    s->view.tab = Tab(i);
                    edited = true;
                }
                break;
            }
            case W::mode:
                if (ImGui::Button(item.label)) handle_key(Key::presentation, s, rec);
                break;
            case W::keys:
                if (ImGui::Button(item.label)) s->modes.show_help = !s->modes.show_help;
                break;
            case W::message:  // the status line: on this row when it fits, else wrapped on rows of its own
                DimWrappedText(item.text);
                break;
        }
    }
    return edited;
}

bool SceneControlsPanel(SceneControls* c, const Snapshot& snap, Language lang) {
    bool edited = false;
    // The widgets leave room for the widest label (in either language's text, at this font size):
    // no label is cut at 1024 px.
    float label_w = ImGui::CalcTextSize("xyz").x;
    for (Text t : {Text::control_method, Text::control_model, Text::control_flat_at, Text::control_cells, Text::control_normals})
        label_w = std::max(label_w, ImGui::CalcTextSize(tr(lang, t), nullptr, true).x);
    ImGui::PushItemWidth(-(label_w + ImGui::GetStyle().ItemInnerSpacing.x * 2.0f));
    // A narrow panel (1024 px, or large text) puts the combos' labels above them, so the longest
    // choice ("função fixa do OpenGL") is not cut by the label beside it.
    float widest = 0.0f;
    for (Text items : {Text::method_items, Text::model_items, Text::flat_at_items})
        for (const char* it = tr(lang, items); *it != 0; it += std::strlen(it) + 1) widest = std::max(widest, ImGui::CalcTextSize(it).x);
    for (NormalOption o : {NormalOption::deck_vertex, NormalOption::deck_face, NormalOption::analytic, NormalOption::average,
                           NormalOption::area_weighted, NormalOption::angle_weighted, NormalOption::face})
        widest = std::max(widest, ImGui::CalcTextSize(to_string(o)).x);
    const ImGuiStyle& st = ImGui::GetStyle();
    const bool labels_above = ImGui::GetContentRegionAvail().x <
                              label_w + st.ItemInnerSpacing.x * 2.0f + widest + st.FramePadding.x * 2.0f + ImGui::GetFrameHeight();
    std::string label_buf;
    const auto labelled = [&](Text t) -> const char* {
        if (!labels_above) return tr(lang, t);
        const char* text = tr(lang, t);
        ImGui::TextUnformatted(text, ImGui::FindRenderedTextEnd(text));  // without its "###id"
        ImGui::SetNextItemWidth(-FLT_MIN);
        label_buf = std::string("##") + std::to_string(int(t));
        return label_buf.c_str();
    };
    int method = int(c->method);
    if (ImGui::Combo(labelled(Text::control_method), &method, tr(lang, Text::method_items))) {
        c->method = Method(method);
        edited = true;
    }
    int form = int(c->lighting);
    if (ImGui::Combo(labelled(Text::control_model), &form, tr(lang, Text::model_items))) {
        c->lighting = LightingForm(form);
        edited = true;
    }
    ImGui::Separator();
    ImGui::TextUnformatted(tr(lang, c->light_in_world ? Text::light_position_world : Text::light_position_eye));
    edited |= LocalizedDragFloat3(lang, "xyz", &c->light_position.x, 0.02f, -10.0f, 10.0f, "%.2f");
    bool directional = c->light_position.w == 0.0f;
    if (ImGui::Checkbox(tr(lang, Text::control_directional), &directional)) {
        c->light_position.w = directional ? 0.0f : 1.0f;
        edited = true;
    }
    ImGui::Separator();
    ImGui::TextUnformatted(tr(lang, Text::heading_material));
    edited |= LocalizedColorEdit3(lang, "kd", &c->kd.x);
    edited |= LocalizedColorEdit3(lang, "ks", &c->ks.x);
    edited |= LocalizedSliderFloat(lang, "ns", &c->ns, 0.0f, 128.0f, "%.1f");
    ImGui::Separator();
    // The deck's GLSL shader computes V = -P (a local viewer) whatever the option says: the radio
    // shows that and is off.
    const bool shader = c->lighting != LightingForm::fixed_function;
    int viewer = c->local_viewer || shader ? 1 : 0;
    ImGui::TextUnformatted(tr(lang, Text::heading_viewer));
    ImGui::BeginDisabled(shader);
    if (ImGui::RadioButton(tr(lang, Text::viewer_infinite), viewer == 0)) viewer = 0;
    SameLineIfFits(ImGui::CalcTextSize(tr(lang, Text::viewer_local), nullptr, true).x + ImGui::GetFrameHeight() * 1.5f);
    if (ImGui::RadioButton(tr(lang, Text::viewer_local), viewer == 1)) viewer = 1;
    ImGui::EndDisabled();
    if (shader) viewer = c->local_viewer ? 1 : 0;  // the option itself is kept for the fixed-function form
    if ((viewer == 1) != c->local_viewer) {
        c->local_viewer = viewer == 1;
        edited = true;
    }
    int flat = int(c->flat_vertex);
    if (ImGui::Combo(labelled(Text::control_flat_at), &flat, tr(lang, Text::flat_at_items))) {
        c->flat_vertex = FlatVertex(flat);
        edited = true;
    }
    if (ImGui::IsItemHovered()) TipWrapped(tr(lang, Text::tip_flat_at));
    if (c->is_gaussian) {
        ImGui::Separator();
        ImGui::TextUnformatted(tr(lang, Text::heading_gaussian));
        int size = c->mesh_size;
        ImGui::SliderInt(labelled(Text::control_cells), &size, 40, 400, tr(lang, Text::cells_format), ImGuiSliderFlags_AlwaysClamp);
        // Rebuilding a 400x400 mesh per slider tick is wasteful: apply when released.
        if (ImGui::IsItemDeactivatedAfterEdit() || (!ImGui::IsItemActive() && size != c->mesh_size)) {
            c->mesh_size = size;
            edited = true;
        }
        const NormalOption options[] = {NormalOption::deck_vertex, NormalOption::deck_face, NormalOption::analytic,
                                        NormalOption::average, NormalOption::area_weighted, NormalOption::angle_weighted,
                                        NormalOption::face};
        if (ImGui::BeginCombo(labelled(Text::control_normals), to_string(c->normals))) {
            for (NormalOption o : options) {
                if (ImGui::Selectable(to_string(o), o == c->normals)) {
                    c->normals = o;
                    edited = true;
                }
            }
            ImGui::EndCombo();
        }
    }
    ImGui::PopItemWidth();
    if (!snap.scene_error.empty()) {
        ImGui::Spacing();
        WrappedTextF(tr(lang, Text::scene_error), error_line(snap.scene_problem, lang).c_str());
    }
    if (!snap.trace_error.empty()) {
        ImGui::Spacing();
        WrappedTextF(tr(lang, Text::no_recording_stepping_off), error_line(snap.trace_problem, lang).c_str());
    }
    if (snap.scene) {
        ImGui::Spacing();
        const std::size_t polygons = snap.scene->mesh.polygons.size();
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        WrappedTextF(tr(lang, polygons == 1 ? Text::scene_summary_one : Text::scene_summary), polygons, snap.scene->viewport.width,
                     snap.scene->viewport.height);
        ImGui::PopStyleColor();
    }
    return edited;
}

}  // namespace shadestep::ui
