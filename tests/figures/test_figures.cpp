// Lesson figures: tests that fail when a figure is wrong.
//  - the SVG's text holds the values `shadestep trace` prints for the same pixel / scanline,
//    formatted per language (3 decimals; decimal comma in pt), and no decimal point in pt;
//  - the PDF holds the same values (pdftotext) on the right page size (pdfinfo);
//  - PNG figures match golden images within a stated tolerance (SHADESTEP_UPDATE_GOLDENS=1 rewrites them);
//  - no figure holds a widget label, hint or status line of the window (ui/strings' table);
//  - every step of every lesson exports its figures, in both languages;
//  - bad input: one line, exit 2, nothing written.
#include "cli_runner.hpp"
#include "text_numbers.hpp"
#include "figure_file.hpp"
#include "figures/common.hpp"
#include "figures/figures.hpp"
#include "figures/words.hpp"
#include "png.hpp"

#include "shadestep/scene_io.hpp"
#include "shadestep/ui/strings.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace shadestep;

namespace {

const std::string kLessons = SHADESTEP_LESSONS;
const std::string kTriangle = kLessons + "/scenes/deck-triangle.json";

using cli_runner::slurp;
using Out = cli_runner::Run;

const cli_runner::Scratch kScratch("figures");

// The scratch folder's `name`, with whatever an earlier test left there removed.
fs::path temp_dir(const std::string& name) { return kScratch.fresh(name); }

// An installed tool (pdfinfo, pdffonts, pdftotext) with its arguments, logs in the scratch folder.
Out run(const std::string& program, const std::vector<std::string>& args) {
    return cli_runner::run_installed(program, args, kScratch.root());
}
// The CLI with arguments (one line, split at its spaces).
Out cli(const std::string& args) { return cli_runner::run_cli(cli_runner::words(args), kScratch.root()); }

std::string unescape(std::string s) {
    const std::pair<const char*, const char*> map[] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
    for (const auto& [from, to] : map)
        for (std::size_t at; (at = s.find(from)) != std::string::npos;) s.replace(at, std::strlen(from), to);
    return s;
}

// Every <text> element's content, in order.
std::vector<std::string> svg_texts(const std::string& svg) {
    std::vector<std::string> out;
    static const std::regex text(R"(<text[^>]*>([^<]*)</text>)");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it)
        out.push_back(unescape((*it)[1]));
    return out;
}
std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& t : v) s += t + "\n";
    return s;
}

// The deck's number format, computed here (not by the core): 3 decimals, pt with a comma.
std::string fmt(double v, Language lang, int decimals = 3) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    if (s == "-0.000") s = "0.000";
    if (lang == Language::pt)
        for (char& c : s)
            if (c == '.') c = ',';
    return s;
}

nlohmann::json trace(const std::string& args) {
    const Out t = cli("trace " + kTriangle + " " + args);
    EXPECT_EQ(t.code, 0) << t.err;
    return nlohmann::json::parse(t.out);
}

// A colour (r, g, b) as the lessons print it: "(0,726; 0,433; 0,214)" in pt, "(0.726, 0.433, 0.214)" in en.
std::string rgb(const nlohmann::json& v, Language lang) {
    const char* sep = lang == Language::pt ? "; " : ", ";
    return "(" + fmt(v[0].get<double>(), lang) + sep + fmt(v[1].get<double>(), lang) + sep + fmt(v[2].get<double>(), lang) + ")";
}

// The values the stage figure of deck-triangle pixel (8, 4) under Gouraud must print.
std::vector<std::string> gouraud_pixel_values(Language lang) {
    const nlohmann::json tr = trace("--method gouraud --pixel 8,4");
    const auto& px = tr["pixels"][0];
    const auto& sl = tr["scanlines"][0];
    return {"x4 = " + fmt(sl["x4"].get<double>(), lang), "x5 = " + fmt(sl["x5"].get<double>(), lang),
            rgb(sl["I4"], lang), rgb(sl["I5"], lang), rgb(px["Ip"], lang),
            "w4 = " + fmt(px["w4"].get<double>(), lang), "w5 = " + fmt(px["w5"].get<double>(), lang)};
}

}  // namespace

TEST(FigureSvg, StageShowsTheTracedValuesInEachLanguage) {
    for (Language lang : {Language::pt, Language::en}) {
        const char* l = lang == Language::pt ? "pt" : "en";
        const fs::path svg = temp_dir(std::string("stage-") + l + ".svg");
        const Out r = cli("figure " + kTriangle + " --kind stage --pixel 8,4 --method gouraud --lang " + l + " -o " + svg.string());
        ASSERT_EQ(r.code, 0) << r.err;
        const std::string text = joined(svg_texts(slurp(svg)));
        for (const std::string& v : gouraud_pixel_values(lang)) EXPECT_NE(text.find(v), std::string::npos) << l << ": " << v << " in\n" << text;
        // The vertex labels and the point labels are there.
        for (const char* name : {"\n1\n", "\n2\n", "\n3\n", "\n4\n", "\n5\n", "\np\n"})
            EXPECT_NE(("\n" + text).find(name), std::string::npos) << name;
        if (lang == Language::pt) EXPECT_FALSE(std::regex_search(text, std::regex("[0-9]\\.[0-9]"))) << "a decimal point in pt:\n" << text;
        else EXPECT_FALSE(std::regex_search(text, std::regex("[0-9],[0-9]"))) << "a decimal comma in en:\n" << text;
    }
}

TEST(FigureSvg, PhongStageAndVectorsShowNormalsAndTerms) {
    const nlohmann::json tr = trace("--method phong --pixel 8,4");
    const auto& px = tr["pixels"][0];
    const auto& lit = px["lighting"];
    const fs::path stage = temp_dir("phong-stage.svg"), vectors = temp_dir("phong-vectors.svg");
    ASSERT_EQ(cli("figure " + kTriangle + " --kind stage --pixel 8,4 --method phong --lang en -o " + stage.string()).code, 0);
    ASSERT_EQ(cli("figure " + kTriangle + " --kind vectors --pixel 8,4 --method phong --lang en -o " + vectors.string()).code, 0);
    const std::string s = joined(svg_texts(slurp(stage)));
    // A figure prints a negative number with the minus sign U+2212.
    auto num = [](double d) {
        const std::string t = fmt(d, Language::en);
        return t[0] == '-' ? "−" + t.substr(1) : t;
    };
    auto vec = [&](const nlohmann::json& v) {
        return "(" + num(v[0].get<double>()) + ", " + num(v[1].get<double>()) + ", " + num(v[2].get<double>()) + ")";
    };
    EXPECT_NE(s.find("Np = " + vec(px["Np"])), std::string::npos) << s;
    EXPECT_NE(s.find("N4 = " + vec(tr["scanlines"][0]["N4"])), std::string::npos) << s;
    for (const char* n : {"N1", "N2", "N3", "N4", "N5", "Np"}) EXPECT_NE(s.find(std::string("\n") + n + "\n"), std::string::npos) << n;
    const std::string v = joined(svg_texts(slurp(vectors)));
    const auto& l0 = lit["lights"][0];
    EXPECT_NE(v.find("N·L = " + num(l0["N.L"].get<double>())), std::string::npos) << v;
    EXPECT_NE(v.find("N·H = " + num(l0["N.H"].get<double>())), std::string::npos) << v;
    EXPECT_NE(v.find("L = " + vec(l0["L"])), std::string::npos) << v;
    EXPECT_NE(v.find("H = " + vec(l0["H"])), std::string::npos) << v;
}

