#include "shadestep/ui/workspace.hpp"

#include "shadestep/ui/controls_panel.hpp"
#include "shadestep/ui/error_words.hpp"
#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/inspector.hpp"
#include "shadestep/ui/key_table.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: leaving widget mode ends an edit

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace shadestep::ui {

namespace {

// The panels tile the display without overlapping, so they draw no background of their own: the
// host clears the frame to the style's WindowBg (opaque in both themes), which llvmpipe does
// without shading a fragment. What the window backgrounds cost: ui/README.md, "Frame times".
constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                    ImGuiWindowFlags_NoBackground;

void place(ImVec2 pos, ImVec2 size) {
    ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(size, ImGuiCond_Always);
}

// At most one image goes to the GPU per frame (uploads are what the longest frames spend: ui/README.md,
// "Frame times", `shadestep-view --frame-times`): when a render lands with five new images, they
// arrive over five frames instead of one long frame. Returns true when it uploaded something.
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

// The current method's image while its recording is made, for the stage:
// a copy whose clear-colour pixels are transparent, so it sits on the stage's background like the
// recording's partial image (whose unwritten pixels are transparent) before and after it, in the
// stage's own framing. Uploaded once per image, whatever else went up this frame.
const Texture* stage_still(const Snapshot& snap, TextureStore& textures, WorkspaceCache* cache) {
    if (!snap.image) return nullptr;
    if (cache->still_source != snap.image.get() || cache->still_generation != snap.generation || !cache->still) {
        const Rgba8 clear = snap.scene ? to_rgba8(snap.scene->clear_color) : Rgba8{0, 0, 0, 0};
        cache->still_buffer = *snap.image;
        for (Rgba8& c : cache->still_buffer.color)
            if (c == clear) c.a = 0;
        cache->still = textures.upload("stage-still", cache->still_buffer);
        cache->still_source = snap.image.get();
        cache->still_generation = snap.generation;
    }
    return &cache->still;
}
// A re-render that takes longer than this dims the image the stage still shows (a drag's quick
// re-renders of a small scene do not flicker).
constexpr float kDimAfterSeconds = 0.25f;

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
StageData stage_data(const Traced* traced, const ViewState& s, const WorkspaceCache& cache) {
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

// The row through the middle of what the recording covers (cached per recording).
int middle_row(const Snapshot& snap, const Recording& rec, WorkspaceCache* cache) {
    if (cache->middle_row_generation != snap.generation || cache->middle_row_count != rec.step_count()) {
        int lo = 1 << 30, hi = -1;
        for (const ScanlineRecord& sl : rec.scanline_records()) {
            if (sl.x_end <= sl.x_begin) continue;
            lo = std::min(lo, int(sl.y));
            hi = std::max(hi, int(sl.y));
        }
        cache->middle_row = hi >= lo ? (lo + hi) / 2 : 0;
        cache->middle_row_generation = snap.generation;
        cache->middle_row_count = rec.step_count();
    }
    return cache->middle_row;
}

MachData mach_data(const Snapshot& snap, const Recording* rec, std::size_t step, WorkspaceCache& cache) {
    MachData d;
    d.snapshot = &snap;
    d.images = cache.images;
    if (rec) {
        const StepContext ctx = context_of(*rec, step);
        // At End (the whole picture drawn) the row crosses the object's middle, not the last
        // scanline drawn (often the object's edge, a background row).
        if (!rec->empty() && step >= last_step(*rec)) {
            d.current_row = middle_row(snap, *rec, &cache);
        } else if (ctx.scanline) {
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

// The scene's name with what the controls changed since it was written: the Gaussian's "40x40"
// becomes the mesh size shown, the method and the normal option the ones rendered ("deck
// triangle, gouraud" under flat says "flat").
std::string scene_label(const std::string& name, const SceneControls& c) {
    std::string out = name;
    auto replace_word = [&](const std::string& from, const std::string& to) {
        for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size())) {
            const bool start = at == 0 || !std::isalnum(static_cast<unsigned char>(out[at - 1]));
            const bool end = at + from.size() >= out.size() || !std::isalnum(static_cast<unsigned char>(out[at + from.size()]));
            if (start && end) out.replace(at, from.size(), to);
            else at += 1;
        }
    };
    if (c.is_gaussian) {
        for (std::size_t i = 0; i + 2 < out.size(); ++i) {  // the first "NxN"
            if (!std::isdigit(static_cast<unsigned char>(out[i])) || (i > 0 && std::isalnum(static_cast<unsigned char>(out[i - 1])))) continue;
            std::size_t j = i;
            while (j < out.size() && std::isdigit(static_cast<unsigned char>(out[j]))) ++j;
            if (j >= out.size() || out[j] != 'x') continue;
            std::size_t k = j + 1;
            while (k < out.size() && std::isdigit(static_cast<unsigned char>(out[k]))) ++k;
            if (k == j + 1) continue;
            const std::string size = std::to_string(c.mesh_size);
            out.replace(i, k - i, size + "x" + size);
            break;
        }
        for (NormalOption o : {NormalOption::deck_vertex, NormalOption::deck_face, NormalOption::analytic, NormalOption::average,
                               NormalOption::area_weighted, NormalOption::angle_weighted, NormalOption::face}) {
            if (o != c.normals) replace_word(std::string(to_string(o)) + " normals", std::string(to_string(c.normals)) + " normals");
        }
    }
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        if (m != c.method) replace_word(to_string(m), to_string(c.method));
    }
    return out;
}

struct Rect {
    ImVec2 min{0, 0}, max{0, 0};
    ImVec2 size() const { return ImVec2(std::max(0.0f, max.x - min.x), std::max(0.0f, max.y - min.y)); }
};
constexpr float kStagePadding = 4.0f;  // the presentation stage's padding, whatever the text size

// Where each panel goes (an empty rect: not shown).
//  Desk: the toolbar across the top; scene controls on the left, the lesson on the right; in
//    between the tab's panels (Step: stage and inspector side by side).
//  Presentation: the room sees the stage. It takes the left 56% of the window at full height (its
//    size does not depend on the text size); a right-hand column holds the toolbar, the lesson
//    (60% of what the toolbar leaves: at 1280x720 and 2x it shows several lines of the lesson's
//    text under its title) and the inspector, one above the other. The scene controls (C, Tab) sit left of the stage
//    when shown. Compare and Mach bands take the stage's place (the whole width under the
//    toolbar when no lesson is open).
//  Small projectors (under kSmallDisplayHeight pixels: 1280x720, 1024x768, 1366x768, 1280x800):
//    the toolbar spans the whole width (two or three rows instead of four in the column: the
//    stage, whose 4:3 lesson grids are limited by its width, loses no cell size), and the lesson
//    takes kSmallLessonShare of the column, so its text gets at least 40% of the column's height
//    under the lesson's title at text scale 2 (tests/ui/test_small_projectors.cpp).
constexpr float kSmallDisplayHeight = 900.0f;
constexpr float kLessonShare = 0.6f, kSmallLessonShare = 0.82f;
struct Layout {
    Rect toolbar, controls, lesson, main, stage, inspector;
    Rect panes;  // narrow screens: the row of tabs
};

//  Narrow screens (under kNarrowWidth pixels wide: a phone, a narrow window): one column. The
//    toolbar across the top, a row of tabs (kPaneTabs, wrapping onto more rows when they do not
//    fit), and the tab's pane (UiModes::pane) filling the rest. Adding a pane is one line of
//    kPaneTabs and its place in narrow_layout.
constexpr float kNarrowWidth = 800.0f;
struct PaneTab {
    Pane pane;
    Text label;
};
constexpr PaneTab kPaneTabs[] = {
    {Pane::stage, Text::window_stage},     {Pane::lesson, Text::window_lesson}, {Pane::inspector, Text::window_inspector},
    {Pane::compare, Text::window_compare}, {Pane::mach, Text::window_mach},     {Pane::maps, Text::window_maps},
    {Pane::controls, Text::window_controls},
};
bool narrow_display(ImVec2 ds) { return ds.x < kNarrowWidth; }
bool pane_shown(Pane p, bool lesson) { return p != Pane::lesson || lesson; }

// The tabs' rows at width `width` (the buttons wrap as SameLineIfFits wraps them): their height.
float pane_tabs_height(Language lang, float width, bool lesson) {
    const ImGuiStyle& st = ImGui::GetStyle();
    const float room = std::max(1.0f, width - 2.0f * st.WindowPadding.x);
    int rows = 1;
    float x = 0.0f;
    for (const PaneTab& t : kPaneTabs) {
        if (!pane_shown(t.pane, lesson)) continue;
        const float w = ImGui::CalcTextSize(tr(lang, t.label), nullptr, true).x + 2.0f * st.FramePadding.x;
        if (x > 0.0f && x + st.ItemSpacing.x + w > room) {
            ++rows;
            x = 0.0f;
        }
        x += (x > 0.0f ? st.ItemSpacing.x : 0.0f) + w;
    }
    return std::ceil(float(rows) * ImGui::GetFrameHeight() + float(rows - 1) * st.ItemSpacing.y + 2.0f * st.WindowPadding.y);
}

Layout narrow_layout(const UiModes& m, Language lang, ImVec2 ds, float toolbar_height, bool lesson) {
    Layout l;
    l.toolbar = Rect{ImVec2(0, 0), ImVec2(ds.x, toolbar_height)};
    const float tabs = std::min(pane_tabs_height(lang, ds.x, lesson), std::max(0.0f, ds.y - toolbar_height));
    l.panes = Rect{ImVec2(0, toolbar_height), ImVec2(ds.x, toolbar_height + tabs)};
    const Rect pane{ImVec2(0, l.panes.max.y), ImVec2(ds.x, std::max(l.panes.max.y, ds.y))};
    switch (m.pane) {
        case Pane::stage: l.stage = l.main = pane; break;
        case Pane::lesson: l.lesson = pane; break;
        case Pane::inspector: l.inspector = pane; break;
        case Pane::compare:
        case Pane::mach:
        case Pane::maps: l.main = pane; break;
        case Pane::controls: l.controls = pane; break;
    }
    return l;
}

// `ds`: the display less the host's reserved strip (AppState::reserved_bottom).
Layout layout(const AppState& a, ImVec2 ds, float font, float toolbar_height, bool lesson) {
    const ViewState& s = a.view;
    if (narrow_display(ds)) return narrow_layout(a.modes, s.lang, ds, toolbar_height, lesson);
    Layout l;
    float left = 0.0f;
    if (s.panels.controls) {
        const float w = std::min(std::clamp(ds.x * 0.22f, font * 15.0f, font * 24.0f), ds.x * 0.4f);
        left = w;
    }
    // The column needs something in it besides the toolbar: the inspector or the lesson.
    const bool column = s.presentation && ((s.tab == Tab::step && s.panels.inspector) || lesson);
    if (column) {
        const bool small = ds.y < kSmallDisplayHeight;
        const float column_w = std::floor(ds.x * 0.44f), column_x = ds.x - column_w;
        const float top = s.panels.toolbar ? std::min(toolbar_height, ds.y * 0.5f) : 0.0f;
        const float under_bar = small ? top : 0.0f;  // where the stage and the controls start
        l.toolbar = Rect{ImVec2(small ? 0.0f : column_x, 0), ImVec2(ds.x, top)};
        l.controls = s.panels.controls ? Rect{ImVec2(0, under_bar), ImVec2(left, ds.y)} : Rect{};
        l.main = Rect{ImVec2(left, under_bar), ImVec2(column_x, ds.y)};
        const bool inspector = s.tab == Tab::step && s.panels.inspector;
        const float share = small ? kSmallLessonShare : kLessonShare;
        const float split = lesson && inspector ? std::floor(top + (ds.y - top) * share) : lesson ? ds.y : top;
        if (lesson) l.lesson = Rect{ImVec2(column_x, top), ImVec2(ds.x, split)};
        if (inspector) l.inspector = Rect{ImVec2(column_x, split), ImVec2(ds.x, ds.y)};
        l.stage = l.main;
        return l;
    }
    const float top = s.panels.toolbar ? toolbar_height : 0.0f;
    l.toolbar = Rect{ImVec2(0, 0), ImVec2(ds.x, top)};
    if (s.panels.controls) l.controls = Rect{ImVec2(0, top), ImVec2(left, ds.y)};
    float right = 0.0f;
    if (lesson) {
        right = std::clamp(ds.x * 0.26f, std::min(font * 16.0f, ds.x * 0.4f), font * 30.0f);
        l.lesson = Rect{ImVec2(ds.x - right, top), ImVec2(ds.x, ds.y)};
    }
    l.main = Rect{ImVec2(left, top), ImVec2(std::max(left + 1.0f, ds.x - right), ds.y)};
    l.stage = l.main;
    if (s.tab == Tab::step && s.panels.inspector) {
        const float stage_w = std::floor(l.main.size().x * 0.5f);
        l.stage.max.x = l.main.min.x + stage_w;
        l.inspector = Rect{ImVec2(l.stage.max.x, top), l.main.max};
    }
    return l;
}

// Widget mode (Tab) is visible whatever panels are shown: a badge over the top right corner.
void widget_mode_badge(const AppState& s) {
    if (!s.modes.keyboard_controls) return;
    const char* text = tr(s.view.lang, Text::badge_widgets);
    const ImVec2 ds = ImGui::GetIO().DisplaySize;
    const float pad = ImGui::GetFontSize() * 0.4f;
    const float wrap = std::max(ImGui::GetFontSize() * 8.0f, ds.x * 0.5f - 2 * pad);
    const ImVec2 size = ImGui::CalcTextSize(text, nullptr, false, wrap);
    const ImVec2 max(ds.x - pad, pad + size.y + 2 * pad);
    const ImVec2 min(max.x - size.x - 2 * pad, pad);
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    dl->AddRectFilled(min, max, IM_COL32(230, 120, 0, 255), pad);
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(min.x + pad, min.y + pad), IM_COL32(0, 0, 0, 255), text, nullptr, wrap);
}

}  // namespace

RecordingPlace place_of(const Recording& rec, std::size_t step) {
    RecordingPlace p;
    if (rec.empty()) return p;
    step = std::min(step, last_step(rec));
    p.valid = true;
    p.step_count = rec.step_count();
    p.at_end = step == last_step(rec);
    p.fraction = double(step) / double(rec.step_count());
    const Step st = rec.step(step);
    p.kind = st.kind;
    std::optional<std::uint32_t> pixel;
    if (st.kind == StepKind::pixel) pixel = st.index;
    if (st.kind == StepKind::scanline) {
        const ScanlineSpan sl = rec.scanline_span(st.index);
        if (sl.pixel_count > 0) pixel = sl.first_pixel + sl.pixel_count / 2;
    }
    if (st.kind == StepKind::polygon && rec.pixel_count() > 0) {
        // The polygon's middle pixel (its pixels follow its step in order).
        const std::size_t next = move_step(rec, step, StepMove::next_polygon);
        const std::size_t end = next > step ? next : rec.step_count();
        std::vector<std::uint32_t> mine;
        for (std::size_t k = step + 1; k < end && mine.size() < 100000; ++k) {
            const Step sk = rec.step(k);
            if (sk.kind == StepKind::pixel) mine.push_back(sk.index);
        }
        if (!mine.empty()) pixel = mine[mine.size() / 2];
    }
    if (pixel) {
        p.has_pixel = true;
        p.x = int(rec.pixels[*pixel].x);
        p.y = rec.scanline_row(rec.pixels[*pixel].scanline);
    }
    return p;
}

std::size_t step_at_place(const Recording& rec, const RecordingPlace& p) {
    if (rec.empty() || !p.valid) return 0;
    if (p.at_end) return last_step(rec);
    std::optional<std::size_t> found;
    if (p.has_pixel) {
        for (int r = 0; r <= 16 && !found; ++r) {  // rings of growing radius around the pixel
            for (int dy = -r; dy <= r && !found; ++dy)
                for (int dx = -r; dx <= r && !found; ++dx)
                    if (std::max(std::abs(dx), std::abs(dy)) == r) found = step_for_pixel(rec, p.x + dx, p.y + dy);
        }
    }
    if (!found) return std::min(last_step(rec), std::size_t(p.fraction * double(rec.step_count())));
    const StepContext c = context_of(rec, *found);
    if (p.kind == StepKind::scanline && c.scanline) return rec.step_of(StepKind::scanline, *c.scanline);
    if (p.kind == StepKind::polygon && c.polygon) return rec.step_of(StepKind::polygon, *c.polygon);
    return *found;
}

namespace {

// Why R reveals nothing (Text::count: it reveals): the step has no exercise, its exercise waits
// for the step's recording (built the frame the render lands), or it is answered (solved or
// revealed) already. An exercise that hides nothing on screen (a choice of statements) reveals too.
Text reveal_refusal(const LessonPlayer& lesson, const ViewState& view) {
    const Lesson* l = lesson.lesson();
    if (l == nullptr || lesson.detached() || lesson.step() >= l->steps.size() || !l->steps[lesson.step()].exercise) return Text::message_no_exercise;
    const ExerciseView& ex = lesson.exercise;
    if (!ex.instance || ex.built_step != lesson.step() || ex.built_lesson != l) return Text::message_exercise_not_ready;
    const bool answered = view.solved_exercises.count(ex.instance->key) > 0 || view.revealed_exercises.count(ex.instance->key) > 0;
    return answered ? Text::message_exercise_answered : Text::count;
}

// The keys pressed since the last frame: stepping and view keys, the lesson's keys, S; F11 and
// F12 become the host's requests. While the keyboard drives the widgets (Tab), only Tab, Esc, F11
// and F12 are the app's: the others are ImGui's navigation keys. Returns true when a key hands
// the keyboard back to stepping.
bool apply_keys(std::span<const Key> keys, Session& session, AppState* s, LessonPlayer* lesson, const Recording* rec,
                FrameRequests* requests) {
    bool release_widgets = false;
    ViewState* view = &s->view;
    for (Key k : keys) {
        // The blank screen (clicker mode): any key brings the picture back and does nothing else.
        if (s->modes.blank) {
            s->modes.blank = false;
            continue;
        }
        // Clicker mode: the remote's PageDown / PageUp are the lesson's Enter / Backspace.
        const ClickerMeaning meaning = clicker_meaning(k, view->clicker);
        if (meaning == ClickerMeaning::next_lesson_step) k = Key::next_lesson_step;
        if (meaning == ClickerMeaning::previous_lesson_step) k = Key::previous_lesson_step;
        if (s->modes.keyboard_controls && k != Key::keyboard_controls && k != Key::escape && k != Key::fullscreen && k != Key::screenshot)
            continue;
        // Back to stepping (Esc, or Tab out of widget mode): no widget keeps the keyboard.
        if (k == Key::escape || (k == Key::keyboard_controls && s->modes.keyboard_controls)) release_widgets = true;
        if (k == Key::screenshot) requests->screenshot = true;
        if (k == Key::fullscreen) requests->toggle_fullscreen = !requests->toggle_fullscreen;
        if (k == Key::save_state) {
            const std::filesystem::path path = s->state_path.empty() ? std::filesystem::path("shadestep-state.json") : s->state_path;
            const Result<bool> r = save_state_file(path, *view, session.path(), session.controls());
            s->message = r ? format(tr(view->lang, Text::message_state_saved), path.string().c_str())
                           : format(tr(view->lang, Text::message_state_not_saved), error_line(r.error(), view->lang).c_str());
            continue;
        }
        if (lesson != nullptr) {
            // Enter after stepping away from the lesson step's pixel (scanline, polygon) returns to it first.
            // A scene of one's own is open (the lesson set aside): Enter goes back to the step.
            if (k == Key::next_lesson_step && lesson->detached()) lesson->go_to(lesson->step(), session, view);
            else if (k == Key::next_lesson_step && lesson->away(*view)) lesson->return_to_step(view);
            else if (k == Key::next_lesson_step) lesson->next_step(session, view);
            if (k == Key::previous_lesson_step) lesson->previous_step(session, view);
            if (k == Key::next_lesson) lesson->next_lesson(session, view);
            if (k == Key::previous_lesson) lesson->previous_lesson(session, view);
            if (k == Key::reveal_answer) {
                if (const Text why = reveal_refusal(*lesson, *view); why == Text::count) {
                    view->revealed_exercises.insert(lesson->exercise.instance->key);
                    s->message = format(tr(view->lang, Text::message_revealed), lesson->exercise.instance->answer.c_str());
                } else {
                    s->message = tr(view->lang, why);
                }
            }
        }
        handle_key(k, s, rec);
    }
    return release_widgets;
}

// Widget mode (Tab) on or off: ImGui's keyboard navigation follows it, and back in stepping no
// widget keeps the keyboard. Returns true while the scene controls are to take the focus.
bool keyboard_mode(const UiModes& s, WorkspaceCache* cache, bool release_widgets) {
    ImGuiIO& io = ImGui::GetIO();
    // ImGui asserts when keyboard navigation is on without a key map (a headless renderer has none).
    if (s.keyboard_controls && io.KeyMap[ImGuiKey_Space] != -1) io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
    else io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
    // Tab just pressed: the controls take the focus, this frame and the next (a window that
    // appears for the first time this frame takes the focus after them).
    if (s.keyboard_controls && !cache->keyboard_controls) cache->focus_controls = 2;
    if (!s.keyboard_controls) cache->focus_controls = 0;
    // Back to stepping: no widget keeps the keyboard (a field being edited ends, the focus goes).
    if (release_widgets || (!s.keyboard_controls && cache->keyboard_controls)) {
        ImGui::ClearActiveID();
        ImGui::SetWindowFocus(nullptr);
    }
    cache->keyboard_controls = s.keyboard_controls;
    const bool focus_controls = cache->focus_controls > 0;
    if (focus_controls) --cache->focus_controls;
    return focus_controls;
}

// The toolbar, laid out first (LayOutTransportBar) so its window has its height on the first
// frame and the panels under it are placed in the same frame. Returns that height.
float toolbar_window(const Recording* rec, const RenderStatus& status, AppState* s, ImVec2 ds, bool lesson_shown) {
    // Its left edge and width do not depend on its height.
    const Rect bar = layout(*s, ds, ImGui::GetFontSize(), 0.0f, lesson_shown).toolbar;
    // Presentation: the toolbar is the lecturer's (the keys do the same), at about desk size, its
    // padding too, so the column keeps its height for the lesson and the inspector.
    const float bar_scale = s->view.presentation ? std::clamp(1.0f / s->view.scale, 0.3f, 1.0f) : 1.0f;
    const ImVec2 style_padding = ImGui::GetStyle().WindowPadding;
    const ImVec2 padding(std::floor(style_padding.x * bar_scale), std::floor(style_padding.y * bar_scale));
    const float width = std::floor(bar.size().x);
    const ToolbarLayout rows = LayOutTransportBar(status, *s, std::max(1.0f, width - 2.0f * padding.x), bar_scale);
    const float room = s->view.presentation ? ds.y * 0.5f : ds.y;
    const float height = std::min(room, std::ceil(rows.height + 2.0f * padding.y));
    place(bar.min, ImVec2(width, height));
    // (ImGui makes a window at least the style's WindowMinSize, at 3x 96 px: the desk's, too.)
    const ImVec2 min_size = ImGui::GetStyle().WindowMinSize;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, padding);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(std::floor(min_size.x * bar_scale), std::floor(min_size.y * bar_scale)));
    ImGui::Begin("shadestep", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    ImGui::PopStyleVar(2);
    PushWidgetScale(bar_scale);
    TransportBar(rec, s, rows);
    PopWidgetScale(bar_scale);
    ImGui::End();
    return height;
}

void controls_window(Session& session, const Snapshot& snap, const ViewState& s, const Rect& where, bool focus) {
    place(where.min, where.size());
    if (focus) ImGui::SetNextWindowFocus();
    ImGui::Begin(tr(s.lang, Text::window_controls), nullptr, kFixed);
    SceneControls c = session.controls();
    if (snap.scene) WrappedText(scene_label(snap.scene->name, snap.controls));
    if (SceneControlsPanel(&c, snap, s.lang)) session.set_controls(c);
    ImGui::End();
}

void lesson_window(LessonPlayer& lesson, Session& session, AppState* s, const Rect& where) {
    place(where.min, where.size());
    // Presentation: the column's panels have no title bar (at 3x two of them took a fifth of a
    // 720-pixel column); the lesson panel starts with its language switch, the inspector with
    // "Traço: passo k de n".
    // Presentation: the window's padding at desk size, as the toolbar's (the column's height is the
    // lesson text's).
    const float desk = s->view.presentation ? std::clamp(1.0f / s->view.scale, 0.3f, 1.0f) : 1.0f;
    const ImVec2 padding = ImGui::GetStyle().WindowPadding;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(std::floor(padding.x * desk), std::floor(padding.y * desk)));
    // The vertical scrollbar always has its room: the text wraps to one width whether it fits or
    // not, so a step whose text grows past the panel (its numbers filled in when the render
    // lands) never lays out a frame wider than the panel before the scrollbar comes in.
    ImGui::Begin(tr(s->view.lang, Text::window_lesson), nullptr,
                 kFixed | ImGuiWindowFlags_AlwaysVerticalScrollbar | (s->view.presentation ? ImGuiWindowFlags_NoTitleBar : 0));
    ImGui::PopStyleVar();
    LessonPanel(lesson, session, s);
    // D / W: a page of the lesson text down / up, a line of it kept in view (applied at the
    // next frame's Begin, within the range this frame's content gives).
    if (s->view.lesson_scroll_pages != 0) {
        const float page = std::max(ImGui::GetTextLineHeight(), ImGui::GetCurrentWindow()->InnerRect.GetHeight() -
                                                                     ImGui::GetTextLineHeightWithSpacing());
        const float to = ImGui::GetScrollY() + float(s->view.lesson_scroll_pages) * page;
        ImGui::SetScrollY(std::clamp(to, 0.0f, std::max(0.0f, ImGui::GetScrollMaxY())));
        s->view.lesson_scroll_pages = 0;
    }
    ImGui::End();
}


