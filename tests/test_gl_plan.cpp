// The GL method table and its rules (core/gl_plan.hpp): for every shading method and lighting
// form, which GL method draws it (or why none) and how (pipeline, shade model, provoking vertex,
// shaders, lights read). The expectations are written out here, not read from the table.
#include "shadestep/gl_plan.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shadestep {
namespace {

struct Expected {
    Method method;
    LightingForm lighting;
    std::optional<GlMethod> gl;  // none: refused, with `reason` in the message
    const char* reason;
    GlPipeline pipeline;
    GlShadeModel shade_model;
    GlVertexShader vertex;
    GlFragmentShader fragment;
    GlLightsRead lights_read;
};

constexpr auto FF = GlPipeline::fixed_function;
constexpr auto GLSL = GlPipeline::deck_glsl;
constexpr auto Flat = GlShadeModel::flat;
constexpr auto Smooth = GlShadeModel::smooth;
constexpr auto NoVs = GlVertexShader::none;
constexpr auto NoFs = GlFragmentShader::none;
constexpr auto All = GlLightsRead::all;
constexpr auto L0 = GlLightsRead::light0;
constexpr auto NoLights = GlLightsRead::none;

const Expected kCases[] = {
    {Method::flat, LightingForm::fixed_function, GlMethod::gl_flat, "", FF, Flat, NoVs, NoFs, All},
    {Method::flat, LightingForm::deck_shader, std::nullopt, "GL_FLAT uses fixed function", FF, Flat, NoVs, NoFs, All},
    {Method::flat, LightingForm::deck_shader_clamped, std::nullopt, "GL_FLAT uses fixed function", FF, Flat, NoVs, NoFs, All},
    {Method::flat, LightingForm::phong_reflection, std::nullopt, "R·V specular", FF, Flat, NoVs, NoFs, All},
    {Method::gouraud, LightingForm::fixed_function, GlMethod::gl_smooth, "", FF, Smooth, NoVs, NoFs, All},
    {Method::gouraud, LightingForm::deck_shader, std::nullopt, "GL_SMOOTH uses fixed function", FF, Smooth, NoVs, NoFs, All},
    {Method::gouraud, LightingForm::deck_shader_clamped, std::nullopt, "GL_SMOOTH uses fixed function", FF, Smooth, NoVs,
     NoFs, All},
    {Method::gouraud, LightingForm::phong_reflection, std::nullopt, "R·V specular", FF, Smooth, NoVs, NoFs, All},
    {Method::phong, LightingForm::fixed_function, std::nullopt, "fixed-function equation", FF, Smooth, NoVs, NoFs, All},
    {Method::phong, LightingForm::deck_shader, GlMethod::gl_phong, "", GLSL, Smooth, GlVertexShader::phong,
     GlFragmentShader::phong, L0},
    {Method::phong, LightingForm::deck_shader_clamped, GlMethod::gl_phong_clamped, "", GLSL, Smooth, GlVertexShader::phong,
     GlFragmentShader::phong_clamped, L0},
    {Method::phong, LightingForm::phong_reflection, std::nullopt, "R·V specular", FF, Smooth, NoVs, NoFs, All},
    // The colour method is unlit: every lighting form draws the same.
    {Method::color, LightingForm::fixed_function, GlMethod::gl_vertex_color, "", GLSL, Smooth, GlVertexShader::vertex_color,
     GlFragmentShader::vertex_color, NoLights},
    {Method::color, LightingForm::deck_shader, GlMethod::gl_vertex_color, "", GLSL, Smooth, GlVertexShader::vertex_color,
     GlFragmentShader::vertex_color, NoLights},
    {Method::color, LightingForm::deck_shader_clamped, GlMethod::gl_vertex_color, "", GLSL, Smooth,
     GlVertexShader::vertex_color, GlFragmentShader::vertex_color, NoLights},
    {Method::color, LightingForm::phong_reflection, GlMethod::gl_vertex_color, "", GLSL, Smooth,
     GlVertexShader::vertex_color, GlFragmentShader::vertex_color, NoLights},
};

Scene scene_for(Method method, LightingForm lighting) {
    Scene s = deck_triangle_scene(method);
    s.shading.lighting = lighting;
    return s;
}

TEST(GlPlan, EveryMethodAndLightingForm) {
    ASSERT_EQ(std::size(kCases), 16u);  // 4 methods x 4 lighting forms
    for (const Expected& e : kCases) {
        const std::string name = std::string(to_string(e.method)) + " x " + to_string(e.lighting);
        Scene s = scene_for(e.method, e.lighting);
        s.light_model.local_viewer = true;
        s.normalize = true;
        const Result<GlMethod> m = gl_method_for(s);
        if (!e.gl) {
            ASSERT_FALSE(m.ok()) << name;
            EXPECT_NE(m.error().reason.find(e.reason), std::string::npos) << name << ": " << m.error().reason;
            continue;
        }
        ASSERT_TRUE(m.ok()) << name << ": " << m.error().reason;
        EXPECT_EQ(*m, *e.gl) << name;
        const Result<GlPlan> plan = gl_plan(s, *m);
        ASSERT_TRUE(plan.ok()) << name << ": " << plan.error().reason;
        EXPECT_EQ(plan->method, *e.gl) << name;
        EXPECT_EQ(plan->pipeline, e.pipeline) << name;
        EXPECT_EQ(plan->shade_model, e.shade_model) << name;
        EXPECT_EQ(plan->provoking, GlProvokingVertex::last) << name;
        EXPECT_EQ(plan->vertex_shader, e.vertex) << name;
        EXPECT_EQ(plan->fragment_shader, e.fragment) << name;
        EXPECT_EQ(plan->lights_read, e.lights_read) << name;
        EXPECT_TRUE(plan->lighting) << name;
        EXPECT_TRUE(plan->local_viewer) << name;
        EXPECT_TRUE(plan->normalize) << name;
        EXPECT_EQ(plan->lights, s.lights.size()) << name;
        // The core's method it stands for is the table's.
        EXPECT_EQ(gl_method_row(*m).core_method, e.method) << name;
    }
}

TEST(GlPlan, ProvokingVertexOnlyUnderFlatShading) {
    Scene s = scene_for(Method::flat, LightingForm::fixed_function);
    s.shading.flat_vertex = FlatVertex::first;
    EXPECT_EQ(gl_plan(s, GlMethod::gl_flat)->provoking, GlProvokingVertex::first);
    EXPECT_EQ(gl_plan(s, GlMethod::gl_smooth)->provoking, GlProvokingVertex::last);
    EXPECT_EQ(gl_plan(s, GlMethod::gl_phong)->provoking, GlProvokingVertex::last);
    s.shading.flat_vertex = FlatVertex::centroid;
    const Result<GlMethod> m = gl_method_for(s);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().reason.find("centroid"), std::string::npos);
    const Result<GlPlan> p = gl_plan(s, GlMethod::gl_flat);
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error().reason, "gl-flat: flat shading at the centroid has no OpenGL counterpart");
}

