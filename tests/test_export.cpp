// `shadestep export`: every promised file, traces that agree with `shadestep trace`, and bad
// input refused before anything is written.
#include "cli_runner.hpp"
#include "png.hpp"
#include "shadestep/lesson.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using cli_runner::slurp;
using Out = cli_runner::Run;

const cli_runner::Scratch kScratch("export");

// The scratch folder's `name`, with whatever an earlier test left there removed.
fs::path temp_dir(const std::string& name) { return kScratch.fresh(name); }

// The CLI with arguments (one line, split at its spaces), its logs in the scratch folder.
Out run(const std::string& args) { return cli_runner::run_cli(cli_runner::words(args), kScratch.root()); }

const std::string kLessons = SHADESTEP_LESSONS;

// A figure file's <title> or <desc> ("" when it has none).
std::string svg_element(const std::string& svg, const std::string& tag) {
    const std::size_t open = svg.find("<" + tag), start = svg.find('>', open), end = svg.find("</" + tag + ">", open);
    if (open == std::string::npos || start == std::string::npos || end == std::string::npos) return "";
    return svg.substr(start + 1, end - start - 1);
}

// The PDF's info dictionary entry `key` as pdfinfo prints it.
std::string pdf_info(const fs::path& pdf, const std::string& key) {
    const Out r = cli_runner::run_installed("pdfinfo", {pdf.string()}, kScratch.root());
    const std::size_t at = r.out.find(key + ":");
    if (at == std::string::npos) return "";
    std::size_t v = r.out.find_first_not_of(' ', at + key.size() + 1);
    return r.out.substr(v, r.out.find('\n', v) - v);
}

std::string pt3(double v) { return shadestep::format_number(v, 3, shadestep::Language::pt); }


}  // namespace

TEST(Export, OneLessonWritesEveryFile) {
    const fs::path out = temp_dir("one");
    const Out r = run("export " + kLessons + "/01-illumination.json --out " + out.string() +
                      " --size 640x480 --lang en --no-deck-figures");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("[1/1] 01-illumination"), std::string::npos) << r.err;  // a progress line per lesson
    const std::string index = slurp(out / "index.html");
    EXPECT_NE(index.find("<html lang=\"en\">"), std::string::npos);
    for (int step = 1; step <= 5; ++step) {
        char base[32];
        std::snprintf(base, sizeof base, "step-%02d", step);
        const fs::path dir = out / "01-illumination";
        const fs::path png = dir / (std::string(base) + "-render.png");
        auto img = shadestep::io::read_png(png);
        ASSERT_TRUE(img.ok()) << png;
        EXPECT_LE(img->width, 640);
        EXPECT_LE(img->height, 480);
        EXPECT_GE(img->width, 320);  // the 16x12 grid enlarged to fill the asked size
        const std::string csv = slurp(dir / (std::string(base) + "-trace.csv"));
        EXPECT_EQ(csv.rfind("polygon,x,y", 0), 0u);
        const auto json = nlohmann::json::parse(slurp(dir / (std::string(base) + "-trace.json")));
        EXPECT_TRUE(json.contains("pixels"));
        EXPECT_NE(index.find(std::string("01-illumination/") + base + "-render.png"), std::string::npos);
        // The step's figures (lesson 01 names none: the default, a stage), at exactly the asked size.
        const std::string name = std::string(base) + "-stage";
        auto f = shadestep::io::read_png(dir / (name + ".png"));
        ASSERT_TRUE(f.ok()) << name;
        EXPECT_EQ(f->width, 640) << name;
        EXPECT_EQ(f->height, 480) << name;
        std::set<std::uint32_t> colours;
        for (const auto& c : f->color) colours.insert(std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b);
        EXPECT_GT(colours.size(), 20u) << name << ": a blank figure";
        EXPECT_TRUE(fs::exists(dir / (name + ".svg"))) << name;
        EXPECT_TRUE(fs::exists(dir / (name + ".pdf"))) << name;
        EXPECT_NE(index.find(std::string("01-illumination/") + name + ".svg"), std::string::npos) << name;
        EXPECT_NE(index.find(std::string("01-illumination/") + name + ".pdf"), std::string::npos) << name;
    }
    // Captions in the asked language.
    EXPECT_NE(index.find("The pixel grid with polygon 1 2 3"), std::string::npos);
    EXPECT_EQ(index.find("A grade de pixels"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "figures.tex"));
    EXPECT_NE(r.err.find("1 lessons, "), std::string::npos) << r.err;  // the timing line
}

