// Scene files: OpenGL's defaults, the glLightfv eye-space conversion, strict errors with exact
// places, and the deck's scene files kept equal to the C++ that builds the same scenes.
#include "test_files.hpp"
#include "shadestep/camera.hpp"
#include "shadestep/mesh.hpp"
#include "shadestep/scene.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace shadestep {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(SHADESTEP_TEST_DATA) / "scenes";
const fs::path kLessonScenes = fs::path(SHADESTEP_LESSONS) / "scenes";

// --- Comparison helpers (messages print the vectors, no glm printers needed) ---------------------

std::string text(const glm::vec3& v) {
    std::ostringstream os;
    os.precision(9);
    os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return os.str();
}
std::string text(const glm::vec4& v) {
    std::ostringstream os;
    os.precision(9);
    os << "(" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << ")";
    return os.str();
}

template <class V>
::testing::AssertionResult VecEq(const char* a_expr, const char* b_expr, const V& a, const V& b) {
    if (a == b) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a_expr << " = " << text(a) << " differs from " << b_expr << " = " << text(b);
}
#define EXPECT_VEC_EQ(a, b) EXPECT_PRED_FORMAT2(VecEq, a, b)

::testing::AssertionResult Vec4Near(const char* a_expr, const char* b_expr, const char*, const glm::vec4& a,
                                    const glm::vec4& b, float tolerance) {
    for (int i = 0; i < 4; ++i) {
        if (!(std::fabs(a[i] - b[i]) <= tolerance)) {
            return ::testing::AssertionFailure() << a_expr << " = " << text(a) << " is not within " << tolerance << " of "
                                                 << b_expr << " = " << text(b);
        }
    }
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult MatEq(const char* a_expr, const char* b_expr, const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c) {
        if (!(a[c] == b[c])) {
            return ::testing::AssertionFailure() << a_expr << " column " << c << " = " << text(a[c]) << ", " << b_expr
                                                 << " column " << c << " = " << text(b[c]);
        }
    }
    return ::testing::AssertionSuccess();
}

void ExpectSameMesh(const Mesh& a, const Mesh& b) {
    ASSERT_EQ(a.positions.size(), b.positions.size());
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.indices.size(), b.indices.size());
    ASSERT_EQ(a.polygons.size(), b.polygons.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
        ASSERT_PRED_FORMAT2(VecEq, a.positions[i], b.positions[i]) << "position " << i;
    }
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        ASSERT_EQ(a.vertices[i].position, b.vertices[i].position) << "vertex " << i;
        ASSERT_PRED_FORMAT2(VecEq, a.vertices[i].normal, b.vertices[i].normal) << "vertex " << i;
    }
    ASSERT_EQ(a.indices, b.indices);
    for (std::size_t i = 0; i < a.polygons.size(); ++i) {
        ASSERT_EQ(a.polygons[i].first, b.polygons[i].first) << "polygon " << i;
        ASSERT_EQ(a.polygons[i].count, b.polygons[i].count) << "polygon " << i;
    }
}

void ExpectSameLight(const Light& a, const Light& b) {
    EXPECT_VEC_EQ(a.position, b.position);
    EXPECT_VEC_EQ(a.ambient, b.ambient);
    EXPECT_VEC_EQ(a.diffuse, b.diffuse);
    EXPECT_VEC_EQ(a.specular, b.specular);
    EXPECT_VEC_EQ(a.spot_direction, b.spot_direction);
    EXPECT_EQ(a.spot_exponent, b.spot_exponent);
    EXPECT_EQ(a.spot_cutoff, b.spot_cutoff);
    EXPECT_EQ(a.constant_attenuation, b.constant_attenuation);
    EXPECT_EQ(a.linear_attenuation, b.linear_attenuation);
    EXPECT_EQ(a.quadratic_attenuation, b.quadratic_attenuation);
}

// Every field of a Scene, exactly (the files and the C++ must not drift by one bit).
void ExpectSameScene(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.viewport.x, b.viewport.x);
    EXPECT_EQ(a.viewport.y, b.viewport.y);
    EXPECT_EQ(a.viewport.width, b.viewport.width);
    EXPECT_EQ(a.viewport.height, b.viewport.height);
    EXPECT_EQ(a.viewport.depth_near, b.viewport.depth_near);
    EXPECT_EQ(a.viewport.depth_far, b.viewport.depth_far);

    EXPECT_VEC_EQ(a.camera.eye, b.camera.eye);
    EXPECT_VEC_EQ(a.camera.center, b.camera.center);
    EXPECT_VEC_EQ(a.camera.up, b.camera.up);
    EXPECT_EQ(a.camera.perspective, b.camera.perspective);
    EXPECT_EQ(a.camera.left, b.camera.left);
    EXPECT_EQ(a.camera.right, b.camera.right);
    EXPECT_EQ(a.camera.bottom, b.camera.bottom);
    EXPECT_EQ(a.camera.top, b.camera.top);
    EXPECT_EQ(a.camera.fovy, b.camera.fovy);
    EXPECT_EQ(a.camera.aspect, b.camera.aspect);
    EXPECT_EQ(a.camera.near_val, b.camera.near_val);
    EXPECT_EQ(a.camera.far_val, b.camera.far_val);

    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (std::size_t i = 0; i < a.lights.size(); ++i) {
        SCOPED_TRACE("light " + std::to_string(i));
        ExpectSameLight(a.lights[i], b.lights[i]);
    }
    EXPECT_VEC_EQ(a.light_model.ambient, b.light_model.ambient);
    EXPECT_EQ(a.light_model.local_viewer, b.light_model.local_viewer);

    EXPECT_VEC_EQ(a.material.ambient, b.material.ambient);
    EXPECT_VEC_EQ(a.material.diffuse, b.material.diffuse);
    EXPECT_VEC_EQ(a.material.specular, b.material.specular);
    EXPECT_VEC_EQ(a.material.emission, b.material.emission);
    EXPECT_EQ(a.material.shininess, b.material.shininess);

    EXPECT_VEC_EQ(a.clear_color, b.clear_color);
    EXPECT_EQ(a.depth_test, b.depth_test);
    EXPECT_EQ(a.normalize, b.normalize);

    EXPECT_EQ(a.shading.method, b.shading.method);
    EXPECT_EQ(a.shading.flat_vertex, b.shading.flat_vertex);
    EXPECT_EQ(a.shading.interpolation, b.shading.interpolation);
    EXPECT_EQ(a.shading.lighting, b.shading.lighting);
    EXPECT_EQ(a.shading.polygon_fill, b.shading.polygon_fill);

    ExpectSameMesh(a.mesh, b.mesh);
}

// In-memory scene text, OBJ paths resolved in tests/data/scenes/good.
Result<Scene> Parse(const std::string& text) { return parse_scene(text, "test.json", kScenes / "good"); }

// A scene with the smallest mesh and extra top-level members.
std::string WithTriangle(const std::string& members) {
    return "{\"mesh\": {\"type\": \"deck-triangle\"}" + (members.empty() ? std::string() : ", " + members) + "}";
}

Scene ParseOk(const std::string& text) {
    Result<Scene> r = Parse(text);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    if (!r.ok()) return Scene{};
    return std::move(r).value();
}

const test_files::Scratch kScratch("scene");

