#include "shadestep/ui/exercise_panel.hpp"

#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/error_words.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/theme.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID, SetActiveID, GetInputTextState

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <random>

namespace shadestep::ui {

namespace {

void set_text(std::array<char, 24>* field, std::uint64_t v) {
    std::snprintf(field->data(), field->size(), "%llu", static_cast<unsigned long long>(v));
}

std::optional<std::uint64_t> read_seed(const char* text) {
    std::string_view s(text);
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

std::string printed(double v, int decimals, Language lang) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    if (lang == Language::pt)
        for (char& c : s)
            if (c == '.') c = ',';
    return s;
}

// Return ended the answer field's edit (ImGui 1.86 lets go of a one-line field on Enter): it
// takes the keyboard back within the same frame. Taken back a frame or two later (a focus
// request), the keys typed just after Return went elsewhere: Ctrl+A to nothing, the characters
// behind the old answer or nowhere, the next Return to the lesson's stepping, and the panel still
// showed the old answer's verdict. Esc from now on drops only what is typed after this Return.
void keep_editing(ImGuiID field, const char* checked) {
    ImGuiContext& g = *ImGui::GetCurrentContext();
    ImGuiInputTextState* edit = ImGui::GetInputTextState(field);
    if (edit == nullptr || g.ActiveId != 0) return;
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    ImGui::SetActiveID(field, window);
    ImGui::SetFocusID(field, window);
    // What InputText declares when it is activated (imgui_widgets.cpp, InputTextEx).
    g.ActiveIdUsingNavDirMask |= (1 << ImGuiDir_Left) | (1 << ImGuiDir_Right);
    g.ActiveIdUsingNavInputMask |= (1 << ImGuiNavInput_Cancel);
    g.ActiveIdUsingKeyInputMask |= (ImU64(1) << ImGuiKey_Home) | (ImU64(1) << ImGuiKey_End);
    const int n = int(std::strlen(checked));
    edit->InitialTextA.resize(n + 1);
    std::memcpy(edit->InitialTextA.Data, checked, std::size_t(n) + 1);
}

}  // namespace

void refresh_exercise(const ExerciseData& d, ExerciseView* v) {
    const bool same = v->built_lesson == d.lesson && v->built_step == d.step && v->built_seed == d.seed &&
                      v->built_lang == d.lang && v->built_generation == d.generation;
    if (same) return;
    const bool other_exercise = v->built_lesson != d.lesson || v->built_step != d.step || v->built_seed != d.seed;
    v->built_lesson = d.lesson;
    v->built_step = d.step;
    v->built_seed = d.seed;
    v->built_lang = d.lang;
    v->built_generation = d.generation;
    v->instance.reset();
    v->error.clear();
    if (other_exercise) {
        // A click made before the exercise opened is not its answer.
        v->seen_pick = d.picked != nullptr ? std::optional<PixelPick>(*d.picked) : std::nullopt;
        v->input.fill('\0');
        v->hints_shown = 0;
        v->last.reset();
        set_text(&v->seed_text, d.seed);
    }
    if (d.lesson == nullptr || d.step >= d.lesson->steps.size() || !d.lesson->steps[d.step].exercise) return;
    if (d.scene == nullptr || d.recording == nullptr) return;
    Result<ExerciseInstance> ex = make_exercise(*d.lesson, d.step, d.seed, d.lang, *d.scene, *d.recording);
    if (ex) v->instance = std::move(ex).value();
    else v->error = error_line(ex.error(), d.lang);
    // A language switch re-words the last verdict.
    if (v->instance && v->last) v->last = check_answer(*v->instance, v->input.data());
}

ExerciseResult submit_answer(const ExerciseData& d, ExerciseView* v) {
    ExerciseResult out;
    refresh_exercise(d, v);
    if (!v->instance) return out;
    v->last = check_answer(*v->instance, v->input.data());
    if (v->last->verdict == Verdict::right) out.solved = v->instance->key;
    return out;
}

std::pair<std::size_t, std::size_t> exercise_progress(const Lesson& lesson, const std::set<std::string>& solved) {
    std::size_t total = 0, done = 0;
    const std::string file = std::filesystem::path(lesson.file).filename().string();
    for (const LessonStep& s : lesson.steps) {
        if (!s.exercise) continue;
        ++total;
        if (solved.count(file + "#" + s.exercise->id)) ++done;
    }
    return {total, done};
}

std::string shown_answer(const ExerciseInstance& ex) { return exercise_answer_text(ex); }

// A choice's options as buttons, a pixel exercise's click on the stage: the answer they give,
// checked, or nothing this frame.
std::optional<ExerciseResult> OptionsAndClicks(const ExerciseData& d, ExerciseView* v) {
    const ExerciseInstance& ex = *v->instance;
    std::optional<ExerciseResult> out;
    for (const ExerciseInstance::Option& o : ex.options) {
        // A value fits a button; a statement is its letter's button and the text wrapped beside it.
        const std::string label = (o.text.empty() ? exercise_option_text(ex, o) : std::string(1, o.letter)) + "##option";
        if (o.text.empty()) SameLineIfFits(ImGui::CalcTextSize(label.c_str(), nullptr, true).x + ImGui::GetStyle().FramePadding.x * 2.0f);
        const bool picked = ImGui::Button(label.c_str());
        if (!o.text.empty()) {
            ImGui::SameLine();
            WrappedText(o.text);
        }
        if (picked) {
            v->input.fill('\0');
            v->input[0] = o.letter;
            out = submit_answer(d, v);
        }
    }
    if (ex.pixel) {
        DimWrappedText(tr(d.lang, Text::ex_click_pixel));
        if (d.picked != nullptr && d.picked->in_image &&
            (!v->seen_pick || v->seen_pick->x != d.picked->x || v->seen_pick->y != d.picked->y || v->seen_pick->at_step != d.picked->at_step)) {
            v->seen_pick = *d.picked;
            std::snprintf(v->input.data(), v->input.size(), "%d, %d", d.picked->x, d.picked->y);
            out = submit_answer(d, v);
        }
    }
    return out;
}

ExerciseResult ExercisePanel(const ExerciseData& d, ExerciseView* v) {
    ExerciseResult out;
    if (d.lesson == nullptr || d.step >= d.lesson->steps.size() || !d.lesson->steps[d.step].exercise) return out;
    refresh_exercise(d, v);
    const Language lang = d.lang;
    ImGui::PushID("exercise");
    ImGui::Spacing();
    ImGui::Separator();
    const std::string key = v->instance ? v->instance->key : std::string();
    const bool solved = d.solved != nullptr && !key.empty() && d.solved->count(key) > 0;
    const bool revealed = !solved && d.revealed != nullptr && !key.empty() && d.revealed->count(key) > 0;
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_PlotHistogram));
    ImGui::TextUnformatted(tr(lang, Text::ex_heading));
    ImGui::PopStyleColor();
    if (solved || revealed) {
        const std::string label = std::string("(") + tr(lang, solved ? Text::ex_solved : Text::ex_revealed) + ")";
        SameLineIfFits(ImGui::CalcTextSize(label.c_str()).x);
        ImGui::TextDisabled("%s", label.c_str());
    }
    if (d.solved != nullptr) {
        const auto [total, done] = exercise_progress(*d.lesson, *d.solved);
        const std::size_t shown = d.revealed != nullptr ? exercise_progress(*d.lesson, *d.revealed).second : 0;
        DimWrappedText(shown > 0 ? format(tr(lang, Text::ex_progress_revealed), done, total, shown)
                                 : format(tr(lang, Text::ex_progress), done, total));
    }
    if (!v->instance) {
        WrappedText(v->error.empty() ? tr(lang, Text::ex_not_ready) : v->error);
        ImGui::PopID();
        return out;
    }
    const ExerciseInstance& ex = *v->instance;
    WrappedText(ex.prompt);
    if (solved || revealed) WrappedText(shown_answer(ex));
    else DimWrappedText(tr(lang, Text::ex_hidden_note));
    DimWrappedText(ex.tolerance > 0 ? format(tr(lang, Text::ex_tolerance), printed(ex.tolerance, 3, lang).c_str())
                                    : std::string(tr(lang, Text::ex_exact)));
    if (ex.tolerance <= 0 && ImGui::IsItemHovered()) TipWrapped(tr(lang, Text::tip_exact));
    // A choice: one button per option (its letter can be typed too); a pixel: a click on the stage.
    if (std::optional<ExerciseResult> chosen = OptionsAndClicks(d, v)) out = *chosen;
    // The answer: Enter checks (the window's stepping keys are off while the field has the keyboard).
    if (v->focus_input) {
        ImGui::SetKeyboardFocusHere();
        v->focus_input = false;
    }
    const ImGuiStyle& st = ImGui::GetStyle();
    const auto field_width = [&](Text label) {
        const float room = ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(tr(lang, label), nullptr, true).x - st.ItemInnerSpacing.x;
        return std::max(ImGui::GetFontSize() * 3.0f, std::min(ImGui::GetFontSize() * 8.0f, room));
    };
    const auto button_width = [&](Text label) { return ImGui::CalcTextSize(tr(lang, label), nullptr, true).x + st.FramePadding.x * 2.0f; };
    ImGui::SetNextItemWidth(field_width(Text::ex_answer));
    const bool enter = ImGui::InputText(tr(lang, Text::ex_answer), v->input.data(), v->input.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter) keep_editing(ImGui::GetItemID(), v->input.data());  // keep typing after a wrong answer
    if (v->release_input) {  // a focus request from the last frame made it active just now: undone
        if (ImGui::IsItemActive()) ImGui::ClearActiveID();
        v->release_input = false;
    }
    SameLineIfFits(button_width(Text::ex_check));
    const bool clicked = ImGui::Button(tr(lang, Text::ex_check));
    DimWrappedText(tr(lang, Text::ex_keys));
    if (enter || clicked) out = submit_answer(d, v);
    if (v->last) {
        const ImVec4 colour = v->last->verdict == Verdict::right ? ImVec4(0.0f, 0.62f, 0.45f, 1.0f)    // Okabe-Ito bluish green
                              : v->last->verdict == Verdict::wrong ? ImVec4(0.84f, 0.37f, 0.0f, 1.0f)  // vermillion
                                                                   : ImVec4(0.90f, 0.62f, 0.0f, 1.0f); // orange
        ImGui::PushStyleColor(ImGuiCol_Text, colour);
        WrappedText(v->last->message);
        ImGui::PopStyleColor();
    }
    // Hints, one at a time.
    for (std::size_t i = 0; i < v->hints_shown && i < ex.hints.size(); ++i) {
        ImGui::Bullet();
        WrappedText(ex.hints[i]);
    }
    ImGui::BeginDisabled(v->hints_shown >= ex.hints.size());
    const std::string hint_label = std::string(tr(lang, Text::ex_hint)) + " (" + std::to_string(std::min(v->hints_shown, ex.hints.size())) +
                                   "/" + std::to_string(ex.hints.size()) + ")###hint";
    if (ImGui::Button(hint_label.c_str())) ++v->hints_shown;
    ImGui::EndDisabled();
    if (!solved && !revealed) {
        SameLineIfFits(button_width(Text::ex_reveal));
        if (ImGui::Button(tr(lang, Text::ex_reveal))) out.revealed = ex.key;
    }
    // The seed: typed (Enter) or picked by the app.
    ImGui::SetNextItemWidth(field_width(Text::ex_seed));
    if (ImGui::InputText(tr(lang, Text::ex_seed), v->seed_text.data(), v->seed_text.size(),
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsDecimal)) {
        if (const std::optional<std::uint64_t> s = read_seed(v->seed_text.data())) out.seed = *s;
        else set_text(&v->seed_text, d.seed);
    }
    if (ImGui::IsItemHovered()) TipWrapped(tr(lang, Text::tip_seed));
    SameLineIfFits(button_width(Text::ex_seed_new));
    if (ImGui::Button(tr(lang, Text::ex_seed_new))) {
        std::random_device rd;
        out.seed = (std::uint64_t(rd()) << 32 | rd()) % 1000000 + 1;  // short enough to read out in class
    }
    ImGui::PopID();
    return out;
}

