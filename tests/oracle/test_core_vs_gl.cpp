// The core rasterizer (shadestep::render) against OpenGL (gl_render) on the deck's Gaussian and on
// seeded random scenes. Targets (the issue's):
//   fixed-function flat & smooth, vertex colour: >= 99.9% of compared pixels exactly equal, none off
//     by more than 1/255, coverage mismatches <= 0.01% of covered pixels;
//   GLSL Phong (deck and clamped): >= 99.5% exactly equal, none off by more than 2/255 outside the
//     region where the deck's pow() gets a negative dot(halfv, normv); that region must match too.
// A failing case writes core, GL and diff PNGs into the build folder and names the seed.
#include "oracle_support.hpp"
#include "random_scene.hpp"

#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <stdexcept>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace shadestep {
namespace {

using gl::GlMethod;

struct MethodCase {
    const char* name;
    Method method;
    LightingForm form;
    GlMethod gl;
    int tolerance;       // largest allowed channel difference (1/255)
    double min_equal;    // fraction of compared pixels exactly equal
    bool phong;
};

constexpr MethodCase kFlat{"flat", Method::flat, LightingForm::fixed_function, GlMethod::gl_flat, 1, 0.999, false};
constexpr MethodCase kSmooth{"smooth", Method::gouraud, LightingForm::fixed_function, GlMethod::gl_smooth, 1, 0.999, false};
constexpr MethodCase kPhong{"phong", Method::phong, LightingForm::deck_shader, GlMethod::gl_phong, 2, 0.995, true};
constexpr MethodCase kPhongClamped{"phong-clamped", Method::phong, LightingForm::deck_shader_clamped,
                                   GlMethod::gl_phong_clamped, 2, 0.995, true};
constexpr MethodCase kColor{"vertex-color", Method::color, LightingForm::fixed_function, GlMethod::gl_vertex_color, 1,
                            0.999, false};
constexpr double kMaxCoverageMismatch = 0.0001;  // 0.01% of covered pixels

// The deck's fragment shader with one change: paint where dot(halfv, normv) < 0 (the region where
// the deck's pow() has a negative base). Same vertex shader, same state, same depth test.
std::string negative_dot_fragment_shader() {
    std::string fs(gl::embedded_shader("phong_fragment_shader.txt"));
    const std::string from = "gl_FragColor = ambient + diffuse + specular;";
    fs.replace(fs.find(from), from.size(),
               "gl_FragColor = dot(halfv, normv) < 0.0 ? vec4(1.0, 1.0, 1.0, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);");
    return fs;
}

PixelMask negative_dot_region(const Scene& scene, const PixelMask& gl_cov) {
    const char* vertex_shader = scene.normal_transform == NormalTransform::modelview ? "phong_vertex_shader_modelview.txt"
                                                                                       : "phong_vertex_shader.txt";
    auto image = oracle::gl_draw_with_shaders(scene, std::string(gl::embedded_shader(vertex_shader)),
                                              negative_dot_fragment_shader());
    if (!image) throw std::runtime_error(image.error().message());
    PixelMask region(gl_cov.width, gl_cov.height);
    for (std::size_t i = 0; i < region.bits.size(); ++i)
        region.bits[i] = (gl_cov.bits[i] && image->color[i].r == 255) ? 1 : 0;
    return region;
}

PixelMask complement(const PixelMask& m) {
    PixelMask out = m;
    for (auto& b : out.bits) b = b ? 0 : 1;
    return out;
}

// Pixels black-and-transparent in the core but not in GL inside `region`: the signature of a
// NaN propagated through max(0.0, NaN) (llvmpipe returns 0.0 there).
std::size_t core_nan_black(const Framebuffer& core, const Framebuffer& gl, const PixelMask& region) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < region.bits.size(); ++i)
        if (region.bits[i] && core.color[i] == Rgba8{0, 0, 0, 0} && !(gl.color[i] == Rgba8{0, 0, 0, 0})) ++n;
    return n;
}

