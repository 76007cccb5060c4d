// Lessons: a scene and an ordered list of narrated steps, each naming a shading method, what to
// look at (a polygon, a scanline, a pixel, or a profile line) and which panels to show. The
// narrative never carries hand-typed numbers: it holds placeholders ({I4.r}, {x4}, {N.L@p})
// that are filled from the step's own recording, and every other number it states is listed
// as a machine-checkable claim. The format is documented in lessons/README.md.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/term_map.hpp"
#include "shadestep/trace.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadestep {

// Caps: input beyond them is an InputError naming the place.
inline constexpr std::uintmax_t kMaxLessonFileBytes = 4u << 20;  // 4 MiB, inline scenes included
inline constexpr std::size_t kMaxLessonSteps = 200;
inline constexpr std::size_t kMaxLessonTitleBytes = 200;         // per language, UTF-8 bytes
inline constexpr std::size_t kMaxLessonTextBytes = 4000;         // per language (text, prompt, answer)
inline constexpr std::size_t kMaxStepQuestions = 8;
inline constexpr std::size_t kMaxStepClaims = 32;
inline constexpr std::size_t kMaxPlaceholdersPerText = 64;
inline constexpr int kDefaultDecimals = 3;                       // {x4} prints 3 decimals, {x4:.1f} one
inline constexpr int kMaxDecimals = 9;

enum class Language { pt, en };  // pt = Brazilian Portuguese (decimal comma), en = English

// A text in both languages.
struct LocalText {
    std::string pt;
    std::string en;
    const std::string& in(Language lang) const { return lang == Language::pt ? pt : en; }
};

// What a step points at. Coordinates are OpenGL window coordinates (origin bottom-left).
enum class FocusKind { none, polygon, scanline, pixel, profile };
struct Focus {
    FocusKind kind = FocusKind::none;
    std::optional<std::uint32_t> polygon;  // polygon: required; scanline: optional (which polygon's scanline)
    int x = 0, y = 0;                      // pixel (x, y); scanline row in y
    int x1 = 0, y1 = 0;                    // profile: the line's other end (from (x, y) to (x1, y1))
};

struct Panels {
    bool stage = true;      // the picture with its overlays
    bool inspector = true;  // the focused pixel's / scanline's numbers
    bool compare = false;   // a second method side by side
    bool profile = false;   // intensity along the step's profile line
    bool lesson = true;     // this text
    bool maps = false;      // the step's term map ("map"), in the Maps tab
};

// Step-level changes to the scene's shading (the method is always the step's own).
struct ShadingOverride {
    std::optional<FlatVertex> flat_vertex;
    std::optional<Interpolation> interpolation;
    std::optional<LightingForm> lighting;
    std::optional<PolygonFill> polygon_fill;
    std::optional<bool> local_viewer;  // light_model.local_viewer
    std::optional<bool> normalize;     // glEnable(GL_NORMALIZE)
};

// A fact stated with a number that is not a placeholder, in checkable form.
enum class ClaimQuantity {
    triangles,             // value: integer, Mesh::triangle_count() of the step's scene
    polygons,              // value: integer, number of polygons in the scene's mesh
    gaussian_size,         // value: integer n, the mesh is an n x n Gaussian grid: (n+1)^2 points, 2n^2 triangles
    viewport,              // value: [width, height] in pixels
    shininess,             // value: number, the material's ns
    material_diffuse,      // value: [r, g, b, a], kd
    material_specular,     // value: [r, g, b, a], ks
    light_position_world,  // value: [x, y, z, w], light 0 as given to glLightfv under the camera's modelview
    rgba8,                 // at: [x, y]; value: [r, g, b] or [r, g, b, a], the 8-bit pixel the step's render writes
    gl_version,            // value: [major, minor]; the OpenGL version of `feature` ("": the one shadestep reproduces, 2.1)
    model_scale,           // value: [sx, sy, sz], the scene's glScalef (model.scale)
};
const char* to_string(ClaimQuantity q);

struct Claim {
    ClaimQuantity quantity = ClaimQuantity::triangles;
    std::vector<double> value;  // one number or a tuple, as the quantity says
    int at_x = 0, at_y = 0;     // rgba8 only
    std::string feature;        // gl_version only: "", "GLSL", "glProvokingVertex"
    std::string text;           // the literal as it appears in the text ("40x40"), or "" (a checked fact only)
    std::string place;          // its JSON pointer, "/steps/3/claims/0"
};

