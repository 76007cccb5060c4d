// The stage figure: the deck's Gouraud figure drawn from the step's recording. The pixel grid
// around the focused polygon in the image's colours, the polygon with vertices 1 2 3, the
// scanline with points 4 and 5, pixel p; a column of callouts with the values the step discusses
// (leader lines to their points); a caption box with the step's formula, numbers substituted.
#include "figures/common.hpp"
#include "figures/stage_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace shadestep::fig {

namespace {

struct Callout {
    Point anchor;                   // the point it speaks about, figure units
    std::vector<std::string> lines;
    Color accent;
    double radius = 0;              // the mark at the anchor: a dot of this radius ...
    std::optional<Rect> cell;       // ... or pixel p's cell
};

// --- Leader lines: routed so that none crosses another, a label, another mark or a callout
// box, and none covers the mark it points at (it starts at the mark's outline).

bool segments_cross(Point a, Point b, Point c, Point d) {
    auto orient = [](Point p, Point q, Point r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Whether segment a-b passes through the rectangle's interior (Liang-Barsky).
bool segment_hits_rect(Point a, Point b, const Rect& r) {
    double t0 = 0, t1 = 1;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - r.x, r.right() - a.x, a.y - r.y, r.bottom() - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] <= 0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 >= t1) return false;
    }
    return true;
}

// Where a ray from the centre of `r` towards `to` leaves it.
Point leave_rect(const Rect& r, Point to, double gap) {
    const Point c = r.center();
    const double dx = to.x - c.x, dy = to.y - c.y;
    const double tx = dx != 0 ? (r.w / 2 + gap) / std::fabs(dx) : 1e300, ty = dy != 0 ? (r.h / 2 + gap) / std::fabs(dy) : 1e300;
    const double t = std::min(tx, ty);
    return {c.x + dx * t, c.y + dy * t};
}

Rect grown(const Rect& r, double g) { return Rect{r.x - g, r.y - g, r.w + 2 * g, r.h + 2 * g}; }

struct Leader {
    std::vector<Point> points;  // from the mark's outline to the box
    int collisions = 0;         // what it could not avoid crossing
};

// The route for a callout: straight, or first vertically out of the marks' row and then to the
// box (a bend), whichever crosses nothing; among those, the shortest.
Leader route_leader(const Callout& co, const Rect& box, double port_pad, const std::vector<Rect>& obstacles,
                    const std::vector<Leader>& placed, double step, double gap) {
    auto start_towards = [&](Point to) {
        if (co.cell) return leave_rect(*co.cell, to, gap);
        const double dx = to.x - co.anchor.x, dy = to.y - co.anchor.y, d = std::max(1e-9, std::hypot(dx, dy));
        return Point{co.anchor.x + dx / d * (co.radius + gap), co.anchor.y + dy / d * (co.radius + gap)};
    };
    auto port = [&](double y) { return Point{box.x, std::clamp(y, box.y + port_pad, box.bottom() - port_pad)}; };
    auto collisions = [&](const std::vector<Point>& pts) {
        int n = 0;
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            for (const Rect& r : obstacles) n += segment_hits_rect(pts[i], pts[i + 1], r);
            for (const Leader& l : placed)
                for (std::size_t j = 0; j + 1 < l.points.size(); ++j) n += segments_cross(pts[i], pts[i + 1], l.points[j], l.points[j + 1]);
        }
        // A bend inside its own mark would run back over it.
        if (co.cell)
            for (std::size_t i = 1; i + 1 < pts.size(); ++i) n += segment_hits_rect(pts[i], pts[i + 1], *co.cell);
        return n;
    };
    auto length = [](const std::vector<Point>& pts) {
        double l = 0;
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) l += std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
        return l;
    };
    std::vector<std::vector<Point>> candidates;
    {
        const Point e = port(co.anchor.y);
        candidates.push_back({start_towards(e), e});
    }
    const double half = co.cell ? co.cell->h / 2 : co.radius;
    for (int k = 1; k <= 40; ++k)
        for (int sign : {-1, 1})
            for (double slant : {0.0, 1.0, -1.0, 0.5, -0.5, 2.0, -2.0}) {
                // Straight up or down, or slanted 45 degrees right or left, then to the box.
                const double dy = sign * (half + gap + k * step);
                const Point bend{co.anchor.x + slant * std::fabs(dy), co.anchor.y + dy};
                if (bend.x >= box.x) continue;
                candidates.push_back({start_towards(bend), bend, port(bend.y)});
                // Or on from the bend horizontally to just before the column, then to the box.
                const Point level{box.x - step * 2, bend.y};
                if (level.x > bend.x && (bend.y < box.y + port_pad || bend.y > box.bottom() - port_pad))
                    candidates.push_back({start_towards(bend), bend, level, port(bend.y)});
            }
    // Or first along the mark's row to the right, then to the box.
    for (int k = 1; k <= 40; ++k) {
        const Point bend{co.anchor.x + half + gap + k * step, co.anchor.y};
        if (bend.x >= box.x - step) break;
        candidates.push_back({start_towards(bend), bend, port(box.y + box.h / 2)});
        candidates.push_back({start_towards(bend), bend, port(bend.y)});
    }
    double best = 1e300;
    Leader out;
    for (const auto& pts : candidates) {
        const double cost = collisions(pts) * 1e6 + length(pts) + double(pts.size() - 2) * step;
        if (cost < best) best = cost, out.points = pts, out.collisions = collisions(pts);
    }
    return out;
}