TEST(GlPlan, ModelviewNormalsNeedTheDecksShader) {
    Scene s = scene_for(Method::phong, LightingForm::deck_shader);
    s.normal_transform = NormalTransform::modelview;
    ASSERT_EQ(gl_method_for(s).value(), GlMethod::gl_phong);
    EXPECT_EQ(gl_plan(s, GlMethod::gl_phong)->vertex_shader, GlVertexShader::phong_modelview);
    EXPECT_EQ(gl_plan(s, GlMethod::gl_phong_clamped)->fragment_shader, GlFragmentShader::phong_clamped);
    EXPECT_EQ(gl_plan(s, GlMethod::gl_vertex_color)->vertex_shader, GlVertexShader::vertex_color);
    s.shading.method = Method::gouraud;
    s.shading.lighting = LightingForm::fixed_function;
    const Result<GlMethod> m = gl_method_for(s);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().reason.find("no fixed-function counterpart"), std::string::npos) << m.error().reason;
    const Result<GlPlan> p = gl_plan(s, GlMethod::gl_smooth);
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error().reason.find("gl-smooth: fixed-function lighting"), std::string::npos) << p.error().reason;
    // A caller's own shaders may transform normals as they like.
    const Result<GlPlan> own = gl_plan(s, GlMethod::gl_smooth, GlProgramSource::caller);
    ASSERT_TRUE(own.ok()) << own.error().reason;
    EXPECT_EQ(own->vertex_shader, GlVertexShader::none);
    EXPECT_EQ(own->normals, NormalTransform::modelview);
}

