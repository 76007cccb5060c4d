#include "figures/stage_overlay.hpp"

#include "figures/palette.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace shadestep::fig {

namespace {

Stroke stroke(const StageOverlay& o, Color col, double scale) { return Stroke{col, std::max(2.0, o.u / 12.0 * scale), false}; }

Rect plate_of(Canvas& c, const StageOverlay& o, Point at, const std::string& text) {
    Font f;
    f.size = o.u * 0.9;
    f.bold = true;
    const double tw = c.text_width(text, f), pad = f.size * 0.3;
    const double h = c.ascent(f) + c.descent(f);
    return Rect{at.x - tw / 2 - pad, at.y - h / 2 - pad * 0.5, tw + 2 * pad, h + pad};
}

bool overlaps(const Rect& a, const Rect& b) { return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom(); }

Rect badge(Canvas& c, const StageOverlay& o, Point at, const std::string& text, Color bg) {
    Font f;
    f.size = o.u * 0.9;
    f.bold = true;
    const Rect plate = plate_of(c, o, at, text);
    c.begin_group("label");
    c.fill_rect(plate, bg);
    c.text(at, text, TextStyle{f, kPaper, HAlign::center, VAlign::middle});
    c.end_group();
    return plate;
}

// A normal as an arrow of its x, y components (eye space: x right, y up, as the window), its
// length growing with the tilt; one pointing at the viewer is a circled dot.
void normal_arrow(Canvas& c, const StageOverlay& o, Point at, const glm::vec3& n, const std::string& name, StageMarks& m) {
    const Color col = okabe_ito::reddish_purple;
    const double len = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    if (!(len > 0)) return;
    const double xy = std::hypot(double(n.x), double(n.y)) / len;
    Point tip = at;
    if (xy < 0.05) {
        const Stroke st = stroke(o, col, 1.5);
        c.circle(at, o.u * 0.45, nullptr, &st);
        tip = {at.x + o.u * 0.45, at.y - o.u * 0.45};
    } else {
        const double k = o.u * (1.2 + 4.0 * xy) / (xy * len);
        tip = {at.x + n.x * k, at.y - n.y * k};
        c.arrow(at, tip, Stroke{kPaper, stroke(o, col, 1.8).width + 3, false}, o.u * 0.6);
        c.arrow(at, tip, stroke(o, col, 1.8), o.u * 0.6);
    }
    if (!o.labels) return;
    const double dx = tip.x - at.x, dy = tip.y - at.y, d = std::max(1e-6, std::hypot(dx, dy));
    Font f;
    f.size = o.u * 0.85;
    f.bold = true;
    // Beyond the tip; further out, or beside it, when another label is there ("Np" next to "N5").
    const double tw = c.text_width(name, f), th = c.ascent(f) + c.descent(f);
    auto box_at = [&](Point q) { return Rect{q.x - tw / 2, q.y - th / 2, tw, th}; };
    auto hits = [&](const Rect& r) {
        return std::any_of(m.labels.begin(), m.labels.end(),
                           [&](const Rect& q) { return r.x < q.right() && q.x < r.right() && r.y < q.bottom() && q.y < r.bottom(); });
    };
    const double ux = dx / d, uy = dy / d;
    const Point lp = [&] {
        for (double along : {0.9, 1.8, 2.7})
            for (double across : {0.0, 1.2, -1.2, 2.4, -2.4}) {
                const Point q{tip.x + ux * o.u * along - uy * o.u * across, tip.y + uy * o.u * along + ux * o.u * across};
                if (!hits(box_at(q))) return q;
            }
        return Point{tip.x + ux * o.u * 0.9, tip.y + uy * o.u * 0.9};
    }();
    m.labels.push_back(box_at(lp));
    c.begin_group("label");
    c.text(lp, name, TextStyle{f, col, HAlign::center, VAlign::middle});
    c.end_group();
}

}  // namespace