TEST(Export, SizeNamesAndFormats) {
    // --size column and one format: only that format, at the column's size.
    const fs::path out = temp_dir("column");
    ASSERT_EQ(run("export " + kLessons + "/06-gouraud-scanline.json --out " + out.string() +
                  " --size column --format png --no-deck-figures").code, 0);
    auto f = shadestep::io::read_png(out / "06-gouraud-scanline" / "step-01-stage.png");
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f->width, 960);
    EXPECT_EQ(f->height, 720);
    EXPECT_FALSE(fs::exists(out / "06-gouraud-scanline" / "step-01-stage.svg"));
    EXPECT_FALSE(fs::exists(out / "06-gouraud-scanline" / "step-01-stage.pdf"));
    EXPECT_EQ(run("export --out " + out.string() + " --format svg,gif").code, 2);
    EXPECT_EQ(run("export --out " + out.string() + " --size 12:7").code, 2);
}

TEST(Export, TraceAgreesWithShadestepTrace) {
    // Step 5 of lesson 01 shows pixel (8, 4) of the deck's triangle with Phong.
    const fs::path out = temp_dir("agree");
    ASSERT_EQ(run("export " + kLessons + "/01-illumination.json --out " + out.string() + " --no-deck-figures").code, 0);
    const auto exported = nlohmann::json::parse(slurp(out / "01-illumination" / "step-05-trace.json"));
    // The default size is the slide's, 1920x1080.
    auto stage = shadestep::io::read_png(out / "01-illumination" / "step-05-stage.png");
    ASSERT_TRUE(stage.ok());
    EXPECT_EQ(stage->width, 1920);
    EXPECT_EQ(stage->height, 1080);
    EXPECT_NE(slurp(out / "index.html").find("A grade de pixels"), std::string::npos);
    const Out t = run("trace " + kLessons + "/scenes/deck-triangle.json --method phong --pixel 8,4");
    ASSERT_EQ(t.code, 0) << t.err;
    const auto traced = nlohmann::json::parse(t.out);
    EXPECT_EQ(exported["pixels"], traced["pixels"]);
    EXPECT_EQ(exported["scanlines"], traced["scanlines"]);
}

TEST(Export, DeckFiguresAndPortugueseCaptions) {
    const fs::path out = temp_dir("deck");
    const Out r = run("export " + kLessons + "/13-vertex-color.json --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"gouraud-problems-a-wireframe.png", "gouraud-problems-b-flat.png", "gouraud-problems-c-gouraud.png",
                          "gaussian-40-one-normal-per-face.png", "gaussian-40-one-normal-per-vertex.png",
                          "gaussian-400-one-normal-per-vertex.png", "glsl-phong-40.png", "per-vertex-vs-per-fragment.png",
                          "vertex-color.png"}) {
        auto img = shadestep::io::read_png(out / "deck" / f);
        ASSERT_TRUE(img.ok()) << f;
        EXPECT_GE(img->width, 800) << f;
    }
    // As SVG and PDF too, each describing itself, listed in index.html and figures.tex.
    const std::string index = slurp(out / "index.html"), tex = slurp(out / "figures.tex");
    for (const char* stem : {"gouraud-problems-a-wireframe", "gouraud-problems-b-flat", "gouraud-problems-c-gouraud",
                             "gaussian-40-one-normal-per-face", "gaussian-40-one-normal-per-vertex",
                             "gaussian-400-one-normal-per-vertex", "glsl-phong-40", "per-vertex-vs-per-fragment", "vertex-color"}) {
        const std::string s = stem;
        const std::string svg = slurp(out / "deck" / (s + ".svg"));
        EXPECT_FALSE(svg_element(svg, "title").empty()) << s;
        EXPECT_FALSE(svg_element(svg, "desc").empty()) << s;
        EXPECT_NE(svg.find("<image "), std::string::npos) << s << ": the OpenGL image";
        EXPECT_EQ(pdf_info(out / "deck" / (s + ".pdf"), "Title"), svg_element(svg, "title")) << s;
        EXPECT_NE(index.find("deck/" + s + ".svg\" alt=\""), std::string::npos) << s;
        EXPECT_NE(tex.find("{deck/" + s + ".pdf}"), std::string::npos) << s;
    }
    EXPECT_EQ(svg_element(slurp(out / "deck" / "gouraud-problems-b-flat.svg"), "title"),
              "Rendering de Superfície: Gouraud shading — (b) flat shading");
    EXPECT_NE(index.find("lang=\"pt-BR\""), std::string::npos);
    EXPECT_NE(index.find("núcleo = OpenGL em"), std::string::npos);
}