TEST(FigurePdf, SameValuesAndThePageSize) {
    for (const auto& [size, page] : {std::pair<std::string, std::string>{"16:9", "960 x 540 pts"}, {"column", "252 x 189 pts"}}) {
        const fs::path pdf = temp_dir("stage-" + std::string(size == "16:9" ? "slide" : "column") + ".pdf");
        const Out r = cli("figure " + kTriangle + " --kind stage --pixel 8,4 --method gouraud --lang pt --size " + size + " -o " + pdf.string());
        ASSERT_EQ(r.code, 0) << r.err;
        const Out info = run("pdfinfo", {pdf.string()});
        ASSERT_EQ(info.code, 0) << info.err;
        EXPECT_TRUE(std::regex_search(info.out, std::regex("Page size: +" + page))) << info.out;
        const Out fonts = run("pdffonts", {pdf.string()});
        EXPECT_NE(fonts.out.find("DejaVuSans"), std::string::npos) << fonts.out;  // embedded
        const Out text = run("pdftotext", {"-raw", pdf.string(), "-"});
        ASSERT_EQ(text.code, 0);
        for (const std::string& v : gouraud_pixel_values(Language::pt)) EXPECT_NE(text.out.find(v), std::string::npos) << v << "\n" << text.out;
    }
}

// PNG goldens: mean channel difference <= 1.0/255 and at most 0.5 % of the pixels off by more
// than 32 (anti-aliasing may move by a font or Cairo update; a wrong figure moves far more).
TEST(FigurePng, MatchesGoldenImages) {
    const bool update = std::getenv("SHADESTEP_UPDATE_GOLDENS") != nullptr;
    struct Case {
        const char* name;
        const char* args;
    };
    const Case cases[] = {
        {"stage-gouraud-pixel", "--kind stage --pixel 8,4 --method gouraud --lang en"},
        {"profile-gouraud-row", "--kind profile --scanline 4 --method gouraud --lang pt"},
        {"mach-staircase", "--kind mach-staircase --lang en"},
    };
    for (const Case& c : cases) {
        const fs::path out = temp_dir(std::string(c.name) + ".png");
        const Out r = cli("figure " + kTriangle + " " + c.args + " --size 640x360 -o " + out.string());
        ASSERT_EQ(r.code, 0) << r.err;
        const fs::path golden = fs::path(SHADESTEP_GOLDEN) / (std::string(c.name) + ".png");
        if (update) {
            fs::copy_file(out, golden, fs::copy_options::overwrite_existing);
            continue;
        }
        auto a = io::read_png(out);
        auto b = io::read_png(golden);
        ASSERT_TRUE(a.ok()) << out;
        ASSERT_TRUE(b.ok()) << golden << " (SHADESTEP_UPDATE_GOLDENS=1 writes it)";
        ASSERT_EQ(a->width, b->width);
        ASSERT_EQ(a->height, b->height);
        double sum = 0;
        std::size_t far = 0;
        for (std::size_t i = 0; i < a->color.size(); ++i) {
            const auto& p = a->color[i];
            const auto& q = b->color[i];
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            sum += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
            far += d > 32;
        }
        const double mean = sum / (3.0 * double(a->color.size()));
        EXPECT_LE(mean, 1.0) << c.name;
        EXPECT_LE(double(far), 0.005 * double(a->color.size())) << c.name;
    }
}

// The window's widget labels, hints and status lines, in pieces long enough to be unmistakable.
std::vector<std::string> ui_phrases(Language lang) {
    std::vector<std::string> out;
    for (const ui::TextEntry& e : ui::text_table()) {
        // The names of methods and lighting forms are the deck's vocabulary, shared on purpose.
        if (e.id == ui::Text::model_items || e.id == ui::Text::method_items) continue;
        std::string s = lang == Language::pt ? e.pt : e.en;
        if (const auto h = s.find("###"); h != std::string::npos) s.resize(h);
        // Split at printf conversions, "{}" and the combo separators.
        static const std::regex sep(R"(%[-0-9.]*[a-z]+|%%|\{\}|\n)");
        for (auto it = std::sregex_token_iterator(s.begin(), s.end(), sep, -1); it != std::sregex_token_iterator(); ++it) {
            std::string piece = *it;
            while (!piece.empty() && (piece.back() == ' ' || piece.back() == ':' || piece.back() == '(')) piece.pop_back();
            while (!piece.empty() && (piece.front() == ' ' || piece.front() == ')')) piece.erase(0, 1);
            // The lecture's own terms, which the window's labels also use on purpose.
            static const std::vector<std::string> kLectureTerms = {"Bandas de Mach", "Mach bands", "ao longo da linha",
                                                                    "along the line"};
            if (std::find(kLectureTerms.begin(), kLectureTerms.end(), piece) != kLectureTerms.end()) continue;
            if (piece.size() >= 12 && piece.find(' ') != std::string::npos) out.push_back(piece);
        }
    }
    return out;
}

TEST(FigureWords, NoFigureHoldsAWindowLabelOrHint) {
    // Every figure kind of a few lessons, both languages.
    for (Language lang : {Language::pt, Language::en}) {
        const char* l = lang == Language::pt ? "pt" : "en";
        const fs::path out = temp_dir(std::string("words-") + l);
        const Out r = cli("export " + kLessons + "/01-illumination.json " + kLessons + "/08-mach-bands.json " + kLessons +
                          "/09-phong.json --out " + out.string() + " --format svg --size column --no-deck-figures --lang " + l);
        ASSERT_EQ(r.code, 0) << r.err;
        const std::vector<std::string> phrases = ui_phrases(lang);
        ASSERT_GT(phrases.size(), 50u);
        std::size_t figures = 0;
        for (const auto& e : fs::recursive_directory_iterator(out)) {
            if (e.path().extension() != ".svg") continue;
            ++figures;
            const std::string text = joined(svg_texts(slurp(e.path())));
            for (const std::string& p : phrases) EXPECT_EQ(text.find(p), std::string::npos) << e.path() << ": \"" << p << "\"";
            // The UI's hints, by their verbs.
            for (const char* hint : {"Passe o mouse", "Arraste", "Hover", "Drag", "clique", "click"})
                EXPECT_EQ(text.find(hint), std::string::npos) << e.path() << ": " << hint;
        }
        EXPECT_GE(figures, 14u);
    }
}