// A figure a step asks `shadestep export` for (the figures are drawn by ui/figures).
enum class FigureKind { stage, wireframe, vectors, profile, compare, mach_ramp, mach_staircase };
inline constexpr FigureKind kFigureKinds[] = {FigureKind::stage,   FigureKind::wireframe, FigureKind::vectors,
                                              FigureKind::profile, FigureKind::compare,   FigureKind::mach_ramp,
                                              FigureKind::mach_staircase};
// "stage", "wireframe", "vectors", "profile", "compare", "mach-ramp", "mach-staircase".
inline const char* to_string(FigureKind k) {
    switch (k) {
        case FigureKind::stage: return "stage";
        case FigureKind::wireframe: return "wireframe";
        case FigureKind::vectors: return "vectors";
        case FigureKind::profile: return "profile";
        case FigureKind::compare: return "compare";
        case FigureKind::mach_ramp: return "mach-ramp";
        case FigureKind::mach_staircase: return "mach-staircase";
    }
    return "";
}
inline bool parse_figure_kind(const std::string& name, FigureKind* out) {
    for (FigureKind k : kFigureKinds)
        if (name == to_string(k)) return *out = k, true;
    return false;
}

struct Question {
    LocalText prompt;
    LocalText answer;
};

// An exercise: the student types a value the core computes at the step (documented in
// lessons/README.md, "Exercises"; checked by shadestep/exercise.hpp).
inline constexpr std::size_t kMaxExerciseHints = 3;     // the last one: the formula with the numbers
inline constexpr std::size_t kMaxExerciseVariants = 32; // pixels or rows a seed picks from
inline constexpr std::size_t kMaxExerciseOptions = 6;
// An option of an exercise whose answer is "choice": a statement, right or not; a wrong one says
// why it is wrong (the message a student who picks it reads).
struct ExerciseOption {
    LocalText text;
    bool right = false;
    std::optional<LocalText> why;  // wrong options: why (required)
};
struct ExerciseSpec {
    std::string id;                          // [a-z0-9-]+, unique in the lesson: the progress key
    LocalText prompt;                        // placeholders allowed (the given values)
    std::string answer;                      // what is typed: "Ip.r", "I4.g", "Np.x", "w4", "N.L@1", "N.H^ns@p", "rgba8.b", "x_begin",
                                             // "x_last", a vertex's "I1.r" / "N2.x", the span's slope "dIdx.r", or a pixel
                                             // the student clicks: "pixel:first" / "pixel:last" (the span's ends), or
                                             // "choice": one of the authored `options`
    std::optional<double> tolerance;         // absolute; default by answer (exercise_default_tolerance)
    std::vector<LocalText> hints;            // authored hints; the core adds the formula as the last one
    std::vector<std::array<int, 2>> pixels;  // "vary": other pixels a seed may pick (pixel steps)
    std::vector<int> rows;                   // "vary": other rows a seed may pick (scanline steps)
    std::optional<LocalText> fixed;          // "fixed": why the exercise cannot vary (instead of "vary")
    bool choice = false;                     // "choice": pick among the right value and the known mistakes' values
    std::vector<ExerciseOption> options;     // answer "choice": the statements to pick from (2 to 6, one right)
    bool hides_map = false;                  // "hides": ["map"]: the step's map is shown once it is answered
    bool hides_history = false;              // "hides": ["history"]: likewise the pixel's history
    std::string place;                       // its JSON pointer, "/steps/3/exercise"
};

struct LessonStep {
    LocalText title;
    LocalText text;
    Method method = Method::gouraud;
    ShadingOverride shading;
    std::size_t scene = 0;                  // index into Lesson::scenes (0: the lesson's scene)
    Focus show;
    Panels panels;
    std::optional<Method> compare_method;   // what the compare panel shows next to the step's method
    ShadingOverride compare_shading;        // the compare side's own overrides, on top of the step's
    std::optional<MapSpec> map;             // "map": the quantity the Maps tab shows (adds the maps panel)
    std::vector<Claim> claims;
    std::vector<Question> questions;
    std::optional<ExerciseSpec> exercise;
    std::vector<FigureKind> figures;        // "figures": what export draws (empty: the default by step kind)
    std::string place;                      // its JSON pointer, "/steps/3"
};

struct Lesson {
    std::string file;                 // as named when loading, for messages
    LocalText title;
    LocalText summary;
    std::vector<std::string> slides;  // the lecture's slide titles the lesson follows (deck_slide_titles())
    std::vector<Scene> scenes;        // [0]: the lesson's scene; then steps' own scenes
    std::vector<LessonStep> steps;
};

