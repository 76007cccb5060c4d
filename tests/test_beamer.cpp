// `shadestep export --beamer`: decks that Debian's pdflatex compiles as written (no overfull box,
// no missing file, from another folder), LaTeX's specials as text, frames to \input, exports that
// add to a folder instead of erasing it, --step/--kind/--no-title/--no-caption, and the size
// presets' smallest text in points.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <algorithm>
#include <regex>
#include <string>

namespace fs = std::filesystem;

namespace {

using cli_runner::slurp;
using Out = cli_runner::Run;

const cli_runner::Scratch kScratch("beamer");
const std::string kLessons = SHADESTEP_LESSONS;

Out shadestep(const std::vector<std::string>& args) { return cli_runner::run_cli(args, kScratch.root()); }

// pdflatex on `tex` (an absolute path) with its output in `build` (another folder than the tex's):
// its exit code and log. pdflatex missing is a failure: the test command installs it.
struct Latex {
    int code = -1;
    std::string log;
};
Latex pdflatex(const fs::path& tex, const fs::path& build) {
    fs::create_directories(build);
    const Out r = cli_runner::run_installed(
        "pdflatex", {"-interaction=nonstopmode", "-halt-on-error", "-output-directory=" + build.string(), tex.string()}, kScratch.root());
    EXPECT_NE(r.code, 127) << "pdflatex is not installed (scripts/run test installs texlive-latex-base, -recommended, "
                              "texlive-pictures and lmodern)";
    return Latex{r.code, slurp(build / (tex.stem().string() + ".log"))};
}

// The log holds no error, no overfull or underfull box, no missing file or character.
void expect_clean_log(const Latex& l, const std::string& what) {
    EXPECT_EQ(l.code, 0) << what << ":\n" << l.log.substr(l.log.size() > 3000 ? l.log.size() - 3000 : 0);
    for (const char* bad : {"Overfull", "Underfull", "not found", "Missing character", "! ", "Undefined control sequence", "LaTeX Warning"})
        EXPECT_EQ(l.log.find(bad), std::string::npos) << what << ": the log says " << bad << ":\n"
                                                      << l.log.substr(l.log.find(bad) == std::string::npos ? 0 : l.log.find(bad), 600);
}

std::string pdf_text(const fs::path& pdf) {
    const Out r = cli_runner::run_installed("pdftotext", {"-layout", pdf.string(), "-"}, kScratch.root());
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out;
}
int pdf_pages(const fs::path& pdf) {
    const Out r = cli_runner::run_installed("pdfinfo", {pdf.string()}, kScratch.root());
    std::smatch m;
    return std::regex_search(r.out, m, std::regex(R"(Pages:\s+([0-9]+))")) ? std::stoi(m[1]) : -1;
}
std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST(BeamerDeck, ThreeLessonsCompileWithPdflatexFromAnotherFolder) {
    const fs::path out = kScratch.fresh_dir("three");
    const Out r = shadestep({"export", kLessons + "/06-gouraud-scanline.json", kLessons + "/09-phong.json",
                             kLessons + "/02-flat-shading.json", "--lang", "pt", "--beamer", "--format", "pdf",
                             "--no-deck-figures", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const fs::path deck = fs::absolute(out / "slides-pt.tex");
    const std::string tex = slurp(deck);
    // One frame per step (06: 5, 09 and 02: their steps), each titled with its step's title.
    int steps = 0;
    for (const char* l : {"06-gouraud-scanline.json", "09-phong.json", "02-flat-shading.json"})
        steps += int(nlohmann::json::parse(slurp(fs::path(kLessons) / l))["steps"].size());
    EXPECT_EQ(int(count(tex, "\\begin{frame}{")), steps);
    EXPECT_NE(tex.find("\\begin{frame}{A fórmula de Ip}"), std::string::npos) << tex.substr(0, 3000);
    EXPECT_EQ(count(tex, "keepaspectratio]"), count(tex, "\\begin{frame}"));
    EXPECT_NE(tex.find("height=\\shadestepfigureheight,width=\\linewidth,keepaspectratio"), std::string::npos);
    const Latex l = pdflatex(deck, kScratch.fresh_dir("three-build"));
    expect_clean_log(l, "slides-pt.tex");
    EXPECT_EQ(pdf_pages(kScratch.root() / "three-build" / "slides-pt.pdf"), steps);
    // The figures at their printed size: the slide preset's page (189 pt high) fits the frame's
    // 0.75\textheight (189.06 pt), so none is scaled below its stated smallest text.
    EXPECT_LE(189.0, 0.75 * 252.0748);
}

TEST(BeamerDeck, FramesOnlyGoIntoALecturersOwnDeck) {
    const fs::path out = kScratch.fresh_dir("frames");
    const Out r = shadestep({"export", kLessons + "/06-gouraud-scanline.json", "--lang", "en", "--beamer", "--frames",
                             "--format", "pdf", "--no-deck-figures", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(fs::exists(out / "slides-en.tex"));
    const std::string frames = slurp(out / "frames-en.tex");
    EXPECT_EQ(frames.find("\\documentclass"), std::string::npos);
    EXPECT_EQ(frames.find("\\begin{document}"), std::string::npos);
    EXPECT_EQ(count(frames, "\\begin{frame}{"), 5u);
    // A lecturer's deck in another folder, with its own \graphicspath, \input-ing the frames.
    const fs::path mine = kScratch.fresh_dir("frames-mine") / "lecture.tex";
    cli_runner::write_file(mine, "\\documentclass[aspectratio=169]{beamer}\n\\usepackage[T1]{fontenc}\n\\usepackage{lmodern}\n"
                                 "\\usepackage{graphicx}\n\\graphicspath{{figs/}}\n\\begin{document}\n"
                                 "\\begin{frame}{My own}Hello\\end{frame}\n\\input{" +
                                     fs::absolute(out / "frames-en.tex").string() + "}\n\\end{document}\n");
    const Latex l = pdflatex(fs::absolute(mine), kScratch.fresh_dir("frames-build"));
    expect_clean_log(l, "lecture.tex");
    EXPECT_EQ(pdf_pages(kScratch.root() / "frames-build" / "lecture.pdf"), 6);
    // --frames alone is refused.
    const Out bad = shadestep({"export", kLessons + "/06-gouraud-scanline.json", "--frames", "--out", out.string()});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--beamer"), std::string::npos) << bad.err;
}

TEST(BeamerDeck, LatexSpecialsInTitlesAndTextsCompileAndShowAsText) {
    const std::string specials = "# $ % & _ { } ~ ^ \\", written = "# $ % & _ {{ }} ~ ^ \\";
    const fs::path dir = kScratch.fresh_dir("specials");
    fs::copy(fs::path(kLessons) / "scenes", dir / "scenes", fs::copy_options::recursive);
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(slurp(fs::path(kLessons) / "06-gouraud-scanline.json"));
    for (const char* l : {"pt", "en"}) {
        j["title"][l] = "Aula " + written + " \\input{{/etc/hostname}}";  // a title's braces pair up ({{ }}), printed as written
        for (auto& step : j["steps"]) step["title"][l] = step["title"][l].get<std::string>() + " " + written + " \\input x";
        for (auto& step : j["steps"]) step["text"][l] = step["text"][l].get<std::string>() + " " + written;
    }
    const fs::path lesson = dir / "especial.json";
    cli_runner::write_file(lesson, j.dump(1));
    const fs::path out = kScratch.fresh_dir("specials-out");
    const Out r = shadestep({"export", lesson.string(), "--beamer", "--format", "pdf", "--no-deck-figures", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string tex = slurp(out / "slides-pt.tex");
    EXPECT_NE(tex.find("\\# \\$ \\% \\& \\_ \\{\\{ \\}\\} \\textasciitilde{} \\textasciicircum{} \\textbackslash{} \\textbackslash{}input x}"), std::string::npos)
        << tex.substr(0, 3000);
    EXPECT_EQ(tex.find("\\input{/etc"), std::string::npos);
    const fs::path build = kScratch.fresh_dir("specials-build");
    const Latex l = pdflatex(fs::absolute(out / "slides-pt.tex"), build);
    expect_clean_log(l, "slides-pt.tex");
    const std::string text = pdf_text(build / "slides-pt.pdf");
    EXPECT_EQ(count(text, written + " \\input x"), 5u) << text.substr(0, 3000);  // every frame title, as text
    for (const char ch : specials) EXPECT_NE(text.find(ch), std::string::npos) << ch;  // each one, as a glyph pdftotext reads
}

TEST(ExportManifest, LessonsExportedOneAtATimeAreAllKeptAndAReExportReplacesOnlyItsOwn) {
    const fs::path out = kScratch.fresh_dir("one-at-a-time");
    const std::vector<std::string> common = {"--format", "pdf", "--size", "640x360", "--no-deck-figures", "--beamer", "--out", out.string()};
    const auto exp = [&](std::vector<std::string> args) {
        args.insert(args.begin(), "export");
        args.insert(args.end(), common.begin(), common.end());
        return shadestep(args);
    };
    ASSERT_EQ(exp({kLessons + "/06-gouraud-scanline.json"}).code, 0);
    ASSERT_EQ(exp({kLessons + "/01-illumination.json"}).code, 0);
    const std::string index = slurp(out / "index.html"), tex = slurp(out / "figures.tex"), deck = slurp(out / "slides-pt.tex");
    for (const std::string stem : {"01-illumination", "06-gouraud-scanline"}) {
        EXPECT_NE(index.find("<h2 id=\"" + stem + "\">"), std::string::npos) << stem;
        EXPECT_NE(tex.find("{" + stem + "/step-01-"), std::string::npos) << stem;
        EXPECT_NE(deck.find("{" + stem + "/step-01-"), std::string::npos) << stem;
    }
    EXPECT_LT(index.find("id=\"01-illumination\""), index.find("id=\"06-gouraud-scanline\""));  // the teaching order
    EXPECT_EQ(count(index, "<h2 id=\"06-gouraud-scanline\">"), 1u);
    const std::size_t frames = count(deck, "\\begin{frame}{");
    // Re-exporting one step of 06 replaces only that step's entries: every frame stays, once.
    ASSERT_EQ(exp({kLessons + "/06-gouraud-scanline.json", "--step", "2"}).code, 0);
    const std::string again = slurp(out / "slides-pt.tex");
    EXPECT_EQ(count(again, "\\begin{frame}{"), frames);
    EXPECT_EQ(count(slurp(out / "index.html"), "<h2 id=\"06-gouraud-scanline\">"), 1u);
    EXPECT_EQ(count(slurp(out / "index.html"), "06-gouraud-scanline/step-02-render.png\""), 1u);
    EXPECT_NE(slurp(out / "index.html").find("handout-pt-seed0"), std::string::npos);  // the lesson's head kept its links
    const auto manifest = nlohmann::json::parse(slurp(out / "shadestep-export.json"));
    EXPECT_EQ(manifest["format"], "shadestep-export");
    // A manifest that is not shadestep's: one line naming it, exit 2, nothing rewritten.
    cli_runner::write_file(out / "shadestep-export.json", "{\"format\": \"other\"}");
    const Out bad = exp({kLessons + "/01-illumination.json"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("shadestep-export.json:/format"), std::string::npos) << bad.err;
    EXPECT_EQ(slurp(out / "slides-pt.tex"), again);
}

TEST(ExportOptions, StepKindNoTitleNoCaptionWriteOneFigureWithoutItsTitleAndCaption) {
    const fs::path out = kScratch.fresh_dir("one-figure");
    const Out r = shadestep({"export", kLessons + "/06-gouraud-scanline.json", "--step", "2", "--kind", "stage", "--format", "svg",
                             "--no-title", "--no-caption", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.is_regular_file()) files.push_back(fs::relative(e.path(), out).string());
    std::sort(files.begin(), files.end());
    const std::vector<std::string> want = {"06-gouraud-scanline/step-02-render.png", "06-gouraud-scanline/step-02-stage.svg",
                                           "06-gouraud-scanline/step-02-trace.csv", "06-gouraud-scanline/step-02-trace.json",
                                           "figures.tex", "index.html", "shadestep-export.json"};
    EXPECT_EQ(files, want);
    const std::string bare = slurp(out / "06-gouraud-scanline/step-02-stage.svg");
    const Out full = shadestep({"export", kLessons + "/06-gouraud-scanline.json", "--step", "2", "--kind", "stage", "--format", "svg",
                                "--out", kScratch.fresh_dir("one-figure-full").string()});
    ASSERT_EQ(full.code, 0) << full.err;
    const std::string dressed = slurp(kScratch.root() / "one-figure-full/06-gouraud-scanline/step-02-stage.svg");
    EXPECT_NE(dressed.find(">A fórmula de Ip — Gouraud, pixel (8, 4)<"), std::string::npos);  // the title line
    EXPECT_EQ(bare.find("A fórmula de Ip —"), std::string::npos);
    EXPECT_NE(bare.find(">Gouraud, pixel (8, 4)<"), std::string::npos);  // the figure's own heading stays
    EXPECT_NE(dressed.find("Ip = w4"), std::string::npos);  // the caption box's formula
    EXPECT_EQ(bare.find("Ip = w4"), std::string::npos);
    // Out of range or absent: one line naming the lesson, exit 2.
    const Out step9 = shadestep({"export", kLessons + "/06-gouraud-scanline.json", "--step", "9", "--out", kScratch.fresh_dir("s9").string()});
    EXPECT_EQ(step9.code, 2);
    EXPECT_NE(step9.err.find("06-gouraud-scanline.json: --step 9: the lesson has 5 steps"), std::string::npos) << step9.err;
    const Out kind = shadestep({"export", kLessons + "/06-gouraud-scanline.json", "--step", "2", "--kind", "mach-ramp", "--out",
                                kScratch.fresh_dir("k").string()});
    EXPECT_EQ(kind.code, 2);
    EXPECT_NE(kind.err.find("--kind mach-ramp: step 2 draws it"), std::string::npos) << kind.err;
}

// The rule (ui/figures/figures.hpp): projected (slide, inset) at least 8 pt in a 16:9 frame,
// printed (column, handout) at least 6 pt. Measured on exported figures: the smallest
// font-size of the SVG's text times the PDF page's points per SVG unit.
TEST(SizePresets, SmallestTextInPointsAtThePrintedSizeMeetsTheRule) {
    struct Preset {
        const char* name;
        double min_points, page_w, page_h, stated;
    };
    const Preset presets[] = {{"slide", 8, 336, 189, 8.4}, {"inset", 8, 240, 180, 8}, {"column", 6, 252, 189, 6.3}, {"handout", 6, 448, 336, 8.4}};
    for (const Preset& p : presets) {
        const fs::path out = kScratch.fresh_dir(std::string("size-") + p.name);
        const Out r = shadestep({"export", kLessons + "/09-phong.json", "--format", "svg,pdf", "--size", p.name, "--no-deck-figures",
                                 "--out", out.string()});
        ASSERT_EQ(r.code, 0) << p.name << ": " << r.err;
        std::size_t figures = 0;
        for (const auto& e : fs::directory_iterator(out / "09-phong")) {
            if (e.path().extension() != ".svg") continue;
            ++figures;
            const std::string svg = slurp(e.path());
            std::smatch m;
            ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(<svg [^>]*width="([0-9.]+)")re"))) << e.path();
            const double units = std::stod(m[1]);
            fs::path pdf = e.path();
            pdf.replace_extension(".pdf");
            const Out info = cli_runner::run_installed("pdfinfo", {pdf.string()}, kScratch.root());
            ASSERT_TRUE(std::regex_search(info.out, m, std::regex(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)"))) << info.out;
            EXPECT_NEAR(std::stod(m[1]), p.page_w, 0.01) << pdf;
            EXPECT_NEAR(std::stod(m[2]), p.page_h, 0.01) << pdf;
            double smallest = 1e9;
            const std::regex size_re(R"re(font-size="([0-9.]+)")re");
            for (auto it = std::sregex_iterator(svg.begin(), svg.end(), size_re); it != std::sregex_iterator(); ++it)
                smallest = std::min(smallest, std::stod((*it)[1]));
            ASSERT_LT(smallest, 1e9) << e.path();
            const double points = smallest * p.page_w / units;
            EXPECT_GE(points, p.min_points - 1e-9) << p.name << ": " << e.path().filename() << " sets text at " << points << " pt";
            EXPECT_GE(points, p.stated - 1e-6) << p.name << ": the stated smallest text";
        }
        EXPECT_GE(figures, 5u) << p.name;
    }
}

TEST(BeamerDeck, TheDecksOwnFiguresAreFramesToo) {
    // Lesson 13 with the deck's figures: one frame per deck figure (its PDF), then the lesson's.
    const fs::path out = kScratch.fresh_dir("deck-figures");
    const Out r = shadestep({"export", kLessons + "/13-vertex-color.json", "--lang", "pt", "--beamer", "--format", "svg,pdf", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string tex = slurp(out / "slides-pt.tex"), figures = slurp(out / "figures.tex");
    const std::vector<std::string> stems = {"gouraud-problems-a-wireframe", "gouraud-problems-b-flat", "gouraud-problems-c-gouraud",
                                            "gaussian-40-one-normal-per-face", "gaussian-40-one-normal-per-vertex",
                                            "gaussian-400-one-normal-per-vertex", "glsl-phong-40", "per-vertex-vs-per-fragment", "vertex-color"};
    std::size_t last = 0;
    for (const std::string& s : stems) {
        EXPECT_TRUE(fs::exists(out / "deck" / (s + ".pdf"))) << s;
        EXPECT_TRUE(fs::exists(out / "deck" / (s + ".svg"))) << s;
        const std::size_t at = tex.find("keepaspectratio]{deck/" + s + ".pdf}");
        EXPECT_NE(at, std::string::npos) << s;
        if (at != std::string::npos) {
            EXPECT_GT(at, last) << s << ": in the deck's order";
        }
        last = at == std::string::npos ? last : at;
        EXPECT_NE(figures.find("{deck/" + s + ".pdf}"), std::string::npos) << s;
    }
    EXPECT_NE(tex.find("\\section{As figuras do deck}"), std::string::npos);
    EXPECT_NE(tex.find("\\begin{frame}{Problemas do Gouraud: (a) wireframe}"), std::string::npos);
    const int steps = int(nlohmann::json::parse(slurp(fs::path(kLessons) / "13-vertex-color.json"))["steps"].size());
    EXPECT_EQ(int(count(tex, "\\begin{frame}{")), steps + int(stems.size()));
    // Each frame keeps its figure's description in a comment; short key numbers are in the caption.
    EXPECT_EQ(count(tex, "\n  % "), count(tex, "\\begin{frame}{"));
    const Latex l = pdflatex(fs::absolute(out / "slides-pt.tex"), kScratch.fresh_dir("deck-figures-build"));
    expect_clean_log(l, "slides-pt.tex with the deck's figures");
    EXPECT_EQ(pdf_pages(kScratch.root() / "deck-figures-build" / "slides-pt.pdf"), steps + int(stems.size()));
}

TEST(BeamerDeck, AFramesCaptionHoldsItsFiguresKeyNumbers) {
    const fs::path out = kScratch.fresh_dir("numbers");
    const Out r = shadestep({"export", kLessons + "/06-gouraud-scanline.json", "--lang", "pt", "--beamer", "--format", "pdf", "--step", "2",
                             "--kind", "stage", "--out", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string tex = slurp(out / "slides-pt.tex");
    const auto trace = nlohmann::json::parse(slurp(out / "06-gouraud-scanline" / "step-02-trace.json"));
    const double w4 = trace["pixels"][0]["w4"].get<double>();
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", w4);
    std::string w4_pt = buffer;
    std::replace(w4_pt.begin(), w4_pt.end(), '.', ',');  // pt's decimal comma
    // In the caption (the frame's \small line), and the whole description in the comment above.
    const std::size_t caption = tex.find("{\\small ");
    ASSERT_NE(caption, std::string::npos) << tex;
    EXPECT_NE(tex.find("w4 = " + w4_pt, caption), std::string::npos) << tex.substr(caption, 400);
    EXPECT_NE(tex.find("  % Gouraud: a grade de pixels"), std::string::npos) << tex;
    const Latex l = pdflatex(fs::absolute(out / "slides-pt.tex"), kScratch.fresh_dir("numbers-build"));
    expect_clean_log(l, "slides-pt.tex, step 2");
    EXPECT_NE(pdf_text(kScratch.root() / "numbers-build" / "slides-pt.pdf").find("w4 = " + w4_pt), std::string::npos);
}