TEST(FigureWords, TheFiguresOwnWordsAreInTheirLanguage) {
    // The Portuguese table has no English sentence and vice versa (a few shared symbols aside).
    const std::vector<std::string> pt = fig::figure_words(Language::pt), en = fig::figure_words(Language::en);
    ASSERT_EQ(pt.size(), en.size());
    for (const std::string& w : pt)
        for (const char* english : {" the ", " of ", " along ", " light ", "viewer"})
            EXPECT_EQ(w.find(english), std::string::npos) << w;
    for (const std::string& w : en)
        for (const char* portuguese : {" da ", " do ", "ção", "ões", "observador", "imagem"})
            EXPECT_EQ(w.find(portuguese), std::string::npos) << w;
}

TEST(FigureCli, BadInputOneLineExitTwoNothingWritten) {
    const fs::path dir = temp_dir("bad");
    fs::create_directories(dir);
    struct Case {
        std::string args;
        const char* says;
    };
    const Case cases[] = {
        {"--kind stage -o " + (dir / "x.gif").string(), ".svg, .pdf or .png"},
        {"--kind nope -o " + (dir / "x.svg").string(), "unknown --kind"},
        {"--kind stage --pixel 99,99 -o " + (dir / "x.svg").string(), "outside"},
        {"--kind stage --pixel 1,1 --scanline 3 -o " + (dir / "x.svg").string(), "at most one"},
        {"--kind stage --size 10x10 -o " + (dir / "x.svg").string(), "--size"},
        {"--kind stage --lang fr -o " + (dir / "x.svg").string(), "--lang"},
        {"--kind vectors -o " + (dir / "x.svg").string(), "needs --pixel"},
        {"--kind stage -o /proc/no-such-folder/x.svg", "no-such-folder"},
    };
    for (const Case& c : cases) {
        const Out r = cli("figure " + kTriangle + " " + c.args);
        EXPECT_EQ(r.code, 2) << c.args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    }
    EXPECT_TRUE(fs::is_empty(dir));
    const Out missing = cli("figure /no/such/scene.json -o " + (dir / "x.svg").string());
    EXPECT_EQ(missing.code, 2);
    EXPECT_TRUE(fs::is_empty(dir));
}

// Every step of every lesson: its figures as SVG in both languages (one format keeps it fast;
// FigureExport.AllThreeFormats writes all three for one lesson). Each SVG has text, and its
// numbers use the language's decimal mark.
class EveryLessonStep : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryLessonStep, ExportsItsFigures) {
    const std::string l = GetParam();
    const fs::path out = temp_dir("every-" + l);
    const Out r = cli("export --out " + out.string() + " --format svg --size column --no-deck-figures --lang " + l);
    ASSERT_EQ(r.code, 0) << r.err;
    std::size_t steps = 0, figures = 0;
    const std::regex wrong_mark(l == "pt" ? "[0-9]\\.[0-9]" : "[0-9],[0-9]");
    for (const auto& e : fs::directory_iterator(kLessons)) {
        if (e.path().extension() != ".json") continue;
        const Result<Lesson> lesson = load_lesson(e.path());
        ASSERT_TRUE(lesson.ok()) << e.path();
        for (std::size_t s = 0; s < lesson->steps.size(); ++s) {
            ++steps;
            char base[32];
            std::snprintf(base, sizeof base, "step-%02zu", s + 1);
            for (FigureKind k : fig::step_figures(lesson->steps[s])) {
                const fs::path f = out / e.path().stem() / (std::string(base) + "-" + to_string(k) + ".svg");
                ASSERT_TRUE(fs::exists(f)) << f;
                ++figures;
                const std::vector<std::string> texts = svg_texts(slurp(f));
                EXPECT_GE(texts.size(), 1u) << f;  // at least its title (a whole-image stage has no callout)
                const std::string text = joined(texts);
                // Decimal marks (the figure's own; a scene name such as "deck-gaussian-40.json" has none),
                // after the counts, whose thousands are grouped ("141.699 pixels", en "141,699 pixels").
                static const std::regex grouped_count("[0-9]{1,3}([.,][0-9]{3})+ (pixels?|polígonos?|polygons?)");
                EXPECT_FALSE(std::regex_search(std::regex_replace(text, grouped_count, "n $2"), wrong_mark)) << f << ":\n" << text;
                // A count of one with a plural noun ("dos 1 polígonos").
                static const std::regex one_plural("(^|[^0-9,.])1 (polígonos|pixels|degraus|polygons|steps)");
                EXPECT_FALSE(std::regex_search(text, one_plural)) << f << ":\n" << text;
            }
        }
    }
    EXPECT_GE(steps, 80u);
    EXPECT_GE(figures, steps);
    const std::string index = slurp(out / "index.html");
    EXPECT_NE(index.find(".svg\""), std::string::npos);
}
INSTANTIATE_TEST_SUITE_P(BothLanguages, EveryLessonStep, ::testing::Values("pt", "en"));

TEST(FigureExport, AllThreeFormatsIndexAndTex) {
    const fs::path out = temp_dir("three");
    const Out r = cli("export " + kLessons + "/06-gouraud-scanline.json --out " + out.string() + " --no-deck-figures --lang en");
    ASSERT_EQ(r.code, 0) << r.err;
    const fs::path dir = out / "06-gouraud-scanline";
    for (const char* ext : {"svg", "pdf", "png"}) EXPECT_TRUE(fs::exists(dir / (std::string("step-02-stage.") + ext))) << ext;
    auto png = io::read_png(dir / "step-02-stage.png");
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(png->width, 1920);
    EXPECT_EQ(png->height, 1080);
    const std::string index = slurp(out / "index.html");
    EXPECT_NE(index.find("<img src=\"06-gouraud-scanline/step-02-stage.svg\""), std::string::npos);
    EXPECT_NE(index.find("href=\"06-gouraud-scanline/step-02-stage.pdf\""), std::string::npos);
    const std::string tex = slurp(out / "figures.tex");
    EXPECT_NE(tex.find("\\includegraphics[width=\\linewidth,height=0.8\\textheight,keepaspectratio]{06-gouraud-scanline/step-02-stage.pdf}"),
              std::string::npos) << tex;  // never taller than a frame
    EXPECT_NE(tex.find("\\caption{"), std::string::npos);
}

// ---- Leader lines (geometry from the canvas's items) ----------------------------------------------