// The desk stage's header: polygon / whole mesh, grid, overlays, fit, the zoom and the hovered
// pixel's value, each widget wrapping to a new row rather than running off the panel.
void stage_header(ViewState* s, const Traced* traced, const Concealment* hidden) {
    auto next = [](const char* label, float extra) { SameLineIfFits(ImGui::CalcTextSize(label, nullptr, true).x + extra); };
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
    // The widest the zoom prints ("%.3g": "88,8", "0,05", "400"), as `lang` writes it.
    const std::string zoom = localized(format(tr(lang, Text::stage_px_per_cell), 88.8), lang);
    next(zoom.c_str(), 0);
    ImGui::TextDisabled("%s", localized(format(tr(lang, Text::stage_px_per_cell), double(s->stage.zoom)), lang).c_str());
    // The hovered pixel's value, in a slot that is always there: the header's height (and so the
    // canvas under the mouse) must not change when the mouse enters the stage.
    const char* widest = "(0000, 0000) = 255 255 255";
    next(widest, 0);
    if (s->stage.hovered_valid && traced != nullptr) {
        const Rgba8 c = traced->image.at(s->stage.hovered_x, s->stage.hovered_y);
        char buf[64];
        // The open exercise's pixel: its 8-bit value would give the answer away (ask before tell).
        if (hidden != nullptr && hidden->at_pixel(s->stage.hovered_x, s->stage.hovered_y) && hidden->hides(vocabulary::Name::rgba8))
            std::snprintf(buf, sizeof buf, "(%d, %d) = ? ? ?", s->stage.hovered_x, s->stage.hovered_y);
        else
            std::snprintf(buf, sizeof buf, "(%d, %d) = %d %d %d", s->stage.hovered_x, s->stage.hovered_y, c.r, c.g, c.b);
        ImGui::TextUnformatted(buf);
    } else {
        ImGui::Dummy(ImVec2(std::min(ImGui::CalcTextSize(widest).x, ImGui::GetContentRegionAvail().x), ImGui::GetTextLineHeight()));
    }
}

