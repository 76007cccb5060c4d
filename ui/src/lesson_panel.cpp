#include "shadestep/ui/lesson_panel.hpp"

#include "shadestep/ui/error_words.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/stepping.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/theme.hpp"

#include <imgui.h>

#include <algorithm>

namespace shadestep::ui {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<LessonEntry> list_lessons(const fs::path& dir) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_regular_file(ec) && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<LessonEntry> out;
    for (const fs::path& f : files) {
        LessonEntry entry;
        entry.file = f;
        Result<Lesson> l = load_lesson(f);
        if (l) {
            entry.title = l->title;
            entry.steps = l->steps.size();
        } else {
            entry.error = l.error().message();
            entry.load_error = l.error();
        }
        out.push_back(std::move(entry));
    }
    return out;
}

bool is_lesson_file(const fs::path& path) {
    Result<json> j = read_json_object(path, "lesson file");
    if (!j) return false;
    const auto it = j->find("format");
    if (it != j->end()) return it->is_string() && it->get<std::string>() == "shadestep-lesson";
    // No "format" but a lesson's "steps": read as a lesson, whose reader says "format" is missing
    // (as a scene it would only report an unknown key "steps").
    const auto steps = j->find("steps");
    return steps != j->end() && steps->is_array();
}

Result<StepDocument> step_document(const Lesson& lesson, const json& lesson_json, const fs::path& lesson_file, std::size_t k) {
    if (k >= lesson.steps.size()) return InputError{lesson.file, "/steps", "no step " + std::to_string(k)};
    const LessonStep& step = lesson.steps[k];
    const fs::path dir = lesson_file.parent_path();
    // The step's own scene, or the lesson's (the loader checked both already).
    const json* node = nullptr;
    std::string place = "/scene";
    if (const auto steps = lesson_json.find("steps"); steps != lesson_json.end() && steps->is_array() && k < steps->size()) {
        const json& s = (*steps)[k];
        if (s.is_object() && s.contains("scene")) {
            node = &s["scene"];
            place = "/steps/" + std::to_string(k) + "/scene";
        }
    }
    if (node == nullptr) {
        const auto it = lesson_json.find("scene");
        if (it == lesson_json.end()) return InputError{lesson.file, "/scene", "missing"};
        node = &*it;
    }
    StepDocument out;
    if (node->is_string()) {
        const fs::path path = dir / node->get<std::string>();
        Result<json> doc = read_scene_doc(path);
        if (!doc) return doc.error();
        out.doc = std::move(*doc);
        out.name = path.string();
        out.base_dir = path.parent_path();
    } else if (node->is_object()) {
        out.doc = *node;
        out.name = lesson.file + ":" + place;
        out.base_dir = dir;
    } else {
        return InputError{lesson.file, place, "expected a scene path or a scene object"};
    }
    // The step's method and overrides, as step_scene applies them.
    json& shading = out.doc["shading"];
    if (!shading.is_object()) shading = json::object();
    shading["method"] = to_string(step.method);
    const ShadingOverride& o = step.shading;
    if (o.flat_vertex) shading["flat_vertex"] = to_string(*o.flat_vertex);
    if (o.interpolation) shading["interpolation"] = to_string(*o.interpolation);
    if (o.lighting) shading["lighting"] = to_string(*o.lighting);
    if (o.polygon_fill) shading["polygon_fill"] = to_string(*o.polygon_fill);
    if (o.local_viewer) {
        json& model = out.doc["light_model"];
        if (!model.is_object()) model = json::object();
        model["local_viewer"] = *o.local_viewer;
    }
    if (o.normalize) out.doc["normalize"] = *o.normalize;
    return out;
}

// --- LessonPlayer ---------------------------------------------------------------------------

