#include "figures/canvas.hpp"

#include <cmath>

namespace shadestep::fig {

void Canvas::fill_rect(Rect r, Color c) {
    const Point p[4] = {{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
    fill_polygon(p, c);
}

void Canvas::stroke_rect(Rect r, const Stroke& s) {
    const Point p[4] = {{r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
    polyline(p, s, true);
}

void Canvas::arrow(Point a, Point b, const Stroke& s, double head) {
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len < 1e-9) return;
    if (head <= 0) head = std::max(12.0, s.width * 5.0);
    head = std::min(head, len * 0.6);
    const double ux = dx / len, uy = dy / len;
    const Point base{b.x - ux * head, b.y - uy * head};
    line(a, base, s);
    const double w = head * 0.45;
    const Point tip[3] = {b, {base.x - uy * w, base.y + ux * w}, {base.x + uy * w, base.y - ux * w}};
    fill_polygon(tip, s.color);
}

}  // namespace shadestep::fig