// One method on one scene.
struct Outcome {
    CompareStats all;          // every pixel
    CompareStats inside;       // Phong: the negative-dot region
    CompareStats outside;      // Phong: the rest
    std::size_t nan_black = 0; // Phong: core black where GL is not (inside the region)
    bool hard_fail = false;    // a limit that holds per scene was broken
    std::string problems;
    std::size_t depth_compared = 0, depth_equal = 0;
};

Outcome compare_method(const Scene& base, const MethodCase& mc, const PixelMask& core_cov, const PixelMask& gl_cov,
                       const std::string& tag, bool write_images) {
    const Scene scene = oracle::with_shading(base, mc.method, mc.form);
    Outcome out;
    const Framebuffer core = render(scene);
    auto gl_image = oracle::gl_draw(scene, mc.gl);
    if (!gl_image) {
        out.hard_fail = true;
        out.problems = "gl_render failed: " + gl_image.error().message();
        return out;
    }
    const Framebuffer& gl = *gl_image;
    const Rgba8 clear = to_rgba8(scene.clear_color);
    CompareOptions opt;
    opt.coverage_a = &core_cov;
    opt.coverage_b = &gl_cov;
    out.all = compare_images(core, gl, clear, opt);
    std::ostringstream why;
    const CompareStats* judged = &out.all;
    PixelMask region, rest;
    if (mc.phong) {
        region = negative_dot_region(scene, gl_cov);
        rest = complement(region);
        CompareOptions in = opt, outside = opt;
        in.region = &region;
        outside.region = &rest;
        out.inside = compare_images(core, gl, clear, in);
        out.outside = compare_images(core, gl, clear, outside);
        out.nan_black = core_nan_black(core, gl, region);
        judged = &out.outside;
        if (out.inside.max_abs_error > mc.tolerance) {
            out.hard_fail = true;
            why << " negative-dot region: " << out.inside.pixels_over(mc.tolerance) << " of "
                << out.inside.pixels_compared << " pixels off by more than " << mc.tolerance << "/255 (max "
                << out.inside.max_abs_error << ")";
            if (out.nan_black)
                why << "; CORE BUG: " << out.nan_black
                    << " of them are black (0,0,0,0) in the core only - the core propagates NaN through "
                       "max(0.0, pow(negative, s)), llvmpipe's max(0.0, NaN) returns 0.0 "
                       "(GlFacts.GlslPowOfNegativeIsNaNAndMaxOfNaNIsTheOtherOperand)";
        }
    }
    if (judged->max_abs_error > mc.tolerance) {
        out.hard_fail = true;
        why << " " << judged->pixels_over(mc.tolerance) << " pixels off by more than " << mc.tolerance
            << "/255 (max " << judged->max_abs_error << " at " << judged->worst_x << "," << judged->worst_y
            << ": core " << int(core.at(judged->worst_x, judged->worst_y).r) << ","
            << int(core.at(judged->worst_x, judged->worst_y).g) << "," << int(core.at(judged->worst_x, judged->worst_y).b)
            << "," << int(core.at(judged->worst_x, judged->worst_y).a) << " gl "
            << int(gl.at(judged->worst_x, judged->worst_y).r) << "," << int(gl.at(judged->worst_x, judged->worst_y).g)
            << "," << int(gl.at(judged->worst_x, judged->worst_y).b) << "," << int(gl.at(judged->worst_x, judged->worst_y).a)
            << ")";
    }
    if (scene.depth_test) {
        for (std::size_t i = 0; i < core.depth.size(); ++i) {
            if (!core_cov.bits[i] || !gl_cov.bits[i]) continue;
            ++out.depth_compared;
            out.depth_equal += core.depth[i] == gl.depth[i];
        }
    }
    out.problems = why.str();
    if (out.hard_fail && write_images) out.problems += "\n    " + oracle::write_failure_images(tag, core, gl, opt);
    return out;
}

// Totals over many scenes.
struct Totals {
    std::size_t scenes = 0, failed_scenes = 0;
    std::size_t compared = 0, equal = 0, covered = 0, coverage_mismatches = 0;
    std::size_t inside = 0, inside_equal = 0, nan_black = 0;
    std::size_t depth_compared = 0, depth_equal = 0;
    int max_error = 0, max_error_outside = 0, max_error_inside = 0;
    std::array<std::size_t, 256> histogram{};
    std::string failures;

