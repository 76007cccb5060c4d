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
    f.size = std::max(o.min_text, o.u * 0.9);
    f.bold = true;
    const double tw = c.text_width(text, f), pad = f.size * 0.3;
    const double h = c.ascent(f) + c.descent(f);
    return Rect{at.x - tw / 2 - pad, at.y - h / 2 - pad * 0.5, tw + 2 * pad, h + pad};
}

bool overlaps(const Rect& a, const Rect& b) { return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom(); }

Rect badge(Canvas& c, const StageOverlay& o, Point at, const std::string& text, Color bg) {
    Font f;
    f.size = std::max(o.min_text, o.u * 0.9);
    f.bold = true;
    const Rect plate = plate_of(c, o, at, text);
    c.begin_group("label");
    c.fill_rect(plate, bg);
    c.text(at, text, TextStyle{f, kPaper, HAlign::center, VAlign::middle});
    c.end_group();
    return plate;
}

// A normal as an arrow of its x, y components (eye space: x right, y up, as the window), its
// length growing with the tilt; one pointing at the viewer is a circled dot. Where it ends
// (its name goes beyond the tip); false for a zero normal (nothing drawn).
bool normal_tip(const StageOverlay& o, Point at, const glm::vec3& n, Point* tip) {
    const double len = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    if (!(len > 0)) return false;
    const double xy = std::hypot(double(n.x), double(n.y)) / len;
    if (xy < 0.05) {
        *tip = {at.x + o.u * 0.45, at.y - o.u * 0.45};
    } else {
        const double k = o.u * (1.2 + 4.0 * xy) / (xy * len);
        *tip = {at.x + n.x * k, at.y - n.y * k};
    }
    return true;
}

void draw_normal_arrow(Canvas& c, const StageOverlay& o, Point at, const glm::vec3& n) {
    const Color col = okabe_ito::reddish_purple;
    Point tip;
    if (!normal_tip(o, at, n, &tip)) return;
    const double len = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    if (std::hypot(double(n.x), double(n.y)) / len < 0.05) {
        const Stroke st = stroke(o, col, 1.5);
        c.circle(at, o.u * 0.45, nullptr, &st);
    } else {
        c.arrow(at, tip, Stroke{kPaper, stroke(o, col, 1.8).width + 3, false}, o.u * 0.6);
        c.arrow(at, tip, stroke(o, col, 1.8), o.u * 0.6);
    }
}

Font name_font(const StageOverlay& o) {
    Font f;
    f.size = std::max(o.min_text, o.u * 0.85);
    f.bold = true;
    return f;
}

// --- The labels: placed first, drawn with their marks -----------------------------------------
// Each label's first place is where it always went (a vertex's outward from the centroid, 4 and 5
// above their points or a free row nearby, p under its cell, a normal's name beyond its tip).
// Where two plates would overlap (a polygon a few cells across at 400x400: its 1 2 3 4 5 p pile
// up), the labels declutter: the focus's own (p on a pixel step, 4 and 5 on a scanline step, 1 2 3
// on a polygon step) keep their place, or the nearest free one; every other label keeps its place
// if it is free, else moves out on a leader to a free place around its mark, else is left out.
struct Label {
    bool badge = true;        // a plate with the text on it (1 2 3 4 5 p); else a normal's name
    std::string text;
    Color colour;             // the plate's, or the name's
    Point mark;               // what it names
    double mark_r = 0;        // the mark's radius: a leader starts outside it
    Point at;                 // its centre
    Rect plate;
    bool focus = false;
    bool shown = true;
    bool leader = false;
};

bool hits_any(const Rect& r, const std::vector<Rect>& placed) {
    return std::any_of(placed.begin(), placed.end(), [&](const Rect& q) { return overlaps(r, q); });
}

// Whether a label's plate stays where the overlay's labels must stay.
bool in_bounds(const StageOverlay& o, const Rect& r) {
    return !o.bounds || (r.x >= o.bounds->x && r.y >= o.bounds->y && r.right() <= o.bounds->right() && r.bottom() <= o.bounds->bottom());
}
// Free: in bounds and clear of the plates placed and of the marks.
bool free_at(const StageOverlay& o, const Rect& r, const std::vector<Rect>& placed) { return in_bounds(o, r) && !hits_any(r, placed); }

