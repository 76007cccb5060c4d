// The sink of a pixel's history (pixel_history.hpp): it watches one pixel while the rasterizer
// (render.cpp) draws the whole scene, and keeps, for every polygon whose bounding box covers
// the pixel, what happened there. It computes nothing of the deck's procedure; its
// explanations (pixel_history.cpp) read the rasterizer's coverage arithmetic (coverage.hpp).
// Internal header: not part of the public API.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/pixel_history.hpp"
#include "shadestep/trace.hpp"

#include "rasterizer.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shadestep::detail {

// Watches pixels x0, x0 + 1, ... of one row (one PixelHistory each, x and y filled in).
class HistorySink {
public:
    static constexpr bool enabled = true;  // every fragment handed on (and every attribute computed)
    static constexpr bool draws = true;
    HistorySink(std::span<PixelHistory> out, const Prepared& prepared, const Framebuffer& fb)
        : prepared_(prepared), fb_(fb), watches_(out.size()) {
        for (std::size_t i = 0; i < out.size(); ++i) watches_[i].out = &out[i];
    }

    void polygon(const PolygonView& view);  // pixel_history.cpp
    void scanline(const ScanlineTrace& s) {
        at_row_ = !watches_.empty() && s.y == watches_.front().out->y;
        if (at_row_) rows_.push_back(s);
    }
    void pixel(int x, bool depth_passed, Rgba8 rgba) {
        if (!at_row_) return;
        const std::int64_t i = std::int64_t(x) - watches_.front().out->x;
        if (i >= 0 && i < std::int64_t(watches_.size())) fragment(watches_[std::size_t(i)], depth_passed, rgba);
    }
    bool stopped() const { return false; }
    // After the render: the last polygon's entries, the owners, each pixel's final state.
    void finish();

private:
    struct Watch {
        PixelHistory* out = nullptr;
        bool watching = false;                 // the current polygon has an entry here
        bool covered = false;                  // the current polygon produced this pixel's fragment
        std::uint32_t buffer24 = kDepthClear;  // the depth buffer here, as the fragments left it
    };
    void fragment(Watch& w, bool depth_passed, Rgba8 rgba);
    void close_polygon(Watch& w);  // the watched polygon's outcome, when nothing covered the centre

    const Prepared& prepared_;
    const Framebuffer& fb_;
    std::vector<Watch> watches_;
    std::vector<std::size_t> watching_;  // the watches the current polygon has an entry in
    PixelHistoryEntry current_;        // the current polygon's entry, before its outcome
    bool at_row_ = false;              // the current scanline is the pixels' row
    std::vector<ScanlineTrace> rows_;  // the current polygon's scanlines at that row (fan pieces)
};

}  // namespace shadestep::detail
