// Lessons: every shipped lesson loads, renders every step, fills every placeholder in both
// languages, and every claim it makes holds against the core; numbers in the narrative are never
// typed by hand; malformed lessons fail with the expected place and reason.
#include "test_files.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace shadestep {
namespace {

namespace fs = std::filesystem;

const fs::path kLessons = fs::path(SHADESTEP_LESSONS);
const fs::path kBad = fs::path(SHADESTEP_TEST_DATA) / "bad_lessons";

// The lesson files: lessons/*.json (not lessons/scenes/, not README.md), sorted by name.
std::vector<fs::path> lesson_files() {
    std::vector<fs::path> out;
    for (const fs::directory_entry& e : fs::directory_iterator(kLessons)) {
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Loaded lessons and step renders, shared by the tests (the big Gaussian renders only once).
struct Shipped {
    std::vector<fs::path> files;
    std::vector<Lesson> lessons;
    std::vector<std::string> errors;  // files that did not load
    std::map<std::pair<std::size_t, std::size_t>, StepRender> renders;
};
Shipped& shipped() {
    static const std::unique_ptr<Shipped> s = [] {
        auto out = std::make_unique<Shipped>();
        out->files = lesson_files();
        for (const fs::path& f : out->files) {
            Result<Lesson> r = load_lesson(f);
            if (r) out->lessons.push_back(std::move(r).value());
            else out->errors.push_back(r.error().message());
        }
        return out;
    }();
    return *s;
}
const StepRender* step_render(std::size_t lesson, std::size_t step) {
    Shipped& s = shipped();
    const auto key = std::make_pair(lesson, step);
    auto it = s.renders.find(key);
    if (it == s.renders.end()) {
        Result<StepRender> r = render_step(s.lessons[lesson], step);
        if (!r) return nullptr;
        it = s.renders.emplace(key, std::move(r).value()).first;
    }
    return &it->second;
}

// Every text of a step, with its place, in one language.
std::vector<std::pair<std::string, std::string>> step_texts(const LessonStep& step, Language lang) {
    const std::string l = lang == Language::pt ? "pt" : "en";
    std::vector<std::pair<std::string, std::string>> out{{"/title/" + l, step.title.in(lang)},
                                                         {"/text/" + l, step.text.in(lang)}};
    for (std::size_t i = 0; i < step.questions.size(); ++i) {
        out.emplace_back("/questions/" + std::to_string(i) + "/prompt/" + l, step.questions[i].prompt.in(lang));
        out.emplace_back("/questions/" + std::to_string(i) + "/answer/" + l, step.questions[i].answer.in(lang));
    }
    return out;
}

// --- The shipped lessons --------------------------------------------------------------------------

TEST(LessonFiles, AllLoad) {
    const std::vector<fs::path> files = lesson_files();
    EXPECT_GE(files.size(), 16u) << "one lesson per topic of the deck, plus the three the deck does not have";
    for (const fs::path& f : files) {
        const Result<Lesson> r = load_lesson(f);
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
        if (r.ok()) {
            EXPECT_GE(r->steps.size(), 3u) << f << ": a lesson has several steps";
        }
    }
}

TEST(LessonFiles, NamesSortInTeachingOrder) {
    const std::vector<fs::path> files = lesson_files();
    const std::regex name("([0-9]{2})-[a-z0-9-]+\\.json");
    for (std::size_t i = 0; i < files.size(); ++i) {
        std::smatch m;
        const std::string file = files[i].filename().string();
        ASSERT_TRUE(std::regex_match(file, m, name)) << file << " is not NN-topic.json";
        EXPECT_EQ(std::stoi(m[1].str()), int(i) + 1) << file << ": lessons are numbered 01, 02, ... without gaps";
    }
}

TEST(LessonFiles, FirstOpensOnTheDecksGouraudTriangle) {
    const std::vector<fs::path> files = lesson_files();
    ASSERT_FALSE(files.empty());
    const Result<Lesson> first = load_lesson(files.front());
    ASSERT_TRUE(first.ok()) << first.error().message();
    const Result<Scene> triangle = load_scene(kLessons / "scenes" / "deck-triangle.json");
    ASSERT_TRUE(triangle.ok()) << triangle.error().message();
    const Scene& s = first->scenes[first->steps.front().scene];
    EXPECT_EQ(s.name, triangle->name);
    EXPECT_EQ(s.mesh.positions, triangle->mesh.positions);
    EXPECT_EQ(s.viewport.width, triangle->viewport.width);
    EXPECT_EQ(s.viewport.height, triangle->viewport.height);
}

TEST(LessonSteps, EveryStepRendersAndEveryPlaceholderResolves) {
    Shipped& s = shipped();
    ASSERT_EQ(s.lessons.size(), s.files.size()) << "a lesson failed to load: " << (s.errors.empty() ? "" : s.errors[0]);
    std::size_t texts = 0;
    for (std::size_t l = 0; l < s.lessons.size(); ++l) {
        const Lesson& lesson = s.lessons[l];
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            const StepRender* r = step_render(l, k);
            ASSERT_NE(r, nullptr) << lesson.file << lesson.steps[k].place << ": render failed";
            for (const Language lang : {Language::pt, Language::en}) {
                for (const auto& [where, text] : step_texts(lesson.steps[k], lang)) {
                    const Result<std::string> out =
                        render_text(lesson, k, text, lang, r->scene, r->traced.recording, where);
                    ASSERT_TRUE(out.ok()) << out.error().message();
                    const std::string& t = out.value();
                    EXPECT_EQ(t.find_first_of("{}"), std::string::npos) << lesson.file << lesson.steps[k].place << where << ": " << t;
                    // No placeholder printed NaN or infinity: the filled text has no more of them than the prose.
                    static const std::regex kNotANumber("(^|[^A-Za-z])(NaN|nan|-?inf)([^A-Za-z]|$)");
                    const auto count = [](const std::string& x) {
                        return std::distance(std::sregex_iterator(x.begin(), x.end(), kNotANumber), std::sregex_iterator());
                    };
                    EXPECT_EQ(count(t), count(text)) << lesson.file << lesson.steps[k].place << where << ": " << t;
                    ++texts;
                }
            }
        }
    }
    EXPECT_GT(texts, 200u);
}

TEST(LessonSteps, EveryClaimHolds) {
    ASSERT_TRUE(shipped().errors.empty()) << shipped().errors.front();
    Shipped& s = shipped();
    std::size_t claims = 0;
    for (std::size_t l = 0; l < s.lessons.size(); ++l) {
        for (std::size_t k = 0; k < s.lessons[l].steps.size(); ++k) {
            const StepRender* r = step_render(l, k);
            ASSERT_NE(r, nullptr);
            for (const InputError& e : check_claims(s.lessons[l], k, r->scene, r->traced.image)) ADD_FAILURE() << e.message();
            claims += s.lessons[l].steps[k].claims.size();
        }
    }
    EXPECT_GT(claims, 10u);
}

// A pixel a step points at is a pixel some polygon draws (a background pixel teaches nothing).
TEST(LessonSteps, FocusedPixelsAndScanlinesAreDrawn) {
    ASSERT_TRUE(shipped().errors.empty()) << shipped().errors.front();
    Shipped& s = shipped();
    for (std::size_t l = 0; l < s.lessons.size(); ++l) {
        for (std::size_t k = 0; k < s.lessons[l].steps.size(); ++k) {
            const Focus& f = s.lessons[l].steps[k].show;
            if (f.kind != FocusKind::pixel && f.kind != FocusKind::scanline) continue;
            const StepRender* r = step_render(l, k);
            ASSERT_NE(r, nullptr);
            const Recording& rec = r->traced.recording;
            if (f.kind == FocusKind::pixel) {
                EXPECT_FALSE(rec.steps_at_pixel(f.x, f.y).empty()) << s.lessons[l].file << s.lessons[l].steps[k].place;
            } else {
                EXPECT_FALSE((rec.scanline_count() == 0)) << s.lessons[l].file << s.lessons[l].steps[k].place;
            }
        }
    }
}

// Written independently of the loader's check: strip the placeholders, split into words (UTF-8
// letters included), and require every word with a digit to be a deck name, a point label right
// after "vértice"/"ponto"/"aresta"/"vertex"/"point"/"edge" (or a list of them), or inside a claim's text.
struct Word {
    std::string text;
    std::size_t begin, end;
};
std::vector<Word> words_of(const std::string& text) {
    std::vector<Word> out;
    auto letter = [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u == '_' || u >= 0x80;
    };
    for (std::size_t i = 0; i < text.size();) {
        if (!letter(text[i])) {
            ++i;
            continue;
        }
        std::size_t e = i;
        while (e < text.size() && letter(text[e])) ++e;
        out.push_back(Word{text.substr(i, e - i), i, e});
        i = e;
    }
    return out;
}

TEST(LessonText, NoNumberIsTypedByHand) {
    ASSERT_TRUE(shipped().errors.empty()) << shipped().errors.front();
    static const std::set<std::string> kNames = {
        "I1", "I2", "I3", "I4", "I5", "N1", "N2", "N3", "N4", "N5", "x1", "x2", "x3", "x4", "x5", "y1", "y2", "y3",
        "y4", "y5", "w4", "w5", "V1", "V2", "V3", "P1", "P2", "P3", "glNormal3f", "glNormal3fv", "glVertex3f",
        "glVertex3fv", "GL_LIGHT0", "LIGHT0", "vec3", "vec4", "exp2", "log2", "q4", "q5", "rgba8"};
    static const std::set<std::string> kLabelWords = {"vértice", "vértices", "vertex", "vertices", "ponto", "pontos",
                                                      "point", "points", "aresta", "arestas", "edge", "edges"};
    static const std::set<std::string> kJoiners = {"e", "and", "a", "to", "ou", "or"};
    static const std::set<std::string> kLabels = {"1", "2", "3", "4", "5"};
    const std::regex placeholder("\\{[^{}]*\\}");
    Shipped& s = shipped();
    std::size_t numbers = 0, labels = 0;
    for (const Lesson& lesson : s.lessons) {
        for (const LessonStep& step : lesson.steps) {
            for (const Language lang : {Language::pt, Language::en}) {
                for (const auto& [where, raw] : step_texts(step, lang)) {
                    std::string text = raw;
                    for (std::size_t at; (at = text.find("{{")) != std::string::npos;) text.replace(at, 2, " ");
                    for (std::size_t at; (at = text.find("}}")) != std::string::npos;) text.replace(at, 2, " ");
                    text = std::regex_replace(text, placeholder, " ");
                    // A code span `...` quotes a listing: its literals (0.0, 1.0f) are code, not numbers.
                    for (std::size_t open = text.find('`'); open != std::string::npos; open = text.find('`', open + 1)) {
                        const std::size_t close = text.find('`', open + 1);
                        ASSERT_NE(close, std::string::npos) << lesson.file << step.place << where << ": an unclosed code span";
                        for (std::size_t c = open; c <= close; ++c) text[c] = ' ';
                        open = close;
                    }
                    const std::vector<Word> ws = words_of(text);
                    for (std::size_t k = 0; k < ws.size(); ++k) {
                        const std::string& w = ws[k].text;
                        if (w.find_first_of("0123456789") == std::string::npos || kNames.count(w)) continue;
                        if (kLabels.count(w)) {
                            // Walk back over labels and joiners to a label word.
                            std::size_t j = k;
                            while (j > 0 && (kLabels.count(ws[j - 1].text) || kJoiners.count(ws[j - 1].text))) --j;
                            std::string before = j > 0 ? ws[j - 1].text : "";
                            if (!before.empty() && before[0] >= 'A' && before[0] <= 'Z') before[0] = char(before[0] - 'A' + 'a');
                            if (j > 0 && kLabelWords.count(before)) {
                                ++labels;
                                continue;
                            }
                        }
                        bool covered = false;
                        for (const Claim& c : step.claims) {
                            if (c.text.empty()) continue;
                            for (std::size_t at = text.find(c.text); at != std::string::npos; at = text.find(c.text, at + 1))
                                covered = covered || (at <= ws[k].begin && ws[k].end <= at + c.text.size());
                        }
                        EXPECT_TRUE(covered) << lesson.file << step.place << where << ": \"" << w << "\" is typed by hand";
                        ++numbers;
                    }
                }
            }
        }
    }
    EXPECT_GT(numbers, 0u) << "the lessons state some facts with numbers (40x40, 3200 triangles...) as claims";
    EXPECT_GT(labels, 0u);
}

TEST(LessonText, PortugueseHasAccentsAndIsNotAsciified) {
    ASSERT_TRUE(shipped().errors.empty()) << shipped().errors.front();
    static const char* kAccented[] = {"ã", "á", "â", "à", "é", "ê", "í", "ó", "ô", "õ", "ú", "ç"};
    static const std::regex kAsciified("\\b(nao|iluminacao|vertice|vertices|interpolacao|funcao|tambem|entao|"
                                       "direcao|posicao|intensidade sao|sao|normalizacao|numero|calculo|variavel)\\b");
    Shipped& s = shipped();
    ASSERT_FALSE(s.lessons.empty());
    for (const Lesson& lesson : s.lessons) {
        std::string all = lesson.title.pt + " " + lesson.summary.pt;
        for (const LessonStep& step : lesson.steps)
            for (const auto& [where, t] : step_texts(step, Language::pt)) all += " " + t;
        const bool accents = std::any_of(std::begin(kAccented), std::end(kAccented),
                                         [&](const char* a) { return all.find(a) != std::string::npos; });
        EXPECT_TRUE(accents) << lesson.file << ": the Portuguese text has no accent at all";
        std::smatch m;
        EXPECT_FALSE(std::regex_search(all, m, kAsciified)) << lesson.file << ": ASCII-fied Portuguese \"" << m.str() << "\"";
    }
}

TEST(LessonText, BothLanguagesAreWrittenSeparately) {
    ASSERT_TRUE(shipped().errors.empty()) << shipped().errors.front();
    for (const Lesson& lesson : shipped().lessons) {
        for (const LessonStep& step : lesson.steps) {
            EXPECT_NE(step.text.pt, step.text.en) << lesson.file << step.place;
            EXPECT_NE(step.title.pt, step.title.en) << lesson.file << step.place;
        }
    }
}

// For authors: prints every step's filled text. Run with --gtest_also_run_disabled_tests.
TEST(LessonText, DISABLED_Print) {
    Shipped& s = shipped();
    for (std::size_t l = 0; l < s.lessons.size(); ++l) {
        for (std::size_t k = 0; k < s.lessons[l].steps.size(); ++k) {
            const StepRender* r = step_render(l, k);
            if (r == nullptr) continue;
            for (const Language lang : {Language::pt, Language::en}) {
                const Result<std::string> t = render_text(s.lessons[l], k, lang, *r);
                std::cout << s.lessons[l].file << s.lessons[l].steps[k].place << " " << (lang == Language::pt ? "pt" : "en")
                          << ": " << (t ? t.value() : t.error().message()) << "\n";
            }
        }
    }
}

// --- Placeholders and claims on a small lesson written here ---------------------------------------

const char* kTriangle =
    R"({"viewport": {"width": 16, "height": 12}, "clear_color": [1, 1, 1, 1],
        "camera": {"ortho": {"left": 0, "right": 1, "bottom": 0, "top": 1, "near": -1, "far": 1}},
        "lights": [{"space": "eye", "position": [0.3, 0.4, 1, 0]}],
        "material": {"diffuse": [0.9, 0.5, 0.2, 1], "specular": [0.6, 0.6, 0.6, 1], "shininess": 20},
        "mesh": {"type": "deck-triangle"}})";

