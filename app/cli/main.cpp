// shadestep: the command-line tool. Thin: parse arguments, call the core, write files.
// Exit codes: 0 success, 2 bad input (scene, arguments, output folder), 1 anything else.
#include "exercise_cmd.hpp"
#include "export.hpp"
#include "map_figure_cmd.hpp"
#include "moodle.hpp"
#include "gl_backend_select.hpp"
#include "png.hpp"
#include "trace_format.hpp"
#include "vertex_option.hpp"

#include "shadestep/atomic_file.hpp"
#include "shadestep/compare.hpp"
#include "shadestep/gl/gl_render.hpp"
#include "shadestep/gl/headless_context.hpp"
#include "shadestep/pixel_history.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"
#include "shadestep/ui/paths.hpp"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <vector>

#include <unistd.h>
#include <optional>
#include <regex>
#include <sstream>
#include <algorithm>
#include <string>

namespace fs = std::filesystem;
using namespace shadestep;

namespace {

using cli::fail;  // the CLI's one way to report bad input (export.hpp)
using cli::kExitBadInput;

// Options that override the scene file's "shading" and "viewport" sections.
struct SceneOverrides {
    std::string method, flat_vertex, interpolation, lighting, polygon_fill, size;

    void add_to(CLI::App* cmd) {
        cmd->add_option("--method", method, "flat | gouraud | phong | color (default: the scene's)");
        if (cmd->get_name() == "render")
            cmd->get_option("--method")->description(
                "core: flat | gouraud | phong | color (default: the scene's); real OpenGL (Mesa llvmpipe, headless): "
                "gl-flat | gl-smooth | gl-phong | gl-phong-clamped | gl-vertex-color");
        cmd->add_option("--flat-vertex", flat_vertex, "flat shading evaluation point: last (OpenGL's provoking vertex) | first | centroid");
        cmd->add_option("--interpolation", interpolation, "perspective (OpenGL) | screen-linear (the deck's formulas literally)");
        cmd->add_option("--lighting", lighting, "fixed-function | deck-shader | deck-shader-clamped");
        cmd->add_option("--polygon-fill", polygon_fill, "fan (as Mesa draws GL_POLYGON) | scanline (the deck's polygon algorithm)");
        cmd->add_option("--size", size, "viewport size WxH, e.g. 800x800");
    }

    // The OpenGL reference method asked for with --method gl-..., if any.
    std::optional<gl::GlMethod> gl_method() const {
        gl::GlMethod m;
        if (gl::parse_gl_method(method, &m)) return m;
        return std::nullopt;
    }

    // Apply to the scene; an unknown value is bad input (its reason: no file, no place).
    Result<bool> apply(Scene& s, bool allow_gl = false) const {
        const auto bad = [](std::string reason) { return reason_only(std::move(reason)); };
        if (!method.empty() && !(allow_gl && gl_method()) && !parse_method(method, &s.shading.method))
            return bad("unknown --method '" + method + "' (expected flat, gouraud, phong, color" +
                       (allow_gl ? ", gl-flat, gl-smooth, gl-phong, gl-phong-clamped, gl-vertex-color)" : ")"));
        if (!flat_vertex.empty() && !parse_flat_vertex(flat_vertex, &s.shading.flat_vertex))
            return bad("unknown --flat-vertex '" + flat_vertex + "' (expected last, first, centroid)");
        if (!interpolation.empty() && !parse_interpolation(interpolation, &s.shading.interpolation))
            return bad("unknown --interpolation '" + interpolation + "' (expected perspective, screen-linear)");
        if (!lighting.empty() && !parse_lighting_form(lighting, &s.shading.lighting))
            return bad("unknown --lighting '" + lighting + "' (expected fixed-function, deck-shader, deck-shader-clamped, phong-reflection)");
        if (!polygon_fill.empty() && !parse_polygon_fill(polygon_fill, &s.shading.polygon_fill))
            return bad("unknown --polygon-fill '" + polygon_fill + "' (expected fan, scanline)");
        if (!size.empty()) {
            static const std::regex wxh(R"(^([0-9]{1,5})x([0-9]{1,5})$)");
            std::smatch m;
            if (!std::regex_match(size, m, wxh)) return bad("--size '" + size + "': expected WxH, e.g. 800x600");
            const int w = std::stoi(m[1]), h = std::stoi(m[2]);
            if (w < 1 || h < 1 || w > 16384 || h > 16384) return bad("--size '" + size + "': each side must be 1..16384");
            s.viewport.width = w;
            s.viewport.height = h;
        }
        return true;
    }
};

// Input limits (shadestep/limits.hpp); the defaults are the core's.
struct LimitArgs {
    std::size_t max_polygons = Limits{}.max_polygons;
    std::uintmax_t max_file_mib = 0;  // 0: the defaults (64 MiB scene, 256 MiB OBJ)

