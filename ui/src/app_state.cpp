#include "shadestep/ui/app_state.hpp"

#include "shadestep/json_file.hpp"

#include "shadestep/ui/strings.hpp"

#include "shadestep/atomic_file.hpp"
#include "shadestep/vertex_move.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace shadestep::ui {

using nlohmann::json;

namespace {

// The stage's vertex keys: V picks the next vertex of the polygon (1, 2, 3, ..., then none), the
// arrows move the picked one (0.1 pixel, with Shift 1 pixel) instead of stepping, Z puts it at its
// pixel's centre, 0 takes every move back, Esc lets go. The session gets the request from the
// workspace (apply_vertex_request). True when the key was one of these.
bool vertex_key(Key key, StageView* stage, const Recording* rec) {
    std::optional<int>& picked = stage->selected_vertex;
    const float d = ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().KeyShift ? 1.0f : 0.1f;
    const auto by = [&](float dx, float dy) {  // several arrows in one frame add up
        VertexRequest& r = stage->vertex_request;
        if (r.kind != VertexRequest::Kind::by) r = VertexRequest{VertexRequest::Kind::by, 0.0f, 0.0f};
        r.x += dx;
        r.y += dy;
    };
    switch (key) {
        case Key::select_vertex: {
            int corners = 0;
            if (rec != nullptr && stage->vertex_polygon)
                for (std::uint32_t p = 0; p < rec->polygon_count(); ++p)
                    if (rec->source_polygon(p) == *stage->vertex_polygon)
                        for (const WindowVertex& v : rec->polygon_vertices(p)) corners = std::max(corners, v.label);
            picked = corners == 0 || picked.value_or(0) >= corners ? std::nullopt : std::optional<int>(picked.value_or(0) + 1);
            return true;
        }
        case Key::snap_vertex: stage->vertex_request = VertexRequest{VertexRequest::Kind::snap}; return true;
        case Key::reset_vertices: stage->vertex_request = VertexRequest{VertexRequest::Kind::reset}; return true;
        case Key::escape: picked.reset(); return false;  // Esc does its other jobs too
        case Key::right: return picked && (by(d, 0), true);
        case Key::left: return picked && (by(-d, 0), true);
        case Key::up: return picked && (by(0, d), true);
        case Key::down: return picked && (by(0, -d), true);
        default: return false;
    }
}

// Every other key: stepping, the view, the panels, the modes.
void other_key(Key key, AppState* state, const Recording* rec) {
    ViewState* s = &state->view;
    UiModes* modes = &state->modes;
    auto move = [&](StepMove m) {
        if (rec != nullptr) s->step = move_step(*rec, s->step, m);
        s->playback.playing = false;
    };
    // A blank screen (clicker mode's B or '.'): the next key brings the picture back, nothing else.
    if (modes->blank) {
        modes->blank = false;
        return;
    }
    switch (clicker_meaning(key, s->clicker)) {
        case ClickerMeaning::itself: break;
        case ClickerMeaning::blank: modes->blank = true; return;
        case ClickerMeaning::next_lesson_step:
        case ClickerMeaning::previous_lesson_step: return;  // the lesson's: Workspace does it
    }
    switch (key) {
        case Key::right: move(StepMove::next); break;
        case Key::left: move(StepMove::previous); break;
        case Key::up:
        case Key::page_down: move(StepMove::next_scanline); break;
        case Key::down:
        case Key::page_up: move(StepMove::previous_scanline); break;
        case Key::next_polygon: move(StepMove::next_polygon); break;
        case Key::previous_polygon: move(StepMove::previous_polygon); break;
        case Key::home: move(StepMove::first); break;
        case Key::end: move(StepMove::last); break;
        case Key::space:
            if (rec && !s->playback.playing && s->step >= last_step(*rec)) s->step = 0;
            s->playback.playing = !s->playback.playing;
            s->playback.carry = 0;
            break;
        case Key::faster: s->playback.speed = std::min(s->playback.speed * 2.0f, 1.0e6f); break;
        case Key::slower: s->playback.speed = std::max(s->playback.speed / 2.0f, 0.25f); break;
        case Key::grid: s->stage.grid = !s->stage.grid; break;
        case Key::overlays: s->stage.overlays = !s->stage.overlays; break;
        case Key::fit:
            s->stage.mode = s->stage.mode == StageMode::polygon ? StageMode::mesh : StageMode::polygon;
            s->stage.zoom = 0.0f;
            break;
        case Key::zoom_in:
            s->stage.zoom = std::min(s->stage.zoom * 1.25f, 400.0f);
            s->stage.follow = false;
            break;
        case Key::zoom_out:
            s->stage.zoom = std::max(s->stage.zoom / 1.25f, 0.05f);
            s->stage.follow = false;
            break;
        case Key::presentation:
            s->presentation = !s->presentation;
            s->scale = s->presentation ? std::max(s->scale, 2.0f) : 1.0f;
            // The projector needs the room: the controls hide (C brings them back).
            s->panels.controls = !s->presentation;
            s->stage.zoom = 0.0f;
            break;
        case Key::scale_up: s->scale = std::min(3.0f, s->scale + 0.25f); break;
        case Key::scale_down: s->scale = std::max(1.0f, s->scale - 0.25f); break;
        case Key::toggle_controls: s->panels.controls = !s->panels.controls; break;
        case Key::toggle_inspector: s->panels.inspector = !s->panels.inspector; break;
        case Key::toggle_toolbar: s->panels.toolbar = !s->panels.toolbar; break;
        case Key::tab_step: s->tab = Tab::step; break;
        case Key::tab_compare: s->tab = Tab::compare; break;
        case Key::tab_mach: s->tab = Tab::mach; break;
        case Key::tab_maps: s->tab = Tab::maps; break;
        case Key::save_state: break;  // needs the session: Workspace does it
        case Key::screenshot:
        case Key::fullscreen: break;  // the host's: Workspace returns them (FrameRequests)
        case Key::help: modes->show_help = !modes->show_help; break;
        case Key::scroll_down:
        case Key::scroll_up: {
            const int lines = key == Key::scroll_down ? 4 : -4;
            if (s->tab == Tab::step) s->inspector.scroll_lines += lines;
            else if (s->tab == Tab::compare) s->compare.scroll_lines += lines;
            else if (s->tab == Tab::mach) s->mach.scroll_lines += lines;
            break;
        }
        case Key::lesson_page_down: ++s->lesson_scroll_pages; break;
        case Key::lesson_page_up: --s->lesson_scroll_pages; break;
        case Key::language: s->lang = s->lang == Language::pt ? Language::en : Language::pt; break;
        case Key::toggle_lesson: s->panels.lesson = !s->panels.lesson; break;
        case Key::answers:
            modes->show_answers = !modes->show_answers;
            modes->answers_changed = true;
            break;
        case Key::answer_field:
            // Only a lesson holds exercises; the lesson panel shows the field (or says the step has none).
            if (s->lesson.empty()) {
                state->message = tr(s->lang, Text::message_no_exercise);
            } else {
                modes->focus_answer = true;
                modes->release_answer = false;
                s->panels.lesson = true;
            }
            break;
        case Key::escape:
            modes->show_help = false;
            modes->focus_answer = false;
            modes->release_answer = true;
            if (modes->keyboard_controls) {
                modes->keyboard_controls = false;
                state->message.clear();
            }
            break;
        case Key::keyboard_controls:
            modes->focus_answer = false;
            modes->release_answer = true;
            modes->keyboard_controls = !modes->keyboard_controls;
            if (modes->keyboard_controls) s->panels.controls = true;  // something to drive
            state->message = modes->keyboard_controls ? tr(s->lang, Text::message_keyboard_controls) : "";
            break;
        case Key::next_lesson_step:
        case Key::previous_lesson_step:
        case Key::next_lesson:
        case Key::previous_lesson:
        case Key::reveal_answer: break;  // needs the lesson: Workspace does it
        case Key::select_vertex: case Key::snap_vertex: case Key::reset_vertices: case Key::count: break;  // vertex_key's; none
    }
}

}  // namespace