std::string lesson_with(const std::string& step_body) {
    return std::string(R"({"format": "shadestep-lesson", "title": {"pt": "Lição", "en": "Lesson"}, "scene": )") + kTriangle +
           R"(, "steps": [{"title": {"pt": "Passo", "en": "Step"}, )" + step_body + "}]}";
}

Result<std::string> fill(const Lesson& lesson, Language lang) {
    Result<StepRender> r = render_step(lesson, 0);
    if (!r) return r.error();
    return render_text(lesson, 0, lang, r.value());
}

TEST(LessonPlaceholders, FillFromTheStepsRecordingInBothLanguages) {
    const Result<Lesson> lesson = parse_lesson(
        lesson_with(R"("method": "gouraud", "show": {"pixel": [8, 4]},
            "text": {"pt": "x4={x4} I4.r={I4.r:.2f} Ip={Ip} cor={rgba8} {{literal}}", "en": "x4={x4} I4.r={I4.r:.2f} Ip={Ip} cor={rgba8} {{literal}}"})"),
        "inline.json", ".");
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    // The numbers the core computes for the deck triangle at pixel (8, 4), scanline 4.
    const Result<Traced> traced = render_traced(step_scene(lesson.value(), 0), TraceFilter{{}, 4, 8});
    ASSERT_TRUE(traced.ok());
    const PixelTrace p = explain_pixel(traced->recording, 0);
    const ScanlineTrace& s = traced->recording.scanline(p.scanline);
    char x4[32], i4[32];
    std::snprintf(x4, sizeof x4, "%.3f", s.p4.x);
    std::snprintf(i4, sizeof i4, "%.2f", double(s.p4.I.r));
    const Result<std::string> en = fill(lesson.value(), Language::en);
    ASSERT_TRUE(en.ok()) << en.error().message();
    EXPECT_NE(en->find(std::string("x4=") + x4 + " "), std::string::npos) << *en;
    EXPECT_NE(en->find(std::string("I4.r=") + i4 + " "), std::string::npos) << *en;
    EXPECT_NE(en->find("cor=(" + std::to_string(p.sample.rgba.r) + ", " + std::to_string(p.sample.rgba.g) + ", " +
                       std::to_string(p.sample.rgba.b) + ", 255)"), std::string::npos) << *en;
    EXPECT_NE(en->find("{literal}"), std::string::npos) << *en;
    // Brazilian Portuguese: decimal comma, components separated by semicolons.
    const Result<std::string> pt = fill(lesson.value(), Language::pt);
    ASSERT_TRUE(pt.ok()) << pt.error().message();
    std::string x4_pt = x4;
    std::replace(x4_pt.begin(), x4_pt.end(), '.', ',');
    EXPECT_NE(pt->find("x4=" + x4_pt + " "), std::string::npos) << *pt;
    EXPECT_NE(pt->find("Ip=("), std::string::npos) << *pt;
    EXPECT_NE(pt->find("; "), std::string::npos) << *pt;
    EXPECT_NE(pt->find(", 255)"), std::string::npos) << "integers have no decimal comma: pt keeps commas in rgba8: " << *pt;
}

