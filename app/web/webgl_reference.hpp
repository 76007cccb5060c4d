// The Compare tab's reference in the browser. There is no OSMesa in a
// browser: the scene is drawn with WebGL2 on the page's own context (the student's GPU; in
// headless Chromium, SwiftShader) into a framebuffer object of the scene's window size and read
// back with glReadPixels, the way app/gl/src/gl_render.cpp draws it with Mesa on the desktop, both
// following the core's GL plan (shadestep/gl_plan.hpp: which method, state and shader variant):
//   gl-phong, gl-phong-clamped, gl-vertex-color   the deck's GLSL programs (app/gl/shaders/*.txt)
//                                                 ported to GLSL ES 3.00 (glsl_es300.hpp beside
//                                                 them), the built-in uniforms
//                                                 (gl_LightSource[0], gl_FrontMaterial, the
//                                                 matrices) passed as uniforms
//   gl-flat, gl-smooth                            WebGL2 has no fixed function: a GLSL ES shader
//                                                 that evaluates OpenGL 2.1's lighting equation
//                                                 (eq. 2.4) per vertex, `flat` interpolation for
//                                                 GL_FLAT (WebGL's provoking vertex is the last,
//                                                 GL's default) - an emulation, and labelled so
// The matrices are set up as GLU and glOrtho do (never through the core's camera code). Runs on
// the page's thread (ui::Session's on_poll mode calls the renderer inside poll(), during the
// ImGui frame) with the page's WebGL2 context current; the GL state it changes is put back.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/error.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/ui/session.hpp"

#include <string>

namespace shadestep::web {

class WebGlReference {
public:
    WebGlReference() = default;
    ~WebGlReference();
    WebGlReference(const WebGlReference&) = delete;
    WebGlReference& operator=(const WebGlReference&) = delete;

    // The image (rows bottom-up, as glReadPixels gives them) and its label, or why there is none
    // (an option WebGL has no counterpart for, a shader's compile log, a GL error).
    ui::ReferenceImage render(const Scene& scene);

    // The browser's renderer: WEBGL_debug_renderer_info's unmasked GL_RENDERER where the browser
    // gives it (Chromium: "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device ...))"), else GL_RENDERER.
    const std::string& renderer();

private:
    struct Gl;  // the GL objects (programs, buffer, FBO), made on first use
    Gl* gl_ = nullptr;
    std::string renderer_;
};

// The Session's ReferenceRenderer drawing with `reference` (which must outlive the session).
ui::ReferenceRenderer webgl_reference_renderer(WebGlReference& reference);

}  // namespace shadestep::web
