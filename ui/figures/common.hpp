// What every figure kind shares (internal to ui/figures): the drawing context, text filled by
// the lesson engine, wrapped paragraphs, a title, a caption box.
#pragma once

#include "figures/figures.hpp"
#include "figures/palette.hpp"
#include "figures/words.hpp"

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::fig {

// A printed negative number's sign as the minus sign U+2212 ("−0,447"): a '-' before a digit that
// does not follow a letter, a digit or a '-' ("deck-gaussian-40" and "1e-5" keep theirs).
std::string true_minus(std::string_view text);

struct Ctx {
    Canvas& c;
    const FigureInput& in;
    const FigureSize& size;
    std::string error;  // the first placeholder that could not be filled

    Language lang() const { return in.lang; }
    const LessonStep& step() const { return in.lesson->steps.at(in.step); }
    const Scene& scene() const { return in.render->scene; }
    const Recording& rec() const { return in.render->traced.recording; }
    const Framebuffer& image() const { return in.render->traced.image; }
    const char* w(W id) const { return word(in.lang, id); }
    const char* w(W id, long long n) const { return word(in.lang, id, n); }  // a word that counts n things
    double u() const { return size.base_text(); }  // the base text size; other sizes are multiples

    // A text with placeholders ({I4}, {N.L@p}) filled from the step's recording, as the lesson's
    // own text is; "" (and `error` set) when the step cannot fill it.
    std::string fill(const std::string& text);
    // Like fill, but "" without an error (for optional callouts).
    std::string try_fill(const std::string& text);
    // The model's terms at `site` ("@p", "@1", "@flat"; "": the step's own) and their sum, the
    // saturation written out: "0,040 + 0,878 + 0,214 = 1,132 → 1,000" (the sum, then what [0, 1]
    // keeps), or "... = 0,726" when nothing saturated. `ch`: ".r" for a grey figure, else "".
    std::string model_sum(const std::string& ch, const std::string& site);
    std::string num(double v, int decimals) const { return true_minus(format_number(v, decimals, in.lang)); }

    Font font(double scale = 1.0, bool bold = false, bool mono = false) const {
        Font f;
        f.size = std::max(size.min_text(), u() * scale);
        f.bold = bold;
        f.mono = mono;
        return f;
    }
    Stroke stroke(Color col, double scale = 1.0) const { return Stroke{col, std::max(2.0, u() / 12.0 * scale), false}; }

    // Lines of `text` no wider than `width`, broken at spaces (never inside a "(...)" group, so a
    // vector "(0,1; 0,2; 0,3)" stays whole).
    std::vector<std::string> wrap(const std::string& text, const Font& f, double width);
    // A wrapped paragraph from (r.x, r.y) down; returns its height.
    double paragraph(Rect r, const std::string& text, const TextStyle& style, double leading = 1.3);
    // The figure's title at the top (the input's title): returns the y below it.
    double title(const std::string& extra = "");
    // A caption box at the bottom holding `lines` (each wrapped; mono: formulas): returns its top y.
    double caption_box(const std::vector<std::string>& lines, bool mono = false);
    // A label on a plate: text centred at `at`.
    void badge(Point at, const std::string& text, Color fg, Color bg, double scale = 0.9);
};

std::string subst(std::string_view pattern, std::initializer_list<std::string_view> args);
const char* method_word(Method m, Language lang);
// A count with its thousands grouped as the language writes them: "34.992" (pt), "34,992" (en).
std::string count_text(long long n, Language lang);
const char* lighting_word(LightingForm f, Language lang);
// Whether the viewer is local for a scene (the deck's shader always is).
bool viewer_local(const Scene& s);

// The step's focus found in its recording, by the lesson engine's own locate_focus.
struct Where {
    std::optional<std::uint32_t> polygon;  // index in the recording
    std::vector<WindowVertex> verts;
    std::optional<ScanlineTrace> scanline;
    std::optional<PixelTrace> pixel;
};
Where locate(const Ctx& x);
// The label of a polygon's vertex 1, 2, 3 in `verts` (or verts.size()).
std::size_t vertex_with_label(const std::vector<WindowVertex>& verts, int label);

// The figure kinds.
void draw_stage(Ctx& x);
void draw_wireframe(Ctx& x);
void draw_vectors(Ctx& x);
void draw_profile(Ctx& x);
void draw_compare(Ctx& x);
void draw_mach_demo(Ctx& x, bool staircase);

// A small image enlarged pixel for pixel (so PDF and SVG viewers cannot smooth it).
Framebuffer sharp(const Framebuffer& image, double target_width);

}  // namespace shadestep::fig
