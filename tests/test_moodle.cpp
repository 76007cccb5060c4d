// Exercises outside the window, as files: `shadestep export --moodle` writes a
// Moodle XML question bank whose structure is the one Moodle's reader takes
// (question/format/xml/format.php: quiz > question[type=category|numerical], name/text,
// questiontext[format=html]/text and its file[encoding=base64], answer[fraction]/text and
// tolerance, feedback, hint) and whose every variant's answer is make_exercise's value for its
// seed; `shadestep export` writes each lesson's handout and answer key (HTML, PDF) for a seed,
// never erasing another file of the folder; and a lesson's text, data from anywhere, reaches
// HTML, XML and LaTeX only escaped. The files are parsed by tests/mini_xml.hpp (strict XML 1.0;
// the handouts are written well-formed, so they are read the same way).
#include "cli_runner.hpp"
#include "mini_xml.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/exercise_export.hpp"
#include "shadestep/lesson.hpp"

#include "text_numbers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace shadestep {
namespace {

namespace fs = std::filesystem;
using mini_xml::Element;

const cli_runner::Scratch kScratch("moodle");
const std::string kLesson06 = std::string(SHADESTEP_LESSONS) + "/06-gouraud-scanline.json";

cli_runner::Run shadestep(const std::vector<std::string>& args) { return cli_runner::run_cli(args, kScratch.root()); }

Element parse_file(const fs::path& p) {
    const std::string text = cli_runner::slurp(p);
    EXPECT_FALSE(text.empty()) << p;
    const mini_xml::Parsed r = mini_xml::parse(text);
    EXPECT_TRUE(r.root.has_value()) << p << ": " << r.error;
    return r.root ? *r.root : Element{};
}

std::string base64_decode(const std::string& in) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::string out;
    unsigned buffer = 0;
    int bits = 0;
    for (const char c : in) {
        if (c == '=') break;
        const int v = value(c);
        if (v < 0) return "";  // not base64
        buffer = buffer << 6 | unsigned(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out += char(buffer >> bits & 0xFF);
        }
    }
    return out;
}

// The text of a <TAG><text>...</text></TAG> child.
std::string text_of(const Element& e, const std::string& tag) {
    const Element* c = e.first(tag);
    const Element* t = c ? c->first("text") : nullptr;
    return t ? t->text : "";
}

// What a browser shows of an HTML field (Moodle's text is HTML); fails when it is not well-formed.
std::string shown(const std::string& html) {
    const std::optional<std::string> t = mini_xml::inner_text(html);
    EXPECT_TRUE(t.has_value()) << "not well-formed HTML: " << html.substr(0, 300);
    return t.value_or("");
}

// Every element of an HTML fragment.
std::vector<const Element*> html_elements(const Element& root) {
    std::vector<const Element*> out;
    root.each([&](const Element& e) { out.push_back(&e); });
    return out;
}

// A number written as the bank writes it (to look up check_answer's verdict on it).
std::string moodle_text(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.12f", v);
    return b;
}

const std::regex kMoodleNumber(R"(^-?[0-9]+(\.[0-9]+)?$)");

// --- 1. The strict reader rejects what a real reader rejects (so the checks below can fail). ----

TEST(MiniXml, RejectsWhatIsNotWellFormedAndReadsWhatIs) {
    for (const std::string bad : {"<a>&</a>", "<a>x ]]> y</a>", "<a><b></a></b>", "<a x='1' x='2'/>", "<a>x</a><b/>", "<a x=1/>",
                                  "<a>&nbsp;</a>", "<a><!-- x -- y --></a>", "<a x='<'/>", "text", "<a>", "<a><script></a>"})
        EXPECT_FALSE(mini_xml::parse(bad).root.has_value()) << bad;
    const mini_xml::Parsed ok = mini_xml::parse("<?xml version=\"1.0\"?>\n<!-- c --><q a=\"&lt;&amp;&quot;\">x&#x2212;<![CDATA[<b>]]><i>y</i>z</q>");
    ASSERT_TRUE(ok.root.has_value()) << ok.error;
    EXPECT_EQ(*ok.root->attribute("a"), "<&\"");
    EXPECT_EQ(ok.root->text, "x−<b>z");
    EXPECT_EQ(ok.root->inner, "x−<b>yz");
    EXPECT_TRUE(mini_xml::parse("<!DOCTYPE html>\n<html><br/></html>").root.has_value());
}

