// The lesson panel: every step of every lesson in lessons/ walked headless in both languages,
// its narrative filled by the core and on screen (ImGui's text log of the frame), the step's
// scene document equal to the core's step_scene, the focus applied, the fonts covering every
// character of the lessons, the state file keeping lesson, step and language; and two hostile
// cases: switching lessons during playback and a lesson whose scene draws nothing.
#include "cli_runner.hpp"
#include "png.hpp"
#include "shadestep/headless_ui/headless_ui.hpp"
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/stepping.hpp"
#include "shadestep/ui/theme.hpp"
#include "shadestep/ui/workspace.hpp"
#include "headless_suite.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <array>
#include <cctype>
#include <fstream>
#include <map>
#include <string>

namespace shadestep::ui {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 1280, kH = 800;

fs::path lessons_dir() { return fs::path(SHADESTEP_LESSONS); }

using testing::out_dir;

class LessonPanelHeadless : public testing::HeadlessSuite<1920, 1080> {
protected:
    // n frames of the workspace with the lesson player; the text the last one drew, read back
    // from its draw lists (every glyph quad mapped to its character through the font atlas).
    std::string frames(Session& session, AppState& state, WorkspaceCache& cache, LessonPlayer& player, int n = 2,
                       Framebuffer* last = nullptr, int w = kW, int h = kH) {
        Framebuffer f = HeadlessSuite::frames(session, state, cache, n, &player, w, h);
        if (last != nullptr) *last = std::move(f);
        return drawn_text();
    }
};

// The first line of a text, at most n bytes, cut at a UTF-8 boundary, without its spaces (as
// drawn_text() reads the screen).
std::string prefix(const std::string& text, std::size_t n) {
    std::string p;
    for (char c : text.substr(0, std::min(text.find('\n'), n)))
        if (c != ' ') p += c;
    while (!p.empty() && (static_cast<unsigned char>(p.back()) & 0xC0) == 0x80) p.pop_back();
    if (!p.empty() && (static_cast<unsigned char>(p.back()) & 0x80) != 0) p.pop_back();
    return p;
}

// One test per lesson file (parameterized): each stays short under the sanitizers.
std::vector<std::string> lesson_names() {
    std::vector<std::string> names;
    for (const LessonEntry& e : list_lessons(lessons_dir())) names.push_back(e.file.filename().string());
    return names;
}
std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
    std::string n;
    for (char c : info.param.substr(0, info.param.size() - 5)) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return "L" + n;
}

class LessonDocs : public ::testing::TestWithParam<std::string> {};

TEST_P(LessonDocs, EveryStepsDocumentIsTheCoresStepScene) {
    // What the session renders for a step (its document with the controls written back in) is
    // the core's step_scene: the same image, bit for bit.
    const fs::path file = lessons_dir() / GetParam();
    Result<Lesson> lesson = load_lesson(file);
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    for (std::size_t k = 0; k < lesson->steps.size(); ++k) {
        Result<StepDocument> doc = step_document(*lesson, j, file, k);
        ASSERT_TRUE(doc.ok()) << doc.error().message();
        const nlohmann::json rendered = apply_controls(doc->doc, read_controls(doc->doc));
        Result<Scene> scene = scene_from_doc(rendered, doc->name, doc->base_dir);
        ASSERT_TRUE(scene.ok()) << scene.error().message();
        const Scene want = step_scene(*lesson, k);
        EXPECT_EQ(scene->shading.method, want.shading.method) << file << " step " << k;
        const Framebuffer a = render(*scene), b = render(want);
        ASSERT_EQ(a.width, b.width);
        EXPECT_TRUE(a.color == b.color) << file.filename() << " step " << k + 1 << ": the document renders differently";
    }
}
INSTANTIATE_TEST_SUITE_P(Lessons, LessonDocs, ::testing::ValuesIn(lesson_names()), param_name);