bool grey(const glm::vec4& c) { return c.r == c.g && c.g == c.b; }

// The grid's window-space bounds: the polygon's pixels and one more around, at least 8 x 6.
void grid_bounds(const Ctx& x, const Where& w, double* x0, double* y0, double* x1, double* y1) {
    const Framebuffer& img = x.image();
    if (w.verts.empty()) {
        *x0 = 0, *y0 = 0, *x1 = img.width, *y1 = img.height;
        return;
    }
    double a = 1e300, b = 1e300, c = -1e300, d = -1e300;
    for (const WindowVertex& v : w.verts) a = std::min(a, v.x), b = std::min(b, v.y), c = std::max(c, v.x), d = std::max(d, v.y);
    *x0 = std::max(0.0, std::floor(a) - 1);
    *y0 = std::max(0.0, std::floor(b) - 1);
    *x1 = std::min(double(img.width), std::ceil(c) + 1);
    *y1 = std::min(double(img.height), std::ceil(d) + 1);
    if (*x1 - *x0 < 8) *x1 = std::min(double(img.width), *x0 + 8);
    if (*y1 - *y0 < 6) *y1 = std::min(double(img.height), *y0 + 6);
}

// --- 1. Grey (R = G = B everywhere the figure prints a colour): one number per colour.

// Whether the figure can print one number per colour: grey light and material (every colour the
// model mixes has R = G = B), and grey values at the vertices, points 4 and 5 and pixel p.
bool prints_grey(Ctx& x, const Where& w) {
    const Method m = x.step().method;
    const bool flat = m == Method::flat;
    const Scene& sc = x.scene();
    auto grey3 = [](const glm::vec4& v) { return v.r == v.g && v.g == v.b; };
    bool all_grey = grey3(sc.material.ambient) && grey3(sc.material.diffuse) && grey3(sc.material.specular) &&
                    grey3(sc.material.emission) && grey3(sc.light_model.ambient);
    for (const Light& l : sc.lights) all_grey = all_grey && grey3(l.ambient) && grey3(l.diffuse) && grey3(l.specular);
    if (m == Method::color) all_grey = false;
    for (const WindowVertex& v : w.verts) all_grey = all_grey && grey(v.I);
    if (w.scanline) all_grey = all_grey && grey(w.scanline->p4.I) && grey(w.scanline->p5.I);
    if (w.pixel) all_grey = all_grey && grey(w.pixel->sample.I) && grey(w.pixel->sample.color);
    if (w.polygon && flat) all_grey = all_grey && grey(x.rec().polygon(*w.polygon).flat_I);
    return all_grey;
}

// --- 2. The caption: the step's formula with its numbers; the heading that names the focus.

// The weight of point 4's (5's) upper vertex from the rows, the deck's (y4 − y2)/(y1 − y2) with
// y1, y2 and y4 printed, so the formula can be checked from the figure; "" when the weight applied
// is not the screen one (perspective-corrected) or an end is not a labelled vertex.
std::string edge_weight_line(Ctx& x, const Where& w, int which) {
    const EdgePoint& e = which == 4 ? w.scanline->p4 : w.scanline->p5;
    const std::string n = std::to_string(which), t = std::to_string(w.verts[e.top].label), b = std::to_string(w.verts[e.bottom].label);
    if (w.verts[e.top].label == 0 || w.verts[e.bottom].label == 0) return "";
    if (x.try_fill("{w" + n + "_top}") != x.try_fill("{s" + n + "_top}")) return "";
    return x.try_fill("w" + t + " = (y" + n + " − y" + b + ")/(y" + t + " − y" + b + ") = ({y" + n + "} − {y" + b + "})/({y" + t + "} − {y" +
                      b + "}) = {s" + n + "_top}");
}

