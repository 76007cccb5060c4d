#include "shadestep/ui/stage.hpp"
#include "shadestep/ui/strings.hpp"

#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/session.hpp"
#include "shadestep/vertex_move.hpp"
#include "shadestep/ui/imgui_canvas.hpp"
#include "shadestep/ui/stepping.hpp"

#include "figures/stage_overlay.hpp"

#include <glm/common.hpp>
#include <imgui_internal.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

namespace shadestep::ui {

void fit_view(StageView* view, ImVec2 canvas, double x0, double y0, double x1, double y1) {
    const double w = std::max(1.0, x1 - x0), h = std::max(1.0, y1 - y0);
    const double margin = 0.9;
    view->zoom = float(std::max(0.05, std::min(double(canvas.x) / w, double(canvas.y) / h) * margin));
    view->center = ImVec2(float((x0 + x1) / 2), float((y0 + y1) / 2));
}

namespace {

ImU32 rgba(const Rgba8& c) { return IM_COL32(c.r, c.g, c.b, 255); }

struct Bounds {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

Bounds polygon_bounds(const Recording& rec, std::uint32_t polygon, const Framebuffer& image) {
    const auto verts = rec.polygon_vertices(polygon);
    // Clipped away entirely (no vertex left): show the whole image.
    if (verts.empty()) return Bounds{0, 0, double(image.width), double(image.height)};
    Bounds b{1e300, 1e300, -1e300, -1e300};
    for (const WindowVertex& v : verts) {
        b.x0 = std::min(b.x0, v.x);
        b.y0 = std::min(b.y0, v.y);
        b.x1 = std::max(b.x1, v.x);
        b.y1 = std::max(b.y1, v.y);
    }
    // Keep at least the deck's grid around a tiny polygon; never more than the image.
    b.x0 = std::max(0.0, std::floor(b.x0) - 1);
    b.y0 = std::max(0.0, std::floor(b.y0) - 1);
    b.x1 = std::min(double(image.width), std::ceil(b.x1) + 1);
    b.y1 = std::min(double(image.height), std::ceil(b.y1) + 1);
    if (b.x1 - b.x0 < 8) b.x1 = std::min(double(image.width), b.x0 + 8);
    if (b.y1 - b.y0 < 6) b.y1 = std::min(double(image.height), b.y0 + 6);
    return b;
}

// The canvas on screen and what the overlays are sized by.
struct Canvas {
    ImVec2 c0, c1, size;
    float u = 0;           // the marks' and labels' size
    float label_room = 0;  // room the fit leaves around the polygon for the labels
};

// Fit the view: on request (zoom 0), or to follow the current polygon (a new polygon, a new
// canvas size) in polygon mode, the whole image in mesh mode.
void fit_stage(StageView* view, const Canvas& cv, const Recording& rec, const Framebuffer& image, const StepContext& ctx) {
    const ImVec2 size = cv.size;
    const ImVec2 fit_size(std::max(8.0f, size.x - 2.0f * cv.label_room), std::max(8.0f, size.y - 2.0f * cv.label_room));
    // A view that is no view (a state file's or an arithmetic accident's): fit again.
    if (!std::isfinite(view->zoom) || !std::isfinite(view->center.x) || !std::isfinite(view->center.y)) {
        view->zoom = 0.0f;
        view->center = ImVec2(0, 0);
    }
    if (view->zoom <= 0.0f) {
        view->follow = true;
        view->fitted_polygon.reset();
    }
    // Following, a new canvas size (the window resized, a panel toggled) refits too.
    const bool resized = view->fitted_canvas.x != size.x || view->fitted_canvas.y != size.y;
    if (view->follow) {
        if (view->mode == StageMode::polygon && ctx.polygon) {
            if (view->zoom <= 0.0f || resized || view->fitted_polygon != ctx.polygon) {
                const Bounds b = polygon_bounds(rec, *ctx.polygon, image);
                fit_view(view, fit_size, b.x0, b.y0, b.x1, b.y1);
                // The canvas shows more than the polygon's box: no part of the view lies off the
                // image (beyond the labels' room) while the image could fill it (column 0 is not
                // cut at the left while empty canvas shows at the right).
                const double room = double(cv.label_room) / double(view->zoom);
                const auto keep_in = [room](float c, double visible, double extent) {
                    if (visible >= extent + 2 * room) return float(extent / 2);
                    return float(std::clamp(double(c), visible / 2 - room, extent - visible / 2 + room));
                };
                view->center.x = keep_in(view->center.x, double(size.x) / double(view->zoom), double(image.width));
                view->center.y = keep_in(view->center.y, double(size.y) / double(view->zoom), double(image.height));
                view->fitted_polygon = ctx.polygon;
                view->fitted_canvas = size;
            }
        } else if (view->zoom <= 0.0f || resized) {
            fit_view(view, fit_size, 0, 0, image.width, image.height);
            view->fitted_canvas = size;
        }
    }
    if (view->zoom <= 0.0f) {
        fit_view(view, fit_size, 0, 0, image.width, image.height);
        view->fitted_canvas = size;
    }
}

}  // namespace

float wheel_zoom_factor(float notches) {
    // A frame's wheel is at most kMaxWheelNotches notches: a host that hands ImGui raw pixels
    // (a browser's deltaY of 100 per notch) cannot jump the zoom from one end to the other.
    return std::pow(kWheelZoomPerNotch, std::clamp(notches, -kMaxWheelNotches, kMaxWheelNotches));
}

namespace {

// Wheel zooms at the mouse, right / middle drag (or a left drag) pans.
void zoom_and_pan(StageView* view, const Canvas& cv, bool hovered, StageResult* result) {
    ImGuiIO& io = ImGui::GetIO();
    if (hovered && io.MouseWheel != 0.0f) {
        const StageTransform before{ImVec2(cv.c0.x + cv.size.x / 2 - view->center.x * view->zoom,
                                           cv.c0.y + cv.size.y / 2 + view->center.y * view->zoom),
                                    view->zoom};
        const ImVec2 at = before.to_image(io.MousePos);
        const float factor = wheel_zoom_factor(io.MouseWheel);
        view->zoom = std::clamp(view->zoom * factor, 0.05f, 400.0f);
        // Keep the image point under the mouse where it is.
        view->center.x = at.x - (io.MousePos.x - (cv.c0.x + cv.size.x / 2)) / view->zoom;
        view->center.y = at.y + (io.MousePos.y - (cv.c0.y + cv.size.y / 2)) / view->zoom;
        view->follow = false;
        result->edited = true;
    }
    const bool dragging = ImGui::IsItemActive() &&
                          (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
                           ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) ||
                           (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 4.0f) && !view->dragging_vertex));
    if (dragging && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        view->center.x -= io.MouseDelta.x / view->zoom;
        view->center.y += io.MouseDelta.y / view->zoom;
        view->follow = false;
        result->edited = true;
    }
}

// The pixel under the mouse, and a click (not a drag) on one: its step.
void hover_and_click(StageView* view, const StageTransform& T, const Recording& rec, const Framebuffer& image, std::size_t step,
                     StageResult* result) {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 p = T.to_image(io.MousePos);
    const int hx = int(std::floor(p.x)), hy = int(std::floor(p.y));
    const bool in_image = hx >= 0 && hy >= 0 && hx < image.width && hy < image.height;
    if (in_image) {
        view->hovered_valid = true;
        view->hovered_x = hx;
        view->hovered_y = hy;
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 16.0f && !view->dragging_vertex) {
        PixelPick pick;
        pick.x = hx;
        pick.y = hy;
        pick.in_image = in_image;
        pick.at_step = step;
        if (in_image) pick.step = step_for_pixel(rec, hx, hy);
        result->jump_to = pick.step;
        if (pick.step) pick.at_step = *pick.step;
        view->picked = pick;
    }
}

// A press on a vertex of the current polygon grabs it (within a label's size on screen, in the
// transform the student saw: the last frame's); while the button holds it, the mouse moves it.
void grab_and_drag_vertex(StageView* view, const Recording& rec, const StepContext& ctx, float u, bool hovered,
                          const StageTransform& seen, const StageTransform& now) {
    view->vertex_polygon.reset();
    if (!ctx.polygon) return;
    view->vertex_polygon = rec.source_polygon(*ctx.polygon);
    ImGuiIO& io = ImGui::GetIO();
    if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const float reach = std::max(10.0f, 0.7f * u);
        float best = reach * reach;
        for (const WindowVertex& v : rec.polygon_vertices(*ctx.polygon)) {
            const ImVec2 at = seen.to_screen(v.x, v.y);
            const float dx = at.x - io.MousePos.x, dy = at.y - io.MousePos.y;
            if (v.label > 0 && dx * dx + dy * dy <= best) {
                best = dx * dx + dy * dy;
                view->selected_vertex = v.label;
                view->dragging_vertex = true;
            }
        }
    }
    if (!view->dragging_vertex) return;
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
            const ImVec2 p = now.to_image(io.MousePos);
            view->vertex_request = VertexRequest{VertexRequest::Kind::to, p.x, p.y};
        }
    } else if (!ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
        view->dragging_vertex = false;  // released last frame (this frame's release still skips the click)
    }
}