TEST(LessonCatalog, ListsTheSeventeenLessonsInOrder) {
    const std::vector<LessonEntry> all = list_lessons(lessons_dir());
    ASSERT_EQ(all.size(), 17u);
    for (const LessonEntry& e : all) EXPECT_EQ(e.error, "") << e.file;
    EXPECT_EQ(all.front().file.filename(), "01-illumination.json");
    EXPECT_EQ(all.back().file.filename(), "17-deck-programs.json");
}

class LessonWalk : public LessonPanelHeadless, public ::testing::WithParamInterface<std::string> {};

TEST_P(LessonWalk, EveryStepInBothLanguages) {
    Session session;  // no OpenGL reference: the texts and the focus are under test here
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    std::size_t steps = 0, on_screen = 0;
    {
        const LessonEntry e{lessons_dir() / GetParam(), {}, 0, "", {}};
        Result<bool> opened = player.open(e.file, 0, session, &state.view);
        ASSERT_TRUE(opened.ok()) << opened.error().message();
        const Lesson& lesson = *player.lesson();
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            if (k > 0) {
                // The key the clicker / keyboard sends.
                keys_.push_back(Key::next_lesson_step);
                frames(session, state, cache, player, 1);
            }
            ASSERT_EQ(player.step(), k) << e.file;
            session.wait_idle();
            Result<StepRender> r = render_step(lesson, k);
            ASSERT_TRUE(r.ok());
            for (Language lang : {Language::pt, Language::en}) {
                state.view.lang = lang;
                const std::string log = frames(session, state, cache, player, 1);
                const StepTexts& t = player.texts();
                ASSERT_TRUE(t.ready) << e.file << " step " << k + 1;
                EXPECT_EQ(t.error, "") << e.file << " step " << k + 1;
                // The panel's text is the core's filling of this step (what the export prints),
                // with what the step's open exercise hides as "?".
                Result<std::string> want = render_text_at(lesson, k, player.shown_focus(state.view), lesson.steps[k].text.in(lang), lang,
                                                          r->scene, r->traced.recording, "", player.concealment(state.view));
                ASSERT_TRUE(want.ok());
                EXPECT_EQ(t.text, *want) << e.file.filename() << " step " << k + 1;
                EXPECT_NE(t.text, lesson.steps[k].text.in(lang).empty() ? "x" : "") << "empty narrative";
                ASSERT_EQ(t.questions.size(), lesson.steps[k].questions.size());
                // And it reached the screen: the title and the narrative's first line are in the frame's text.
                EXPECT_TRUE(testing::contains(log, prefix(t.title, 40))) << e.file.filename() << " step " << k + 1 << ": " << t.title;
                const bool shown = testing::contains(log, prefix(t.text, 60));
                EXPECT_TRUE(shown) << e.file.filename() << " step " << k + 1 << ": " << prefix(t.text, 60);
                on_screen += shown;
                EXPECT_TRUE(testing::contains(log, prefix(lesson.title.in(lang), 200)));
            }
            // The focus: the step's pixel / scanline / polygon is the recording's current step.
            const Focus& f = lesson.steps[k].show;
            ASSERT_TRUE(session.view().traced);
            const Recording& rec = session.view().traced->recording;
            const StepContext ctx = context_of(rec, state.view.step);
            if (f.kind == FocusKind::pixel) {
                ASSERT_TRUE(ctx.pixel) << e.file << " step " << k + 1;
                EXPECT_EQ(int(rec.pixels[*ctx.pixel].x), f.x);
                EXPECT_EQ(rec.scanline_row(rec.pixels[*ctx.pixel].scanline), f.y);
            } else if (f.kind == FocusKind::scanline) {
                ASSERT_TRUE(ctx.scanline) << e.file << " step " << k + 1;
                EXPECT_EQ(rec.scanline_row(*ctx.scanline), f.y);
            } else if (f.kind == FocusKind::polygon) {
                ASSERT_TRUE(ctx.polygon);
                EXPECT_EQ(rec.polygon(*ctx.polygon).source_polygon, *f.polygon);
            } else {
                EXPECT_EQ(state.view.step, last_step(rec));
            }
            // The panels the step asks for.
            const shadestep::Panels& want = lesson.steps[k].panels;
            const Tab want_tab = want.profile ? Tab::mach : want.maps ? Tab::maps : want.compare ? Tab::compare : Tab::step;
            EXPECT_EQ(state.view.tab, want_tab);
            EXPECT_EQ(state.view.panels.inspector, lesson.steps[k].panels.inspector);
            if (f.kind == FocusKind::profile) {
                EXPECT_FALSE(state.view.mach.follow_scanline);
                EXPECT_EQ(state.view.mach.row, f.y);
            }
            ++steps;
        }
        EXPECT_EQ(state.view.lesson, e.file);
    }
    EXPECT_GE(steps, 4u);
    EXPECT_EQ(on_screen, 2 * steps);
}
INSTANTIATE_TEST_SUITE_P(Lessons, LessonWalk, ::testing::ValuesIn(lesson_names()), param_name);

