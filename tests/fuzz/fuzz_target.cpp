// One libFuzzer executable per target: built with -DSHADESTEP_FUZZ_TARGET="scene" (or "obj",
// "lesson") and clang's -fsanitize=fuzzer,address,undefined. See tests/fuzz/README.md.
#include "fuzz_entry.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const shadestep::fuzz::Entry run = [] {
        const shadestep::fuzz::Entry e = shadestep::fuzz::entry(SHADESTEP_FUZZ_TARGET);
        if (e == nullptr) {
            std::fprintf(stderr, "unknown fuzz target %s\n", SHADESTEP_FUZZ_TARGET);
            std::abort();
        }
        return e;
    }();
    return run(data, size);
}