// Every screen pixel is filled once (software GL pays per pixel and per layer): the canvas
// colour only around the image, and inside it only the written cells. Pending pixels are
// "empty", the window background, which in a top-level window is already there.
void draw_canvas_around(ImDrawList* dl, const Canvas& cv, const StageTransform& T, int width, int height, ImU32 canvas_bg) {
    const ImVec2 c0 = cv.c0, c1 = cv.c1;
    const ImVec2 i0 = T.to_screen(0, height), i1 = T.to_screen(width, 0);
    const float ax = std::clamp(i0.x, c0.x, c1.x), bx = std::clamp(i1.x, c0.x, c1.x);
    const float ay = std::clamp(i0.y, c0.y, c1.y), by = std::clamp(i1.y, c0.y, c1.y);
    if (ay > c0.y) dl->AddRectFilled(c0, ImVec2(c1.x, ay), canvas_bg);
    if (by < c1.y) dl->AddRectFilled(ImVec2(c0.x, by), c1, canvas_bg);
    if (ax > c0.x && by > ay) dl->AddRectFilled(ImVec2(c0.x, ay), ImVec2(ax, by), canvas_bg);
    if (bx < c1.x && by > ay) dl->AddRectFilled(ImVec2(bx, ay), ImVec2(c1.x, by), canvas_bg);
    const ImGuiWindowFlags own = ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Popup | ImGuiWindowFlags_Tooltip;
    if ((ImGui::GetCurrentWindowRead()->Flags & own) != 0 && bx > ax && by > ay) {
        dl->AddRectFilled(ImVec2(ax, ay), ImVec2(bx, by), ImGui::GetColorU32(ImGuiCol_WindowBg));
    }
}

