#include "export.hpp"
#include "vertex_option.hpp"

#include "beamer.hpp"
#include "exercise_words.hpp"
#include "export_manifest.hpp"
#include "handout.hpp"
#include "markup.hpp"
#include "moodle.hpp"
#include "png.hpp"
#include "trace_format.hpp"

#include "shadestep/atomic_file.hpp"
#include "shadestep/compare.hpp"
#include "shadestep/gl/gl_render.hpp"
#include "figure_file.hpp"
#include "figures/describe.hpp"
#include "figures/figures.hpp"
#include "figures/image_figure.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace shadestep::cli {

int fail(const std::string& message) {
    std::cerr << "shadestep: " << message << "\n";
    return kExitBadInput;
}
int fail(const InputError& error) { return fail(error.message()); }

namespace {

// Paragraphs of a narrative: blank lines separate them, single newlines are line breaks.
std::string html_paragraphs(const std::string& text) {
    std::string out = "<p>", esc = html_escape(text);
    for (std::size_t i = 0; i < esc.size(); ++i) {
        if (esc[i] == '\n' && i + 1 < esc.size() && esc[i + 1] == '\n') {
            out += "</p>\n<p>";
            ++i;
        } else if (esc[i] == '\n') {
            out += "<br>";
        } else {
            out += esc[i];
        }
    }
    return out + "</p>";
}

// Nearest-neighbour enlargement by an integer factor, so a 16x12 lesson render stays crisp on a slide.
Framebuffer enlarge(const Framebuffer& src, int max_w, int max_h) {
    const int k = std::max(1, std::min(max_w / std::max(1, src.width), max_h / std::max(1, src.height)));
    if (k == 1) return src;
    Framebuffer out(src.width * k, src.height * k, Rgba8{});
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) out.at(x, y) = src.at(x / k, y / k);
    return out;
}

// Images side by side on a white strip with a gap.
Framebuffer side_by_side(const std::vector<const Framebuffer*>& images, int gap) {
    int w = gap * int(images.size() - 1), h = 0;
    for (const Framebuffer* f : images) {
        w += f->width;
        h = std::max(h, f->height);
    }
    Framebuffer out(w, h, Rgba8{255, 255, 255, 255});
    int x0 = 0;
    for (const Framebuffer* f : images) {
        for (int y = 0; y < f->height; ++y)
            for (int x = 0; x < f->width; ++x) out.at(x0 + x, y) = f->at(x, y);
        x0 += f->width + gap;
    }
    return out;
}

// Writes files under the output folder (creating subfolders), atomically.
struct Writer {
    fs::path out;
    Result<bool> write(const fs::path& rel, const std::string& bytes) const {
        std::error_code ec;
        fs::create_directories((out / rel).parent_path(), ec);
        return io::write_file_atomic(out / rel, bytes);
    }
    Result<bool> png(const fs::path& rel, const Framebuffer& image) const { return write(rel, io::encode_png(image)); }
};

// --- The deck's own figures -----------------------------------------------------------------------

struct DeckFigure {
    const char* file;      // under deck/
    const char* slide;     // which slide it stands for (the deck's words)
    const char* caption_pt;
    const char* caption_en;
    const char* scene;     // in lessons/scenes/ ("" for the deck's Gaussian built in C++)
    std::vector<gl::GlMethod> methods;  // one image, or several side by side
    int gaussian = 0;      // > 0: deck_gaussian_scene(gaussian, normals) (equal to lessons/scenes/deck-gaussian-N.json)
    NormalOption normals = NormalOption::deck_vertex;
};

std::vector<DeckFigure> deck_figures() {
    using gl::GlMethod;
    return {
        {"gouraud-problems-a-wireframe.png", "Rendering de Superfície: Gouraud shading — (a) wireframe",
         "(a) wireframe: as arestas dos polígonos.", "(a) wireframe: the polygons' edges.", "low-sphere.json",
         {GlMethod::gl_wireframe}},
        {"gouraud-problems-b-flat.png", "Rendering de Superfície: Gouraud shading — (b) flat shading",
         "(b) flat shading: uma cor por polígono (o vértice provocante do OpenGL).",
         "(b) flat shading: one colour per polygon (OpenGL's provoking vertex).", "low-sphere.json", {GlMethod::gl_flat}},
        {"gouraud-problems-c-gouraud.png", "Rendering de Superfície: Gouraud shading — (c) Gouraud shading",
         "(c) Gouraud shading: intensidades interpoladas; o brilho tem formato estranho.",
         "(c) Gouraud shading: interpolated intensities; the highlight has an odd shape.", "low-sphere.json",
         {GlMethod::gl_smooth}},
        {"gaussian-40-one-normal-per-face.png", "Um vetor normal por face: tonalização da face é constante",
         "Gaussiana 40x40, um vetor normal por face (o primeiro programa do deck, ainda em GL_SMOOTH).",
         "Gaussian 40x40, one normal per face (the deck's first program, still GL_SMOOTH).", "",
         {GlMethod::gl_smooth}, 40, NormalOption::deck_face},
        {"gaussian-40-one-normal-per-vertex.png", "Um vetor normal por vértice: a tonalização da face é contínua",
         "Gaussiana 40x40, um vetor normal por vértice: a reflexão especular é ruim.",
         "Gaussian 40x40, one normal per vertex: poor specular reflection.", "",
         {GlMethod::gl_smooth}, 40},
        {"gaussian-400-one-normal-per-vertex.png", "Melhorando a qualidade da reflexão especular: matriz com 400x400 faces",
         "Gaussiana 400x400, um vetor normal por vértice.", "Gaussian 400x400, one normal per vertex.",
         "", {GlMethod::gl_smooth}, 400},
        {"glsl-phong-40.png", "Phong Shader GLSL: melhorando a reflexão especular usando GLSL",
         "Gaussiana 40x40 com os shaders de Phong do deck (por fragmento).",
         "Gaussian 40x40 with the deck's Phong shaders (per fragment).", "", {GlMethod::gl_phong}, 40},
        {"per-vertex-vs-per-fragment.png", "OpenGL Shading Language: shading por vértices (esquerda) e por fragmentos (direita)",
         "À esquerda, iluminação por vértice (Gouraud); à direita, por fragmento (o shader de Phong do deck).",
         "Left: lighting per vertex (Gouraud); right: per fragment (the deck's Phong shader).", "",
         {GlMethod::gl_smooth, GlMethod::gl_phong}, 40},
        {"vertex-color.png", "Shaders: a cor do pixel é dada pela posição de um vértice (Resultado)",
         "vertex_color: a posição do vértice como cor, interpolada entre os vértices.",
         "vertex_color: the vertex position as a colour, interpolated between vertices.", "",
         {GlMethod::gl_vertex_color}, 40},
    };
}

