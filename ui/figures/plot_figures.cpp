// The plotted figures: the intensity profile of a step (its row or line, the methods it names,
// the first derivative on its own scale without the silhouette's jumps, the polygon edges, the
// perceived brightness on Mach-band steps) and the deck's synthetic Mach bands (ramp, staircase).
#include "figures/common.hpp"

#include "shadestep/ui/profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <unordered_map>

namespace shadestep::fig {

namespace {

// The step of 1, 2 or 5 times a power of ten at least `raw`, and the decimals it needs.
double nice_step(double raw, int* decimals) {
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = p;
    for (double k : {1.0, 2.0, 5.0, 10.0})
        if (p * k >= raw) {
            step = p * k;
            break;
        }
    *decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    return step;
}

// Tick values for [lo, hi]: a step of 1, 2 or 5 times a power of ten, about `n` ticks.
std::vector<double> ticks(double lo, double hi, int n, int* decimals) {
    const double step = nice_step((hi - lo) / std::max(1, n), decimals);
    std::vector<double> out;
    for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-6; t += step) out.push_back(std::fabs(t) < step * 1e-6 ? 0.0 : t);
    return out;
}

struct Series {
    std::vector<double> v;            // samples
    std::vector<bool> keep;           // drawn where true (empty: everywhere)
    double x_offset = 0.5;            // sample i at x = x0 + i + offset
    Color color;
    bool dashed = false;
    std::string name;                 // legend ("": none)
};

struct Plot {
    Rect r;          // the axes' box
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    double mx = 0, my = 0;  // the data's margin inside the frame (no tick on the frame)
    double ystep = 0;       // the y ticks' step (fit_y_ticks; 0: about four ticks)
    int ydecimals = 0;
    Point at(double x, double y) const {
        return {r.x + mx + (x - x0) / (x1 - x0) * (r.w - 2 * mx), r.bottom() - my - (y - y0) / (y1 - y0) * (r.h - 2 * my)};
    }
};

// The axis text's font and the height of one row of it.
Font axis_font(const Ctx& x) { return x.font(0.85); }
double axis_row(const Ctx& x) { return axis_font(x).size * 1.3; }

// At least three ticks in [lo, hi] (a step of 1, 2 or 5 times a power of ten), as many as fit
// `length` figure units with `room` between two; fewer than three only if even three do not fit.
std::vector<double> ticks_in(double lo, double hi, double length, double room, int* decimals) {
    std::vector<double> best;
    int best_dec = 0;
    for (int n = 12; n >= 1; --n) {
        int dec = 0;
        std::vector<double> t = ticks(lo, hi, n, &dec);
        if (t.size() < 3 && !best.empty()) continue;
        const double spacing = t.size() > 1 ? std::fabs(t[1] - t[0]) / (hi - lo) * length : length;
        if (spacing >= room) {
            *decimals = dec;
            return t;
        }
        if (t.size() >= 3 || best.empty()) best = t, best_dec = dec;
    }
    *decimals = best_dec;
    return best;
}

// The y range widened to whole steps of the largest tick count (a step of 1, 2 or 5 times a
// power of ten) whose labels stand `room` apart, at least three ticks.
void fit_y_ticks(Plot* p, double room) {
    const double length = p->r.h - 2 * p->my;
    double best_lo = p->y0, best_hi = p->y1, best_step = 0, best_spacing = -1;
    int best_dec = 0;
    for (int n = 12; n >= 1; --n) {
        int dec = 0;
        const double step = nice_step((p->y1 - p->y0) / n, &dec);
        const double lo = std::floor(p->y0 / step + 1e-9) * step, hi = std::ceil(p->y1 / step - 1e-9) * step;
        const int count = int(std::lround((hi - lo) / step)) + 1;
        if (count < 3) continue;
        const double spacing = step / (hi - lo) * length;
        if (spacing >= room) {
            p->y0 = lo, p->y1 = hi, p->ystep = step, p->ydecimals = dec;
            return;
        }
        if (spacing > best_spacing) best_spacing = spacing, best_lo = lo, best_hi = hi, best_step = step, best_dec = dec;
    }
    if (best_step > 0) p->y0 = best_lo, p->y1 = best_hi, p->ystep = best_step, p->ydecimals = best_dec;
}

// Axes, ticks with labels in the figure's language (y labels left of the frame, x labels under
// it), the grid, and the axis titles: y's above the frame's left corner, x's under its labels.
void axes(Ctx& x, const Plot& p, const std::string& xlabel, const std::string& ylabel, bool x_ticks = true, bool x_labels = true) {
    Canvas& c = x.c;
    const Font tf = axis_font(x);
    const double row = axis_row(x);
    const Stroke grid{Color{225, 225, 225}, 2.0, false};
    int dy = 0, dx = 0;
    std::vector<double> yt;
    if (p.ystep > 0) {
        dy = p.ydecimals;
        for (double t = p.y0; t <= p.y1 + p.ystep * 1e-6; t += p.ystep) yt.push_back(std::fabs(t) < p.ystep * 1e-6 ? 0.0 : t);
    } else {
        yt = ticks_in(p.y0, p.y1, p.r.h - 2 * p.my, row * 1.05, &dy);
    }
    for (double t : yt) {
        const Point a = p.at(p.x0, t);
        c.line({p.r.x, a.y}, {p.r.right(), a.y}, grid);
        c.line({p.r.x - x.u() * 0.25, a.y}, {p.r.x, a.y}, x.stroke(kInk));
        c.text({p.r.x - x.u() * 0.35, a.y}, x.num(t, dy), TextStyle{tf, kInk, HAlign::right, VAlign::middle});
    }
    if (x_ticks) {
        const double widest = c.text_width(x.num(p.x1, 0), tf) + x.u();
        for (double t : ticks_in(p.x0, p.x1, p.r.w - 2 * p.mx, widest, &dx)) {
            const Point a = p.at(t, p.y0);
            c.line({a.x, p.r.bottom()}, {a.x, p.r.bottom() + x.u() * 0.3}, x.stroke(kInk));
            if (x_labels) c.text({a.x, p.r.bottom() + x.u() * 0.4}, x.num(t, dx), TextStyle{tf, kInk, HAlign::center, VAlign::top});
        }
    }
    c.stroke_rect(p.r, x.stroke(kInk));
    if (!xlabel.empty())
        c.text({p.r.center().x, p.r.bottom() + x.u() * 0.4 + row}, xlabel, TextStyle{tf, kInk, HAlign::center, VAlign::top});
    if (!ylabel.empty())
        c.text({p.r.x, p.r.y - x.u() * 0.25}, ylabel, TextStyle{tf, kInk, HAlign::left, VAlign::bottom});
}

// A curve's stroke: solid in its method's colour; the perceived brightness (dashed) thinner and
// darker (its colour halfway to the ink), so it stays visible where it runs on the solid curve
// it follows (on a sphere's row the two are a pixel or two apart for most of their length).
Stroke series_stroke(const Ctx& x, const Series& s, double scale) {
    Stroke st = x.stroke(s.color, scale);
    if (!s.dashed) return st;
    st.dashed = true;
    st.width = std::max(2.0, st.width * 0.6);
    const auto mix = [](std::uint8_t a, std::uint8_t b) { return std::uint8_t((int(a) + int(b)) / 2); };
    st.color = Color{mix(s.color.r, kInk.r), mix(s.color.g, kInk.g), mix(s.color.b, kInk.b), 255};
    return st;
}

void curves(Ctx& x, const Plot& p, const std::vector<Series>& series) {
    Canvas& c = x.c;
    c.push_clip(p.r);
    for (const Series& s : series) {
        const Stroke st = series_stroke(x, s, 2.2);
        std::vector<Point> run;
        auto flush = [&] {
            if (run.size() >= 2) c.polyline(run, st);
            run.clear();
        };
        for (std::size_t i = 0; i < s.v.size(); ++i) {
            if (!s.keep.empty() && !s.keep[i]) {
                flush();
                continue;
            }
            run.push_back(p.at(p.x0 + double(i) + s.x_offset, s.v[i]));
        }
        flush();
    }
    c.pop_clip();
}

// One legend entry's width: its sample line and its name.
double entry_width(Ctx& x, const Series& s) {
    return x.c.text_width(s.name, axis_font(x)) + x.u() * 1.3 + (s.dashed ? series_stroke(x, s, 2.5).width * 11 : x.u() * 1.5);
}
double legend_width(Ctx& x, const std::vector<Series>& series) {
    double w = 0;
    for (const Series& s : series)
        if (!s.name.empty()) w += entry_width(x, s);
    return w;
}
// The rows the legend takes in `width` (entries right to left, a new row above when one is full).
int legend_rows(Ctx& x, const std::vector<Series>& series, double width) {
    int rows = 1;
    double used = 0;
    for (auto it = series.rbegin(); it != series.rend(); ++it) {
        if (it->name.empty()) continue;
        const double w = entry_width(x, *it);
        if (used > 0 && used + w > width) ++rows, used = 0;
        used += w;
    }
    return rows;
}

// The legend ending at the plot's right edge, its last row's text bottom at `bottom` (default:
// just above the plot), rows that do not fit the plot's width stacked above.
void legend(Ctx& x, const Plot& p, const std::vector<Series>& series, std::optional<double> bottom = std::nullopt) {
    Canvas& c = x.c;
    const Font f = axis_font(x);
    double yb = bottom.value_or(p.r.y - x.u() * 0.25);
    double xr = p.r.right();
    for (auto it = series.rbegin(); it != series.rend(); ++it) {
        if (it->name.empty()) continue;
        if (xr < p.r.right() && xr - entry_width(x, *it) < p.r.x) xr = p.r.right(), yb -= axis_row(x);
        const double tw = c.text_width(it->name, f);
        c.text({xr, yb}, it->name, TextStyle{f, kInk, HAlign::right, VAlign::bottom});
        const Stroke st = series_stroke(x, *it, 2.5);
        const double ly = yb - f.size * 0.35;
        // A dashed sample is exactly dash, gap, dash long (the dash pattern is 4 widths on, 3 off).
        const double len = it->dashed ? st.width * 11 : x.u() * 1.5;
        c.line({xr - tw - x.u() * 0.4 - len, ly}, {xr - tw - x.u() * 0.4, ly}, st);
        xr -= tw + x.u() * 1.3 + len;
    }
}

void range(const std::vector<Series>& series, double* lo, double* hi) {
    *lo = 1e300, *hi = -1e300;
    for (const Series& s : series)
        for (std::size_t i = 0; i < s.v.size(); ++i) {
            if (!s.keep.empty() && !s.keep[i]) continue;
            if (!std::isfinite(s.v[i])) continue;
            *lo = std::min(*lo, s.v[i]);
            *hi = std::max(*hi, s.v[i]);
        }
    if (*lo > *hi) *lo = 0, *hi = 1;
    const double pad = std::max(1e-4, (*hi - *lo) * 0.08);
    *lo -= pad, *hi += pad;
}

// The profile of one method at the samples `at`: from a recording of the row (or of everything,
// for a slanted line), each sample's visible fragment (the last one drawn there that passed the
// depth test), its floating-point colour clamped to [0, 1] as the 8-bit conversion clamps it, as
// luminance (Rec. 601 weights, as ui::luminance); uncovered samples hold 0 and covered = false.
struct FloatProfile {
    std::vector<double> v;
    std::vector<bool> covered;
    std::vector<std::int64_t> owner;  // the covering polygon (PolygonTrace::polygon), -1 for none
};
FloatProfile float_profile(const Scene& scene, Method m, std::optional<int> row, const std::vector<ui::LinePixel>& at) {
    FloatProfile out;
    out.v.assign(at.size(), 0.0);
    out.covered.assign(at.size(), false);
    out.owner.assign(at.size(), -1);
    Scene s2 = scene;
    s2.shading.method = m;
    TraceFilter filter;
    filter.row = row;
    Result<Traced> t = render_traced(s2, filter);
    if (!t) return out;
    const Recording& rec = t->recording;
    const int w = scene.viewport.width, h = scene.viewport.height, x0 = scene.viewport.x, y0 = scene.viewport.y;
    auto key = [&](int x, int y) { return std::size_t(y - y0) * std::size_t(w) + std::size_t(x - x0); };
    std::unordered_map<std::size_t, std::vector<std::size_t>> wanted;  // pixel -> samples there
    for (std::size_t i = 0; i < at.size(); ++i)
        if (at[i].x >= x0 && at[i].x < x0 + w && at[i].y >= y0 && at[i].y < y0 + h) wanted[key(at[i].x, at[i].y)].push_back(i);
    std::unordered_map<std::size_t, std::uint32_t> visible;  // pixel -> its last depth-passing fragment
    for (std::uint32_t si = 0; si < rec.scanline_count(); ++si) {
        const ScanlineSpan sl = rec.scanline_span(si);
        for (std::uint32_t k = 0; k < sl.pixel_count; ++k) {
            const std::uint32_t pi = sl.first_pixel + k;
            const PixelRecord& p = rec.pixels[pi];
            if (!p.depth_passed) continue;
            const std::size_t kk = key(p.x, sl.y);
            if (wanted.count(kk)) visible[kk] = pi;
        }
    }
    for (const auto& [kk, samples] : wanted) {
        const auto it = visible.find(kk);
        if (it == visible.end()) continue;
        const PixelTrace e = explain_pixel(rec, it->second);
        double c[3];
        for (int ch = 0; ch < 3; ++ch) {
            const double v = e.sample.color[ch];
            // A NaN colour (the deck's shader) is written as the 8-bit value says.
            c[ch] = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : ui::luminance(e.sample.rgba, ch);
        }
        for (std::size_t i : samples) {
            out.v[i] = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
            out.covered[i] = true;
            out.owner[i] = rec.polygon_number(e.polygon);
        }
    }
    return out;
}

bool mentions_mach(const Ctx& x) {
    const LessonStep& s = x.step();
    for (const std::string* t : {&s.title.en, &s.text.en, &x.in.lesson->title.en})
        if (t->find("Mach") != std::string::npos) return true;
    return false;
}

// 1. Which methods, which row or line: the step's profile focus, else its scanline's or pixel's
// row (the drawn part of it, a few pixels more on each side), else the middle row.
struct ProfileSamples {
    std::vector<Method> methods;
    bool along_row = true;
    int row = 0, xa = 0, xb = 0;          // a row: columns [xa, xb)
    ui::ProfileLine line;                 // a line
    std::vector<ui::LinePixel> at;        // the samples' pixels
};
ProfileSamples profile_samples(Ctx& x) {
    const LessonStep& step = x.step();
    const Framebuffer& img0 = x.image();
    ProfileSamples s;
    s.methods = x.in.methods;
    if (s.methods.empty()) {
        s.methods.push_back(step.method);
        if (step.compare_method && *step.compare_method != step.method) s.methods.push_back(*step.compare_method);
    }
    std::sort(s.methods.begin(), s.methods.end());
    const Focus& f = step.show;
    s.row = img0.height / 2, s.xa = 0, s.xb = img0.width;
    if (f.kind == FocusKind::profile) {
        if (f.y == f.y1) {
            s.row = f.y, s.xa = std::min(f.x, f.x1), s.xb = std::max(f.x, f.x1) + 1;
        } else {
            s.along_row = false;
            s.line = ui::ProfileLine{f.x + 0.5, f.y + 0.5, f.x1 + 0.5, f.y1 + 0.5};
        }
    } else if (f.kind == FocusKind::scanline || f.kind == FocusKind::pixel) {
        s.row = f.y;
    }
    s.row = std::clamp(s.row, 0, img0.height - 1);
    const Rgba8 clear = to_rgba8(x.scene().clear_color);
    if (s.along_row && f.kind != FocusKind::profile) {
        int lo = img0.width, hi = -1;
        for (int i = 0; i < img0.width; ++i)
            if (!(img0.at(i, s.row) == clear)) lo = std::min(lo, i), hi = std::max(hi, i);
        if (hi >= lo) s.xa = std::max(0, lo - 3), s.xb = std::min(img0.width, hi + 4);
    }
    if (s.along_row)
        for (int i = s.xa; i < s.xb; ++i) s.at.push_back(ui::LinePixel{i, s.row});
    else
        s.at = ui::line_pixels(s.line, img0.width, img0.height);
    return s;
}

// 2. Each method's profile: the intensities the core computed at the samples, in floating point
// before the 8-bit conversion (so the derivative is the slope of the interpolation, not the
// rounding's steps), which samples a polygon covers, and where the covering polygon changes.
struct MethodProfiles {
    std::vector<std::vector<double>> prof;  // per method
    std::vector<bool> covered;
    std::vector<int> edges;
};
MethodProfiles method_profiles(Ctx& x, const ProfileSamples& s) {
    MethodProfiles out;
    for (Method m : s.methods) {
        const FloatProfile fp = float_profile(x.scene(), m, s.along_row ? std::optional<int>(s.row) : std::nullopt, s.at);
        if (out.prof.empty()) {
            out.covered = fp.covered;
            for (std::size_t i = 1; i < s.at.size(); ++i)
                if (out.covered[i] && out.covered[i - 1] && fp.owner[i] != fp.owner[i - 1] && (out.edges.empty() || out.edges.back() + 1 < int(i)))
                    out.edges.push_back(int(i));
        }
        out.prof.push_back(fp.v);
    }
    return out;
}

// 3. The series: each method's intensity and derivative, and on Mach-band steps its perceived
// brightness (dashed).
void intensity_series(Ctx& x, const ProfileSamples& s, const MethodProfiles& mp, std::vector<Series>* top, std::vector<Series>* der) {
    const std::size_t n = mp.prof.front().size();
    for (std::size_t k = 0; k < s.methods.size(); ++k) {
        Series i;
        i.v = mp.prof[k];
        i.keep = mp.covered;
        i.color = method_color(s.methods[k]);
        i.name = method_word(s.methods[k], x.lang());
        top->push_back(i);
        Series d;
        d.v = ui::derivative(mp.prof[k]);
        d.keep.resize(d.v.size());
        for (std::size_t j = 0; j + 1 < n; ++j) d.keep[j] = mp.covered[j] && mp.covered[j + 1];
        d.x_offset = 1.0;
        d.color = i.color;
        d.name = i.name;
        der->push_back(d);
    }
}
void perceived_series(Ctx& x, const ProfileSamples& s, const MethodProfiles& mp, std::vector<Series>* top) {
    const std::size_t n = mp.prof.front().size();
    const std::vector<bool>& covered = mp.covered;
    for (std::size_t k = 0; k < s.methods.size(); ++k) {
        Series p;
        // The background is not part of the surface the eye compares: outside the covered
        // samples the nearest covered value stands in (else the silhouette's jump would bend the
        // model's curve at both ends).
        std::vector<double> surface = mp.prof[k];
        std::optional<double> last;
        for (std::size_t i = 0; i < n; ++i) {
            if (covered[i]) last = surface[i];
            else if (last) surface[i] = *last;
        }
        const auto first = std::find(covered.begin(), covered.end(), true);
        if (first != covered.end())
            for (auto i = std::size_t(first - covered.begin()); i-- > 0;) surface[i] = surface[std::size_t(first - covered.begin())];
        p.v = ui::perceived_brightness(surface, ui::LateralInhibition{});
        p.keep = covered;
        p.color = method_color(s.methods[k]);
        p.dashed = true;
        p.name = std::string(x.w(W::legend_perceived)) + (s.methods.size() > 1 ? " (" + std::string(method_word(s.methods[k], x.lang())) + ")" : "");
        top->push_back(p);
    }
}

// Measures as a canvas does and draws nothing (a layout tried before it is drawn).
class MeasuringCanvas final : public Canvas {
public:
    explicit MeasuringCanvas(Canvas& c) : c_(c) {}
    void polyline(std::span<const Point>, const Stroke&, bool) override {}
    void fill_polygon(std::span<const Point>, Color) override {}
    void circle(Point, double, const Color*, const Stroke*) override {}
    void text(Point, std::string_view, const TextStyle&) override {}
    double text_width(std::string_view s, const Font& f) override { return c_.text_width(s, f); }
    double ascent(const Font& f) override { return c_.ascent(f); }
    double descent(const Font& f) override { return c_.descent(f); }
    void image(const Framebuffer&, Rect) override {}
    void push_clip(Rect) override {}
    void pop_clip() override {}

private:
    Canvas& c_;
};

// The axis titles with their units: the intensity is the luminance (its RGB weights stated),
// the derivative per pixel.
// ("intensidade (luminância 0,299 R + 0,587 G + 0,114 B)", or the luminance alone where that
// does not fit `width`).
std::string intensity_label(Ctx& x, double width) {
    const std::string lum = subst(x.w(W::axis_luminance), {x.num(0.299, 3), x.num(0.587, 3), x.num(0.114, 3)});
    const std::string full = std::string(x.w(W::axis_intensity)) + " (" + lum + ")";
    return x.c.text_width(full, axis_font(x)) <= width ? full : lum;
}
std::string derivative_label(const Ctx& x) { return std::string(x.w(W::axis_derivative)) + " " + x.w(W::axis_per_pixel); }

// 4. Layout, top to bottom: the title; the intensity's title and the legend (one row, or two
// when they do not fit side by side); the profile (60 %); the derivative's title; the derivative
// (40 %); the x ticks and the x axis's title (the plots share x); the caption. Each plot holds at
// least three ticks a row of text apart: when the caption leaves less, its notes go, the
// perceived brightness's first.
struct ProfileRows {
    double top = 0, cap_top = 0;
    std::vector<std::string> caption;
};
ProfileRows profile_rows(Ctx& x, const std::string& what, std::vector<std::string> caption, double fixed, double need) {
    for (;;) {
        MeasuringCanvas m(x.c);
        Ctx y{m, x.in, x.size, {}};
        const double top = y.title(what), cap_top = y.caption_box(caption);
        if (cap_top - top - fixed >= need || caption.empty()) return ProfileRows{top, cap_top, caption};
        caption.pop_back();
    }
}

void profile_layout(Ctx& x, const ProfileSamples& s, const MethodProfiles& mp, bool perceived, const std::vector<Series>& top_series,
                    const std::vector<Series>& der_series) {
    Canvas& c = x.c;
    const Focus& f = x.step().show;
    std::string what;
    if (s.along_row) what = subst(x.w(W::profile_row_title), {std::to_string(s.row)});
    else
        what = subst(x.w(W::profile_line_title), {std::to_string(f.x), std::to_string(f.y), std::to_string(f.x1), std::to_string(f.y1)});
    std::vector<std::string> caption;
    if (!mp.edges.empty()) caption.push_back(x.w(W::edges_note));
    caption.push_back(x.w(W::derivative_method));
    if (perceived) caption.push_back(x.w(W::perceived_caption));
    const double mg = x.u() * 0.8, row = axis_row(x), gap = x.u() * 0.4;
    const Font tf = axis_font(x);
    // The left margin holds the y ticks' labels ("−0,010").
    const double left = std::max(x.u() * 4.0, c.text_width(x.num(-0.888, 3), tf) + x.u() * 0.8);
    const double width = x.size.width - left - mg;
    const std::string yl1 = intensity_label(x, width), yl2 = derivative_label(x);
    const bool one_row = c.text_width(yl1, tf) + x.u() + legend_width(x, top_series) <= width;
    const double head1 = row * (one_row ? 1 : 1 + legend_rows(x, top_series, width)) + gap, head2 = row + gap, foot = x.u() * 0.4 + 2 * row + gap;
    const double min_plot = 3.3 * row;  // three ticks a row apart, inside the frame's margins
    const ProfileRows rows = profile_rows(x, what, caption, head1 + head2 + foot + gap + mg, 2 * min_plot);
    x.title(what);
    const double cap_top = x.caption_box(rows.caption);
    const double avail = std::max(0.0, cap_top - rows.top - head1 - head2 - foot - gap - mg);
    const double h2 = std::max(avail * 0.4, std::min(min_plot, avail / 2));
    Plot p1, p2;
    p1.r = Rect{left, rows.top + head1, width, avail - h2};
    p2.r = Rect{left, p1.r.bottom() + gap + head2, width, h2};
    p1.x0 = p2.x0 = s.along_row ? s.xa : 0;
    p1.x1 = p2.x1 = s.along_row ? s.xb : double(mp.prof.front().size());
    p1.mx = p2.mx = x.u() * 0.4;
    p1.my = p2.my = row * 0.55;
    range(top_series, &p1.y0, &p1.y1);
    // An intensity that never goes below 0 gets no negative tick (range's margin is inside the frame anyway).
    if (p1.y0 < 0 && p1.y0 + (p1.y1 - p1.y0) * 0.08 / 1.16 >= 0) p1.y0 = 0;
    range(der_series, &p2.y0, &p2.y1);
    // The derivative's scale holds 0, so a constant slope reads as such and 8-bit steps stay
    // small; a margin on both sides (a constant slope is not drawn on the frame).
    p2.y0 = std::min(p2.y0, 0.0), p2.y1 = std::max(p2.y1, 0.0);
    const double pad = (p2.y1 - p2.y0) * 0.08;
    p2.y1 += pad, p2.y0 -= pad;
    fit_y_ticks(&p1, row * 1.05);
    fit_y_ticks(&p2, row * 1.05);
    const std::string xl = x.w(s.along_row ? W::axis_column : W::axis_along_line);
    axes(x, p1, "", yl1, true, false);
    axes(x, p2, xl, yl2);
    c.begin_group("edge");
    for (int e : mp.edges) {
        Stroke st{kGrid, 2.0, true};
        c.line(p1.at(p1.x0 + e, p1.y0), p1.at(p1.x0 + e, p1.y1), st);
        c.line(p2.at(p2.x0 + e, p2.y0), p2.at(p2.x0 + e, p2.y1), st);
    }
    c.end_group();
    c.begin_group("intensity");
    curves(x, p1, top_series);
    c.end_group();
    c.begin_group("derivative");
    curves(x, p2, der_series);
    c.end_group();
    legend(x, p1, top_series, one_row ? std::nullopt : std::optional<double>(p1.r.y - x.u() * 0.25 - row));
}

}  // namespace