// The caption's lines: pixel p's interpolation (Ip or Np, then Phong's model at p), the scanline's
// points 4 and 5 on their edges, flat's one colour, or the model at vertices 1 2 3. `ch` is ".r"
// when the figure prints grey ("{I4.r}"), else "".
std::vector<std::string> formula_lines(Ctx& x, const Where& w, const std::string& ch, bool all_grey) {
    const Method m = x.step().method;
    const bool phong = m == Method::phong, flat = m == Method::flat;
    std::vector<std::string> caption;
    const std::vector<WindowVertex>& vs = w.verts;
    auto lbl = [&](std::uint16_t k) { return std::to_string(vs[k].label); };
    auto edge_line = [&](int which) {
        const EdgePoint& e = which == 4 ? w.scanline->p4 : w.scanline->p5;
        const std::string n = std::to_string(which), t = lbl(e.top), b = lbl(e.bottom);
        if (vs[e.top].label == 0 || vs[e.bottom].label == 0) return std::string();
        const std::string q = phong ? "N" : "I";
        const std::string c4 = phong ? "" : ch;
        return q + n + " = w" + t + "·" + q + t + " + w" + b + "·" + q + b + " = {w" + n + "_top}·{" + q + t + c4 + "} + {w" + n +
               "_bottom}·{" + q + b + c4 + "} = {" + q + n + c4 + "}";
    };
    if (w.pixel && !flat) {
        if (phong) {
            caption.push_back(x.fill("N'p = w4·N4 + w5·N5 = {w4}·{N4} + {w5}·{N5} = {Np_raw}"));
            caption.push_back(x.fill("Np = N'p/|N'p| = {Np}"));
            if (w.pixel->lit_here)
                caption.push_back(x.w(W::stage_model) + (" = " + x.model_sum(ch, "")));
        } else {
            caption.push_back(x.fill("Ip = w4·I4 + w5·I5 = {w4}·{I4" + ch + "} + {w5}·{I5" + ch + "} = {Ip" + ch + "}"));
            caption.push_back(x.fill("t = (xp − x4)/(x5 − x4) = ({xp} − {x4})/({x5} − {x4}) = {t}"));
            caption.push_back(subst(x.w(W::pixel_centre), {x.num(0.5, 1), x.fill("{xp}")}));
        }
    } else if (w.scanline && !flat) {
        caption.push_back(x.fill(edge_line(4)));
        caption.push_back(edge_weight_line(x, w, 4));
        caption.push_back(x.fill(edge_line(5)));
        caption.push_back(edge_weight_line(x, w, 5));
    } else if (w.polygon && flat) {
        caption.push_back(x.w(W::stage_flat_caption));
        if (m == Method::flat)
            caption.push_back(x.w(W::stage_model) + (" = " + x.model_sum(ch, "@flat")));
    } else if (w.polygon && phong) {
        caption.push_back(x.w(W::phong_procedure));
    } else if (w.polygon && m == Method::color) {
        caption.push_back(x.w(W::color_caption));
    } else if (w.polygon) {
        caption.push_back(x.w(W::stage_model));
        for (const WindowVertex& v : vs) {
            // The lesson engine's placeholder sites are the deck's vertices @1 @2 @3: a quad's
            // fourth corner (and a vertex made by clipping, label 0) gets no caption line.
            if (v.label == 0 || v.label > 3) continue;
            const std::string k = std::to_string(v.label);
            caption.push_back("I" + k + " = " + x.model_sum(ch, "@" + k));
        }
    }
    if (all_grey && !vs.empty() && m != Method::color) caption.push_back(x.w(W::grey_note));
    return caption;
}

// The heading's focus: pixel p, scanline y, the polygon, or the whole image.
std::string focus_words(Ctx& x, const Where& w) {
    if (w.pixel) return subst(x.w(W::pixel_label), {std::to_string(w.pixel->sample.x), std::to_string(w.pixel->sample.y)});
    if (w.scanline) return subst(x.w(W::scanline_label), {std::to_string(w.scanline->y)});
    if (w.polygon) return subst(x.w(W::polygon_label), {std::to_string(x.rec().source_polygon(*w.polygon))});
    return x.w(W::stage_whole_image);
}

// --- 3. Where the grid goes: the left part; the callouts the right.

struct GridPlace {
    Rect area;                           // the grid's part of the figure (the overlays' clip)
    double bx0, by0, bx1, by1;           // the window-space bounds shown
    double s, ox, oy;                    // figure units per pixel; the grid's top-left corner
    // Window coordinates -> figure units.
    Point at(double wx, double wy) const { return Point{ox + (wx - bx0) * s, oy + (by1 - wy) * s}; }
};