// The visible cells (runs of equal colour along a row as one rectangle; pending cells empty with
// their sample point marked), the grid; or, zoomed out, the partial image as a texture.
void draw_cells(ImDrawList* dl, const Canvas& cv, const StageTransform& T, const Framebuffer& image, StageView& view,
                Texture partial_texture) {
    const float s = T.scale;
    const ImVec2 lo = T.to_image(ImVec2(cv.c0.x, cv.c1.y));
    const ImVec2 hi = T.to_image(ImVec2(cv.c1.x, cv.c0.y));
    const int vx0 = std::max(0, int(std::floor(lo.x))), vy0 = std::max(0, int(std::floor(lo.y)));
    const int vx1 = std::min(image.width, int(std::ceil(hi.x))), vy1 = std::min(image.height, int(std::ceil(hi.y)));
    const std::int64_t visible_cells = std::int64_t(vx1 - vx0) * std::int64_t(vy1 - vy0);
    if (s < view.cell_threshold || visible_cells > kMaxStageCells) {
        if (partial_texture) {
            dl->AddImage(partial_texture.id, T.to_screen(0, image.height), T.to_screen(image.width, 0), ImVec2(0, 0), ImVec2(1, 1));
            view.shown_texture = partial_texture.id;
        }
        return;
    }
    const ImU32 centre_dot = ImGui::GetColorU32(ImGuiCol_TextDisabled);
    for (int y = vy0; y < vy1; ++y) {
        int x = vx0;
        while (x < vx1) {
            const Rgba8 c = image.at(x, y);
            int end = x + 1;
            while (end < vx1 && image.at(end, y) == c) ++end;
            if (c.a == 0) {
                if (s >= 12.0f && visible_cells <= kMaxStageDots) {
                    for (int k = x; k < end; ++k) dl->AddCircleFilled(T.cell_center(k, y), std::max(1.5f, s * 0.06f), centre_dot, 8);
                }
            } else {
                dl->AddRectFilled(T.to_screen(x, y + 1), T.to_screen(end, y), rgba(c));
            }
            x = end;
        }
    }
    if (view.grid && s >= 6.0f) {
        const ImU32 grid_col = ImGui::GetColorU32(ImGuiCol_Border);
        for (int x = vx0; x <= vx1; ++x) dl->AddLine(T.to_screen(x, vy0), T.to_screen(x, vy1), grid_col, 1.0f);
        for (int y = vy0; y <= vy1; ++y) dl->AddLine(T.to_screen(vx0, y), T.to_screen(vx1, y), grid_col, 1.0f);
    }
}

