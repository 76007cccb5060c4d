// The command-line tool as a user meets it: outputs, exit codes and one-line errors.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const cli_runner::Scratch kScratch("cli");

// The CLI with arguments (one line, split at its spaces), its logs in the scratch folder.
cli_runner::Run run_cli(const std::string& args) { return cli_runner::run_cli(cli_runner::words(args), kScratch.root()); }

fs::path scratch(const std::string& name) { return kScratch.path(name); }

std::string write_text(const std::string& name, const std::string& text) {
    const fs::path p = scratch(name);
    cli_runner::write_file(p, text);
    return p.string();
}

const std::string kLessons = SHADESTEP_LESSONS;
int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(Cli, RenderWritesPngAndSaysWhere) {
    const fs::path out = scratch("g40.png");
    fs::remove(out);
    const cli_runner::Run ok = run_cli("render " + kLessons + "/scenes/deck-gaussian-40.json -o " + out.string());
    EXPECT_EQ(ok.code, 0) << ok.err;
    EXPECT_NE(ok.out.find(out.string()), std::string::npos);
    ASSERT_TRUE(fs::exists(out));
    std::ifstream f(out, std::ios::binary);
    std::array<char, 8> sig{};
    f.read(sig.data(), 8);
    EXPECT_EQ(std::string(sig.data() + 1, 3), "PNG");
}

TEST(Cli, HelpOnEverySubcommand) {
    for (const char* sub : {"render", "trace"}) {
        const cli_runner::Run r = run_cli(std::string(sub) + " --help");
        EXPECT_EQ(r.code, 0) << sub;
        EXPECT_NE(r.out.find("--method"), std::string::npos) << sub;
    }
    EXPECT_NE(run_cli("trace --help").out.find("--pixel"), std::string::npos);
}

TEST(Cli, TracePixelUsesTheDecksNames) {
    const cli_runner::Run r = run_cli("trace " + kLessons + "/scenes/deck-triangle.json --pixel 8,4");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["pixels"].size(), 1u);
    EXPECT_EQ(j["pixels"][0]["x"], 8);
    EXPECT_TRUE(j["pixels"][0].contains("Ip"));
    ASSERT_EQ(j["scanlines"].size(), 1u);
    for (const char* k : {"row", "x4", "x5", "I4", "I5", "top4", "bottom4", "w4_top", "w5_bottom"}) EXPECT_TRUE(j["scanlines"][0].contains(k)) << k;
    EXPECT_EQ(j["scanlines"][0]["top4"], 1);
    EXPECT_EQ(j["scanlines"][0]["bottom4"], 2);
    EXPECT_EQ(j["scanlines"][0]["row"], 4);
    EXPECT_EQ(j["pixels"][0]["depth24"], 8388608);  // 0.5 * (2^24 - 1), rounded to even
    const cli_runner::Run phong = run_cli("trace " + kLessons + "/scenes/deck-triangle.json --pixel 8,4 --method phong");
    const auto jp = nlohmann::json::parse(phong.out);
    for (const char* k : {"N4", "N5"}) EXPECT_TRUE(jp["scanlines"][0].contains(k)) << k;
    for (const char* k : {"Np", "Np_raw", "Pp", "lighting"}) EXPECT_TRUE(jp["pixels"][0].contains(k)) << k;
    EXPECT_FALSE(jp["pixels"][0].contains("P")) << "the pixel's eye point is Pp, as Ip and Np";
}

TEST(Cli, TraceCsvHasOneRowPerPixel) {
    const cli_runner::Run r = run_cli("trace " + kLessons + "/scenes/deck-triangle.json --scanline 4 --format csv");
    ASSERT_EQ(r.code, 0) << r.err;
    const cli_runner::Run j = run_cli("trace " + kLessons + "/scenes/deck-triangle.json --scanline 4");
    const auto json = nlohmann::json::parse(j.out);
    EXPECT_EQ(lines(r.out), 1 + int(json["pixels"].size()));
    EXPECT_EQ(r.out.rfind("polygon,x,y,xp,yp,x4,x5", 0), 0u);
}