StageMarks draw_stage_overlays(Canvas& c, const StageOverlay& o) {
    StageMarks m;
    const bool phong = o.method == Method::phong;
    const std::vector<WindowVertex>& vs = o.verts;
    // The polygon, its vertices 1 2 3 (labels outward from the centroid).
    if (!vs.empty()) {
        double cx = 0, cy = 0;
        for (const WindowVertex& v : vs) m.vertices.push_back(o.at(v.x, v.y)), cx += v.x, cy += v.y;
        cx /= double(vs.size());
        cy /= double(vs.size());
        m.centroid = o.at(cx, cy);
        c.polyline(m.vertices, Stroke{kPaper, stroke(o, kInk, 1.5).width + 4, false}, true);
        c.polyline(m.vertices, stroke(o, kInk, 1.5), true);
        m.vertex_radius = o.u * 0.2;
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const Point p = m.vertices[i];
            c.begin_group("mark");
            c.circle(p, m.vertex_radius, &kInk, nullptr);
            c.end_group();
            if (vs[i].label == 0) continue;
            double dx = p.x - m.centroid.x, dy = p.y - m.centroid.y;
            const double len = std::max(1e-6, std::hypot(dx, dy));
            dx /= len, dy /= len;
            const std::string k = std::to_string(vs[i].label);
            // The normal first: the label, on top, stays readable where the arrow runs under it.
            if (phong) normal_arrow(c, o, p, vs[i].N, "N" + k, m);
            if (o.labels) m.labels.push_back(badge(c, o, {p.x + dx * o.u * 1.1, p.y + dy * o.u * 1.1}, k, kInk));
        }
    }
    // The scanline: its covered cells, the line, points 4 and 5.
    if (o.scanline) {
        const ScanlineTrace& sl = *o.scanline;
        const double y = sl.y + 0.5;
        if (o.s >= 10) {
            const Stroke cell_edge = stroke(o, kScanlineColor, 0.8);
            for (int i = sl.x_begin; i < sl.x_end; ++i) {
                const Point a = o.at(i, sl.y + 1), b = o.at(i + 1, sl.y);
                c.stroke_rect(Rect{a.x, a.y, b.x - a.x, b.y - a.y}, cell_edge);
            }
        }
        const Point a = o.at(std::min(sl.p4.x, double(sl.x_begin)) - 1.0, y), b = o.at(std::max(sl.p5.x, double(sl.x_end)) + 1.0, y);
        c.line(a, b, Stroke{kPaper, stroke(o, kScanlineColor, 1.5).width + 4, false});
        c.line(a, b, stroke(o, kScanlineColor, 1.5));
        for (int which = 4; which <= 5; ++which) {
            const EdgePoint& e = which == 4 ? sl.p4 : sl.p5;
            const Point p = o.at(e.x, y);
            (which == 4 ? m.p4 : m.p5) = p;
            m.point_radius = o.u * 0.3;
            c.begin_group("mark");
            c.circle(p, m.point_radius, &kScanlineColor, nullptr);
            c.end_group();
            const std::string n = std::to_string(which);
            if (o.labels) {
                // Above the point, outward; higher, or below, when a vertex's label is there (a
                // point on a vertex).
                const double sx = (which == 4 ? -1 : 1) * o.u * 0.9;
                Point at{p.x + sx, p.y - o.u * 0.9};
                for (double dy : {-0.9, -2.0, 0.9, 2.0, -3.1}) {
                    at = Point{p.x + sx, p.y + dy * o.u};
                    const Rect r = plate_of(c, o, at, n);
                    if (std::none_of(m.labels.begin(), m.labels.end(), [&](const Rect& q) { return overlaps(r, q); })) break;
                }
                m.labels.push_back(badge(c, o, at, n, kScanlineColor));
            }
            if (phong) normal_arrow(c, o, p, e.N, "N" + n, m);
        }
    }
    // Pixel p: its cell outlined (grown when cells are small), the label below it.
    if (o.pixel) {
        const PixelSample& ps = o.pixel->sample;
        const Point a = o.at(ps.x, ps.y + 1), b = o.at(ps.x + 1, ps.y);
        const double grow = o.s < 10 ? o.u * 0.3 : 0;
        m.pixel = Rect{a.x - grow, a.y - grow, b.x - a.x + 2 * grow, b.y - a.y + 2 * grow};
        c.begin_group("mark-p");
        c.stroke_rect(m.pixel, Stroke{kPaper, stroke(o, kPixelColor, 2.5).width + 4, false});
        c.stroke_rect(m.pixel, stroke(o, kPixelColor, 2.5));
        c.end_group();
        if (o.labels) m.labels.push_back(badge(c, o, {m.pixel.center().x, m.pixel.bottom() + o.u * 0.75}, "p", kPixelColor));
        if (phong) normal_arrow(c, o, m.pixel.center(), o.pixel->Np, "Np", m);
    }
    return m;
}

}  // namespace shadestep::fig