// The room kept between the area's edges and the grid, per side.
struct Insets {
    double left = 0, top = 0, right = 0, bottom = 0;
};

// The grid's place in `area`, with room around it for the labels of vertices on its border.
GridPlace place_grid(const Ctx& x, const Where& w, const Rect& area, const Insets& in) {
    GridPlace g;
    g.area = area;
    grid_bounds(x, w, &g.bx0, &g.by0, &g.bx1, &g.by1);
    const Rect grid_area{area.x + in.left, area.y + in.top, std::max(1.0, area.w - in.left - in.right),
                         std::max(1.0, area.h - in.top - in.bottom)};
    g.s = std::min(grid_area.w / (g.bx1 - g.bx0), grid_area.h / (g.by1 - g.by0));
    g.ox = grid_area.x + (grid_area.w - g.s * (g.bx1 - g.bx0)) / 2, g.oy = grid_area.y + (grid_area.h - g.s * (g.by1 - g.by0)) / 2;
    return g;
}

// --- 4. The cells in the image's colours (runs of one colour as one rectangle); background as
// paper; the pixel grid's lines when the cells are large enough.
void draw_cells(Ctx& x, const GridPlace& g) {
    Canvas& c = x.c;
    const double s = g.s, ox = g.ox, oy = g.oy, bx0 = g.bx0, by0 = g.by0, bx1 = g.bx1, by1 = g.by1;
    const Framebuffer& img = x.image();
    const Rgba8 clear = to_rgba8(x.scene().clear_color);
    c.push_clip(Rect{ox, oy, s * (bx1 - bx0), s * (by1 - by0)});
    c.fill_rect(Rect{ox, oy, s * (bx1 - bx0), s * (by1 - by0)}, Color{clear.r, clear.g, clear.b});
    const int ix0 = int(bx0), iy0 = int(by0), ix1 = int(bx1), iy1 = int(by1);
    if (std::int64_t(ix1 - ix0) * (iy1 - iy0) <= 40000) {
        for (int y = iy0; y < iy1; ++y) {
            int xx = ix0;
            while (xx < ix1) {
                const Rgba8 px = img.at(xx, y);
                int end = xx + 1;
                while (end < ix1 && img.at(end, y) == px) ++end;
                if (!(px == clear)) {
                    const Point a = g.at(xx, y + 1), b = g.at(end, y);
                    c.fill_rect(Rect{a.x, a.y, b.x - a.x + 0.5, b.y - a.y + 0.5}, Color{px.r, px.g, px.b});
                }
                xx = end;
            }
        }
    } else {
        c.image(img, Rect{ox - bx0 * s, oy - (img.height - by1) * s, img.width * s, img.height * s});
    }
    if (s >= 10) {
        const Stroke st{kGrid, 2.0, false};
        for (int i = ix0; i <= ix1; ++i) c.line(g.at(i, by0), g.at(i, by1), st);
        for (int j = iy0; j <= iy1; ++j) c.line(g.at(bx0, j), g.at(bx1, j), st);
    }
    c.pop_clip();
}

// --- 5. The overlays (the same code draws the window's stage): the polygon's edges with
// vertices 1 2 3, scanline y with points 4 and 5, pixel p, the normals (Phong).
StageOverlay overlay_at(const Ctx& x, const Where& w, const GridPlace& g) {
    StageOverlay ov;
    ov.verts = w.verts;
    ov.scanline = w.scanline;
    ov.pixel = w.pixel;
    ov.method = x.step().method;
    ov.ox = g.ox - g.bx0 * g.s;
    ov.oy = g.oy + g.by1 * g.s;
    ov.s = g.s;
    ov.u = x.u();
    ov.min_text = x.size.min_text();
    ov.bounds = g.area;
    return ov;
}

// The grid placed so that what the overlays reach (the labels, Phong's normals and their names,
// whose lengths are in text units, not pixels) stays in `area`: the room on a side grows by what
// overflows it, a few times (the cells shrink as the room grows).
GridPlace fit_grid(Ctx& x, const Where& w, const Rect& area) {
    Insets in{x.u() * 1.3, x.u() * 1.3, x.u() * 1.3, x.u() * 1.3};
    GridPlace g = place_grid(x, w, area, in);
    for (int round = 0; round < 4 && !w.verts.empty(); ++round) {
        const Rect e = overlay_extent(x.c, overlay_at(x, w, g));
        const double gap = x.u() * 0.1;
        const double l = area.x + gap - e.x, t = area.y + gap - e.y, r = e.right() - area.right() + gap, b = e.bottom() - area.bottom() + gap;
        if (l <= 0 && t <= 0 && r <= 0 && b <= 0) break;
        in.left += std::max(0.0, l), in.top += std::max(0.0, t), in.right += std::max(0.0, r), in.bottom += std::max(0.0, b);
        g = place_grid(x, w, area, in);
    }
    return g;
}