// `content` written to dir/name, its folders made; the file's path.
fs::path write_under(const fs::path& dir, const std::string& name, const std::string& content) {
    const fs::path p = dir / name;
    fs::create_directories(p.parent_path());
    test_files::write_file(p, content);
    return p;
}

const glm::mat4 kIdentity(1.0f);

// --- Defaults ------------------------------------------------------------------------------------

// A file with only a mesh gets OpenGL's initial state:
//   viewport 800x800 at (0,0) (our window size), glDepthRange(0,1); glClearColor(0,0,0,0);
//   GL_DEPTH_TEST and GL_NORMALIZE off; MODELVIEW and PROJECTION both the identity;
//   LIGHT0 enabled with position (0,0,1,0), ambient (0,0,0,1), diffuse = specular = (1,1,1,1),
//   spot direction (0,0,-1), exponent 0, cutoff 180, attenuation (1,0,0);
//   light model ambient (0.2,0.2,0.2,1), infinite viewer;
//   material ambient (0.2,0.2,0.2,1), diffuse (0.8,0.8,0.8,1), specular (0,0,0,1), emission (0,0,0,1), shininess 0.
TEST(SceneIo, DefaultsEqualOpenGL) {
    const Scene s = ParseOk(WithTriangle(""));
    EXPECT_EQ(s.viewport.x, 0);
    EXPECT_EQ(s.viewport.y, 0);
    EXPECT_EQ(s.viewport.width, 800);
    EXPECT_EQ(s.viewport.height, 800);
    EXPECT_EQ(s.viewport.depth_near, 0.0f);
    EXPECT_EQ(s.viewport.depth_far, 1.0f);
    EXPECT_VEC_EQ(s.clear_color, glm::vec4(0, 0, 0, 0));
    EXPECT_FALSE(s.depth_test);
    EXPECT_FALSE(s.normalize);

    EXPECT_PRED_FORMAT2(MatEq, s.camera.modelview(), kIdentity);
    EXPECT_PRED_FORMAT2(MatEq, s.camera.projection(s.viewport), kIdentity);  // not glOrtho(-1,1,-1,1,-1,1)
    EXPECT_FALSE(s.camera.perspective);

    ASSERT_EQ(s.lights.size(), 1u);
    const Light& l = s.lights[0];
    EXPECT_VEC_EQ(l.position, glm::vec4(0, 0, 1, 0));
    EXPECT_VEC_EQ(l.ambient, glm::vec4(0, 0, 0, 1));
    EXPECT_VEC_EQ(l.diffuse, glm::vec4(1, 1, 1, 1));
    EXPECT_VEC_EQ(l.specular, glm::vec4(1, 1, 1, 1));
    EXPECT_VEC_EQ(l.spot_direction, glm::vec3(0, 0, -1));
    EXPECT_EQ(l.spot_exponent, 0.0f);
    EXPECT_EQ(l.spot_cutoff, 180.0f);
    EXPECT_EQ(l.constant_attenuation, 1.0f);
    EXPECT_EQ(l.linear_attenuation, 0.0f);
    EXPECT_EQ(l.quadratic_attenuation, 0.0f);

    EXPECT_VEC_EQ(s.light_model.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    EXPECT_FALSE(s.light_model.local_viewer);

    EXPECT_VEC_EQ(s.material.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    EXPECT_VEC_EQ(s.material.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
    EXPECT_VEC_EQ(s.material.specular, glm::vec4(0, 0, 0, 1));
    EXPECT_VEC_EQ(s.material.emission, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(s.material.shininess, 0.0f);

    EXPECT_EQ(s.shading.method, Method::gouraud);
    EXPECT_EQ(s.shading.flat_vertex, FlatVertex::last);
    EXPECT_EQ(s.shading.interpolation, Interpolation::perspective);
    EXPECT_EQ(s.shading.lighting, LightingForm::fixed_function);
    EXPECT_EQ(s.shading.polygon_fill, PolygonFill::fan);
    EXPECT_EQ(s.name, "test");  // the stem of "test.json"

    // No glTranslatef / glScalef: the modelview is the camera's; normals by the normal matrix.
    EXPECT_TRUE(s.model.identity());
    EXPECT_EQ(s.normal_transform, NormalTransform::normal_matrix);
    EXPECT_PRED_FORMAT2(MatEq, scene_modelview(s), kIdentity);
}

// "model": glTranslatef(t) then glScalef(s) after gluLookAt and glLightfv: vertices by look_at * T * S,
// normals by its inverse transpose (or, under "normal_transform": "modelview", by its 3x3); the
// lights stay under the camera's modelview alone.
TEST(SceneIo, ModelTransformAndNormalTransform) {
    const std::string camera = R"("camera": {"look_at": {"eye": [1.5, 0.75, 1], "center": [0, 0, 0]}}, )"
                               R"("lights": [{"position": [1, 1.5, -0.5, 1]}], )";
    const Scene plain = ParseOk(WithTriangle(camera.substr(0, camera.size() - 2)));
    const Scene s = ParseOk(WithTriangle(camera + R"("model": {"translate": [0.25, -0.5, 2], "scale": [2, 0.5, 3]})"));
    EXPECT_VEC_EQ(s.model.translate, glm::vec3(0.25f, -0.5f, 2.0f));
    EXPECT_VEC_EQ(s.model.scale, glm::vec3(2.0f, 0.5f, 3.0f));
    const glm::mat4 L = s.camera.modelview();
    glm::mat4 T(1.0f), S(1.0f);
    T[3] = glm::vec4(0.25f, -0.5f, 2.0f, 1.0f);
    S[0][0] = 2.0f;
    S[1][1] = 0.5f;
    S[2][2] = 3.0f;
    const glm::mat4 MV = scene_modelview(s);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(MV[c][r], (L * T * S)[c][r], 1e-6f) << c << "," << r;
    // glScalef scales columns exactly: column i of MV is column i of L times s_i.
    EXPECT_VEC_EQ(MV[0], L[0] * 2.0f);
    EXPECT_VEC_EQ(MV[1], L[1] * 0.5f);
    EXPECT_VEC_EQ(MV[2], L[2] * 3.0f);
    EXPECT_PRED_FORMAT2(MatEq, glm::mat4(scene_normal_matrix(s)), glm::mat4(normal_matrix(MV)));
    EXPECT_VEC_EQ(s.lights[0].position, plain.lights[0].position);  // set before the model transform

    // The normal matrix keeps a normal perpendicular to the scaled surface; the modelview does not.
    // Tangent (1, -1, 0) and normal (1, 1, 0) of the line x + y = 1, under glScalef(2, 1, 1):
    const Scene right = ParseOk(WithTriangle(R"("model": {"scale": [2, 1, 1]})"));
    const Scene wrong = ParseOk(WithTriangle(R"("model": {"scale": [2, 1, 1]}, "normal_transform": "modelview")"));
    EXPECT_EQ(wrong.normal_transform, NormalTransform::modelview);
    const glm::vec3 tangent = glm::mat3(scene_modelview(right)) * glm::vec3(1, -1, 0);
    const glm::vec3 n_right = scene_normal_matrix(right) * glm::vec3(1, 1, 0);
    const glm::vec3 n_wrong = scene_normal_matrix(wrong) * glm::vec3(1, 1, 0);
    EXPECT_VEC_EQ(n_right, glm::vec3(0.5f, 1.0f, 0.0f));
    EXPECT_VEC_EQ(n_wrong, glm::vec3(2.0f, 1.0f, 0.0f));
    EXPECT_EQ(glm::dot(tangent, n_right), 0.0f);
    EXPECT_EQ(glm::dot(tangent, n_wrong), 3.0f);
}

TEST(SceneIo, Light0AndLight1DefaultsDiffer) {
    const Scene s = ParseOk(WithTriangle(R"("lights": [{}, {}, {"diffuse": [0.5, 0.5, 0.5]}])"));
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_VEC_EQ(s.lights[0].diffuse, glm::vec4(1, 1, 1, 1));
    EXPECT_VEC_EQ(s.lights[0].specular, glm::vec4(1, 1, 1, 1));
    EXPECT_VEC_EQ(s.lights[1].diffuse, glm::vec4(0, 0, 0, 1));
    EXPECT_VEC_EQ(s.lights[1].specular, glm::vec4(0, 0, 0, 1));
    EXPECT_VEC_EQ(s.lights[2].diffuse, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));  // 3 numbers: alpha 1
    EXPECT_VEC_EQ(s.lights[2].specular, glm::vec4(0, 0, 0, 1));
    // Everything else is the same for every light.
    EXPECT_VEC_EQ(s.lights[1].ambient, glm::vec4(0, 0, 0, 1));
    EXPECT_VEC_EQ(s.lights[1].position, glm::vec4(0, 0, 1, 0));
}

TEST(SceneIo, EmptyLightListMeansNoLight) {
    EXPECT_TRUE(ParseOk(WithTriangle(R"("lights": [])")).lights.empty());
    EXPECT_EQ(ParseOk(WithTriangle("")).lights.size(), 1u);
}

TEST(SceneIo, ProjectionKeyDefaults) {
    const Scene o = ParseOk(WithTriangle(R"("camera": {"ortho": {}})"));
    EXPECT_FALSE(o.camera.perspective);
    EXPECT_PRED_FORMAT2(MatEq, o.camera.projection(o.viewport), ortho(-1, 1, -1, 1, -1, 1));

    const Scene p = ParseOk(WithTriangle(R"("viewport": {"width": 200, "height": 100}, "camera": {"perspective": {}})"));
    EXPECT_TRUE(p.camera.perspective);
    EXPECT_EQ(p.camera.fovy, 60.0f);
    EXPECT_EQ(p.camera.aspect, 0.0f);
    EXPECT_EQ(p.camera.near_val, 0.1f);
    EXPECT_EQ(p.camera.far_val, 100.0f);
    // aspect left out: the viewport's width / height
    EXPECT_PRED_FORMAT2(MatEq, p.camera.projection(p.viewport), perspective(60.0f, 2.0f, 0.1f, 100.0f));
}

// --- Every key is read ---------------------------------------------------------------------------

TEST(SceneIo, EveryKeyIsRead) {
    const Result<Scene> r = load_scene(kScenes / "good" / "full.json");
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Scene& s = *r;
    EXPECT_EQ(s.name, "every key");
    EXPECT_EQ(s.viewport.x, 10);
    EXPECT_EQ(s.viewport.y, 20);
    EXPECT_EQ(s.viewport.width, 320);
    EXPECT_EQ(s.viewport.height, 240);
    EXPECT_EQ(s.viewport.depth_near, 0.25f);
    EXPECT_EQ(s.viewport.depth_far, 0.75f);
    EXPECT_VEC_EQ(s.clear_color, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
    EXPECT_TRUE(s.depth_test);
    EXPECT_TRUE(s.normalize);

    EXPECT_VEC_EQ(s.camera.eye, glm::vec3(0, 0, 5));
    EXPECT_VEC_EQ(s.camera.center, glm::vec3(0, 0, 0));
    EXPECT_VEC_EQ(s.camera.up, glm::vec3(0, 1, 0));
    EXPECT_TRUE(s.camera.perspective);
    EXPECT_EQ(s.camera.fovy, 45.0f);
    EXPECT_EQ(s.camera.aspect, 1.5f);
    EXPECT_EQ(s.camera.near_val, 1.0f);
    EXPECT_EQ(s.camera.far_val, 10.0f);
    EXPECT_PRED_FORMAT2(MatEq, s.camera.projection(s.viewport), perspective(45.0f, 1.5f, 1.0f, 10.0f));

    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_VEC_EQ(s.lights[0].position, glm::vec4(0, 0, 1, 0));  // "eye": as given
    EXPECT_VEC_EQ(s.lights[0].ambient, glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
    EXPECT_VEC_EQ(s.lights[0].diffuse, glm::vec4(0.9f, 0.8f, 0.7f, 1.0f));
    EXPECT_VEC_EQ(s.lights[0].specular, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    // "world" under gluLookAt((0,0,5), 0, y): the modelview is a translation by (0,0,-5).
    EXPECT_VEC_EQ(s.lights[1].position, glm::vec4(1, 2, -2, 1));
    EXPECT_VEC_EQ(s.lights[1].spot_direction, glm::vec3(0, 1, -1));  // directions ignore the translation
    EXPECT_EQ(s.lights[1].spot_exponent, 10.0f);
    EXPECT_EQ(s.lights[1].spot_cutoff, 45.0f);
    EXPECT_EQ(s.lights[1].constant_attenuation, 1.0f);
    EXPECT_EQ(s.lights[1].linear_attenuation, 0.5f);
    EXPECT_EQ(s.lights[1].quadratic_attenuation, 0.25f);
    EXPECT_VEC_EQ(s.lights[1].diffuse, glm::vec4(1, 0, 0, 1));
    EXPECT_VEC_EQ(s.lights[1].specular, glm::vec4(0, 0, 0, 1));  // LIGHT1 default

    EXPECT_VEC_EQ(s.light_model.ambient, glm::vec4(0.05f, 0.05f, 0.05f, 1.0f));
    EXPECT_TRUE(s.light_model.local_viewer);
    EXPECT_VEC_EQ(s.material.ambient, glm::vec4(0.3f, 0.3f, 0.3f, 1.0f));
    EXPECT_VEC_EQ(s.material.diffuse, glm::vec4(0.6f, 0.5f, 0.4f, 0.5f));
    EXPECT_VEC_EQ(s.material.specular, glm::vec4(0.7f, 0.7f, 0.7f, 1.0f));
    EXPECT_VEC_EQ(s.material.emission, glm::vec4(0.01f, 0.02f, 0.03f, 1.0f));
    EXPECT_EQ(s.material.shininess, 64.0f);

    EXPECT_EQ(s.shading.method, Method::phong);
    EXPECT_EQ(s.shading.flat_vertex, FlatVertex::centroid);
    EXPECT_EQ(s.shading.interpolation, Interpolation::screen_linear);
    EXPECT_EQ(s.shading.lighting, LightingForm::deck_shader_clamped);
    EXPECT_EQ(s.shading.polygon_fill, PolygonFill::scanline);
    ExpectSameMesh(s.mesh, make_sphere(8, 4, 2.0f, NormalOption::face));
}

TEST(SceneIo, MeshTypesAndTheirDefaults) {
    ExpectSameMesh(ParseOk(R"({"mesh": {"type": "gaussian"}})").mesh, make_gaussian(40, NormalOption::deck_vertex));
    ExpectSameMesh(ParseOk(R"({"mesh": {"type": "gaussian", "size": 3, "normals": "deck-face"}})").mesh,
                   make_gaussian(3, NormalOption::deck_face));
    ExpectSameMesh(ParseOk(R"({"mesh": {"type": "sphere"}})").mesh, make_sphere(32, 16, 1.0f, NormalOption::analytic));
    ExpectSameMesh(ParseOk(R"({"mesh": {"type": "deck-triangle"}})").mesh, make_deck_triangle());

    const Result<Mesh> expected = make_polygons({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5f}}, {},
                                                {{0, 1, 2}, {0, 2, 3}}, NormalOption::average, "x", "/mesh");
    ASSERT_TRUE(expected.ok());
    const Result<Scene> polygons = load_scene(kScenes / "good" / "polygons.json");
    ASSERT_TRUE(polygons.ok()) << polygons.error().message();
    ExpectSameMesh(polygons->mesh, *expected);
    EXPECT_EQ(polygons->name, "two triangles sharing an edge");

    // vertex_normals given: normals default to "file" and are used as they are.
    const Scene with_normals = ParseOk(R"({"mesh": {"type": "polygons", "positions": [[0,0,0],[1,0,0],[0,1,0]],
        "vertex_normals": [[0,0,1],[0,0.6,0.8],[0.6,0,0.8]], "polygons": [[0,1,2]]}})");
    ASSERT_EQ(with_normals.mesh.vertices.size(), 3u);
    EXPECT_VEC_EQ(with_normals.mesh.vertices[1].normal, glm::vec3(0, 0.6f, 0.8f));
}

// The reader's per-type "normals" lists agree with what the mesh generators support.
TEST(SceneIo, NormalsOptionsMatchMeshSupport) {
    const fs::path dir = kScratch.fresh_dir("normals");
    fs::copy_file(kScenes / "good" / "models" / "quad.obj", dir / "quad.obj");
    const std::pair<const char*, MeshSource> types[] = {
        {R"("type": "gaussian", "size": 2)", MeshSource::gaussian},
        {R"("type": "sphere", "slices": 3, "stacks": 2)", MeshSource::sphere},
        {R"("type": "obj", "path": "quad.obj")", MeshSource::obj},
    };
    const NormalOption options[] = {NormalOption::average, NormalOption::area_weighted, NormalOption::angle_weighted,
                                    NormalOption::face,    NormalOption::deck_face,     NormalOption::deck_vertex,
                                    NormalOption::analytic, NormalOption::file};
    for (const auto& [keys, source] : types) {
        for (const NormalOption option : options) {
            SCOPED_TRACE(std::string(keys) + ", normals " + to_string(option));
            const std::string text = std::string(R"({"mesh": {)") + keys + R"(, "normals": ")" + to_string(option) + "\"}}";
            const Result<Scene> r = parse_scene(text, "n.json", dir);
            EXPECT_EQ(r.ok(), normal_option_supported(source, option)) << (r.ok() ? "" : r.error().message());
            if (!r.ok()) {
                EXPECT_EQ(r.error().place, "/mesh/normals");
            }
        }
    }
}

TEST(SceneIo, NumbersAndColoursAcceptedForms) {
    // 800.0 is an integer; 3-number colours get alpha 1; 4-number colours keep theirs.
    const Scene s = ParseOk(WithTriangle(R"("viewport": {"width": 640.0, "height": 4.8e2},
        "clear_color": [0.5, 0.25, 1], "material": {"diffuse": [0.1, 0.2, 0.3, 0.4]})"));
    EXPECT_EQ(s.viewport.width, 640);
    EXPECT_EQ(s.viewport.height, 480);
    EXPECT_VEC_EQ(s.clear_color, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_VEC_EQ(s.material.diffuse, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
}

TEST(SceneIo, NameFromFileStem) {
    EXPECT_EQ(parse_scene(WithTriangle(""), "lessons/scenes/my-scene.json", ".")->name, "my-scene");
    EXPECT_EQ(parse_scene(WithTriangle(""), "", ".")->name, "scene");
    EXPECT_EQ(parse_scene(WithTriangle(R"("name": "Gouraud, 3 vertices")"), "x.json", ".")->name, "Gouraud, 3 vertices");
}

// --- Lights in world space -----------------------------------------------------------------------

// The deck's light, (1, 1.5, -0.5, 1) given under gluLookAt((1.5, 0.75, 1), (0,0,0), (0,1,0)).
// By hand: f = center - eye = (-1.5, -0.75, -1), |f|^2 = 2.25 + 0.5625 + 1 = 3.8125;
// s = f x up = (-f.z, 0, f.x) = (1, 0, -1.5), |s|^2 = 3.25; u = s x f = (-1.125, 3.25, -0.75), |u|^2 = 3.25*3.8125.
// P - eye = (-0.5, 0.75, -1.5), and the eye-space coordinates are (s.d, u.d, -f.d) over the lengths:
//   x = (-0.5 + 2.25) / sqrt(3.25)                         = 1.75 / sqrt(3.25)            =  0.9707253
//   y = (0.5625 + 2.4375 + 1.125) / sqrt(3.25 * 3.8125)    = 4.125 / sqrt(12.390625)      =  1.1718647
//   z = -(0.75 - 0.5625 + 1.5) / sqrt(3.8125)              = -1.6875 / sqrt(3.8125)       = -0.8642432
// Check: x^2 + y^2 + z^2 = 3.0625 = |P - eye|^2 (the lookAt matrix is a rigid motion).
const glm::vec4 kDeckLightEye(static_cast<float>(1.75 / std::sqrt(3.25)),
                              static_cast<float>(4.125 / std::sqrt(3.25 * 3.8125)),
                              static_cast<float>(-1.6875 / std::sqrt(3.8125)), 1.0f);

const char* kDeckCamera = R"("camera": {"look_at": {"eye": [1.5, 0.75, 1], "center": [0, 0, 0], "up": [0, 1, 0]}})";

TEST(SceneIo, WorldLightIsTransformedByLookAt) {
    const Scene s = ParseOk(WithTriangle(std::string(kDeckCamera) + R"(, "lights": [{"position": [1, 1.5, -0.5, 1]}])"));
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_PRED_FORMAT3(Vec4Near, s.lights[0].position, kDeckLightEye, 1e-6f);
    const float length2 = glm::dot(glm::vec3(s.lights[0].position), glm::vec3(s.lights[0].position));
    EXPECT_NEAR(length2, 3.0625f, 1e-5f);

    // "eye": the numbers are used as they are.
    const Scene e = ParseOk(WithTriangle(std::string(kDeckCamera) +
                                         R"(, "lights": [{"position": [1, 1.5, -0.5, 1], "space": "eye"}])"));
    EXPECT_VEC_EQ(e.lights[0].position, glm::vec4(1, 1.5f, -0.5f, 1));
}

TEST(SceneIo, WorldDirectionsUseTheRotationOnly) {
    // The view direction f and the direction towards the eye map to -z and +z with length |f| = sqrt(3.8125).
    const Scene s = ParseOk(WithTriangle(std::string(kDeckCamera) + R"(, "lights": [
        {"position": [1.5, 0.75, 1, 0], "spot_direction": [-1.5, -0.75, -1], "spot_cutoff": 30}])"));
    const float f = static_cast<float>(std::sqrt(3.8125));
    EXPECT_PRED_FORMAT3(Vec4Near, s.lights[0].position, glm::vec4(0, 0, f, 0), 1e-6f);
    EXPECT_PRED_FORMAT3(Vec4Near, glm::vec4(s.lights[0].spot_direction, 0), glm::vec4(0, 0, -f, 0), 1e-6f);
}

TEST(SceneIo, OmittedWorldValuesKeepGlInitialEyeValues) {
    // glLightfv never called: position (0,0,1,0) and spot direction (0,0,-1) stay in eye space.
    const Scene s = ParseOk(WithTriangle(std::string(kDeckCamera) + R"(, "lights": [{"space": "world"}])"));
    EXPECT_VEC_EQ(s.lights[0].position, glm::vec4(0, 0, 1, 0));
    EXPECT_VEC_EQ(s.lights[0].spot_direction, glm::vec3(0, 0, -1));
}

// --- Malformed input: exact place, key phrase of the reason -------------------------------------

struct BadCase {
    const char* label;
    std::string text;   // parsed in memory as "test.json" (when `file` is empty)
    std::string file;   // a fixture under tests/data/scenes, read with load_scene
    std::string place;
    std::string phrase;
};

std::vector<BadCase> BadCases() {
    const std::string tri = R"({"mesh": {"type": "deck-triangle"}, )";
    std::string nine_lights = R"("lights": [)";
    for (int i = 0; i < 9; ++i) nine_lights += i == 0 ? "{}" : ", {}";
    nine_lights += "]";
    return {
        // JSON syntax: LINE:COL (1-based, columns in characters)
        {"bad literal", "{\n  \"mesh\": {\"type\": \"deck-triangle\"},\n  \"depth_test\": tru\n}", "", "3:20",
         "invalid literal"},
        {"missing comma", "{\"mesh\": {\"type\": \"deck-triangle\"}\n \"depth_test\": true}", "", "2:13",
         "expected '}'"},
        {"trailing comma (file)", "", "bad/trailing-comma.json", "4:1", "expected string literal"},
        {"empty text", "", "", "1:1", "unexpected end of input"},
        {"NaN literal", tri + R"("material": {"shininess": NaN}})", "", "1:63", "invalid literal"},
        {"trailing garbage", R"({"mesh": {"type": "deck-triangle"}} x)", "", "1:37", "expected end of input"},
        {"invalid UTF-8", "{\"name\": \"caf\xC3\xA9 \xFF\", \"mesh\": {\"type\": \"deck-triangle\"}}", "", "1:16",
         "invalid string"},
        // structure
        {"top level not an object", "[1, 2]", "", "", "expected an object, got an array of 2 values"},
        {"missing mesh", "{}", "", "/mesh", "missing required key \"mesh\""},
        {"unknown top-level key", tri + R"("lihgts": []})", "", "/lihgts", "did you mean \"lights\""},
        {"unknown key at depth", tri + R"("lights": [{"postion": [0, 0, 1, 0]}]})", "", "/lights/0/postion",
         "unknown key \"postion\" (allowed: position, ambient, diffuse"},
        {"unknown key in file", "", "bad/unknown-light-key.json", "/lights/1/postion", "unknown key \"postion\""},
        {"duplicate key", tri + R"("depth_test": true, "depth_test": false})", "", "/depth_test", "duplicate key"},
        // types
        {"bool expected", tri + R"("depth_test": 1})", "", "/depth_test", "expected true or false, got 1"},
        {"string expected", tri + R"("name": 5})", "", "/name", "expected a string, got 5"},
        {"colour is a string", tri + R"("clear_color": "white"})", "", "/clear_color",
         "expected an array of 3 or 4 numbers in [0, 1] (r, g, b[, a]), got a string (\"white\")"},
        {"colour of 5", tri + R"("material": {"diffuse": [1, 1, 1, 1, 1]}})", "", "/material/diffuse",
         "expected an array of 3 or 4 finite numbers (r, g, b[, a]), got an array of 5 values"},
        {"position element a string", tri + R"("lights": [{"position": [0, 0, 1, "w"]}]})", "",
         "/lights/0/position/3", "expected a finite number, got a string (\"w\")"},
        {"position of 3", tri + R"("lights": [{"position": [0, 0, 1]}]})", "", "/lights/0/position",
         "expected an array of 4 finite numbers (x, y, z, w"},
        // numbers
        {"1e999", tri + R"("material": {"shininess": 1e999}})", "", "/material/shininess",
         "expected a finite number, got 1e999"},
        {"-1e999 in an array", tri + R"("lights": [{"position": [0, 0, -1e999, 1]}]})", "", "/lights/0/position/2",
         "got -1e999 (beyond the range of a double)"},
        {"1e300 beyond float", tri + R"("lights": [{"position": [1e300, 0, 1, 0]}]})", "", "/lights/0/position/0",
         "beyond the range of a float"},
        {"shininess 300", tri + R"("material": {"shininess": 300}})", "", "/material/shininess",
         "expected a number in [0, 128], got 300"},
        {"shininess as text", tri + R"("material": {"shininess": "100"}})", "", "/material/shininess",
         "expected a number in [0, 128], got a string"},
        {"clear colour above 1", tri + R"("clear_color": [1, 2, 1]})", "", "/clear_color/1",
         "expected a number in [0, 1], got 2"},
        {"zero viewport", tri + R"("viewport": {"width": 0}})", "", "/viewport/width",
         "expected an integer in [1, 16384], got 0"},
        {"negative viewport x", tri + R"("viewport": {"x": -5}})", "", "/viewport/x",
         "expected an integer in [0, 16384], got -5"},
        {"fractional viewport", tri + R"("viewport": {"height": 800.5}})", "", "/viewport/height",
         "expected an integer in [1, 16384], got 800.5"},
        {"depth range above 1", tri + R"("viewport": {"depth_range": [0, 2]}})", "", "/viewport/depth_range/1",
         "expected a number in [0, 1], got 2"},
        // lights
        {"9 lights", tri + nine_lights + "}", "", "/lights", "expected at most 8 lights (GL_MAX_LIGHTS), got 9"},
        {"lights not an array", tri + R"("lights": {}})", "", "/lights", "expected an array of at most 8 lights"},
        {"spot cutoff 120", tri + R"("lights": [{"spot_cutoff": 120}]})", "", "/lights/0/spot_cutoff",
         "expected a number in [0, 90] or exactly 180"},
        {"spot exponent 200", tri + R"("lights": [{"spot_exponent": 200}]})", "", "/lights/0/spot_exponent",
         "expected a number in [0, 128], got 200"},
        {"negative attenuation", tri + R"("lights": [{}, {"attenuation": [1, -0.5, 0]}]})", "",
         "/lights/1/attenuation/1", "expected a number >= 0, got -0.5"},
        {"zero attenuation", tri + R"("lights": [{"attenuation": [0, 0, 0]}]})", "", "/lights/0/attenuation",
         "must not all be 0"},
        {"bad light space", tri + R"("lights": [{"space": "object"}]})", "", "/lights/0/space",
         "expected one of \"world\", \"eye\", got \"object\""},
        {"zero spot direction", tri + R"("lights": [{"position": [0, 0, 0, 1], "spot_cutoff": 45, "spot_direction": [0, 0, 0]}]})", "",
         "/lights/0/spot_direction", "must not be the zero vector"},
        // enums
        {"bad method", tri + R"("shading": {"method": "gourad"}})", "", "/shading/method",
         "expected one of \"flat\", \"gouraud\", \"phong\", \"color\", got \"gourad\""},
        {"bad lighting form", tri + R"("shading": {"lighting": "phong"}})", "", "/shading/lighting",
         "expected one of \"fixed-function\", \"deck-shader\", \"deck-shader-clamped\", \"phong-reflection\", got \"phong\""},
        // model transform
        {"model scale 0", tri + R"("model": {"scale": [1, 0, 1]}})", "", "/model/scale/1",
         "a scale factor must not be 0"},
        {"model rotate (not a key)", tri + R"("model": {"rotate": [90, 0, 0, 1]}})", "", "/model/rotate",
         "unknown key \"rotate\" (allowed: translate, scale)"},
        {"model scale too small for an inverse", tri + R"("model": {"scale": [1e-39, 1, 1]}})", "", "/model",
         "its normal matrix, is not finite in float"},
        {"model scale of 2", tri + R"("model": {"scale": [2, 1]}})", "", "/model/scale",
         "expected an array of 3 finite numbers"},
        {"bad normal transform", tri + R"("normal_transform": "inverse"})", "", "/normal_transform",
         "expected one of \"normal-matrix\", \"modelview\", got \"inverse\""},
        // camera
        {"ortho left == right", tri + R"("camera": {"ortho": {"left": 0.5, "right": 0.5}}})", "", "/camera/ortho/right",
         "right must differ from left"},
        {"ortho near == far", tri + R"("camera": {"ortho": {"near": 1, "far": 1}}})", "", "/camera/ortho/far",
         "far must differ from near"},
        {"ortho bottom == top", tri + R"("camera": {"ortho": {"bottom": 1}}})", "", "/camera/ortho/top",
         "top must differ from bottom"},
        {"both projections", tri + R"("camera": {"ortho": {}, "perspective": {}}})", "", "/camera/perspective",
         "not both"},
        {"perspective near 0", tri + R"("camera": {"perspective": {"near": 0}}})", "", "/camera/perspective/near",
         "expected a number > 0, got 0"},
        {"perspective near < 0", tri + R"("camera": {"perspective": {"near": -1}}})", "", "/camera/perspective/near",
         "expected a number > 0, got -1"},
        {"perspective far <= near", tri + R"("camera": {"perspective": {"near": 5, "far": 5}}})", "",
         "/camera/perspective/far", "expected far > near (5), got 5"},
        {"fovy 180", tri + R"("camera": {"perspective": {"fovy": 180}}})", "", "/camera/perspective/fovy",
         "expected a number in (0, 180), got 180"},
        {"aspect 0", tri + R"("camera": {"perspective": {"aspect": 0}}})", "", "/camera/perspective/aspect",
         "expected a number > 0, got 0"},
        {"eye == center", tri + R"("camera": {"look_at": {"eye": [1, 2, 3], "center": [1, 2, 3]}}})", "",
         "/camera/look_at/center", "center equals eye"},
        {"up parallel", tri + R"("camera": {"look_at": {"eye": [0, 5, 0], "center": [0, 0, 0]}}})", "",
         "/camera/look_at/up", "parallel to the view direction"},
        // meshes
        {"mesh without type", R"({"mesh": {"size": 4}})", "", "/mesh/type", "missing required key \"type\""},
        {"misspelt type key", R"({"mesh": {"typ": "gaussian"}})", "", "/mesh/typ", "did you mean \"type\""},
        {"unknown mesh type", R"({"mesh": {"type": "cube"}})", "", "/mesh/type", "got \"cube\""},
        {"key of another mesh type", R"({"mesh": {"type": "deck-triangle", "size": 4}})", "", "/mesh/size",
         "unknown key \"size\" (allowed: type)"},
        {"gaussian size 0", R"({"mesh": {"type": "gaussian", "size": 0}})", "", "/mesh/size",
         "expected an integer in [1, 1000], got 0"},
        {"sphere radius 0", R"({"mesh": {"type": "sphere", "radius": 0}})", "", "/mesh/radius",
         "expected a number > 0, got 0"},
        {"deck normals on a sphere", R"({"mesh": {"type": "sphere", "normals": "deck-vertex"}})", "", "/mesh/normals",
         "normals \"deck-vertex\" do not apply to a sphere mesh"},
        {"file normals on a gaussian", R"({"mesh": {"type": "gaussian", "normals": "file"}})", "", "/mesh/normals",
         "do not apply to a gaussian mesh"},
        {"unknown normals name", R"({"mesh": {"type": "gaussian", "normals": "smooth"}})", "", "/mesh/normals",
         "got \"smooth\""},
        {"file normals without vertex_normals",
         R"({"mesh": {"type": "polygons", "positions": [[0,0,0],[1,0,0],[0,1,0]], "polygons": [[0,1,2]], "normals": "file"}})",
         "", "/mesh/normals", "needs \"vertex_normals\""},
        {"vertex_normals count", R"({"mesh": {"type": "polygons", "positions": [[0,0,0],[1,0,0],[0,1,0]],
             "vertex_normals": [[0,0,1]], "polygons": [[0,1,2]]}})",
         "", "/mesh/vertex_normals", "expected an array of 3 [x, y, z] normals"},
        {"polygon index out of range", R"({"mesh": {"type": "polygons", "positions": [[0,0,0],[1,0,0],[0,1,0]],
             "polygons": [[0,1,3]]}})",
         "", "/mesh/polygons/0/2", "expected a position index in [0, 2], got 3"},
        {"polygon of 2 corners", R"({"mesh": {"type": "polygons", "positions": [[0,0,0],[1,0,0],[0,1,0]],
             "polygons": [[0,1,2], [0,1]]}})",
         "", "/mesh/polygons/1", "expected an array of at least 3 position indices"},
        {"OBJ path with ..", "", "bad/obj-dotdot.json", "/mesh/path", "contains \"..\""},
        {"OBJ absolute path", "", "bad/obj-absolute.json", "/mesh/path", "absolute paths are not allowed"},
        {"OBJ missing", "", "bad/obj-missing.json", "/mesh/path",
         "no such file: \"models/missing.obj\" (looked for \"" + (kScenes / "bad" / "models" / "missing.obj").string() + "\")"},
    };
}