// The stage's window. `uploaded`: an image went to the GPU this frame (the partial image then
// waits for the next one, unless it never went or it is another recording's: the stage never
// shows an older recording's image over a newer one's). `status`: the render under way, shown
// over the stage while it makes a new image (the older one dimmed) or the recording.
void stage_window(const Snapshot& snap, ViewState* s, TextureStore& textures, WorkspaceCache* cache, const Rect& where, bool uploaded,
                  const Concealment* hidden, const RenderStatus& status, bool outdated) {
    const Traced* traced = snap.traced.get();
    // The stage's canvas does not depend on the text size in presentation: no title bar, no
    // header (its buttons are keys: F, G, O, + / -), a fixed padding.
    const bool bare = s->presentation;
    place(where.min, where.size());
    if (bare) ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(kStagePadding, kStagePadding));
    // No scrollbar in either mode: the canvas fills what the header leaves (a scrollbar that a
    // rounding pixel of height brought in would narrow the canvas and scroll it sideways).
    ImGui::Begin(tr(s->lang, Text::window_stage), nullptr, kFixed | ImGuiWindowFlags_NoScrollbar | (bare ? ImGuiWindowFlags_NoTitleBar : 0));
    if (bare) ImGui::PopStyleVar();
    if (!bare) stage_header(s, traced, hidden);
    if (traced && stage_needs_texture(s->stage, traced->image) && cache->partial_uploaded != cache->partial.revision() &&
        (!uploaded || cache->partial_uploaded == ~std::uint64_t(0) || cache->partial_generation != snap.generation)) {
        cache->partial_texture = textures.upload("partial", cache->partial.image());
        cache->partial_uploaded = cache->partial.revision();
        cache->partial_generation = snap.generation;
    }
    StageData data = stage_data(traced, *s, *cache);
    // Presentation: the marks and labels take their size from the canvas, not the text size, so
    // ] / [ change neither the cells nor the labels the room reads.
    if (bare) data.mark_size = std::clamp(std::min(where.size().x, where.size().y) / 28.0f, 14.0f, 44.0f);
    if (!traced && !snap.trace_error.empty()) WrappedTextF(tr(s->lang, Text::no_recording), error_line(snap.trace_problem, s->lang).c_str());
    // A large scene's image lands before its recording; until the recording is
    // there the stage shows that image whole (no steps to draw yet), where the recording's will be.
    // A re-render that takes a while dims the image shown until the new one lands.
    const bool pending = !traced && snap.recording_pending;
    if (pending) {
        if (const Texture* still = stage_still(snap, textures, cache)) data.still = *still;
    }
    cache->outdated_seconds = outdated ? cache->outdated_seconds + ImGui::GetIO().DeltaTime : 0.0f;
    data.dimmed = cache->outdated_seconds >= kDimAfterSeconds;
    if (pending || data.dimmed) {
        data.progress = status.busy ? status.progress : 1.0f;
        data.caption = tr(s->lang, data.dimmed ? Text::stage_rerendering : Text::recording_pending_stage);
    }
    const StageResult r = StagePanel(data, &s->stage);
    if (r.jump_to && !data.dimmed) {
        s->step = *r.jump_to;
        s->playback.playing = false;
    }
    ImGui::End();
}