namespace {

using fig::Point;
using fig::Rect;

bool proper_cross(Point a, Point b, Point c, Point d) {
    auto side = [](Point p, Point q, Point r) {
        const double v = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
        return v > 1e-9 ? 1 : v < -1e-9 ? -1 : 0;
    };
    return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

// Whether segment a-b has a point strictly inside r (sampled finely: exact enough at 0.25 units).
bool enters(Point a, Point b, const Rect& r) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(2, int(len / 0.25));
    for (int i = 0; i <= n; ++i) {
        const double t = double(i) / n, x = a.x + (b.x - a.x) * t, y = a.y + (b.y - a.y) * t;
        if (x > r.x + 0.01 && x < r.right() - 0.01 && y > r.y + 0.01 && y < r.bottom() - 0.01) return true;
    }
    return false;
}

struct StageGeometry {
    std::vector<std::vector<Point>> leaders;
    std::vector<Rect> labels, marks, callouts;
};

StageGeometry stage_geometry(const std::vector<figure::Item>& items) {
    StageGeometry g;
    for (const figure::Item& it : items) {
        if (it.group == "leader" && it.kind == figure::Item::Kind::polyline) g.leaders.push_back(it.points);
        else if (it.group == "label") g.labels.push_back(it.box);
        else if (it.group == "mark" || it.group == "mark-p") g.marks.push_back(it.box);
        else if (it.group == "callout" && it.kind == figure::Item::Kind::polygon) g.callouts.push_back(it.box);
    }
    return g;
}

// Every way a leader can go wrong, as one line each ("" when it is right).
std::vector<std::string> leader_faults(const StageGeometry& g) {
    std::vector<std::string> out;
    auto segs = [](const std::vector<Point>& l) {
        std::vector<std::pair<Point, Point>> s;
        for (std::size_t i = 0; i + 1 < l.size(); ++i) s.push_back({l[i], l[i + 1]});
        return s;
    };
    for (std::size_t i = 0; i < g.leaders.size(); ++i) {
        const std::vector<Point>& l = g.leaders[i];
        if (l.size() < 2) {
            out.push_back("leader " + std::to_string(i) + " has fewer than two points");
            continue;
        }
        for (std::size_t j = i + 1; j < g.leaders.size(); ++j)
            for (const auto& [a, b] : segs(l))
                for (const auto& [c, d] : segs(g.leaders[j]))
                    if (proper_cross(a, b, c, d)) out.push_back("leaders " + std::to_string(i) + " and " + std::to_string(j) + " cross");
        for (const auto& [a, b] : segs(l)) {
            for (const Rect& r : g.labels)
                if (enters(a, b, r)) {
                    out.push_back("leader " + std::to_string(i) + " crosses a label");
                    std::fprintf(stderr, "  (leader %zu from (%.0f, %.0f) to (%.0f, %.0f) crosses the label at (%.0f, %.0f) %.0f x %.0f)\n", i,
                                 a.x, a.y, b.x, b.y, r.x, r.y, r.w, r.h);
                }
            // A mark the leader starts in is one its own mark overlaps (point 4 inside pixel p's
            // cell): it has to leave it. Its own mark it starts outside of.
            for (const Rect& r : g.marks) {
                const bool starts_in = l.front().x > r.x && l.front().x < r.right() && l.front().y > r.y && l.front().y < r.bottom();
                if (!starts_in && enters(a, b, r)) out.push_back("leader " + std::to_string(i) + " covers a mark (its own or another)");
            }
            for (const Rect& r : g.callouts)
                if (enters(a, b, r)) out.push_back("leader " + std::to_string(i) + " runs through a callout box");
        }
        // It ends on the left edge of a callout box and starts next to a mark.
        const Point end = l.back(), start = l.front();
        const bool on_box = std::any_of(g.callouts.begin(), g.callouts.end(), [&](const Rect& r) {
            return std::fabs(end.x - r.x) < 0.01 && end.y > r.y && end.y < r.bottom();
        });
        if (!on_box) out.push_back("leader " + std::to_string(i) + " does not end on a callout box");
        // Its own mark: one it starts just outside of (within 12 units), never inside.
        const bool near_mark = std::any_of(g.marks.begin(), g.marks.end(), [&](const Rect& r) {
            const bool in = start.x > r.x && start.x < r.right() && start.y > r.y && start.y < r.bottom();
            return !in && start.x >= r.x - 12 && start.x <= r.right() + 12 && start.y >= r.y - 12 && start.y <= r.bottom() + 12;
        });
        if (!near_mark) out.push_back("leader " + std::to_string(i) + " does not start at the outline of a mark");
    }
    if (g.leaders.size() != g.callouts.size())
        out.push_back(std::to_string(g.leaders.size()) + " leaders for " + std::to_string(g.callouts.size()) + " callouts");
    return out;
}

std::vector<figure::Item> record_stage(const Lesson& lesson, std::size_t step, const StepRender& r, Language lang,
                                       const fig::FigureSize& size) {
    fig::FigureInput in;
    in.lesson = &lesson;
    in.step = step;
    in.render = &r;
    in.lang = lang;
    in.title = lesson.steps[step].title.in(lang);
    Result<std::vector<figure::Item>> items =
        figure::record_figure(size, [&](fig::Canvas& c) { return fig::draw_figure(c, FigureKind::stage, in, size); });
    EXPECT_TRUE(items.ok()) << lesson.file << " step " << step + 1;
    return items.ok() ? *items : std::vector<figure::Item>{};
}

}  // namespace

// The checker itself: a leader drawn through a label, across another leader and over its own
// pixel is caught (so the next test cannot pass by finding nothing).
TEST(FigureLeaders, TheCheckCatchesEachFault) {
    StageGeometry g;
    g.callouts = {Rect{100, 0, 50, 20}, Rect{100, 30, 50, 20}};
    g.marks = {Rect{0, 5, 10, 10}, Rect{0, 35, 10, 10}};
    g.leaders = {{Point{12, 10}, Point{100, 40}}, {Point{12, 40}, Point{100, 10}}};  // crossing
    std::vector<std::string> f = leader_faults(g);
    EXPECT_NE(std::find(f.begin(), f.end(), "leaders 0 and 1 cross"), f.end());
    g.leaders = {{Point{5, 10}, Point{100, 10}}, {Point{12, 40}, Point{100, 40}}};  // starts inside its mark
    f = leader_faults(g);
    EXPECT_NE(std::find(f.begin(), f.end(), "leader 0 does not start at the outline of a mark"), f.end());
    g.leaders = {{Point{12, 10}, Point{100, 10}}, {Point{12, 40}, Point{50, 40}, Point{5, 40}, Point{100, 40}}};  // back over its own mark
    f = leader_faults(g);
    EXPECT_NE(std::find(f.begin(), f.end(), "leader 1 covers a mark (its own or another)"), f.end());
    g.leaders = {{Point{12, 10}, Point{100, 10}}, {Point{12, 40}, Point{100, 40}}};
    g.labels = {Rect{40, 35, 10, 10}};
    f = leader_faults(g);
    EXPECT_NE(std::find(f.begin(), f.end(), "leader 1 crosses a label"), f.end());
    g.labels.clear();
    g.leaders = {{Point{12, 10}, Point{100, 10}}, {Point{12, 40}, Point{100, 40}}};
    EXPECT_TRUE(leader_faults(g).empty());
}

