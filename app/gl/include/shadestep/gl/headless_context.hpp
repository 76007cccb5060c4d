// A headless OpenGL context: an off-screen RGBA8 colour + 24-bit depth surface made current on
// the calling thread, and a read-back of what was drawn into a shadestep::Framebuffer.
//
// Two implementations, one per executable (app/gl/CMakeLists.txt says how they are linked):
//   osmesa_context.cpp  OSMesa, Mesa's off-screen API (Debian 12's libosmesa6, Mesa 22.3.6 with
//                       llvmpipe). OSMesa was REMOVED in Mesa 25.1.
//   egl_context.cpp     EGL's surfaceless platform (EGL_MESA_platform_surfaceless, libegl-dev +
//                       libopengl-dev, GLVND) drawing into a pbuffer; same llvmpipe, same pixels
//                       (egl_context.cpp says why a pbuffer and not a framebuffer object).
// They cannot share an executable: libOSMesa and GLVND's libOpenGL both export the gl* entry
// points (GL-FACTS.md), and whichever the dynamic linker binds first would take every call.
// So the GL code above this interface (gl_render, the headless UI, the CLI) is compiled once and
// linked twice, once with each backend; the CLI picks between its two builds at run time with
// SHADESTEP_GL (app/cli/gl_backend_select.hpp).
//
// Environment (read by llvmpipe ONCE, when the first context of the process is created):
//   LP_PERF   create_headless_context() sets LP_PERF=no_rast_linear if, and only if, LP_PERF is
//             not set yet (setenv(..., overwrite = 0)). llvmpipe's "linear" rasterizer fast path,
//             used for some depth-less draws, rounds differently from the general path; turning it
//             off makes every draw go through the path the core models (GL-FACTS.md). A user who
//             sets LP_PERF explicitly keeps their value: linear_rasterizer_disabled() then tells
//             whether the oracle's precondition still holds.
//   LP_NUM_THREADS  left alone (results do not depend on the thread count).
//
// One context is current per thread; contexts are not shared between threads. Destroy contexts
// before exit() begins (not from a static object's destructor): Mesa tears itself down in its
// own exit handlers, and an OSMesa context destroyed after that crashes inside Mesa.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/error.hpp"

#include <memory>
#include <string>

namespace shadestep::gl {

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    HeadlessContext() = default;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    virtual int width() const = 0;
    virtual int height() const = 0;
    // Make this context current on the calling thread again (create() already did once).
    virtual bool make_current() = 0;
    // glFinish, then glReadPixels of the whole surface: colour as RGBA8 and depth as 24-bit
    // values, rows bottom-up (OpenGL window coordinates), exactly Framebuffer's layout.
    virtual Framebuffer read_back() = 0;
    // "GL_RENDERER | GL_VERSION", for messages and test logs.
    virtual std::string description() const = 0;
};

// Create a width x height context (RGBA8, 24-bit depth, no stencil, no accumulation buffer,
// compatibility profile of version 2.1 or later: fixed-function lighting and GLSL 1.10's
// gl_LightSource work) and make it current. Sets LP_PERF first, see above.
Result<std::unique_ptr<HeadlessContext>> create_headless_context(int width, int height);

// The backend this executable was linked with: "osmesa" or "egl" (the SHADESTEP_GL value that
// names it), and the same for messages: "OSMesa" or "EGL surfaceless".
const char* backend_name();
const char* backend_label();

// True when the LP_PERF value llvmpipe will read (or has read) contains "no_rast_linear".
bool linear_rasterizer_disabled();

}  // namespace shadestep::gl