Rect name_box(Canvas& c, const StageOverlay& o, Point q, const std::string& name) {
    const Font f = name_font(o);
    const double tw = c.text_width(name, f), th = c.ascent(f) + c.descent(f);
    return Rect{q.x - tw / 2, q.y - th / 2, tw, th};
}

// A normal's name beyond its tip; further out, or beside it, when another label is there ("Np"
// next to "N5").
Label name_label(Canvas& c, const StageOverlay& o, Point at, const glm::vec3& n, const std::string& name, const std::vector<Rect>& placed) {
    Label l;
    l.badge = false;
    l.text = name;
    l.colour = okabe_ito::reddish_purple;
    l.mark = at;
    Point tip;
    if (!normal_tip(o, at, n, &tip)) {
        l.shown = false;
        return l;
    }
    l.mark = tip;
    const double dx = tip.x - at.x, dy = tip.y - at.y, d = std::max(1e-6, std::hypot(dx, dy));
    const double ux = dx / d, uy = dy / d;
    l.at = [&] {
        for (double along : {0.9, 1.8, 2.7})
            for (double across : {0.0, 1.2, -1.2, 2.4, -2.4}) {
                const Point q{tip.x + ux * o.u * along - uy * o.u * across, tip.y + uy * o.u * along + ux * o.u * across};
                if (free_at(o, name_box(c, o, q, name), placed)) return q;
            }
        return Point{tip.x + ux * o.u * 0.9, tip.y + uy * o.u * 0.9};
    }();
    l.plate = name_box(c, o, l.at, name);
    return l;
}

Label badge_label(Canvas& c, const StageOverlay& o, Point mark, double mark_r, Point at, const std::string& text, Color bg) {
    Label l;
    l.text = text;
    l.colour = bg;
    l.mark = mark;
    l.mark_r = mark_r;
    l.at = at;
    l.plate = plate_of(c, o, at, text);
    return l;
}

// The marks a label must not cover: the dots of 1 2 3 and of 4 5, pixel p's cell.
std::vector<Rect> mark_rects(const StageOverlay& o) {
    std::vector<Rect> out;
    const auto dot = [&](Point p, double r) { out.push_back(Rect{p.x - r, p.y - r, 2 * r, 2 * r}); };
    for (const WindowVertex& v : o.verts) dot(o.at(v.x, v.y), o.u * 0.2);
    if (o.scanline) {
        dot(o.at(o.scanline->p4.x, o.scanline->y + 0.5), o.u * 0.3);
        dot(o.at(o.scanline->p5.x, o.scanline->y + 0.5), o.u * 0.3);
    }
    if (o.pixel) {
        const Point a = o.at(o.pixel->sample.x, o.pixel->sample.y + 1), b = o.at(o.pixel->sample.x + 1, o.pixel->sample.y);
        const double grow = o.s < 10 ? o.u * 0.3 : 0;
        out.push_back(Rect{a.x - grow, a.y - grow, b.x - a.x + 2 * grow, b.y - a.y + 2 * grow});
    }
    return out;
}

