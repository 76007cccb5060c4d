#include "shadestep/gl_plan.hpp"

#include <array>
#include <string>

namespace shadestep {
namespace {

const char* const kFlatDeckShader = "flat shading with the deck's shader equation: OpenGL's GL_FLAT uses fixed function";
const char* const kGouraudDeckShader = "Gouraud with the deck's shader equation: OpenGL's GL_SMOOTH uses fixed function";
const char* const kPhongFixedFunction =
    "Phong shading with the fixed-function equation has no OpenGL counterpart (use the deck's shader forms)";

const std::array<GlMethodRow, 6> kGlMethods{{
    {GlMethod::gl_flat, "gl-flat", GlPipeline::fixed_function, GlShadeModel::flat, GlFragmentShader::none,
     GlLightsRead::all, Method::flat, LightingForm::fixed_function, kFlatDeckShader,
     "fixed function, glShadeModel(GL_FLAT): each triangle in its provoking vertex's colour"},
    {GlMethod::gl_smooth, "gl-smooth", GlPipeline::fixed_function, GlShadeModel::smooth, GlFragmentShader::none,
     GlLightsRead::all, Method::gouraud, LightingForm::fixed_function, kGouraudDeckShader,
     "fixed function, glShadeModel(GL_SMOOTH): lit per vertex, the colour interpolated (Gouraud)"},
    {GlMethod::gl_phong, "gl-phong", GlPipeline::deck_glsl, GlShadeModel::smooth, GlFragmentShader::phong,
     GlLightsRead::light0, Method::phong, LightingForm::deck_shader, kPhongFixedFunction,
     "the deck's Phong shaders as written: N interpolated, lit per fragment, pow of a negative dot"},
    {GlMethod::gl_phong_clamped, "gl-phong-clamped", GlPipeline::deck_glsl, GlShadeModel::smooth,
     GlFragmentShader::phong_clamped, GlLightsRead::light0, Method::phong, LightingForm::deck_shader_clamped,
     kPhongFixedFunction, "the deck's Phong shaders with the dot clamped at 0 before pow"},
    {GlMethod::gl_vertex_color, "gl-vertex-color", GlPipeline::deck_glsl, GlShadeModel::smooth,
     GlFragmentShader::vertex_color, GlLightsRead::none, Method::color, std::nullopt, nullptr,
     "the deck's vertex_color shaders: the object position interpolated as a colour"},
    {GlMethod::gl_wireframe, "gl-wireframe", GlPipeline::unlit_lines, GlShadeModel::smooth, GlFragmentShader::none,
     GlLightsRead::none, std::nullopt, std::nullopt, nullptr,
     "each polygon's outline as a GL_LINE_LOOP, unlit black (the deck's figure (a))"},
}};

}  // namespace

std::span<const GlMethodRow> gl_methods() { return kGlMethods; }

const GlMethodRow& gl_method_row(GlMethod method) { return kGlMethods[std::size_t(method)]; }

const char* to_string(GlMethod method) { return gl_method_row(method).name; }

std::optional<GlMethod> parse_gl_method(std::string_view name) {
    for (const GlMethodRow& row : kGlMethods)
        if (name == row.name) return row.method;
    return std::nullopt;
}

GlShaderRow gl_shader(GlVertexShader shader) {
    switch (shader) {
        case GlVertexShader::phong:
            return {"phong_vertex_shader.txt", "normal = the normal matrix times N, position = the modelview times the vertex"};
        case GlVertexShader::phong_modelview:
            return {"phong_vertex_shader_modelview.txt",
                    "the Phong vertex shader with the modelview's 3x3 in place of the normal matrix (the mistake)"};
        case GlVertexShader::vertex_color:
            return {"vertex_color_vertex_shader.txt", "vertex_color = the object-space position"};
        case GlVertexShader::none: break;
    }
    return {};
}

GlShaderRow gl_shader(GlFragmentShader shader) {
    switch (shader) {
        case GlFragmentShader::phong:
            return {"phong_fragment_shader.txt",
                    "light 0, local viewer: ka Ia + max(N.L, 0) kd Id + max(pow(N.H, ns), 0) ks Is (NaN where N.H < 0)"};
        case GlFragmentShader::phong_clamped:
            return {"phong_fragment_shader_clamped.txt", "the same with pow(max(N.H, 0), ns)"};
        case GlFragmentShader::vertex_color:
            return {"vertex_color_fragment_shader.txt", "colour = (vertex_color, 1)"};
        case GlFragmentShader::none: break;
    }
    return {};
}

Result<GlMethod> gl_method_for(const Scene& scene) {
    const ShadingOptions& s = scene.shading;
    if (s.interpolation == Interpolation::screen_linear && scene.camera.perspective)
        return reason_only("screen-linear interpolation under a perspective camera has no OpenGL counterpart "
                           "(OpenGL interpolates perspective-correctly)");
    if (s.polygon_fill == PolygonFill::scanline) {
        for (const Polygon& p : scene.mesh.polygons)
            if (p.count > 3)
                return reason_only("scanline fill of polygons with more than 3 corners has no OpenGL counterpart "
                                   "(OpenGL draws polygons as triangle fans)");
    }
    if (s.lighting == LightingForm::phong_reflection && s.method != Method::color)
        return reason_only("Phong's original R·V specular (lighting \"phong-reflection\") has no OpenGL counterpart "
                           "(OpenGL 2.1's lighting equation uses the half vector H, N·H)");
    // A vertex moved on the stage is a window point; OpenGL draws the file's object-space vertices.
    if (!scene.window_overrides.empty())
        return reason_only("a vertex moved on the stage has no OpenGL counterpart yet (OpenGL draws the scene file's "
                           "vertices; 0 brings the lesson's geometry back)");
    if (s.method == Method::flat && s.flat_vertex == FlatVertex::centroid)
        return reason_only("flat shading at the centroid has no OpenGL counterpart (OpenGL uses the provoking vertex)");
    const char* other_lighting = "the shading method has no OpenGL counterpart";
    for (const GlMethodRow& row : kGlMethods) {
        if (row.core_method != s.method) continue;
        if (row.lighting && *row.lighting != s.lighting) {
            other_lighting = row.other_lighting;
            continue;
        }
        if (row.pipeline == GlPipeline::fixed_function && scene.normal_transform == NormalTransform::modelview)
            return reason_only("normals transformed by the modelview (normal_transform \"modelview\") have no "
                               "fixed-function counterpart (OpenGL always applies the normal matrix); only the deck's "
                               "Phong shader, with gl_ModelViewMatrix in place of gl_NormalMatrix, draws it");
        return row.method;
    }
    return reason_only(other_lighting);
}

Result<GlPlan> gl_plan(const Scene& scene, GlMethod method, GlProgramSource program) {
    const GlMethodRow& row = gl_method_row(method);
    if (scene.lights.size() > kGlMaxLights)
        return reason_only("the scene has " + std::to_string(scene.lights.size()) + " lights; OpenGL has " +
                           std::to_string(kGlMaxLights));
    if (row.shade_model == GlShadeModel::flat && scene.shading.flat_vertex == FlatVertex::centroid)
        return reason_only(std::string(row.name) + ": flat shading at the centroid has no OpenGL counterpart");
    const bool own_program = program == GlProgramSource::method;
    if (own_program && row.pipeline == GlPipeline::fixed_function &&
        scene.normal_transform == NormalTransform::modelview)
        return reason_only(std::string(row.name) + ": fixed-function lighting always transforms normals by the "
                           "normal matrix; normal_transform \"modelview\" needs a shader (gl-phong)");
    if (own_program && row.lights_read == GlLightsRead::light0 && scene.lights.empty())
        return reason_only("the deck's shader reads gl_LightSource[0]; the scene has no light");
    GlPlan plan;
    plan.method = method;
    plan.pipeline = row.pipeline;
    plan.shade_model = row.shade_model;
    plan.provoking = row.shade_model == GlShadeModel::flat && scene.shading.flat_vertex == FlatVertex::first
                         ? GlProvokingVertex::first
                         : GlProvokingVertex::last;
    plan.lighting = row.pipeline != GlPipeline::unlit_lines;
    plan.local_viewer = scene.light_model.local_viewer;
    plan.normalize = scene.normalize;
    plan.normals = scene.normal_transform;
    if (own_program && row.pipeline == GlPipeline::deck_glsl) {
        if (row.fragment == GlFragmentShader::vertex_color) plan.vertex_shader = GlVertexShader::vertex_color;
        else if (scene.normal_transform == NormalTransform::modelview) plan.vertex_shader = GlVertexShader::phong_modelview;
        else plan.vertex_shader = GlVertexShader::phong;
        plan.fragment_shader = row.fragment;
    }
    plan.lights_read = row.lights_read;
    plan.lights = scene.lights.size();
    return plan;
}

}  // namespace shadestep