    void add(const Outcome& o, const std::string& label) {
        ++scenes;
        compared += o.all.pixels_compared;
        equal += o.all.pixels_equal;
        covered += o.all.covered_either;
        coverage_mismatches += o.all.coverage_mismatches;
        inside += o.inside.pixels_compared;
        inside_equal += o.inside.pixels_equal;
        nan_black += o.nan_black;
        depth_compared += o.depth_compared;
        depth_equal += o.depth_equal;
        max_error = std::max(max_error, o.all.max_abs_error);
        max_error_outside = std::max(max_error_outside, o.outside.max_abs_error);
        max_error_inside = std::max(max_error_inside, o.inside.max_abs_error);
        for (std::size_t e = 0; e < 256; ++e) histogram[e] += o.all.error_histogram[e];
        if (o.hard_fail) {
            ++failed_scenes;
            if (failures.size() < 6000) failures += "\n  " + label + ":" + o.problems;
        }
    }
    double equal_fraction() const { return compared ? double(equal) / double(compared) : 1.0; }
    double coverage_fraction() const { return covered ? double(coverage_mismatches) / double(covered) : 0.0; }
    std::string summary(const MethodCase& mc) const {
        char buf[640];
        std::snprintf(buf, sizeof buf,
                      "%-13s %zu scenes: %zu px compared, %.4f%% equal, max error %d/255 (off by 1: %zu, 2: %zu, >2: %zu), "
                      "coverage mismatches %zu of %zu covered (%.4f%%), depth equal %.3f%% of %zu",
                      mc.name, scenes, compared, 100.0 * equal_fraction(), max_error, histogram[1], histogram[2],
                      compared - equal - histogram[1] - histogram[2], coverage_mismatches, covered,
                      100.0 * coverage_fraction(), depth_compared ? 100.0 * double(depth_equal) / double(depth_compared) : 100.0,
                      depth_compared);
        std::string s = buf;
        if (mc.phong) {
            std::snprintf(buf, sizeof buf,
                          "\n              negative-dot region: %zu px, %.4f%% equal, max error %d/255, core-only black %zu; "
                          "outside: max error %d/255",
                          inside, inside ? 100.0 * double(inside_equal) / double(inside) : 100.0, max_error_inside,
                          nan_black, max_error_outside);
            s += buf;
        }
        return s;
    }
};

void expect_totals(const Totals& t, const MethodCase& mc, const std::string& what) {
    const std::string summary = t.summary(mc);
    std::cout << "[oracle] " << what << " " << summary << std::endl;
    ::testing::Test::RecordProperty(std::string(mc.name) + "_summary", summary);
    EXPECT_GE(t.equal_fraction(), mc.min_equal) << what << ": too few exactly equal pixels\n" << summary << t.failures;
    EXPECT_LE(t.coverage_fraction(), kMaxCoverageMismatch) << what << ": coverage differs\n" << summary << t.failures;
    EXPECT_EQ(t.failed_scenes, 0u)
        << what << ": " << t.failed_scenes << " of " << t.scenes << " scenes break a per-pixel limit" << t.failures
        << "\n  Core-side causes diagnosed so far (core files, not the oracle): (1) the deck shader's "
           "max(0.0, NaN) propagated as NaN (lighting.cpp glsl_max_nan); (2) window x/y one float ulp off "
           "llvmpipe's, which evaluates scale*ndc + translate as one fused multiply-add (camera.cpp "
           "ndc_to_window), flipping the owner of pixels on shared edges; (3) NaN from a float-overflowing "
           "pow(N.H > 1, s) with non-unit normals, which llvmpipe's exp2 does not produce; (4) perspective scenes: "
           "remaining single-pixel edge-ownership flips, vertex positions still differ in the last bit.";
}

// --- The deck's Gaussian -------------------------------------------------------------------------