void inspector_window(const Snapshot& snap, ViewState* s, const Rect& where, const Concealment* hidden) {
    place(where.min, where.size());
    ImGui::Begin(tr(s->lang, Text::window_inspector), nullptr, kFixed | (s->presentation ? ImGuiWindowFlags_NoTitleBar : 0));
    if (!snap.traced && snap.recording_pending) WrappedText(tr(s->lang, Text::recording_pending));  // no numbers yet
    InspectorData d;
    d.traced = snap.traced.get();
    d.scene = snap.scene.get();
    d.controls = snap.controls;
    d.step = s->step;
    d.picked = s->stage.picked;
    d.lang = s->lang;
    d.hidden = hidden;
    if (snap.traced || !snap.recording_pending) InspectorPanel(d, &s->inspector);
    ImGui::End();
}

// Narrow screens: the pane follows the tab when a key or a lesson step changes it (1 2 3, a
// step that opens Compare), except the lesson's and the scene controls' panes, which stay
// (the student reads on, or is editing); the lesson's pane goes when no lesson is shown.
void follow_tab(AppState* s, WorkspaceCache* cache, bool lesson) {
    Pane& pane = s->modes.pane;
    const int tab = int(s->view.tab);
    if (tab != cache->pane_tab && pane != Pane::lesson && pane != Pane::controls) {
        if (s->view.tab == Tab::compare) pane = Pane::compare;
        else if (s->view.tab == Tab::mach) pane = Pane::mach;
        else if (s->view.tab == Tab::maps) pane = Pane::maps;
        else if (pane != Pane::inspector) pane = Pane::stage;
    }
    if (!pane_shown(pane, lesson)) {
        pane = Pane::stage;
        s->view.tab = Tab::step;
    }
    cache->pane_tab = int(s->view.tab);
}