// A deck figure's frame title: short enough for one line of a 16:9 frame (the slide's own title
// is the figure's title and its HTML heading).
std::string deck_frame_title(const std::string& file, Language lang) {
    static const struct {
        const char* file;
        const char* pt;
        const char* en;
    } titles[] = {
        {"gouraud-problems-a-wireframe.png", "Problemas do Gouraud: (a) wireframe", "Gouraud's problems: (a) wireframe"},
        {"gouraud-problems-b-flat.png", "Problemas do Gouraud: (b) flat shading", "Gouraud's problems: (b) flat shading"},
        {"gouraud-problems-c-gouraud.png", "Problemas do Gouraud: (c) Gouraud shading", "Gouraud's problems: (c) Gouraud shading"},
        {"gaussian-40-one-normal-per-face.png", "Um vetor normal por face", "One normal per face"},
        {"gaussian-40-one-normal-per-vertex.png", "Um vetor normal por vértice", "One normal per vertex"},
        {"gaussian-400-one-normal-per-vertex.png", "Reflexão especular com 400x400 faces", "Specular reflection with 400x400 faces"},
        {"glsl-phong-40.png", "Phong shader GLSL", "The GLSL Phong shader"},
        {"per-vertex-vs-per-fragment.png", "Shading por vértices e por fragmentos", "Shading per vertex and per fragment"},
        {"vertex-color.png", "A cor do pixel dada pela posição do vértice", "The pixel's colour from the vertex position"},
    };
    for (const auto& t : titles)
        if (file == t.file) return lang == Language::pt ? t.pt : t.en;
    return file;
}

// The core's method for an OpenGL method (to report how closely the core reproduces the figure).
std::optional<Method> core_twin(gl::GlMethod m, Scene* scene) {
    switch (m) {
        case gl::GlMethod::gl_flat: return Method::flat;
        case gl::GlMethod::gl_smooth: return Method::gouraud;
        case gl::GlMethod::gl_phong: scene->shading.lighting = LightingForm::deck_shader; return Method::phong;
        case gl::GlMethod::gl_phong_clamped: scene->shading.lighting = LightingForm::deck_shader_clamped; return Method::phong;
        case gl::GlMethod::gl_vertex_color: return Method::color;
        case gl::GlMethod::gl_wireframe: return std::nullopt;
    }
    return std::nullopt;
}

// OpenGL's image of a scene for the compare figure (its twin method; Phong compared with the
// deck's GLSL shader as `shadestep compare` does). None when the method has no twin.
fig::ReferenceFn gl_reference() {
    return [](const Scene& scene) -> std::optional<fig::Reference> {
        Scene s = scene;
        if (s.shading.method == Method::phong && s.shading.lighting == LightingForm::fixed_function) return std::nullopt;
        Result<gl::GlMethod> twin = gl::gl_method_for(s);
        if (!twin) return std::nullopt;
        Result<Framebuffer> img = gl::gl_render(s, *twin);
        if (!img) return std::nullopt;
        return fig::Reference{std::move(*img), gl::to_string(*twin)};
    };
}

Lesson single_step_lesson_for(const Scene& scene, const Focus& focus, Method method) {
    Scene s = scene;
    s.shading.method = method;
    return fig::single_step_lesson(s, focus, method);
}

// A lesson's text inside a LaTeX comment: on one line, so that nothing of it leaves the comment.
std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

// A frame's caption with the figure's key numbers (describe_figure's key) when they are short
// enough for one more line.
std::string with_numbers(const std::string& caption, const fig::FigureDescription& d) {
    constexpr std::size_t kShortNumbers = 110;  // characters: about one line of \small text across a 16:9 frame
    const std::string n = d.key_text();
    return n.empty() || n.size() > kShortNumbers ? caption : caption + " " + n + ".";
}

