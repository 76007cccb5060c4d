// `--vertex K=X,Y` of `shadestep trace` and `shadestep figure`: vertex K (1, 2, 3... as the deck
// numbers them) of the focused polygon drawn at window (X, Y) in pixels (shadestep/vertex_move.hpp).
// The focused polygon is --polygon's; else the one the image shows at --pixel (before the move);
// else the mesh's first. Repeatable: each option moves one vertex, in order.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/vertex_move.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shadestep::cli {

inline const char* kVertexOptionHelp =
    "K=X,Y: draw vertex K (1, 2, 3... of the polygon: --polygon's, else the one at --pixel, else the first) "
    "at window X,Y in pixels (origin bottom-left), e.g. 2=6.4,0.72; repeatable";

// Applies the moves to `scene`; a bad one is "FILE:--vertex TEXT: REASON" with the scene unchanged.
inline Result<bool> apply_vertex_options(Scene& scene, const std::vector<std::string>& moves, const std::string& file,
                                         std::optional<std::uint32_t> polygon, std::optional<std::pair<int, int>> pixel) {
    if (moves.empty()) return true;
    if (!polygon && pixel) {  // the polygon whose fragment the image holds at the pixel
        TraceFilter filter;
        filter.column = pixel->first;
        filter.row = pixel->second;
        if (const Result<Traced> t = render_traced(scene, filter)) {
            const Recording& rec = t->recording;
            for (const PixelRecord& p : rec.pixels)
                if (p.depth_passed) polygon = rec.source_polygon(rec.scanline_polygon(p.scanline));
        }
    }
    Scene moved = scene;
    for (const std::string& text : moves) {
        const auto bad = [&](const InputError& e) { return Result<bool>(InputError{file, "--vertex " + text, e.reason}); };
        const Result<VertexMove> m = parse_vertex_move(text);
        if (!m) return bad(m.error());
        if (const Result<bool> done = move_vertex(moved, polygon.value_or(0), *m); !done) return bad(done.error());
    }
    scene = std::move(moved);
    return true;
}

}  // namespace shadestep::cli