TEST(GlPlan, LightsTheProgramCanRead) {
    Scene s = scene_for(Method::phong, LightingForm::deck_shader);
    s.lights.clear();
    const Result<GlPlan> none = gl_plan(s, GlMethod::gl_phong);
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(none.error().reason, "the deck's shader reads gl_LightSource[0]; the scene has no light");
    EXPECT_TRUE(gl_plan(s, GlMethod::gl_smooth).ok());        // ambient and emission only
    EXPECT_TRUE(gl_plan(s, GlMethod::gl_vertex_color).ok());  // unlit
    s.lights.assign(9, Light{});
    const Result<GlPlan> nine = gl_plan(s, GlMethod::gl_smooth);
    ASSERT_FALSE(nine.ok());
    EXPECT_EQ(nine.error().reason, "the scene has 9 lights; OpenGL has 8");
    s.lights.resize(kGlMaxLights);
    EXPECT_EQ(gl_plan(s, GlMethod::gl_smooth)->lights, 8u);
}

TEST(GlPlan, WireframeIsUnlitLines) {
    const Result<GlPlan> p = gl_plan(scene_for(Method::gouraud, LightingForm::fixed_function), GlMethod::gl_wireframe);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p->pipeline, GlPipeline::unlit_lines);
    EXPECT_FALSE(p->lighting);
    EXPECT_EQ(p->vertex_shader, GlVertexShader::none);
    EXPECT_FALSE(gl_method_row(GlMethod::gl_wireframe).core_method.has_value());
}

TEST(GlPlan, TableRowsAreCompleteAndNamesParse) {
    const char* const names[] = {"gl-flat", "gl-smooth", "gl-phong", "gl-phong-clamped", "gl-vertex-color", "gl-wireframe"};
    ASSERT_EQ(gl_methods().size(), std::size(names));
    for (std::size_t i = 0; i < gl_methods().size(); ++i) {
        const GlMethodRow& row = gl_methods()[i];
        EXPECT_EQ(std::size_t(row.method), i);
        EXPECT_STREQ(row.name, names[i]);
        EXPECT_EQ(parse_gl_method(row.name), row.method);
        EXPECT_FALSE(row.what.empty()) << row.name;
        EXPECT_EQ(row.lighting.has_value(), row.other_lighting != nullptr) << row.name;
        EXPECT_EQ(row.pipeline == GlPipeline::deck_glsl, row.fragment != GlFragmentShader::none) << row.name;
        if (row.fragment != GlFragmentShader::none) {
            EXPECT_FALSE(gl_shader(row.fragment).file.empty()) << row.name;
            EXPECT_FALSE(gl_shader(row.fragment).what.empty()) << row.name;
        }
    }
    for (GlVertexShader v : {GlVertexShader::phong, GlVertexShader::phong_modelview, GlVertexShader::vertex_color})
        EXPECT_TRUE(gl_shader(v).file.ends_with("_shader.txt") || gl_shader(v).file.ends_with("_modelview.txt"));
    EXPECT_FALSE(parse_gl_method("flat").has_value());
    EXPECT_FALSE(parse_gl_method("gl-Flat").has_value());
    EXPECT_FALSE(parse_gl_method("").has_value());
}

TEST(GlPlan, NoOpenGLCounterpartForTheDecksLiteralFormulas) {
    Scene s = scene_for(Method::gouraud, LightingForm::fixed_function);
    s.camera.perspective = true;
    s.shading.interpolation = Interpolation::screen_linear;
    ASSERT_FALSE(gl_method_for(s).ok());
    EXPECT_NE(gl_method_for(s).error().reason.find("screen-linear"), std::string::npos);
    s.camera.perspective = false;
    EXPECT_EQ(gl_method_for(s).value(), GlMethod::gl_smooth);  // under glOrtho the two agree
}

// A vertex moved on the stage (Scene::window_overrides) is a window point OpenGL is not given:
// no reference, said so, rather than an OpenGL tile of the unmoved scene beside the moved one.
TEST(GlPlan, AMovedVertexHasNoOpenGLCounterpartYet) {
    Scene s = scene_for(Method::gouraud, LightingForm::fixed_function);
    ASSERT_TRUE(gl_method_for(s).ok());
    s.window_overrides.push_back(WindowOverride{0, 6.4f, 0.72f});
    ASSERT_FALSE(gl_method_for(s).ok());
    EXPECT_NE(gl_method_for(s).error().reason.find("a vertex moved on the stage"), std::string::npos) << gl_method_for(s).error().reason;
}

}  // namespace
}  // namespace shadestep
