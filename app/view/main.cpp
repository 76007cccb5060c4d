// shadestep-view [SCENE_OR_LESSON.json] [--fullscreen] [--scale S] [--presentation] [--clicker] [--state FILE]
//                [--screenshot OUT.png --frames N] [--keys "Right,Right,Space"] [--frame-times]
//                [--drag-light] [--size WxH] [--screenshot-dir DIR] [--paced] [--no-preview] [--frame-delay MS]
#include "view_app.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

void usage(FILE* out) {
    std::fprintf(out,
                 "usage: shadestep-view [SCENE_OR_LESSON.json] [--fullscreen] [--scale S] [--presentation] [--clicker]\n"
                 "                      [--state FILE]\n"
                 "                      [--screenshot OUT.png --frames N] [--keys \"Right,Right,Space\"]\n"
                 "                      [--frame-times] [--drag-light] [--size WxH] [--screenshot-dir DIR]\n"
                 "                      [--paced] [--no-preview] [--frame-delay MS] [--error-window]\n"
                 "Steps through the surface-rendering lecture's interpolation: press Right for the next pixel,\n"
                 "Up for the next scanline, Space to play, ? for every key, F12 for a screenshot (into\n"
                 "--screenshot-dir, default the current folder), Ctrl+Q to quit. --clicker: a presenter remote's\n"
                 "PageDown / PageUp step the lesson, B or . blank the screen.\n");
}

bool parse_float(const char* s, float* out) {
    char* end = nullptr;
    const float v = std::strtof(s, &end);
    if (end == s || *end != 0) return false;
    *out = v;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    shadestep::view::ViewOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "shadestep-view: %s needs a value\n", name);
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        } else if (a == "--fullscreen") {
            o.fullscreen = true;
        } else if (a == "--presentation") {
            o.presentation = true;
        } else if (a == "--clicker") {
            o.clicker = true;
        } else if (a == "--frame-times") {
            o.frame_times = true;
        } else if (a == "--drag-light") {
            o.drag_light = true;
        } else if (a == "--error-window") {  // the desktop entry's: no terminal shows stderr
            o.error_window = true;
        } else if (a == "--paced") {
            o.paced = true;
        } else if (a == "--no-preview") {
            o.no_preview = true;
        } else if (a == "--scale") {
            if (!parse_float(value("--scale"), &o.scale) || o.scale < 1.0f || o.scale > 3.0f) {
                std::fprintf(stderr, "shadestep-view: --scale expects a number from 1 to 3\n");
                return 2;
            }
        } else if (a == "--state") {
            o.state = value("--state");
        } else if (a == "--screenshot") {
            o.screenshot = value("--screenshot");
        } else if (a == "--screenshot-dir") {
            o.screenshot_dir = value("--screenshot-dir");
        } else if (a == "--frames") {
            float f = 0;
            if (!parse_float(value("--frames"), &f) || f < 1 || f > 1e6 || float(int(f)) != f) {
                std::fprintf(stderr, "shadestep-view: --frames expects a positive whole number\n");
                return 2;
            }
            o.frames = int(f);
        } else if (a == "--frame-delay") {  // for tests: every frame as slow as on a loaded machine
            float f = 0;
            if (!parse_float(value("--frame-delay"), &f) || f < 0 || f > 10000 || float(int(f)) != f) {
                std::fprintf(stderr, "shadestep-view: --frame-delay expects whole milliseconds from 0 to 10000\n");
                return 2;
            }
            o.frame_delay_ms = int(f);
        } else if (a == "--keys") {
            o.keys = value("--keys");
        } else if (a == "--size") {
            const char* v = value("--size");
            if (std::sscanf(v, "%dx%d", &o.width, &o.height) != 2 || o.width < 320 || o.height < 240 || o.width > 8192 ||
                o.height > 8192) {
                std::fprintf(stderr, "shadestep-view: --size expects WxH (at least 320x240)\n");
                return 2;
            }
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "shadestep-view: unknown option %s\n", a.c_str());
            usage(stderr);
            return 2;
        } else if (o.scene.empty()) {
            o.scene = a;
        } else {
            std::fprintf(stderr, "shadestep-view: one scene only (got %s and %s)\n", o.scene.c_str(), a.c_str());
            return 2;
        }
    }
    return shadestep::view::run_view(o);
}