TEST(Export, BadInputFailsBeforeWriting) {
    // An output "folder" that is a file: refused before any rendering, nothing written.
    const fs::path file = temp_dir("a-file");
    std::ofstream(file) << "x";
    Out r = run("export " + kLessons + "/01-illumination.json --out " + (file / "sub").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // A broken lesson: named with its place, and the output folder stays empty.
    const fs::path bad = temp_dir("bad.json");
    std::ofstream(bad) << "{\"format\": \"shadestep-lesson\", \"title\": 3}";
    const fs::path out = temp_dir("bad-out");
    r = run("export " + bad.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
    EXPECT_EQ(run("export --out " + out.string() + " --lang fr").code, 2);
    EXPECT_EQ(run("export --out " + out.string() + " --size 10").code, 2);
}


TEST(Export, FiguresDescribeThemselvesWithTheStepsNumbersInTheirLanguage) {
    // Lesson 06 step 2: Gouraud at pixel p = (8, 4) of the deck's triangle.
    const fs::path out = temp_dir("describe");
    const Out r = run("export " + kLessons + "/06-gouraud-scanline.json --out " + out.string() + " --step 2 --kind stage --format svg,pdf");
    ASSERT_EQ(r.code, 0) << r.err;
    const fs::path dir = out / "06-gouraud-scanline";
    // The numbers the description must hold, from the core's trace of the step.
    const auto trace = nlohmann::json::parse(slurp(dir / "step-02-trace.json"));
    ASSERT_EQ(trace["pixels"].size(), 1u);
    const auto& px = trace["pixels"][0];
    const auto& sl = trace["scanlines"][px["scanline"].get<std::size_t>()];
    const auto& ip = px["Ip"];
    const std::vector<std::string> numbers = {
        "p = (" + std::to_string(px["x"].get<int>()) + ", " + std::to_string(px["y"].get<int>()) + ")",
        "x4 = " + pt3(sl["x4"].get<double>()), "x5 = " + pt3(sl["x5"].get<double>()), "w4 = " + pt3(px["w4"].get<double>()),
        "w5 = " + pt3(px["w5"].get<double>()),
        "Ip = (" + pt3(ip[0].get<double>()) + "; " + pt3(ip[1].get<double>()) + "; " + pt3(ip[2].get<double>()) + ")"};
    EXPECT_EQ(numbers[0], "p = (8, 4)");
    EXPECT_EQ(numbers[3], "w4 = 0,420");  // decimal comma in pt
    const std::string svg = slurp(dir / "step-02-stage.svg");
    const std::string title = svg_element(svg, "title"), desc = svg_element(svg, "desc");
    EXPECT_EQ(title, "Gouraud: pixel p = (8, 4) na scanline y = 4");
    std::size_t at = 0;
    for (const std::string& n : numbers) {  // each number, in this order
        const std::size_t found = desc.find(n, at);
        EXPECT_NE(found, std::string::npos) << n << " in " << desc;
        if (found != std::string::npos) at = found;
    }
    for (const char* internal : {"gl-smooth", "polígono 0", "núcleo", "deck triangle", "deck-triangle", "gouraud,"})
        EXPECT_EQ((title + desc).find(internal), std::string::npos) << internal;
    // The PDF carries the same title and description (its info dictionary: Title, Subject).
    EXPECT_EQ(pdf_info(dir / "step-02-stage.pdf", "Title"), title);
    EXPECT_EQ(pdf_info(dir / "step-02-stage.pdf", "Subject"), desc);
    // index.html's image says it too.
    EXPECT_NE(slurp(out / "index.html").find("06-gouraud-scanline/step-02-stage.svg\" alt=\"" + desc + "\""), std::string::npos);
    // And the step's image its size.
    const std::string size = std::to_string(trace["viewport"]["width"].get<int>()) + " x " + std::to_string(trace["viewport"]["height"].get<int>());
    EXPECT_NE(slurp(out / "index.html").find("step-02-render.png\" alt=\"A fórmula de Ip: a imagem do passo, " + size + " pixels\""),
              std::string::npos);
    // A Phong figure is titled with its method, not the scene's (its <title> was "deck triangle, gouraud").
    const Out phong = run("figure " + kLessons + "/scenes/deck-triangle.json --kind stage --pixel 8,4 --method phong --lang en -o " +
                          (out / "phong.svg").string());
    ASSERT_EQ(phong.code, 0) << phong.err;
    const std::string psvg = slurp(out / "phong.svg");
    EXPECT_EQ(svg_element(psvg, "title"), "Phong: pixel p = (8, 4) on scanline y = 4");
    EXPECT_NE(svg_element(psvg, "desc").find("w4 = 0.420"), std::string::npos) << svg_element(psvg, "desc");
    EXPECT_NE(svg_element(psvg, "desc").find("Np = ("), std::string::npos) << svg_element(psvg, "desc");
}