void handle_key(Key key, AppState* state, const Recording* rec) {
    if (!state->modes.blank && vertex_key(key, &state->view.stage, rec)) return;
    other_key(key, state, rec);
}

// --- State files -----------------------------------------------------------------------------

namespace {

const char* tab_name(Tab t) {
    return t == Tab::step ? "step" : t == Tab::compare ? "compare" : t == Tab::mach ? "mach" : "maps";
}

// The vertices dragged on the stage: [[position, x, y], ...] (window pixels).
json moved_json(const std::vector<WindowOverride>& moved) {
    json a = json::array();
    for (const WindowOverride& o : moved) a.push_back({o.position, o.x, o.y});
    return a;
}

json controls_json(const SceneControls& c) {
    return json{{"method", to_string(c.method)},
                {"lighting", to_string(c.lighting)},
                {"flat_vertex", to_string(c.flat_vertex)},
                {"light_position", {c.light_position.x, c.light_position.y, c.light_position.z, c.light_position.w}},
                {"light_in_world", c.light_in_world},
                {"kd", {c.kd.r, c.kd.g, c.kd.b}},
                {"ks", {c.ks.r, c.ks.g, c.ks.b}},
                {"ns", c.ns},
                {"local_viewer", c.local_viewer},
                {"mesh_size", c.mesh_size},
                {"normals", to_string(c.normals)},
                {"moved_vertices", moved_json(c.moved_vertices)}};
}

// Reading with errors that name the JSON pointer.
struct Bad {
    std::string place, reason;
};
class Reader {
public:
    Reader(const json& j, std::string place) : j_(j), place_(std::move(place)) {}
    bool has(const char* k) const { return j_.is_object() && j_.contains(k); }
    Reader at(const char* k) const {
        if (!j_.at(k).is_object()) throw Bad{place_ + "/" + k, "expected an object"};
        return Reader(j_.at(k), place_ + "/" + k);
    }
    double number(const char* k, double lo, double hi) const {
        const json& v = j_.at(k);
        if (!v.is_number()) throw Bad{place_ + "/" + k, "expected a number"};
        const double d = v.get<double>();
        if (!(d >= lo && d <= hi)) throw Bad{place_ + "/" + k, "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
        return d;
    }
    bool boolean(const char* k) const {
        const json& v = j_.at(k);
        if (!v.is_boolean()) throw Bad{place_ + "/" + k, "expected true or false"};
        return v.get<bool>();
    }
    std::string string(const char* k) const {
        const json& v = j_.at(k);
        if (!v.is_string()) throw Bad{place_ + "/" + k, "expected a string"};
        return v.get<std::string>();
    }
    template <int N>
    glm::vec<N, float> vec(const char* k) const {
        const json& v = j_.at(k);
        if (!v.is_array() || v.size() != std::size_t(N)) throw Bad{place_ + "/" + k, "expected an array of " + std::to_string(N) + " numbers"};
        glm::vec<N, float> out;
        for (int i = 0; i < N; ++i) {
            if (!v[std::size_t(i)].is_number()) throw Bad{place_ + "/" + k + "/" + std::to_string(i), "expected a number"};
            out[i] = v[std::size_t(i)].get<float>();
        }
        return out;
    }
    // [[position, x, y], ...]: at most kMaxMovedVertices, positions whole, x and y finite and within
    // kMaxMovedCoordinate (shadestep/vertex_move.hpp).
    std::vector<WindowOverride> moved(const char* k) const {
        static constexpr std::size_t kMaxMovedVertices = 4096;
        const json& v = j_.at(k);
        const std::string at = place_ + "/" + k;
        if (!v.is_array() || v.size() > kMaxMovedVertices)
            throw Bad{at, "expected an array of at most " + std::to_string(kMaxMovedVertices) + " [position, x, y]"};
        std::vector<WindowOverride> out;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const json& e = v[i];
            const std::string here = at + "/" + std::to_string(i);
            if (!e.is_array() || e.size() != 3) throw Bad{here, "expected [position, x, y]"};
            if (!e[0].is_number_unsigned() || e[0].get<std::uint64_t>() > 0xFFFFFFFFull) throw Bad{here + "/0", "expected a whole number"};
            WindowOverride o{std::uint32_t(e[0].get<std::uint64_t>())};
            for (std::size_t c = 1; c <= 2; ++c) {
                const double d = e[c].is_number() ? e[c].get<double>() : std::nan("");
                if (!(std::abs(d) <= double(kMaxMovedCoordinate)))
                    throw Bad{here + "/" + std::to_string(c), "expected a number in [-65536, 65536]"};
                (c == 1 ? o.x : o.y) = float(d);
            }
            out.push_back(o);
        }
        return out;
    }
    template <class E>
    E enumeration(const char* k, bool (*parse)(const std::string&, E*)) const {
        E e{};
        if (!parse(string(k), &e)) throw Bad{place_ + "/" + k, "unknown value \"" + string(k) + "\""};
        return e;
    }

private:
    const json& j_;
    std::string place_;
};

}  // namespace