Result<bool> LessonPlayer::open(const fs::path& file, std::size_t step, Session& session, ViewState* state) {
    Result<Lesson> loaded = load_lesson(file);
    if (!loaded) return loaded.error();
    if (loaded->steps.empty()) return InputError{file.string(), "/steps", "the lesson has no steps"};
    Result<json> j = read_json_object(file, "lesson file");
    if (!j) return j.error();
    auto lesson = std::make_shared<const Lesson>(std::move(*loaded));
    const std::size_t k = std::min(step, lesson->steps.size() - 1);
    // Check the step's scene opens before replacing the current lesson.
    Result<StepDocument> doc = step_document(*lesson, *j, file, k);
    if (!doc) return doc.error();
    if (Result<bool> r = session.open_document(doc->doc, doc->name, doc->base_dir); !r) return r.error();
    lesson_ = std::move(lesson);
    lesson_json_ = std::move(*j);
    file_ = file;
    doc_generation_ = session.generation();
    message.clear();
    apply(k, session, state);
    return true;
}

bool LessonPlayer::go_to(std::size_t step, Session& session, ViewState* state) {
    if (!lesson_) return false;
    return apply(std::min(step, lesson_->steps.size() - 1), session, state);
}

bool LessonPlayer::next_step(Session& session, ViewState* state) {
    if (!lesson_ || step_ + 1 >= lesson_->steps.size()) return false;
    return go_to(step_ + 1, session, state);
}

bool LessonPlayer::previous_step(Session& session, ViewState* state) {
    if (!lesson_ || step_ == 0) return false;
    return go_to(step_ - 1, session, state);
}

std::optional<std::size_t> LessonPlayer::catalog_index() const {
    std::error_code ec;
    for (std::size_t i = 0; i < catalog_.size(); ++i)
        if (fs::equivalent(catalog_[i].file, file_, ec)) return i;
    return std::nullopt;
}

bool LessonPlayer::next_lesson(Session& session, ViewState* state) {
    const std::optional<std::size_t> at = catalog_index();
    for (std::size_t i = at ? *at + 1 : 0; i < catalog_.size(); ++i) {
        if (!catalog_[i].error.empty()) continue;
        if (Result<bool> r = open(catalog_[i].file, 0, session, state); r) return true;
        else message = error_line(r.error(), state->lang);
    }
    return false;
}

bool LessonPlayer::previous_lesson(Session& session, ViewState* state) {
    const std::optional<std::size_t> at = catalog_index();
    if (!at) return false;
    for (std::size_t i = *at; i-- > 0;) {
        if (!catalog_[i].error.empty()) continue;
        if (Result<bool> r = open(catalog_[i].file, 0, session, state); r) return true;
        else message = error_line(r.error(), state->lang);
    }
    return false;
}

void LessonPlayer::return_to_step(ViewState* state) const {
    if (!focus_step_) return;
    state->step = *focus_step_;
    state->playback.playing = false;
}

void LessonPlayer::detach(std::string scene_name) {
    if (!lesson_) return;
    detached_scene_ = scene_name.empty() ? std::string("?") : std::move(scene_name);
    pending_focus_ = false;
    focus_step_.reset();
    texts_ = StepTexts{};
    texts_generation_ = ~std::uint64_t(0);
    exercise = ExerciseView{};
    message.clear();
}

Result<bool> open_user_file(const fs::path& file, Session& session, LessonPlayer& player, ViewState* state) {
    if (is_lesson_file(file)) return player.open(file, 0, session, state);
    Result<bool> opened = session.open(file);
    if (opened) player.detach(file.filename().string());
    return opened;
}

std::string open_file_line(const fs::path& file, const Result<bool>& opened, Language lang) {
    return opened ? format(tr(lang, Text::message_opened), file.filename().string().c_str()) : error_line(opened.error(), lang);
}

