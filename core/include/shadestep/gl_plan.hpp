// How OpenGL draws a scene the way the core shades it, as data: which GL method stands for the
// scene's shading options, which pipeline (fixed function, the deck's GLSL, unlit lines), which
// shade model and provoking vertex, which lighting-model parameters, which shader variant and
// which lights the program reads. The OpenGL references read these rules from here and only
// turn them into GL calls: app/gl (Mesa's fixed function and the deck's GLSL 1.20 files) and
// app/web (WebGL2: the same shaders in GLSL ES 3.00 and a per-vertex emulation of the fixed
// function). GL-free: no GL header, only the scene's values.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/lighting.hpp"
#include "shadestep/scene.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace shadestep {

enum class GlMethod {
    gl_flat,          // fixed function, glShadeModel(GL_FLAT): the provoking vertex's colour
    gl_smooth,        // fixed function, glShadeModel(GL_SMOOTH): Gouraud
    gl_phong,         // the deck's GLSL Phong shaders exactly as written (pow of a negative dot)
    gl_phong_clamped, // the same with pow(max(dot(halfv, normv), 0.0), ...) in the fragment shader
    gl_vertex_color,  // the deck's last shader pair: colour = object-space position
    gl_wireframe,     // each polygon's outline as a GL_LINE_LOOP, unlit black (the deck's figure (a))
};

enum class GlPipeline {
    fixed_function,  // glLight*, glMaterial*, glShadeModel (WebGL2 has none: emulated by a shader)
    deck_glsl,       // one of the deck's shader pairs (app/gl/shaders)
    unlit_lines,     // the polygons' outlines, lighting off
};
enum class GlShadeModel { flat, smooth };          // glShadeModel
enum class GlProvokingVertex { last, first };      // glProvokingVertex (GL's default: last)
enum class GlVertexShader { none, phong, phong_modelview, vertex_color };
enum class GlFragmentShader { none, phong, phong_clamped, vertex_color };
enum class GlLightsRead {
    none,    // the vertex_color shader, the wireframe
    light0,  // the deck's Phong shader: gl_LightSource[0] and gl_FrontMaterial only
    all,     // fixed function: every enabled GL_LIGHTi, the light model, the material
};

// One row of the GL method table.
struct GlMethodRow {
    GlMethod method;
    const char* name;  // "gl-flat": the CLI's --method, the reference's label
    GlPipeline pipeline;
    GlShadeModel shade_model;
    GlFragmentShader fragment;      // none unless deck_glsl
    GlLightsRead lights_read;
    std::optional<Method> core_method;  // the core's method it computes (none: the wireframe)
    std::optional<LightingForm> lighting;  // the core's lighting form it computes (none: any, unlit)
    const char* other_lighting;         // why the core's method under another lighting form has no twin (or null)
    std::string_view what;              // one line: what it draws
};

// Every GL method, in the enum's order.
std::span<const GlMethodRow> gl_methods();
const GlMethodRow& gl_method_row(GlMethod method);
const char* to_string(GlMethod method);  // the row's name
std::optional<GlMethod> parse_gl_method(std::string_view name);  // exactly the table's names

// What each shader variant computes, and the deck's file it is (the desktop's GLSL 1.20 text,
// app/gl/shaders/<file>; the page's GLSL ES 3.00 port sits beside it in app/gl/shaders/glsl_es300.hpp).
struct GlShaderRow {
    std::string_view file;  // "phong_vertex_shader.txt"
    std::string_view what;
};
GlShaderRow gl_shader(GlVertexShader shader);    // shader != none
GlShaderRow gl_shader(GlFragmentShader shader);  // shader != none

// The OpenGL state and program for drawing one scene with one GL method.
struct GlPlan {
    GlMethod method = GlMethod::gl_smooth;
    GlPipeline pipeline = GlPipeline::fixed_function;
    GlShadeModel shade_model = GlShadeModel::smooth;
    // The provoking vertex where it matters (GL_FLAT): first only for glProvokingVertex(
    // GL_FIRST_VERTEX_CONVENTION) under flat shading, else last (WebGL2's only one).
    GlProvokingVertex provoking = GlProvokingVertex::last;
    bool lighting = true;      // glEnable(GL_LIGHTING) (off for the unlit lines)
    bool local_viewer = false; // GL_LIGHT_MODEL_LOCAL_VIEWER (the deck's shader is local whatever this says)
    bool normalize = false;    // glEnable(GL_NORMALIZE)
    NormalTransform normals = NormalTransform::normal_matrix;  // the matrix the vertex stage applies to glNormal
    GlVertexShader vertex_shader = GlVertexShader::none;
    GlFragmentShader fragment_shader = GlFragmentShader::none;
    GlLightsRead lights_read = GlLightsRead::all;
    std::size_t lights = 0;    // GL_LIGHT0 .. GL_LIGHT(lights - 1) enabled, the scene's lights in order
};

constexpr std::size_t kGlMaxLights = 8;  // GL_MAX_LIGHTS (Mesa, and the page's emulation)

// The GL method that computes what the core computes for the scene's shading options, or why
// there is none (Phong with the fixed-function equation, centroid flat shading, screen-linear
// interpolation under a perspective camera, scanline fill of polygons, Phong's R·V specular,
// normals by the modelview without a shader).
Result<GlMethod> gl_method_for(const Scene& scene);

// Who supplies the program: the method's own (the table's shaders), or the caller (a
// diagnostic's shader texts, which may do what fixed function cannot).
enum class GlProgramSource { method, caller };

// How OpenGL draws `scene` with `method`, or why it cannot (more than 8 lights, centroid flat
// shading, the deck's shader with no light to read, modelview normals under fixed function).
Result<GlPlan> gl_plan(const Scene& scene, GlMethod method, GlProgramSource program = GlProgramSource::method);

}  // namespace shadestep