StageMarks draw_polygon_scanline_and_p(Ctx& x, const Where& w, const GridPlace& g) {
    const StageOverlay ov = overlay_at(x, w, g);
    x.c.push_clip(g.area);
    const StageMarks marks = draw_stage_overlays(x.c, ov);
    x.c.pop_clip();
    return marks;
}

// --- Then a callout for each mark.

// The vertices' callouts: I1 I2 I3 (N1 N2 N3 under Phong); flat: the one colour at the vertex it
// is computed at, or at the centroid (whose mark is drawn here).
void add_vertex_callouts(Ctx& x, const Where& w, const StageMarks& marks, const std::string& ch, std::vector<Callout>* callouts,
                         bool draw_marks = true) {
    const std::vector<WindowVertex>& vs = w.verts;
    if (vs.empty()) return;
    const Method m = x.step().method;
    const bool phong = m == Method::phong, flat = m == Method::flat;
    const PolygonTrace poly = x.rec().polygon(*w.polygon);
    for (std::size_t i = 0; i < vs.size(); ++i) {
        if (vs[i].label == 0) continue;
        const std::string k = std::to_string(vs[i].label);
        std::string line;
        if (phong) line = x.try_fill("N" + k + " = {N" + k + "}");
        else if (!flat) line = x.try_fill("I" + k + " = {I" + k + ch + "}");
        else if (poly.flat_source == FlatSource::vertex && poly.flat_corner < vs.size() && i == poly.flat_corner)
            line = x.try_fill("I = {If" + ch + "}");
        if (!line.empty()) {
            Callout co{marks.vertices[i], {line}, kInk, marks.vertex_radius, std::nullopt};
            if (flat) co.lines.push_back(subst(x.w(W::stage_flat_at_vertex), {k}));
            callouts->push_back(co);
        }
    }
    if (flat && poly.flat_source == FlatSource::centroid) {
        if (draw_marks) {
            x.c.begin_group("mark");
            x.c.circle(marks.centroid, x.u() * 0.25, &kInk, nullptr);
            x.c.end_group();
        }
        callouts->push_back(
            Callout{marks.centroid, {x.try_fill("I = {If" + ch + "}"), x.w(W::stage_flat_at_centroid)}, kInk, x.u() * 0.25, std::nullopt});
    }
}

// Points 4 and 5's callouts: x4 and I4 (N4 under Phong), x5 and I5.
void add_points_4_and_5_callouts(Ctx& x, const Where& w, const StageMarks& marks, const std::string& ch, std::vector<Callout>* callouts) {
    if (!w.scanline) return;
    const Method m = x.step().method;
    const bool phong = m == Method::phong, flat = m == Method::flat;
    for (int which = 4; which <= 5; ++which) {
        const std::string n = std::to_string(which);
        Callout co{which == 4 ? marks.p4 : marks.p5, {x.try_fill("x" + n + " = {x" + n + "}")}, kScanlineColor, marks.point_radius,
                   std::nullopt};
        if (phong) co.lines.push_back(x.try_fill("N" + n + " = {N" + n + "}"));
        else if (!flat) co.lines.push_back(x.try_fill("I" + n + " = {I" + n + ch + "}"));
        callouts->push_back(co);
    }
}

// Pixel p's callout: where it is, its Ip (Np and I under Phong, the colour under flat), its bytes.
void add_pixel_p_callout(Ctx& x, const Where& w, const StageMarks& marks, const std::string& ch, std::vector<Callout>* callouts) {
    if (!w.pixel) return;
    const Method m = x.step().method;
    const bool phong = m == Method::phong, flat = m == Method::flat;
    Callout co{marks.pixel.center(), {x.try_fill("p = ({x}, {y})")}, kPixelColor, 0, marks.pixel};
    if (phong) {
        co.lines.push_back(x.try_fill("Np = {Np}"));
        if (w.pixel->lit_here) co.lines.push_back(x.try_fill("I = {I" + ch + "}"));
    } else if (flat) {
        co.lines.push_back(x.try_fill("I = {color" + ch + "}"));
    } else {
        co.lines.push_back(x.try_fill("w4 = {w4}   w5 = {w5}"));
        co.lines.push_back(x.try_fill("Ip = {Ip" + ch + "}"));
    }
    co.lines.push_back(x.try_fill("RGBA 8 bits = {rgba8}"));
    callouts->push_back(co);
}

