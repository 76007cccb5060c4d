// Untrusted input and interrupted writes: the limits (each a clear error, never an out-of-memory
// kill, each raisable), and what a SIGKILL in the middle of `shadestep render` / `trace -o`
// leaves behind (the previous file intact, no half-written output, at most a hidden temp file).
#include "cli_runner.hpp"
#include "shadestep/limits.hpp"
#include "shadestep/mesh.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace shadestep;

namespace {

using cli_runner::spawn_cli;
using cli_runner::wait_until_busy;
using CliResult = cli_runner::Run;

const cli_runner::Scratch kScratch("hard");

fs::path scratch_dir(const std::string& name) { return kScratch.fresh_dir(name); }
void write(const fs::path& p, const std::string& text) { cli_runner::write_file(p, text); }
std::string read(const fs::path& p) { return cli_runner::slurp(p); }

// The CLI with `args`, its stdout and stderr into stdout.log and stderr.log in `dir`.
CliResult run_cli(const std::vector<std::string>& args, const fs::path& dir) { return cli_runner::run_cli(args, dir); }

// Files in `dir` other than the logs.
std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (!cli_runner::is_log(n)) names.push_back(n);
    }
    std::sort(names.begin(), names.end());
    return names;
}

bool is_temp_of(const std::string& name, const std::string& target) {
    const std::string prefix = "." + target + ".tmp.";
    return name.size() == prefix.size() + 6 && name.compare(0, prefix.size(), prefix) == 0;
}

// A complete PNG: the signature and the IEND chunk as the last 12 bytes.
bool complete_png(const std::string& bytes) {
    static const std::string kSig = "\x89PNG\r\n\x1a\n";
    static const std::string kEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
    return bytes.size() > kSig.size() + kEnd.size() && bytes.compare(0, kSig.size(), kSig) == 0 &&
           bytes.compare(bytes.size() - kEnd.size(), kEnd.size(), kEnd) == 0;
}

// A scene that keeps `shadestep render` busy for seconds: 2,000,000 Phong-shaded triangles.
const char* kSlowScene = R"({"mesh": {"type": "gaussian", "size": 1000, "normals": "analytic"},
  "camera": {"ortho": {"left": -2, "right": 2, "bottom": -2, "top": 2}},
  "shading": {"method": "phong"}})";
// CPU time after which a run of kSlowScene is surely inside the render: reading the scene takes
// well under a millisecond, the whole run hundreds of milliseconds even in a Release build.
constexpr double kBusyMs = 60;

}  // namespace

// --- Limits, through the core API ----------------------------------------------------------------

TEST(Limits, DefaultsAreTheDocumentedConstants) {
    const Limits l;
    EXPECT_EQ(l.max_scene_file_bytes, kMaxSceneFileBytes);
    EXPECT_EQ(l.max_scene_file_bytes, 64u << 20);
    EXPECT_EQ(l.max_obj_file_bytes, kMaxObjFileBytes);
    EXPECT_EQ(l.max_polygons, 4'000'000u);
    EXPECT_EQ(l.max_positions, 4'000'000u);
    // The largest generated meshes fit the defaults.
    EXPECT_LE(2u * kMaxGaussianSize * kMaxGaussianSize, l.max_polygons);
    EXPECT_LE(2u * kMaxSphereSlices * (kMaxSphereStacks - 1), l.max_polygons);
}