// Read and validate a lesson. A scene path resolves relative to the lesson's folder and may not
// leave it (no absolute path, no ".." component, no symbolic link out of it).
Result<Lesson> load_lesson(const std::filesystem::path& path);
Result<Lesson> parse_lesson(const std::string& text, const std::string& file, const std::filesystem::path& base_dir);

// The scene a step renders: its scene, its method, its overrides.
Scene step_scene(const Lesson& lesson, std::size_t step);
// The scene the compare panel shows next to the step's (the step's scene, then the compare
// method and the compare side's overrides); nullopt when the step has no "compare".
std::optional<Scene> compare_scene(const Lesson& lesson, std::size_t step);
// What render_traced records for the step: the focused polygon / row / pixel; nothing at all for
// a profile line or no focus (the image is all such steps need).
TraceFilter step_filter(const Lesson& lesson, std::size_t step);

struct StepRender {
    Scene scene;
    Traced traced;  // image + recording
};
Result<StepRender> render_step(const Lesson& lesson, std::size_t step);

// Fill the placeholders of `text` (one of the step's texts) from the step's scene and a recording
// of it (the filtered one from render_step, or a full one: the focus is looked up by coordinates).
// Errors name the step's place (and `where`, e.g. "/text/pt") and the placeholder.
Result<std::string> render_text(const Lesson& lesson, std::size_t step, const std::string& text, Language lang,
                                const Scene& scene, const Recording& recording, const std::string& where = "");
// The step's main text in one language.
Result<std::string> render_text(const Lesson& lesson, std::size_t step, Language lang, const StepRender& render);

// The step's text filled as if the step showed `focus` instead of its own (an exercise's variant);
// the recording must hold that focus (a full recording, or one filtered for it). With `hidden`
// (an open exercise's Concealment, shadestep/exercise.hpp), a placeholder it hides at this focus
// prints "?".
struct Concealment;
Result<std::string> render_text_at(const Lesson& lesson, std::size_t step, const Focus& focus, const std::string& text,
                                   Language lang, const Scene& scene, const Recording& recording, const std::string& where,
                                   const Concealment* hidden = nullptr);
// One number a placeholder expression names ("Ip.r", "N.L@1", "x_begin", "top4"), at `focus`.
Result<double> placeholder_value(const Lesson& lesson, std::size_t step, const Focus& focus, const std::string& expr,
                                 const Scene& scene, const Recording& recording);
// The recording filter for a focus (step_filter uses the step's own).
TraceFilter focus_filter(const Focus& focus);

// A focus found in a recording, its values re-derived from the recording once: the polygon (the
// recording's index of it and its window vertices), its scanline and its pixel, as deep as the
// focus goes (a scanline focus has no pixel). At a pixel it is the visible fragment: the last one
// that passed the depth test, else the last one. The placeholders, the figures and the panels
// read the same focus from this.
struct FocusTrace {
    std::optional<PolygonTrace> polygon;
    std::uint32_t polygon_index = 0;
    std::vector<WindowVertex> vertices;  // the polygon's
    std::optional<ScanlineTrace> scanline;
    std::optional<PixelTrace> pixel;
};
// The focus in `recording` (a full recording, or one filtered for it by focus_filter); when the
// recording does not hold it, the reason only (reason_only: the caller names the file and the
// place), e.g. "no polygon covers pixel (3, 4)". No focus, or a profile line, finds an empty
// FocusTrace.
Result<FocusTrace> locate_focus(const Focus& focus, const Recording& recording);

// Check the step's claims against its render; one InputError per claim that does not hold.
std::vector<InputError> check_claims(const Lesson& lesson, std::size_t step, const Scene& scene, const Framebuffer& image);

// The OpenGL versions a gl_version claim checks against.
struct GlFeatureVersion {
    std::string feature;  // "" = the version shadestep reproduces
    int major = 0, minor = 0;
};
const std::vector<GlFeatureVersion>& gl_feature_versions();
std::optional<GlFeatureVersion> gl_feature_version(const std::string& feature);

// The lecture's slide titles a lesson's "slides" may name.
const std::vector<std::string>& deck_slide_titles();
// A number as the lesson texts print it: `decimals` decimals, the decimal comma in pt ("0,794").
std::string format_number(double value, int decimals, Language lang);

// The names of quantities a placeholder may use (for documentation and tests).
std::vector<std::string> placeholder_names();

}  // namespace shadestep