TEST_F(LessonPanelHeadless, ScreenshotOfTheLessonPanelInPresentationMode) {
    Session session(headless_ui::gl_reference_renderer());
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    player.set_catalog(list_lessons(lessons_dir()));
    ASSERT_TRUE(player.open(lessons_dir() / "06-gouraud-scanline.json", 1, session, &state.view).ok());
    state.view.presentation = true;
    state.view.scale = 1.5f;
    state.view.panels.controls = false;
    session.wait_idle();
    Framebuffer f;
    const std::string log = frames(session, state, cache, player, 8, &f, 1920, 1080);
    ASSERT_EQ(f.width, 1920);
    EXPECT_TRUE(testing::contains(log, prefix(player.texts().text, 50)));
    // pt-BR is the default: the accents are in the text the panel drew.
    EXPECT_TRUE(testing::contains(log, "Passo2de")) << "log of " << log.size() << " bytes: " << log.substr(0, 1400);
    ASSERT_TRUE(io::write_png(out_dir() / "lesson-panel.png", f).ok());
}

TEST_F(LessonPanelHeadless, SlideSizeFramesStayWithinTheDrawListLimits) {
    // At 1920x1080 the fitted stage of lesson 04's first step shows tens of thousands of cells:
    // more than a draw list's 16-bit indices hold. The stage must fall back to its texture (an
    // overflow is an ImGui assertion, which aborts), in the window. (The export's figures no
    // longer go through ImGui: ui/figures.)
    Session session;
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    ASSERT_TRUE(player.open(lessons_dir() / "04-vertex-normals.json", 0, session, &state.view).ok());
    for (std::size_t k = 0; k < player.step_count(); ++k) {
        ASSERT_TRUE(player.go_to(k, session, &state.view));
        session.wait_idle();
        Framebuffer f;
        frames(session, state, cache, player, 3, &f, 1920, 1080);
        EXPECT_EQ(f.width, 1920);
    }
}

TEST_F(LessonPanelHeadless, TheFontsHaveEveryCharacterOfTheLessons) {
    // ImGui draws '?' for a code point outside the atlas's glyph ranges: check every one.
    ASSERT_EQ(ui_->set_fonts(FontOptions{}), "");
    fonts_changed();
    ImGui::SetCurrentContext(ui_->imgui());
    ImGuiIO& io = ImGui::GetIO();
    ASSERT_GE(io.Fonts->Fonts.Size, 2);
    std::size_t checked = 0;
    auto check = [&](const std::string& s, const fs::path& file) { checked += expect_glyphs(s, file.filename().string()); };
    for (const LessonEntry& e : list_lessons(lessons_dir())) {
        Result<Lesson> l = load_lesson(e.file);
        ASSERT_TRUE(l.ok());
        for (const LocalText* t : {&l->title, &l->summary}) {
            check(t->pt, e.file);
            check(t->en, e.file);
        }
        for (const LessonStep& s : l->steps) {
            for (const LocalText* t : {&s.title, &s.text}) check(t->pt, e.file), check(t->en, e.file);
            for (const Question& q : s.questions) check(q.prompt.pt, e.file), check(q.answer.pt, e.file), check(q.answer.en, e.file);
            if (s.exercise) {
                check(s.exercise->prompt.pt, e.file), check(s.exercise->prompt.en, e.file);
                for (const LocalText& h : s.exercise->hints) check(h.pt, e.file), check(h.en, e.file);
            }
        }
        // What the core writes for a student: each exercise's hints (the worked formula last) and
        // every message an answer can get (right, wrong, each known mistake's, malformed).
        for (std::size_t k = 0; k < l->steps.size(); ++k) {
            if (!l->steps[k].exercise) continue;
            for (const Language lang : {Language::pt, Language::en}) {
                Result<ExerciseInstance> ex = make_exercise(*l, k, 0, lang);
                ASSERT_TRUE(ex.ok()) << ex.error().message();
                for (const std::string& h : ex->hints) check(h, e.file);
                check(check_answer(*ex, format_number(ex->expected, ex->integer ? 0 : 3, lang)).message, e.file);
                check(check_answer(*ex, "1234567").message, e.file);
                check(check_answer(*ex, "abc").message, e.file);
                for (const auto& [mistake, value] : ex->mistakes) check(check_answer(*ex, format_number(value, 6, lang)).message, e.file);
            }
        }
    }
    EXPECT_GT(checked, 500u);  // accents, Σ, −, ·
}

