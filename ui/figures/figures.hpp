// Lesson figures: each figure kind drawn from core data only (the step's recording, explain_pixel,
// the lighting terms, core renders of the other methods) onto a Canvas. Every number in a figure
// is filled by the lesson engine (render_text's placeholders), so a figure prints exactly what the
// step's text prints, in the figure's language (decimal comma in pt).
//
//   stage           pixel grid, polygon 1 2 3, scanline with points 4 and 5, pixel p, callouts
//                   (I1..I3 / N1..N3, I4 I5 / N4 N5, Ip / Np) and the step's formula substituted
//   wireframe       the mesh's edges in window space (the deck's figure (a))
//   vectors         N, L, V, H at the step's point with N.L, N.H and each lighting term
//   profile         intensity along the step's row or line for the methods the step names, its
//                   derivative on its own scale (silhouette jumps left out), perceived brightness
//                   on Mach-band steps
//   compare         flat / Gouraud / Phong / OpenGL, the difference amplified, statistics
//   mach-ramp, mach-staircase   the deck's synthetic Mach bands, large enough to see the bands
#pragma once

#include "figures/canvas.hpp"

#include "shadestep/error.hpp"
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::fig {

// A figure's size in figure units, and its PDF page (points per unit).
struct FigureSize {
    double width = 1920, height = 1080;  // units; the PNG has this many pixels
    double pdf_points_per_unit = 0.5;     // 16:9: a 960 x 540 pt page
    // The presets named after where the figure goes (slide, inset, column, handout) fix their
    // smallest text in units (0: the rule below), so that it has a stated size in points.
    double min_text_units = 0;
    // The smallest text, in units: 24 (24 px at 1920 wide, readable from the back of a room; and
    // on a handout column, 960 wide, 24 units are 6.3 pt); a figure narrower than a column
    // (a 640 x 360 web image) scales it down with its width, so its layout still fits.
    double min_text() const { return min_text_units > 0 ? min_text_units : std::min(24.0, 24.0 * width / 960.0); }
    // The smallest text in points at the printed size (the PDF page is the printed size).
    double min_text_points() const { return min_text() * pdf_points_per_unit; }
    double base_text() const { return std::max(min_text(), 30.0 * std::min(width / 1920.0, height / 1080.0)); }
};
// "16:9" (1920x1080), "4:3" (1440x1080), "column" (960x720, a 3.5 in handout column),
// "WxH" (each side 320..8192), and the presets printed at their PDF page's size:
//   slide    960 x 540 units, 336 x 189 pt: the figure of a 16:9 Beamer frame under its title
//   inset    720 x 540 units, 240 x 180 pt: beside text in a 16:9 frame (60 % of its width)
//   column   as above, 252 x 189 pt
//   handout  1280 x 960 units, 448 x 336 pt: across an A4 page's text width
// with the smallest text (kMinProjectedPoints on a frame, kMinPrintedPoints on paper):
// slide 8.4 pt, inset 8 pt, column 6.3 pt, handout 8.4 pt. Errors say what is expected.
Result<FigureSize> parse_figure_size(const std::string& text);
// The rule the presets keep. Projected (slide, inset), in a 16:9 Beamer frame (160 x 90 mm, as
// projected): at least 8 pt, 3.1 % of the frame's height, so a capital (0.73 em in DejaVu Sans)
// seen from six screen heights away subtends 13' of arc, 2.6 times the 5' letter of 20/20 acuity.
// Printed (column, handout), read at arm's length: at least 6 pt.
inline constexpr double kMinProjectedPoints = 8.0, kMinPrintedPoints = 6.0;
// The preset names, and for each whether it is projected (kMinProjectedPoints) or printed.
struct SizePreset {
    const char* name;
    bool projected;
};
inline constexpr SizePreset kSizePresets[] = {{"slide", true}, {"inset", true}, {"column", false}, {"handout", false}};

// OpenGL's image of a scene (the compare figure's fourth tile), from the app (ui/ has no GL).
struct Reference {
    Framebuffer image;
    std::string label;  // the GL method, "gl-smooth" (the figure names it in the deck's words: "OpenGL, GL_SMOOTH")
};
using ReferenceFn = std::function<std::optional<Reference>(const Scene&)>;

struct FigureInput {
    const Lesson* lesson = nullptr;     // the step's lesson (single_step_lesson for a bare scene)
    std::size_t step = 0;
    const StepRender* render = nullptr; // render_step(lesson, step)
    Language lang = Language::pt;
    ReferenceFn reference;              // compare: OpenGL (null: left out, said so)
    std::optional<bool> perceived;      // profile: the perceived-brightness curve (default: Mach-band steps)
    // profile: the methods to plot (default: the step's and its compare method); compare: the
    // methods' tiles, each on the step's scene (default: the step's method and its compare side,
    // each with its own lighting and viewer; a step without one: flat, Gouraud and Phong).
    std::vector<Method> methods;
    bool opengl = true;                 // compare: OpenGL's image of the step's method and the difference map
    std::string title;                  // the figure's title line ("": none)
    bool caption = true;                // the caption box at the bottom (false: none, the figure takes its room)
    // An open exercise's Concealment (a handout's figure): the values it hides print "?" in the
    // callouts and captions, at its place (shadestep/exercise.hpp). Null: every value shown.
    const Concealment* hidden = nullptr;
};

// Draws one figure filling (0, 0, size.width, size.height). Bad input (a placeholder the step
// cannot fill) comes back as an error naming the step.
Result<bool> draw_figure(Canvas& canvas, FigureKind kind, const FigureInput& input, const FigureSize& size);

// What the compare figure's tiles show, in words (for captions and alt texts): "Phong (shader GLSL
// da aula, observador local) e Gouraud (função fixa do OpenGL, observador infinito) lado a lado;
// a imagem do OpenGL, shader GLSL da aula e a diferença para Phong ampliada." OpenGL is named when
// the input asks for it and OpenGL has the step's method (the figure's own rule).
std::string compare_summary(const FigureInput& input);

// The figures a step asks for (its "figures" key), or the default by step kind:
// profile line -> profile (+ mach-staircase under flat, mach-ramp under Gouraud); pixel, scanline,
// polygon -> stage, + vectors when the step's text names L, H, N.L or N.H or it is a Phong pixel;
// + compare when the step shows the compare panel.
std::vector<FigureKind> step_figures(const LessonStep& step);

// A one-step lesson over a bare scene, for `shadestep figure` (its focus and method as given).
Lesson single_step_lesson(const Scene& scene, const Focus& focus, Method method);

// Every word a figure can print in `lang` (for the tests that look for UI words).
std::vector<std::string> figure_words(Language lang);

// The file name stem of a figure: "stage", "mach-ramp", ...
inline std::string figure_name(FigureKind k) { return to_string(k); }

}  // namespace shadestep::fig