TEST(SceneIo, MalformedInputsNameThePlace) {
    const std::vector<BadCase> cases = BadCases();
    ASSERT_GE(cases.size(), 20u);
    for (const BadCase& c : cases) {
        SCOPED_TRACE(c.label);
        const fs::path file = kScenes / c.file;
        const Result<Scene> r = c.file.empty() ? Parse(c.text) : load_scene(file);
        if (r.ok()) {
            ADD_FAILURE() << "accepted";
            continue;
        }
        EXPECT_EQ(r.error().file, c.file.empty() ? std::string("test.json") : file.string());
        EXPECT_EQ(r.error().place, c.place) << r.error().message();
        EXPECT_NE(r.error().reason.find(c.phrase), std::string::npos)
            << "reason: " << r.error().reason << "\nexpected to contain: " << c.phrase;
    }
}

// check_scene refuses what parse_scene refuses, with the same message, and accepts the rest
// without making a generated mesh.
TEST(SceneIo, CheckSceneGivesParseScenesVerdictWithoutMakingTheMesh) {
    for (const BadCase& c : BadCases()) {
        SCOPED_TRACE(c.label);
        std::string text = c.text;
        if (!c.file.empty()) {
            std::ifstream in(kScenes / c.file, std::ios::binary);
            text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        const Result<Scene> parsed = parse_scene(text, "test.json", kScenes / "good");
        const Result<bool> checked = check_scene(text, "test.json", kScenes / "good");
        ASSERT_FALSE(parsed.ok());
        ASSERT_FALSE(checked.ok());
        EXPECT_EQ(checked.error().message(), parsed.error().message());
    }
    for (const char* name : {"deck-gaussian-40.json", "deck-gaussian-400.json", "deck-triangle.json", "low-sphere.json",
                             "scaled-sphere.json", "scaled-sphere-modelview.json", "sphere-before-scale.json"}) {
        std::ifstream in(kLessonScenes / name, std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const Result<bool> checked = check_scene(text, name, kLessonScenes);
        EXPECT_TRUE(checked.ok()) << name << ": " << (checked.ok() ? "" : checked.error().message());
    }
    // A Gaussian past the polygon limit, and a sphere's bad parameter: refused alike.
    for (const std::string mesh : {R"({"type": "gaussian", "size": 1001})", R"({"type": "gaussian", "size": 40, "normals": "flat"})",
                                   R"({"type": "sphere", "slices": 2})"}) {
        const std::string text = "{\"mesh\": " + mesh + "}";
        const Result<Scene> parsed = parse_scene(text, "test.json", kScenes / "good");
        const Result<bool> checked = check_scene(text, "test.json", kScenes / "good");
        ASSERT_FALSE(parsed.ok()) << mesh;
        ASSERT_FALSE(checked.ok()) << mesh;
        EXPECT_EQ(checked.error().message(), parsed.error().message());
    }
}

// Every file in bad/ is in the table above, and every file in good/ loads.
TEST(SceneIo, FixtureFoldersAreCovered) {
    std::set<std::string> tabled;
    for (const BadCase& c : BadCases()) {
        if (!c.file.empty()) tabled.insert(c.file);
    }
    int bad = 0;
    for (const auto& entry : fs::directory_iterator(kScenes / "bad")) {
        if (entry.path().extension() != ".json") continue;
        ++bad;
        const std::string name = "bad/" + entry.path().filename().string();
        EXPECT_TRUE(tabled.count(name) == 1 || name == "bad/obj-bad-index.json") << name << " is not tested";
        EXPECT_FALSE(load_scene(entry.path()).ok()) << name;
    }
    EXPECT_GE(bad, 6);
    int good = 0;
    for (const auto& entry : fs::directory_iterator(kScenes / "good")) {
        if (entry.path().extension() != ".json") continue;
        ++good;
        const Result<Scene> r = load_scene(entry.path());
        EXPECT_TRUE(r.ok()) << entry.path() << ": " << (r.ok() ? "" : r.error().message());
    }
    EXPECT_GE(good, 4);
}

TEST(SceneIo, SyntaxErrorColumnsCountCharacters) {
    // "é" is two bytes but one column: the stray "x" is at line 2, column 10, then column 14.
    const Result<Scene> r = Parse("{\"name\": \"\xC3\xA9\",\n  \"a\": 1 x}");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "2:10");
    const Result<Scene> s = Parse("{\n\"name\": \"\xC3\xA9\xC3\xA9\" x}");
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().place, "2:14");
    EXPECT_EQ(s.error().message().substr(0, 15), "test.json:2:14:");
}