    void add_to(CLI::App* cmd) {
        cmd->add_option("--max-polygons", max_polygons,
                        "refuse meshes with more polygons (or positions) than this (default " +
                            std::to_string(Limits{}.max_polygons) + ")")
            ->check(CLI::Range(std::size_t(1), std::size_t(1) << 31));
        cmd->add_option("--max-file-mib", max_file_mib,
                        "refuse scene and OBJ files larger than this many MiB (default 64 for scenes, 256 for OBJ)")
            ->check(CLI::Range(std::uintmax_t(1), std::uintmax_t(1) << 20));
    }
    Limits limits() const {
        Limits l;
        l.max_polygons = max_polygons;
        l.max_positions = max_polygons;
        if (max_file_mib > 0) l.max_scene_file_bytes = l.max_obj_file_bytes = max_file_mib << 20;
        return l;
    }
};

std::optional<std::pair<int, int>> parse_pair(const std::string& text) {
    static const std::regex xy(R"(^\s*(-?[0-9]{1,6})\s*,\s*(-?[0-9]{1,6})\s*$)");
    std::smatch m;
    if (!std::regex_match(text, m, xy)) return std::nullopt;
    return std::make_pair(std::stoi(m[1]), std::stoi(m[2]));
}

Result<bool> write_output(const std::string& path, const std::string& bytes) {
    if (path.empty() || path == "-") {
        std::cout << bytes;
        std::cout.flush();
        return true;
    }
    return io::write_file_atomic(path, bytes);
}

fs::path parent_or_dot(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

int run_render(const std::string& scene_path, const SceneOverrides& ov, const LimitArgs& lim, const std::string& out) {
    if (out.empty()) return fail("render: -o OUT.png is required");
    if (Result<bool> w = io::check_writable_dir(parent_or_dot(out)); !w) return fail(w.error());
    Result<Scene> scene = load_scene(scene_path, lim.limits());
    if (!scene) return fail(scene.error());
    if (Result<bool> applied = ov.apply(*scene, true); !applied) return fail(applied.error());
    Framebuffer image;
    std::string what;
    if (const auto glm = ov.gl_method()) {
        Result<Framebuffer> gl_image = gl::gl_render(*scene, *glm);
        if (!gl_image) return fail(gl_image.error());
        image = std::move(*gl_image);
        what = std::string(gl::to_string(*glm)) + ", OpenGL through " + gl::backend_label();
    } else {
        image = render(*scene);
        what = to_string(scene->shading.method);
    }
    if (Result<bool> w = io::write_png(out, image); !w) return fail(w.error());
    std::cout << "wrote " << out << " (" << image.width << "x" << image.height << ", " << what << ", "
              << scene->mesh.polygons.size() << " polygons)\n";
    return 0;
}

// The core's method against its OpenGL twin, pixel by pixel.
int run_compare(const std::string& scene_path, const SceneOverrides& ov, const LimitArgs& lim, const std::string& diff_out) {
    if (!diff_out.empty())
        if (Result<bool> w = io::check_writable_dir(parent_or_dot(diff_out)); !w) return fail(w.error());
    Result<Scene> scene = load_scene(scene_path, lim.limits());
    if (!scene) return fail(scene.error());
    if (Result<bool> applied = ov.apply(*scene); !applied) return fail(applied.error());
    // The core's Phong is compared with the deck's GLSL shader unless another lighting form is asked for.
    if (scene->shading.method == Method::phong && ov.lighting.empty()) scene->shading.lighting = LightingForm::deck_shader;
    Result<gl::GlMethod> twin = gl::gl_method_for(*scene);
    if (!twin) return fail(twin.error());
    const Framebuffer core = render(*scene);
    Result<Framebuffer> gl_image = gl::gl_render(*scene, *twin);
    if (!gl_image) return fail(gl_image.error());
    // Exact coverage of both: each draws the scene once more with alpha 1 on a clear alpha of 0.
    const PixelMask core_cov = core_coverage(*scene);
    Result<Framebuffer> gl_cov_image = gl::gl_render(coverage_scene(*scene), gl::GlMethod::gl_vertex_color);
    if (!gl_cov_image) return fail(gl_cov_image.error());
    const PixelMask gl_cov = coverage_from_alpha(*gl_cov_image, 0);
    CompareOptions opt;
    opt.coverage_a = &core_cov;
    opt.coverage_b = &gl_cov;
    const CompareStats st = compare_images(core, *gl_image, to_rgba8(scene->clear_color), opt);
    std::printf("scene: %s\ncore: %s (%s, %s)  vs  OpenGL: %s (Mesa llvmpipe through %s)\n", scene->name.c_str(),
                to_string(scene->shading.method), to_string(scene->shading.lighting), to_string(scene->shading.interpolation),
                gl::to_string(*twin), gl::backend_label());
    std::printf("pixels compared:      %zu (drawn by both)\n", st.pixels_compared);
    std::printf("exactly equal:        %zu (%.4f%%)\n", st.pixels_equal, 100.0 * st.equal_fraction());
    std::printf("max channel error:    %d/255\n", st.max_abs_error);
    std::printf("mean channel error:   %.6f/255\n", st.mean_abs_error);
    std::printf("off by 1: %zu, by 2: %zu, by more: %zu\n", st.error_histogram[1], st.error_histogram[2],
                st.pixels_over(2));
    std::printf("coverage mismatches:  %zu of %zu covered pixels (%.4f%%)\n", st.coverage_mismatches, st.covered_either,
                100.0 * st.coverage_mismatch_fraction());
    if (!diff_out.empty()) {
        if (Result<bool> w = io::write_png(diff_out, diff_heat_map(core, *gl_image, opt)); !w) return fail(w.error());
        std::printf("wrote %s (heat map: black = equal, cyan = 1/255, ... magenta >= 128/255, white = drawn by one only)\n",
                    diff_out.c_str());
    }
    return 0;
}

struct TraceArgs {
    std::string pixel;
    int scanline = -1;
    long long polygon = -1;
    std::string format = "json";
    std::string out;
    std::size_t max_mib = 1024;
    bool history = false;
    std::vector<std::string> vertices;  // --vertex K=X,Y (vertex_option.hpp)
};

int run_trace(const std::string& scene_path, const SceneOverrides& ov, const LimitArgs& lim, const TraceArgs& a) {
    const int chosen = int(!a.pixel.empty()) + int(a.scanline >= 0) + int(a.polygon >= 0);
    if (chosen != 1) return fail("trace: give exactly one of --pixel X,Y, --scanline Y, --polygon K");
    if (a.format != "json" && a.format != "csv") return fail("trace: --format must be json or csv");
    if (!a.out.empty() && a.out != "-")
        if (Result<bool> w = io::check_writable_dir(parent_or_dot(a.out)); !w) return fail(w.error());
    Result<Scene> scene = load_scene(scene_path, lim.limits());
    if (!scene) return fail(scene.error());
    if (Result<bool> applied = ov.apply(*scene); !applied) return fail(applied.error());
    const Viewport& vp = scene->viewport;

    TraceFilter filter;
    filter.max_bytes = a.max_mib << 20;
    if (!a.pixel.empty()) {
        const auto xy = parse_pair(a.pixel);
        if (!xy) return fail("trace: --pixel '" + a.pixel + "': expected X,Y");
        if (xy->first < vp.x || xy->first >= vp.x + vp.width || xy->second < vp.y || xy->second >= vp.y + vp.height)
            return fail("trace: pixel " + a.pixel + " is outside the " + std::to_string(vp.width) + "x" +
                        std::to_string(vp.height) + " viewport");
        filter.column = xy->first;
        filter.row = xy->second;
    } else if (a.scanline >= 0) {
        if (a.scanline < vp.y || a.scanline >= vp.y + vp.height)
            return fail("trace: scanline " + std::to_string(a.scanline) + " is outside the viewport (rows " +
                        std::to_string(vp.y) + ".." + std::to_string(vp.y + vp.height - 1) + ")");
        filter.row = a.scanline;
    } else {
        if (std::size_t(a.polygon) >= scene->mesh.polygons.size())
            return fail("trace: polygon " + std::to_string(a.polygon) + " does not exist (the mesh has " +
                        std::to_string(scene->mesh.polygons.size()) + ")");
        filter.polygon = std::uint32_t(a.polygon);
    }
    const std::optional<std::uint32_t> focus_polygon = filter.polygon;
    std::optional<std::pair<int, int>> focus_pixel;
    if (filter.column) focus_pixel = std::make_pair(*filter.column, *filter.row);
    if (Result<bool> moved = cli::apply_vertex_options(*scene, a.vertices, scene_path, focus_polygon, focus_pixel); !moved)
        return fail(moved.error());
    if (a.history) {
        if (a.pixel.empty()) return fail("trace: --history needs --pixel X,Y");
        if (a.format != "json") return fail("trace: --history prints JSON only (leave out --format csv)");
        Result<PixelHistory> history = pixel_history(*scene, *filter.column, *filter.row);
        if (!history) return fail(history.error());
        if (Result<bool> w = write_output(a.out, io::history_to_json(*history, scene->name)); !w) return fail(w.error());
        return 0;
    }
    Result<Traced> traced = render_traced(*scene, filter);
    if (!traced) return fail(traced.error());
    const Recording& rec = traced->recording;
    if (rec.pixels.empty()) std::cerr << "shadestep: note: no pixel of the scene matches the trace\n";
    const std::string text = a.format == "json" ? io::trace_to_json(rec, scene->name) : io::trace_to_csv(rec);
    if (Result<bool> w = write_output(a.out, text); !w) return fail(w.error());
    return 0;
}

// The lessons folder (ui/paths.hpp): this source tree's when run from the build tree it was
// configured as, else the installed <prefix>/share/shadestep/lessons. When neither exists, the
// installed place, so that the error names where the lessons were looked for.
fs::path find_lessons_dir() {
    const fs::path exe_dir = ui::executable_dir();
    if (std::optional<fs::path> dir = ui::find_lessons_dir(exe_dir)) return *dir;
    return ui::lesson_dirs(exe_dir).back();
}

// `shadestep` with no arguments, or `shadestep view ...`, runs the window app, a separate
// executable beside this one: it links GLFW and the system's libGL, while this one links a
// headless backend (libOSMesa, or GLVND's libEGL + libOpenGL), and one process must not mix them.
int exec_viewer(int argc, char** argv, int first_arg) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    const fs::path viewer = (ec ? fs::path(argv[0]).parent_path() : self.parent_path()) / "shadestep-view";
    std::vector<char*> args;
    std::string name = viewer.string();
    args.push_back(name.data());
    for (int i = first_arg; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    ::execv(viewer.c_str(), args.data());
    return fail("cannot start the visualizer " + viewer.string() + ": " + std::strerror(errno) +
                " (headless: use shadestep render)");
}

// --lang: pt | en.
bool parse_lang(const std::string& l, Language* out) {
    if (l == "pt") return *out = Language::pt, true;
    if (l == "en") return *out = Language::en, true;
    return false;
}

// `shadestep export`: its options as typed, then checked into cli::ExportOptions.
struct ExportArgs {
    std::vector<std::string> lessons;
    std::string out, size, lang = "pt", format = "svg,pdf,png", kind;
    bool no_deck = false, moodle = false, beamer = false, frames = false, no_title = false, no_caption = false;
    std::uint64_t seed = 0;
    std::size_t variants = 10, step = 0;
    CLI::App* add_to(CLI::App& app) {
        CLI::App* cmd = app.add_subcommand(
            "export", "Write every lesson step's figures and traces, the deck's own figures, and an index.html (headless)");
        cmd->add_option("lessons", lessons, "lesson files (default: every lesson in lessons/)");
        cmd->add_option("--out", out, "output folder (created if missing)")->required();
        cmd->add_option("--size", size,
                        "figure size: slide (a 16:9 Beamer frame; default with --beamer), inset (beside text in a frame), "
                        "column (a handout column), handout (an A4 page's width), 16:9 (1920x1080, default), 4:3 or WxH");
        cmd->add_flag("--beamer", beamer, "also write the Beamer deck DIR/slides-LL.tex (one frame per step; implies --no-title --no-caption)");
        cmd->add_flag("--frames", frames, "with --beamer: write only the frames, DIR/frames-LL.tex, to \\input into your own deck");
        cmd->add_flag("--no-title", no_title, "figures without their own title line");
        cmd->add_flag("--no-caption", no_caption, "figures without their caption box");
        cmd->add_option("--step", step, "only step N (from 1) of each lesson")->check(CLI::PositiveNumber);
        cmd->add_option("--kind", kind, "only the figures of this kind (stage, wireframe, vectors, profile, compare, mach-ramp, mach-staircase)");
        cmd->add_option("--format", format, "figure formats, comma-separated: svg, pdf, png (default all three)");
        cmd->add_option("--lang", lang, "pt (Brazilian Portuguese, the deck's language) | en");
        cmd->add_flag("--no-deck-figures", no_deck, "leave out the deck's own figures (deck/)");
        cmd->add_option("--seed", seed, "the seed of the exercise handouts and answer keys (default 0: the steps' own pixels)");
        cmd->add_flag("--moodle", moodle,
                      "write only the Moodle XML question banks, DIR/<lesson>/moodle-pt.xml and moodle-en.xml (no figures)");
        cmd->add_option("--variants", variants, "--moodle: questions per exercise, seeds 0 to N-1 (default 10)")
            ->check(CLI::Range(std::size_t(1), cli::kMaxMoodleVariants));
        return cmd;
    }
};

int start_export(const ExportArgs& a) {
    cli::ExportOptions eo;
    eo.lessons_dir = find_lessons_dir();
    // A lesson given by name only (01-illumination.json) that is not in the current folder is
    // the lessons folder's, so an installed shadestep exports its own lessons from anywhere.
    for (const std::string& l : a.lessons) {
        std::error_code ec;
        const bool here = fs::exists(l, ec) || fs::path(l).has_parent_path();
        eo.lessons.push_back(here ? fs::path(l) : eo.lessons_dir / l);
    }
    eo.out = a.out;
    Result<fig::FigureSize> size = fig::parse_figure_size(a.size.empty() ? (a.beamer ? "slide" : "16:9") : a.size);
    if (!size) return fail("export: --size " + size.error().reason);
    eo.size = *size;
    eo.formats.clear();
    std::stringstream list(a.format);
    for (std::string item; std::getline(list, item, ',');) {
        const Result<figure::Format> f = figure::parse_format(item);
        if (!f) return fail("export: --format '" + a.format + "': expected a list of svg, pdf, png");
        if (std::find(eo.formats.begin(), eo.formats.end(), *f) == eo.formats.end()) eo.formats.push_back(*f);
    }
    if (eo.formats.empty()) return fail("export: --format '" + a.format + "': expected a list of svg, pdf, png");
    if (!parse_lang(a.lang, &eo.lang)) return fail("export: --lang must be pt or en, got '" + a.lang + "'");
    eo.deck_figures = !a.no_deck;
    eo.seed = a.seed;
    eo.moodle = a.moodle;
    eo.variants = a.variants;
    if (a.frames && !a.beamer) return fail("export: --frames writes the Beamer frames only: give --beamer too");
    eo.beamer = a.beamer;
    eo.frames_only = a.frames;
    eo.title = !a.no_title && !a.beamer;
    eo.caption = !a.no_caption && !a.beamer;
    eo.step = a.step;
    if (!a.kind.empty()) {
        FigureKind k{};
        if (!parse_figure_kind(a.kind, &k))
            return fail("export: unknown --kind '" + a.kind + "' (expected stage, wireframe, vectors, profile, compare, mach-ramp, mach-staircase)");
        eo.kind = k;
    }
    return cli::run_export(eo);
}

// `shadestep exercise`: its options as typed, then checked into cli::ExerciseOptions.
struct ExerciseArgs {
    std::string lesson, lang = "pt", answer;
    std::size_t step = 0;
    std::uint64_t seed = 0;
    bool hints = false, key = false, list = false;
    CLI::Option* answer_opt = nullptr;
    CLI::Option* step_opt = nullptr;
    CLI::App* add_to(CLI::App& app) {
        CLI::App* cmd = app.add_subcommand(
            "exercise", "Print a lesson's exercise with a seed's numbers, or check an answer (exit 0 right, 1 wrong, 2 malformed)");
        cmd->add_option("lesson", lesson, "lesson file (a bare name is looked for in the lessons folder)")->required();
        step_opt = cmd->add_option("--step", step,
                                   "the step, counted from 1 as the window's \"Passo 2 de 5\" (default: the first step with an exercise)");
        cmd->add_option("--seed", seed, "the variant: 0 (default) is the step's own pixel or row; any other picks one of its variants");
        cmd->add_option("--lang", lang, "pt (default; decimal comma) | en");
        answer_opt = cmd->add_option("--answer", answer,
                                     "check this answer (0,460 or 0.460) and print the window's message; exit 0 right, 1 wrong, 2 malformed");
        cmd->add_flag("--hints", hints, "also print the hints (the last one is the formula with the numbers, up to \"= ?\")");
        cmd->add_flag("--key", key, "also print the answer and the worked formula with it (for the lecturer)");
        cmd->add_flag("--list", list, "list every exercise of the lesson (its --step, id, what it asks) instead");
        return cmd;
    }
};

int start_exercise(const ExerciseArgs& a) {
    cli::ExerciseOptions eo;
    std::error_code ec;
    const bool here = fs::exists(a.lesson, ec) || fs::path(a.lesson).has_parent_path();
    eo.lesson = here ? fs::path(a.lesson) : find_lessons_dir() / a.lesson;
    if (a.step_opt->count() > 0) eo.step = a.step;
    eo.seed = a.seed;
    if (!parse_lang(a.lang, &eo.lang)) return fail("exercise: --lang must be pt or en, got '" + a.lang + "'");
    if (a.answer_opt->count() > 0) eo.answer = a.answer;
    eo.hints = a.hints;
    eo.key = a.key;
    eo.list = a.list;
    return cli::run_exercise(eo);
}

// `shadestep figure`: its options as typed, then checked into cli::FigureOptions.
struct FigureArgs {
    std::string scene, kind = "stage", pixel, method, lang = "pt", size = "16:9", out, title, quantity, methods;
    std::vector<std::string> vertices;  // --vertex K=X,Y (vertex_option.hpp)
    int scanline = -1;
    long long polygon = -1;
    bool perceived = false;
    CLI::App* add_to(CLI::App& app) {
        CLI::App* cmd = app.add_subcommand(
            "figure", "Draw one lesson figure of your own scene (stage, wireframe, vectors, profile, compare, map) as SVG, PDF or PNG");
        cmd->add_option("scene", scene, "scene file (JSON)")->required();
        cmd->add_option("--kind", kind, "stage | wireframe | vectors | profile | compare | mach-ramp | mach-staircase | map (default stage)");
        cmd->add_option("--quantity", quantity,
                        "--kind map: N.L | N.H | N.H^ns | diffuse | specular | kaIa | clamp | w4 | gouraud-phong (any two methods); "
                        "a colour term, clamp or difference may end in .r, .g or .b");
        cmd->add_option("--pixel", pixel, "X,Y: the pixel p (window coordinates, origin bottom-left)");
        cmd->add_option("--scanline", scanline, "row Y: the scanline");
        cmd->add_option("--polygon", polygon, "polygon index K (0-based)");
        cmd->add_option("--vertex", vertices, cli::kVertexOptionHelp);
        cmd->add_option("--method", method, "flat | gouraud | phong | color (default: the scene's)");
        cmd->add_option("--methods", methods,
                        "--kind compare: the tiles, comma-separated: flat, gouraud, phong, color, and opengl for OpenGL's image and "
                        "the difference map (e.g. flat,gouraud,phong,opengl); --kind profile: the curves");
        cmd->add_flag("--perceived", perceived,
                      "--kind profile: also draw each method's perceived brightness (the lateral-inhibition model, dashed) on any "
                      "scene and row (default: only on Mach-band steps)");
        cmd->add_option("--lang", lang, "pt | en (every word and number: decimal comma in pt)");
        cmd->add_option("--size", size, "16:9 (default) | 4:3 | column | WxH");
        cmd->add_option("--title", title, "a title line at the top (default: none)");
        cmd->add_option("-o,--output", out, "FIG.svg, FIG.pdf or FIG.png (the extension picks the format; written atomically)")->required();
        return cmd;
    }
};

// --kind map: the term map of --quantity over the whole image (map_figure_cmd.hpp).
int start_map_figure(const FigureArgs& a) {
    if (!a.pixel.empty() || a.scanline >= 0 || a.polygon >= 0)
        return fail("figure: --kind map draws the whole image: --pixel, --scanline and --polygon do not apply");
    if (!a.vertices.empty()) return fail("figure: --vertex is not taken by --kind map (trace and the other kinds take it)");
    cli::MapFigureOptions mo;
    mo.scene = a.scene;
    mo.quantity = a.quantity;
    if (!a.method.empty()) {
        Method m;
        if (!parse_method(a.method, &m)) return fail("figure: unknown --method '" + a.method + "' (expected flat, gouraud, phong, color)");
        mo.method = m;
    }
    if (!parse_lang(a.lang, &mo.lang)) return fail("figure: --lang must be pt or en, got '" + a.lang + "'");
    Result<fig::FigureSize> size = fig::parse_figure_size(a.size);
    if (!size) return fail("figure: --size " + size.error().reason);
    mo.size = *size;
    mo.out = a.out;
    mo.title = a.title;
    return cli::run_map_figure(mo);
}

int start_figure(const FigureArgs& a) {
    if (a.kind == "map") return start_map_figure(a);
    if (!a.quantity.empty()) return fail("figure: --quantity is for --kind map");
    cli::FigureOptions fo;
    fo.scene = a.scene;
    if (!parse_figure_kind(a.kind, &fo.kind))
        return fail("figure: unknown --kind '" + a.kind + "' (expected stage, wireframe, vectors, profile, compare, mach-ramp, mach-staircase, map)");
    const int chosen = int(!a.pixel.empty()) + int(a.scanline >= 0) + int(a.polygon >= 0);
    if (chosen > 1) return fail("figure: give at most one of --pixel X,Y, --scanline Y, --polygon K");
    if (!a.pixel.empty()) {
        const auto xy = parse_pair(a.pixel);
        if (!xy) return fail("figure: --pixel '" + a.pixel + "': expected X,Y");
        fo.focus.kind = FocusKind::pixel;
        fo.focus.x = xy->first;
        fo.focus.y = xy->second;
    } else if (a.scanline >= 0) {
        fo.focus.kind = FocusKind::scanline;
        fo.focus.y = a.scanline;
    } else if (a.polygon >= 0) {
        if (a.polygon > 0xFFFFFFFFLL) return fail("figure: --polygon " + std::to_string(a.polygon) + " does not exist");
        fo.focus.kind = FocusKind::polygon;
        fo.focus.polygon = std::uint32_t(a.polygon);
    }
    if (!a.method.empty()) {
        Method m;
        if (!parse_method(a.method, &m)) return fail("figure: unknown --method '" + a.method + "' (expected flat, gouraud, phong, color)");
        fo.method = m;
    }
    if (!parse_lang(a.lang, &fo.lang)) return fail("figure: --lang must be pt or en, got '" + a.lang + "'");
    Result<fig::FigureSize> size = fig::parse_figure_size(a.size);
    if (!size) return fail("figure: --size " + size.error().reason);
    fo.size = *size;
    fo.out = a.out;
    fo.title = a.title;
    if (!a.methods.empty()) {
        if (fo.kind != FigureKind::compare && fo.kind != FigureKind::profile) return fail("figure: --methods is for --kind compare or profile");
        fo.opengl = false;
        std::stringstream list(a.methods);
        for (std::string item; std::getline(list, item, ',');) {
            Method m;
            if (item == "opengl" && fo.kind == FigureKind::compare) fo.opengl = true;
            else if (parse_method(item, &m)) fo.methods.push_back(m);
            else
                return fail("figure: --methods '" + item + "': expected flat, gouraud, phong, color" +
                            (fo.kind == FigureKind::compare ? " or opengl" : ""));
        }
        if (fo.methods.empty()) return fail("figure: --methods names no method (flat, gouraud, phong, color)");
    }
    if (a.perceived) {
        if (fo.kind != FigureKind::profile) return fail("figure: --perceived is for --kind profile");
        fo.perceived = true;
    }
    fo.vertices = a.vertices;
    return cli::run_figure(fo);
}

}  // namespace

int main(int argc, char** argv) {
    // SHADESTEP_GL=osmesa|egl: hand over to this build's CLI for that backend, if it is not this one.
    if (std::optional<int> code = cli::follow_gl_choice(argc, argv)) return *code;
    if (argc == 1) return exec_viewer(argc, argv, 1);
    if (std::string(argv[1]) == "view") return exec_viewer(argc, argv, 2);
    // Options with no subcommand ("shadestep --screenshot-dir DIR", "--presentation"): the window's.
    if (const std::string first = argv[1]; first.size() > 1 && first[0] == '-' && first != "-h" && first != "--help" && first != "--version")
        return exec_viewer(argc, argv, 1);

    CLI::App app{"shadestep: how a polygon's pixels get their colour (flat, Gouraud, Phong), step by step, as OpenGL computes it.\n"
                 "  shadestep                      open the visualizer on the first lesson\n"
                 "  shadestep view LESSON.json     open the visualizer on a lesson (its lesson panel)\n"
                 "  shadestep view SCENE.json      open the visualizer on a bare scene"};
    app.require_subcommand(1);

    // `view` runs before this parser (exec_viewer above); listed here so --help names it.
    app.add_subcommand("view", "Open the visualizer window on a lesson or a scene (shadestep view --help: its options)");

    std::string scene_path;
    SceneOverrides ov;

    CLI::App* render_cmd = app.add_subcommand("render", "Render a scene file with the core rasterizer to a PNG");
    render_cmd->add_option("scene", scene_path, "scene file (JSON)")->required();
    std::string out_png;
    render_cmd->add_option("-o,--output", out_png, "output PNG (written atomically)")->required();
    ov.add_to(render_cmd);

    CLI::App* trace_cmd = app.add_subcommand("trace", "Print the deck's quantities (x4, x5, I4, I5, N4, N5, Ip, Np...) for a pixel, scanline or polygon");
    trace_cmd->add_option("scene", scene_path, "scene file (JSON)")->required();
    TraceArgs targs;
    trace_cmd->add_option("--pixel", targs.pixel, "X,Y in window coordinates (origin bottom-left)");
    trace_cmd->add_option("--scanline", targs.scanline, "row Y (origin bottom-left)");
    trace_cmd->add_option("--polygon", targs.polygon, "polygon index K in the scene's mesh (0-based)");
    trace_cmd->add_option("--format", targs.format, "json (everything) | csv (one row per pixel)");
    trace_cmd->add_flag("--history", targs.history,
                        "with --pixel: every polygon whose box covers the pixel and what happened to it (JSON)");
    trace_cmd->add_option("--vertex", targs.vertices, cli::kVertexOptionHelp);
    trace_cmd->add_option("-o,--output", targs.out, "output file (default: standard output)");
    trace_cmd->add_option("--max-recording-mib", targs.max_mib, "stop with an error if the recording needs more memory (default 1024)")
        ->check(CLI::Range(std::size_t(1), std::size_t(1) << 20));
    ov.add_to(trace_cmd);

    CLI::App* compare_cmd = app.add_subcommand(
        "compare", "Render with the core and with real OpenGL (its twin method) and compare pixel by pixel");
    compare_cmd->add_option("scene", scene_path, "scene file (JSON)")->required();
    std::string diff_png;
    compare_cmd->add_option("-o,--output", diff_png, "write the difference heat map to this PNG");
    ov.add_to(compare_cmd);

    LimitArgs lim;
    for (CLI::App* cmd : {render_cmd, trace_cmd, compare_cmd}) lim.add_to(cmd);

    ExportArgs export_args;
    CLI::App* export_cmd = export_args.add_to(app);
    FigureArgs figure_args;
    CLI::App* figure_cmd = figure_args.add_to(app);
    ExerciseArgs exercise_args;
    CLI::App* exercise_cmd = exercise_args.add_to(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::string what = e.what();
        return fail(what + " (see shadestep --help)");
    }
    if (render_cmd->parsed()) return run_render(scene_path, ov, lim, out_png);
    if (trace_cmd->parsed()) return run_trace(scene_path, ov, lim, targs);
    if (compare_cmd->parsed()) return run_compare(scene_path, ov, lim, diff_png);
    if (export_cmd->parsed()) return start_export(export_args);
    if (figure_cmd->parsed()) return start_figure(figure_args);
    if (exercise_cmd->parsed()) return start_exercise(exercise_args);
    return fail("no command given (see shadestep --help)");
}