TEST_F(LessonPanelHeadless, AProfileStepSetsTheMachPanelsRowOrLine) {
    // Lesson 08's profile steps are horizontal: the Mach panel plots that row between the ends.
    // The same lesson with one step's line made diagonal: the panel runs along the line, from
    // pixel centre to pixel centre.
    const fs::path original = lessons_dir() / "08-mach-bands.json";
    std::ifstream in(original);
    nlohmann::json j = nlohmann::json::parse(in);
    std::size_t k = 0;
    while (k < j["steps"].size() && !(j["steps"][k].contains("show") && j["steps"][k]["show"].contains("profile"))) ++k;
    ASSERT_LT(k, j["steps"].size()) << "lesson 08 has no profile step";
    const nlohmann::json from = j["steps"][k]["show"]["profile"]["from"];
    const nlohmann::json to = j["steps"][k]["show"]["profile"]["to"];
    ASSERT_EQ(from[1], to[1]);

    Session session;
    AppState state;
    LessonPlayer player;
    ASSERT_TRUE(player.open(original, k, session, &state.view).ok());
    EXPECT_FALSE(state.view.mach.along_line);
    EXPECT_FALSE(state.view.mach.follow_scanline);
    EXPECT_EQ(state.view.mach.row, from[1].get<int>());
    EXPECT_EQ(state.view.mach.x_min, std::min(from[0].get<int>(), to[0].get<int>()));
    EXPECT_EQ(state.view.mach.x_max, std::max(from[0].get<int>(), to[0].get<int>()) + 1);

    const int y1 = from[1].get<int>() / 2;
    j["steps"][k]["show"]["profile"]["to"] = {to[0].get<int>(), y1};
    const fs::path diagonal = out_dir() / "08-mach-bands-diagonal.json";
    std::ofstream(diagonal) << j.dump(2);
    ASSERT_TRUE(player.open(diagonal, k, session, &state.view).ok());
    EXPECT_TRUE(state.view.mach.along_line);
    EXPECT_EQ(state.view.mach.line.ax, from[0].get<int>() + 0.5);
    EXPECT_EQ(state.view.mach.line.ay, from[1].get<int>() + 0.5);
    EXPECT_EQ(state.view.mach.line.bx, to[0].get<int>() + 0.5);
    EXPECT_EQ(state.view.mach.line.by, y1 + 0.5);
    WorkspaceCache cache;
    session.wait_idle();
    frames(session, state, cache, player, 2);
    EXPECT_TRUE(state.view.mach.along_line);  // drawing the panel keeps the line

    // Back on a step without a profile: the panel follows the scanline again, along no line.
    ASSERT_TRUE(player.open(original, 0, session, &state.view).ok());
    EXPECT_FALSE(state.view.mach.along_line);
}