bool LessonPlayer::apply(std::size_t k, Session& session, ViewState* state) {
    message.clear();
    Result<StepDocument> doc = step_document(*lesson_, lesson_json_, file_, k);
    if (!doc) {
        message = error_line(doc.error(), state->lang);
        return false;
    }
    // A new render only when the step's scene differs from what the session shows (a step that
    // moves the focus on the same scene keeps the recording), or the controls were edited.
    const bool same = doc->doc == session.opened_document() && session.controls() == read_controls(doc->doc) &&
                      session.base_dir() == doc->base_dir;
    if (!same) {
        if (Result<bool> r = session.open_document(doc->doc, doc->name, doc->base_dir); !r) {
            message = error_line(r.error(), state->lang);
            return false;
        }
        doc_generation_ = session.generation();
    }
    detached_scene_.clear();
    step_ = k;
    const LessonStep& step = lesson_->steps[k];
    state->lesson = file_;
    state->lesson_step = k;
    state->playback.playing = false;
    // The step's panels.
    state->tab = step.panels.profile ? Tab::mach : step.panels.maps ? Tab::maps : step.panels.compare ? Tab::compare : Tab::step;
    if (step.map) state->maps.spec = *step.map;
    state->panels.inspector = step.panels.inspector;
    state->panels.lesson = step.panels.lesson;
    // The stage: the whole picture, or the focused polygon refitted on the next frame.
    const FocusKind focus = step.show.kind;
    state->stage.mode = focus == FocusKind::none || focus == FocusKind::profile ? StageMode::mesh : StageMode::polygon;
    state->stage.zoom = 0.0f;
    state->stage.follow = true;
    state->stage.fitted_polygon.reset();
    // The profile line: a horizontal one is its row between its ends; any other runs along the
    // line between the two pixels' centres.
    state->mach.along_line = false;
    if (focus == FocusKind::profile) {
        state->mach.follow_scanline = false;
        state->mach.row = step.show.y;
        state->mach.x_min = std::min(step.show.x, step.show.x1);
        state->mach.x_max = std::max(step.show.x, step.show.x1) + 1;
        if (step.show.y != step.show.y1) {
            state->mach.along_line = true;
            state->mach.line = ProfileLine{step.show.x + 0.5, step.show.y + 0.5, step.show.x1 + 0.5, step.show.y1 + 0.5};
            state->mach.x_min = state->mach.x_max = 0;
        }
    } else {
        state->mach.follow_scanline = true;
        state->mach.x_min = state->mach.x_max = 0;
    }
    pending_focus_ = true;
    focus_step_.reset();
    texts_ = StepTexts{};
    texts_generation_ = ~std::uint64_t(0);
    update(session, state);
    return true;
}

Focus LessonPlayer::shown_focus(const ViewState& state) const {
    if (!lesson_ || detached()) return Focus{};
    return exercise_focus(*lesson_, step_, state.exercise_seed);  // the step's own focus when it has no exercise
}

const Concealment* LessonPlayer::concealment(const ViewState& state) const {
    if (!lesson_ || detached() || !exercise.instance || exercise.built_lesson != lesson_.get() || exercise.built_step != step_) return nullptr;
    const std::string& key = exercise.instance->key;
    if (state.solved_exercises.count(key) > 0 || state.revealed_exercises.count(key) > 0) return nullptr;
    return exercise.instance->concealment.active() ? &exercise.instance->concealment : nullptr;
}

// The step's exercise built for the student's seed from the recording shown, before any panel
// draws (the texts, the inspector and the stage's header hide what it asks).
void LessonPlayer::refresh_step_exercise(const Session& session, const ViewState& state) {
    const Snapshot& snap = session.view();
    ExerciseData d;
    d.lesson = lesson_.get();
    d.step = step_;
    d.scene = snap.scene.get();
    d.recording = snap.traced ? &snap.traced->recording : nullptr;
    d.generation = snap.generation;
    d.lang = state.lang;
    d.seed = state.exercise_seed;
    d.solved = &state.solved_exercises;
    d.revealed = &state.revealed_exercises;
    if (state.stage.picked) d.picked = &*state.stage.picked;
    refresh_exercise(d, &exercise);
}

