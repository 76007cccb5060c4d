#include "shadestep/ui/workspace.hpp"

#include "shadestep/ui/controls_panel.hpp"
#include "shadestep/ui/inspector.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadestep::ui {

namespace {

// The panels tile the display without overlapping, so they draw no background of their own: the
// host clears the frame to the style's WindowBg (opaque in both themes), which llvmpipe does
// without shading a fragment. A 1280x800 frame's window backgrounds cost it about 7 ms of CPU.
constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                    ImGuiWindowFlags_NoBackground;

void place(ImVec2 pos, ImVec2 size) {
    ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(size, ImGuiCond_Always);
}

// At most one image goes to the GPU per frame (an 800x800 upload costs a few milliseconds in
// llvmpipe): when a render lands with five new images, they arrive over five frames instead of
// one long frame. Returns true when it uploaded something.
bool upload_images(const Snapshot& snap, TextureStore& textures, WorkspaceCache* cache) {
    for (std::size_t i = 0; i < 3; ++i) {
        const Framebuffer* img = snap.images[i].get();
        if (img == nullptr) continue;
        if (cache->uploaded[i] == img && cache->uploaded_generation[i] == snap.generation) continue;
        cache->images[i] = textures.upload(std::string("method-") + std::to_string(i), *img);
        cache->uploaded[i] = img;
        cache->uploaded_generation[i] = snap.generation;
        return true;
    }
    const Framebuffer* ref = snap.reference.image.get();
    if (ref == nullptr) {
        cache->reference = Texture{};
        cache->diff = Texture{};
        cache->uploaded_reference = nullptr;
        cache->diff_summary.clear();
        cache->diff_stats.reset();
        return false;
    }
    if (cache->uploaded_reference == ref && cache->reference_generation == snap.generation) {
        if (snap.diff && cache->diff_source != snap.diff.get()) {
            cache->diff = textures.upload("diff", *snap.diff);
            cache->diff_source = snap.diff.get();
            return true;
        }
        return false;
    }
    cache->reference = textures.upload("reference", *ref);
    cache->uploaded_reference = ref;
    cache->reference_generation = snap.generation;
    cache->diff = Texture{};
    cache->diff_source = nullptr;
    cache->diff_summary = snap.diff_summary;
    cache->diff_stats = snap.diff_stats;
    return true;
}

// The stage draws the partial image as a texture when zoomed out, and also when more cells are
// visible than a draw list's 16-bit indices hold (kMaxStageCells): then it needs the upload.
// From the last frame's canvas, so 2000 cells early rather than late.
bool stage_needs_texture(const StageView& v, const Framebuffer& image) {
    if (v.zoom < v.cell_threshold) return true;
    const float scale = v.transform.scale > 0.0f ? v.transform.scale : v.zoom;
    const double w = std::min<double>(image.width, double(v.canvas_max.x - v.canvas_min.x) / double(scale) + 2.0);
    const double h = std::min<double>(image.height, double(v.canvas_max.y - v.canvas_min.y) / double(scale) + 2.0);
    return w * h > double(kMaxStageCells - 2000);
}

// What the panels draw, from the session's snapshot and the uploaded textures (the window's
// workspace and the export's figures build them alike).
StageData stage_data(const Traced* traced, const AppState& s, const WorkspaceCache& cache) {
    StageData data;
    data.traced = traced;
    data.partial = traced ? &cache.partial.image() : nullptr;
    data.step = s.step;
    data.partial_texture = cache.partial_texture;
    data.lang = s.lang;
    return data;
}

CompareData compare_data(const Snapshot& snap, const WorkspaceCache& cache, Language lang) {
    CompareData d;
    d.lang = lang;
    d.snapshot = &snap;
    d.images = cache.images;
    d.reference = cache.reference;
    d.diff = cache.diff;
    d.diff_image = cache.diff ? snap.diff.get() : nullptr;
    d.diff_summary = cache.diff_summary;
    d.diff_stats = cache.diff_stats;
    return d;
}

MachData mach_data(const Snapshot& snap, const Recording* rec, std::size_t step, const WorkspaceCache& cache) {
    MachData d;
    d.snapshot = &snap;
    d.images = cache.images;
    if (rec) {
        const StepContext ctx = context_of(*rec, step);
        if (ctx.scanline) {
            d.current_row = rec->scanline_row(*ctx.scanline);
        } else if (ctx.polygon) {
            // On the polygon itself (before its scanlines): the row through its middle.
            const PolygonTrace p = rec->polygon(*ctx.polygon);
            if (p.scanline_count > 0) d.current_row = rec->scanline_row(p.first_scanline + p.scanline_count / 2);
        }
        if (ctx.pixel) d.current_x = int(rec->pixels[*ctx.pixel].x);
    }
    return d;
}

void help_window(AppState* s) {
    if (!s->show_help) return;
    const ImVec2 ds = ImGui::GetIO().DisplaySize;
    const std::vector<KeyHelp> keys = key_help(s->lang);
    // Presentation text at 2x or 3x makes the table taller than a 1280x800 display: it is then
    // drawn smaller, to fit (the lecturer reads it, not the room); what still does not fit scrolls.
    const ImGuiStyle& st = ImGui::GetStyle();
    const float row = ImGui::GetTextLineHeight() + st.CellPadding.y * 2 + 1;
    const float height = float(keys.size()) * row + ImGui::GetFrameHeight() + st.WindowPadding.y * 2;
    const float fit = std::clamp(ds.y * 0.86f / height, 0.5f, 1.0f);
    ImGui::SetNextWindowPos(ImVec2(ds.x / 2, ds.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(ds.x * 0.98f, ds.y * 0.98f));
    ImGui::SetNextWindowBgAlpha(0.97f);
    if (ImGui::Begin(tr(s->lang, Text::window_keys), &s->show_help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::SetWindowFontScale(fit);
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (const KeyHelp& k : keys) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(k.keys);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(k.action);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace

void Workspace(Session& session, AppState* s, TextureStore& textures, WorkspaceCache* cache, LessonPlayer* lesson) {
    session.poll();
    // A copy: a lesson step opened during this frame (a key, a button) replaces the session's
    // view, and this frame keeps drawing the images it started with.
    const Snapshot snap = session.view();
    const Traced* traced = snap.traced.get();
    const Recording* rec = traced ? &traced->recording : nullptr;

    // Keys queued by the app. While the keyboard drives the widgets (Tab), only Tab and F11 are
    // the app's: the others are ImGui's navigation keys.
    for (Key k : s->pending_keys) {
        if (s->keyboard_controls && k != Key::keyboard_controls && k != Key::fullscreen) continue;
        if (k == Key::save_state) {
            const std::filesystem::path path = s->state_path.empty() ? std::filesystem::path("shadestep-state.json") : s->state_path;
            const Result<bool> r = save_state_file(path, *s, session.path(), session.controls());
            s->message = r ? format(tr(s->lang, Text::message_state_saved), path.string().c_str()) : r.error().message();
            continue;
        }
        if (lesson != nullptr) {
            if (k == Key::next_lesson_step) lesson->next_step(session, s);
            if (k == Key::previous_lesson_step) lesson->previous_step(session, s);
            if (k == Key::next_lesson) lesson->next_lesson(session, s);
            if (k == Key::previous_lesson) lesson->previous_lesson(session, s);
        }
        handle_key(k, s, rec);
    }
    s->pending_keys.clear();
    if (lesson != nullptr) lesson->update(session, s);
    ImGuiIO& io = ImGui::GetIO();
    // ImGui asserts when keyboard navigation is on without a key map (a headless renderer has none).
    if (s->keyboard_controls && io.KeyMap[ImGuiKey_Space] != -1) io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
    else io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
    // Tab just pressed: the controls take the focus, this frame and the next (a window that
    // appears for the first time this frame takes the focus after them).
    if (s->keyboard_controls && !cache->keyboard_controls) cache->focus_controls = 2;
    if (!s->keyboard_controls) cache->focus_controls = 0;
    cache->keyboard_controls = s->keyboard_controls;
    const bool focus_controls = cache->focus_controls > 0;
    if (focus_controls) --cache->focus_controls;

    // Playback and the step's bounds.
    if (rec != nullptr) {
        s->step = advance(*rec, std::min(s->step, last_step(*rec)), &s->playback, double(ImGui::GetIO().DeltaTime));
        s->step = std::min(s->step, last_step(*rec));
        cache->partial.update(*traced, snap.generation, s->step);
    }
    const bool uploaded = upload_images(snap, textures, cache);

    const ImVec2 ds = ImGui::GetIO().DisplaySize;
    const float font = ImGui::GetFontSize();
    float top = 0.0f;
    if (s->panels.toolbar) {
        ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(ds.x, 0.0f), ImGuiCond_Always);
        ImGui::Begin("shadestep", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize);
        TransportBar(rec, session.status(), s);
        cache->toolbar_height = ImGui::GetWindowHeight();
        ImGui::End();
        top = cache->toolbar_height;
    }
    float left = 0.0f;
    if (s->panels.controls) {
        const float w = std::clamp(ds.x * 0.22f, font * 15.0f, font * 24.0f);
        place(ImVec2(0, top), ImVec2(w, ds.y - top));
        if (focus_controls) ImGui::SetNextWindowFocus();
        ImGui::Begin(tr(s->lang, Text::window_controls), nullptr, kFixed);
        SceneControls c = session.controls();
        if (snap.scene) WrappedText(snap.scene->name);
        if (SceneControlsPanel(&c, snap, s->lang)) session.set_controls(c);
        ImGui::End();
        left = w;
    }
    float right = 0.0f;
    if (lesson != nullptr && lesson->has_lesson() && s->panels.lesson) {
        const float w = std::clamp(ds.x * 0.26f, std::min(font * 16.0f, ds.x * 0.4f), font * 30.0f);
        place(ImVec2(ds.x - w, top), ImVec2(w, ds.y - top));
        ImGui::Begin(tr(s->lang, Text::window_lesson), nullptr, kFixed);
        LessonPanel(*lesson, session, s);
        ImGui::End();
        right = w;
    }
    const ImVec2 main_pos(left, top), main_size(std::max(1.0f, ds.x - left - right), ds.y - top);

    if (s->tab == Tab::step) {
        float stage_w = main_size.x;
        if (s->panels.inspector) stage_w = std::floor(main_size.x * (s->presentation ? 0.42f : 0.52f));
        place(main_pos, ImVec2(stage_w, main_size.y));
        ImGui::Begin(tr(s->lang, Text::window_stage), nullptr, kFixed);
        {
            // Header widgets, wrapping to a new line rather than running off the panel.
            auto next = [](const char* label, float extra) {
                ImGui::SameLine();
                const float w = ImGui::CalcTextSize(label, nullptr, true).x + extra;
                if (ImGui::GetContentRegionAvail().x < w) ImGui::NewLine();
            };
            const float box = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x;
            int mode = int(s->stage.mode);
            const Language lang = s->lang;
            if (ImGui::RadioButton(tr(lang, Text::stage_polygon), mode == 0)) mode = 0;
            next(tr(lang, Text::stage_whole_mesh), box);
            if (ImGui::RadioButton(tr(lang, Text::stage_whole_mesh), mode == 1)) mode = 1;
            if (mode != int(s->stage.mode)) {
                s->stage.mode = StageMode(mode);
                s->stage.zoom = 0.0f;
            }
            next(tr(lang, Text::stage_grid), box);
            ImGui::Checkbox(tr(lang, Text::stage_grid), &s->stage.grid);
            next(tr(lang, Text::stage_overlays), box);
            ImGui::Checkbox(tr(lang, Text::stage_overlays), &s->stage.overlays);
            next(tr(lang, Text::stage_fit), ImGui::GetStyle().FramePadding.x * 2);
            if (ImGui::Button(tr(lang, Text::stage_fit))) s->stage.zoom = 0.0f;
            const std::string zoom = format(tr(lang, Text::stage_px_per_cell), 100.0);
            next(zoom.c_str(), 0);
            ImGui::TextDisabled(tr(lang, Text::stage_px_per_cell), double(s->stage.zoom));
            if (s->stage.hovered_valid && rec) {
                const Rgba8 c = traced->image.at(s->stage.hovered_x, s->stage.hovered_y);
                char buf[64];
                std::snprintf(buf, sizeof buf, "(%d, %d) = %d %d %d", s->stage.hovered_x, s->stage.hovered_y, c.r, c.g, c.b);
                next(buf, 0);
                ImGui::TextUnformatted(buf);
            }
            if (traced && stage_needs_texture(s->stage, traced->image) && cache->partial_uploaded != cache->partial.revision() &&
                (!uploaded || cache->partial_uploaded == ~std::uint64_t(0))) {
                cache->partial_texture = textures.upload("partial", cache->partial.image());
                cache->partial_uploaded = cache->partial.revision();
            }
            const StageData data = stage_data(traced, *s, *cache);
            if (!traced && !snap.trace_error.empty()) {
                WrappedTextF(tr(lang, Text::no_recording), snap.trace_error.c_str());
            }
            const StageResult r = StagePanel(data, &s->stage);
            if (r.jump_to) {
                s->step = *r.jump_to;
                s->playback.playing = false;
            }
        }
        ImGui::End();
        if (s->panels.inspector) {
            place(ImVec2(main_pos.x + stage_w, main_pos.y), ImVec2(main_size.x - stage_w, main_size.y));
            ImGui::Begin(tr(s->lang, Text::window_inspector), nullptr, kFixed | ImGuiWindowFlags_HorizontalScrollbar);
            InspectorData d;
            d.traced = traced;
            d.scene = snap.scene.get();
            d.controls = snap.controls;
            d.step = s->step;
            d.picked = s->stage.picked;
            d.lang = s->lang;
            InspectorPanel(d, &s->inspector);
            ImGui::End();
        }
    } else if (s->tab == Tab::compare) {
        place(main_pos, main_size);
        ImGui::Begin(tr(s->lang, Text::window_compare), nullptr, kFixed);
        ComparePanel(compare_data(snap, *cache, s->lang), &s->compare);
        ImGui::End();
    } else {
        place(main_pos, main_size);
        ImGui::Begin(tr(s->lang, Text::window_mach), nullptr, kFixed);
        s->mach.compact = s->presentation;
        MachData md = mach_data(snap, rec, s->step, *cache);
        md.lang = s->lang;
        MachPanel(md, &s->mach);
        ImGui::End();
    }
    help_window(s);
}

}  // namespace shadestep::ui
