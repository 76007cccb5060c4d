// The figures' drawing surface: a small 2-D interface in figure units (x right, y DOWN, origin at
// the figure's top-left corner; a 16:9 slide figure is 1920 x 1080 units). The figure kinds
// (figures.hpp) draw only through it; two backends draw it: Cairo (app/figure: SVG, PDF, PNG) and
// an ImGui draw list (ui/src/imgui_canvas.cpp: the window's stage). No ImGui include here.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/render.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::fig {

struct Point {
    double x = 0, y = 0;
};
struct Rect {
    double x = 0, y = 0, w = 0, h = 0;
    double right() const { return x + w; }
    double bottom() const { return y + h; }
    Point center() const { return {x + w / 2, y + h / 2}; }
};

struct Color {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Color&) const = default;
};

struct Stroke {
    Color color;
    double width = 2.0;    // figure units (>= 2: readable from the back of a room at 1920 wide)
    bool dashed = false;
};

enum class HAlign { left, center, right };
enum class VAlign { top, middle, baseline, bottom };

struct Font {
    double size = 28.0;     // figure units (>= 24 at 1920 wide)
    bool bold = false;
    bool mono = false;      // DejaVu Sans Mono (formulas whose columns align)
    bool italic = false;
};

struct TextStyle {
    Font font;
    Color color;
    HAlign h = HAlign::left;
    VAlign v = VAlign::baseline;
};

class Canvas {
public:
    virtual ~Canvas() = default;
    // Open polyline; closed polygon outline.
    virtual void polyline(std::span<const Point> points, const Stroke& stroke, bool closed = false) = 0;
    // Filled polygon (no outline).
    virtual void fill_polygon(std::span<const Point> points, Color fill) = 0;
    virtual void circle(Point center, double radius, const Color* fill, const Stroke* stroke) = 0;
    // One line of text (UTF-8) at `at`, aligned as the style says.
    virtual void text(Point at, std::string_view utf8, const TextStyle& style) = 0;
    // Width of one line of text, and the font's ascent and descent (positive), in figure units.
    virtual double text_width(std::string_view utf8, const Font& font) = 0;
    virtual double ascent(const Font& font) = 0;
    virtual double descent(const Font& font) = 0;
    // An image (row 0 = bottom, Framebuffer's layout) into `dest`, pixels as sharp squares.
    virtual void image(const Framebuffer& image, Rect dest) = 0;
    // Clipping to a rectangle, nested.
    virtual void push_clip(Rect r) = 0;
    virtual void pop_clip() = 0;
    // A named group of what follows, nested with clips ("leader", "callout", "label", "mark",
    // "mark-p"): an SVG <g class="..."> (so a figure's parts can be picked in Inkscape and told
    // apart by the tests); backends without groups ignore it.
    virtual void begin_group(std::string_view name) { (void)name; }
    virtual void end_group() {}

    // Helpers drawn with the primitives above.
    void line(Point a, Point b, const Stroke& s) {
        const Point p[2] = {a, b};
        polyline(p, s);
    }
    void fill_rect(Rect r, Color c);
    void stroke_rect(Rect r, const Stroke& s);
    // A line from a to b with a filled head at b (head length in figure units).
    void arrow(Point a, Point b, const Stroke& s, double head = 0);
};

// Superscripts and subscripts in one line of text: "^ns" (letters and digits) or "^[x + 1]"
// raises what follows, "_[l]" lowers it ("(N·H)^ns", "I_[l]"); a "^" or "_" not so followed is
// itself. text_runs splits a line into its runs; RunCanvas draws them on any canvas.
struct TextRun {
    std::string text;
    int shift = 0;  // +1 superscript, -1 subscript
};
std::vector<TextRun> text_runs(std::string_view utf8);
// A run's font: a superscript or subscript at 70 % of the size, never under `min_size`.
Font run_font(const Font& f, int shift, double min_size = 0);
// How far a line's raised runs reach above its font's box and its lowered runs below it, in
// figure units (0 and 0 for a line without runs): a layout adds them to the line's leading, so
// that no run meets the line above or below.
struct RunReach {
    double above = 0, below = 0;
};
RunReach run_reach(std::string_view utf8, const Font& f);
// The raise of a superscript's baseline and the drop of a subscript's, in font sizes.
inline constexpr double kSuperscriptRaise = 0.33, kSubscriptDrop = 0.18;

// A canvas drawing onto `inner`, whose text() and text_width() read the runs above: each raised
// or lowered run is its own text at its own baseline, the line aligned as a whole; no run's text
// is smaller than `min_size` (the figure's smallest text).
class RunCanvas final : public Canvas {
public:
    RunCanvas(Canvas& inner, double min_size) : in_(inner), min_(min_size) {}
    void polyline(std::span<const Point> p, const Stroke& s, bool closed = false) override { in_.polyline(p, s, closed); }
    void fill_polygon(std::span<const Point> p, Color fill) override { in_.fill_polygon(p, fill); }
    void circle(Point c, double r, const Color* fill, const Stroke* s) override { in_.circle(c, r, fill, s); }
    void text(Point at, std::string_view utf8, const TextStyle& style) override;
    double text_width(std::string_view utf8, const Font& font) override;
    double ascent(const Font& font) override { return in_.ascent(font); }
    double descent(const Font& font) override { return in_.descent(font); }
    void image(const Framebuffer& img, Rect dest) override { in_.image(img, dest); }
    void push_clip(Rect r) override { in_.push_clip(r); }
    void pop_clip() override { in_.pop_clip(); }
    void begin_group(std::string_view name) override { in_.begin_group(name); }
    void end_group() override { in_.end_group(); }

private:
    Canvas& in_;
    double min_;
};

}  // namespace shadestep::fig