void LessonPlayer::update(Session& session, ViewState* state) {
    if (!lesson_ || detached()) return;
    const Snapshot& snap = session.view();
    const bool landed = snap.generation >= doc_generation_ && snap.scene != nullptr && (snap.traced || !snap.trace_error.empty());
    if (!landed) return;
    // Another seed moves the question to another pixel: the view goes there too.
    if (state->exercise_seed != focus_seed_ && lesson_->steps[step_].exercise) pending_focus_ = true;
    if (pending_focus_) {
        pending_focus_ = false;
        focus_seed_ = state->exercise_seed;
        const Focus f = shown_focus(*state);
        if (snap.traced) {
            const Recording& rec = snap.traced->recording;
            std::optional<std::size_t> at;
            switch (f.kind) {
                case FocusKind::none:
                case FocusKind::profile: at = last_step(rec); break;
                case FocusKind::polygon:
                    for (std::uint32_t i = 0; i < rec.polygon_count(); ++i)
                        if (f.polygon && rec.source_polygon(i) == *f.polygon) {
                            at = rec.step_of(StepKind::polygon, i);
                            break;
                        }
                    break;
                case FocusKind::scanline:
                    for (std::uint32_t i = 0; i < rec.scanline_count(); ++i) {
                        if (rec.scanline_row(i) != f.y) continue;
                        const ScanlineSpan sl = rec.scanline_span(i);
                        if (f.polygon && rec.source_polygon(sl.polygon) != *f.polygon) continue;
                        at = sl.step;
                        break;
                    }
                    break;
                case FocusKind::pixel: at = step_for_pixel(rec, f.x, f.y); break;
            }
            if (at) {
                state->step = *at;
                if (f.kind == FocusKind::polygon || f.kind == FocusKind::scanline || f.kind == FocusKind::pixel) focus_step_ = *at;
            } else {
                state->step = 0;
                message = tr(state->lang, Text::lesson_draws_nothing);
            }
        }
    }
    refresh_step_exercise(session, *state);
    if (texts_generation_ != snap.generation || texts_step_ != step_ || texts_lang_ != state->lang || texts_lesson_ != lesson_.get() ||
        texts_concealment_ != concealment(*state) || texts_seed_ != state->exercise_seed)
        fill_texts(session, *state);
}

void LessonPlayer::fill_texts(const Session& session, const ViewState& state) {
    const Snapshot& snap = session.view();
    const Language lang = state.lang;
    texts_generation_ = snap.generation;
    texts_step_ = step_;
    texts_lang_ = lang;
    texts_lesson_ = lesson_.get();
    texts_concealment_ = concealment(state);
    texts_seed_ = state.exercise_seed;
    const Focus focus = shown_focus(state);
    const LessonStep& step = lesson_->steps[step_];
    texts_ = StepTexts{};
    texts_.ready = true;
    const Recording empty;
    const Recording& rec = snap.traced ? snap.traced->recording : empty;
    const std::string l = lang == Language::pt ? "pt" : "en";
    auto fill = [&](const LocalText& t, const std::string& where) -> std::string {
        Result<std::string> r = render_text_at(*lesson_, step_, focus, t.in(lang), lang, *snap.scene, rec, where + "/" + l, texts_concealment_);
        if (r) return *r;
        if (texts_.error.empty()) texts_.error = error_line(r.error(), lang);
        return t.in(lang);
    };
    texts_.title = fill(step.title, "/title");
    texts_.text = fill(step.text, "/text");
    for (std::size_t i = 0; i < step.questions.size(); ++i) {
        const std::string q = "/questions/" + std::to_string(i);
        texts_.questions.push_back({fill(step.questions[i].prompt, q + "/prompt"), fill(step.questions[i].answer, q + "/answer")});
    }
    if (!texts_.error.empty() && !snap.traced && !snap.trace_error.empty()) texts_.error += " (" + error_line(snap.trace_problem, lang) + ")";
}

// --- The panel ------------------------------------------------------------------------------

namespace {

void heading(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_PlotHistogram));
    WrappedText(text);
    ImGui::PopStyleColor();
}

std::string entry_label(const LessonEntry& e, Language lang) {
    std::string label = e.file.stem().string();
    if (e.error.empty()) label += "  " + e.title.in(lang);
    else label += tr(lang, Text::lesson_does_not_load);
    return label;
}