// The narrow screen's row of tabs: the shown pane's tab in the active colour. A tab picks its
// pane and the tab it belongs to (Stage and Inspector: Step).
void pane_tabs(AppState* s, const Rect& where, bool lesson) {
    place(where.min, where.size());
    ImGui::Begin("###Panes", nullptr, kFixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    const ImGuiStyle& st = ImGui::GetStyle();
    bool first = true;
    for (const PaneTab& t : kPaneTabs) {
        if (!pane_shown(t.pane, lesson)) continue;
        const char* label = tr(s->view.lang, t.label);
        if (!first) SameLineIfFits(ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * st.FramePadding.x);
        first = false;
        const bool on = s->modes.pane == t.pane;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, st.Colors[ImGuiCol_ButtonActive]);
        if (ImGui::Button(label)) {
            s->modes.pane = t.pane;
            if (t.pane == Pane::stage || t.pane == Pane::inspector) s->view.tab = Tab::step;
            if (t.pane == Pane::compare) s->view.tab = Tab::compare;
            if (t.pane == Pane::mach) s->view.tab = Tab::mach;
            if (t.pane == Pane::maps) s->view.tab = Tab::maps;
        }
        if (on) ImGui::PopStyleColor();
    }
    ImGui::End();
}

// The tab's panels: Step (stage and inspector), Compare or Mach bands.
// `hidden`: what an open exercise hides (the stage's hovered value, the inspector).
void tab_windows(const Snapshot& snap, ViewState* s, TextureStore& textures, WorkspaceCache* cache, const Layout& lay, bool uploaded,
                 const Concealment* hidden, const RenderStatus& status, bool outdated) {
    if (s->tab == Tab::step) {
        if (lay.stage.size().y > 0) stage_window(snap, s, textures, cache, lay.stage, uploaded, hidden, status, outdated);
        if (lay.inspector.size().y > 0) inspector_window(snap, s, lay.inspector, hidden);
        return;
    }
    if (lay.main.size().y <= 0) return;  // a narrow screen's other pane
    place(lay.main.min, lay.main.size());
    if (s->tab == Tab::compare) {
        ImGui::Begin(tr(s->lang, Text::window_compare), nullptr, kFixed);
        ComparePanel(compare_data(snap, *cache, s->lang), &s->compare);
    } else if (s->tab == Tab::maps) {
        ImGui::Begin(tr(s->lang, Text::window_maps), nullptr, kFixed);
        MapsPanel(MapsData{&snap, &textures, s->lang, hidden}, &s->maps, &cache->maps);
    } else {
        ImGui::Begin(tr(s->lang, Text::window_mach), nullptr, kFixed);
        s->mach.compact = s->presentation;
        const Recording* rec = snap.traced ? &snap.traced->recording : nullptr;
        MachData md = mach_data(snap, rec, s->step, *cache);
        md.lang = s->lang;
        MachPanel(md, &s->mach);
    }
    ImGui::End();
}

}  // namespace

