// SHADESTEP_GL=osmesa|egl through the CLI: each backend built draws the reference and says so,
// both draw the same PNG bytes, and a backend this build lacks is a one-line error (exit 2).
// (The whole oracle suite through both backends: GlBackends.OracleImagesAreIdentical.)
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using cli_runner::slurp;
using GlRun = cli_runner::Run;

const cli_runner::Scratch kScratch("glb");

fs::path scratch(const std::string& name) { return kScratch.path(name); }

// The CLI with SHADESTEP_GL=`backend` ("" = unset) and `args` (one line, split at its spaces).
GlRun run_with(const std::string& backend, const std::string& args) {
    const cli_runner::EnvChange gl{"SHADESTEP_GL", backend.empty() ? std::nullopt : std::optional<std::string>(backend)};
    return cli_runner::run_cli(cli_runner::words(args), kScratch.root(), {gl});
}

std::vector<std::string> built() {
    std::vector<std::string> out;
    std::istringstream list(SHADESTEP_GL_BUILT);
    for (std::string b; std::getline(list, b, ',');) out.push_back(b);
    return out;
}

std::string label(const std::string& backend) { return backend == "osmesa" ? "OSMesa" : "EGL surfaceless"; }

const std::string kScenes = std::string(SHADESTEP_LESSONS) + "/scenes/";

}  // namespace

TEST(GlBackends, TheDefaultIsOsMesaWhereBuiltElseEgl) {
    const std::vector<std::string> b = built();
    ASSERT_FALSE(b.empty());
    EXPECT_EQ(std::string(SHADESTEP_GL_DEFAULT), b.front());
    bool has_osmesa = false;
    for (const std::string& x : b) has_osmesa = has_osmesa || x == "osmesa";
    EXPECT_EQ(std::string(SHADESTEP_GL_DEFAULT), has_osmesa ? "osmesa" : "egl");
    const GlRun r = run_with("", "render " + kScenes + "deck-triangle.json --method gl-smooth -o " + scratch("d.png").string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("OpenGL through " + label(SHADESTEP_GL_DEFAULT)), std::string::npos) << r.out;
}

// Every backend built draws the same pixels (the PNG encoder is deterministic: same bytes).
TEST(GlBackends, EveryBuiltBackendDrawsTheSamePngAndSaysWhichItIs) {
    for (const char* scene : {"deck-triangle.json", "low-sphere.json", "deck-gaussian-40.json"}) {
        for (const char* method : {"gl-flat", "gl-smooth", "gl-phong", "gl-wireframe"}) {
            std::string first;
            for (const std::string& b : built()) {
                const fs::path png = scratch(b + ".png");
                const GlRun r = run_with(b, "render " + kScenes + scene + " --method " + method + " -o " + png.string());
                ASSERT_EQ(r.code, 0) << b << " " << scene << " " << method << ": " << r.err;
                EXPECT_NE(r.out.find("OpenGL through " + label(b)), std::string::npos) << r.out;
                const std::string bytes = slurp(png);
                if (first.empty()) first = bytes;
                EXPECT_TRUE(bytes == first) << scene << " " << method << ": " << b << " differs from " << built().front();
            }
        }
    }
}

TEST(GlBackends, CompareNamesTheBackendThatDrewTheReference) {
    for (const std::string& b : built()) {
        const GlRun r = run_with(b, "compare " + kScenes + "deck-triangle.json");
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_NE(r.out.find("(Mesa llvmpipe through " + label(b) + ")"), std::string::npos) << r.out;
    }
}

TEST(GlBackends, AnUnknownOrMissingBackendIsOneLineAndExitTwo) {
    const GlRun bogus = run_with("vulkan", "--help");
    EXPECT_EQ(bogus.code, 2);
    EXPECT_EQ(bogus.err, std::string("shadestep: SHADESTEP_GL=vulkan: not a backend (osmesa | egl); this build has ") +
                             [] {
                                 std::string n;
                                 for (const std::string& b : built()) n += (n.empty() ? "" : ", ") + b;
                                 return n;
                             }() +
                             "\n");
    for (const std::string& name : {std::string("osmesa"), std::string("egl")}) {
        bool is_built = false;
        for (const std::string& b : built()) is_built = is_built || b == name;
        if (is_built) continue;
        const GlRun missing = run_with(name, "--help");
        EXPECT_EQ(missing.code, 2);
        EXPECT_NE(missing.err.find("SHADESTEP_GL=" + name + ": this build has no such backend"), std::string::npos) << missing.err;
    }
}