// --- 6. The callouts: a column at the right in the order of their points (top to bottom), each
// with a leader line to its point's outline, routed around the labels, the other marks and the
// other leaders.

struct Column {
    double x0 = 0, width = 0;  // the column's left edge and width
    double top = 0, bottom = 0;  // the boxes stay between (the caption box is below)
    Font font;
    double lead = 0, pad = 0, gap = 0;  // line height; padding inside a box; space between boxes
    double mark_gap = 0;                // what a leader keeps off the marks and boxes
    double step = 0, leader_gap = 0;    // route_leader's step and gap
};

struct Box {
    Rect r;
    std::vector<std::string> lines;
};

// One layout for an order of the boxes in the column.
struct Layout {
    std::vector<std::size_t> seq;  // callout index of each box, top to bottom
    std::vector<Rect> rects;       // per callout
    std::vector<Leader> leaders;   // per callout
    int collisions = 0;
};

// A box per callout, its lines wrapped to the column (its height; its place comes later).
std::vector<Box> callout_boxes(Ctx& x, const std::vector<Callout>& callouts, const Column& col) {
    std::vector<Box> boxes;
    for (const Callout& co : callouts) {
        Box b;
        for (const std::string& l : co.lines)
            for (const std::string& wl : x.wrap(l, col.font, col.width - 2 * col.pad)) b.lines.push_back(wl);
        b.r = Rect{col.x0, 0, col.width, double(b.lines.size()) * col.lead + 2 * col.pad};
        boxes.push_back(b);
    }
    return boxes;
}

// Too many for the column (a small figure): the vertices' callouts go first when the step is
// about a scanline or pixel (its formula in the caption names them).
void drop_vertices_if_too_many(const Where& w, const Column& col, std::vector<Callout>* callouts, std::vector<Box>* boxes) {
    auto total = [&] {
        double h = 0;
        for (const Box& b : *boxes) h += b.r.h + col.gap;
        return h;
    };
    if (total() > col.bottom - col.top && (w.scanline || w.pixel)) {
        std::vector<Box> kept_boxes;
        std::vector<Callout> kept;
        for (std::size_t i = 0; i < boxes->size(); ++i)
            if (!((*callouts)[i].accent == kInk)) kept_boxes.push_back((*boxes)[i]), kept.push_back((*callouts)[i]);
        *boxes = kept_boxes;
        *callouts = kept;
    }
}

// Still too many (a slide or column figure, Phong's pixel with its normals): the callouts other
// than the focus's go, the scanline's points first (the caption's formula names their values).
void drop_until_they_fit(const Where& w, const Column& col, std::vector<Callout>* callouts, std::vector<Box>* boxes) {
    auto total = [&] {
        double h = 0;
        for (const Box& b : *boxes) h += b.r.h + col.gap;
        return h - col.gap;
    };
    for (const Color accent : {kInk, kScanlineColor}) {
        if (total() <= col.bottom - col.top) return;
        const bool focus = accent == kScanlineColor ? (w.scanline && !w.pixel) : (!w.scanline && !w.pixel);
        if (focus) continue;
        for (std::size_t i = boxes->size(); i-- > 0 && total() > col.bottom - col.top;)
            if ((*callouts)[i].accent == accent) boxes->erase(boxes->begin() + std::ptrdiff_t(i)), callouts->erase(callouts->begin() + std::ptrdiff_t(i));
    }
}

// The mark a callout points at, grown by the leaders' clearance.
Rect mark_of(const Callout& co, double mark_gap) {
    return co.cell ? grown(*co.cell, mark_gap)
                   : grown(Rect{co.anchor.x - co.radius, co.anchor.y - co.radius, 2 * co.radius, 2 * co.radius}, mark_gap);
}