json state_to_json(const ViewState& s, const std::filesystem::path& scene, const SceneControls& controls) {
    std::error_code ec;
    const std::filesystem::path abs = scene.empty() ? scene : std::filesystem::absolute(scene, ec);
    json j = json{{"shadestep_state", 1},
                {"scene", abs.string()},
                {"controls", controls_json(controls)},
                {"step", s.step},
                {"tab", tab_name(s.tab)},
                {"playback", {{"speed", s.playback.speed}, {"unit", to_string(s.playback.unit)}}},
                {"stage",
                 {{"mode", s.stage.mode == StageMode::polygon ? "polygon" : "mesh"},
                  {"zoom", s.stage.zoom},
                  {"center", {s.stage.center.x, s.stage.center.y}},
                  {"grid", s.stage.grid},
                  {"overlays", s.stage.overlays},
                  {"follow", s.stage.follow}}},
                {"panels", {{"toolbar", s.panels.toolbar}, {"controls", s.panels.controls}, {"inspector", s.panels.inspector}}},
                {"presentation", s.presentation},
                {"clicker", s.clicker},
                {"scale", s.scale},
                {"mach", {{"follow_scanline", s.mach.follow_scanline}, {"row", s.mach.row}, {"channel", s.mach.channel},
                          {"along_line", s.mach.along_line},
                          {"line", {s.mach.line.ax, s.mach.line.ay, s.mach.line.bx, s.mach.line.by}}}}};
    j["panels"]["lesson"] = s.panels.lesson;
    j["lang"] = s.lang == Language::pt ? "pt" : "en";
    if (!s.lesson.empty()) {
        j["lesson"] = std::filesystem::absolute(s.lesson, ec).string();
        j["lesson_step"] = s.lesson_step;
    }
    // Exercise progress.
    j["exercises"] = {{"seed", s.exercise_seed},
                      {"solved", std::vector<std::string>(s.solved_exercises.begin(), s.solved_exercises.end())},
                      {"revealed", std::vector<std::string>(s.revealed_exercises.begin(), s.revealed_exercises.end())}};
    return j;
}