// --- 2. The Moodle bank. ---------------------------------------------------------------------------

TEST(Moodle, TheBankHasMoodlesStructureAndEveryVariantsAnswerIsTheCoresValueForItsSeed) {
    constexpr std::size_t kVariants = 20;  // the issue's `export --moodle --variants 20`
    const fs::path out = kScratch.fresh_dir("bank");
    const cli_runner::Run r = shadestep({"export", kLesson06, "--moodle", "--variants", std::to_string(kVariants), "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    Result<Lesson> lesson = load_lesson(kLesson06);
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    const std::vector<std::size_t> steps = exercise_steps(*lesson);
    ASSERT_FALSE(steps.empty());
    // --moodle writes the banks only.
    std::vector<std::string> files_written;
    for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.is_regular_file()) files_written.push_back(fs::relative(e.path(), out).string());
    std::sort(files_written.begin(), files_written.end());
    EXPECT_EQ(files_written, (std::vector<std::string>{"06-gouraud-scanline/moodle-en.xml", "06-gouraud-scanline/moodle-pt.xml"}));

    for (const Language lang : {Language::pt, Language::en}) {
        const bool pt = lang == Language::pt;
        SCOPED_TRACE(pt ? "pt" : "en");
        const Element quiz = parse_file(out / "06-gouraud-scanline" / (pt ? "moodle-pt.xml" : "moodle-en.xml"));
        ASSERT_EQ(quiz.name, "quiz");
        const std::vector<const Element*> questions = quiz.all("question");
        ASSERT_EQ(questions.size(), 1 + steps.size() * (1 + kVariants)) << "a lesson category, then per exercise its category and its variants";
        EXPECT_EQ(quiz.children.size(), questions.size()) << "nothing but questions in <quiz>";
        const std::string top = std::string("$course$/top/shadestep (") + (pt ? "pt-BR" : "en") + ")/" + lesson->title.in(lang);
        ASSERT_EQ(*questions[0]->attribute("type"), "category");
        EXPECT_EQ(text_of(*questions[0], "category"), top);
        std::size_t at = 1;
        for (std::size_t k : steps) {
            const Element& cat = *questions[at++];
            ASSERT_EQ(*cat.attribute("type"), "category");
            for (std::uint64_t seed = 0; seed < kVariants; ++seed) {
                const Element& q = *questions[at++];
                SCOPED_TRACE("step " + std::to_string(k + 1) + " seed " + std::to_string(seed));
                Result<ExerciseInstance> ex = make_exercise(*lesson, k, seed, lang);
                ASSERT_TRUE(ex.ok()) << ex.error().message();
                EXPECT_EQ(text_of(cat, "category"), top + "/" + ex->id);
                const bool choice = !ex->options.empty();
                ASSERT_EQ(*q.attribute("type"), choice ? "multichoice" : "numerical");
                // name/text: the lesson, the exercise, the variant and its seed.
                EXPECT_EQ(text_of(q, "name"), "06-gouraud-scanline " + ex->id + (pt ? ", variante " : ", variant ") + std::to_string(seed + 1) +
                                                   (pt ? " (semente " : " (seed ") + std::to_string(seed) + ")");
                // questiontext[format=html]: the prompt with this seed's numbers, the figure embedded.
                const Element* qt = q.first("questiontext");
                ASSERT_NE(qt, nullptr);
                ASSERT_NE(qt->attribute("format"), nullptr);
                EXPECT_EQ(*qt->attribute("format"), "html");
                const std::string html = text_of(q, "questiontext");
                EXPECT_NE(shown(html).find(ex->prompt), std::string::npos) << html;
                const std::vector<const Element*> files = qt->all("file");
                ASSERT_EQ(files.size(), 1u);
                const Element& file = *files[0];
                ASSERT_TRUE(file.attribute("name") && file.attribute("path") && file.attribute("encoding"));
                EXPECT_EQ(*file.attribute("path"), "/");
                EXPECT_EQ(*file.attribute("encoding"), "base64");
                EXPECT_NE(html.find("src=\"@@PLUGINFILE@@/" + *file.attribute("name") + "\""), std::string::npos);
                EXPECT_EQ(base64_decode(file.text).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
                const std::vector<const Element*> answers = q.all("answer");
                for (const Element* a : answers) {
                    ASSERT_NE(a->attribute("fraction"), nullptr);
                    ASSERT_NE(a->first("text"), nullptr);
                }
                if (choice) {
                    // multichoice: one answer per option, in the seed's order (Moodle letters them abc, unshuffled).
                    EXPECT_EQ(q.first("single")->text, "true");
                    EXPECT_EQ(q.first("shuffleanswers")->text, "false");
                    EXPECT_EQ(q.first("answernumbering")->text, "abc");
                    ASSERT_EQ(answers.size(), ex->options.size());
                    for (std::size_t i = 0; i < answers.size(); ++i) {
                        const ExerciseInstance::Option& o = ex->options[i];
                        const bool right = o.mistake == ExerciseMistake::none;
                        EXPECT_EQ(*answers[i]->attribute("fraction"), right ? "100" : "0");
                        EXPECT_EQ(shown(answers[i]->first("text")->text), option_body(*ex, o));
                        EXPECT_EQ(shown(text_of(*answers[i], "feedback")), check_answer(*ex, std::string(1, o.letter)).message);
                        EXPECT_EQ(check_answer(*ex, std::string(1, o.letter)).verdict, right ? Verdict::right : Verdict::wrong);
                        if (right && ex->answer != "choice") {
                            EXPECT_LE(std::fabs(o.value - ex->expected), 1e-12);
                        }
                    }
                } else {
                    // numerical: the right answer first, then the known mistakes; a pixel by its column on its row.
                    const auto typed = [&](const std::string& number) {
                        return ex->pixel ? number + ", " + std::to_string(ex->pixel_y) : number;
                    };
                    ASSERT_GE(answers.size(), 1u);
                    EXPECT_EQ(*answers[0]->attribute("fraction"), "100");
                    const std::string written = answers[0]->first("text")->text;
                    ASSERT_TRUE(std::regex_match(written, kMoodleNumber)) << written;
                    EXPECT_LE(std::fabs(std::stod(written) - ex->expected), 1e-9) << written << " vs " << ex->expected;
                    ASSERT_NE(answers[0]->first("tolerance"), nullptr);
                    EXPECT_NEAR(std::stod(answers[0]->first("tolerance")->text), ex->pixel ? 0.0 : ex->tolerance, 1e-12);
                    EXPECT_EQ(shown(text_of(*answers[0], "feedback")), check_answer(*ex, typed(written)).message);
                    EXPECT_EQ(check_answer(*ex, typed(written)).verdict, Verdict::right);
                    std::size_t mistakes = 0;
                    for (std::size_t i = 1; i < answers.size(); ++i) {
                        EXPECT_EQ(*answers[i]->attribute("fraction"), "0");
                        const std::string value = answers[i]->first("text")->text;
                        ASSERT_TRUE(std::regex_match(value, kMoodleNumber)) << value;
                        const ExerciseCheck c = check_answer(*ex, typed(value));
                        EXPECT_EQ(c.verdict, Verdict::wrong) << value;
                        EXPECT_NE(c.mistake, ExerciseMistake::none) << value;
                        EXPECT_EQ(shown(text_of(*answers[i], "feedback")), c.message);
                        const bool known = std::any_of(ex->mistakes.begin(), ex->mistakes.end(),
                                                       [&](const auto& m) { return std::fabs(m.second - std::stod(value)) <= 1e-9; });
                        EXPECT_TRUE(known) << value;
                        ++mistakes;
                    }
                    // Every known mistake that check_answer names at its own value (two mistakes giving the
                    // same value, as a truncated 55,74 and a floor(256 c) of 55,96, are one answer: the first).
                    const std::size_t named = std::size_t(std::count_if(ex->mistakes.begin(), ex->mistakes.end(), [&](const auto& m) {
                        return check_answer(*ex, typed(moodle_text(m.second))).mistake == m.first;
                    }));
                    EXPECT_EQ(mistakes, named);
                    EXPECT_GE(mistakes, ex->mistakes.empty() ? 0u : 1u);
                }
                // hint: make_exercise's hints, in order; generalfeedback: the worked formula with its value.
                const std::vector<const Element*> hints = q.all("hint");
                ASSERT_EQ(hints.size(), ex->hints.size());
                for (std::size_t i = 0; i < hints.size(); ++i) {
                    EXPECT_EQ(*hints[i]->attribute("format"), "html");
                    EXPECT_EQ(shown(hints[i]->first("text")->text), ex->hints[i]);
                }
                EXPECT_NE(shown(text_of(q, "generalfeedback")).find(worked_formula(*ex)), std::string::npos);
            }
        }
    }
}

TEST(Moodle, BadVariantsAreOneLineAndWriteNothing) {
    const fs::path out = kScratch.fresh_dir("bad-variants");
    for (const std::string n : {"0", "1001", "x"}) {
        const cli_runner::Run r = shadestep({"export", kLesson06, "--moodle", "--variants", n, "--out", out.string()});
        EXPECT_EQ(r.code, 2) << n;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_TRUE(fs::is_empty(out)) << n;
    }
}

// --- 3. The handout and the answer key. -----------------------------------------------------------

using testing_text::numbers_in;

std::string without_spaces(std::string s) {
    s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); }), s.end());
    return s;
}