// What each figure kind shows, for captions.
std::string figure_caption(FigureKind k, Language lang) {
    const bool pt = lang == Language::pt;
    switch (k) {
        case FigureKind::stage: return pt ? "A grade de pixels com o polígono 1 2 3, a scanline com os pontos 4 e 5, o pixel p e os valores do passo."
                                          : "The pixel grid with polygon 1 2 3, the scanline with points 4 and 5, pixel p and the step's values.";
        case FigureKind::wireframe: return pt ? "(a) wireframe: as arestas da malha." : "(a) wireframe: the mesh's edges.";
        case FigureKind::vectors: return pt ? "Os vetores N, L, V e H no ponto do passo, com N.L, N.H e cada termo do modelo."
                                            : "The vectors N, L, V and H at the step's point, with N.L, N.H and each term of the model.";
        case FigureKind::profile: return pt ? "Perfil de intensidade ao longo da linha do passo e a sua derivada."
                                            : "The intensity profile along the step's line and its derivative.";
        case FigureKind::compare: return pt ? "Os métodos do passo lado a lado." : "The step's methods side by side.";
        case FigureKind::mach_ramp: return pt ? "Bandas de Mach: a rampa do deck." : "Mach bands: the deck's ramp.";
        case FigureKind::mach_staircase: return pt ? "Bandas de Mach: a escada do deck." : "Mach bands: the deck's staircase.";
    }
    return "";
}

// A frame's short caption: the method, and what the figure shows at the step's focus.
std::string frame_caption(FigureKind k, const LessonStep& step, Language lang) {
    const bool pt = lang == Language::pt;
    const Method m = step.method;
    const std::string method = m == Method::flat ? "Flat" : m == Method::gouraud ? "Gouraud" : m == Method::phong ? "Phong"
                               : pt ? "Cor da posição" : "Position colour";
    const Focus& f = step.show;
    const std::string p = "(" + std::to_string(f.x) + ", " + std::to_string(f.y) + ")", y = std::to_string(f.y);
    if (k == FigureKind::stage && f.kind == FocusKind::pixel)
        return method + (pt ? ": o pixel p = " + p + " entre os pontos 4 e 5 da scanline y = " + y + ", com os valores do passo."
                            : ": pixel p = " + p + " between points 4 and 5 of scanline y = " + y + ", with the step's values.");
    if (k == FigureKind::stage && f.kind == FocusKind::scanline)
        return method + (pt ? ": a scanline y = " + y + ", de x4 a x5, com os valores do passo."
                            : ": scanline y = " + y + ", from x4 to x5, with the step's values.");
    if (k == FigureKind::stage && f.kind == FocusKind::polygon)
        return method + (pt ? ": o polígono do passo e os seus vértices 1, 2 e 3." : ": the step's polygon and its vertices 1, 2 and 3.");
    if (k == FigureKind::vectors && f.kind == FocusKind::pixel)
        return method + (pt ? ": os vetores N, L, V e H no pixel p = " + p + " e cada termo da iluminação."
                            : ": the vectors N, L, V and H at pixel p = " + p + " and each lighting term.");
    return method + ": " + figure_caption(k, lang);
}

}  // namespace

int run_figure(const FigureOptions& opt) {
    // 1. The output: a known extension in a writable folder, before anything is drawn.
    const Result<figure::Format> format = figure::format_from_path(opt.out);
    if (!format) return fail("figure: -o " + opt.out.string() + ": " + format.error().reason);
    const fs::path folder = opt.out.has_parent_path() ? opt.out.parent_path() : fs::path(".");
    if (Result<bool> w = io::check_writable_dir(folder); !w) return fail(w.error());
    // 2. The scene, the method, the focus.
    Result<Scene> scene = load_scene(opt.scene);
    if (!scene) return fail(scene.error());
    const Method method = opt.method.value_or(scene->shading.method);
    const Viewport& vp = scene->viewport;
    const Focus& f = opt.focus;
    if (f.kind == FocusKind::pixel && (f.x < vp.x || f.x >= vp.x + vp.width || f.y < vp.y || f.y >= vp.y + vp.height))
        return fail("figure: --pixel " + std::to_string(f.x) + "," + std::to_string(f.y) + " is outside the " + std::to_string(vp.width) +
                    "x" + std::to_string(vp.height) + " viewport");
    if (f.kind == FocusKind::scanline && (f.y < vp.y || f.y >= vp.y + vp.height))
        return fail("figure: --scanline " + std::to_string(f.y) + " is outside the viewport (rows " + std::to_string(vp.y) + ".." +
                    std::to_string(vp.y + vp.height - 1) + ")");
    if (f.kind == FocusKind::polygon && *f.polygon >= scene->mesh.polygons.size())
        return fail("figure: --polygon " + std::to_string(*f.polygon) + " does not exist (the mesh has " +
                    std::to_string(scene->mesh.polygons.size()) + ")");
    std::optional<std::pair<int, int>> focus_pixel;
    if (f.kind == FocusKind::pixel) focus_pixel = std::make_pair(f.x, f.y);
    if (Result<bool> moved = apply_vertex_options(*scene, opt.vertices, opt.scene.string(),
                                                  f.kind == FocusKind::polygon ? f.polygon : std::nullopt, focus_pixel);
        !moved)
        return fail(moved.error());
    if (opt.kind == FigureKind::vectors && f.kind == FocusKind::none)
        return fail("figure: --kind vectors needs --pixel X,Y or --polygon K (the point whose vectors it draws)");
    const Lesson lesson = single_step_lesson_for(*scene, f, method);
    Result<StepRender> r = render_step(lesson, 0);
    if (!r) return fail(r.error());
    if (f.kind != FocusKind::none && r->traced.recording.empty())
        return fail("figure: no polygon covers the asked " + std::string(f.kind == FocusKind::pixel ? "pixel" : f.kind == FocusKind::scanline ? "scanline" : "polygon") +
                    " (it draws nothing there)");
    // 3. Draw, then write atomically.
    fig::FigureInput in;
    in.lesson = &lesson;
    in.render = &*r;
    in.lang = opt.lang;
    in.reference = gl_reference();
    in.title = opt.title;
    in.methods = opt.methods;
    in.perceived = opt.perceived;
    in.opengl = opt.opengl;
    const fig::FigureDescription d = fig::describe_figure(opt.kind, in);
    const figure::FigureMeta meta{opt.title.empty() ? d.title : opt.title, d.text()};
    Result<std::string> bytes = figure::render_figure(*format, opt.size, meta,
                                                      [&](fig::Canvas& c) { return fig::draw_figure(c, opt.kind, in, opt.size); });
    if (!bytes) return fail(bytes.error());
    if (Result<bool> w = io::write_file_atomic(opt.out, *bytes); !w) return fail(w.error());
    std::cout << "wrote " << opt.out.string() << " (" << to_string(opt.kind) << ", " << to_string(method) << ", "
              << opt.size.width << "x" << opt.size.height << ")\n";
    return 0;
}

