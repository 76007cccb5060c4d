// The OpenGL half of the oracle: draw a shadestep::Scene with real OpenGL calls (Mesa llvmpipe
// through a HeadlessContext) the way the deck's JOGL programs do, and read the pixels back.
//
// Deliberately independent of the core's maths: the camera is set with GL's own matrix calls as
// GLU does it (gluLookAt = glMultMatrixf(rotation) + glTranslated(-eye); gluPerspective =
// glMultMatrixd of GLU's double-precision matrix, read from Debian's libGLU.so.1.3.1; glOrtho
// as is), lighting is OpenGL's (fixed function or the deck's GLSL), and nothing from
// shadestep::render, camera.cpp or lighting.cpp is called. GLU itself cannot be linked: libGLU
// links GLVND's libGL, whose gl* symbols clash with libOSMesa's.
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/error.hpp"
#include "shadestep/gl_plan.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/gl/headless_context.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace shadestep::gl {

// The GL methods and the rules for drawing each (program, shade model, provoking vertex, lights)
// are the core's GL-free table (shadestep/gl_plan.hpp); this file turns a GlPlan into GL calls.
using GlMethod = shadestep::GlMethod;
using shadestep::gl_method_for;  // the GL method for the scene's shading options, or why none
using shadestep::to_string;      // "gl-flat", "gl-smooth", ... (the table's names)

// One of the table's names ("gl-flat", ..., "gl-wireframe"): true and *out set, else false.
bool parse_gl_method(std::string_view name, GlMethod* out);

// Draw `scene` into a new context of the window's size - (viewport.x + width) x (viewport.y +
// height), the size shadestep::render gives its framebuffer - and read it back (colour and 24-bit
// depth, rows bottom-up). Errors: no context, shader compile/link log, more than 8 lights,
// an option OpenGL has no counterpart for.
Result<Framebuffer> gl_render(const Scene& scene, GlMethod method);

// The same into an existing context, which must be of the window's size (see above)
// (lets a test suite reuse one context and llvmpipe's compiled shader variants). All state the
// draw depends on is set explicitly, so earlier draws in the context do not leak into this one.
Result<Framebuffer> gl_render(HeadlessContext& context, const Scene& scene, GlMethod method);

// Diagnostics and experiments: the same draw with other shader texts (loaded like the deck's,
// readShader() applied), e.g. a fragment shader that paints where dot(halfv, normv) < 0.
// `flat` selects glShadeModel(GL_FLAT) (it affects only the built-in colour varyings).
Result<Framebuffer> gl_render_with_shaders(HeadlessContext& context, const Scene& scene, std::string_view vertex_text,
                                           std::string_view fragment_text, bool flat = false);

// glRenderMode(GL_FEEDBACK) with GL_3D: the window coordinates (x_w, y_w, z_w, as floats) OpenGL
// computes for every triangle after transform, clipping and the viewport mapping - the positions
// llvmpipe then snaps to 1/256 pixel. One entry per triangle that survives clipping, in drawing
// order (a clipped triangle comes back with its clipped corners).
struct FeedbackPolygon {
    std::vector<glm::vec3> window;
};
Result<std::vector<FeedbackPolygon>> gl_feedback(HeadlessContext& context, const Scene& scene);

// The deck's readShader(): the file's lines, each followed by "\r\n" (Java's
// BufferedReader.readLine splits at "\n", "\r" or "\r\n" and drops the terminator).
std::string read_shader_like_the_deck(std::string_view file_text);

// The embedded shader files, by file name ("phong_vertex_shader.txt", ...); empty if unknown.
std::string_view embedded_shader(std::string_view file_name);

}  // namespace shadestep::gl
