// HeadlessContext on OSMesa (Mesa <= 25.0; egl_context.cpp is the other backend). See
// headless_context.hpp for why it sits behind an interface and how LP_PERF is handled. Linked
// with libOSMesa only, never with GLVND's libGL/libOpenGL (both export gl*).
#include "shadestep/gl/headless_context.hpp"
#include "current_context.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace shadestep::gl {
namespace {

constexpr const char* kLinearOff = "no_rast_linear";
constexpr int kMaxSize = 16384;  // llvmpipe's largest render target side (OSMesaMakeCurrent checks too)

// llvmpipe parses LP_PERF when its screen is created, i.e. with the process's first context.
// Set it only when the user has not chosen a value (overwrite = 0).
void prepare_llvmpipe_environment() { ::setenv("LP_PERF", kLinearOff, 0); }

class OsMesaContext final : public HeadlessContext {
public:
    OsMesaContext(OSMesaContext ctx, int w, int h)
        : ctx_(ctx), width_(w), height_(h), buffer_(std::size_t(w) * std::size_t(h) * 4u, 0) {}
    ~OsMesaContext() override {
        if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(ctx_);
    }

    int width() const override { return width_; }
    int height() const override { return height_; }

    bool make_current() override {
        // OSMesa's colour buffer is the caller's memory; Y_UP (the default) keeps row 0 at the bottom.
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) return false;
        OSMesaPixelStore(OSMESA_Y_UP, 1);
        return true;
    }

    Framebuffer read_back() override { return detail::read_back_current(width_, height_); }

    std::string description() const override { return detail::describe_current(); }

private:
    OSMesaContext ctx_;
    int width_, height_;
    std::vector<std::uint8_t> buffer_;
};

InputError context_error(std::string reason) { return reason_only("OpenGL context: " + std::move(reason)); }

}  // namespace

const char* backend_name() { return "osmesa"; }
const char* backend_label() { return "OSMesa"; }

bool linear_rasterizer_disabled() {
    const char* value = std::getenv("LP_PERF");
    return value != nullptr && std::strstr(value, kLinearOff) != nullptr;
}

Result<std::unique_ptr<HeadlessContext>> create_headless_context(int width, int height) {
    if (width <= 0 || height <= 0 || width > kMaxSize || height > kMaxSize)
        return context_error("size " + std::to_string(width) + "x" + std::to_string(height) + " is not supported");
    prepare_llvmpipe_environment();
    const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 24,
        OSMESA_STENCIL_BITS, 0,
        OSMESA_ACCUM_BITS, 0,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION, 2,
        OSMESA_CONTEXT_MINOR_VERSION, 1,
        0,
    };
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (ctx == nullptr) return context_error("OSMesaCreateContextAttribs failed (compatibility profile 2.1, RGBA8, depth 24)");
    auto context = std::make_unique<OsMesaContext>(ctx, width, height);
    if (!context->make_current()) return context_error("OSMesaMakeCurrent failed");
    GLint depth_bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
    if (depth_bits != 24) return context_error("got a " + std::to_string(depth_bits) + "-bit depth buffer, not 24");
    return std::unique_ptr<HeadlessContext>(std::move(context));
}

}  // namespace shadestep::gl
