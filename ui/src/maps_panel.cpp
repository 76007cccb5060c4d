#include "shadestep/ui/maps_panel.hpp"

#include "figures/map_figure.hpp"
#include "figures/words.hpp"
#include "shadestep/ui/imgui_canvas.hpp"
#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace shadestep::ui {

namespace {

constexpr MapQuantity kQuantities[] = {MapQuantity::N_dot_L, MapQuantity::N_dot_H, MapQuantity::N_dot_H_ns, MapQuantity::diffuse,
                                       MapQuantity::specular, MapQuantity::kaIa, MapQuantity::clamp, MapQuantity::w4,
                                       MapQuantity::difference};
constexpr Method kMethods[] = {Method::flat, Method::gouraud, Method::phong, Method::color};

// The quantity's name in the combo: the map's own label without its channel.
std::string quantity_label(const MapSpec& spec, Language lang) {
    MapSpec s = spec;
    s.channel = MapChannel::mean;
    std::string l = fig::map_label(s, lang);
    if (colour_quantity(s.quantity)) l = l.substr(0, l.rfind(", "));
    return l;
}

// The controls: the quantity, a colour quantity's channel, a difference's two methods.
void controls(MapsView* view, Language lang) {
    MapSpec& spec = view->spec;
    const float w = ImGui::GetFontSize() * 16.0f;
    ImGui::SetNextItemWidth(w);
    if (ImGui::BeginCombo(tr(lang, Text::maps_quantity), quantity_label(spec, lang).c_str())) {
        for (MapQuantity q : kQuantities) {
            MapSpec s = spec;
            s.quantity = q;
            if (ImGui::Selectable(quantity_label(s, lang).c_str(), q == spec.quantity)) spec.quantity = q;
        }
        ImGui::EndCombo();
    }
    if (spec.quantity == MapQuantity::difference) {
        const auto method_combo = [&](Text label, Method* m) {
            ImGui::SameLine();
            ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
            if (ImGui::BeginCombo(tr(lang, label), method_label(*m, lang))) {
                for (Method k : kMethods)
                    if (ImGui::Selectable(method_label(k, lang), k == *m)) *m = k;
                ImGui::EndCombo();
            }
        };
        method_combo(Text::maps_first, &spec.a);
        method_combo(Text::maps_second, &spec.b);
    }
    if (colour_quantity(spec.quantity)) {
        const char* names[] = {fig::word(lang, fig::W::map_channel_mean), "r", "g", "b"};
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
        int ch = int(spec.channel);
        if (ImGui::Combo(tr(lang, Text::maps_channel), &ch, names, 4)) spec.channel = MapChannel(ch);
    }
}

// The map of what the panel asks for: the finished one taken, a new one started when the scene
// or the quantity changed and none is being computed (a drag waits for the one under way).
void update(MapsCache* c, const std::shared_ptr<const Scene>& scene, const MapSpec& spec) {
    if (c->pending && c->pending->result.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        Result<TermMap> r = c->pending->result.get();
        c->scene = c->pending->scene;
        c->spec = c->pending->spec;
        c->error = r ? std::string() : r.error().reason;
        c->map = r ? std::make_shared<const TermMap>(std::move(*r)) : nullptr;
        c->pending.reset();
    }
    if (!scene || c->pending || (c->scene == scene && c->spec == spec)) return;
#ifdef __EMSCRIPTEN__
    const std::launch policy = std::launch::deferred;  // the page has no threads: computed on the next poll
#else
    const std::launch policy = std::launch::async;
#endif
    c->pending = std::make_unique<MapsCache::Pending>();
    c->pending->scene = scene;
    c->pending->spec = spec;
    c->pending->result = std::async(policy, [scene, spec] { return compute_term_map(*scene, spec); });
#ifdef __EMSCRIPTEN__
    c->pending->result.wait();
#endif
}

// The image, as large as the panel allows beside the scale; the pixel under the cursor.
void map_image(const TermMap& map, const Texture& tex, ImVec2 avail, MapsView* view) {
    const float aspect = map.height > 0 ? float(map.width) / float(map.height) : 1.0f;
    const float h = std::max(1.0f, std::min(avail.y, avail.x / aspect)), w = h * aspect;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::Image(tex.id, ImVec2(w, h));
    view->hover_valid = false;
    if (!ImGui::IsItemHovered()) return;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const float s = w / float(map.width);
    const int x = int(std::floor((mouse.x - p.x) / s)), y = map.height - 1 - int(std::floor((mouse.y - p.y) / s));
    if (x < 0 || y < 0 || x >= map.width || y >= map.height) return;
    view->hover_valid = true;
    view->hover_x = x;
    view->hover_y = y;
    // The hovered pixel outlined when it is large enough to see.
    if (s >= 3.0f) {
        const ImVec2 a(p.x + float(x) * s, p.y + float(map.height - 1 - y) * s);
        ImGui::GetWindowDrawList()->AddRect(a, ImVec2(a.x + s, a.y + s), IM_COL32(255, 255, 255, 255));
    }
}

// Right of the image: the quantity, the colour bar, the range, the counts, what the values are,
// and the value under the cursor.
void scale_column(const TermMap& map, const MapsView& view, Language lang, float width) {
    const MapScale scale = map_scale(map);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
    ImGui::TextUnformatted(fig::map_label(map.spec, lang).c_str());
    // The hovered value first: it changes as the cursor moves and must not jump down the column.
    if (view.hover_valid) {
        const std::optional<double> v = map.at(view.hover_x, view.hover_y);
        const std::string value = v ? fig::map_number(*v, scale, lang) : tr(lang, Text::maps_no_polygon);
        ImGui::TextUnformatted(format(tr(lang, Text::maps_hover), view.hover_x, view.hover_y, value.c_str()).c_str());
    } else {
        ImGui::TextDisabled("%s", tr(lang, Text::maps_hover_hint));
    }
    const float fs = ImGui::GetFontSize();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float bar_h = std::max(fs * 6.0f, std::min(fs * 16.0f, ImGui::GetContentRegionAvail().y * 0.45f));
    ImGuiCanvas canvas(ImGui::GetWindowDrawList());
    fig::Font f;
    f.size = fs;
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
    const fig::Color ink{std::uint8_t(text & 0xFF), std::uint8_t((text >> 8) & 0xFF), std::uint8_t((text >> 16) & 0xFF), 255};
    const fig::Rect bar{p.x, p.y + fs * 0.5, fs * 1.4, bar_h};
    fig::draw_color_bar(canvas, bar, scale, lang, f, ink);
    ImGui::Dummy(ImVec2(float(bar.w + fig::color_bar_labels_width(canvas, scale, lang, f)), bar_h + fs));
    // Wrapped at the column's edge (the wrap position pushed above).
    const auto line = [](const std::string& t, bool dim) {
        if (dim) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", t.c_str());
        if (dim) ImGui::PopStyleColor();
    };
    line(subst(fig::word(lang, fig::W::map_range), {fig::map_number(map.min, scale, lang), fig::map_number(map.max, scale, lang)}), false);
    line(subst(fig::word(lang, fig::W::map_covered, (long long)map.covered_count), {std::to_string(map.covered_count)}), false);
    if (lighting_quantity(map.spec.quantity))
        line(subst(fig::word(lang, fig::W::map_saturated, (long long)map.saturated_count), {std::to_string(map.saturated_count)}), false);
    line(fig::map_note(map.spec, lang), true);
    line(fig::word(lang, fig::W::map_background), true);
    ImGui::PopTextWrapPos();
}

}  // namespace