std::vector<fs::path> default_lessons(const fs::path& lessons_dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(lessons_dir, ec))
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

// One export: the output folder's writer, the index.html and figures.tex being written, and the
// steps of the export, each named after what it writes.
class Export {
public:
    explicit Export(const ExportOptions& opt) : opt_(opt), lang_(opt.lang), w_{opt.out}, reference_(gl_reference()) {}

    // The head of index.html, and which backend draws the OpenGL reference.
    void begin() {
        std::ostringstream html_;
        const bool pt = lang_ == Language::pt;
        html_ << "<!doctype html>\n<html lang=\"" << (pt ? "pt-BR" : "en") << "\">\n<head>\n<meta charset=\"utf-8\">\n"
              << "<title>shadestep — " << (pt ? "figuras das lições" : "lesson figures") << "</title>\n"
              << "<style>body{font-family:'DejaVu Sans',sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;"
                 "color:#111}figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ccc;image-rendering:pixelated}"
                 "figcaption{color:#333}h2{border-bottom:2px solid #333;margin-top:2em}.files a{margin-right:1em}"
                 "code{background:#eee;padding:0 .2em}</style>\n</head>\n<body>\n"
              << "<h1>shadestep — " << (pt ? "figuras das lições" : "lesson figures") << "</h1>\n";
        // Which headless backend drew the OpenGL reference (SHADESTEP_GL, app/cli/gl_backend_select.hpp).
        std::cerr << "shadestep: export: the OpenGL reference is drawn by Mesa llvmpipe through " << gl::backend_label() << "\n";
        html_ << "<p class=\"gl-backend\">" << (pt ? "Referência OpenGL: Mesa llvmpipe via " : "OpenGL reference: Mesa llvmpipe through ")
              << gl::backend_label() << "</p>\n";
        head_html_ = html_.str();
    }

    // 2. The deck's figures, drawn with real OpenGL as the deck's programs draw them.
    Result<bool> deck() {
        const bool pt = lang_ == Language::pt;
        const std::vector<DeckFigure> figs = deck_figures();
        scopes_.push_back({"deck", 0, ""});
        std::ostringstream html_;
        std::cerr << "shadestep: export: the deck's figures (" << figs.size() << ")\n";
        html_ << "<h2 id=\"deck\">" << (pt ? "As figuras do deck" : "The deck's figures") << "</h2>\n<p>"
              << (pt ? "Desenhadas com OpenGL (Mesa llvmpipe, sem janela), como os programas do deck; ao lado, quanto o "
                      "núcleo do shadestep reproduz cada uma."
                    : "Drawn with OpenGL (Mesa llvmpipe, headless), as the deck's programs draw them; with how closely "
                      "shadestep's core reproduces each.")
             << "</p>\n";
        for (const DeckFigure& fig : figs) {
            Result<Scene> scene = fig.gaussian > 0
                                      ? Result<Scene>(deck_gaussian_scene(fig.gaussian, fig.normals, Method::gouraud))
                                      : load_scene(opt_.lessons_dir / "scenes" / fig.scene);
            if (!scene) return scene.error();
            std::vector<Framebuffer> images;
            std::string stats;
            for (gl::GlMethod m : fig.methods) {
                Result<Framebuffer> img = gl::gl_render(*scene, m);
                if (!img) return img.error();
                Scene core_scene = *scene;
                if (const auto cm = core_twin(m, &core_scene)) {
                    core_scene.shading.method = *cm;
                    const CompareStats st = compare_images(render(core_scene), *img, to_rgba8(scene->clear_color));
                    char buf[200];
                    char pct[32];
                    std::snprintf(pct, sizeof pct, "%.3f", 100.0 * st.equal_fraction());
                    if (pt) std::replace(pct, pct + sizeof pct, '.', ',');  // pt-BR decimal comma
                    std::snprintf(buf, sizeof buf, pt ? "%s: núcleo = OpenGL em %s%% dos pixels, erro máximo %d/255"
                                                      : "%s: core = OpenGL on %s%% of the pixels, max error %d/255",
                                  gl::to_string(m), pct, st.max_abs_error);
                    stats += (stats.empty() ? "" : "; ") + std::string(buf);
                }
                images.push_back(std::move(*img));
            }
            std::vector<const Framebuffer*> parts;
            for (const Framebuffer& f : images) parts.push_back(&f);
            if (auto done = deck_figure(fig, int(&fig - figs.data()) + 1, parts.size() == 1 ? images[0] : side_by_side(parts, 16), stats); !done)
                return done.error();
        }
        add_entry("deck", 0, "", 0, html_.str(), "\n% " + std::string(pt ? "As figuras do deck" : "The deck's figures") + "\n");
        return true;
    }