// The labels in the order they are drawn, each at its first place (as the overlays always put them).
std::vector<Label> first_places(Canvas& c, const StageOverlay& o) {
    std::vector<Label> out;
    std::vector<Rect> placed = mark_rects(o);
    const auto add = [&](Label l) {
        if (l.shown) placed.push_back(l.plate);
        out.push_back(std::move(l));
    };
    const bool phong = o.method == Method::phong;
    const std::vector<WindowVertex>& vs = o.verts;
    const bool focus_polygon = !o.scanline && !o.pixel, focus_scanline = o.scanline && !o.pixel;
    if (!vs.empty()) {
        double cx = 0, cy = 0;
        for (const WindowVertex& v : vs) cx += v.x, cy += v.y;
        const Point centroid = o.at(cx / double(vs.size()), cy / double(vs.size()));
        for (const WindowVertex& v : vs) {
            if (v.label == 0) continue;
            const Point p = o.at(v.x, v.y);
            double dx = p.x - centroid.x, dy = p.y - centroid.y;
            const double len = std::max(1e-6, std::hypot(dx, dy));
            dx /= len, dy /= len;
            const std::string k = std::to_string(v.label);
            if (phong) add(name_label(c, o, p, v.N, "N" + k, placed));
            Label b = badge_label(c, o, p, o.u * 0.2, {p.x + dx * o.u * 1.1, p.y + dy * o.u * 1.1}, k, kInk);
            b.focus = focus_polygon;
            add(b);
        }
    }
    if (o.scanline) {
        const ScanlineTrace& sl = *o.scanline;
        const double y = sl.y + 0.5;
        for (int which = 4; which <= 5; ++which) {
            const EdgePoint& e = which == 4 ? sl.p4 : sl.p5;
            const Point p = o.at(e.x, y);
            const std::string n = std::to_string(which);
            const double sx = (which == 4 ? -1 : 1) * o.u * 0.9;
            Point at{p.x + sx, p.y - o.u * 0.9};
            for (double dy : {-0.9, -2.0, 0.9, 2.0, -3.1}) {
                at = Point{p.x + sx, p.y + dy * o.u};
                if (!hits_any(plate_of(c, o, at, n), placed)) break;
            }
            Label b = badge_label(c, o, p, o.u * 0.3, at, n, kScanlineColor);
            b.focus = focus_scanline;
            add(b);
            if (phong) add(name_label(c, o, p, e.N, "N" + n, placed));
        }
    }
    if (o.pixel) {
        const PixelSample& ps = o.pixel->sample;
        const Point a = o.at(ps.x, ps.y + 1), b = o.at(ps.x + 1, ps.y);
        const double grow = o.s < 10 ? o.u * 0.3 : 0;
        const Rect cell{a.x - grow, a.y - grow, b.x - a.x + 2 * grow, b.y - a.y + 2 * grow};
        Label l = badge_label(c, o, cell.center(), std::max(cell.w, cell.h) / 2, {cell.center().x, cell.bottom() + o.u * 0.75}, "p",
                              kPixelColor);
        l.focus = true;
        add(l);
        if (phong) add(name_label(c, o, cell.center(), o.pixel->Np, "Np", placed));
    }
    return out;
}

// Declutter (see Label): nothing moves while no two plates overlap.
void declutter(Canvas& c, const StageOverlay& o, std::vector<Label>* labels) {
    std::vector<Rect> all;
    for (const Label& l : *labels)
        if (l.shown) all.push_back(l.plate);
    const std::vector<Rect> marks = mark_rects(o);
    bool crowded = false;
    for (std::size_t i = 0; i < all.size() && !crowded; ++i) {
        crowded = hits_any(all[i], marks) || !in_bounds(o, all[i]);
        for (std::size_t j = i + 1; j < all.size() && !crowded; ++j) crowded = overlaps(all[i], all[j]);
    }
    if (!crowded) return;
    // The focus's plates first, then p, 4, 5, 1, 2, 3 (the most particular first), the names last.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < labels->size(); ++i)
        if ((*labels)[i].focus) order.push_back(i);
    for (std::size_t i = labels->size(); i-- > 0;)
        if (!(*labels)[i].focus && (*labels)[i].badge) order.push_back(i);
    for (std::size_t i = 0; i < labels->size(); ++i)
        if (!(*labels)[i].badge) order.push_back(i);
    std::vector<Rect> placed = marks;
    for (std::size_t i : order) {
        Label& l = (*labels)[i];
        if (!l.shown) continue;
        if (free_at(o, l.plate, placed)) {
            placed.push_back(l.plate);
            continue;
        }
        l.shown = false;
        if (!l.badge) continue;  // a normal's name is left out: its arrow stays
        // Around its mark, further out, starting from the side it was on.
        const double base = std::atan2(l.at.y - l.mark.y, l.at.x - l.mark.x);
        for (double ring : {2.2, 3.3, 4.4}) {
            for (double turn : {0.0, 0.6, -0.6, 1.2, -1.2, 1.8, -1.8, 2.4, -2.4, 3.14159}) {
                const double r = l.mark_r + o.u * ring;
                const Point q{l.mark.x + r * std::cos(base + turn), l.mark.y + r * std::sin(base + turn)};
                const Rect plate = plate_of(c, o, q, l.text);
                if (!free_at(o, plate, placed)) continue;
                l.at = q;
                l.plate = plate;
                l.shown = true;
                l.leader = true;
                break;
            }
            if (l.shown) break;
        }
        // The focus's own stays, where it was, even on another (no free place around it).
        if (!l.shown && l.focus) l.shown = true;
        if (l.shown) placed.push_back(l.plate);
    }
}