// The overlays, drawn by the figure code (ui/figures/stage_overlay.cpp) that draws the exported
// stage figure: polygon outline and vertices 1 2 3, scanline with points 4 and 5, pixel p, the
// normals under Phong. The screen and the figure cannot disagree.
void draw_overlays(ImDrawList* dl, const StageTransform& T, const Recording& rec, const StepContext& ctx, float u, StageView* view) {
    if (!ctx.polygon) return;
    const std::vector<WindowVertex> verts = rec.polygon_vertices(*ctx.polygon);
    fig::StageOverlay ov;
    ov.verts = verts;
    if (ctx.scanline) ov.scanline = rec.scanline(*ctx.scanline, verts);
    if (ctx.pixel) ov.pixel = explain_pixel(rec, std::uint32_t(*ctx.pixel));
    ov.method = rec.method;
    ov.ox = T.origin.x;
    ov.oy = T.origin.y;
    ov.s = T.scale;
    ov.u = u;
    // The labels declutter themselves (the focus's own kept, the others moved out on a leader or
    // left out where they would pile up: ui/figures/stage_overlay.cpp).
    ov.labels = true;
    ImGuiCanvas canvas(dl);
    const fig::StageMarks marks = fig::draw_stage_overlays(canvas, ov);
    for (const fig::Rect& r : marks.labels) view->label_boxes.push_back({float(r.x), float(r.y), float(r.w), float(r.h)});
}

// Over the canvas: the image dimmed (an older one while the new one is made), the render's
// progress as a bar along the canvas's bottom, and a caption above it.
void draw_render_state(ImDrawList* dl, const Canvas& cv, const StageTransform& T, int width, int height, const StageData& data) {
    if (data.dimmed) {
        const ImVec2 i0 = T.to_screen(0, height), i1 = T.to_screen(width, 0);
        ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
        bg.w = 0.55f;
        dl->AddRectFilled(ImVec2(std::max(i0.x, cv.c0.x), std::max(i0.y, cv.c0.y)), ImVec2(std::min(i1.x, cv.c1.x), std::min(i1.y, cv.c1.y)),
                          ImGui::GetColorU32(bg));
    }
    if (data.progress < 0.0f) return;
    const float u = cv.u, pad = std::round(u * 0.4f);
    const float w = std::min(cv.size.x - 2 * pad, u * 16.0f), h = std::max(4.0f, std::round(u * 0.35f));
    const ImVec2 b0(std::round(cv.c0.x + (cv.size.x - w) / 2), std::round(cv.c1.y - pad - h)), b1(b0.x + w, b0.y + h);
    dl->AddRectFilled(b0, b1, ImGui::GetColorU32(ImGuiCol_FrameBg), h / 2);
    dl->AddRectFilled(b0, ImVec2(b0.x + w * std::clamp(data.progress, 0.0f, 1.0f), b1.y), ImGui::GetColorU32(ImGuiCol_PlotHistogram), h / 2);
    dl->AddRect(b0, b1, ImGui::GetColorU32(ImGuiCol_Border), h / 2);
    if (data.caption != nullptr) {
        const float size = std::max(13.0f, u * 0.8f);
        const ImVec2 t = ImGui::GetFont()->CalcTextSizeA(size, FLT_MAX, 0.0f, data.caption);
        const ImVec2 at(std::round(cv.c0.x + (cv.size.x - t.x) / 2), b0.y - pad * 0.5f - t.y);
        dl->AddRectFilled(ImVec2(at.x - pad * 0.5f, at.y - pad * 0.25f), ImVec2(at.x + t.x + pad * 0.5f, at.y + t.y + pad * 0.25f),
                          ImGui::GetColorU32(ImGuiCol_WindowBg), pad * 0.3f);
        dl->AddText(ImGui::GetFont(), size, at, ImGui::GetColorU32(ImGuiCol_Text), data.caption);
    }
}

}  // namespace