// Every stage figure of every lesson step, both languages, slide and handout column: no leader
// crosses another leader, a label (1 2 3 4 5 p, the normals' names), a mark or a callout box, none
// covers the mark it points at, and each runs from next to a mark to its callout box.
TEST(FigureLeaders, NoLeaderCrossesAnotherALabelOrItsPixel) {
    std::size_t figures = 0, leaders = 0;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kLessons))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        const Result<Lesson> lesson = load_lesson(file);
        ASSERT_TRUE(lesson.ok()) << file;
        for (std::size_t s = 0; s < lesson->steps.size(); ++s) {
            const std::vector<FigureKind> kinds = fig::step_figures(lesson->steps[s]);
            if (std::find(kinds.begin(), kinds.end(), FigureKind::stage) == kinds.end()) continue;
            const Result<StepRender> r = render_step(*lesson, s);
            ASSERT_TRUE(r.ok()) << file << " step " << s + 1;
            for (Language lang : {Language::pt, Language::en})
                for (const char* size : {"16:9", "column"}) {
                    const StageGeometry g = stage_geometry(record_stage(*lesson, s, *r, lang, *fig::parse_figure_size(size)));
                    ++figures;
                    leaders += g.leaders.size();
                    for (const std::string& fault : leader_faults(g))
                        ADD_FAILURE() << file.filename() << " step " << s + 1 << " " << (lang == Language::pt ? "pt " : "en ") << size
                                      << ": " << fault;
                }
        }
    }
    EXPECT_GE(figures, 4u * 60u);
    EXPECT_GE(leaders, 4u * 200u);
}

// ---- The profile's derivative is the interpolation's slope, not the 8-bit rounding's ------------

namespace {

std::vector<figure::Item> record_kind(const std::string& lesson_file, std::size_t step, FigureKind kind, Language lang = Language::en) {
    const Result<Lesson> lesson = load_lesson(lesson_file);
    EXPECT_TRUE(lesson.ok()) << lesson_file;
    if (!lesson.ok()) return {};
    const Result<StepRender> r = render_step(*lesson, step);
    EXPECT_TRUE(r.ok());
    if (!r.ok()) return {};
    fig::FigureInput in;
    in.lesson = &*lesson;
    in.step = step;
    in.render = &*r;
    in.lang = lang;
    const fig::FigureSize size = *fig::parse_figure_size("16:9");
    Result<std::vector<figure::Item>> items = figure::record_figure(size, [&](fig::Canvas& c) { return fig::draw_figure(c, kind, in, size); });
    EXPECT_TRUE(items.ok());
    return items.ok() ? *items : std::vector<figure::Item>{};
}

// The solid curves of a group, as one list of points per polyline.
std::vector<std::vector<Point>> curves_in(const std::vector<figure::Item>& items, const std::string& group) {
    std::vector<std::vector<Point>> out;
    for (const figure::Item& it : items)
        if (it.group == group && it.kind == figure::Item::Kind::polyline && !it.dashed) out.push_back(it.points);
    return out;
}

}  // namespace

// The deck's triangle on scanline 4 under Gouraud is one linear function of x: its derivative
// is one constant, a horizontal line (8-bit values would make it alternate between two levels).
TEST(FigureProfile, DerivativeOfOneTriangleIsConstant) {
    const Result<Scene> scene = load_scene(kTriangle);
    ASSERT_TRUE(scene.ok());
    Focus f;
    f.kind = FocusKind::scanline;
    f.y = 4;
    const Lesson lesson = fig::single_step_lesson(*scene, f, Method::gouraud);
    const Result<StepRender> r = render_step(lesson, 0);
    ASSERT_TRUE(r.ok());
    fig::FigureInput in;
    in.lesson = &lesson;
    in.render = &*r;
    const fig::FigureSize size = *fig::parse_figure_size("16:9");
    const Result<std::vector<figure::Item>> items =
        figure::record_figure(size, [&](fig::Canvas& c) { return fig::draw_figure(c, FigureKind::profile, in, size); });
    ASSERT_TRUE(items.ok());
    const auto der = curves_in(*items, "derivative");
    ASSERT_EQ(der.size(), 1u);
    ASSERT_GE(der[0].size(), 4u);  // the row's covered pixels 5..10: 5 differences
    // (0.01 units: the core's float32 arithmetic; one 8-bit step would move a point by ~100 units.)
    for (const Point& p : der[0]) EXPECT_NEAR(p.y, der[0][0].y, 0.01);
    // And the intensity itself a straight line.
    const auto in_curve = curves_in(*items, "intensity");
    ASSERT_EQ(in_curve.size(), 1u);
    const auto& c = in_curve[0];
    const double slope = (c.back().y - c.front().y) / (c.back().x - c.front().x);
    for (const Point& p : c) EXPECT_NEAR(p.y, c.front().y + slope * (p.x - c.front().x), 0.01);
}

// Lesson 08 step 2 (the sphere under Gouraud, 220 pixels): the derivative is piecewise constant,
// changing only at the polygon edges the figure marks, not at nearly every pixel as the rounding
// to 8 bits makes it.
TEST(FigureProfile, DerivativeChangesOnlyAtEdges) {
    const std::vector<figure::Item> items = record_kind(kLessons + "/08-mach-bands.json", 1, FigureKind::profile);
    const auto der = curves_in(items, "derivative");
    ASSERT_EQ(der.size(), 1u);
    std::vector<double> edges;
    for (const figure::Item& it : items)
        if (it.group == "edge") edges.push_back(it.points[0].x);
    ASSERT_GE(edges.size(), 2u * 2u);  // (one line on each plot per edge)
    ASSERT_GE(der[0].size(), 200u);
    const double sample = der[0][1].x - der[0][0].x;
    std::size_t changes = 0;
    for (std::size_t i = 1; i < der[0].size(); ++i) {
        if (std::fabs(der[0][i].y - der[0][i - 1].y) <= 0.5) continue;
        ++changes;
        // Within the changeover after an edge line: two samples (three where two edges one pixel
        // apart are drawn as one line).
        const double at = der[0][i].x;
        const bool near_edge = std::any_of(edges.begin(), edges.end(), [&](double e) { return at >= e - 0.5 * sample && at <= e + 2.5 * sample; });
        EXPECT_TRUE(near_edge) << "the derivative changes at x = " << at << " (figure units), away from every edge";
    }
    EXPECT_GE(changes, 3u);
}

// ---- Counted words agree with their number --------------------------------------------------------