TEST(LessonPlaceholders, AFullRecordingGivesTheSameTextAsTheFilteredOne) {
    const Result<Lesson> lesson = parse_lesson(
        lesson_with(R"("method": "phong", "show": {"pixel": [8, 4]},
            "text": {"pt": "{x4} {x5} {N4} {Np} {N.L} {N.H^ns} {specular} {I@1} {rgba8}", "en": "{x4} {x5} {N4} {Np} {N.L} {N.H^ns} {specular} {I@1} {rgba8}"})"),
        "inline.json", ".");
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    const Scene scene = step_scene(lesson.value(), 0);
    const Result<Traced> full = render_traced(scene);
    ASSERT_TRUE(full.ok());
    const Result<std::string> a = fill(lesson.value(), Language::en);
    const Result<std::string> b = render_text(lesson.value(), 0, lesson->steps[0].text.en, Language::en, scene, full->recording);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a.value(), b.value());
}

TEST(LessonPlaceholders, StaticChecksNameThePlaceholder) {
    struct Case {
        const char* body;
        const char* reason;
    } cases[] = {
        {R"("method": "gouraud", "show": {"scanline": 4}, "text": {"pt": "{Ip}", "en": "x"})", "needs the step to show a pixel"},
        {R"("method": "phong", "show": {"pixel": [8, 4]}, "text": {"pt": "{I4}", "en": "x"})", "does not exist under method \"phong\""},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "{N.L}", "en": "x"})", "needs a site"},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "{N.L@p}", "en": "x"})", "only under \"phong\""},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "{I4.q}", "en": "x"})", "not a component"},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "{x:.2f}", "en": "x"})", "takes no format"},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "{x4:%g}", "en": "x"})", "unknown format"},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "{x4", "en": "x"})", "never closed"},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "a } b", "en": "x"})", "lone"},
        {R"("method": "gouraud", "show": {"pixel": [8, 4]}, "text": {"pt": "{x4@2}", "en": "x"})", "takes no site"},
    };
    for (const Case& c : cases) {
        const Result<Lesson> r = parse_lesson(lesson_with(c.body), "inline.json", ".");
        ASSERT_FALSE(r.ok()) << c.body;
        EXPECT_EQ(r.error().place, "/steps/0/text/pt") << c.body;
        EXPECT_NE(r.error().reason.find(c.reason), std::string::npos) << r.error().message();
    }
}