void MapsCache::wait() {
    if (pending && pending->result.valid()) pending->result.wait();
}
MapsCache::~MapsCache() { wait(); }

void MapsPanel(const MapsData& data, MapsView* view, MapsCache* cache) {
    const Language lang = data.lang;
    if (data.hidden != nullptr && data.hidden->map) {  // asked before it is told: no map, no control to make it
        WrappedText(tr(lang, Text::maps_after_answer));
        return;
    }
    controls(view, lang);
    const Snapshot& snap = *data.snapshot;
    update(cache, snap.scene, view->spec);
    const bool stale = cache->pending || cache->scene != snap.scene || !(cache->spec == view->spec);
    if (stale) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", tr(lang, Text::maps_computing));
    }
    if (!cache->error.empty() && cache->spec == view->spec) {
        WrappedText(format(tr(lang, Text::maps_error), cache->error.c_str()));
        return;
    }
    if (!cache->map) {
        if (!snap.scene) DimWrappedText(tr(lang, Text::no_recording));
        return;
    }
    const TermMap& map = *cache->map;
    if (cache->uploaded != &map || !cache->texture) {
        cache->texture = data.textures->upload("term-map", term_map_image(map, map_scale(map), fig::kMapBackground));
        cache->uploaded = &map;
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float column = std::clamp(avail.x * 0.34f, ImGui::GetFontSize() * 12.0f, ImGui::GetFontSize() * 22.0f);
    const ImVec2 image_room(std::max(1.0f, avail.x - column - ImGui::GetStyle().ItemSpacing.x), std::max(1.0f, avail.y));
    map_image(map, cache->texture, image_room, view);
    ImGui::SameLine();
    ImGui::BeginGroup();
    scale_column(map, *view, lang, column);
    ImGui::EndGroup();
}

}  // namespace shadestep::ui
