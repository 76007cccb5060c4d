// The readers' messages in the student's language (ui/error_words.hpp): every bad input the
// project has (tests/data: scenes/bad, bad_lessons, bad_obj; the fuzzers' regressions and seeds;
// the lessons and scenes opened by the wrong reader; a few of the hardening tests' inline cases)
// opened through ui::Session::open and LessonPlayer::open gives, in pt, one line naming the file
// by its own name, with no English reason left and no internal path, and the same in en.
#include "headless_suite.hpp"
#include "test_util.hpp"
#include "png.hpp"

#include "shadestep/ui/error_words.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/ui/settings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

namespace fs = std::filesystem;

// Words of the readers' English that no Portuguese line may hold (outside quotes and key lists).
constexpr const char* kEnglish[] = {"expected", "got",   "unknown", "invalid", "syntax", "error",  "missing", "allowed",
                                    "must",     "file",  "the",     "is",      "not",    "found",  "needs",   "key",
                                    "number",   "string", "array",  "object",  "value",  "line",   "corner",  "index",
                                    "while",    "parsing", "literal", "read",  "only",   "path",   "folder",  "of",
                                    "such",  "cannot",  "open",    "out",    "range",  "has",     "limit"};

// The line without what is the same in both languages: quoted tokens, the "(aceitas: ...)" list
// of key names, the file's name and the place.
std::string prose_of(std::string line, const std::string& name) {
    if (line.rfind(name, 0) == 0) line.erase(0, name.size());
    if (const std::size_t colon = line.find(": "); colon != std::string::npos) line.erase(0, colon + 2);
    std::string out;
    char quote = 0;
    for (const char c : line) {
        if (quote != 0) {
            if (c == quote) quote = 0;
            continue;
        }
        if (c == '"' || c == '\'') quote = c;
        else out += c;
    }
    for (const char* list : {"(aceitas: ", "(allowed: "}) {
        const std::size_t at = out.find(list);
        if (at != std::string::npos) out.erase(at, out.find(')', at) - at + 1);
    }
    return out;
}

std::vector<std::string> english_words(const std::string& prose) {
    std::vector<std::string> found;
    std::string word;
    auto flush = [&] {
        std::string lower = word;
        for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
        for (const char* w : kEnglish)
            if (lower == w) found.push_back(word);
        word.clear();
    };
    for (const char c : prose) {
        if (std::isalpha(static_cast<unsigned char>(c)) || static_cast<unsigned char>(c) >= 0x80) word += c;  // UTF-8 letters too
        else flush();
    }
    flush();
    return found;
}

struct Checked {
    std::size_t refused = 0;
};

// One refusal, in both languages.
void check_refusal(const std::string& what, const fs::path& file, const InputError& e, Checked* checked) {
    ++checked->refused;
    for (const Language lang : {Language::pt, Language::en}) {
        const std::string line = error_line(e, lang);
        const char* l = lang == Language::pt ? "pt" : "en";
        SCOPED_TRACE(what + " of " + file.string() + " (" + l + "): " + line + "   [core: " + e.message() + "]");
        EXPECT_EQ(line.find('\n'), std::string::npos);
        // Its own name first (a scene whose OBJ is bad: the OBJ's name), never its folder.
        const std::string shown = shown_file_name(e.file);
        const fs::path base = e.file.substr(0, e.file.find(":/"));
        EXPECT_EQ(line.rfind(base.filename().string() + (e.place.empty() && shown == base.filename().string() ? ": " : ":"), 0), 0u);
        EXPECT_EQ(line.find(base.parent_path().string() + "/"), std::string::npos) << "an internal path";
        EXPECT_EQ(line.find(file.parent_path().string()), std::string::npos) << "an internal path";
        EXPECT_GT(line.size(), shown.size() + 4) << "no reason";
        const std::optional<std::string> known = known_reason_words(e.reason, lang);
        EXPECT_TRUE(known.has_value()) << "a reason the table does not know";
        if (lang == Language::pt) {
            const std::vector<std::string> left = english_words(prose_of(line, shown));
            EXPECT_TRUE(left.empty()) << "English left: " << ::testing::PrintToString(left);
        }
    }
}