TEST(Handout, EachExerciseWithItsFigureAndNumbersTheKeyApartAndNothingElseOfTheFolderTouched) {
    const fs::path out = kScratch.fresh_dir("handout");
    fs::create_directories(out / "06-gouraud-scanline");
    cli_runner::write_file(out / "mine.txt", "the lecturer's");
    cli_runner::write_file(out / "06-gouraud-scanline" / "notes.txt", "the lecturer's notes");
    cli_runner::write_file(out / "06-gouraud-scanline" / "handout-pt-seed7.html", "an older one");
    const cli_runner::Run r = shadestep({"export", kLesson06, "--out", out.string(), "--format", "png", "--no-deck-figures", "--seed", "7"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(cli_runner::slurp(out / "mine.txt"), "the lecturer's");
    EXPECT_EQ(cli_runner::slurp(out / "06-gouraud-scanline" / "notes.txt"), "the lecturer's notes");
    Result<Lesson> lesson = load_lesson(kLesson06);
    ASSERT_TRUE(lesson.ok());
    const std::vector<std::size_t> steps = exercise_steps(*lesson);
    ASSERT_FALSE(steps.empty());
    const std::optional<fs::path> pdftotext = cli_runner::on_path("pdftotext");
    ASSERT_TRUE(pdftotext.has_value()) << "poppler-utils (scripts/run's PACKAGES)";
    for (const Language lang : {Language::pt, Language::en}) {
        const std::string code = lang == Language::pt ? "pt" : "en";
        SCOPED_TRACE(code);
        const fs::path dir = out / "06-gouraud-scanline";
        const Element handout = parse_file(dir / ("handout-" + code + "-seed7.html"));
        const Element key = parse_file(dir / ("answers-" + code + "-seed7.html"));
        std::vector<const Element*> sections, key_sections;
        handout.each([&](const Element& e) {
            if (e.name == "section") sections.push_back(&e);
        });
        key.each([&](const Element& e) {
            if (e.name == "section") key_sections.push_back(&e);
        });
        ASSERT_EQ(sections.size(), steps.size());
        ASSERT_EQ(key_sections.size(), steps.size());
        const cli_runner::Run pdf = cli_runner::run(pdftotext->string(), {(dir / ("handout-" + code + "-seed7.pdf")).string(), "-"}, kScratch.root());
        const cli_runner::Run key_pdf = cli_runner::run(pdftotext->string(), {(dir / ("answers-" + code + "-seed7.pdf")).string(), "-"}, kScratch.root());
        ASSERT_EQ(pdf.code, 0) << pdf.err;
        ASSERT_EQ(key_pdf.code, 0) << key_pdf.err;
        for (std::size_t i = 0; i < steps.size(); ++i) {
            Result<ExerciseInstance> ex = make_exercise(*lesson, steps[i], 7, lang);
            ASSERT_TRUE(ex.ok());
            SCOPED_TRACE(ex->id);
            // The handout: the prompt with seed 7's numbers, the figure beside it, room to write, not the answer.
            const Element& s = *sections[i];
            EXPECT_NE(s.inner.find(ex->prompt), std::string::npos);
            std::vector<const Element*> imgs;
            s.each([&](const Element& e) {
                if (e.name == "img") imgs.push_back(&e);
            });
            ASSERT_EQ(imgs.size(), 1u);
            const std::string src = *imgs[0]->attribute("src");
            EXPECT_EQ(src, "exercise-" + ex->id + "-" + code + "-seed7.png");
            EXPECT_EQ(cli_runner::slurp(dir / src).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
            bool space = false;
            s.each([&](const Element& e) {
                if (const std::string* c = e.attribute("class"); c && *c == "space") space = true;
            });
            EXPECT_TRUE(space) << "room to write";
            if (!ex->integer && ex->options.empty()) {
                for (const double v : numbers_in(s.inner, lang))
                    EXPECT_GT(std::fabs(v - ex->expected), ex->tolerance) << "the handout shows the answer: " << v;
            }
            for (const std::string& hint : ex->hints) EXPECT_EQ(s.inner.find(hint), std::string::npos) << "a hint in the handout";
            EXPECT_NE(without_spaces(pdf.out).find(without_spaces(ex->prompt)), std::string::npos) << pdf.out;
            // The key: the answer and the worked formula with its final value.
            const std::string answer = std::string(lang == Language::pt ? "Resposta: " : "Answer: ") + answer_text(*ex);
            EXPECT_NE(key_sections[i]->inner.find(answer), std::string::npos) << key_sections[i]->inner;
            EXPECT_NE(key_sections[i]->inner.find(worked_formula(*ex)), std::string::npos);
            EXPECT_NE(without_spaces(key_pdf.out).find(without_spaces(answer)), std::string::npos);
            EXPECT_NE(without_spaces(key_pdf.out).find(without_spaces(worked_formula(*ex))), std::string::npos);
        }
    }
}

// --- 4. Escaping: a lesson's text is data from anywhere. ------------------------------------------

// In a text with placeholders a literal brace is doubled ({{ }}); it prints as one.
const std::string kHostile = "<script>alert(x)</script> <img src=x onerror=alert(y)> ]]> & # $ % _ {{ }} ~ ^ \\ \"q\" 'a'";
const std::string kHostileShown = "<script>alert(x)</script> <img src=x onerror=alert(y)> ]]> & # $ % _ { } ~ ^ \\ \"q\" 'a'";
// A title takes no placeholder: its braces are printed as written, and a line break in it
// must not end the LaTeX comment it is written in.
const std::string kHostileTitle = kHostile + "\n\\input{{/etc/passwd}}";

// Lesson 06 with every title, text, prompt and hint ending in the hostile text, in a scratch folder.
fs::path hostile_lesson() {
    const fs::path dir = kScratch.fresh_dir("hostile");
    fs::copy(fs::path(SHADESTEP_LESSONS) / "scenes", dir / "scenes", fs::copy_options::recursive);
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(cli_runner::slurp(kLesson06));
    const auto append = [](nlohmann::ordered_json& text, const std::string& tail) {
        for (const char* l : {"pt", "en"}) text[l] = text[l].get<std::string>() + " " + tail;
    };
    append(j["title"], kHostileTitle);
    append(j["summary"], kHostileTitle);
    for (auto& step : j["steps"]) {
        append(step["title"], kHostileTitle);
        append(step["text"], kHostile);
        if (!step.contains("exercise")) continue;
        append(step["exercise"]["prompt"], kHostile);
        if (!step["exercise"].contains("hints")) step["exercise"]["hints"] = nlohmann::ordered_json::array({{{"pt", "Dica"}, {"en", "Hint"}}});
        for (auto& h : step["exercise"]["hints"]) append(h, kHostile);
    }
    const fs::path file = dir / "hostile.json";
    cli_runner::write_file(file, j.dump(1));
    return file;
}

// Only the elements shadestep writes, with their own attributes: no <script>, no on* attribute,
// no <img> but the exercise's figure.
void expect_only_our_markup(const Element& root, const std::string& where) {
    for (const Element* e : html_elements(root)) {
        EXPECT_NE(e->name, "script") << where;
        for (const auto& [k, v] : e->attributes) EXPECT_NE(k.rfind("on", 0), 0u) << where << ": <" << e->name << " " << k << ">";
        if (e->name == "img") {
            ASSERT_NE(e->attribute("src"), nullptr) << where;
            EXPECT_TRUE(std::regex_match(*e->attribute("src"), std::regex(R"((@@PLUGINFILE@@/)?exercise-[a-z0-9-]+-(pt|en)-seed[0-9]+\.png)")))
                << where << ": " << *e->attribute("src");
            EXPECT_EQ(e->attributes.size(), 2u) << where;
        }
    }
}

TEST(ExportEscaping, HostileLessonTextReachesTheHandoutTheKeyTheMoodleBankAndLatexOnlyAsText) {
    const fs::path lesson = hostile_lesson();
    Result<Lesson> loaded = load_lesson(lesson);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    const fs::path out = kScratch.fresh_dir("hostile-out");
    const cli_runner::Run r = shadestep({"export", lesson.string(), "--out", out.string(), "--format", "pdf,png", "--no-deck-figures"});
    ASSERT_EQ(r.code, 0) << r.err;
    const cli_runner::Run m = shadestep({"export", lesson.string(), "--out", out.string(), "--moodle", "--variants", "2"});
    ASSERT_EQ(m.code, 0) << m.err;
    const fs::path dir = out / "hostile";
    const std::optional<fs::path> pdftotext = cli_runner::on_path("pdftotext");
    ASSERT_TRUE(pdftotext.has_value());
    for (const std::string code : {"pt", "en"}) {
        // The handout and the key: well-formed, only our markup, the characters shown as text.
        for (const std::string& stem : {"handout-" + code + "-seed0", "answers-" + code + "-seed0"}) {
            const Element page = parse_file(dir / (stem + ".html"));
            expect_only_our_markup(page, stem);
            EXPECT_NE(page.inner.find(kHostileShown), std::string::npos) << stem << " does not show the prompt's characters";
            EXPECT_NE(page.inner.find(kHostile), std::string::npos) << stem << " does not show the title's characters";
            const cli_runner::Run pdf = cli_runner::run(pdftotext->string(), {(dir / (stem + ".pdf")).string(), "-"}, kScratch.root());
            ASSERT_EQ(pdf.code, 0) << pdf.err;
            EXPECT_NE(without_spaces(pdf.out).find(without_spaces(kHostileShown)), std::string::npos) << stem << ".pdf";
        }
        // The Moodle bank: well-formed XML, every HTML field well-formed with only our markup.
        const Element quiz = parse_file(dir / ("moodle-" + code + ".xml"));
        std::size_t fields = 0, shown_hostile = 0;
        quiz.each([&](const Element& e) {
            const Element* t = e.first("text");
            if (!e.attribute("format") || !t) return;
            ++fields;
            const mini_xml::Parsed html = mini_xml::parse("<r>" + t->text + "</r>");
            ASSERT_TRUE(html.root.has_value()) << e.name << ": " << html.error << ": " << t->text.substr(0, 200);
            expect_only_our_markup(*html.root, "moodle " + e.name);
            if (html.root->inner.find(kHostileShown) != std::string::npos) ++shown_hostile;
        });
        EXPECT_GT(fields, 0u);
        EXPECT_GT(shown_hostile, 0u) << "the prompts and hints show the characters as text";
        std::size_t names = 0;
        quiz.each([&](const Element& e) {
            if (e.name == "name" && e.first("text")) ++names;
        });
        EXPECT_GT(names, 0u);
    }
    // index.html (HTML, not XML): no tag from the lesson.
    const std::string index = cli_runner::slurp(out / "index.html");
    EXPECT_EQ(index.find("<script"), std::string::npos);
    for (std::size_t at = index.find("<img"); at != std::string::npos; at = index.find("<img", at + 1)) {
        // The tag's attribute names: the tag with its double-quoted values taken out (an escaped value has no '"' or '>').
        const std::string tag = std::regex_replace(index.substr(at, index.find('>', at) - at), std::regex("\"[^\"]*\""), "\"\"");
        EXPECT_EQ(tag.find("onerror"), std::string::npos) << index.substr(at, 200);
    }
    EXPECT_NE(index.find("&lt;script&gt;alert(x)&lt;/script&gt;"), std::string::npos);
    // figures.tex: LaTeX's specials escaped in the captions; the title's line break does not end its comment.
    const std::string tex = cli_runner::slurp(out / "figures.tex");
    EXPECT_NE(tex.find("]]> \\& \\# \\$ \\% \\_ \\{\\{ \\}\\} \\textasciitilde{} \\textasciicircum{} \\textbackslash{} \"q\" 'a'"), std::string::npos)
        << tex.substr(0, 2000);
    std::istringstream lines(tex);
    for (std::string line; std::getline(lines, line);) EXPECT_NE(line.rfind("\\input", 0), 0u) << line;
}

}  // namespace
TEST(ExerciseFigureAlt, SaysWhatTheFigureShowsAtTheVariantButNeverTheAnswer) {
    const fs::path out = kScratch.fresh_dir("alt");
    const cli_runner::Run r = shadestep({"export", kLesson06, "--moodle", "--variants", "3", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    Result<Lesson> lesson = load_lesson(kLesson06);
    ASSERT_TRUE(lesson.ok());
    const std::vector<std::size_t> steps = exercise_steps(*lesson);
    // What each exercise hides, as its figure prints it.
    const std::map<std::string, std::string> hidden = {{"ip-red", "Ip = ?"}, {"w4", "w4 = ?"}, {"blue8", "RGBA 8 bits = ?"}};
    std::vector<std::string> pt_seed0;  // the pt bank's alt of each exercise at seed 0
    for (const Language lang : {Language::pt, Language::en}) {
        const bool pt = lang == Language::pt;
        SCOPED_TRACE(pt ? "pt" : "en");
        const Element quiz = parse_file(out / "06-gouraud-scanline" / (pt ? "moodle-pt.xml" : "moodle-en.xml"));
        std::vector<std::string> alts;
        for (const Element* q : quiz.all("question")) {
            if (*q->attribute("type") == "category") continue;
            std::smatch m;
            const std::string html = text_of(*q, "questiontext");
            ASSERT_TRUE(std::regex_search(html, m, std::regex("<img [^>]*alt=\"([^\"]*)\""))) << html;
            alts.push_back(m[1]);
        }
        ASSERT_EQ(alts.size(), steps.size() * 3);
        std::size_t at = 0;
        std::size_t checked = 0;
        for (std::size_t k : steps)
            for (std::uint64_t seed = 0; seed < 3; ++seed) {
                Result<ExerciseInstance> ex = make_exercise(*lesson, k, seed, lang);
                ASSERT_TRUE(ex.ok());
                const std::string& alt = alts[at++];
                if (pt && seed == 0) pt_seed0.push_back(alt);
                SCOPED_TRACE(ex->id + " seed " + std::to_string(seed) + ": " + alt);
                // The variant's pixel and its inputs, in the language's numbers.
                EXPECT_NE(alt.find("p = (" + std::to_string(ex->focus.x) + ", " + std::to_string(ex->focus.y) + ")"), std::string::npos);
                EXPECT_NE(alt.find("x4 = "), std::string::npos);
                EXPECT_EQ(alt.find(pt ? "x4 = 5." : "x4 = 5,"), std::string::npos);
                // Never the answer.
                if (!ex->integer) {
                    EXPECT_EQ(alt.find(format_number(ex->expected, 3, lang)), std::string::npos);
                }
                if (const auto h = hidden.find(ex->id); h != hidden.end()) {
                    EXPECT_NE(alt.find(h->second), std::string::npos);
                    ++checked;
                }
            }
        EXPECT_EQ(checked, 9u) << "ip-red, w4 and blue8, three seeds each";
    }
    // The handout's figure says the same as the bank's (seed 0).
    const fs::path h = kScratch.fresh_dir("alt-handout");
    ASSERT_EQ(shadestep({"export", kLesson06, "--out", h.string(), "--format", "png", "--no-deck-figures"}).code, 0);
    const std::string handout = cli_runner::slurp(h / "06-gouraud-scanline" / "handout-pt-seed0.html");
    ASSERT_EQ(pt_seed0.size(), steps.size());
    for (const std::string& alt : pt_seed0) EXPECT_NE(handout.find("alt=\"" + alt + "\""), std::string::npos) << alt;
}

}  // namespace shadestep
