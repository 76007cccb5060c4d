// HeadlessContext on EGL's surfaceless platform (EGL_MESA_platform_surfaceless): the backend
// that survives Mesa 25.1, which removed OSMesa. Mesa's llvmpipe draws, as through OSMesa.
//
// Where it draws: a pbuffer surface (RGBA8, 24-bit depth), not a framebuffer object. Both work
// on the surfaceless platform, but only a window-system buffer gives OSMesa's pixels: Mesa
// rasterizes window-system buffers (OSMesa's, a pbuffer's) with y = 0 at the top and FBOs with
// y = 0 at the bottom, and the flipped plane equations round differently. Measured here on the
// deck's Gaussian 40x40 at 800x800: through an FBO 84,106 depth values differed by 1 to 3 units of
// 2^-24 and a few colour channels by 1/255 (gl-smooth 4, gl-vertex-color 11) from OSMesa's; through
// a pbuffer none do (GlBackends.OracleImagesAreIdentical checks every image of the oracle suite).
//
// Linked with GLVND's libEGL and libOpenGL (pkg-config egl, opengl) and never with libOSMesa:
// both export the gl* entry points (GL-FACTS.md "Headless OpenGL"), so app/gl/CMakeLists.txt
// links each executable with exactly one of osmesa_context.cpp and this file.
//
// What was checked on Debian 12 (libegl-mesa0 22.3.6): eglGetPlatformDisplayEXT(
// EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY) initialises EGL 1.5 (Mesa), a 2.1 context
// is "4.5 (Compatibility Profile) Mesa 22.3.6" on llvmpipe: fixed-function lighting and GLSL 1.10
// work as through OSMesa (the oracle suite passes through both: ctest's EGL.* tests).
#include "shadestep/gl/headless_context.hpp"
#include "current_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace shadestep::gl {
namespace {

constexpr const char* kLinearOff = "no_rast_linear";
constexpr int kMaxSize = 16384;  // llvmpipe's largest render target side

void prepare_llvmpipe_environment() { ::setenv("LP_PERF", kLinearOff, 0); }

InputError context_error(std::string reason) { return reason_only("OpenGL context (EGL): " + std::move(reason)); }

std::string egl_error_text() {
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(eglGetError()));
    return std::string("EGL error ") + buf;
}

// The process's surfaceless display, initialised once and never terminated: eglTerminate would
// end every context of the process at once, and Mesa releases the display in its exit handlers.
Result<EGLDisplay> surfaceless_display() {
    static EGLDisplay display = EGL_NO_DISPLAY;  // the EGL display is process-wide by EGL's design
    if (display != EGL_NO_DISPLAY) return display;
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client_ext == nullptr || std::strstr(client_ext, "EGL_MESA_platform_surfaceless") == nullptr)
        return context_error("EGL_MESA_platform_surfaceless is not available (libegl-mesa0)");
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) return context_error("eglGetPlatformDisplayEXT is missing");
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) return context_error("no surfaceless display: " + egl_error_text());
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) return context_error("eglInitialize failed: " + egl_error_text());
    display = d;
    return display;
}

class EglContext final : public HeadlessContext {
public:
    EglContext(EGLDisplay display, EGLContext ctx, EGLSurface surface, int w, int h)
        : display_(display), ctx_(ctx), surface_(surface), width_(w), height_(h) {}
    ~EglContext() override {
        if (eglGetCurrentContext() == ctx_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroySurface(display_, surface_);
        eglDestroyContext(display_, ctx_);
    }

    int width() const override { return width_; }
    int height() const override { return height_; }

    bool make_current() override { return eglMakeCurrent(display_, surface_, surface_, ctx_) == EGL_TRUE; }

    // The same read-back as OSMesa's (osmesa_context.cpp): rows bottom-up, depth's top 24 bits.
    Framebuffer read_back() override { return detail::read_back_current(width_, height_); }

    std::string description() const override { return detail::describe_current(); }

private:
    EGLDisplay display_;
    EGLContext ctx_;
    EGLSurface surface_;
    int width_, height_;
};

}  // namespace

const char* backend_name() { return "egl"; }
const char* backend_label() { return "EGL surfaceless"; }

bool linear_rasterizer_disabled() {
    const char* value = std::getenv("LP_PERF");
    return value != nullptr && std::strstr(value, kLinearOff) != nullptr;
}

Result<std::unique_ptr<HeadlessContext>> create_headless_context(int width, int height) {
    if (width <= 0 || height <= 0 || width > kMaxSize || height > kMaxSize)
        return context_error("size " + std::to_string(width) + "x" + std::to_string(height) + " is not supported");
    prepare_llvmpipe_environment();
    Result<EGLDisplay> display = surfaceless_display();
    if (!display) return display.error();
    // A pbuffer of RGBA8 with a 24-bit depth buffer, for desktop OpenGL.
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                     EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(*display, config_attribs, &config, 1, &count) || count < 1)
        return context_error("no EGL config (pbuffer, OpenGL, RGBA8, depth 24): " + egl_error_text());
    if (!eglBindAPI(EGL_OPENGL_API)) return context_error("eglBindAPI(EGL_OPENGL_API) failed: " + egl_error_text());
    // Version 2.1 (below 3.2, so no profile applies): Mesa gives its highest compatibility profile.
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_CONTEXT_MINOR_VERSION, 1, EGL_NONE};
    EGLContext ctx = eglCreateContext(*display, config, EGL_NO_CONTEXT, context_attribs);
    if (ctx == EGL_NO_CONTEXT) return context_error("eglCreateContext (OpenGL 2.1) failed: " + egl_error_text());
    const EGLint surface_attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(*display, config, surface_attribs);
    if (surface == EGL_NO_SURFACE) {
        eglDestroyContext(*display, ctx);
        return context_error("eglCreatePbufferSurface " + std::to_string(width) + "x" + std::to_string(height) +
                             " failed: " + egl_error_text());
    }
    auto context = std::make_unique<EglContext>(*display, ctx, surface, width, height);
    if (!context->make_current()) return context_error("eglMakeCurrent failed: " + egl_error_text());
    GLint depth_bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
    if (depth_bits != 24) return context_error("got a " + std::to_string(depth_bits) + "-bit depth buffer, not 24");
    return std::unique_ptr<HeadlessContext>(std::move(context));
}

}  // namespace shadestep::gl
