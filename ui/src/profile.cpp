#include "shadestep/ui/profile.hpp"

#include <algorithm>
#include <cmath>

namespace shadestep::ui {

double luminance(const Rgba8& c, int channel) {
    switch (channel) {
        case 0: return c.r / 255.0;
        case 1: return c.g / 255.0;
        case 2: return c.b / 255.0;
        default: return (0.299 * c.r + 0.587 * c.g + 0.114 * c.b) / 255.0;
    }
}

std::vector<double> row_profile(const Framebuffer& image, int y, int channel) {
    std::vector<double> out;
    if (y < 0 || y >= image.height) return out;
    out.reserve(std::size_t(image.width));
    for (int x = 0; x < image.width; ++x) out.push_back(luminance(image.at(x, y), channel));
    return out;
}

std::vector<double> derivative(std::span<const double> v) {
    std::vector<double> d;
    if (v.size() < 2) return d;
    d.reserve(v.size() - 1);
    for (std::size_t i = 0; i + 1 < v.size(); ++i) d.push_back(v[i + 1] - v[i]);
    return d;
}

std::vector<double> gaussian_kernel(double sigma) {
    if (!(sigma > 0.0)) return {1.0};
    const int r = int(std::ceil(3.0 * sigma));
    std::vector<double> k(std::size_t(2 * r + 1));
    double sum = 0;
    for (int i = -r; i <= r; ++i) {
        const double g = std::exp(-0.5 * double(i) * double(i) / (sigma * sigma));
        k[std::size_t(i + r)] = g;
        sum += g;
    }
    for (double& g : k) g /= sum;
    return k;
}

std::vector<double> convolve(std::span<const double> v, std::span<const double> kernel) {
    std::vector<double> out(v.size(), 0.0);
    if (v.empty()) return out;
    const int r = int(kernel.size() / 2);
    const int n = int(v.size());
    for (int i = 0; i < n; ++i) {
        double acc = 0;
        for (int j = -r; j <= r; ++j) {
            const int k = std::clamp(i + j, 0, n - 1);
            acc += kernel[std::size_t(j + r)] * v[std::size_t(k)];
        }
        out[std::size_t(i)] = acc;
    }
    return out;
}

std::vector<double> perceived_brightness(std::span<const double> v, const LateralInhibition& m) {
    const std::vector<double> kc = gaussian_kernel(m.sigma_center);
    const std::vector<double> ks = gaussian_kernel(m.sigma_surround);
    const std::vector<double> c = convolve(v, kc);
    const std::vector<double> s = convolve(v, ks);
    std::vector<double> p(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) p[i] = c[i] + m.strength * (c[i] - s[i]);
    return p;
}

double step_overshoot(double a, double b, const LateralInhibition& m) {
    const std::vector<double> g = gaussian_kernel(m.sigma_surround);
    const std::size_t r = g.size() / 2;
    double w = 0;  // weight of the bright side seen from the first bright sample: offsets j >= 0
    for (std::size_t i = r; i < g.size(); ++i) w += g[i];
    return m.strength * (b - a) * (1.0 - w);
}

std::vector<int> polygon_edges(const Recording& rec, int y, int width) {
    std::vector<int> edges;
    if (width <= 1) return edges;
    std::vector<std::int64_t> owner(std::size_t(width), -1);
    for (std::uint32_t si = 0; si < rec.scanline_count(); ++si) {
        if (rec.scanline_row(si) != y) continue;
        const ScanlineSpan sl = rec.scanline_span(si);
        for (std::uint32_t i = 0; i < sl.pixel_count; ++i) {
            const PixelRecord& p = rec.pixels[sl.first_pixel + i];
            if (!p.depth_passed || p.x >= width) continue;
            owner[p.x] = rec.polygon_number(sl.polygon);
        }
    }
    for (int x = 1; x < width; ++x) {
        if (owner[std::size_t(x)] != owner[std::size_t(x - 1)]) edges.push_back(x);
    }
    return edges;
}

std::vector<LinePixel> line_pixels(const ProfileLine& l, int width, int height) {
    std::vector<LinePixel> out;
    if (width <= 0 || height <= 0) return out;
    const double len = l.length();
    // Bounded by the image's diagonal: a line from a state file cannot ask for a billion samples.
    const double diagonal = std::hypot(double(width), double(height));
    const std::size_t n = std::size_t(std::clamp(std::ceil(std::isfinite(len) ? len : 0.0), 1.0, std::ceil(diagonal) * 2)) + 1;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) / double(n - 1);
        const double x = l.ax + (l.bx - l.ax) * t, y = l.ay + (l.by - l.ay) * t;
        LinePixel p;
        p.x = std::isfinite(x) ? int(std::clamp(std::floor(x), 0.0, double(width - 1))) : 0;
        p.y = std::isfinite(y) ? int(std::clamp(std::floor(y), 0.0, double(height - 1))) : 0;
        out.push_back(p);
    }
    return out;
}

std::vector<double> line_profile(const Framebuffer& image, const ProfileLine& line, int channel) {
    std::vector<double> out;
    for (const LinePixel& p : line_pixels(line, image.width, image.height)) out.push_back(luminance(image.at(p.x, p.y), channel));
    return out;
}