TEST(FigureWords, ACountOfOneTakesTheSingular) {
    // The deck's triangle is one polygon; the low sphere many.
    const Result<Scene> sphere = load_scene(kLessons + "/scenes/low-sphere.json");
    ASSERT_TRUE(sphere.ok());
    const std::string many = std::to_string(sphere->mesh.polygons.size());
    struct Case {
        std::string scene, lang, says, never;
    };
    const Case cases[] = {
        {kTriangle, "pt", "(a) wireframe: as arestas de 1 polígono", "polígonos"},
        {kTriangle, "en", "(a) wireframe: the edges of 1 polygon", "polygons"},
        {kLessons + "/scenes/low-sphere.json", "pt", "(a) wireframe: as arestas dos " + many + " polígonos", "1 polígono"},
        {kLessons + "/scenes/low-sphere.json", "en", "(a) wireframe: the edges of the " + many + " polygons", "1 polygon"},
    };
    for (const Case& c : cases) {
        const fs::path svg = temp_dir("wire-" + c.lang + "-" + fs::path(c.scene).stem().string() + ".svg");
        const Out r = cli("figure " + c.scene + " --kind wireframe --lang " + c.lang + " -o " + svg.string());
        ASSERT_EQ(r.code, 0) << r.err;
        const std::string text = joined(svg_texts(slurp(svg)));
        EXPECT_NE(text.find(c.says), std::string::npos) << text;
        EXPECT_EQ(text.find(c.never), std::string::npos) << text;
    }
    // Every counting word has both forms in both languages, and they differ.
    std::size_t counting = 0;
    for (int i = 0; i < int(fig::W::count); ++i) {
        const auto id = fig::W(i);
        if (!fig::counts(id)) continue;
        ++counting;
        for (Language lang : {Language::pt, Language::en}) {
            EXPECT_STRNE(fig::word(lang, id, 1), fig::word(lang, id, 2));
            EXPECT_STREQ(fig::word(lang, id, 0), fig::word(lang, id, 2));  // "0 polígonos", "0 polygons"
            EXPECT_STREQ(fig::word(lang, id, 2), fig::word(lang, id));
        }
    }
    EXPECT_EQ(counting, 6u);  // wireframe (two), the staircase's steps, the compared pixels, a map's covered and saturated pixels
    EXPECT_STREQ(fig::word(Language::pt, fig::W::compare_stats, 1),
                 "{} contra {}: {} pixel comparado, {} % igual; erro máximo {}/255, médio {}/255");
    EXPECT_STREQ(fig::word(Language::en, fig::W::staircase_title, 1), "Mach bands: a staircase of {} step");
}

// Ask before tell on paper: an exercise's figure (the handout's, the Moodle bank's) is the step's
// stage figure at the exercise's variant with its Concealment; no text in it may hold the answer
// (within its tolerance), while the inputs the student needs stay. Every exercise of every
// lesson at seeds 0 and 7, in both languages.

TEST(ExerciseFigures, NoExercisesFigureShowsItsAnswer) {
    std::size_t figures = 0, hidden_marks = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(kLessons)) {
        if (e.path().extension() != ".json") continue;
        const Result<Lesson> lesson = load_lesson(e.path());
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        for (std::size_t k = 0; k < lesson->steps.size(); ++k) {
            if (!lesson->steps[k].exercise || lesson->steps[k].exercise->answer == "choice") continue;
            for (const std::uint64_t seed : {std::uint64_t(0), std::uint64_t(7)}) {
                for (const Language lang : {Language::pt, Language::en}) {
                    Result<ExerciseInstance> ex = make_exercise(*lesson, k, seed, lang);
                    ASSERT_TRUE(ex.ok()) << ex.error().message();
                    Lesson at_variant = *lesson;
                    at_variant.steps[k].show = ex->focus;
                    const Result<StepRender> r = render_step(at_variant, k);
                    ASSERT_TRUE(r.ok()) << r.error().message();
                    fig::FigureInput in;
                    in.lesson = &at_variant;
                    in.step = k;
                    in.render = &*r;
                    in.lang = lang;
                    in.hidden = &ex->concealment;
                    const fig::FigureSize size = *fig::parse_figure_size("16:9");
                    Result<std::vector<figure::Item>> items =
                        figure::record_figure(size, [&](fig::Canvas& c) { return fig::draw_figure(c, FigureKind::stage, in, size); });
                    ASSERT_TRUE(items.ok()) << items.error().message();
                    ++figures;
                    const std::string where = e.path().filename().string() + " step " + std::to_string(k + 1) + " " + ex->answer + " seed " +
                                              std::to_string(seed);
                    for (const figure::Item& it : *items) {
                        if (it.kind != figure::Item::Kind::text) continue;
                        if (it.text.find('?') != std::string::npos) ++hidden_marks;
                        if (ex->integer) continue;  // whole numbers: pixel coordinates are everywhere
                        for (const double v : testing_text::numbers_in(it.text, lang, testing_text::Numbers::with_decimals))
                            EXPECT_GT(std::fabs(v - ex->expected), ex->tolerance + 1e-9) << where << ": \"" << it.text << "\"";
                    }
                }
            }
        }
    }
    EXPECT_GE(figures, 4u * 30u);
    EXPECT_GT(hidden_marks, 0u) << "the figures hide something";
}

// ---- The deck's notation and the whole working ---------------------------------------------------

namespace {

// Every <text> element: its baseline y, its font size and its content.
struct SvgText {
    double x = 0, y = 0, size = 0;
    std::string text;
};
std::vector<SvgText> svg_text_items(const std::string& svg) {
    std::vector<SvgText> out;
    static const std::regex text(R"re(<text x="([-0-9.]+)" y="([-0-9.]+)"[^>]* font-size="([0-9.]+)"[^>]*>([^<]*)</text>)re");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it)
        out.push_back(SvgText{std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), unescape((*it)[4])});
    return out;
}

// The index of the first element whose text is `s` followed directly by one whose text is `next`
// (a run and its superscript or subscript), or npos.
std::size_t run_pair(const std::vector<SvgText>& t, const std::string& s, const std::string& next) {
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
        if (t[i].text.size() >= s.size() && t[i].text.compare(t[i].text.size() - s.size(), s.size(), s) == 0 && t[i + 1].text == next)
            return i;
    return std::string::npos;
}

// A number as a figure prints it: the deck's format with the minus sign U+2212.
std::string fig_num(double v, Language lang) {
    std::string s = fmt(v, lang);
    if (s[0] == '-') s = "−" + s.substr(1);
    return s;
}
std::string fig_vec(const nlohmann::json& v, Language lang) {
    const char* sep = lang == Language::pt ? "; " : ", ";
    return "(" + fig_num(v[0].get<double>(), lang) + sep + fig_num(v[1].get<double>(), lang) + sep + fig_num(v[2].get<double>(), lang) + ")";
}

std::string figure_svg(const std::string& name, const std::string& args) {
    const fs::path svg = temp_dir(name + ".svg");
    const Out r = cli("figure " + args + " -o " + svg.string());
    EXPECT_EQ(r.code, 0) << r.err;
    return slurp(svg);
}

}  // namespace

