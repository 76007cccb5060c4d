// shadestep_snapshot DIR: render a fixed set of scenes (the deck's Gaussian and triangle, the
// oracle's seeded random scenes) with every method and option the rasterizer has, through the
// fast path, the traced path and the multi-threaded path, and write each framebuffer (colour
// then depth, raw) to DIR/<case>.bin. Two snapshots taken before and after a change to the
// rasterizer must be identical byte for byte: `cmp` every file (scripts in tests/bench/README
// text). Not a test of correctness against OpenGL: a guard that an optimization changed nothing.
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"

#include "random_scene.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace shadestep;

struct Variant {
    const char* name;
    Method method;
    LightingForm form;
};
constexpr Variant kVariants[] = {
    {"flat", Method::flat, LightingForm::fixed_function},
    {"gouraud", Method::gouraud, LightingForm::fixed_function},
    {"phong-ff", Method::phong, LightingForm::fixed_function},
    {"phong-deck", Method::phong, LightingForm::deck_shader},
    {"phong-clamped", Method::phong, LightingForm::deck_shader_clamped},
    {"color", Method::color, LightingForm::fixed_function},
};

int g_written = 0;

void write(const std::filesystem::path& dir, const std::string& name, const Framebuffer& fb) {
    std::ofstream out(dir / (name + ".bin"), std::ios::binary);
    const int header[2] = {fb.width, fb.height};
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    out.write(reinterpret_cast<const char*>(fb.color.data()), std::streamsize(fb.color.size() * sizeof(Rgba8)));
    out.write(reinterpret_cast<const char*>(fb.depth.data()), std::streamsize(fb.depth.size() * sizeof(std::uint32_t)));
    ++g_written;
}

// The fast path at 1 and 2 threads must agree with each other as well as with the reference.
void shoot(const std::filesystem::path& dir, const std::string& name, const Scene& scene, bool traced) {
    const Framebuffer fb = render(scene);
    write(dir, name, fb);
#ifdef SHADESTEP_SNAPSHOT_THREADS
    static Framebuffer reused;  // render_into over the previous case's (or this size's) image
    for (int threads : {1, 2, 3, 7}) {
        RenderOptions options;
        options.threads = threads;
        const Framebuffer mt = threads == 1 ? render(scene, options) : (render_into(reused, scene, options), reused);
        if (mt.color != fb.color || mt.depth != fb.depth) {
            std::cerr << name << ": " << threads << " threads (render_into) differ from render()\n";
            std::exit(1);
        }
    }
#endif
    if (traced) {
        auto t = render_traced(scene);
        if (!t) {
            std::cerr << name << ": " << t.error().reason << "\n";
            std::exit(1);
        }
        write(dir, name + "-traced", t->image);
    }
}

Scene shaded(Scene s, const Variant& v) {
    s.shading.method = v.method;
    s.shading.lighting = v.form;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: shadestep_snapshot DIR\n";
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);

    for (int size : {40, 400}) {
        for (const Variant& v : kVariants) {
            if (size == 400 && v.method == Method::color) continue;
            const NormalOption normals = v.method == Method::flat ? NormalOption::deck_face : NormalOption::deck_vertex;
            Scene s = shaded(deck_gaussian_scene(size, normals, v.method), v);
            const std::string base = "deck" + std::to_string(size) + "-" + v.name;
            shoot(dir, base + "-800", s, size == 40);
            s.viewport.width = 1920;
            s.viewport.height = 1080;
            shoot(dir, base + "-1920", s, false);
        }
    }
    for (const Variant& v : kVariants) shoot(dir, std::string("triangle-") + v.name, shaded(deck_triangle_scene(v.method), v), true);

    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        const Scene base = oracle::random_scene(seed);
        for (const Variant& v : kVariants) {
            const std::string name = "random" + std::to_string(seed) + "-" + v.name;
            Scene s = shaded(base, v);
            shoot(dir, name, s, seed <= 60);
            if (seed % 4 == 0) {
                Scene o = s;
                o.shading.interpolation = Interpolation::screen_linear;
                o.shading.flat_vertex = FlatVertex::centroid;
                shoot(dir, name + "-linear-centroid", o, false);
                o = s;
                o.shading.polygon_fill = PolygonFill::scanline;
                o.shading.flat_vertex = FlatVertex::first;
                o.depth_test = !o.depth_test;
                shoot(dir, name + "-scanline-first", o, false);
            }
        }
    }
    std::cout << "wrote " << g_written << " framebuffers to " << dir.string() << "\n";
    return 0;
}