void open_both_ways(const fs::path& f, Checked* scene, Checked* lesson) {
    {
        Session session({}, SessionThreading::on_poll);
        if (Result<bool> r = session.open(f); !r) check_refusal("Session::open", f, r.error(), scene);
    }
    {
        Session session({}, SessionThreading::on_poll);
        LessonPlayer player;
        ViewState view;
        if (Result<bool> r = player.open(f, 0, session, &view); !r) check_refusal("LessonPlayer::open", f, r.error(), lesson);
    }
    // The window's other readers: --state and the remembered settings.
    ViewState view;
    if (Result<LoadedState> r = load_state_file(f, &view, SceneControls{}); !r) check_refusal("load_state_file", f, r.error(), lesson);
    if (Result<std::optional<Settings>> r = load_settings_file(f, Settings{}); !r) check_refusal("load_settings_file", f, r.error(), lesson);
}


TEST(ErrorWords, EveryBadInputIsOneLineInTheStudentsLanguageNamingTheFileByItsName) {
    const std::vector<fs::path> files = testing::input_corpus();
    ASSERT_GT(files.size(), 40u) << "the corpora moved?";
    Checked scene, lesson;
    for (const fs::path& f : files) open_both_ways(f, &scene, &lesson);
    EXPECT_GT(scene.refused, 30u);
    EXPECT_GT(lesson.refused, 30u);
}

// The hardening tests' inline cases (tests/test_scene_io.cpp, test_hardening.cpp), as files
// under a folder of their own (the page's /user/ is such a folder).
TEST(ErrorWords, InlineBadScenesAndLessons) {
    const fs::path dir = fs::path(SHADESTEP_UI_TEST_OUT) / "error_words" / "user";
    fs::create_directories(dir);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"gauss-big.json", R"({"mesh": {"type": "gaussian", "size": 1001}})"},
        {"comment.json", "{\"mesh\": {\"type\": \"deck-triangle\"} // no comments\n}"},
        {"truncated.json", R"({"mesh": {"type": "deck-triangle")"},
        {"unclosed-string.json", R"({"name": "abc)"},
        {"nan.json", R"({"mesh": {"type": "deck-triangle"}, "material": {"shininess": NaN}})"},
        {"huge.json", R"({"mesh": {"type": "deck-triangle"}, "material": {"shininess": 1e999}})"},
        {"wrong-type.json", R"({"mesh": {"type": "deck-triangle"}, "lights": {}})"},
        {"bad-color.json", R"({"mesh": {"type": "deck-triangle"}, "clear_color": [1, 2]})"},
        {"bad-mesh-type.json", R"({"mesh": {"type": "teapot"}})"},
        {"no-mesh.json", R"({"name": "x"})"},
        {"array.json", R"([1, 2, 3])"},
        {"empty.json", ""},
        {"deep.json", std::string(300, '[') + std::string(300, ']')},
        {"lesson-no-format.json", R"({"title": {"pt": "a", "en": "b"}, "steps": [1]})"},
        {"lesson-bad-step.json", R"({"format": "shadestep-lesson", "title": {"pt": "a", "en": "b"}, "scene": "x.json", "steps": [1]})"},
        {"mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
    };
    Checked scene, lesson;
    for (const auto& [name, text] : cases) {
        std::ofstream(dir / name, std::ios::binary) << text;
        open_both_ways(dir / name, &scene, &lesson);
    }
    EXPECT_EQ(scene.refused, cases.size());
    EXPECT_GE(lesson.refused, cases.size() * 3);  // the lesson, state and settings readers
}