TEST(FigureNotation, DotsSuperscriptsSubscriptsAndTheMinusSign) {
    const nlohmann::json tr = trace("--method phong --pixel 8,4");
    const auto& px = tr["pixels"][0];
    const auto& l0 = px["lighting"]["lights"][0];
    const std::vector<SvgText> t = svg_text_items(figure_svg("notation-vectors", kTriangle + " --kind vectors --pixel 8,4 --method phong --lang en"));
    const std::string all = joined([&] {
        std::vector<std::string> v;
        for (const SvgText& s : t) v.push_back(s.text);
        return v;
    }());
    EXPECT_NE(all.find("N·L = " + fig_num(l0["N.L"].get<double>(), Language::en) + "   N·H = " + fig_num(l0["N.H"].get<double>(), Language::en)),
              std::string::npos) << all;
    EXPECT_EQ(all.find("N.L"), std::string::npos) << all;
    EXPECT_EQ(all.find("^"), std::string::npos) << all;
    // (N·H)^ns: "ns" a text of its own, smaller and raised above the line of "(N·H)".
    const std::size_t sup = run_pair(t, "(N·H)", "ns");
    ASSERT_NE(sup, std::string::npos) << all;
    EXPECT_LT(t[sup + 1].size, t[sup].size);
    EXPECT_LT(t[sup + 1].y, t[sup].y - 0.3 * t[sup].size);
    EXPECT_EQ(t[sup + 2].text, " = " + fig_num(l0["N.H^ns"].get<double>(), Language::en) + "   ns = 20") << all;
    // I_l: "l" lowered below the line of "I".
    const std::size_t sub = run_pair(t, "I", "l");
    ASSERT_NE(sub, std::string::npos) << all;
    EXPECT_GT(t[sub + 1].y, t[sub].y + 0.1 * t[sub].size);
    // The normal's negative component with a true minus sign; no hyphen before a digit anywhere.
    EXPECT_NE(all.find("N = " + fig_vec(px["Np"], Language::en)), std::string::npos) << all;
    EXPECT_NE(all.find("−"), std::string::npos) << all;
    EXPECT_FALSE(std::regex_search(all, std::regex("(^|[^A-Za-z0-9])-[0-9]"))) << all;
    // The saturated sum written out: the sum, then what [0, 1] keeps.
    const auto rgb_fig = [](const nlohmann::json& v) {
        return "(" + fmt(v[0].get<double>(), Language::en) + ", " + fmt(v[1].get<double>(), Language::en) + ", " +
               fmt(v[2].get<double>(), Language::en) + ")";
    };
    ASSERT_GT(px["lighting"]["Iraw"][0].get<double>(), 1.0);  // the deck's pixel (8, 4) saturates in red under Phong
    EXPECT_NE(all.find("sum I = " + rgb_fig(px["lighting"]["Iraw"]) + " → " + rgb_fig(px["lighting"]["I"])), std::string::npos) << all;
}

TEST(FigureNotation, TheWholeWorkingOfTheStageFigure) {
    // Phong: the interpolated normal N'p and the renormalized Np have their own names.
    const nlohmann::json ph = trace("--method phong --pixel 8,4");
    const std::string phong = joined(svg_texts(figure_svg("working-phong", kTriangle + " --kind stage --pixel 8,4 --method phong --lang en")));
    EXPECT_NE(phong.find("N'p = w4·N4 + w5·N5 = "), std::string::npos) << phong;
    EXPECT_NE(phong.find("Np = N'p/|N'p| = " + fig_vec(ph["pixels"][0]["Np"], Language::en)), std::string::npos) << phong;
    EXPECT_EQ(phong.find("Np = w4"), std::string::npos) << phong;
    EXPECT_NE(phong.find("→"), std::string::npos) << phong;  // its red channel saturates
    // Gouraud at p: the pixel's centre, xp = x + 0.5.
    const nlohmann::json g = trace("--method gouraud --pixel 8,4");
    for (Language lang : {Language::pt, Language::en}) {
        const char* l = lang == Language::pt ? "pt" : "en";
        const std::string s = joined(svg_texts(figure_svg(std::string("working-xp-") + l, kTriangle + " --kind stage --pixel 8,4 --method gouraud --lang " + l)));
        const std::string want = lang == Language::pt ? "xp = x + 0,5 = " + fmt(g["pixels"][0]["xp"].get<double>(), lang) + " (o centro do pixel)"
                                                      : "xp = x + 0.5 = " + fmt(g["pixels"][0]["xp"].get<double>(), lang) + " (the pixel's centre)";
        EXPECT_NE(s.find(want), std::string::npos) << want << " in\n" << s;
    }
    // Gouraud's scanline: I4's weight from y1, y2 and y4, so the formula can be checked.
    const nlohmann::json sl = trace("--method gouraud --scanline 4");
    const auto& line = sl["scanlines"][0];
    const auto& verts = sl["polygons"][0]["vertices"];
    auto y_of = [&](int label) {
        for (const auto& v : verts)
            if (v["label"].get<int>() == label) return v["y"].get<double>();
        return -1.0;
    };
    const int top = line["top4"].get<int>(), bottom = line["bottom4"].get<int>();
    const std::string t = std::to_string(top), b = std::to_string(bottom);
    const std::string want = "w" + t + " = (y4 − y" + b + ")/(y" + t + " − y" + b + ") = (" + fmt(line["y4"].get<double>(), Language::en) + " − " +
                             fmt(y_of(bottom), Language::en) + ")/(" + fmt(y_of(top), Language::en) + " − " + fmt(y_of(bottom), Language::en) +
                             ") = " + fmt(line["s4_top"].get<double>(), Language::en);
    const std::string s = joined(svg_texts(figure_svg("working-y4", kTriangle + " --kind stage --scanline 4 --method gouraud --lang en")));
    EXPECT_NE(s.find(want), std::string::npos) << want << " in\n" << s;
    EXPECT_NEAR(line["s4_top"].get<double>(), (line["y4"].get<double>() - y_of(bottom)) / (y_of(top) - y_of(bottom)), 1e-5);
}

TEST(FigureCompare, TheTilesAreWhatTheStepCompares) {
    // Lesson 01 step 6: Phong's (R·V)^ns beside Phong with OpenGL's (N·H)^ns, the latter's tile
    // saying what it is; no OpenGL image (no OpenGL equation has (R·V)^ns), and no tile promised.
    auto step_texts = [](const std::string& lesson, std::size_t step, Language lang) {
        std::vector<std::string> out;
        for (const figure::Item& it : record_kind(kLessons + "/" + lesson, step, FigureKind::compare, lang))
            if (it.kind == figure::Item::Kind::text) out.push_back(it.text);
        return joined(out);
    };
    const std::string l01 = step_texts("01-illumination.json", 5, Language::en);
    EXPECT_NE(l01.find("Phong, (R·V)\nns\n"), std::string::npos) << l01;
    EXPECT_NE(l01.find("Phong, (N·H)\nns\n"), std::string::npos) << l01;
    EXPECT_NE(l01.find("OpenGL's model evaluated per pixel, infinite viewer"), std::string::npos) << l01;
    EXPECT_EQ(l01.find("fixed function"), std::string::npos) << l01;
    EXPECT_EQ(l01.find("amplified"), std::string::npos) << l01;
    const std::string l01pt = step_texts("01-illumination.json", 5, Language::pt);
    EXPECT_NE(l01pt.find("modelo do OpenGL avaliado por pixel, observador infinito"), std::string::npos) << l01pt;
    EXPECT_EQ(l01pt.find("função fixa"), std::string::npos) << l01pt;
}