TEST(Cli, BadInputIsOneLineAndExitTwo) {
    const std::string good = kLessons + "/scenes/deck-triangle.json";
    const std::string broken = write_text("broken.json", "{\"mesh\": {\"type\": \"deck-triangle\"},\n \"lights\": [ }");
    const std::string unknown = write_text("unknown.json", "{\"mesh\": {\"type\": \"deck-triangle\"}, \"lihgts\": []}");
    const struct {
        std::string args, expect;
    } cases[] = {
        {"render /nonexistent/scene.json -o " + scratch("x.png").string(), "scene.json"},
        {"render " + broken + " -o " + scratch("x.png").string(), "broken.json:2:"},
        {"render " + unknown + " -o " + scratch("x.png").string(), "/lihgts"},
        {"render " + good + " --method gouraudd -o " + scratch("x.png").string(), "--method"},
        {"render " + good + " --size 0x5 -o " + scratch("x.png").string(), "--size"},
        {"render " + good + " -o /nonexistent-dir/x.png", "/nonexistent-dir"},
        {"trace " + good + " --pixel 99,1", "outside"},
        {"trace " + good + " --pixel 1", "X,Y"},
        {"trace " + good + " --polygon 7", "polygon 7"},
        {"trace " + good, "exactly one"},
        {"trace " + good + " --pixel 1,1 --format xml", "json or csv"},
        {"render", "required"},
        {"frobnicate", ""},
    };
    for (const auto& c : cases) {
        const cli_runner::Run r = run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
        EXPECT_EQ(lines(r.err), 1) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_EQ(r.err.find("terminate"), std::string::npos) << c.args;
    }
    EXPECT_FALSE(fs::exists(scratch("x.png")));
}

TEST(Cli, FailedRenderLeavesThePreviousFileIntact) {
    const fs::path out = scratch("keep.png");
    ASSERT_EQ(run_cli("render " + kLessons + "/scenes/deck-triangle.json -o " + out.string()).code, 0);
    const auto size = fs::file_size(out);
    const std::string bad = write_text("bad.json", "{\"mesh\": {\"type\": \"gaussian\", \"size\": -3}}");
    EXPECT_EQ(run_cli("render " + bad + " -o " + out.string()).code, 2);
    EXPECT_EQ(fs::file_size(out), size);
    // No temporary files left behind in the folder.
    for (const auto& e : fs::directory_iterator(out.parent_path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Cli, RenderWithRealOpenGL) {
    const fs::path out = scratch("gl.png");
    const cli_runner::Run r = run_cli("render " + kLessons + "/scenes/deck-triangle.json --method gl-smooth -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("OpenGL through "), std::string::npos) << r.out;  // and the backend: test_gl_backends.cpp
    EXPECT_TRUE(fs::exists(out));
    const cli_runner::Run bad = run_cli("render " + kLessons + "/scenes/deck-triangle.json --method gl-gouraud -o " + out.string());
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("gl-smooth"), std::string::npos);  // the message lists what exists
}

TEST(Cli, CompareReportsTheFigures) {
    const fs::path diff = scratch("diff.png");
    const cli_runner::Run r = run_cli("compare " + kLessons + "/scenes/deck-triangle.json --method gouraud -o " + diff.string());
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* k : {"pixels compared:", "exactly equal:", "max channel error:", "mean channel error:", "coverage mismatches:"})
        EXPECT_NE(r.out.find(k), std::string::npos) << k << "\n" << r.out;
    EXPECT_NE(r.out.find("gl-smooth"), std::string::npos);
    EXPECT_TRUE(fs::exists(diff));
    // The deck's triangle: every pixel equal within 1/255 and no coverage mismatch.
    EXPECT_NE(r.out.find("coverage mismatches:  0 of"), std::string::npos) << r.out;
    // Phong compares with the deck's GLSL shader by default.
    const cli_runner::Run p = run_cli("compare " + kLessons + "/scenes/deck-triangle.json --method phong");
    ASSERT_EQ(p.code, 0) << p.err;
    EXPECT_NE(p.out.find("gl-phong"), std::string::npos) << p.out;
    // A combination OpenGL has no twin for is a clear error.
    const cli_runner::Run none = run_cli("compare " + kLessons + "/scenes/deck-triangle.json --method phong --lighting fixed-function");
    EXPECT_EQ(none.code, 2);
    EXPECT_EQ(lines(none.err), 1) << none.err;
}
