// What OpenGL (Mesa 22.3.6 llvmpipe through OSMesa) computes, checked without the core: these
// prove the harness (context, state setting, read-back) and pin the facts the core relies on.
#include "oracle_support.hpp"

#include "shadestep/gl/gl_render.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace shadestep {
namespace {

using gl::GlMethod;
using oracle::flat_scene;
using oracle::gl_draw;
using oracle::make_mesh;

Framebuffer draw_or_fail(const Scene& s, GlMethod m) {
    auto r = gl_draw(s, m);
    if (!r) {
        ADD_FAILURE() << r.error().message();
        return Framebuffer(s.viewport.width, s.viewport.height, Rgba8{});
    }
    return std::move(*r);
}

// A quad over the whole 4x4 viewport of flat_scene(4, 4, -1, 1, -1, 1) at eye-space z, one normal.
Scene full_quad(glm::vec3 normal, float z = 0.0f) {
    Scene s = flat_scene(4, 4, -1, 1, -1, 1);
    s.mesh = make_mesh({{{{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}}, {normal}}});
    return s;
}

TEST(GlFacts, ContextIsLlvmpipeCompatibilityProfile) {
    const std::string d = oracle::context(4, 4).description();
    EXPECT_NE(d.find("llvmpipe"), std::string::npos) << d;
    EXPECT_NE(d.find("Compatibility Profile"), std::string::npos) << d;
    EXPECT_TRUE(gl::linear_rasterizer_disabled()) << "LP_PERF must contain no_rast_linear";
}

TEST(GlFacts, DefaultStateNormalFacingTheDefaultLightGives214) {
    Scene s = full_quad({0, 0, 1});
    s.lights = {Light{}};  // LIGHT0's defaults: (0,0,1,0), diffuse = specular = white
    const Framebuffer fb = draw_or_fail(s, GlMethod::gl_smooth);
    // 0.2*0.2 (global ambient) + 0.8 (diffuse) = 0.84 -> round(214.2) = 214; alpha = diffuse alpha 1.
    EXPECT_EQ(fb.at(1, 1), (Rgba8{214, 214, 214, 255}));
    EXPECT_EQ(fb.at(3, 3), (Rgba8{214, 214, 214, 255}));
    const Framebuffer flat = draw_or_fail(s, GlMethod::gl_flat);
    EXPECT_EQ(flat.at(2, 2), (Rgba8{214, 214, 214, 255}));
}

TEST(GlFacts, OwnContextPerCallGivesTheSameImage) {
    Scene s = full_quad({0, 0, 1});
    s.lights = {Light{}};
    auto own = gl::gl_render(s, GlMethod::gl_smooth);  // creates and destroys its own context
    ASSERT_TRUE(own.ok()) << own.error().message();
    EXPECT_EQ(own->color, draw_or_fail(s, GlMethod::gl_smooth).color);
    EXPECT_EQ(own->at(0, 0), (Rgba8{214, 214, 214, 255}));
}

TEST(GlFacts, NormalAwayFromTheLightGives10) {
    Scene s = full_quad({0, 0, -1});
    s.lights = {Light{}};
    const Framebuffer fb = draw_or_fail(s, GlMethod::gl_smooth);
    EXPECT_EQ(fb.at(2, 1), (Rgba8{10, 10, 10, 255}));  // 0.04 -> round(10.2)
}

TEST(GlFacts, FillRuleSquareCoversPixels1To3) {
    // Window coordinates = object coordinates: glOrtho(0, 8, 0, 8) on an 8x8 viewport.
    Scene s = flat_scene(8, 8, 0, 8, 0, 8);
    s.mesh = make_mesh({{{{1.5f, 1.5f, 0}, {4.5f, 1.5f, 0}, {4.5f, 4.5f, 0}, {1.5f, 4.5f, 0}}, {{0, 0, 1}}}});
    const PixelMask covered = oracle::gl_coverage(s);
    // Left and bottom edges through pixel centres are in, right and top ones out.
    EXPECT_EQ(oracle::mask_ascii(covered),
              "........\n"
              "........\n"
              "........\n"
              "........\n"
              ".###....\n"
              ".###....\n"
              ".###....\n"
              "........\n");
}

TEST(GlFacts, ColourRoundsToNearestEven) {
    // The deck's vertex-colour shader writes gl_Vertex.x as red. Looking down -x, a quad at
    // x = c has red = c in every pixel; 255 quads side by side hold the ties (k + 0.5)/255.
    const int n = 256;
    Scene s = flat_scene(n, 1, 0, float(n), 0, 1);
    s.camera.eye = {2, 0, 0};
    s.camera.center = {0, 0, 0};
    s.camera.near_val = -10;
    s.camera.far_val = 10;
    std::vector<oracle::PolygonSpec> quads;
    std::vector<float> values;
    for (int k = 0; k < n; ++k) {
        const float c = k < 255 ? (float(k) + 0.5f) / 255.0f : 0.5f;  // the last one: 127.5/255
        values.push_back(c);
        // Screen x = -z here (side = forward x up = (-1,0,0) x (0,1,0) = (0,0,-1)).
        const float z0 = -float(k), z1 = -float(k + 1);
        quads.push_back({{{c, -1, z0}, {c, -1, z1}, {c, 2, z1}, {c, 2, z0}}, {{1, 0, 0}}});
    }
    s.mesh = make_mesh(quads);
    const Framebuffer fb = draw_or_fail(s, GlMethod::gl_vertex_color);
    for (int k = 0; k < n; ++k) {
        EXPECT_EQ(int(fb.at(k, 0).r), int(unorm8(values[std::size_t(k)]))) << "k = " << k << ", c*255 = "
                                                                           << values[std::size_t(k)] * 255.0f;
    }
    EXPECT_EQ(int(fb.at(255, 0).r), 128);  // 127.5/255 -> 128 (even)
    EXPECT_EQ(int(fb.at(2, 0).r), 2);      // 2.5/255 -> 2 (even), not 3
    EXPECT_EQ(int(fb.at(3, 0).r), 4);      // 3.5/255 -> 4
}

TEST(GlFacts, ClearColourConversion) {
    Scene s = flat_scene(2, 2, -1, 1, -1, 1);
    for (int k = 0; k < 256; ++k) {
        const float c = float(k) / 255.0f;
        s.clear_color = {c, 1.0f - c, c, 1.0f};
        const Framebuffer fb = draw_or_fail(s, GlMethod::gl_smooth);
        EXPECT_EQ(fb.at(0, 0), to_rgba8(s.clear_color)) << "k = " << k;
    }
}

TEST(GlFacts, DepthIsFloatTimes2Pow24Minus1RoundedToNearest) {
    // A quad at window depth z_w = z_ndc*0.5 + 0.5 (glDepthRange(0,1)); llvmpipe stores
    // nearbyint(float(z_w) * 16777215.0f), the product rounded in FLOAT.
    Scene s = full_quad({0, 0, 1});
    s.depth_test = true;
    s.lights = {Light{}};
    int differs_from_double = 0;
    std::uint32_t seed = 12345u;
    for (int i = 0; i < 400; ++i) {
        seed = seed * 1664525u + 1013904223u;
        const float z_ndc = float(seed >> 8) / float(1u << 24) * 1.98f - 0.99f;
        // eye-space z = -z_ndc under glOrtho(-1,1,-1,1,-1,1)
        s.mesh = make_mesh({{{{-1, -1, -z_ndc}, {1, -1, -z_ndc}, {1, 1, -z_ndc}, {-1, 1, -z_ndc}}, {{0, 0, 1}}}});
        const Framebuffer fb = draw_or_fail(s, GlMethod::gl_smooth);
        const float z_w = z_ndc * 0.5f + 0.5f;
        const auto expected = std::uint32_t(std::nearbyint(z_w * 16777215.0f));
        ASSERT_EQ(fb.depth[fb.index(1, 1)], expected) << "z_ndc = " << z_ndc;
        differs_from_double += expected != depth24(double(z_w));
    }
    // The double-precision rounding differs for a few percent of values (reported, not asserted here;
    // CoreVsGl.Depth24ConversionMatchesLlvmpipe checks the core's function).
    RecordProperty("differs_from_double_rounding", differs_from_double);
}

// A 4x4 quad whose varying n = gl_Normal is the same at every vertex, so the shader sees exact constants.
std::string constant_vertex_shader() {
    return "varying vec3 n;\nvoid main(void)\n{\n    gl_Position = ftransform();\n    n = gl_Normal;\n}\n";
}

Rgba8 shade_constant(const std::string& fragment_body, glm::vec3 n) {
    Scene s = full_quad(n);
    const std::string fs = "varying vec3 n;\nvoid main(void)\n{\n" + fragment_body + "\n}\n";
    auto r = oracle::gl_draw_with_shaders(s, constant_vertex_shader(), fs);
    if (!r) {
        ADD_FAILURE() << r.error().message();
        return {};
    }
    return r->at(1, 1);
}

TEST(GlFacts, GlslPowOfNegativeIsNaNAndMaxOfNaNIsTheOtherOperand) {
    // p != p is true only for NaN.
    const std::string body = "    float p = pow(n.x, n.y);\n"
                             "    gl_FragColor = vec4(p != p ? 1.0 : 0.0, max(0.0, p) * 0.5 + 0.25, "
                             "max(p, 0.0) * 0.5 + 0.25, 0.5 * p + 0.25);";
    for (float y : {0.0f, 1.0f, 2.0f, 100.0f}) {
        const Rgba8 c = shade_constant(body, {-0.5f, y, 0});
        EXPECT_EQ(c.r, 255) << "pow(-0.5, " << y << ") is NaN (even for integer exponents)";
        EXPECT_EQ(c.g, 64) << "max(0.0, NaN) = 0.0 in llvmpipe (NaN is not propagated)";
        EXPECT_EQ(c.b, 64) << "max(NaN, 0.0) = 0.0";
        EXPECT_EQ(c.a, 0) << "a NaN channel is written as 0";
    }
}

TEST(GlFacts, GlslPowAtZero) {
    const std::string body = "    float p = pow(n.x, n.y);\n    gl_FragColor = vec4(p * 0.5 + 0.25, 0.0, 0.0, 1.0);";
    EXPECT_EQ(shade_constant(body, {0.0f, 0.0f, 1.0f}).r, 64) << "pow(0, 0) = 0 (exp2(-inf * 0) -> 0)";
    EXPECT_EQ(shade_constant(body, {0.0f, 2.0f, 1.0f}).r, 64) << "pow(0, 2) = 0";
    EXPECT_EQ(shade_constant(body, {0.5f, 0.0f, 1.0f}).r, 191) << "pow(0.5, 0) = 1";
}

TEST(GlFacts, DeckShaderWhereHalfwayDotIsNegativeKeepsAmbientAndDiffuse) {
    // Eye at the origin looking down -z; quad at z = -1 with N = (0.3, 0, -0.954): N.V < 0 but
    // N.L = 0.3 > 0 for a light far along +x. Then N.L + N.V < 0, so dot(halfv, normv) < 0:
    // pow() is NaN, max(0.0, NaN) = 0, and the pixel is ambient + diffuse, NOT black.
    Scene s = full_quad(glm::normalize(glm::vec3(0.3f, 0.0f, -0.954f)), -1.0f);
    s.camera.near_val = -2;
    s.camera.far_val = 2;
    Light l;
    l.position = {1000, 0, -1, 1};
    l.ambient = {0.1f, 0.1f, 0.1f, 1};
    s.lights = {l};
    s.material.specular = {1, 1, 1, 1};
    s.material.shininess = 100;
    const Framebuffer deck = draw_or_fail(s, GlMethod::gl_phong);
    const Framebuffer clamped = draw_or_fail(s, GlMethod::gl_phong_clamped);
    const Rgba8 c = deck.at(1, 1);
    EXPECT_GT(int(c.r), 40) << "not black";
    EXPECT_EQ(int(c.a), 255);
    EXPECT_EQ(deck.color, clamped.color) << "the deck's shader equals the clamped one here";
    // ambient 0.2*0.1 + diffuse ~0.3*0.8 = ~0.26
    EXPECT_NEAR(int(c.r), 66, 2);
}

TEST(GlFacts, EmbeddedShadersAreTheFiles) {
    for (const char* name : {"phong_vertex_shader.txt", "phong_vertex_shader_modelview.txt", "phong_fragment_shader.txt",
                             "phong_fragment_shader_clamped.txt", "vertex_color_vertex_shader.txt",
                             "vertex_color_fragment_shader.txt"}) {
        std::ifstream in(std::string(SHADESTEP_GL_SHADER_DIR) + "/" + name, std::ios::binary);
        ASSERT_TRUE(in) << name;
        std::stringstream text;
        text << in.rdbuf();
        EXPECT_EQ(gl::embedded_shader(name), text.str()) << name;
    }
    EXPECT_TRUE(gl::embedded_shader("nope.txt").empty());
    // The clamped variant differs from the deck's in exactly one place.
    const std::string deck(gl::embedded_shader("phong_fragment_shader.txt"));
    std::string fixed = deck;
    const std::string from = "pow(dot(halfv, normv), ";
    fixed.replace(fixed.find(from), from.size(), "pow(max(dot(halfv, normv), 0.0), ");
    EXPECT_EQ(fixed, gl::embedded_shader("phong_fragment_shader_clamped.txt"));
    // The modelview variant (normal_transform "modelview") differs from the deck's vertex shader
    // in exactly one place: gl_ModelViewMatrix in place of gl_NormalMatrix.
    std::string wrong(gl::embedded_shader("phong_vertex_shader.txt"));
    const std::string normal_line = "normal = gl_NormalMatrix * gl_Normal;";
    wrong.replace(wrong.find(normal_line), normal_line.size(), "normal = (gl_ModelViewMatrix * vec4(gl_Normal, 0.0)).xyz;");
    EXPECT_EQ(wrong, gl::embedded_shader("phong_vertex_shader_modelview.txt"));
}

TEST(GlFacts, ReadShaderLikeTheDeck) {
    EXPECT_EQ(gl::read_shader_like_the_deck("a\nb\n"), "a\r\nb\r\n");
    EXPECT_EQ(gl::read_shader_like_the_deck("a\r\nb"), "a\r\nb\r\n");
    EXPECT_EQ(gl::read_shader_like_the_deck("a\rb\n\n"), "a\r\nb\r\n\r\n");
    EXPECT_EQ(gl::read_shader_like_the_deck(""), "");
}

TEST(GlFacts, MethodNames) {
    for (GlMethod m : {GlMethod::gl_flat, GlMethod::gl_smooth, GlMethod::gl_phong, GlMethod::gl_phong_clamped,
                       GlMethod::gl_vertex_color}) {
        GlMethod back{};
        ASSERT_TRUE(gl::parse_gl_method(gl::to_string(m), &back));
        EXPECT_EQ(back, m);
    }
    GlMethod out{};
    EXPECT_FALSE(gl::parse_gl_method("gl-gouraud", &out));
    EXPECT_STREQ(gl::to_string(GlMethod::gl_phong_clamped), "gl-phong-clamped");
}

TEST(GlFacts, ShaderCompileErrorsComeBackAsErrors) {
    Scene s = full_quad({0, 0, 1});
    auto r = oracle::gl_draw_with_shaders(s, constant_vertex_shader(), "void main() { gl_FragColor = oops; }\n");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message().find("compiling custom fragment shader"), std::string::npos) << r.error().message();
}

TEST(GlFacts, TooManyLightsIsAnError) {
    Scene s = full_quad({0, 0, 1});
    s.lights.assign(9, Light{});
    auto r = gl_draw(s, GlMethod::gl_smooth);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message().find("9 lights"), std::string::npos) << r.error().message();
}

TEST(GlFacts, ProvokingVertexIsTheLastCorner) {
    // One triangle, three different normals; flat shading takes the last corner's.
    Scene s = flat_scene(8, 8, 0, 8, 0, 8);
    s.lights = {Light{}};
    s.mesh = make_mesh({{{{0, 0, 0}, {8, 0, 0}, {0, 8, 0}}, {{0, 0, -1}, {0, 0, -1}, {0, 0, 1}}}});
    EXPECT_EQ(draw_or_fail(s, GlMethod::gl_flat).at(1, 1), (Rgba8{214, 214, 214, 255}));
    s.shading.flat_vertex = FlatVertex::first;
    EXPECT_EQ(draw_or_fail(s, GlMethod::gl_flat).at(1, 1), (Rgba8{10, 10, 10, 255}));
}

}  // namespace
}  // namespace shadestep
