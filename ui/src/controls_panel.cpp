#include "shadestep/ui/controls_panel.hpp"

#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // FindRenderedTextEnd

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace shadestep::ui {

bool TransportBar(const Recording* rec, const RenderStatus& status, AppState* s) {
    bool edited = false;
    const std::size_t n = rec ? rec->step_count() : 0;
    const Language lang = s->lang;
    // On the same line, or on a new one when the widget would run off the bar (the Portuguese
    // labels are longer; at 3x the buttons may not fit one row).
    const ImGuiStyle& style = ImGui::GetStyle();
    const float button_pad = style.FramePadding.x * 2.0f, radio_pad = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x;
    auto same_line_or_wrap = [](const char* label, float pad) { SameLineIfFits(ImGui::CalcTextSize(label, nullptr, true).x + pad); };
    auto button = [&](Text label, Key key, Text tip) {
        same_line_or_wrap(tr(lang, label), button_pad);
        if (ImGui::Button(tr(lang, label))) {
            handle_key(key, s, rec);
            edited = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(lang, tip));
    };
    ImGui::BeginDisabled(rec == nullptr || n == 0);
    if (ImGui::Button("|<")) {
        handle_key(Key::home, s, rec);
        edited = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(lang, Text::tip_first_step));
    button(Text::button_previous_polygon, Key::previous_polygon, Text::tip_previous_polygon);
    button(Text::button_previous_line, Key::down, Text::tip_previous_line);
    button(Text::button_previous_pixel, Key::left, Text::tip_previous_pixel);
    button(s->playback.playing ? Text::button_pause : Text::button_play, Key::space, Text::tip_play_pause);
    button(Text::button_next_pixel, Key::right, Text::tip_next_pixel);
    button(Text::button_next_line, Key::up, Text::tip_next_line);
    button(Text::button_next_polygon, Key::next_polygon, Text::tip_next_polygon);
    same_line_or_wrap(">|", button_pad);
    if (ImGui::Button(">|")) {
        handle_key(Key::end, s, rec);
        edited = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(lang, Text::tip_last_step));
    ImGui::EndDisabled();

    // The timeline fills the rest of the first row (or a row of its own when that is too short).
    int step = int(std::min(s->step, n == 0 ? 0 : n - 1)) + 1;  // shown 1-based, as the inspector
    SameLineIfFits(ImGui::GetFontSize() * 12.0f);
    ImGui::SetNextItemWidth(-1.0f);
    char fmt[96];
    std::snprintf(fmt, sizeof fmt, tr(lang, Text::timeline_format), n);
    ImGui::BeginDisabled(n == 0);
    if (ImGui::SliderInt("##timeline", &step, 1, n == 0 ? 1 : int(n), fmt, ImGuiSliderFlags_AlwaysClamp)) {
        s->step = std::size_t(step - 1);
        s->playback.playing = false;
        edited = true;
    }
    ImGui::EndDisabled();
    // Speed and unit (keys . and , change the speed; in presentation they give way to the tabs).
    if (!s->presentation) {
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
        if (LocalizedSliderFloat(lang, "##speed", &s->playback.speed, 0.25f, 100000.0f, "%.4g /s", ImGuiSliderFlags_Logarithmic)) edited = true;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr(lang, Text::tip_speed));
        SameLineIfFits(ImGui::GetFontSize() * 6.0f);
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
        int unit = int(s->playback.unit);
        if (ImGui::Combo("##unit", &unit, tr(lang, Text::unit_items))) {
            s->playback.unit = StepUnit(unit);
            edited = true;
        }
    }
    if (status.busy) {
        std::string stage;
        switch (status.stage_index) {
            case 0: stage = tr(lang, Text::stage_reading_scene); break;
            case 1: stage = format(tr(lang, Text::stage_recording), method_label(status.stage_method, lang)); break;
            case 4: stage = tr(lang, Text::stage_reference); break;
            default: stage = format(tr(lang, Text::stage_image), method_label(status.stage_method, lang)); break;
        }
        if (!s->presentation) SameLineIfFits(ImGui::GetFontSize() * 14.0f);  // (presentation: after the timeline, a row of its own)
        ImGui::ProgressBar(status.progress, ImVec2(ImGui::GetFontSize() * 14.0f, 0), stage.c_str());
    }
    const char* tabs[] = {tr(lang, Text::tab_step), tr(lang, Text::tab_compare), tr(lang, Text::tab_mach)};
    for (int i = 0; i < 3; ++i) {
        // The first tab follows the speed and unit (desk) or the progress bar when it fits; in
        // presentation without a progress bar it starts the row under the timeline.
        if (i > 0 || !s->presentation || status.busy) same_line_or_wrap(tabs[i], radio_pad);
        if (ImGui::RadioButton(tabs[i], int(s->tab) == i)) {
            s->tab = Tab(i);
            edited = true;
        }
    }
    const char* mode = tr(lang, s->presentation ? Text::button_desk_mode : Text::button_presentation);
    same_line_or_wrap(mode, button_pad);
    if (ImGui::Button(mode)) handle_key(Key::presentation, s, rec);
    same_line_or_wrap(tr(lang, Text::button_keys), button_pad);
    if (ImGui::Button(tr(lang, Text::button_keys))) s->show_help = !s->show_help;
    if (!s->message.empty()) {  // the status line: on this row when it fits, else wrapped on rows of its own
        SameLineIfFits(ImGui::CalcTextSize(s->message.c_str()).x);
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        WrappedText(s->message);
        ImGui::PopStyleColor();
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
        WrappedTextF(tr(lang, Text::scene_error), snap.scene_error.c_str());
    }
    if (!snap.trace_error.empty()) {
        ImGui::Spacing();
        WrappedTextF(tr(lang, Text::no_recording_stepping_off), snap.trace_error.c_str());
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
