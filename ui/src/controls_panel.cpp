#include "shadestep/ui/controls_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shadestep::ui {

bool TransportBar(const Recording* rec, const RenderStatus& status, AppState* s) {
    bool edited = false;
    const std::size_t n = rec ? rec->step_count() : 0;
    auto button = [&](const char* label, Key key, const char* tip) {
        ImGui::SameLine();
        if (ImGui::Button(label)) {
            handle_key(key, s, rec);
            edited = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    };
    ImGui::BeginDisabled(rec == nullptr || n == 0);
    if (ImGui::Button("|<")) {
        handle_key(Key::home, s, rec);
        edited = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("first step (Home)");
    button("<poly", Key::previous_polygon, "previous polygon (B)");
    button("<line", Key::down, "previous scanline (Down, PageUp)");
    button("<px", Key::left, "previous pixel (Left)");
    button(s->playback.playing ? "Pause" : "Play", Key::space, "play / pause (Space)");
    button("px>", Key::right, "next pixel (Right)");
    button("line>", Key::up, "next scanline (Up, PageDown)");
    button("poly>", Key::next_polygon, "next polygon (N)");
    button(">|", Key::end, "last step (End)");
    ImGui::EndDisabled();

    // The timeline fills the rest of the first row (or a row of its own when that is too short).
    int step = int(std::min(s->step, n == 0 ? 0 : n - 1)) + 1;  // shown 1-based, as the inspector
    ImGui::SameLine();
    if (ImGui::GetContentRegionAvail().x < ImGui::GetFontSize() * 12.0f) ImGui::NewLine();
    ImGui::SetNextItemWidth(-1.0f);
    char fmt[96];
    std::snprintf(fmt, sizeof fmt, "step %%d of %zu", n);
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
        if (ImGui::SliderFloat("##speed", &s->playback.speed, 0.25f, 100000.0f, "%.4g /s", ImGuiSliderFlags_Logarithmic)) edited = true;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("playback speed, in the unit at the right (. faster, , slower)");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
        int unit = int(s->playback.unit);
        if (ImGui::Combo("##unit", &unit, "pixels\0scanlines\0polygons\0")) {
            s->playback.unit = StepUnit(unit);
            edited = true;
        }
        ImGui::SameLine();
    }
    if (status.busy) {
        ImGui::ProgressBar(status.progress, ImVec2(ImGui::GetFontSize() * 14.0f, 0), status.stage.c_str());
        ImGui::SameLine();
    }
    const char* tabs[] = {"1 Step", "2 Compare", "3 Mach bands"};
    for (int i = 0; i < 3; ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(tabs[i], int(s->tab) == i)) {
            s->tab = Tab(i);
            edited = true;
        }
    }
    ImGui::SameLine();
    if (ImGui::Button(s->presentation ? "Desk mode (P)" : "Presentation (P)")) handle_key(Key::presentation, s, rec);
    ImGui::SameLine();
    if (ImGui::Button("Keys (?)")) s->show_help = !s->show_help;
    if (!s->message.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", s->message.c_str());
    }
    return edited;
}

bool SceneControlsPanel(SceneControls* c, const Snapshot& snap) {
    bool edited = false;
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 4.5f);
    int method = int(c->method);
    if (ImGui::Combo("method", &method, "flat\0Gouraud\0Phong\0colour (position)\0")) {
        c->method = Method(method);
        edited = true;
    }
    int form = int(c->lighting);
    if (ImGui::Combo("model", &form, "OpenGL fixed function\0deck GLSL shader\0deck shader, clamped\0")) {
        c->lighting = LightingForm(form);
        edited = true;
    }
    ImGui::Separator();
    ImGui::TextUnformatted(c->light_in_world ? "Light 0 position (world)" : "Light 0 position (eye)");
    edited |= ImGui::DragFloat3("xyz", &c->light_position.x, 0.02f, -10.0f, 10.0f, "%.2f");
    bool directional = c->light_position.w == 0.0f;
    if (ImGui::Checkbox("directional (w = 0)", &directional)) {
        c->light_position.w = directional ? 0.0f : 1.0f;
        edited = true;
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Material");
    edited |= ImGui::ColorEdit3("kd", &c->kd.x, ImGuiColorEditFlags_Float);
    edited |= ImGui::ColorEdit3("ks", &c->ks.x, ImGuiColorEditFlags_Float);
    edited |= ImGui::SliderFloat("ns", &c->ns, 0.0f, 128.0f, "%.1f");
    ImGui::Separator();
    int viewer = c->local_viewer ? 1 : 0;
    ImGui::TextUnformatted("Viewer");
    if (ImGui::RadioButton("infinite", viewer == 0)) viewer = 0;
    ImGui::SameLine();
    if (ImGui::RadioButton("local", viewer == 1)) viewer = 1;
    if ((viewer == 1) != c->local_viewer) {
        c->local_viewer = viewer == 1;
        edited = true;
    }
    int flat = int(c->flat_vertex);
    if (ImGui::Combo("flat at", &flat, "last vertex (GL)\0first vertex\0centroid\0")) {
        c->flat_vertex = FlatVertex(flat);
        edited = true;
    }
    if (c->is_gaussian) {
        ImGui::Separator();
        ImGui::TextUnformatted("Gaussian mesh (the deck: 40 and 400)");
        int size = c->mesh_size;
        ImGui::SliderInt("cells", &size, 40, 400, "%d per side", ImGuiSliderFlags_AlwaysClamp);
        // Rebuilding a 400x400 mesh per slider tick is wasteful: apply when released.
        if (ImGui::IsItemDeactivatedAfterEdit() || (!ImGui::IsItemActive() && size != c->mesh_size)) {
            c->mesh_size = size;
            edited = true;
        }
        const NormalOption options[] = {NormalOption::deck_vertex, NormalOption::deck_face, NormalOption::analytic,
                                        NormalOption::average, NormalOption::area_weighted, NormalOption::angle_weighted,
                                        NormalOption::face};
        if (ImGui::BeginCombo("normals", to_string(c->normals))) {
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
        ImGui::TextWrapped("Scene error: %s", snap.scene_error.c_str());
    }
    if (!snap.trace_error.empty()) {
        ImGui::Spacing();
        ImGui::TextWrapped("No recording (stepping off): %s", snap.trace_error.c_str());
    }
    if (snap.scene) {
        ImGui::Spacing();
        ImGui::TextDisabled("%zu polygons, %dx%d pixels", snap.scene->mesh.polygons.size(), snap.scene->viewport.width,
                            snap.scene->viewport.height);
    }
    return edited;
}

}  // namespace shadestep::ui