TEST(Limits, GeneratedMeshesAreCheckedBeforeTheyAreMade) {
    Limits l;
    l.max_polygons = 1000;
    const Result<Scene> g = parse_scene(R"({"mesh": {"type": "gaussian", "size": 1000}})", "g.json", ".", l);
    ASSERT_FALSE(g.ok());
    EXPECT_EQ(g.error().place, "/mesh/size");
    EXPECT_NE(g.error().reason.find("2000000 polygons; the limit is 1000"), std::string::npos) << g.error().message();
    EXPECT_NE(g.error().reason.find("--max-polygons"), std::string::npos);

    const Result<Scene> s = parse_scene(R"({"mesh": {"type": "sphere", "slices": 1000, "stacks": 1000}})", "s.json", ".", l);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().place, "/mesh");
    EXPECT_NE(s.error().reason.find("1998000 polygons"), std::string::npos) << s.error().message();

    // Within the limit: accepted (a Gaussian of size 22 has 968 triangles).
    EXPECT_TRUE(parse_scene(R"({"mesh": {"type": "gaussian", "size": 22}})", "g.json", ".", l).ok());
    EXPECT_FALSE(parse_scene(R"({"mesh": {"type": "gaussian", "size": 23}})", "g.json", ".", l).ok());
}

TEST(Limits, ExplicitPolygonsAndPositions) {
    Limits l;
    l.max_polygons = 1;
    l.max_positions = 3;
    const std::string two = R"({"mesh": {"type": "polygons", "positions": [[0,0,0],[1,0,0],[0,1,0]], "polygons": [[0,1,2],[2,1,0]]}})";
    const Result<Scene> a = parse_scene(two, "p.json", ".", l);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().place, "/mesh/polygons");
    EXPECT_NE(a.error().reason.find("the limit is 1 polygons"), std::string::npos) << a.error().message();
    const std::string four = R"({"mesh": {"type": "polygons", "positions": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]], "polygons": [[0,1,2]]}})";
    const Result<Scene> b = parse_scene(four, "p.json", ".", l);
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error().place, "/mesh/positions");
}

TEST(Limits, ObjFacesVerticesAndFileSize) {
    Limits l;
    l.max_polygons = 2;
    const std::string three_faces = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1\nf 1 3 2\n";
    const Result<Mesh> a = parse_obj(three_faces, NormalOption::average, "m.obj", l);
    ASSERT_FALSE(a.ok());
    EXPECT_EQ(a.error().place, "");
    EXPECT_NE(a.error().reason.find("3 faces; the limit is 2 polygons"), std::string::npos) << a.error().message();
    l.max_polygons = 3;
    EXPECT_TRUE(parse_obj(three_faces, NormalOption::average, "m.obj", l).ok());
    l.max_positions = 2;
    EXPECT_FALSE(parse_obj(three_faces, NormalOption::average, "m.obj", l).ok());

    // File size: refused before reading, from a file or from text.
    const fs::path dir = scratch_dir("obj-size");
    write(dir / "m.obj", three_faces);
    Limits tiny;
    tiny.max_obj_file_bytes = 10;
    const Result<Mesh> f = load_obj(dir / "m.obj", NormalOption::average, "m.obj", tiny);
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.error().reason.find("limited to"), std::string::npos) << f.error().message();
    EXPECT_FALSE(parse_obj(three_faces, NormalOption::average, "m.obj", tiny).ok());
    EXPECT_TRUE(load_obj(dir / "m.obj", NormalOption::average, "m.obj").ok());
}