// The schema doc lists every quantity a placeholder may use.
TEST(LessonPlaceholders, EveryQuantityIsDocumented) {
    std::ifstream in(kLessons / "README.md");
    ASSERT_TRUE(in.good());
    const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::vector<std::string> names = placeholder_names();
    EXPECT_GT(names.size(), 50u);
    for (const std::string& n : names) {
        const bool vertex = n.size() == 2 && std::string("xyzqINP").find(n[0]) != std::string::npos && (n[1] == '2' || n[1] == '3');
        if (vertex) continue;  // documented as "likewise for 2 and 3"
        EXPECT_NE(doc.find("`" + n + "`"), std::string::npos) << n << " is not in lessons/README.md";
    }
}

TEST(LessonPlaceholders, AFocusThatIsNotDrawnIsReportedWhenFilling) {
    // Pixel (0, 11) is background: the text loads (the pixel is in the viewport) but cannot be filled.
    const Result<Lesson> lesson = parse_lesson(
        lesson_with(R"("method": "gouraud", "show": {"pixel": [0, 11]}, "text": {"pt": "{Ip}", "en": "{Ip}"})"), "inline.json", ".");
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    const Result<std::string> t = fill(lesson.value(), Language::en);
    ASSERT_FALSE(t.ok());
    EXPECT_EQ(t.error().place, "/steps/0/text/en");
    EXPECT_NE(t.error().reason.find("no polygon covers pixel (0, 11)"), std::string::npos) << t.error().message();
}