    // One of the deck's figures: the OpenGL image as PNG, and in the other asked formats the image
    // on a figure page with the slide's title and the caption (as --no-title / --no-caption say);
    // its entry in index.html, figures.tex and the Beamer deck.
    Result<bool> deck_figure(const DeckFigure& df, int order, const Framebuffer& image, const std::string& stats) {
        const bool pt = lang_ == Language::pt;
        const std::string stem = fs::path(df.file).stem().string(), caption = pt ? df.caption_pt : df.caption_en;
        if (Result<bool> w = w_.png(fs::path("deck") / df.file, image); !w) return w.error();
        const figure::FigureMeta meta{df.slide, caption};
        fig::ImageFigure drawn{&image, opt_.title ? df.slide : "", {}};
        if (opt_.caption) drawn.caption.push_back(caption);
        for (figure::Format f : opt_.formats) {
            if (f == figure::Format::png) continue;  // the PNG is OpenGL's image itself
            Result<std::string> bytes = figure::render_figure(f, opt_.size, meta, [&](fig::Canvas& c) -> Result<bool> {
                fig::draw_image_figure(c, drawn, opt_.size);
                return true;
            });
            if (!bytes) return bytes.error();
            if (Result<bool> w = w_.write(fs::path("deck") / (stem + "." + figure::to_string(f)), *bytes); !w) return w.error();
            ++figure_files_;
        }
        const std::string shown = in_format(figure::Format::svg) ? stem + ".svg" : df.file;
        std::ostringstream html_, tex_;
        html_ << "<figure><img src=\"deck/" << shown << "\" alt=\"" << html_escape(std::string(df.slide) + ": " + caption) << "\">\n<figcaption><b>"
              << html_escape(df.slide) << "</b><br>" << html_escape(caption)
              << (stats.empty() ? "" : "<br><small>" + html_escape(stats) + "</small>") << " <span class=\"files\">";
        for (figure::Format f : opt_.formats)
            html_ << "<a href=\"deck/" << stem << "." << figure::to_string(f) << "\">" << figure::to_string(f) << "</a>";
        html_ << "</span></figcaption></figure>\n";
        const std::string file = "deck/" + stem + (in_format(figure::Format::pdf) ? ".pdf" : ".png");
        tex_ << "\\begin{figure}[htbp]\n  \\centering\n  \\includegraphics[width=\\linewidth,height=0.8\\textheight,keepaspectratio]{"
             << file << "}\n  \\caption{" << latex_escape(df.slide) << ": " << latex_escape(caption) << "}\n  \\label{fig:deck-" << stem
             << "}\n  % " << one_line(meta.description) << "\n\\end{figure}\n";
        add_entry("deck", std::size_t(order), "deck", 0, html_.str(), tex_.str());
        fresh_.back().frame = BeamerFrame{"deck", pt ? "As figuras do deck" : "The deck's figures", deck_frame_title(df.file, lang_), file,
                                            caption, meta.description};
        return true;
    }

