// The regression runner: feeds files to a fuzz target's entry point, with the normal compiler,
// so every crash or hang the fuzzer found stays fixed (ctest runs it on regressions/<target>/
// and on the seed corpus).
//   shadestep_fuzz_replay TARGET PATH...   (a PATH that is a folder: every file in it, sorted)
#include "fuzz_entry.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s scene|obj|lesson|state|settings PATH...\n", argv[0]);
        return 2;
    }
    const shadestep::fuzz::Entry run = shadestep::fuzz::entry(argv[1]);
    if (run == nullptr) {
        std::fprintf(stderr, "unknown fuzz target '%s'\n", argv[1]);
        return 2;
    }
    std::vector<fs::path> files;
    for (int i = 2; i < argc; ++i) {
        const fs::path p(argv[i]);
        if (fs::is_directory(p)) {
            for (const auto& e : fs::recursive_directory_iterator(p)) {
                if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
            }
        } else if (fs::is_regular_file(p)) {
            files.push_back(p);
        } else {
            std::fprintf(stderr, "no such file or folder: %s\n", argv[i]);
            return 2;
        }
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
        std::ifstream in(f, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto start = std::chrono::steady_clock::now();
        run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::printf("%s: ok (%zu bytes, %.1f ms)\n", f.string().c_str(), bytes.size(), ms);
    }
    std::printf("%zu inputs replayed on target %s\n", files.size(), argv[1]);
    return 0;
}