TEST(FigureCompare, EachTileItsOwnLightingNoInternalNamesAndGroupedCounts) {
    // Lesson 10 step 3: Phong under the lecture's shader (local viewer) beside Gouraud under OpenGL's
    // fixed function (infinite viewer), as the step's compare side says; OpenGL named in the deck's words.
    for (Language lang : {Language::pt, Language::en}) {
        const char* l = lang == Language::pt ? "pt" : "en";
        const fs::path out = temp_dir(std::string("cmp10-") + l);
        const Out r = cli("export " + kLessons + "/10-gaussian-resolution.json --step 3 --kind compare --format svg --lang " + l +
                          " --no-deck-figures --out " + out.string());
        ASSERT_EQ(r.code, 0) << r.err;
        const std::string s = joined(svg_texts(slurp(out / "10-gaussian-resolution" / "step-03-compare.svg")));
        const bool pt = lang == Language::pt;
        EXPECT_NE(s.find(pt ? "shader GLSL da aula, observador local" : "the lecture's GLSL shader, local viewer"), std::string::npos) << s;
        EXPECT_NE(s.find(pt ? "função fixa do OpenGL, observador infinito" : "OpenGL fixed function, infinite viewer"), std::string::npos) << s;
        // OpenGL's tile: its title (wrapped in its column or not), then its viewer.
        std::string flat = s;
        std::replace(flat.begin(), flat.end(), '\n', ' ');
        EXPECT_NE(flat.find(pt ? " OpenGL, shader GLSL da aula observador local " : " OpenGL, the lecture's GLSL shader local viewer "), std::string::npos) << s;
        for (const char* internal : {"gl-", "núcleo", "(core)", "polígono 0", "polygon 0"}) EXPECT_EQ(s.find(internal), std::string::npos) << internal << "\n" << s;
        // The count with its thousands grouped: 142.940 (pt), 142,940 (en).
        EXPECT_TRUE(std::regex_search(s, std::regex(pt ? "Phong contra OpenGL, shader GLSL da aula: [0-9]{1,3}(\\.[0-9]{3})+ pixels comparados"
                                                       : "Phong against OpenGL, the lecture's GLSL shader: [0-9]{1,3}(,[0-9]{3})+ pixels compared")))
            << s;
    }
}

TEST(FigureCompare, MethodsOptionPicksTheTilesWithOrWithoutOpenGL) {
    const std::string gauss = kLessons + "/scenes/deck-gaussian-40.json";
    const std::string three = "\n" + joined(svg_texts(figure_svg("methods-3", gauss + " --kind compare --methods flat,gouraud,phong --lang en")));
    for (const char* title : {"\nflat\n", "\nGouraud\n", "\nPhong\n"}) EXPECT_NE(three.find(title), std::string::npos) << title << three;
    EXPECT_EQ(three.find("OpenGL,"), std::string::npos) << three;
    EXPECT_EQ(three.find("amplified"), std::string::npos) << three;
    const std::string gl = "\n" + joined(svg_texts(figure_svg("methods-gl", gauss + " --kind compare --method gouraud --methods gouraud,opengl --lang en")));
    EXPECT_NE(gl.find("\nGouraud\n"), std::string::npos) << gl;
    EXPECT_EQ(gl.find("\nflat\n"), std::string::npos) << gl;
    EXPECT_NE(gl.find("\nOpenGL, GL_SMOOTH\n"), std::string::npos) << gl;
    EXPECT_NE(gl.find("|Gouraud − OpenGL|, amplified"), std::string::npos) << gl;
    // Phong's tile under the scene's fixed-function lighting says how it was lit.
    const std::string phong = joined(svg_texts(figure_svg("methods-phong", gauss + " --kind compare --methods phong --lang pt")));
    EXPECT_NE(phong.find("modelo do OpenGL avaliado por pixel"), std::string::npos) << phong;
    EXPECT_EQ(phong.find("função fixa do OpenGL, "), std::string::npos) << phong;
    // Bad lists: one line, exit 2, nothing written.
    for (const char* bad : {"--kind compare --methods flat,blinn", "--kind compare --methods opengl", "--kind stage --methods flat"}) {
        const fs::path out = temp_dir("methods-bad.svg");
        const Out r = cli("figure " + gauss + " " + bad + " -o " + out.string());
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find("--methods"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out)) << bad;
    }
}

TEST(FigureNotation, CountsAndMinusSignsAsTheLanguageWritesThem) {
    EXPECT_EQ(fig::count_text(34992, Language::pt), "34.992");
    EXPECT_EQ(fig::count_text(34992, Language::en), "34,992");
    EXPECT_EQ(fig::count_text(999, Language::pt), "999");
    EXPECT_EQ(fig::count_text(1234567, Language::en), "1,234,567");
    EXPECT_EQ(fig::true_minus("(-0,447; 0,2; -1)"), "(−0,447; 0,2; −1)");
    EXPECT_EQ(fig::true_minus("deck-gaussian-40, 1e-5, x-1"), "deck-gaussian-40, 1e-5, x-1");
    const std::vector<fig::TextRun> runs = fig::text_runs("(N·H)^ns + I_[l] GL_FLAT");
    ASSERT_EQ(runs.size(), 5u);
    EXPECT_EQ(runs[0].text, "(N·H)");
    EXPECT_EQ(runs[1].text, "ns");
    EXPECT_EQ(runs[1].shift, 1);
    EXPECT_EQ(runs[2].text, " + I");
    EXPECT_EQ(runs[3].text, "l");
    EXPECT_EQ(runs[3].shift, -1);
    EXPECT_EQ(runs[4].text, " GL_FLAT");  // an underscore not before "[" is itself
}

TEST(FigureCompare, TheSummarySaysWhichTilesThereAre) {
    auto summary = [](const std::string& lesson_file, std::size_t step, Language lang, bool reference) {
        const Result<Lesson> lesson = load_lesson(kLessons + "/" + lesson_file);
        EXPECT_TRUE(lesson.ok());
        const Result<StepRender> r = render_step(*lesson, step);
        EXPECT_TRUE(r.ok());
        fig::FigureInput in;
        in.lesson = &*lesson;
        in.step = step;
        in.render = &*r;
        in.lang = lang;
        if (reference) in.reference = [](const Scene&) { return std::optional<fig::Reference>(); };
        return fig::compare_summary(in);
    };
    EXPECT_EQ(summary("10-gaussian-resolution.json", 2, Language::en, true),
              "Phong (the lecture's GLSL shader, local viewer) and Gouraud (OpenGL fixed function, infinite viewer) side by side; "
              "the image of OpenGL, the lecture's GLSL shader and the difference from Phong amplified.");
    EXPECT_EQ(summary("10-gaussian-resolution.json", 2, Language::pt, false),
              "Phong (shader GLSL da aula, observador local) e Gouraud (função fixa do OpenGL, observador infinito) lado a lado.");
    // Lesson 01 step 6: no OpenGL equation has (R·V)^ns, so no OpenGL image is promised.
    EXPECT_EQ(summary("01-illumination.json", 5, Language::en, true),
              "Phong, (R·V)^ns (Phong's original specular, (R·V)^ns, infinite viewer) and Phong, (N·H)^ns (OpenGL's model evaluated "
              "per pixel, infinite viewer) side by side.");
}