Result<LoadedState> state_from_json(const json& j, const std::string& file, ViewState* s, const SceneControls& defaults) {
    LoadedState out;
    try {
        if (!j.is_object()) throw Bad{"", "expected a JSON object"};
        const Reader r(j, "");
        if (!r.has("shadestep_state")) throw Bad{"/shadestep_state", "missing: not a shadestep state file"};
        if (r.has("scene")) {
            out.scene = r.string("scene");
            if (!out.scene.empty() && out.scene.is_relative()) out.scene = std::filesystem::path(file).parent_path() / out.scene;
        }
        if (r.has("controls")) {
            const Reader c = r.at("controls");
            SceneControls sc = defaults;
            if (c.has("method")) sc.method = c.enumeration<Method>("method", parse_method);
            if (c.has("lighting")) sc.lighting = c.enumeration<LightingForm>("lighting", parse_lighting_form);
            if (c.has("flat_vertex")) sc.flat_vertex = c.enumeration<FlatVertex>("flat_vertex", parse_flat_vertex);
            if (c.has("light_position")) sc.light_position = c.vec<4>("light_position");
            if (c.has("light_in_world")) sc.light_in_world = c.boolean("light_in_world");
            if (c.has("kd")) sc.kd = c.vec<3>("kd");
            if (c.has("ks")) sc.ks = c.vec<3>("ks");
            if (c.has("ns")) sc.ns = float(c.number("ns", 0, 128));
            if (c.has("local_viewer")) sc.local_viewer = c.boolean("local_viewer");
            if (c.has("mesh_size")) sc.mesh_size = int(c.number("mesh_size", kMinGaussianSize, kMaxGaussianSize));
            if (c.has("normals") && sc.is_gaussian) sc.normals = c.enumeration<NormalOption>("normals", parse_normal_option);
            if (c.has("moved_vertices")) sc.moved_vertices = c.moved("moved_vertices");
            out.controls = sc;
        }
        if (r.has("step")) {
            s->step = std::size_t(r.number("step", 0, 1e15));
            out.has_step = true;
        }
        if (r.has("lesson")) out.lesson = r.string("lesson");
        if (r.has("lesson_step")) out.lesson_step = std::size_t(r.number("lesson_step", 0, double(kMaxLessonSteps - 1)));
        if (r.has("lang")) {
            const std::string l = r.string("lang");
            if (l == "pt") s->lang = Language::pt;
            else if (l == "en") s->lang = Language::en;
            else throw Bad{"/lang", "expected \"pt\" or \"en\""};
        }
        // Exercise progress.
        if (r.has("exercises")) {
            const Reader e = r.at("exercises");
            if (e.has("seed")) s->exercise_seed = std::uint64_t(e.number("seed", 0, 9007199254740992.0));  // 2^53: exact in JSON
            // The solved and the revealed exercises: arrays of keys "FILE#id".
            const auto keys = [&](const char* name, std::set<std::string>* into) {
                if (!e.has(name)) return;
                const std::string where = std::string("/exercises/") + name;
                const json& list = j.at("exercises").at(name);
                if (!list.is_array() || list.size() > 10000) throw Bad{where, "expected an array of exercise keys"};
                into->clear();
                for (std::size_t i = 0; i < list.size(); ++i) {
                    const json& k = list[i];
                    if (!k.is_string() || k.get_ref<const std::string&>().find('#') == std::string::npos || k.get_ref<const std::string&>().size() > 300) {
                        throw Bad{where + "/" + std::to_string(i), "expected an exercise key \"FILE#id\""};
                    }
                    into->insert(k.get<std::string>());
                }
            };
            keys("solved", &s->solved_exercises);
            keys("revealed", &s->revealed_exercises);
        }
        if (r.has("tab")) {
            const std::string t = r.string("tab");
            if (t == "step") s->tab = Tab::step;
            else if (t == "compare") s->tab = Tab::compare;
            else if (t == "mach") s->tab = Tab::mach;
            else if (t == "maps") s->tab = Tab::maps;
            else throw Bad{"/tab", "expected \"step\", \"compare\", \"mach\" or \"maps\""};
        }
        if (r.has("playback")) {
            const Reader p = r.at("playback");
            if (p.has("speed")) s->playback.speed = float(p.number("speed", 0.25, 1e6));
            if (p.has("unit")) {
                const std::string u = p.string("unit");
                s->playback.unit = u == "scanline" ? StepUnit::scanline : u == "polygon" ? StepUnit::polygon : StepUnit::pixel;
            }
        }
        if (r.has("stage")) {
            const Reader st = r.at("stage");
            if (st.has("mode")) s->stage.mode = st.string("mode") == "mesh" ? StageMode::mesh : StageMode::polygon;
            if (st.has("zoom")) s->stage.zoom = float(st.number("zoom", 0, 400));
            if (st.has("center")) {
                const glm::vec2 c = st.vec<2>("center");
                s->stage.center = ImVec2(c.x, c.y);
            }
            if (st.has("grid")) s->stage.grid = st.boolean("grid");
            if (st.has("overlays")) s->stage.overlays = st.boolean("overlays");
            if (st.has("follow")) s->stage.follow = st.boolean("follow");
            // A saved zoom/pan is shown as saved: no refit on the first frame.
            s->stage.fitted_polygon.reset();
        }
        if (r.has("panels")) {
            const Reader p = r.at("panels");
            if (p.has("toolbar")) s->panels.toolbar = p.boolean("toolbar");
            if (p.has("controls")) s->panels.controls = p.boolean("controls");
            if (p.has("inspector")) s->panels.inspector = p.boolean("inspector");
            if (p.has("lesson")) s->panels.lesson = p.boolean("lesson");
        }
        if (r.has("presentation")) s->presentation = r.boolean("presentation");
        if (r.has("clicker")) s->clicker = r.boolean("clicker");
        if (r.has("scale")) s->scale = float(r.number("scale", 1, 3));
        if (r.has("mach")) {
            const Reader m = r.at("mach");
            if (m.has("follow_scanline")) s->mach.follow_scanline = m.boolean("follow_scanline");
            if (m.has("row")) s->mach.row = int(m.number("row", 0, 1e6));
            if (m.has("channel")) s->mach.channel = int(m.number("channel", -1, 2));
            if (m.has("along_line")) s->mach.along_line = m.boolean("along_line");
            if (m.has("line")) {
                const glm::vec4 l = m.vec<4>("line");
                s->mach.line = ProfileLine{l.x, l.y, l.z, l.w};
            }
        }
    } catch (const Bad& b) {
        return InputError{file, b.place, b.reason};
    }
    return out;
}

Result<bool> save_state_file(const std::filesystem::path& path, const ViewState& s, const std::filesystem::path& scene,
                             const SceneControls& controls) {
    return io::write_file_atomic(path, state_to_json(s, scene, controls).dump(2) + "\n");
}

Result<LoadedState> load_state_file(const std::filesystem::path& path, ViewState* s, const SceneControls& defaults) {
    Result<json> j = read_json_object_file(path, "state file");
    if (!j) return j.error();
    return state_from_json(*j, path.string(), s, defaults);
}

}  // namespace shadestep::ui