// Callout i's leader in layout L: around the labels, the other boxes and the marks it does not
// point at (a mark its point lies in, as point 4 in pixel p's cell, it leaves anyway), and the
// leaders `others`.
Leader route_in_layout(std::size_t i, const Layout& L, const std::vector<Callout>& callouts, const StageMarks& marks, const Column& col,
                       const std::vector<Leader>& others) {
    auto inside = [](const Rect& r, Point p) { return p.x > r.x && p.x < r.right() && p.y > r.y && p.y < r.bottom(); };
    std::vector<Rect> obstacles = marks.labels;
    for (std::size_t k = 0; k < callouts.size(); ++k) {
        if (k == i) continue;
        obstacles.push_back(grown(L.rects[k], col.mark_gap));
        const Rect mk = mark_of(callouts[k], col.mark_gap);
        if (!inside(mk, callouts[i].anchor)) obstacles.push_back(mk);
    }
    // The marks whose callouts were left out (a full column) are still drawn.
    auto dot = [&](Point p, double r) {
        const Rect mk = grown(Rect{p.x - r, p.y - r, 2 * r, 2 * r}, col.mark_gap);
        if (!inside(mk, callouts[i].anchor) && std::hypot(p.x - callouts[i].anchor.x, p.y - callouts[i].anchor.y) > 1e-6) obstacles.push_back(mk);
    };
    for (const Point& v : marks.vertices) dot(v, marks.vertex_radius);
    if (marks.point_radius > 0) dot(marks.p4, marks.point_radius), dot(marks.p5, marks.point_radius);
    return route_leader(callouts[i], L.rects[i], col.pad, obstacles, others, col.step, col.leader_gap);
}

// The layout for the boxes in order `seq`: top to bottom, each at its point's height if it can
// be, then pushed up from the bottom; then the leaders routed.
Layout lay_out_column(const std::vector<std::size_t>& seq, const std::vector<Callout>& callouts, const std::vector<Box>& boxes,
                      const StageMarks& marks, const Column& col) {
    Layout L;
    L.seq = seq;
    L.rects.resize(callouts.size());
    L.leaders.resize(callouts.size());
    double y = col.top;
    for (std::size_t i : seq) {
        Rect r = boxes[i].r;
        r.y = std::max(y, callouts[i].anchor.y - r.h / 2);
        L.rects[i] = r;
        y = r.bottom() + col.gap;
    }
    double limit = col.bottom;
    for (std::size_t k = seq.size(); k-- > 0;) {
        Rect& r = L.rects[seq[k]];
        if (r.bottom() > limit) r.y = limit - r.h;
        limit = r.y - col.gap;
    }
    // Never above the column's top (the title is there).
    double floor_y = col.top;
    for (std::size_t i : seq) {
        Rect& r = L.rects[i];
        r.y = std::max(r.y, floor_y);
        floor_y = r.bottom() + col.gap;
    }
    // The leaders nearest the column first (they have the fewest ways round), then each again
    // around all the others (one placed early did not know the later ones).
    std::vector<std::size_t> order(callouts.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return callouts[a].anchor.x > callouts[b].anchor.x; });
    std::vector<Leader> placed;
    for (std::size_t i : order) {
        L.leaders[i] = route_in_layout(i, L, callouts, marks, col, placed);
        placed.push_back(L.leaders[i]);
    }
    for (int round = 0; round < 2; ++round)
        for (std::size_t i : order) {
            std::vector<Leader> others;
            for (std::size_t k = 0; k < callouts.size(); ++k)
                if (k != i) others.push_back(L.leaders[k]);
            L.leaders[i] = route_in_layout(i, L, callouts, marks, col, others);
        }
    L.collisions = 0;
    for (const Leader& l : L.leaders) L.collisions += l.collisions;
    return L;
}

// The column in the points' order; while something is crossed, two boxes swapped, when that
// crosses less.
Layout best_column_layout(const std::vector<Callout>& callouts, const std::vector<Box>& boxes, const StageMarks& marks, const Column& col) {
    std::vector<std::size_t> seq(callouts.size());
    for (std::size_t i = 0; i < seq.size(); ++i) seq[i] = i;
    Layout best = lay_out_column(seq, callouts, boxes, marks, col);
    for (int round = 0; round < 8 && best.collisions > 0; ++round) {
        bool better = false;
        for (std::size_t a = 0; a + 1 < seq.size() && best.collisions > 0; ++a)
            for (std::size_t b = a + 1; b < seq.size() && best.collisions > 0; ++b) {
                std::vector<std::size_t> trial = best.seq;
                std::swap(trial[a], trial[b]);
                Layout t = lay_out_column(trial, callouts, boxes, marks, col);
                if (t.collisions < best.collisions) best = std::move(t), better = true;
            }
        if (!better) break;
    }
    return best;
}

// Each callout: its dashed leader in its accent, then its box with its lines.
void draw_leaders_and_boxes(Ctx& x, const std::vector<Callout>& callouts, const std::vector<Box>& boxes, const std::vector<Leader>& leaders,
                            const Column& col) {
    Canvas& c = x.c;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Box& b = boxes[i];
        const Callout& co = callouts[i];
        Stroke leader = x.stroke(co.accent, 0.8);
        leader.dashed = true;
        c.begin_group("leader");
        c.polyline(leaders[i].points, leader);
        c.end_group();
        c.begin_group("callout");
        c.fill_rect(b.r, kPaper);
        c.stroke_rect(b.r, x.stroke(co.accent, 1.0));
        double ty = b.r.y + col.pad + c.ascent(col.font);
        for (const std::string& l : b.lines) {
            c.text({b.r.x + col.pad, ty}, l, TextStyle{col.font, kInk, HAlign::left, VAlign::baseline});
            ty += col.lead;
        }
        c.end_group();
    }
}