TEST(Limits, SceneFileSizeAndTheObjLimitsReachTheObjReader) {
    const fs::path dir = scratch_dir("scene-size");
    write(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1\n");
    const std::string scene = R"({"mesh": {"type": "obj", "path": "m.obj", "normals": "average"}})";
    write(dir / "s.json", scene + std::string(2000, ' '));
    Limits l;
    l.max_scene_file_bytes = 1000;
    const Result<Scene> big = load_scene(dir / "s.json", l);
    ASSERT_FALSE(big.ok());
    EXPECT_NE(big.error().reason.find("the limit is 1000 bytes"), std::string::npos) << big.error().message();
    EXPECT_FALSE(parse_scene(read(dir / "s.json"), "s.json", dir, l).ok());
    EXPECT_TRUE(load_scene(dir / "s.json").ok());
    Limits one;
    one.max_polygons = 1;
    const Result<Scene> obj = load_scene(dir / "s.json", one);
    ASSERT_FALSE(obj.ok());
    EXPECT_NE(obj.error().reason.find("2 faces; the limit is 1"), std::string::npos) << obj.error().message();
}

// --- Limits, through the CLI ---------------------------------------------------------------------

TEST(HardeningCli, LimitFlagsOnEveryCommand) {
    const fs::path dir = scratch_dir("cli-limits");
    write(dir / "g.json", R"({"mesh": {"type": "gaussian", "size": 40}, "viewport": {"width": 64, "height": 64}})");
    const std::string scene = (dir / "g.json").string(), png = (dir / "g.png").string();
    // 40x40 cells: 3200 triangles.
    for (const auto& cmd : std::vector<std::vector<std::string>>{{"render", scene, "-o", png},
                                                                 {"trace", scene, "--pixel", "1,1"},
                                                                 {"compare", scene}}) {
        std::vector<std::string> limited = cmd;
        limited.insert(limited.end(), {"--max-polygons", "3199"});
        const CliResult r = run_cli(limited, dir);
        EXPECT_EQ(r.code, 2) << cmd[0] << ": " << r.err;
        EXPECT_NE(r.err.find("/mesh/size: a Gaussian of size 40 has 3200 polygons; the limit is 3199"), std::string::npos)
            << cmd[0] << ": " << r.err;
        std::vector<std::string> enough = cmd;
        enough.insert(enough.end(), {"--max-polygons", "3200"});
        EXPECT_EQ(run_cli(enough, dir).code, 0) << cmd[0] << ": " << read(dir / "stderr.log");
    }
}

TEST(HardeningCli, MaxFileMib) {
    const fs::path dir = scratch_dir("cli-file");
    write(dir / "big.json", R"({"mesh": {"type": "deck-triangle"}, "viewport": {"width": 8, "height": 8}})" +
                                std::string((1u << 20) + 10, ' '));
    const std::string scene = (dir / "big.json").string(), png = (dir / "t.png").string();
    const CliResult small = run_cli({"render", scene, "-o", png, "--max-file-mib", "1"}, dir);
    EXPECT_EQ(small.code, 2) << small.err;
    EXPECT_NE(small.err.find("the limit is 1 MiB"), std::string::npos) << small.err;
    EXPECT_NE(small.err.find("--max-file-mib"), std::string::npos) << small.err;
    EXPECT_EQ(run_cli({"render", scene, "-o", png, "--max-file-mib", "2"}, dir).code, 0);
    EXPECT_EQ(run_cli({"render", scene, "-o", png}, dir).code, 0);  // default 64 MiB
}

TEST(HardeningCli, LimitValuesOutOfRangeAreBadArguments) {
    const fs::path dir = scratch_dir("cli-ranges");
    const std::string scene = std::string(SHADESTEP_LESSONS) + "/scenes/deck-triangle.json";
    for (const auto& [flag, value] : std::vector<std::pair<std::string, std::string>>{
             {"--max-polygons", "0"}, {"--max-polygons", "-5"}, {"--max-file-mib", "0"},
             {"--max-file-mib", "99999999999999999999"}, {"--max-recording-mib", "0"},
             {"--max-recording-mib", "99999999999999"}}) {
        const CliResult r = run_cli({"trace", scene, "--pixel", "8,4", flag, value}, dir);
        EXPECT_EQ(r.code, 2) << flag << " " << value << ": " << r.err;
        EXPECT_NE(r.err.find(flag), std::string::npos) << r.err;
    }
    // The recording cap still works (a scanline of the deck triangle needs a few KiB; 1 MiB is plenty).
    EXPECT_EQ(run_cli({"trace", scene, "--scanline", "4", "--max-recording-mib", "1"}, dir).code, 0);
}

// --- Interrupted writes --------------------------------------------------------------------------

// SIGKILL while rendering: the previous PNG is intact and nothing else appears.
TEST(HardeningCli, SigkillDuringRenderKeepsThePreviousFile) {
    const fs::path dir = scratch_dir("kill-render");
    write(dir / "slow.json", kSlowScene);
    write(dir / "out.png", "previous picture");
    const pid_t pid = spawn_cli({"render", (dir / "slow.json").string(), "--size", "2048x2048", "-o", (dir / "out.png").string()}, dir);
    ASSERT_TRUE(wait_until_busy(pid, kBusyMs)) << "the render finished before it could be killed";
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(read(dir / "out.png"), "previous picture");
    EXPECT_EQ(listing(dir), (std::vector<std::string>{"out.png", "slow.json"}));
}

// SIGKILL at any moment of a render (computing, encoding, writing, renaming): the target holds
// either the previous content or a complete new PNG, never a partial one, and the only other
// file that can remain is the writer's hidden temporary ".out.png.tmp.XXXXXX" (documented).
TEST(HardeningCli, SigkillAtAnyMomentLeavesTheOldOrTheNewFile) {
    const fs::path dir = scratch_dir("kill-anytime");
    const std::string scene = R"({"mesh": {"type": "gaussian", "size": 150}, "shading": {"method": "phong"}})";
    write(dir / "s.json", scene);
    const std::vector<std::string> args = {"render", (dir / "s.json").string(), "--size", "1000x1000", "-o",
                                           (dir / "out.png").string()};
    // How long one render takes here (sanitizer builds are slower).
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(run_cli(args, dir).code, 0) << read(dir / "stderr.log");
    const auto took = std::chrono::steady_clock::now() - start;
    const std::string complete = read(dir / "out.png");
    ASSERT_TRUE(complete_png(complete));

    int old_kept = 0, new_written = 0;
    constexpr int kRuns = 12;
    for (int k = 0; k < kRuns; ++k) {
        write(dir / "out.png", "previous picture");
        const pid_t pid = spawn_cli(args, dir);
        std::this_thread::sleep_for(took * (k + 1) / (kRuns - 2));  // from early in the run to (likely) after it
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        const std::string now = read(dir / "out.png");
        if (now == "previous picture") {
            ++old_kept;
        } else {
            EXPECT_EQ(now, complete) << "run " << k << ": a partial or different file";
            ++new_written;
        }
        for (const std::string& name : listing(dir)) {
            if (name == "out.png" || name == "s.json") continue;
            EXPECT_TRUE(is_temp_of(name, "out.png")) << "run " << k << " left " << name;
            fs::remove(dir / name);
        }
    }
    EXPECT_GT(old_kept, 0);  // the early kills, at least, came before the write
    std::printf("killed %d runs: %d kept the previous file, %d had written the new one\n", kRuns, old_kept, new_written);
}

// The same for `trace -o FILE`.
TEST(HardeningCli, SigkillDuringTraceKeepsThePreviousFile) {
    const fs::path dir = scratch_dir("kill-trace");
    write(dir / "slow.json", kSlowScene);
    write(dir / "trace.json", "{\"previous\": true}\n");
    const pid_t pid = spawn_cli({"trace", (dir / "slow.json").string(), "--size", "2048x2048", "--scanline", "1000", "-o",
                                 (dir / "trace.json").string()},
                                dir);
    ASSERT_TRUE(wait_until_busy(pid, kBusyMs)) << "the trace finished before it could be killed";
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_EQ(read(dir / "trace.json"), "{\"previous\": true}\n");
    EXPECT_EQ(listing(dir), (std::vector<std::string>{"slow.json", "trace.json"}));
}

// A failed render (bad scene) never touches the previous file.
TEST(HardeningCli, FailureKeepsThePreviousFile) {
    const fs::path dir = scratch_dir("fail");
    write(dir / "bad.json", R"({"mesh": {"type": "gaussian", "size": 1001}})");
    write(dir / "out.png", "previous picture");
    const CliResult r = run_cli({"render", (dir / "bad.json").string(), "-o", (dir / "out.png").string()}, dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(read(dir / "out.png"), "previous picture");
    EXPECT_EQ(listing(dir), (std::vector<std::string>{"bad.json", "out.png"}));
}