TEST(SceneIo, DeepNestingIsRefused) {
    std::string deep = "{\"name\": ";
    for (int i = 0; i < 100; ++i) deep += "[";
    for (int i = 0; i < 100; ++i) deep += "]";
    deep += ", \"mesh\": {\"type\": \"deck-triangle\"}}";
    const Result<Scene> r = Parse(deep);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place.substr(0, 9), "/name/0/0");
    EXPECT_NE(r.error().reason.find("nesting deeper than"), std::string::npos) << r.error().reason;
}

// --- OBJ files -----------------------------------------------------------------------------------

TEST(SceneIo, ObjPathResolvesNextToTheSceneFile) {
    const Result<Scene> r = load_scene(kScenes / "good" / "obj-quad.json");
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->mesh.positions.size(), 4u);
    ASSERT_EQ(r->mesh.polygons.size(), 1u);
    EXPECT_EQ(r->mesh.polygons[0].count, 4u);  // polygons are kept, not triangulated
    ASSERT_EQ(r->mesh.vertices.size(), 4u);
    EXPECT_VEC_EQ(r->mesh.vertices[0].normal, glm::vec3(0, 0, 1));  // "file" normals by default
    EXPECT_EQ(r->name, "obj-quad");
}

TEST(SceneIo, ObjErrorsComeBackAsTheyAre) {
    const fs::path scene = kScenes / "bad" / "obj-bad-index.json";
    const Result<Scene> r = load_scene(scene);
    ASSERT_FALSE(r.ok());
    // The OBJ's own file (next to the scene, as the user would type it) and its line.
    EXPECT_EQ(r.error().file, (scene.parent_path() / "models" / "bad-index.obj").generic_string());
    EXPECT_EQ(r.error().place, "line 4") << r.error().message();
}

