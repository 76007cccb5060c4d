// shadestep_web_hashes: one line per result of the core, for comparing the native build with the
// wasm build under node (tests/web/CMakeLists.txt, test WebCore.SameBitsAsNative).
//   shadestep_web_hashes [ROOT]   ROOT holds lessons/ and tests/data/scenes/ (default: cwd)
//   shadestep_web_hashes --time SCENE [N]   the core's render of SCENE N times (default 15): one
//                                 JSON line with the median and every time in ms (the budget script
//                                 tests/web/budget.mjs puts it beside the page's time)
// Lines: every lesson step (image, trace JSON, pt and en texts, claims), every scene of
// lessons/scenes and tests/data/scenes/{good,bad} (image, full trace JSON or the error), and
// float <-> text conversions (std natively, the portable fallback in wasm). Hashes are FNV-1a 64
// of the bytes; error messages are printed whole (paths are relative to ROOT).
#include "shadestep/float_chars.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"
#include "trace_format.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace shadestep;

struct Fnv {
    std::uint64_t h = 1469598103934665603ull;
    void add(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ull;
    }
    void add(const std::string& s) { add(s.data(), s.size()); }
};

std::string hex(std::uint64_t h) {
    char b[17];
    std::snprintf(b, sizeof b, "%016" PRIx64, h);
    return b;
}

std::string image_hash(const Framebuffer& fb) {
    Fnv f;
    const std::int32_t size[2] = {fb.width, fb.height};
    f.add(size, sizeof size);
    for (const Rgba8& c : fb.color) {
        const unsigned char px[4] = {c.r, c.g, c.b, c.a};
        f.add(px, 4);
    }
    f.add(fb.depth.data(), fb.depth.size() * sizeof(std::uint32_t));
    return hex(f.h);
}

std::string text_hash(const std::string& s) {
    Fnv f;
    f.add(s);
    return hex(f.h) + " (" + std::to_string(s.size()) + " bytes)";
}

std::vector<fs::path> json_files(const fs::path& dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().extension() == ".json") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

void lessons() {
    for (const fs::path& path : json_files("lessons")) {
        const std::string name = path.generic_string();
        Result<Lesson> lesson = load_lesson(path);
        if (!lesson) {
            std::printf("lesson %s error %s\n", name.c_str(), lesson.error().message().c_str());
            continue;
        }
        for (std::size_t s = 0; s < lesson->steps.size(); ++s) {
            Result<StepRender> r = render_step(*lesson, s);
            if (!r) {
                std::printf("step %s/%zu error %s\n", name.c_str(), s, r.error().message().c_str());
                continue;
            }
            std::printf("step %s/%zu image %s\n", name.c_str(), s, image_hash(r->traced.image).c_str());
            std::printf("step %s/%zu trace %s\n", name.c_str(), s,
                        text_hash(io::trace_to_json(r->traced.recording, name)).c_str());
            for (const Language lang : {Language::pt, Language::en}) {
                Result<std::string> text = render_text(*lesson, s, lang, *r);
                std::printf("step %s/%zu text-%s %s\n", name.c_str(), s, lang == Language::pt ? "pt" : "en",
                            text ? text_hash(*text).c_str() : text.error().message().c_str());
            }
            for (const InputError& e : check_claims(*lesson, s, r->scene, r->traced.image)) {
                std::printf("step %s/%zu claim %s\n", name.c_str(), s, e.message().c_str());
            }
        }
    }
}

void scenes(const fs::path& dir) {
    for (const fs::path& path : json_files(dir)) {
        const std::string name = path.generic_string();
        Result<Scene> scene = load_scene(path);
        if (!scene) {
            std::printf("scene %s error %s\n", name.c_str(), scene.error().message().c_str());
            continue;
        }
        std::printf("scene %s image %s\n", name.c_str(), image_hash(render(*scene)).c_str());
        // The middle row's recording (a whole one's JSON is hundreds of MB for the Gaussians).
        TraceFilter filter;
        filter.row = scene->viewport.y + scene->viewport.height / 2;
        Result<Traced> traced = render_traced(*scene, filter);
        std::printf("scene %s trace %s\n", name.c_str(),
                    traced ? text_hash(io::trace_to_json(traced->recording, name)).c_str()
                           : traced.error().message().c_str());
    }
}

// Float <-> text through shadestep::chars (the standard library natively, the fallback in wasm).
void conversions() {
    std::mt19937_64 rng(2026);
    Fnv printed_d, printed_f, parsed;
    for (int k = 0; k < 20000; ++k) {
        const std::uint64_t bits = rng();
        double d;
        std::memcpy(&d, &bits, sizeof d);
        float f;
        const auto bits32 = static_cast<std::uint32_t>(bits >> 32);
        std::memcpy(&f, &bits32, sizeof f);
        char buffer[512];
        auto r = chars::to_chars(buffer, buffer + sizeof buffer, d);
        printed_d.add(buffer, static_cast<std::size_t>(r.ptr - buffer));
        r = chars::to_chars(buffer, buffer + sizeof buffer, f);
        printed_f.add(buffer, static_cast<std::size_t>(r.ptr - buffer));
        // Read back text with more digits than needed (rounding), and cut short (partial parses).
        std::snprintf(buffer, sizeof buffer, "%.*e", static_cast<int>(rng() % 30), d);
        const std::size_t n = std::strlen(buffer);
        for (const std::size_t len : {n, n / 2}) {
            double v = 42.0;
            const auto p = chars::from_chars(buffer, buffer + len, v);
            const std::int64_t used = p.ptr - buffer;
            // errno values differ between C libraries (EINVAL: 22 in glibc, 28 in emscripten's musl).
            const int ec = p.ec == std::errc() ? 0 : p.ec == std::errc::invalid_argument ? 1 : 2;
            parsed.add(&used, sizeof used);
            parsed.add(&ec, sizeof ec);
            if (v == v) parsed.add(&v, sizeof v);
        }
    }
    std::printf("chars to_chars(double) %s\n", hex(printed_d.h).c_str());
    std::printf("chars to_chars(float) %s\n", hex(printed_f.h).c_str());
    std::printf("chars from_chars(double) %s\n", hex(parsed.h).c_str());
}

}  // namespace

// --time: render() of the scene, as the page's shadestep_time_render does (app/web/main.cpp).
int time_render(const char* scene_path, int repeats) {
    Result<Scene> scene = load_scene(scene_path);
    if (!scene) {
        std::fprintf(stderr, "%s\n", scene.error().message().c_str());
        return 1;
    }
    std::vector<double> ms;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const Framebuffer image = render(*scene);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        if (image.width == 0) return 1;
    }
    std::string all;
    for (double v : ms) all += (all.empty() ? "" : ",") + std::to_string(v);
    std::sort(ms.begin(), ms.end());
    std::printf("{\"median_ms\":%.4f,\"ms\":[%s]}\n", ms[ms.size() / 2], all.c_str());
    return 0;
}

int main(int argc, char** argv) {
    if (argc > 2 && std::strcmp(argv[1], "--time") == 0) return time_render(argv[2], argc > 3 ? std::max(1, std::atoi(argv[3])) : 15);
    if (argc > 1) fs::current_path(argv[1]);
    conversions();
    lessons();
    scenes("lessons/scenes");
    scenes("tests/data/scenes/good");
    scenes("tests/data/scenes/bad");
    return 0;
}