TEST(LessonClaims, TrueClaimsHoldAndFalseOnesAreReportedAtTheirPlace) {
    const Result<Lesson> lesson = parse_lesson(lesson_with(R"("method": "gouraud", "show": {"pixel": [8, 4]},
        "text": {"pt": "Um triângulo num quadro 16x12.", "en": "One triangle on a 16x12 grid."},
        "claims": [{"quantity": "triangles", "value": 1}, {"quantity": "viewport", "value": [16, 12], "text": "16x12"},
                   {"quantity": "shininess", "value": 20}, {"quantity": "triangles", "value": 2},
                   {"quantity": "rgba8", "at": [0, 11], "value": [255, 255, 255]},
                   {"quantity": "rgba8", "at": [0, 11], "value": [0, 0, 0]}])"),
                                               "inline.json", ".");
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    const Result<StepRender> r = render_step(lesson.value(), 0);
    ASSERT_TRUE(r.ok());
    const std::vector<InputError> failures = check_claims(lesson.value(), 0, r->scene, r->traced.image);
    ASSERT_EQ(failures.size(), 2u);
    EXPECT_EQ(failures[0].place, "/steps/0/claims/3");
    EXPECT_NE(failures[0].reason.find("triangles is 1, the lesson says 2"), std::string::npos) << failures[0].message();
    EXPECT_EQ(failures[1].place, "/steps/0/claims/5");
    EXPECT_NE(failures[1].reason.find("rgba8 is [255, 255, 255]"), std::string::npos) << failures[1].message();
}