TEST(SceneIo, ObjSymlinkLeavingTheFolderIsRefused) {
    const fs::path dir = kScratch.fresh_dir("symlink");
    write_under(dir, "outside/quad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write_under(dir, "scenes/inside/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    fs::create_directory_symlink(dir / "outside", dir / "scenes" / "escape");
    fs::create_directory_symlink(dir / "scenes" / "inside", dir / "scenes" / "alias");

    const fs::path bad = write_under(dir, "scenes/bad.json", R"({"mesh": {"type": "obj", "path": "escape/quad.obj", "normals": "average"}})");
    const Result<Scene> r = load_scene(bad);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().place, "/mesh/path");
    EXPECT_NE(r.error().reason.find("leaves the scene file's folder through a symbolic link"), std::string::npos)
        << r.error().reason;

    // A link that stays inside the folder is fine.
    const fs::path good = write_under(dir, "scenes/good.json", R"({"mesh": {"type": "obj", "path": "alias/tri.obj", "normals": "average"}})");
    const Result<Scene> g = load_scene(good);
    ASSERT_TRUE(g.ok()) << g.error().message();
    EXPECT_EQ(g->mesh.polygons.size(), 1u);
}

// --- Files ---------------------------------------------------------------------------------------

TEST(SceneIo, UnreadableFilesAreClearErrors) {
    const fs::path missing = kScenes / "no-such-scene.json";
    const Result<Scene> m = load_scene(missing);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().file, missing.string());
    EXPECT_EQ(m.error().place, "");
    EXPECT_NE(m.error().reason.find("no such file"), std::string::npos) << m.error().reason;

    const Result<Scene> d = load_scene(kScenes / "good");
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.error().reason.find("is a folder, not a file; give a scene file (.json)"), std::string::npos) << d.error().reason;

    // One byte over the cap (a sparse file: nothing is written or read).
    const fs::path dir = kScratch.fresh_dir("large");
    const fs::path big = write_under(dir, "big.json", "");
    fs::resize_file(big, kMaxSceneFileBytes + 1);
    const Result<Scene> b = load_scene(big);
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error().reason.find("the limit is 64 MiB"), std::string::npos) << b.error().reason;

    const fs::path ok = write_under(dir, "ok.json", WithTriangle(""));
    EXPECT_TRUE(load_scene(ok).ok());
    fs::remove(big);  // sparse, but 64 MiB to anything that copies the scratch folder
}

