// The test suites' files, with the standard library and getpid only (no child process): a
// file's bytes, a file written, and each suite's scratch folder. The browser build's portable
// tests (tests/web/CMakeLists.txt) include this alone; cli_runner.hpp, which runs programs,
// includes it and gives the same names as cli_runner::slurp, write_file and Scratch.
//
//   const test_files::Scratch scratch("scene");                  // $TMPDIR/shadestep-scene-<pid>/
//   test_files::write_file(scratch.fresh("bad/scene.json"), "{");
//   EXPECT_EQ(test_files::slurp(scratch.path("bad/scene.json")), "{");
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include <unistd.h>  // getpid, the one POSIX call (emscripten's libc has it too)

namespace test_files {

namespace fs = std::filesystem;

// The whole file, bytes as they are; "" when it cannot be opened.
inline std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

inline void write_file(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}

// One suite's scratch folder, $TMPDIR/shadestep-<suite>-<pid>/, made on first use and left in
// place afterwards (to look at after a failure). ctest runs each test in its own process, so
// tests of the same suite never share one.
class Scratch {
public:
    explicit Scratch(std::string suite) : suite_(std::move(suite)) {}

    fs::path root() const {
        const fs::path r = fs::temp_directory_path() / ("shadestep-" + suite_ + "-" + std::to_string(::getpid()));
        fs::create_directories(r);
        return r;
    }
    // root()/name, untouched: whatever an earlier run left there stays.
    fs::path path(const std::string& name) const { return root() / name; }
    // root()/name with whatever was there removed, its parent folder made.
    fs::path fresh(const std::string& name) const {
        const fs::path p = root() / name;
        fs::remove_all(p);
        fs::create_directories(p.parent_path());
        return p;
    }
    // fresh(name), made as an empty folder.
    fs::path fresh_dir(const std::string& name) const {
        const fs::path p = fresh(name);
        fs::create_directories(p);
        return p;
    }

private:
    std::string suite_;
};

}  // namespace test_files