TEST(LessonClaims, ClaimedTextMustBeInTheStep) {
    const Result<Lesson> r = parse_lesson(lesson_with(R"("method": "gouraud",
        "text": {"pt": "Um triângulo.", "en": "One triangle."},
        "claims": [{"quantity": "triangles", "value": 1, "text": "1 triangle"}])"), "inline.json", ".");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "/steps/0/claims/0/text");
    EXPECT_NE(r.error().reason.find("does not appear"), std::string::npos) << r.error().message();
}

TEST(LessonScene, InlineSceneErrorsArePlacedUnderScene) {
    const std::string text = R"({"format": "shadestep-lesson", "title": {"pt": "Lição", "en": "Lesson"},
        "scene": {"mesh": {"type": "teapot"}}, "steps": []})";
    const Result<Lesson> r = parse_lesson(text, "inline.json", ".");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().file, "inline.json");
    EXPECT_EQ(r.error().place, "/scene/mesh/type");
}

// A scene path that looks relative but leaves the folder through a symbolic link is refused; a
// path to a real scene inside the folder loads, and errors inside that file name the file.
TEST(LessonScene, PathsStayInsideTheLessonsFolder) {
    const fs::path root = test_files::Scratch("lessons").fresh_dir("scene-paths");
    fs::create_directories(root / "lesson" / "scenes");
    fs::create_directories(root / "outside");
    std::ofstream(root / "outside" / "s.json") << R"({"mesh": {"type": "deck-triangle"}})";
    std::ofstream(root / "lesson" / "scenes" / "ok.json") << R"({"mesh": {"type": "deck-triangle"}})";
    std::ofstream(root / "lesson" / "scenes" / "bad.json") << R"({"mesh": {"type": "deck-triangle"}, "depth_tset": true})";
    fs::create_directory_symlink(root / "outside", root / "lesson" / "link");
    auto lesson_on = [&](const std::string& scene) {
        const fs::path f = root / "lesson" / "l.json";
        std::ofstream(f) << R"({"format": "shadestep-lesson", "title": {"pt": "Lição", "en": "Lesson"}, "scene": ")" << scene
                         << R"(", "steps": [{"title": {"pt": "Passo", "en": "Step"}, "text": {"pt": "Um triângulo.", "en": "A triangle."}, "method": "flat"}]})";
        return load_lesson(f);
    };
    const Result<Lesson> ok = lesson_on("scenes/ok.json");
    EXPECT_TRUE(ok.ok()) << ok.error().message();
    const Result<Lesson> link = lesson_on("link/s.json");
    ASSERT_FALSE(link.ok());
    EXPECT_EQ(link.error().place, "/scene");
    EXPECT_NE(link.error().reason.find("resolves outside the lesson's folder"), std::string::npos) << link.error().message();
    const Result<Lesson> bad = lesson_on("scenes/bad.json");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().file, (root / "lesson" / "scenes" / "bad.json").string());
    EXPECT_EQ(bad.error().place, "/depth_tset");
    EXPECT_NE(bad.error().reason.find("/scene)"), std::string::npos) << "names the lesson's key: " << bad.error().message();
    fs::remove_all(root);
}