void draw_label(Canvas& c, const StageOverlay& o, const Label& l, StageMarks& m) {
    if (!l.shown) return;
    if (l.leader) {
        // From just outside the mark to the plate's edge, towards its centre.
        const double dx = l.at.x - l.mark.x, dy = l.at.y - l.mark.y, d = std::max(1e-6, std::hypot(dx, dy));
        const double half = std::min(l.plate.w / std::max(1e-6, std::fabs(dx / d)), l.plate.h / std::max(1e-6, std::fabs(dy / d))) / 2;
        const Point a{l.mark.x + dx / d * (l.mark_r + 2), l.mark.y + dy / d * (l.mark_r + 2)};
        const Point b{l.at.x - dx / d * half, l.at.y - dy / d * half};
        c.begin_group("label-leader");
        c.line(a, b, Stroke{kPaper, std::max(2.0, o.u / 20.0) + 3, false});
        c.line(a, b, Stroke{l.colour, std::max(1.5, o.u / 20.0), false});
        c.end_group();
    }
    if (l.badge) {
        m.labels.push_back(badge(c, o, l.at, l.text, l.colour));
        return;
    }
    m.labels.push_back(l.plate);
    c.begin_group("label");
    c.text(l.at, l.text, TextStyle{name_font(o), l.colour, HAlign::center, VAlign::middle});
    c.end_group();
}

}  // namespace

Rect overlay_extent(Canvas& c, const StageOverlay& o) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    const auto add = [&](const Rect& r) { x0 = std::min(x0, r.x), y0 = std::min(y0, r.y), x1 = std::max(x1, r.right()), y1 = std::max(y1, r.bottom()); };
    for (const Rect& r : mark_rects(o)) add(r);
    if (o.labels)
        for (const Label& l : first_places(c, o)) {
            if (!l.shown) continue;
            add(l.plate);
            add(Rect{l.mark.x, l.mark.y, 0, 0});  // a normal's tip
        }
    if (x0 > x1) return Rect{};
    return Rect{x0, y0, x1 - x0, y1 - y0};
}

StageMarks draw_stage_overlays(Canvas& c, const StageOverlay& o) {
    StageMarks m;
    const bool phong = o.method == Method::phong;
    const std::vector<WindowVertex>& vs = o.verts;
    std::vector<Label> labels;
    if (o.labels) {
        labels = first_places(c, o);
        declutter(c, o, &labels);
    }
    std::size_t next = 0;  // the labels in drawing order
    const auto label = [&](bool name) {
        if (!o.labels) return;
        // A zero normal has no name entry to skip (first_places adds one, not shown).
        if (next < labels.size() && labels[next].badge == !name) draw_label(c, o, labels[next++], m);
    };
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
            // The normal first: the label, on top, stays readable where the arrow runs under it.
            if (phong) {
                draw_normal_arrow(c, o, p, vs[i].N);
                label(true);
            }
            label(false);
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
            label(false);
            if (phong) {
                draw_normal_arrow(c, o, p, e.N);
                label(true);
            }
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
        label(false);
        if (phong) {
            draw_normal_arrow(c, o, m.pixel.center(), o.pixel->Np);
            label(true);
        }
    }
    return m;
}

}  // namespace shadestep::fig