NormalOption deck_normals(const MethodCase& mc) {
    // The deck's first program sets one normal per cell (flat figure); the second one per vertex.
    return mc.method == Method::flat ? NormalOption::deck_face : NormalOption::deck_vertex;
}

void run_deck(const MethodCase& mc, int size) {
    const auto start = std::chrono::steady_clock::now();
    const Scene scene = deck_gaussian_scene(size, deck_normals(mc), mc.method);
    const PixelMask core_cov = oracle::core_coverage(scene);
    const PixelMask gl_cov = oracle::gl_coverage(scene);
    const std::string tag = "deck-gaussian-" + std::to_string(size) + "-" + mc.name;
    const Outcome o = compare_method(scene, mc, core_cov, gl_cov, tag, true);
    Totals t;
    t.add(o, tag);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[oracle] " << tag << " took " << seconds << " s" << std::endl;
    expect_totals(t, mc, tag);
}

TEST(CoreVsGlDeck, Gaussian40Flat) { run_deck(kFlat, 40); }
TEST(CoreVsGlDeck, Gaussian40Smooth) { run_deck(kSmooth, 40); }
TEST(CoreVsGlDeck, Gaussian40PhongDeckShader) { run_deck(kPhong, 40); }
TEST(CoreVsGlDeck, Gaussian40PhongClamped) { run_deck(kPhongClamped, 40); }
TEST(CoreVsGlDeck, Gaussian40VertexColor) { run_deck(kColor, 40); }
TEST(CoreVsGlDeck, Gaussian400Smooth) { run_deck(kSmooth, 400); }
TEST(CoreVsGlDeck, Gaussian400PhongDeckShader) { run_deck(kPhong, 400); }

// --- Random scenes -------------------------------------------------------------------------------

constexpr std::uint64_t kRandomScenes = 200;

void run_random(const MethodCase& mc) {
    Totals t;
    int images_written = 0;
    for (std::uint64_t seed = 1; seed <= kRandomScenes; ++seed) {
        const Scene scene = oracle::random_scene(seed);
        const PixelMask core_cov = oracle::core_coverage(scene);
        const PixelMask gl_cov = oracle::gl_coverage(scene);
        const std::string tag = "random-" + std::to_string(seed) + "-" + mc.name;
        Outcome o = compare_method(scene, mc, core_cov, gl_cov, tag, images_written < 12);
        const bool coverage_bad = o.all.coverage_mismatch_fraction() > kMaxCoverageMismatch && o.all.coverage_mismatches > 2;
        if (o.hard_fail || coverage_bad) {
            ++images_written;
            o.problems = " [" + oracle::describe_random_scene(seed) + "]" + o.problems;
            if (coverage_bad)
                o.problems += " coverage: " + std::to_string(o.all.coverage_mismatches) + " of " +
                              std::to_string(o.all.covered_either) + " covered pixels drawn by one only";
        }
        t.add(o, "seed " + std::to_string(seed));
    }
    expect_totals(t, mc, "random scenes");
}

TEST(CoreVsGlRandom, Flat) { run_random(kFlat); }
TEST(CoreVsGlRandom, Smooth) { run_random(kSmooth); }
TEST(CoreVsGlRandom, PhongDeckShader) { run_random(kPhong); }
TEST(CoreVsGlRandom, PhongClamped) { run_random(kPhongClamped); }
TEST(CoreVsGlRandom, VertexColor) { run_random(kColor); }

// --- gl_NormalMatrix: a non-uniformly scaled sphere (lesson 11) ------------------------------------

// The lesson's scene files as they are: glScalef(2, 1, 1) after gluLookAt, normals by the normal
// matrix (OpenGL) or by the modelview (the mistake the deck warns against).
Scene lesson_scene(const char* file) {
    Result<Scene> s = load_scene(std::string(SHADESTEP_LESSON_SCENES) + "/" + file);
    if (!s) throw std::runtime_error(s.error().message());
    return *s;
}