TEST(LessonScene, StepOverridesReachTheRenderedScene) {
    const Result<Lesson> lesson = parse_lesson(lesson_with(R"("method": "flat", "text": {"pt": "Plano.", "en": "Flat."},
        "shading": {"flat_vertex": "centroid", "interpolation": "screen-linear", "lighting": "deck-shader-clamped",
                    "polygon_fill": "scanline", "local_viewer": true, "normalize": true})"), "inline.json", ".");
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    const Scene s = step_scene(lesson.value(), 0);
    EXPECT_EQ(s.shading.method, Method::flat);
    EXPECT_EQ(s.shading.flat_vertex, FlatVertex::centroid);
    EXPECT_EQ(s.shading.interpolation, Interpolation::screen_linear);
    EXPECT_EQ(s.shading.lighting, LightingForm::deck_shader_clamped);
    EXPECT_EQ(s.shading.polygon_fill, PolygonFill::scanline);
    EXPECT_TRUE(s.light_model.local_viewer);
    EXPECT_TRUE(s.normalize);
    EXPECT_FALSE(lesson->scenes[0].light_model.local_viewer) << "the lesson's scene itself is not changed";
}

// --- Malformed lessons ----------------------------------------------------------------------------

struct BadCase {
    const char* file;
    const char* place;   // expected InputError::place
    const char* reason;  // a substring of InputError::reason
};

TEST(LessonBad, EachMalformedLessonFailsAtItsPlace) {
    const BadCase cases[] = {
        {"syntax-error.json", "8:3", "invalid JSON"},
        {"unknown-key.json", "/steps/0/titel", "unknown key \"titel\""},
        {"missing-pt.json", "/steps/0/text/pt", "missing required key \"pt\""},
        {"bad-method.json", "/steps/0/method", "expected one of \"flat\", \"gouraud\", \"phong\", \"color\", got \"toon\""},
        {"pixel-outside.json", "/steps/0/show/pixel/0", "expected an integer in [0, 15], got 16"},
        {"polygon-out-of-range.json", "/steps/0/show/polygon", "expected an integer in [0, 0], got 3"},
        {"scene-dotdot.json", "/scene", "contains \"..\""},
        {"scene-absolute.json", "/scene", "is absolute"},
        {"unknown-placeholder.json", "/steps/0/text/en", "unknown quantity \"I6.r\""},
        {"too-many-steps.json", "/steps", "the lesson has 201 steps; the limit is 200"},
        {"wrong-type-panels.json", "/steps/0/panels", "expected an array of panel names, got a string"},
        {"wrong-type-title.json", "/title/pt", "expected a string, got 7"},
        {"hand-typed-number.json", "/steps/0/text/pt", "the number \"255\" is typed by hand"},
        {"duplicate-key.json", "/steps/0/method", "duplicate key \"method\""},
        {"inline-scene-error.json", "/scene/material/shininess", "expected a number in [0, 128]"},
        {"profile-without-panel.json", "/steps/0/panels", "must list the \"profile\" panel"},
        {"profile-no-panels-key.json", "/steps/0/panels", "must list the \"profile\" panel"},
        {"no-steps.json", "/steps", "expected a non-empty array of steps"},
        {"bad-format.json", "/format", "expected \"shadestep-lesson\""},
        {"claim-wrong-value-type.json", "/steps/0/claims/0/value", "expected an integer"},
        {"unknown-panel.json", "/steps/0/panels/1", "got \"timeline\""},
    };
    std::set<std::string> listed;
    for (const BadCase& c : cases) {
        listed.insert(c.file);
        const Result<Lesson> r = load_lesson(kBad / c.file);
        ASSERT_FALSE(r.ok()) << c.file << " loaded";
        EXPECT_EQ(r.error().file, (kBad / c.file).string()) << c.file;
        EXPECT_EQ(r.error().place, c.place) << c.file << ": " << r.error().message();
        EXPECT_NE(r.error().reason.find(c.reason), std::string::npos) << c.file << ": " << r.error().message();
    }
    // Every fixture in the folder is listed here (or in the claim test below).
    listed.insert("false-claim.json");
    for (const fs::directory_entry& e : fs::directory_iterator(kBad)) {
        EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path() << " is not checked by any test";
    }
}

TEST(LessonBad, FalseClaimLoadsButFailsTheClaimCheck) {
    const Result<Lesson> r = load_lesson(kBad / "false-claim.json");
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Result<StepRender> render = render_step(r.value(), 0);
    ASSERT_TRUE(render.ok());
    const std::vector<InputError> failures = check_claims(r.value(), 0, render->scene, render->traced.image);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_EQ(failures[0].place, "/steps/0/claims/0");
    EXPECT_NE(failures[0].reason.find("triangles is 1, the lesson says 3200"), std::string::npos) << failures[0].message();
}

TEST(LessonBad, TooLargeFileIsRefusedBeforeParsing) {
    const std::string big(kMaxLessonFileBytes + 1, ' ');
    const Result<Lesson> r = parse_lesson(big, "big.json", ".");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "");
    EXPECT_NE(r.error().reason.find("the limit is"), std::string::npos) << r.error().message();
}

TEST(LessonBad, TooLongTextIsRefused) {
    const std::string long_text(kMaxLessonTextBytes + 1, 'a');
    const Result<Lesson> r = parse_lesson(
        lesson_with(R"("method": "gouraud", "text": {"pt": ")" + long_text + R"(", "en": "x"})"), "inline.json", ".");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "/steps/0/text/pt");
    EXPECT_NE(r.error().reason.find("the limit is 4000"), std::string::npos) << r.error().message();
}

}  // namespace
}  // namespace shadestep
