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

// Tick values for [lo, hi]: a step of 1, 2 or 5 times a power of ten, about `n` ticks.
std::vector<double> ticks(double lo, double hi, int n, int* decimals) {
    const double raw = (hi - lo) / std::max(1, n);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = p;
    for (double k : {1.0, 2.0, 5.0, 10.0})
        if (p * k >= raw) {
            step = p * k;
            break;
        }
    *decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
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
    Point at(double x, double y) const {
        return {r.x + (x - x0) / (x1 - x0) * r.w, r.bottom() - (y - y0) / (y1 - y0) * r.h};
    }
};

// Axes, ticks with labels in the figure's language, axis titles.
void axes(Ctx& x, const Plot& p, const std::string& xlabel, const std::string& ylabel, bool x_ticks = true) {
    Canvas& c = x.c;
    const Font tf = x.font(0.85);
    const Stroke grid{Color{225, 225, 225}, 2.0, false};
    int dy = 0, dx = 0;
    for (double t : ticks(p.y0, p.y1, 4, &dy)) {
        const Point a = p.at(p.x0, t);
        c.line(a, {p.r.right(), a.y}, grid);
        c.text({p.r.x - x.u() * 0.3, a.y}, x.num(t, dy), TextStyle{tf, kInk, HAlign::right, VAlign::middle});
    }
    if (x_ticks)
        for (double t : ticks(p.x0, p.x1, 6, &dx)) {
            const Point a = p.at(t, p.y0);
            c.line({a.x, p.r.bottom()}, {a.x, p.r.bottom() + x.u() * 0.3}, x.stroke(kInk));
            c.text({a.x, p.r.bottom() + x.u() * 0.4}, x.num(t, dx), TextStyle{tf, kInk, HAlign::center, VAlign::top});
        }
    c.stroke_rect(p.r, x.stroke(kInk));
    if (!xlabel.empty())
        c.text({p.r.center().x, p.r.bottom() + x.u() * 0.5 + tf.size * 1.2}, xlabel, TextStyle{tf, kInk, HAlign::center, VAlign::top});
    if (!ylabel.empty())
        c.text({p.r.x, p.r.y - x.u() * 0.3}, ylabel, TextStyle{tf, kInk, HAlign::left, VAlign::bottom});
}

