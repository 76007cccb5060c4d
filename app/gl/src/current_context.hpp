// What both headless contexts (osmesa_context.cpp, egl_context.cpp) do the same way once their
// context is current: read the framebuffer back and name the renderer. Header-only, so each
// backend's library compiles it against its own GL (one executable never links both).
#pragma once

#include "shadestep/color.hpp"

#include <GL/gl.h>

#include <string>
#include <vector>

namespace shadestep::gl::detail {

// The current context's colour and depth, rows bottom-up as GL returns them.
inline Framebuffer read_back_current(int width, int height) {
    glFinish();
    Framebuffer fb(width, height, Rgba8{});
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    static_assert(sizeof(Rgba8) == 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, fb.color.data());
    // Depth: GL_UNSIGNED_INT scales the 24-bit value d to 32 bits as (d << 8) | (d >> 16)
    // (Mesa's Z24 unpack); the top 24 bits are the stored value exactly.
    std::vector<GLuint> depth(fb.depth.size());
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.data());
    for (std::size_t i = 0; i < depth.size(); ++i) fb.depth[i] = depth[i] >> 8;
    return fb;
}

// "llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Compatibility Profile) Mesa 22.3.6"
inline std::string describe_current() {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + " | " + (version ? version : "?");
}

}  // namespace shadestep::gl::detail