TEST_F(LessonPanelHeadless, SwitchingLessonsDuringPlaybackAndMidRender) {
    Session session(headless_ui::gl_reference_renderer());
    AppState state;
    WorkspaceCache cache;
    LessonPlayer player;
    player.set_catalog(list_lessons(lessons_dir()));
    ASSERT_TRUE(player.open(lessons_dir() / "05-gouraud-edges.json", 0, session, &state.view).ok());
    session.wait_idle();
    frames(session, state, cache, player, 2);
    handle_key(Key::space, &state, &session.view().traced->recording);
    ASSERT_TRUE(state.view.playback.playing);
    frames(session, state, cache, player, 3);
    // L during playback, then more keys while the next lesson's renders are still running.
    keys_ = {Key::next_lesson};
    frames(session, state, cache, player, 1);
    EXPECT_EQ(player.file().filename(), "06-gouraud-scanline.json");
    EXPECT_FALSE(state.view.playback.playing);
    keys_ = {Key::space, Key::next_lesson, Key::next_lesson_step, Key::next_lesson, Key::previous_lesson_step};
    frames(session, state, cache, player, 1);
    keys_ = {Key::space, Key::next_lesson, Key::next_lesson, Key::next_lesson, Key::next_lesson};  // to 10's 400x400
    frames(session, state, cache, player, 1);
    EXPECT_EQ(player.file().filename(), "12-glsl-per-fragment.json");
    keys_ = {Key::previous_lesson, Key::previous_lesson, Key::next_lesson_step};
    frames(session, state, cache, player, 1);
    EXPECT_EQ(player.file().filename(), "10-gaussian-resolution.json");
    EXPECT_EQ(player.step(), 1u);
    keys_ = {Key::previous_lesson};
    frames(session, state, cache, player, 1);
    session.wait_idle();
    frames(session, state, cache, player, 3);
    EXPECT_EQ(player.file().filename(), "09-phong.json");
    EXPECT_EQ(player.step(), 0u);
    ASSERT_TRUE(player.texts().ready);
    EXPECT_EQ(player.texts().error, "");
    ASSERT_TRUE(session.view().traced);
    EXPECT_LE(state.view.step, last_step(session.view().traced->recording));
    // At the ends: K on the first lesson and Backspace on the first step stay put.
    ASSERT_TRUE(player.open(player.catalog().front().file, 0, session, &state.view).ok());
    keys_ = {Key::previous_lesson, Key::previous_lesson_step};
    frames(session, state, cache, player, 1);
    EXPECT_EQ(player.file(), player.catalog().front().file);
    EXPECT_EQ(player.step(), 0u);
}

// A lesson folder with one lesson whose scene is given as `mesh`.
fs::path write_lesson(const std::string& name, const nlohmann::json& mesh) {
    const fs::path d = cli_runner::Scratch("lesson").fresh_dir(name);
    std::ifstream in(lessons_dir() / "scenes" / "deck-triangle.json");
    nlohmann::json scene = nlohmann::json::parse(in);
    scene["mesh"] = mesh;
    const nlohmann::json lesson = {
        {"format", "shadestep-lesson"},
        {"title", {{"pt", "Uma cena vazia"}, {"en", "An empty scene"}}},
        {"scene", scene},
        {"steps",
         {{{"title", {{"pt", "Nada a ver"}, {"en", "Nothing to see"}}},
           {"text", {{"pt", "A malha não desenha nenhum pixel."}, {"en", "The mesh draws no pixel."}}},
           {"method", "gouraud"}}}}};
    std::ofstream(d / "01-empty.json") << lesson.dump(2);
    return d / "01-empty.json";
}