    // 3. Each lesson step: its render, the trace of what it shows, the figures it asks for (or
    // the default by step kind) in every asked format, its narrative.
    Result<bool> lesson(const Lesson& lesson, const std::string& stem, std::size_t li, std::size_t count) {
        const auto t_lesson = std::chrono::steady_clock::now();
        if (li == 0) t_start_ = t_lesson;
        std::cerr << "shadestep: export: [" << (li + 1) << "/" << count << "] " << stem << ": "
                  << lesson.steps.size() << " steps\n";
        // What this export replaces: the whole lesson, one step, or one kind of figure.
        if (opt_.kind)
            for (std::size_t si = 0; si < lesson.steps.size(); ++si) {
                if (!opt_.step || opt_.step == si + 1) scopes_.push_back({stem, int(si + 1), fig::figure_name(*opt_.kind)});
            }
        else
            scopes_.push_back({stem, int(opt_.step), ""});
        std::ostringstream html_;
        html_ << "<h2 id=\"" << html_escape(stem) << "\">" << html_escape(lesson.title.in(lang_)) << "</h2>\n";
        if (!lesson.summary.in(lang_).empty()) html_ << html_paragraphs(lesson.summary.in(lang_)) << "\n";
        if (!opt_.step && !opt_.kind) {  // a part of a lesson keeps the head it has (its handout links)
            head_ = fresh_.size();
            add_entry(stem, 0, "", 0, html_.str(), "\n% " + stem + ": " + one_line(lesson.title.in(lang_)) + "\n");
        }
        for (std::size_t si = 0; si < lesson.steps.size(); ++si)
            if (!opt_.step || opt_.step == si + 1)
                if (auto done = step(lesson, stem, si); !done) return done.error();
        lesson_seconds_.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t_lesson).count());
        return true;
    }

    // The lesson's handouts and answer keys (written beside its figures), linked from index.html.
    void handout_links(const std::string& stem, const std::vector<std::string>& names) {
        std::ostringstream html_;
        html_ << "<p class=\"files\">" << word(lang_, XW::handout) << " / " << word(lang_, XW::answer_key) << ":";
        for (const std::string& n : names) html_ << " <a href=\"" << html_escape(stem) << "/" << html_escape(n) << "\">" << html_escape(n) << "</a>";
        html_ << "</p>\n";
        if (head_ < fresh_.size()) fresh_[head_].html += html_.str();
    }

    // figures.tex and index.html, and the times on stderr.
    Result<bool> finish(std::size_t lessons, std::vector<ManifestEntry> old) {
        std::ostringstream times;
        times.precision(2);
        times << std::fixed;
        for (std::size_t i = 0; i < lesson_seconds_.size(); ++i) times << (i ? ", " : "") << lesson_seconds_[i];
        std::cerr << "shadestep: export: " << lessons << " lessons, " << figure_files_ << " figure files in " << std::fixed
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count() << " s (per lesson: "
                  << times.str() << " s)\n";
        const std::vector<ManifestEntry> all = merge_manifest(std::move(old), scopes_, std::move(fresh_));
        const fs::path folder = fs::absolute(opt_.out).lexically_normal();
        std::string html = head_html_,
                    tex = "% shadestep: the lesson figures for LaTeX and Beamer (\\usepackage{graphicx}); the export folder is\n"
                          "% added to \\graphicspath, so \\input{DIR/figures.tex} works from any folder.\n" +
                          (graphicspath_problem(folder).empty() ? add_graphicspath(folder) : std::string());
        for (const ManifestEntry& e : all) {
            html += e.html;
            tex += e.tex;
        }
        html += "</body>\n</html>\n";
        if (Result<bool> w = w_.write(kManifestName, manifest_json(all)); !w) return w.error();
        if (Result<bool> w = w_.write("figures.tex", tex); !w) return w.error();
        if (Result<bool> w = w_.write("index.html", html); !w) return w.error();
        if (opt_.beamer) {
            const std::string lang = lang_ == Language::pt ? "pt" : "en";
            const std::vector<BeamerFrame> frames = manifest_frames(all, lang);
            const std::string name = beamer_file_name(lang_, opt_.frames_only);
            const std::string deck = opt_.frames_only ? beamer_frames(frames, lang_, folder) : beamer_deck(frames, lang_, folder);
            if (Result<bool> w = w_.write(name, deck); !w) return w.error();
            std::cout << "wrote " << (opt_.out / name).string() << " (" << frames.size() << " frames)\n";
        }
        return true;
    }