void curves(Ctx& x, const Plot& p, const std::vector<Series>& series) {
    Canvas& c = x.c;
    c.push_clip(p.r);
    for (const Series& s : series) {
        Stroke st = x.stroke(s.color, 2.2);
        st.dashed = s.dashed;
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

// A legend row above the plot's top right corner; returns its height.
void legend(Ctx& x, const Plot& p, const std::vector<Series>& series) {
    Canvas& c = x.c;
    const Font f = x.font(0.85);
    double xr = p.r.right();
    for (auto it = series.rbegin(); it != series.rend(); ++it) {
        if (it->name.empty()) continue;
        const double tw = c.text_width(it->name, f);
        c.text({xr, p.r.y - x.u() * 0.3}, it->name, TextStyle{f, kInk, HAlign::right, VAlign::bottom});
        Stroke st = x.stroke(it->color, 2.5);
        st.dashed = it->dashed;
        const double ly = p.r.y - x.u() * 0.3 - f.size * 0.35;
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

// 4. Layout: title, caption, the profile (60 %) above its derivative (40 %), the edges on both.
void profile_layout(Ctx& x, const ProfileSamples& s, const MethodProfiles& mp, bool perceived, const std::vector<Series>& top_series,
                    const std::vector<Series>& der_series) {
    Canvas& c = x.c;
    const Focus& f = x.step().show;
    std::string what;
    if (s.along_row) what = subst(x.w(W::profile_row_title), {std::to_string(s.row)});
    else
        what = subst(x.w(W::profile_line_title), {std::to_string(f.x), std::to_string(f.y), std::to_string(f.x1), std::to_string(f.y1)});
    const double top = x.title(what);
    std::vector<std::string> caption;
    if (!mp.edges.empty()) caption.push_back(x.w(W::edges_note));
    caption.push_back(x.w(W::derivative_method));
    if (perceived) caption.push_back(x.w(W::perceived_caption));
    const double cap_top = x.caption_box(caption);
    const double mg = x.u() * 0.8, left = x.u() * 4.0;
    const double label_h = x.u() * 2.6;
    const double avail = cap_top - top - mg - x.u() * 1.6 - 2 * label_h - x.u() * 2.0;
    Plot p1, p2;
    p1.r = Rect{left, top + x.u() * 1.6, x.size.width - left - mg, avail * 0.6};
    p2.r = Rect{left, p1.r.bottom() + label_h + x.u() * 2.0, p1.r.w, avail * 0.4};
    p1.x0 = p2.x0 = s.along_row ? s.xa : 0;
    p1.x1 = p2.x1 = s.along_row ? s.xb : double(mp.prof.front().size());
    range(top_series, &p1.y0, &p1.y1);
    range(der_series, &p2.y0, &p2.y1);
    // The derivative's scale holds 0, so a constant slope reads as such and 8-bit steps stay
    // small; a margin on both sides (a constant slope is not drawn on the frame).
    p2.y0 = std::min(p2.y0, 0.0), p2.y1 = std::max(p2.y1, 0.0);
    const double pad = (p2.y1 - p2.y0) * 0.08;
    p2.y1 += pad, p2.y0 -= pad;
    const std::string xl = x.w(s.along_row ? W::axis_column : W::axis_along_line);
    axes(x, p1, xl, x.w(W::axis_intensity));
    axes(x, p2, xl, x.w(W::axis_derivative));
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
    legend(x, p1, top_series);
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
    const double top = x.title(staircase ? subst(x.w(W::staircase_title, steps), {std::to_string(steps)}) : std::string(x.w(W::ramp_title)));
    const double cap_top = x.caption_box({x.w(staircase ? W::staircase_caption : W::ramp_caption), x.w(W::perceived_caption)});
    const double mg = x.u() * 0.8, left = x.u() * 4.0;
    const double avail = cap_top - top - mg;
    // The strip: one image column per figure unit, each the shape's value at its centre.
    // The strip takes two fifths of the height, the plot the rest: the plot is where the bands'
    // overshoot is read, and a slide's long caption leaves little height.
    const Rect strip{left, top, x.size.width - left - mg, avail * 0.4};
    const int columns = std::max(int(bands.samples.size()), int(std::lround(strip.w)));
    Framebuffer strip_image(columns, 1, Rgba8{});
    for (int i = 0; i < columns; ++i) {
        const double v = ui::shape_at(bands.shape, (i + 0.5) * n / columns);
        const auto g = std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255));
        strip_image.at(i, 0) = Rgba8{g, g, g, 255};
    }
    c.image(strip_image, strip);
    Plot p;
    p.r = Rect{left, strip.bottom() + x.u() * 2.2, strip.w, avail * 0.6 - x.u() * 3.4};
    p.x0 = 0, p.x1 = n;
    // s[0], the signal, is drawn from its shape (risers vertical, knees exact), not from its
    // samples; its series only names it in the legend.
    std::vector<Series> s(2);
    s[0].color = kInk, s[0].name = x.w(W::signal);
    s[1].v = seen, s[1].color = okabe_ito::vermillion, s[1].dashed = true, s[1].name = x.w(W::legend_perceived);
    Series signal_samples;
    signal_samples.v = bands.samples;
    range({signal_samples, s[1]}, &p.y0, &p.y1);
    axes(x, p, "", x.w(W::axis_intensity), false);
    std::vector<Point> signal;
    for (const ui::Breakpoint& b : bands.shape) signal.push_back(p.at(b.x, b.y));
    c.push_clip(p.r);
    c.polyline(signal, x.stroke(kInk, 2.2));
    c.pop_clip();
    curves(x, p, s);
    legend(x, p, s);
}

}  // namespace shadestep::fig