TEST_F(LessonPanelHeadless, ALessonWhoseSceneDrawsNothing) {
    // Two empty meshes: an OBJ file without faces, and a polygon of zero area.
    const fs::path obj_lesson = write_lesson("obj", {{"type", "obj"}, {"path", "empty.obj"}});
    std::ofstream(obj_lesson.parent_path() / "empty.obj") << "# no faces\nv 0 0 0\n";
    const fs::path flat_lesson =
        write_lesson("flat", {{"type", "polygons"}, {"positions", {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}}, {"polygons", {{0, 1, 2}}}});
    for (const fs::path& file : {obj_lesson, flat_lesson}) {
        SCOPED_TRACE(file.string());
        Session session;
        AppState state;
        WorkspaceCache cache;
        LessonPlayer player;
        player.set_catalog(list_lessons(file.parent_path()));
        ASSERT_EQ(player.catalog().size(), 1u);
        const Result<bool> opened = player.open(file, 0, session, &state.view);
        session.wait_idle();
        const std::string log = frames(session, state, cache, player, 3);
        if (!opened) {
            // Refused: one clear message naming the file; the catalog says the lesson does not load.
            EXPECT_TRUE(testing::contains(opened.error().message(), file.filename().string())) << opened.error().message();
            EXPECT_NE(player.catalog()[0].error, "");
            continue;
        }
        // Opened: an empty stage, the narrative, no crash, no ImGui error (frames() checks it).
        ASSERT_TRUE(session.view().traced);
        EXPECT_TRUE(session.view().traced->recording.pixels.empty());
        EXPECT_TRUE(testing::contains(log, prefix("A malha não desenha nenhum pixel.", 100))) << log.substr(0, 300);
        keys_ = {Key::right, Key::up, Key::end, Key::next_lesson_step, Key::next_lesson, Key::space};
        frames(session, state, cache, player, 3);
        EXPECT_EQ(state.view.step, 0u);
    }
    fs::remove_all(obj_lesson.parent_path().parent_path());
}

TEST(LessonState, TheStateFileKeepsLessonStepAndLanguage) {
    AppState s;
    s.view.lesson = lessons_dir() / "09-phong.json";
    s.view.lesson_step = 3;
    s.view.lang = Language::en;
    s.view.panels.lesson = false;
    const nlohmann::json j = state_to_json(s.view, lessons_dir() / "scenes" / "deck-triangle.json", SceneControls{});
    AppState back;
    Result<LoadedState> r = state_from_json(j, "s.json", &back.view, SceneControls{});
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(fs::weakly_canonical(r->lesson), fs::weakly_canonical(s.view.lesson));
    EXPECT_EQ(r->lesson_step, 3u);
    EXPECT_EQ(back.view.lang, Language::en);
    EXPECT_FALSE(back.view.panels.lesson);
    nlohmann::json bad = j;
    bad["lang"] = "fr";
    Result<LoadedState> b = state_from_json(bad, "s.json", &back.view, SceneControls{});
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error().place, "/lang");
}

TEST(LessonKeys, NamedInTheKeyTableAndTheHelp) {
    Result<std::vector<Key>> keys = parse_key_list("Enter,Backspace,L,K,E,H");
    ASSERT_TRUE(keys.ok()) << keys.error().message();
    EXPECT_EQ(*keys, (std::vector<Key>{Key::next_lesson_step, Key::previous_lesson_step, Key::next_lesson, Key::previous_lesson,
                                        Key::language, Key::toggle_lesson}));
    bool listed = false;
    for (const Language lang : {Language::pt, Language::en}) {
        bool listed_here = false;
        for (const KeyHelp& k : key_help(lang)) listed_here |= std::string(k.keys) == "Enter / Backspace";
        listed = listed_here;
        if (!listed) break;
    }
    EXPECT_TRUE(listed);
    AppState s;
    handle_key(Key::language, &s, nullptr);
    EXPECT_EQ(s.view.lang, Language::en);
    handle_key(Key::toggle_lesson, &s, nullptr);
    EXPECT_FALSE(s.view.panels.lesson);
}

TEST(LessonFiles, LessonsAndScenesAreToldApart) {
    EXPECT_TRUE(is_lesson_file(lessons_dir() / "01-illumination.json"));
    EXPECT_FALSE(is_lesson_file(lessons_dir() / "scenes" / "deck-triangle.json"));
    EXPECT_FALSE(is_lesson_file(lessons_dir() / "no-such-file.json"));
}

}  // namespace
}  // namespace shadestep::ui