private:
    bool in_format(figure::Format f) const { return std::find(opt_.formats.begin(), opt_.formats.end(), f) != opt_.formats.end(); }

    // One step: its render, trace files and narrative, then its figures and questions.
    Result<bool> step(const Lesson& lesson, const std::string& stem, std::size_t si) {
        const LessonStep& step = lesson.steps[si];
        Result<StepRender> r = render_step(lesson, si);
        if (!r) return r.error();
        Result<std::string> text = render_text(lesson, si, lang_, *r);
        if (!text) return text.error();
        char base[32];
        std::snprintf(base, sizeof base, "step-%02zu", si + 1);
        const fs::path dir = stem;
        const std::string png = std::string(base) + "-render.png", csv = std::string(base) + "-trace.csv",
                          json = std::string(base) + "-trace.json";
        if (Result<bool> w = w_.png(dir / png, enlarge(r->traced.image, int(opt_.size.width), int(opt_.size.height))); !w) return w.error();
        if (Result<bool> w = w_.write(dir / csv, io::trace_to_csv(r->traced.recording)); !w) return w.error();
        if (Result<bool> w = w_.write(dir / json, io::trace_to_json(r->traced.recording, r->scene.name)); !w) return w.error();
        const std::string step_title = lesson.title.in(lang_) + " — " + std::to_string(si + 1) + ". " + step.title.in(lang_);
        std::ostringstream html_;
        html_ << "<h3>" << (si + 1) << ". " << html_escape(step.title.in(lang_)) << "</h3>\n"
              << "<figure><img src=\"" << html_escape(stem) << "/" << png << "\" alt=\""
              << html_escape(step.title.in(lang_) + (lang_ == Language::pt ? ": a imagem do passo, " : ": the step's image, ") +
                             std::to_string(r->traced.image.width) + " x " + std::to_string(r->traced.image.height) + " pixels")
              << "\"><figcaption>" << html_paragraphs(*text)
              << "</figcaption></figure>\n<p class=\"files\"><a href=\"" << html_escape(stem) << "/" << csv
              << "\">trace CSV</a><a href=\"" << html_escape(stem) << "/" << json << "\">trace JSON</a> <code>"
              << to_string(r->scene.shading.method) << "</code></p>\n";
        for (const Question& q : step.questions)
            html_ << "<details><summary>" << html_escape(q.prompt.in(lang_)) << "</summary>"
                  << html_paragraphs(q.answer.in(lang_)) << "</details>\n";
        add_entry(stem, int(si + 1), "", 0, html_.str(), "");

        // The step's figures, drawn from its recording in every asked format.
        fig::FigureInput in;
        in.lesson = &lesson;
        in.step = si;
        in.render = &*r;
        in.lang = lang_;
        in.reference = reference_;
        in.title = opt_.title ? step.title.in(lang_) : "";
        in.caption = opt_.caption;
        const std::vector<FigureKind> kinds = fig::step_figures(step);
        for (std::size_t k = 0; k < kinds.size(); ++k)
            if (!opt_.kind || *opt_.kind == kinds[k])
                if (auto drawn = step_figure(kinds[k], int(k), in, stem, base, step_title); !drawn) return drawn.error();
        return true;
    }

    // One figure of a step in every asked format, its entry in index.html, figures.tex and the
    // Beamer deck.
    Result<bool> step_figure(FigureKind kind, int order, const fig::FigureInput& in, const std::string& stem, const char* base,
                             const std::string& step_title) {
        const fs::path dir = stem;
        const std::string name = std::string(base) + "-" + fig::figure_name(kind);
        const fig::FigureDescription d = fig::describe_figure(kind, in);  // the files' metadata, the images' alt text
        const figure::FigureMeta meta{d.title, d.text()};
        for (figure::Format f : opt_.formats) {
            Result<std::string> bytes =
                figure::render_figure(f, opt_.size, meta, [&](fig::Canvas& c) { return fig::draw_figure(c, kind, in, opt_.size); });
            if (!bytes) return bytes.error();
            if (Result<bool> w = w_.write(dir / (name + "." + figure::to_string(f)), *bytes); !w) return w.error();
            ++figure_files_;
        }
        const bool has = in_format(figure::Format::svg);
        const std::string shown = name + "." + (has ? "svg" : in_format(figure::Format::png) ? "png" : "pdf");
        // A compare figure says which tiles it has (the step's methods; the OpenGL tile and the
        // difference map only where they are drawn).
        const bool compare = kind == FigureKind::compare;
        const std::string cap = compare ? fig::compare_summary(in) : figure_caption(kind, lang_);
        std::ostringstream html_, tex_;
        html_ << "<figure>";
        if (has || in_format(figure::Format::png))
            html_ << "<img src=\"" << html_escape(stem) << "/" << shown << "\" alt=\"" << html_escape(meta.description) << "\">";
        html_ << "<figcaption>" << html_escape(cap) << " <span class=\"files\">";
        for (figure::Format f : opt_.formats)
            html_ << "<a href=\"" << html_escape(stem) << "/" << name << "." << figure::to_string(f) << "\">"
                  << figure::to_string(f) << "</a>";
        html_ << "</span></figcaption></figure>\n";
        std::optional<BeamerFrame> frame;
        if (in_format(figure::Format::pdf) || in_format(figure::Format::png)) {
            const std::string file = stem + "/" + name + "." + (in_format(figure::Format::pdf) ? "pdf" : "png");
            tex_ << "\\begin{figure}[htbp]\n  \\centering\n  \\includegraphics[width=\\linewidth,height=0.8\\textheight,keepaspectratio]{"
                 << file << "}\n  \\caption{" << latex_escape(step_title) << ": " << latex_escape(cap) << "}\n  \\label{fig:" << stem
                 << "-" << base << "-" << fig::figure_name(kind) << "}\n  % " << one_line(meta.description) << "\n\\end{figure}\n";
            const LessonStep& step = in.lesson->steps[in.step];
            frame = BeamerFrame{stem, in.lesson->title.in(lang_), step.title.in(lang_), file,
                                with_numbers(compare ? cap : frame_caption(kind, step, lang_), d), meta.description};
        } else {
            tex_ << "% " << stem << "/" << name << ".svg: SVG only (\\includesvg from the svg package, or export --format pdf)\n";
        }
        add_entry(stem, in.step + 1, fig::figure_name(kind), order, html_.str(), tex_.str());
        fresh_.back().frame = std::move(frame);
        return true;
    }

    void add_entry(const std::string& lesson, std::size_t step, const std::string& kind, int order, std::string html, std::string tex) {
        fresh_.push_back(ManifestEntry{lesson, int(step), kind, order, lang_ == Language::pt ? "pt" : "en", std::move(html), std::move(tex), {}});
    }

    const ExportOptions& opt_;
    const Language lang_;
    Writer w_;
    const fig::ReferenceFn reference_;
    std::string head_html_;                 // index.html's head, in this export's language
    std::vector<ManifestEntry> fresh_;      // what this export wrote
    std::vector<ManifestScope> scopes_;     // what it replaces in the folder's manifest
    std::size_t head_ = std::size_t(-1);    // the current lesson's head in fresh_
    std::chrono::steady_clock::time_point t_start_;  // the first lesson's start
    std::vector<double> lesson_seconds_;
    std::size_t figure_files_ = 0;
};

}  // namespace

namespace {

constexpr Language kLanguages[] = {Language::pt, Language::en};

// The figures of the handouts and the Moodle banks: a handout column (960 x 720).
fig::FigureSize exercise_figure_size() { return *fig::parse_figure_size("column"); }

// --moodle: the banks only, each lesson's built whole (every variant made, every figure drawn)
// before any is written.
int run_moodle_export(const ExportOptions& opt, const std::vector<Lesson>& lessons, const std::vector<fs::path>& files) {
    const Writer w{opt.out};
    std::size_t written = 0;
    for (std::size_t li = 0; li < lessons.size(); ++li) {
        const std::string stem = files[li].stem().string();
        std::vector<OutFile> banks;
        for (const Language lang : kLanguages) {
            Result<std::string> bank = moodle_bank(lessons[li], stem, lang, opt.variants, exercise_figure_size());
            if (!bank) return fail(bank.error());
            banks.push_back({moodle_file_name(lang), std::move(*bank)});
        }
        for (const OutFile& f : banks) {
            if (Result<bool> done = w.write(fs::path(stem) / f.name, f.bytes); !done) return fail(done.error());
            std::cout << "wrote " << (opt.out / stem / f.name).string() << " (" << f.bytes.size() << " bytes)\n";
            ++written;
        }
    }
    std::cout << "wrote " << written << " Moodle question banks (" << lessons.size() << " lessons, " << opt.variants
              << " variants per exercise)\n";
    return 0;
}

}  // namespace