TEST(ErrorWords, TheLinesSayWhatTheReaderSaidInEachLanguage) {
    const InputError syntax{"/user/broken.json", "3:7", "invalid JSON: syntax error while parsing value - invalid literal; last read: 'I'"};
    EXPECT_EQ(error_line(syntax, Language::pt), "broken.json:3:7: JSON inválido: erro de sintaxe ao ler um valor: palavra inválida; lido por último: 'I'");
    EXPECT_EQ(error_line(syntax, Language::en), "broken.json:3:7: invalid JSON: syntax error while parsing value - invalid literal; last read: 'I'");
    const InputError obj{"/user/quad.obj", "",
                         "is an OBJ mesh, not a scene file; a scene file (.json) names it as its mesh (\"mesh\": {\"type\": \"obj\", \"path\": \"quad.obj\"})"};
    EXPECT_EQ(error_line(obj, Language::pt), "quad.obj: é uma malha OBJ, não uma cena: abra o arquivo de cena (.json) que a usa como malha "
                                             "(\"mesh\" com \"type\": \"obj\" e \"path\": \"quad.obj\")");
    const InputError line{"/user/m.obj", "line 4", "a normal (vn) needs exactly 3 numbers, found 2"};
    EXPECT_EQ(error_line(line, Language::pt), "m.obj:4: uma normal (vn) precisa de exatamente 3 números; há 2");
    const InputError inline_scene{"/lessons/06.json:/steps/3/scene", "/material/shininess", "expected a number in [0, 128], got 300"};
    EXPECT_EQ(error_line(inline_scene, Language::pt), "06.json:/steps/3/scene/material/shininess: esperava-se um número em [0, 128]; veio 300");
    const InputError missing{"/user/s.json", "/mesh/path", "no such file: \"m.obj\" (looked for \"/user/m.obj\")"};
    EXPECT_EQ(error_line(missing, Language::en), "s.json:/mesh/path: no such file: \"m.obj\"");
    // The references' reasons, and a reason the table does not know (Portuguese, not English).
    EXPECT_EQ(reason_words("flat shading at the centroid: OpenGL's GL_FLAT uses a vertex", Language::pt),
              "flat no centro de massa: o OpenGL usa um vértice (o provocante)");
    EXPECT_EQ(reason_words("the scene has 9 lights; OpenGL has 8", Language::pt), "a cena tem 9 luzes; o OpenGL tem 8");
    EXPECT_FALSE(known_reason_words("a reason nobody wrote", Language::pt).has_value());
    EXPECT_EQ(reason_words("a reason nobody wrote", Language::pt), "o conteúdo neste ponto não é aceito");
    EXPECT_EQ(reason_words("a reason nobody wrote", Language::en), "a reason nobody wrote");
}

std::string without_spaces(std::string s) {
    s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
    return s;
}

// The readers' English words in a frame's drawn characters (drawn_text: the glyphs, no spaces),
// leaving out file names (x.json, x.obj), JSON pointers and quoted text (what the file holds).
std::vector<std::string> english_in_drawn(const std::string& drawn) {
    std::string s = std::regex_replace(drawn, std::regex("[A-Za-z0-9_.-]+\\.(json|obj)|(/[A-Za-z0-9_~]+)+|\"[^\"\n]*\"|'[^'\n]*'"), "#");
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    std::vector<std::string> found;
    for (const char* w : {"expected", "unknown", "invalid", "syntax", "error", "missing", "allowed", "must", "opened", "found", "cannot",
                          "such", "literal", "parsing", "while", "corner", "needs", "range", "folder", "placeholder"})
        if (s.find(w) != std::string::npos) found.push_back(w);
    return found;
}

// A scene of one's own opened during a lesson sets the lesson aside: every test scene (good and
// bad) opened with open_user_file during every lesson, in both languages, drawn at 1280x800: no
// '{' of a placeholder anywhere, in pt no English word of the readers, the panel says the
// lesson is set aside, and its button goes back to the step.
using UserSceneDuringLesson = testing::HeadlessSuite<1280, 800>;