void run_scaled(const Scene& scene, const MethodCase& mc, const std::string& tag) {
    const PixelMask core_cov = oracle::core_coverage(scene);
    const PixelMask gl_cov = oracle::gl_coverage(scene);
    const Outcome o = compare_method(scene, mc, core_cov, gl_cov, tag, true);
    EXPECT_GT(o.all.pixels_compared, 20000u) << tag << ": the ellipsoid covers about a third of the 400x400 window";
    Totals t;
    t.add(o, tag);
    expect_totals(t, mc, tag);
}

TEST(CoreVsGlScaled, NormalMatrixGouraudMatchesFixedFunction) {
    // glScalef in the fixed-function modelview; GL_NORMALIZE on (the scale lengthens the normals).
    run_scaled(lesson_scene("scaled-sphere.json"), kSmooth, "scaled-sphere-normal-matrix-smooth");
}
TEST(CoreVsGlScaled, NormalMatrixGouraudWithoutNormalizeMatchesFixedFunction) {
    // GL_NORMALIZE off: the normal matrix's shorter normals are lit as they are, in both.
    Scene s = lesson_scene("scaled-sphere.json");
    s.normalize = false;
    run_scaled(s, kSmooth, "scaled-sphere-normal-matrix-smooth-unnormalized");
}
TEST(CoreVsGlScaled, NormalMatrixPhongMatchesDeckShader) {
    run_scaled(lesson_scene("scaled-sphere.json"), kPhong, "scaled-sphere-normal-matrix-phong");
}
TEST(CoreVsGlScaled, ModelviewPhongMatchesShaderWithModelViewMatrix) {
    // The deck's vertex shader with normal = (gl_ModelViewMatrix * vec4(gl_Normal, 0.0)).xyz.
    run_scaled(lesson_scene("scaled-sphere-modelview.json"), kPhong, "scaled-sphere-modelview-phong");
}

// Lower bounds below what was measured (Mesa 22.3.6 llvmpipe, 400x400: 50580 pixels compared, 30086
// of them (59%) off by more than 32/255, at most 199/255; the core the same), so that a real loss
// of the difference fails.
constexpr int kMinLargestDifference = 150;      // 1/255 units, in some channel of some pixel
constexpr double kMinFractionOver32 = 0.5;      // of the compared pixels, differing by more than 32/255

TEST(CoreVsGlScaled, ModelviewNormalsVisiblyDifferFromNormalMatrix) {
    // The two options on the same scaled sphere, each drawn by OpenGL: the same coverage, very
    // different shading. Measured (400x400, Phong, deck shader): see the expectations.
    const Scene right = oracle::with_shading(lesson_scene("scaled-sphere.json"), Method::phong, LightingForm::deck_shader);
    const Scene wrong =
        oracle::with_shading(lesson_scene("scaled-sphere-modelview.json"), Method::phong, LightingForm::deck_shader);
    auto gl_right = oracle::gl_draw(right, GlMethod::gl_phong);
    auto gl_wrong = oracle::gl_draw(wrong, GlMethod::gl_phong);
    ASSERT_TRUE(gl_right.ok()) << gl_right.error().message();
    ASSERT_TRUE(gl_wrong.ok()) << gl_wrong.error().message();
    // Coverage from the vertex-colour pass (a saturated white highlight equals the white background).
    const PixelMask gl_cov = oracle::gl_coverage(right), core_cov = oracle::core_coverage(right);
    CompareOptions gl_opt, core_opt;
    gl_opt.coverage_a = gl_opt.coverage_b = &gl_cov;
    core_opt.coverage_a = core_opt.coverage_b = &core_cov;
    const CompareStats gl_stats = compare_images(*gl_right, *gl_wrong, to_rgba8(right.clear_color), gl_opt);
    const CompareStats core_stats = compare_images(render(right), render(wrong), to_rgba8(right.clear_color), core_opt);
    std::cout << "[oracle] normal matrix vs modelview, GL: " << gl_stats.summary() << "; over 32/255: "
              << gl_stats.pixels_over(32) << "\n[oracle] the same, core: " << core_stats.summary() << std::endl;
    EXPECT_EQ(oracle::gl_coverage(wrong).bits, gl_cov.bits) << "the normals change the colour, not the coverage";
    EXPECT_GE(gl_stats.max_abs_error, kMinLargestDifference) << gl_stats.summary();
    EXPECT_GE(double(gl_stats.pixels_over(32)), kMinFractionOver32 * double(gl_stats.pixels_compared)) << gl_stats.summary();
    // The core sees the same difference.
    EXPECT_EQ(oracle::core_coverage(wrong).bits, core_cov.bits);
    EXPECT_NEAR(double(core_stats.pixels_over(32)), double(gl_stats.pixels_over(32)), 0.01 * double(gl_stats.pixels_compared));
}