std::vector<int> line_polygon_edges(const Recording& rec, const ProfileLine& line, int width, int height) {
    std::vector<int> edges;
    const std::vector<LinePixel> px = line_pixels(line, width, height);
    if (px.size() < 2) return edges;
    // The scanlines of each row the line crosses, then each sample's owner among them.
    std::vector<std::vector<std::uint32_t>> rows(static_cast<std::size_t>(height));
    std::vector<bool> wanted(std::size_t(height), false);
    for (const LinePixel& p : px) wanted[std::size_t(p.y)] = true;
    for (std::uint32_t i = 0; i < rec.scanline_count(); ++i) {
        const int y = rec.scanline_row(i);
        if (y >= 0 && y < height && wanted[std::size_t(y)]) rows[std::size_t(y)].push_back(i);
    }
    std::vector<std::int64_t> owner(px.size(), -1);
    for (std::size_t k = 0; k < px.size(); ++k) {
        for (std::uint32_t si : rows[std::size_t(px[k].y)]) {
            const ScanlineSpan sl = rec.scanline_span(si);
            if (px[k].x < sl.x_begin || px[k].x >= sl.x_end) continue;
            for (std::uint32_t i = 0; i < sl.pixel_count; ++i) {
                const PixelRecord& p = rec.pixels[sl.first_pixel + i];
                if (p.depth_passed && int(p.x) == px[k].x) owner[k] = rec.polygon_number(sl.polygon);
            }
        }
    }
    for (std::size_t k = 1; k < px.size(); ++k) {
        if (owner[k] != owner[k - 1]) edges.push_back(int(k));
    }
    return edges;
}

std::vector<double> bands_ramp(int n, double low, double high) {
    std::vector<double> v(std::size_t(std::max(n, 0)));
    const double a = n / 3.0, b = 2.0 * n / 3.0;
    for (int i = 0; i < n; ++i) {
        const double x = i + 0.5;
        v[std::size_t(i)] = x < a ? low : x > b ? high : low + (high - low) * (x - a) / (b - a);
    }
    return v;
}

std::vector<double> bands_steps(int n, int steps, double low, double high) {
    steps = std::max(steps, 1);
    std::vector<double> v(std::size_t(std::max(n, 0)));
    for (int i = 0; i < n; ++i) {
        const int k = std::min(steps - 1, i * steps / std::max(n, 1));
        v[std::size_t(i)] = steps == 1 ? low : low + (high - low) * k / (steps - 1);
    }
    return v;
}

double shape_at(std::span<const Breakpoint> shape, double x) {
    if (shape.empty()) return 0.0;
    if (x < shape.front().x) return shape.front().y;
    for (std::size_t i = 1; i < shape.size(); ++i) {
        const Breakpoint& a = shape[i - 1];
        const Breakpoint& b = shape[i];
        if (x >= b.x) continue;  // past this piece (or a riser at b.x: its right-hand value comes later)
        return b.x > a.x ? a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x) : b.y;
    }
    return shape.back().y;
}

SyntheticBands synthetic_bands(bool staircase, int steps, int n) {
    SyntheticBands out;
    n = std::max(n, 2);
    if (staircase) {
        out.samples = bands_steps(n, steps);
        // A riser at each cell boundary where the samples change.
        out.shape.push_back(Breakpoint{0.0, out.samples.front()});
        for (int i = 1; i < n; ++i) {
            const double before = out.samples[std::size_t(i - 1)], after = out.samples[std::size_t(i)];
            if (after == before) continue;
            out.shape.push_back(Breakpoint{double(i), before});
            out.shape.push_back(Breakpoint{double(i), after});
        }
        out.shape.push_back(Breakpoint{double(n), out.samples.back()});
        return out;
    }
    const double low = 0.2, high = 0.8, a = 0.4 * n, b = 0.6 * n;
    out.shape = {Breakpoint{0.0, low}, Breakpoint{a, low}, Breakpoint{b, high}, Breakpoint{double(n), high}};
    out.samples.resize(std::size_t(n));
    for (int i = 0; i < n; ++i) out.samples[std::size_t(i)] = shape_at(out.shape, i + 0.5);
    return out;
}

void simplify_polyline(std::vector<PlotPoint>* points, float tolerance) {
    std::vector<PlotPoint>& p = *points;
    if (p.size() < 3) return;
    // From the anchor (the last kept point), the slopes that pass within `tolerance` of every
    // point since the anchor form an interval [lo, hi]. A candidate end point whose own slope
    // lies in it can replace all the points before it; the first that does not closes the segment
    // at the previous point, which becomes the next anchor.
    std::size_t kept = 1;  // p[0] stays
    std::size_t anchor = 0;
    double lo = -1e300, hi = 1e300;
    for (std::size_t i = 1; i < p.size(); ++i) {
        const double dx = double(p[i].x) - double(p[anchor].x);
        const double dy = double(p[i].y) - double(p[anchor].y);
        const double slope = dx > 0 ? dy / dx : 0.0;
        const bool fits = dx > 0 && slope >= lo && slope <= hi && std::isfinite(slope);
        if (!fits && i - 1 != anchor) {
            // Close the segment at p[i-1] and start again from it.
            p[kept++] = p[i - 1];
            anchor = i - 1;
            lo = -1e300, hi = 1e300;
            --i;  // p[i] again, from the new anchor
            continue;
        }
        if (!fits) {  // x did not increase (or a non-finite value) right after the anchor: keep p[i]
            p[kept++] = p[i];
            anchor = i;
            lo = -1e300, hi = 1e300;
            continue;
        }
        lo = std::max(lo, (dy - double(tolerance)) / dx);
        hi = std::min(hi, (dy + double(tolerance)) / dx);
    }
    if (anchor != p.size() - 1) p[kept++] = p.back();
    p.resize(kept);
}

}  // namespace shadestep::ui
