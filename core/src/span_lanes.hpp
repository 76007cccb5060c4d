// The lane loop: the span between points 4 and 5 of one scanline, kLanes pixels at a time
// (lanes.hpp), each lane running the deck's steps for its pixel p as raster_steps.hpp spells
// them (the weights w4 and w5, Ip = w4 I4 + w5 I5 or Np, the model at p), then GL_LESS and the
// write. It is the fast copy of what shade_pixel does for one pixel, bit for bit the same; the
// deck's procedure that calls it, pixel row by pixel row, is Rasterizer::scan_convex (render.cpp).
// Internal header: not part of the public API.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/trace.hpp"

#include "lanes.hpp"
#include "raster_steps.hpp"

#include <cstdint>
#include <cstring>

namespace shadestep::detail {

// Along one scanline: the same steps as shade_pixel, a block of kLanes pixels at a time
// (raster_steps.hpp), with the depth test first. The fast path does not shade a block none of
// whose fragments passes it (they would not be written); a recording shades every fragment
// and hands each to the sink in order: its x, whether it passed, its 8-bit colour (what
// explain_pixel re-derives from the scanline). A block reads and writes back its kLanes
// pixels of the row whole, a lane that is not drawn (past the span, or behind) keeping what
// was there; the last block of a row that would reach past the framebuffer's width goes pixel
// by pixel.
template <class Sink>
[[gnu::always_inline]] inline void span_lanes(const ShadeContext& ctx, bool depth_test, const ScanlineTrace& s,
                                              const Uints& flat_rgba, int width, Rgba8* color_row,
                                              std::uint32_t* depth_row, Sink& sink) {
    using detail::Ints;
    using detail::Uints;
    constexpr int kBlock = detail::kLanes;
    const Ints lanes = detail::lane_index();
    detail::SpanBlock b;
    auto record = [&](int x0, const Ints& drawn, const Uints& rgba) {
        if constexpr (Sink::enabled) {
            for (int l = 0; l < kBlock && x0 + l < s.x_end; ++l) {
                Rgba8 c;
                const std::uint32_t packed = rgba[l];
                std::memcpy(static_cast<void*>(&c), &packed, sizeof c);
                sink.pixel(x0 + l, drawn[l] != 0, c);
            }
        }
    };
    // A relight's sink keeps each written lane's inputs (its weights, or Np and Pp).
    auto keep = [&](int x0, const Ints& drawn) {
        if constexpr (requires { Sink::keeps_fragments; }) sink.fragments(s, x0, b, drawn);
    };
    for (int x0 = s.x_begin; x0 < s.x_end; x0 += kBlock) {
        detail::block_weights(s, x0, b);
        Ints drawn = lanes < s.x_end - x0;  // in the span
        if (x0 + kBlock > width) {  // the row's last pixels: one at a time
            for (int l = 0; l < kBlock && x0 + l < s.x_end; ++l) {
                const std::uint32_t depth = std::uint32_t(b.depth[l]);
                const bool pass = !depth_test || depth < depth_row[x0 + l];  // GL_LESS
                if (pass && depth_test) depth_row[x0 + l] = depth;
                if (!pass) drawn[l] = 0;
            }
            if (!Sink::enabled && !detail::any_lane(drawn)) continue;
            Uints rgba = flat_rgba;
            if (ctx.method != Method::flat) {
                detail::shade_block(ctx, s, b);
                detail::pack_rgba8(b, rgba);
            }
            for (int l = 0; l < kBlock; ++l)
                if (drawn[l]) {
                    const std::uint32_t packed = rgba[l];
                    std::memcpy(static_cast<void*>(color_row + x0 + l), &packed, sizeof(Rgba8));
                }
            record(x0, drawn, rgba);
            keep(x0, drawn);
            continue;
        }
        if (depth_test) {
            Ints stored;  // 24-bit values: the signed comparison is the unsigned one
            std::memcpy(&stored, depth_row + x0, sizeof stored);
            drawn &= b.depth < stored;  // GL_LESS
            const Ints depth = drawn ? b.depth : stored;
            std::memcpy(depth_row + x0, &depth, sizeof depth);
        }
        if (!Sink::enabled && !detail::any_lane(drawn)) continue;
        Uints rgba = flat_rgba;
        if (ctx.method != Method::flat) {
            detail::shade_block(ctx, s, b);
            detail::pack_rgba8(b, rgba);
        }
        Uints stored;
        std::memcpy(&stored, static_cast<const void*>(color_row + x0), sizeof stored);
        const Uints written = drawn ? rgba : stored;
        std::memcpy(static_cast<void*>(color_row + x0), &written, sizeof written);
        record(x0, drawn, rgba);
        keep(x0, drawn);
    }
}

}  // namespace shadestep::detail