TEST(CoreVsGlScaled, FixedFunctionRefusesModelviewNormals) {
    const Scene wrong =
        oracle::with_shading(lesson_scene("scaled-sphere-modelview.json"), Method::gouraud, LightingForm::fixed_function);
    const Result<GlMethod> m = gl::gl_method_for(wrong);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().message().find("no fixed-function counterpart"), std::string::npos) << m.error().message();
    const auto drawn = oracle::gl_draw(wrong, GlMethod::gl_smooth);
    ASSERT_FALSE(drawn.ok());
    EXPECT_NE(drawn.error().message().find("normal_transform \"modelview\" needs a shader"), std::string::npos)
        << drawn.error().message();
}

// --- Pinpointed checks ---------------------------------------------------------------------------

TEST(CoreVsGl, DeckShaderNegativeHalfwayDotIsNotBlack) {
    // GlFacts.DeckShaderWhereHalfwayDotIsNegativeKeepsAmbientAndDiffuse, drawn by the core.
    Scene s = oracle::flat_scene(4, 4, -1, 1, -1, 1);
    s.camera.near_val = -2;
    s.camera.far_val = 2;
    s.mesh = oracle::make_mesh(
        {{{{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}}, {glm::normalize(glm::vec3(0.3f, 0.0f, -0.954f))}}});
    Light l;
    l.position = {1000, 0, -1, 1};
    l.ambient = {0.1f, 0.1f, 0.1f, 1};
    s.lights = {l};
    s.material.specular = {1, 1, 1, 1};
    s.material.shininess = 100;
    s = oracle::with_shading(s, Method::phong, LightingForm::deck_shader);
    auto gl = oracle::gl_draw(s, GlMethod::gl_phong);
    ASSERT_TRUE(gl.ok()) << gl.error().message();
    const Framebuffer core = render(s);
    const Rgba8 c = core.at(1, 1), g = gl->at(1, 1);
    EXPECT_EQ(c, g) << "core " << int(c.r) << "," << int(c.g) << "," << int(c.b) << "," << int(c.a) << " vs GL " << int(g.r)
                    << "," << int(g.g) << "," << int(g.b) << "," << int(g.a)
                    << (c == Rgba8{0, 0, 0, 0}
                            ? "\nCORE BUG (lighting.cpp glsl_max_nan): llvmpipe's max(0.0, NaN) is 0.0, so where "
                              "dot(halfv, normv) < 0 the deck's shader loses only its specular term; it is not black"
                            : "");
}

TEST(CoreVsGl, Depth24ConversionMatchesLlvmpipe) {
    // llvmpipe: nearbyint(float(z_w) * 16777215.0f) (GlFacts.DepthIsFloatTimes2Pow24Minus1RoundedToNearest).
    int differ = 0;
    float first = -1;
    std::uint32_t seed = 99u;
    for (int i = 0; i < 100000; ++i) {
        seed = seed * 1664525u + 1013904223u;
        const float z = float(seed >> 8) / float(1u << 24);
        const auto gl_value = std::uint32_t(std::nearbyint(z * 16777215.0f));
        if (depth24(double(z)) != gl_value) {
            if (differ++ == 0) first = z;
        }
    }
    EXPECT_EQ(differ, 0) << "CORE BUG (color.hpp depth24): it rounds clamp(z)*(2^24-1) in double; llvmpipe multiplies "
                            "in float first. "
                         << differ << " of 100000 window depths convert differently, e.g. z_w = " << first;
}

}  // namespace
}  // namespace shadestep