void draw_profile(Ctx& x) {
    const ProfileSamples s = profile_samples(x);
    const MethodProfiles mp = method_profiles(x, s);
    const bool perceived = x.in.perceived.value_or(mentions_mach(x));
    std::vector<Series> top_series, der_series;
    intensity_series(x, s, mp, &top_series, &der_series);
    if (perceived) perceived_series(x, s, mp, &top_series);
    profile_layout(x, s, mp, perceived, top_series, der_series);
}

void draw_mach_demo(Ctx& x, bool staircase) {
    Canvas& c = x.c;
    const int steps = 6;
    // The Mach panel's bands and model (ui::synthetic_bands, LateralInhibition's defaults): the
    // figure shows what the window's Mach tab shows, the strip and the curves from one shape, so
    // each step and knee of the strip is where the plot's is.
    const ui::SyntheticBands bands = ui::synthetic_bands(staircase, steps);
    const auto n = double(bands.samples.size());
    const std::vector<double> seen = ui::perceived_brightness(bands.samples, ui::LateralInhibition{});
    const std::string what = staircase ? subst(x.w(W::staircase_title, steps), {std::to_string(steps)}) : std::string(x.w(W::ramp_title));
    const double mg = x.u() * 0.8, left = x.u() * 4.0, min_plot = 3.3 * axis_row(x);
    // The plot holds at least three ticks a row apart (the caption's second note goes if need be).
    const ProfileRows rows = profile_rows(x, what, {x.w(staircase ? W::staircase_caption : W::ramp_caption), x.w(W::perceived_caption)},
                                          mg + x.u() * 4.9, min_plot);
    const double top = x.title(what);
    const double cap_top = x.caption_box(rows.caption);
    const double avail = cap_top - top - mg;
    // The strip: one image column per figure unit, each the shape's value at its centre.
    // The strip takes two fifths of the height, the plot the rest: the plot is where the bands'
    // overshoot is read, and a slide's long caption leaves little height.
    const double plot_h = std::max(avail * 0.6 - x.u() * 3.4, std::min(min_plot, avail - x.u() * 4.9));
    // s[0], the signal, is drawn from its shape (risers vertical, knees exact), not from its
    // samples; its series only names it in the legend.
    std::vector<Series> s(2);
    s[0].color = kInk, s[0].name = x.w(W::signal);
    s[1].v = seen, s[1].color = okabe_ito::vermillion, s[1].dashed = true, s[1].name = x.w(W::legend_perceived);
    // The legend beside the axis title, or a row above it (taken from the strip).
    const double plot_w = x.size.width - left - mg;
    const bool beside = c.text_width(x.w(W::axis_intensity), axis_font(x)) + x.u() + legend_width(x, s) <= plot_w;
    const double legend_row = beside ? 0 : axis_row(x) * legend_rows(x, s, plot_w);
    const Rect strip{left, top, plot_w, avail - plot_h - x.u() * 3.4 - legend_row};
    const int columns = std::max(int(bands.samples.size()), int(std::lround(strip.w)));
    Framebuffer strip_image(columns, 1, Rgba8{});
    for (int i = 0; i < columns; ++i) {
        const double v = ui::shape_at(bands.shape, (i + 0.5) * n / columns);
        const auto g = std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255));
        strip_image.at(i, 0) = Rgba8{g, g, g, 255};
    }
    c.image(strip_image, strip);
    Plot p;
    p.r = Rect{left, strip.bottom() + x.u() * 2.2 + legend_row, strip.w, plot_h};
    p.x0 = 0, p.x1 = n;
    Series signal_samples;
    signal_samples.v = bands.samples;
    range({signal_samples, s[1]}, &p.y0, &p.y1);
    p.my = axis_row(x) * 0.55;
    fit_y_ticks(&p, axis_row(x) * 1.05);
    axes(x, p, "", x.w(W::axis_intensity), false);
    std::vector<Point> signal;
    for (const ui::Breakpoint& b : bands.shape) signal.push_back(p.at(b.x, b.y));
    c.push_clip(p.r);
    c.polyline(signal, x.stroke(kInk, 2.2));
    c.pop_clip();
    curves(x, p, s);
    legend(x, p, s, beside ? std::nullopt : std::optional<double>(p.r.y - x.u() * 0.25 - axis_row(x)));
}

}  // namespace shadestep::fig