StageResult StagePanel(const StageData& data, StageView* view, ImVec2 size) {
    StageResult result;
    ImVec2 avail = ImGui::GetContentRegionAvail();
    if (size.x <= 0) size.x = avail.x;
    if (size.y <= 0) size.y = avail.y;
    size.x = std::max(size.x, 32.0f);
    size.y = std::max(size.y, 32.0f);
    Canvas cv;
    cv.c0 = ImGui::GetCursorScreenPos();
    cv.c1 = ImVec2(cv.c0.x + size.x, cv.c0.y + size.y);
    cv.size = size;
    view->canvas_min = cv.c0;
    view->canvas_max = cv.c1;
    view->shown = true;
    view->hovered_valid = false;
    view->shown_texture = nullptr;
    view->shown_dimmed = false;
    view->shown_blank = false;
    view->label_boxes.clear();

    ImGui::InvisibleButton("##stage", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                                ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImU32 canvas_bg = ImGui::GetColorU32(ImGuiCol_FrameBg);
    cv.u = data.mark_size > 0.0f ? data.mark_size : ImGui::GetFontSize();
    cv.label_room = 1.8f * cv.u;
    if (data.traced == nullptr && data.still) {
        // No recording yet: the image alone, where the stage had it (fitted only when never fitted).
        const int w = data.still.w, h = data.still.h;
        if (!(view->zoom > 0.0f) || !std::isfinite(view->zoom) || !std::isfinite(view->center.x) || !std::isfinite(view->center.y)) {
            fit_view(view, ImVec2(std::max(8.0f, size.x - 2.0f * cv.label_room), std::max(8.0f, size.y - 2.0f * cv.label_room)), 0, 0, w, h);
            view->fitted_canvas = size;
        }
        zoom_and_pan(view, cv, hovered, &result);
        StageTransform T;
        T.scale = view->zoom;
        T.origin = ImVec2(std::round(cv.c0.x + size.x / 2 - view->center.x * T.scale), std::round(cv.c0.y + size.y / 2 + view->center.y * T.scale));
        view->transform = T;
        dl->PushClipRect(cv.c0, cv.c1, true);
        draw_canvas_around(dl, cv, T, w, h, canvas_bg);
        dl->AddImage(data.still.id, T.to_screen(0, h), T.to_screen(w, 0), ImVec2(0, 0), ImVec2(1, 1));
        dl->AddRect(T.to_screen(0, h), T.to_screen(w, 0), ImGui::GetColorU32(ImGuiCol_Border));
        draw_render_state(dl, cv, T, w, h, data);
        dl->PopClipRect();
        view->shown_texture = data.still.id;
        view->shown_dimmed = data.dimmed;
        return result;
    }
    if (data.traced == nullptr) {
        dl->AddRectFilled(cv.c0, cv.c1, canvas_bg);
        dl->AddText(ImVec2(cv.c0.x + 10, cv.c0.y + 10), ImGui::GetColorU32(ImGuiCol_Text), tr(data.lang, Text::rendering_lower));
        if (data.progress >= 0.0f) draw_render_state(dl, cv, StageTransform{}, 0, 0, data);
        view->shown_blank = true;
        return result;
    }
    const Recording& rec = data.traced->recording;
    const Framebuffer& image = data.partial ? *data.partial : data.traced->image;
    const StepContext ctx = context_of(rec, data.step);
    // The fit leaves room around the polygon (or image) for the labels outside its vertices: a
    // vertex label's far side lies about 1.6 u beyond its vertex (ui/figures/stage_overlay.cpp).

    fit_stage(view, cv, rec, image, ctx);
    const StageTransform seen = view->transform;
    if (!ctx.polygon || (view->vertex_polygon && view->vertex_polygon != rec.source_polygon(*ctx.polygon))) view->selected_vertex.reset();
    zoom_and_pan(view, cv, hovered, &result);
    const float s = view->zoom;
    StageTransform T;
    T.scale = s;
    T.origin = ImVec2(std::round(cv.c0.x + size.x / 2 - view->center.x * s), std::round(cv.c0.y + size.y / 2 + view->center.y * s));
    view->transform = T;
    grab_and_drag_vertex(view, rec, ctx, cv.u, hovered && !data.dimmed, seen, T);
    if (hovered) hover_and_click(view, T, rec, image, data.step, &result);

    dl->PushClipRect(cv.c0, cv.c1, true);
    draw_canvas_around(dl, cv, T, image.width, image.height, canvas_bg);
    draw_cells(dl, cv, T, image, *view, data.partial_texture);
    dl->AddRect(T.to_screen(0, image.height), T.to_screen(image.width, 0), ImGui::GetColorU32(ImGuiCol_Border));
    if (view->overlays && !data.dimmed) draw_overlays(dl, T, rec, ctx, cv.u, view);
    if (view->selected_vertex && ctx.polygon && !data.dimmed) {  // the picked vertex: a ring the arrows move
        for (const WindowVertex& v : rec.polygon_vertices(*ctx.polygon))
            if (v.label == *view->selected_vertex)
                dl->AddCircle(T.to_screen(v.x, v.y), std::max(7.0f, 0.45f * cv.u), ImGui::GetColorU32(ImGuiCol_PlotLinesHovered), 0,
                              std::max(2.0f, 0.12f * cv.u));
    }
    draw_render_state(dl, cv, T, image.width, image.height, data);
    view->shown_dimmed = data.dimmed;
    dl->PopClipRect();
    return result;
}

void apply_vertex_request(Session& session, StageView* view) {
    const VertexRequest r = view->vertex_request;
    view->vertex_request = VertexRequest{};
    const std::shared_ptr<const Scene> shown = session.view().scene;
    if (r.kind == VertexRequest::Kind::none || !shown) return;
    SceneControls controls = session.controls();
    if (r.kind == VertexRequest::Kind::reset) {
        if (controls.moved_vertices.empty()) return;
        controls.moved_vertices.clear();
        view->dragging_vertex = false;
        session.set_controls(controls);
        return;
    }
    if (!view->vertex_polygon || !view->selected_vertex) return;
    // The scene on screen with the newest moves (a request may come before the last one landed).
    Scene scene = *shown;
    scene.window_overrides = controls.moved_vertices;
    const std::optional<glm::vec2> at = vertex_window_position(scene, *view->vertex_polygon, *view->selected_vertex);
    if (!at) return;
    glm::vec2 to(r.x, r.y);
    if (r.kind == VertexRequest::Kind::by) to = *at + glm::vec2(r.x, r.y);
    if (r.kind == VertexRequest::Kind::snap) to = glm::floor(*at) + glm::vec2(0.5f);  // the pixel's centre
    if (!move_vertex(scene, *view->vertex_polygon, VertexMove{*view->selected_vertex, to.x, to.y})) return;
    controls.moved_vertices = scene.window_overrides;
    session.set_controls(controls);
}

}  // namespace shadestep::ui