FrameRequests Workspace(Session& session, AppState* s, std::span<const Key> keys, TextureStore& textures, WorkspaceCache* cache,
                        LessonPlayer* lesson) {
    FrameRequests requests;
    ViewState* view = &s->view;
    const bool presentation = view->presentation;  // the fonts and theme this frame starts with
    const float scale = view->scale;
    session.poll();
    // A copy: a lesson step opened during this frame (a key, a button) replaces the session's
    // view, and this frame keeps drawing the images it started with.
    const Snapshot snap = session.view();
    const Traced* traced = snap.traced.get();
    const Recording* rec = traced ? &traced->recording : nullptr;
    // Another recording landed (a new mesh size, scene, lesson step): the view keeps its place in
    // the picture rather than its step number. (The same number of steps is the same geometry:
    // a light or material drag, another method; the step stays.)
    if (rec != nullptr && cache->place.valid && (cache->place.step_count != rec->step_count() || cache->place_moved != snap.controls.moved_vertices))
        view->step = step_at_place(*rec, cache->place);

    const bool release_widgets = apply_keys(keys, session, s, lesson, rec, &requests);
    if (lesson != nullptr) lesson->update(session, view);
    const bool focus_controls = keyboard_mode(s->modes, cache, release_widgets);

    // Playback and the step's bounds.
    if (rec != nullptr) {
        view->step = advance(*rec, std::min(view->step, last_step(*rec)), &view->playback, double(ImGui::GetIO().DeltaTime));
        view->step = std::min(view->step, last_step(*rec));
        cache->partial.update(*traced, snap.generation, view->step);
    }
    const bool uploaded = upload_images(snap, textures, cache);

    // The panels' room: the display less the strip the host's own controls cover.
    const ImVec2 ds(ImGui::GetIO().DisplaySize.x, std::max(1.0f, ImGui::GetIO().DisplaySize.y - std::max(0.0f, s->reserved_bottom)));
    view->stage.shown = false;
    const bool lesson_shown = lesson != nullptr && lesson->has_lesson() && view->panels.lesson;
    cache->toolbar_height = view->panels.toolbar ? toolbar_window(rec, session.status(), s, ds, lesson_shown) : 0.0f;
    if (narrow_display(ds)) follow_tab(s, cache, lesson_shown);
    const Layout lay = layout(*s, ds, ImGui::GetFontSize(), cache->toolbar_height, lesson_shown);
    if (lay.panes.size().y > 0) pane_tabs(s, lay.panes, lesson_shown);
    if (lay.controls.size().y > 0) controls_window(session, snap, *view, lay.controls, focus_controls);
    if (lay.lesson.size().y > 0) lesson_window(*lesson, session, s, lay.lesson);
    // The recording this frame draws is the one the exercise was built from (the player's update
    // above rebuilt it for a newer one).
    const Concealment* hidden = lesson != nullptr ? lesson->concealment(*view) : nullptr;
    // The stage shows an older render than the newest request (the worker makes the new one).
    const bool outdated = session.generation() != snap.generation;
    tab_windows(snap, view, textures, cache, lay, uploaded, hidden, session.status(), outdated);
    apply_vertex_request(session, &view->stage);  // a vertex dragged or moved by its keys: re-rendered
    KeyTableWindow(s);
    widget_mode_badge(*s);
    // Clicker mode's blank screen: black over everything until the next key.
    if (s->modes.blank) ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(0, 0), ds, IM_COL32(0, 0, 0, 255));
    s->modes.answers_changed = false;
    if (rec != nullptr && (!cache->place.valid || cache->place_step != view->step || cache->place.step_count != rec->step_count() ||
                           cache->place_moved != snap.controls.moved_vertices)) {
        cache->place = place_of(*rec, view->step);
        cache->place_step = view->step;
        cache->place_moved = snap.controls.moved_vertices;
    }
    // A key, the toolbar's mode button or the lesson changed the theme or the text size.
    requests.rebuild_fonts = view->presentation != presentation || view->scale != scale;
    return requests;
}

}  // namespace shadestep::ui
