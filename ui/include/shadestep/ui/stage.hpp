// The stage: the current polygon on a coarse pixel grid, as in the deck's figures. Each pixel a
// cell; filled pixels in their computed colours, pending ones empty; the polygon's outline with
// vertices 1, 2, 3, the current scanline with its points 4 and 5, and the current pixel p.
// Two modes of one panel: "polygon" keeps the current polygon in view; "mesh" shows the whole
// image (a texture when zoomed out, cells when zoomed in; only visible cells are drawn).
#pragma once

#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"
#include "shadestep/ui/texture.hpp"

#include <imgui.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace shadestep::ui {

// Where image (window-coordinate) points land on the screen: x right, y UP in the image.
struct StageTransform {
    ImVec2 origin{0, 0};  // screen position of window point (0, 0), the image's bottom-left corner
    float scale = 1.0f;   // screen pixels per image pixel
    ImVec2 to_screen(double x, double y) const {
        return ImVec2(origin.x + float(x) * scale, origin.y - float(y) * scale);
    }
    // The screen centre of pixel (x, y)'s cell.
    ImVec2 cell_center(int x, int y) const { return to_screen(x + 0.5, y + 0.5); }
    // The image point under a screen position.
    ImVec2 to_image(ImVec2 s) const { return ImVec2((s.x - origin.x) / scale, (origin.y - s.y) / scale); }
};

enum class StageMode { polygon, mesh };

// The last pixel clicked on the stage, and what the recording says about it.
struct PixelPick {
    int x = 0, y = 0;                  // image pixel (may be outside the image)
    bool in_image = false;             // 0 <= x < width, 0 <= y < height
    std::optional<std::size_t> step;   // the step that writes it (none: outside every polygon)
    std::size_t at_step = 0;           // the step current when it was clicked
};

// A draw list's 16-bit indices hold 65536 vertices: the stage draws cells (4 vertices each) up
// to this many visible ones and their sample-point dots (about 16 each) up to kMaxStageDots;
// beyond, the partial image as a texture.
inline constexpr std::int64_t kMaxStageCells = 12000;
inline constexpr std::int64_t kMaxStageDots = 3000;

// A change of the moved geometry asked for on the stage (a vertex dragged, V's vertex moved by
// the arrows, Z, 0); the workspace hands it to the session once a frame (apply_vertex_request).
struct VertexRequest {
    enum class Kind { none, to, by, snap, reset } kind = Kind::none;
    float x = 0, y = 0;  // to: the window point; by: the offset in pixels
};

struct StageView {
    StageMode mode = StageMode::polygon;  // polygon: follow the current polygon; mesh: the whole image
    float zoom = 0.0f;                    // screen pixels per image pixel; 0 = fit on the next frame
    ImVec2 center{0, 0};                  // image point shown at the canvas centre
    bool grid = true;                     // cell outlines (when cells are at least 6 screen pixels)
    bool overlays = true;                 // outline, vertices 1 2 3, scanline, points 4 5, pixel p (off: a clean figure)
    bool follow = true;                   // refit when the polygon changes (off after a manual pan/zoom)
    float cell_threshold = 6.0f;          // draw cells (not the texture) from this many screen pixels per cell
    // Written by StagePanel:
    StageTransform transform;             // where the last frame drew the image
    ImVec2 canvas_min{0, 0}, canvas_max{0, 0};  // the panel's canvas on screen
    bool shown = false;                   // the stage was drawn this frame (Workspace clears it first)
    std::optional<std::uint32_t> fitted_polygon;  // the polygon the view was last fitted to
    ImVec2 fitted_canvas{0, 0};           // the canvas size it was fitted in (a resize refits)
    bool hovered_valid = false;           // the mouse is over an image pixel
    int hovered_x = 0, hovered_y = 0;     // that pixel
    std::optional<PixelPick> picked;      // the last click (the inspector explains a miss)
    // Moving a vertex: the selected vertex k (1-based, as the deck numbers them) of the current
    // polygon (V cycles it, a press on a vertex grabs it; the arrows then move it, Esc lets go),
    // whether the left button holds it, the mesh polygon it belongs to (written by StagePanel),
    // and the request for the session (consumed by apply_vertex_request).
    std::optional<int> selected_vertex;
    bool dragging_vertex = false;
    std::optional<std::uint32_t> vertex_polygon;
    VertexRequest vertex_request;
    // What the canvas showed (for tests): the texture the image was drawn with (null:
    // cells, or nothing), whether it was dimmed (an older image while a new one is made) or the
    // blank "rendering" canvas, and the overlay labels' plates (screen x, y, w, h).
    ImTextureID shown_texture = nullptr;
    bool shown_dimmed = false;
    bool shown_blank = false;
    std::vector<std::array<float, 4>> label_boxes;
};

struct StageData {
    const Traced* traced = nullptr;        // null: nothing rendered yet
    const Framebuffer* partial = nullptr;  // the image after the current step (PartialImage)
    Texture partial_texture;               // the same as a texture (mesh mode when zoomed out)
    std::size_t step = 0;                  // current step
    Language lang = Language::pt;          // the UI's language (ViewState::lang)
    // The size of the overlay marks and labels (1 2 3, 4 5, p) in screen pixels; 0: the text
    // size. Presentation gives the canvas's own (see Workspace), so the stage's cells and its
    // labels do not change when ] / [ change the text size.
    float mark_size = 0.0f;
    // While the stage has no recording to draw (Session: recording_pending) it shows `still`, an
    // image as a texture, in the view's own framing (no refit: the same place, scale and
    // background as the recording's image before and after it), without overlays or clicks.
    Texture still;
    // Dim the image (`still`, or the recording's): it is an older image while a new one is made.
    bool dimmed = false;
    float progress = -1.0f;           // >= 0: the render's progress (0..1) as a bar over the stage
    const char* caption = nullptr;    // over the progress bar
};

struct StageResult {
    bool edited = false;                   // the view changed (pan, zoom, mode, grid)
    std::optional<std::size_t> jump_to;    // a pixel was clicked: its step
};

// The wheel zooms the stage about the pointer: each notch (ImGui's io.MouseWheel = 1, up)
// by kWheelZoomPerNotch, at most kMaxWheelNotches notches a frame; a touchpad's fraction of a
// notch by that fraction. A pinch reaches the stage as the wheel's notches too (the page).
inline constexpr float kWheelZoomPerNotch = 1.2f;
inline constexpr float kMaxWheelNotches = 4.0f;
float wheel_zoom_factor(float notches);

// Draws into the current window, filling `size` (0: the remaining content region).
StageResult StagePanel(const StageData& data, StageView* view, ImVec2 size = ImVec2(0, 0));
class Session;
// The stage's vertex request (view->vertex_request) to the session: the controls' moved vertices
// (SceneControls::moved_vertices) changed by shadestep::move_vertex on the scene on screen, and
// re-rendered (a refused move, such as one leaving zero area, changes nothing). Clears the request.
void apply_vertex_request(Session& session, StageView* view);
// Fit a window-coordinate rectangle into a canvas (what "fit" and "polygon" mode do).
void fit_view(StageView* view, ImVec2 canvas_size, double x0, double y0, double x1, double y1);

}  // namespace shadestep::ui