// --- The deck's scenes ---------------------------------------------------------------------------

TEST(SceneDeck, GaussianSceneIsTheDecks) {
    const Scene s = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    EXPECT_EQ(s.viewport.width, 800);
    EXPECT_EQ(s.viewport.height, 800);
    EXPECT_VEC_EQ(s.clear_color, glm::vec4(1, 1, 1, 1));
    EXPECT_TRUE(s.depth_test);
    EXPECT_FALSE(s.normalize);
    EXPECT_PRED_FORMAT2(MatEq, s.camera.modelview(), look_at({1.5f, 0.75f, 1.0f}, {0, 0, 0}, {0, 1, 0}));
    EXPECT_PRED_FORMAT2(MatEq, s.camera.projection(s.viewport), ortho(-2.5f, 2.5f, -2.5f, 2.5f, -4.5f, 4.5f));
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_PRED_FORMAT3(Vec4Near, s.lights[0].position, kDeckLightEye, 1e-6f);  // stored in eye space
    EXPECT_VEC_EQ(s.lights[0].ambient, glm::vec4(0, 0, 0, 1));
    EXPECT_VEC_EQ(s.lights[0].diffuse, glm::vec4(1, 1, 1, 1));
    EXPECT_VEC_EQ(s.lights[0].specular, glm::vec4(1, 1, 1, 1));
    EXPECT_VEC_EQ(s.material.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    EXPECT_VEC_EQ(s.material.diffuse, glm::vec4(0.5f, 0.5f, 0.8f, 1.0f));
    EXPECT_VEC_EQ(s.material.specular, glm::vec4(1, 1, 1, 1));
    EXPECT_VEC_EQ(s.material.emission, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(s.material.shininess, 100.0f);
    EXPECT_EQ(s.shading.method, Method::gouraud);
    ExpectSameMesh(s.mesh, make_gaussian(40, NormalOption::deck_vertex));
    EXPECT_EQ(deck_gaussian_scene(5, NormalOption::deck_face, Method::flat).shading.method, Method::flat);
}

TEST(SceneDeck, TriangleSceneSettings) {
    const Scene s = deck_triangle_scene(Method::phong);
    EXPECT_EQ(s.viewport.width, 16);
    EXPECT_EQ(s.viewport.height, 12);
    EXPECT_PRED_FORMAT2(MatEq, s.camera.modelview(), kIdentity);
    EXPECT_PRED_FORMAT2(MatEq, s.camera.projection(s.viewport), ortho(0, 1, 0, 1, -1, 1));
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_VEC_EQ(s.lights[0].position, glm::vec4(0.3f, 0.4f, 1.0f, 0.0f));
    EXPECT_VEC_EQ(s.material.diffuse, glm::vec4(0.9f, 0.5f, 0.2f, 1.0f));
    EXPECT_VEC_EQ(s.material.specular, glm::vec4(0.6f, 0.6f, 0.6f, 1.0f));
    EXPECT_EQ(s.material.shininess, 20.0f);
    EXPECT_VEC_EQ(s.clear_color, glm::vec4(1, 1, 1, 1));
    EXPECT_FALSE(s.depth_test);
    EXPECT_EQ(s.shading.method, Method::phong);
    ExpectSameMesh(s.mesh, make_deck_triangle());
}

TEST(SceneDeck, Gaussian40FileEqualsCpp) {
    const Result<Scene> r = load_scene(kLessonScenes / "deck-gaussian-40.json");
    ASSERT_TRUE(r.ok()) << r.error().message();
    ExpectSameScene(*r, deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud));
}

TEST(SceneDeck, Gaussian400FileEqualsCpp) {
    const Result<Scene> r = load_scene(kLessonScenes / "deck-gaussian-400.json");
    ASSERT_TRUE(r.ok()) << r.error().message();
    ExpectSameScene(*r, deck_gaussian_scene(400, NormalOption::deck_vertex, Method::gouraud));
}

TEST(SceneDeck, TriangleFileEqualsCpp) {
    const Result<Scene> r = load_scene(kLessonScenes / "deck-triangle.json");
    ASSERT_TRUE(r.ok()) << r.error().message();
    ExpectSameScene(*r, deck_triangle_scene(Method::gouraud));
}

TEST(SceneDeck, EnumNamesRoundTrip) {
    for (Method v : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        Method back{};
        EXPECT_TRUE(parse_method(to_string(v), &back));
        EXPECT_EQ(back, v);
    }
    for (FlatVertex v : {FlatVertex::last, FlatVertex::first, FlatVertex::centroid}) {
        FlatVertex back{};
        EXPECT_TRUE(parse_flat_vertex(to_string(v), &back));
        EXPECT_EQ(back, v);
    }
    for (Interpolation v : {Interpolation::perspective, Interpolation::screen_linear}) {
        Interpolation back{};
        EXPECT_TRUE(parse_interpolation(to_string(v), &back));
        EXPECT_EQ(back, v);
    }
    for (PolygonFill v : {PolygonFill::fan, PolygonFill::scanline}) {
        PolygonFill back{};
        EXPECT_TRUE(parse_polygon_fill(to_string(v), &back));
        EXPECT_EQ(back, v);
    }
    for (LightingForm v : {LightingForm::fixed_function, LightingForm::deck_shader, LightingForm::deck_shader_clamped}) {
        LightingForm back{};
        EXPECT_TRUE(parse_lighting_form(to_string(v), &back));
        EXPECT_EQ(back, v);
    }
    for (NormalTransform v : {NormalTransform::normal_matrix, NormalTransform::modelview}) {
        NormalTransform back{};
        EXPECT_TRUE(parse_normal_transform(to_string(v), &back));
        EXPECT_EQ(back, v);
    }
    EXPECT_STREQ(to_string(NormalTransform::normal_matrix), "normal-matrix");
    EXPECT_STREQ(to_string(Interpolation::screen_linear), "screen-linear");
    EXPECT_STREQ(to_string(LightingForm::deck_shader_clamped), "deck-shader-clamped");
    Method m = Method::phong;
    EXPECT_FALSE(parse_method("Gouraud", &m));  // names are case-sensitive
    EXPECT_EQ(m, Method::phong);                // and a failed parse leaves the output alone
    EXPECT_FALSE(parse_lighting_form("fixed_function", nullptr));
}

TEST(SceneIo, WorldLightKeepsWhatTheFileSaid) {
    // The OpenGL reference re-issues world-space values under its own gluLookAt, as the deck's init().
    const Scene s = ParseOk(WithTriangle(
        R"("camera": {"look_at": {"eye": [0, 0, 5]}}, "lights": [{"position": [1, 2, 3, 1], "spot_direction": [0, -1, 0]},)"
        R"( {"space": "eye", "position": [0, 0, 1, 0]}])"));
    ASSERT_EQ(s.lights.size(), 2u);
    ASSERT_TRUE(s.lights[0].world_position.has_value());
    EXPECT_EQ(*s.lights[0].world_position, glm::vec4(1, 2, 3, 1));
    EXPECT_EQ(*s.lights[0].world_spot_direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[0].position, glm::vec4(1, 2, -2, 1));  // translated by -eye
    EXPECT_FALSE(s.lights[1].world_position.has_value());
    EXPECT_FALSE(s.lights[1].world_spot_direction.has_value());
}

}  // namespace
}  // namespace shadestep