// The lesson list: a combo of lessons/ (a file that does not load says why).
void lesson_list(LessonPlayer& player, Session& session, ViewState* state) {
    const Language lang = state->lang;
    const std::optional<std::size_t> at = player.catalog_index();
    if (player.catalog().empty()) return;
    std::string preview = at ? entry_label(player.catalog()[*at], lang) : player.file().filename().string();
    // A preview that does not fit the box: the file's name alone (the title is the heading below).
    const float room = ImGui::GetContentRegionAvail().x - ImGui::GetFrameHeight() - ImGui::GetStyle().FramePadding.x * 2;
    if (ImGui::CalcTextSize(preview.c_str()).x > room) preview = player.file().stem().string();
    ImGui::SetNextItemWidth(-1.0f);
    if (!ImGui::BeginCombo("##lessons", preview.c_str())) return;
    for (std::size_t i = 0; i < player.catalog().size(); ++i) {
        const LessonEntry& e = player.catalog()[i];
        const std::string label = entry_label(e, lang) + "##" + std::to_string(i);
        if (ImGui::Selectable(label.c_str(), at && *at == i)) {
            if (!e.error.empty()) {
                player.message = error_line(e.load_error, lang);
            } else if (Result<bool> r = player.open(e.file, 0, session, state); !r) {
                player.message = error_line(r.error(), lang);
            }
        }
        if (!e.error.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", error_line(e.load_error, lang).c_str());
    }
    ImGui::EndCombo();
}

// The language switch (E does the same).
void language_switch(ViewState* state) {
    int l = state->lang == Language::pt ? 0 : 1;
    ImGui::RadioButton("Português (pt-BR)", &l, 0);
    SameLineIfFits(ImGui::CalcTextSize("English").x + ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::RadioButton("English", &l, 1);
    state->lang = l == 0 ? Language::pt : Language::en;
}

// Previous / next lesson and step, on one row when they fit, else wrapping (Portuguese labels at
// 2x or 3x). They may open another lesson.
void navigation_buttons(LessonPlayer& player, Session& session, ViewState* state, Language lang) {
    const std::optional<std::size_t> at = player.catalog_index();
    const std::size_t n = player.step_count(), k = player.step();
    const bool has_prev_lesson = at && *at > 0, has_next_lesson = at && *at + 1 < player.catalog().size();
    const float pad = ImGui::GetStyle().FramePadding.x * 2.0f;
    auto same_line_or_wrap = [&](Text label) {
        ImGui::SameLine();
        if (ImGui::GetContentRegionAvail().x < ImGui::CalcTextSize(tr(lang, label), nullptr, true).x + pad) ImGui::NewLine();
    };
    ImGui::BeginDisabled(!has_prev_lesson);
    if (ImGui::Button(tr(lang, Text::lesson_previous_lesson))) player.previous_lesson(session, state);
    ImGui::EndDisabled();
    same_line_or_wrap(Text::lesson_previous_step);
    ImGui::BeginDisabled(k == 0);
    if (ImGui::Button(tr(lang, Text::lesson_previous_step))) player.previous_step(session, state);
    ImGui::EndDisabled();
    same_line_or_wrap(Text::lesson_next_step);
    ImGui::BeginDisabled(k + 1 >= n);
    if (ImGui::Button(tr(lang, Text::lesson_next_step))) player.next_step(session, state);
    ImGui::EndDisabled();
    same_line_or_wrap(Text::lesson_next_lesson);
    ImGui::BeginDisabled(!has_next_lesson);
    if (ImGui::Button(tr(lang, Text::lesson_next_lesson))) player.next_lesson(session, state);
    ImGui::EndDisabled();
}

// The step's questions, each answer folded (A unfolds / folds them all).
void step_questions(const StepTexts& t, const UiModes& modes, Language lang) {
    if (t.questions.empty()) return;
    ImGui::Spacing();
    WrappedText(tr(lang, Text::lesson_questions));
    for (std::size_t i = 0; i < t.questions.size(); ++i) {
        ImGui::PushID(int(i));
        ImGui::Bullet();
        WrappedText(t.questions[i].prompt);
        ImGui::Indent();
        if (modes.answers_changed) ImGui::SetNextItemOpen(modes.show_answers);
        if (ImGui::TreeNodeEx("##answer", ImGuiTreeNodeFlags_SpanAvailWidth, "%s", tr(lang, Text::lesson_answer))) {
            WrappedText(t.questions[i].answer);
            ImGui::TreePop();
        }
        ImGui::Unindent();
        ImGui::PopID();
    }
}

// The lesson's title, the step counter, "you left this step", the step's text, questions and exercise.
void step_body(LessonPlayer& player, Session& session, AppState* state, Language lang) {
    heading(player.lesson()->title.in(lang));
    char counter[96];
    std::snprintf(counter, sizeof counter, tr(lang, Text::lesson_step_counter), player.step() + 1, player.step_count());
    DimWrappedText(counter);
    // The recording shows another step than the one this text is about: say so, and how to return.
    // One line at the controls' (desk) size, so a small projector's column keeps its text.
    if (player.away(state->view)) {
        OneLineBadge(format(tr(lang, Text::lesson_left_step), state->view.step + 1, *player.focus_step() + 1),
                     state->view.presentation ? std::clamp(1.0f / state->view.scale, 0.3f, 1.0f) : 1.0f);
    }
    const StepTexts& t = player.texts();
    if (!t.ready) {
        WrappedText(tr(lang, Text::lesson_rendering_step));
        return;
    }
    heading(t.title);
    ImGui::Spacing();
    WrappedText(t.text);
    step_questions(t, state->modes, lang);
    LessonExercise(player, session, state);
    if (!t.error.empty()) {
        ImGui::Spacing();
        WrappedTextF("%s %s", tr(lang, Text::lesson_unfilled), t.error.c_str());
    }
}

}  // namespace

void LessonPanel(LessonPlayer& player, Session& session, AppState* state) {
    ViewState* view = &state->view;
    const Language lang = view->lang;
    ImGui::PushID("lesson-panel");
    // Presentation: the lesson list, the language switch and the buttons are the lecturer's (the
    // keys do the same: L / K, E, Enter / Backspace), at desk text size like the toolbar, so the
    // column's height goes to the lesson's text.
    const float controls_scale = view->presentation ? std::clamp(1.0f / view->scale, 0.3f, 1.0f) : 1.0f;
    PushWidgetScale(controls_scale);
    lesson_list(player, session, view);
    language_switch(view);
    if (!player.has_lesson()) {
        PopWidgetScale(controls_scale);
        WrappedText(tr(lang, Text::lesson_none_open));
        if (!player.message.empty()) WrappedText(player.message);
        ImGui::PopID();
        return;
    }
    navigation_buttons(player, session, view, lang);
    PopWidgetScale(controls_scale);
    ImGui::Separator();
    if (!player.has_lesson()) {
        ImGui::PopID();
        return;
    }
    if (player.detached()) {
        // A scene of the student's own is on screen: the step's text is not about it.
        heading(player.lesson()->title.in(lang));
        WrappedText(format(tr(lang, Text::lesson_detached), player.detached_scene().c_str()));
        if (ImGui::Button(format(tr(lang, Text::lesson_back_to_lesson), player.step() + 1).c_str())) player.go_to(player.step(), session, view);
        ImGui::PopID();
        return;
    }
    step_body(player, session, state, lang);
    // The controls were edited: the numbers follow them, not the lesson's settings.
    if (session.controls() != read_controls(session.opened_document())) {
        ImGui::Spacing();
        WrappedText(tr(lang, Text::lesson_controls_differ));
        if (ImGui::Button(tr(lang, Text::lesson_back_to_step))) session.set_controls(read_controls(session.opened_document()));
    }
    if (!player.message.empty()) {
        ImGui::Spacing();
        WrappedText(player.message);
    }
    ImGui::PopID();
}

}  // namespace shadestep::ui