// The column of callouts between `top` and `bottom`, `width` wide at the figure's right margin.
void draw_callout_column(Ctx& x, const Where& w, const StageMarks& marks, std::vector<Callout> callouts, double top, double bottom,
                         double mg, double width) {
    std::stable_sort(callouts.begin(), callouts.end(), [](const Callout& a, const Callout& b) { return a.anchor.y < b.anchor.y; });
    Column col;
    col.font = x.font(0.95, false, true);
    col.lead = col.font.size * 1.3, col.pad = x.u() * 0.35, col.gap = x.u() * 0.4;
    col.x0 = x.size.width - mg - width;
    col.width = width;
    col.top = top;
    col.bottom = bottom;
    col.mark_gap = x.u() * 0.1;
    col.step = x.u() * 0.6;
    col.leader_gap = x.u() * 0.15;
    std::vector<Box> boxes = callout_boxes(x, callouts, col);
    drop_vertices_if_too_many(w, col, &callouts, &boxes);
    drop_until_they_fit(w, col, &callouts, &boxes);
    const Layout best = best_column_layout(callouts, boxes, marks, col);
    for (std::size_t i = 0; i < boxes.size(); ++i) boxes[i].r = best.rects[i];
    draw_leaders_and_boxes(x, callouts, boxes, best.leaders, col);
}

// The callout column's width: 36 % of the figure (13 text sizes at least), wider when its
// longest line needs it ("N4 = (−0,083; −0,168; 0,910)" is not broken), at most half the figure.
double column_width(Ctx& x, const Where& w, const std::string& ch) {
    StageMarks none;
    none.vertices.resize(w.verts.size());
    std::vector<Callout> callouts;
    add_vertex_callouts(x, w, none, ch, &callouts, false);
    add_points_4_and_5_callouts(x, w, none, ch, &callouts);
    add_pixel_p_callout(x, w, none, ch, &callouts);
    const Font f = x.font(0.95, false, true);
    double widest = 0;
    for (const Callout& co : callouts)
        for (const std::string& l : co.lines) widest = std::max(widest, x.c.text_width(l, f));
    const double pad = x.u() * 0.35, stroke = x.stroke(kInk).width;
    return std::min(x.size.width * 0.5, std::max({x.size.width * 0.36, x.u() * 13, widest + 2 * pad + stroke}));
}

}  // namespace

void draw_stage(Ctx& x) {
    const Where w = locate(x);
    const Method m = x.step().method;

    // 1. Grey: one number per colour ("{I4.r}" rather than "{I4}").
    const bool all_grey = prints_grey(x, w);
    const std::string ch = all_grey ? ".r" : "";

    // 2. The heading names the focus; the caption holds the step's formula with its numbers.
    const std::vector<std::string> caption = formula_lines(x, w, ch, all_grey);
    const std::string focus = focus_words(x, w);
    const double top = x.title(std::string(method_word(m, x.lang())) + ", " + focus);
    const double cap_top = x.caption_box(caption, true);

    // 3. Where the grid goes: the left part; the callouts the right.
    const double mg = x.u() * 0.8;
    const bool callouts_right = !w.verts.empty();
    const double col_w = callouts_right ? column_width(x, w, ch) : 0;
    const GridPlace g = fit_grid(x, w, Rect{mg, top, x.size.width - 2 * mg - col_w - (callouts_right ? mg : 0), cap_top - top - mg});

    // 4. Draw the cells; 5. the polygon, scanline y with points 4 and 5, pixel p.
    draw_cells(x, g);
    const StageMarks marks = draw_polygon_scanline_and_p(x, w, g);

    // A callout for each mark: the vertices, points 4 and 5, pixel p; 6. their column.
    std::vector<Callout> callouts;
    add_vertex_callouts(x, w, marks, ch, &callouts);
    add_points_4_and_5_callouts(x, w, marks, ch, &callouts);
    add_pixel_p_callout(x, w, marks, ch, &callouts);
    if (!callouts_right || callouts.empty()) return;
    draw_callout_column(x, w, marks, std::move(callouts), top, cap_top - mg, mg, col_w);
}

}  // namespace shadestep::fig