namespace {

// --step and --kind against every lesson: "" when each lesson has that step and it (or, without
// --step, some step) draws that kind; else the message naming the lesson.
std::string check_part(const ExportOptions& opt, const std::vector<Lesson>& lessons, const std::vector<fs::path>& files) {
    for (std::size_t li = 0; li < lessons.size(); ++li) {
        const std::vector<LessonStep>& steps = lessons[li].steps;
        const std::string file = files[li].filename().string();
        if (opt.step > steps.size())
            return file + ": --step " + std::to_string(opt.step) + ": the lesson has " + std::to_string(steps.size()) +
                   " steps (--step 1 to " + std::to_string(steps.size()) + ")";
        if (!opt.kind) continue;
        std::string kinds;
        bool found = false;
        for (std::size_t si = 0; si < steps.size(); ++si) {
            if (opt.step && opt.step != si + 1) continue;
            for (FigureKind k : fig::step_figures(steps[si])) {
                found = found || k == *opt.kind;
                if (kinds.find(fig::figure_name(k)) == std::string::npos) kinds += (kinds.empty() ? "" : ", ") + fig::figure_name(k);
            }
        }
        if (!found)
            return file + ": --kind " + fig::figure_name(*opt.kind) + ": " +
                   (opt.step ? "step " + std::to_string(opt.step) : std::string("no step")) + " draws it (" +
                   (opt.step ? "it draws " : "they draw ") + kinds + ")";
    }
    return "";
}

}  // namespace

int run_export(const ExportOptions& opt) {
    // 1. Everything is checked before anything is drawn: the folder, then every lesson, then
    // every exercise of the handouts.
    if (opt.variants < 1 || opt.variants > kMaxMoodleVariants)
        return fail("export: --variants " + std::to_string(opt.variants) + ": expected 1 to " + std::to_string(kMaxMoodleVariants));
    {
        std::error_code ec;
        fs::create_directories(opt.out, ec);
        if (ec) return fail(opt.out.string() + ": cannot create the output folder: " + ec.message());
        if (Result<bool> w = io::check_writable_dir(opt.out); !w) return fail(w.error());
    }
    const std::vector<fs::path> files = opt.lessons.empty() ? default_lessons(opt.lessons_dir) : opt.lessons;
    if (files.empty()) return fail(opt.lessons_dir.string() + ": no lesson files (*.json) to export");
    std::vector<Lesson> lessons;
    for (const fs::path& f : files) {
        Result<Lesson> l = load_lesson(f);
        if (!l) return fail(l.error());
        lessons.push_back(std::move(*l));
    }
    if (opt.moodle) return run_moodle_export(opt, lessons, files);
    if (auto bad = check_part(opt, lessons, files); !bad.empty()) return fail(bad);
    if (opt.beamer)
        if (const std::string why = graphicspath_problem(fs::absolute(opt.out).lexically_normal()); !why.empty())
            return fail("export: --beamer: " + opt.out.string() + ": " + why);
    Result<std::vector<ManifestEntry>> old = read_manifest(opt.out);
    if (!old) return fail(old.error());
    const bool part = opt.step > 0 || opt.kind.has_value();  // a part of a lesson: no deck figures, no handouts
    std::vector<std::vector<std::vector<ExerciseInstance>>> exercises;  // [lesson][language]
    for (const Lesson& l : lessons) {
        auto& per_lang = exercises.emplace_back();
        for (const Language lang : kLanguages) {
            Result<std::vector<ExerciseInstance>> exs = lesson_exercises(l, opt.seed, lang);
            if (!exs) return fail(exs.error());
            per_lang.push_back(std::move(*exs));
        }
    }
    Export exp(opt);
    exp.begin();
    if (opt.deck_figures && !part)
        if (auto done = exp.deck(); !done) return fail(done.error());
    const Writer w{opt.out};
    std::size_t handouts = 0;
    for (std::size_t li = 0; li < lessons.size(); ++li) {
        const std::string stem = files[li].stem().string();
        if (auto done = exp.lesson(lessons[li], stem, li, lessons.size()); !done) return fail(done.error());
        if (exercises[li][0].empty() || part) continue;
        // The lesson's handouts and answer keys, in both languages.
        std::vector<std::string> names;
        for (std::size_t k = 0; k < std::size(kLanguages); ++k) {
            Result<std::vector<OutFile>> out = handout_files(lessons[li], exercises[li][k], opt.seed, kLanguages[k], exercise_figure_size());
            if (!out) return fail(out.error());
            for (const OutFile& f : *out) {
                if (Result<bool> done = w.write(fs::path(stem) / f.name, f.bytes); !done) return fail(done.error());
                if (f.name.rfind("exercise-", 0) != 0) names.push_back(f.name);
            }
            ++handouts;
        }
        exp.handout_links(stem, names);
    }
    if (auto done = exp.finish(lessons.size(), std::move(*old)); !done) return fail(done.error());
    std::cout << "wrote " << (opt.out / "index.html").string() << " and figures.tex (" << lessons.size() << " lessons"
              << (opt.deck_figures ? ", the deck's figures in deck/" : "") << ", " << handouts
              << " handouts with their answer keys, seed " << opt.seed << ")\n";
    return 0;
}

}  // namespace shadestep::cli