TEST_F(UserSceneDuringLesson, DetachesTheLessonAndNoPlaceholderOrEnglishIsDrawn) {
    const fs::path root = fs::path(SHADESTEP_LESSONS).parent_path();
    std::vector<fs::path> lessons, scenes;
    for (const auto& e : fs::directory_iterator(fs::path(SHADESTEP_LESSONS)))
        if (e.path().extension() == ".json") lessons.push_back(e.path());
    for (const char* dir : {"tests/data/scenes/good", "tests/data/scenes/bad"})
        for (const auto& e : fs::directory_iterator(root / dir))
            if (e.is_regular_file()) scenes.push_back(e.path());
    scenes.push_back(root / "tests/data/quad_tri.obj");  // a lone OBJ
    std::sort(lessons.begin(), lessons.end());
    std::sort(scenes.begin(), scenes.end());
    ASSERT_GE(lessons.size(), 10u);
    std::size_t detached = 0, refused = 0;
    for (const fs::path& lesson : lessons) {
        for (const Language lang : {Language::pt, Language::en}) {
            Session session({}, SessionThreading::on_poll);
            AppState state;
            WorkspaceCache cache;
            LessonPlayer player;
            state.view.lang = lang;
            ASSERT_TRUE(player.open(lesson, 0, session, &state.view).ok()) << lesson;
            session.wait_idle();
            frames(session, state, cache, 2, &player);
            for (const fs::path& scene : scenes) {
                const Result<bool> opened = open_user_file(scene, session, player, &state.view);
                state.message = open_file_line(scene, opened, lang);
                session.wait_idle();
                const Framebuffer frame = frames(session, state, cache, 2, &player);
                const std::string drawn = drawn_text();
                const std::string where = scene.filename().string() + " during " + lesson.filename().string() + (lang == Language::pt ? " pt" : " en");
                EXPECT_EQ(drawn.find('{'), std::string::npos) << where << ":\n" << drawn;
                // The status line names the file (or, refused for its OBJ, the OBJ) by its name.
                const std::string named = opened ? scene.filename().string() : shown_file_name(opened.error().file);
                EXPECT_TRUE(testing::contains(drawn, named)) << where << ": the status line does not name " << named;
                if (lang == Language::pt) {
                    const std::vector<std::string> left = english_in_drawn(drawn);
                    EXPECT_TRUE(left.empty()) << where << " shows " << ::testing::PrintToString(left) << ":\n" << drawn;
                }
                if (opened && lang == Language::pt && lesson.filename() == "06-gouraud-scanline.json" && scene.filename() == "polygons.json") {
                    EXPECT_TRUE(io::write_png(testing::out_dir() / "user-scene-during-lesson-pt.png", frame).ok());  // to look at
                }
                if (opened) {
                    ++detached;
                    EXPECT_TRUE(player.detached()) << where;
                    EXPECT_TRUE(testing::contains(drawn, without_spaces(format(tr(lang, Text::lesson_detached), scene.filename().string().c_str()))))
                        << where << ":\n" << drawn;
                } else {
                    ++refused;
                }
            }
            // Back to the step (the panel's button is go_to; in English here, Enter): the lesson's own
            // scene and texts again, at the same step.
            EXPECT_TRUE(player.detached());
            if (lang == Language::pt) {
                ASSERT_TRUE(player.go_to(player.step(), session, &state.view));
            } else {
                keys_.push_back(Key::next_lesson_step);
                frames(session, state, cache, 1, &player);
            }
            session.wait_idle();
            frames(session, state, cache, 2, &player);
            EXPECT_FALSE(player.detached());
            EXPECT_EQ(player.step(), 0u) << lesson;
            EXPECT_TRUE(player.texts().ready) << lesson;
            EXPECT_TRUE(player.texts().error.empty()) << lesson << ": " << player.texts().error;
            EXPECT_EQ(drawn_text().find('{'), std::string::npos) << lesson;
        }
    }
    EXPECT_GE(detached, lessons.size() * 2 * 4);
    EXPECT_GE(refused, lessons.size() * 2 * 4);
}

// The Compare tab's "unavailable" reason (the references' English) in the student's language.
TEST_F(UserSceneDuringLesson, TheReferencesReasonIsInTheStudentsLanguage) {
    const std::string reason = "flat shading at the centroid: OpenGL's GL_FLAT uses a vertex";
    for (const Language lang : {Language::pt, Language::en}) {
        Session session([&](const nlohmann::json&, const Scene&, const fs::path&) { return ReferenceImage{nullptr, "", reason}; });
        AppState state;
        WorkspaceCache cache;
        state.view.lang = lang;
        state.view.tab = Tab::compare;
        ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
        frames(session, state, cache, 2);
        const std::string drawn = drawn_text();
        EXPECT_TRUE(testing::contains(drawn, without_spaces(reason_words(reason, lang)))) << drawn;
        if (lang == Language::pt) {
            EXPECT_FALSE(testing::contains(drawn, "GL_FLATusesavertex")) << drawn;
        }
    }
}

}  // namespace
}  // namespace shadestep::ui