void LessonExercise(LessonPlayer& player, const Session& session, AppState* state) {
    if (!player.has_lesson()) return;
    const Snapshot& snap = session.view();
    ExerciseData d;
    d.lesson = player.lesson();
    d.step = player.step();
    d.scene = snap.scene.get();
    // Only once the step's own render landed (the player filled its texts from it).
    d.recording = snap.traced && player.texts().ready ? &snap.traced->recording : nullptr;
    d.generation = snap.generation;
    d.lang = state->view.lang;
    d.seed = state->view.exercise_seed;
    d.solved = &state->view.solved_exercises;
    d.revealed = &state->view.revealed_exercises;
    if (state->view.stage.picked) d.picked = &*state->view.stage.picked;
    // X asked for the answer field: the field takes the keyboard on this frame,
    // or the status line says the step has no exercise.
    if (state->modes.release_answer) {
        state->modes.release_answer = false;
        player.exercise.release_input = true;
        player.exercise.focus_input = false;
    }
    if (state->modes.focus_answer) {
        state->modes.focus_answer = false;
        const bool has_exercise = d.step < d.lesson->steps.size() && d.lesson->steps[d.step].exercise.has_value();
        if (has_exercise) player.exercise.focus_input = true, player.exercise.release_input = false;
        else state->message = tr(state->view.lang, Text::message_no_exercise);
    }
    const ExerciseResult r = ExercisePanel(d, &player.exercise);
    // A focus request the panel could not take yet (no exercise built this frame): through the
    // state, so that an Esc or a Tab queued before the next frame cancels it (the keyboard is
    // never trapped in the field).
    if (player.exercise.focus_input) {
        player.exercise.focus_input = false;
        state->modes.focus_answer = true;
    }
    if (r.solved) state->view.solved_exercises.insert(*r.solved);
    if (r.revealed) state->view.revealed_exercises.insert(*r.revealed);
    if (r.seed) state->view.exercise_seed = *r.seed;
}

}  // namespace shadestep::ui
