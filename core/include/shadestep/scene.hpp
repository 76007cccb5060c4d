// A scene: everything the deck's JOGL programs set with GL calls, named in the calls' own terms,
// plus how the core shades it. Built from a JSON file by scene_io.hpp.
#pragma once

#include "shadestep/camera.hpp"
#include "shadestep/color.hpp"
#include "shadestep/lighting.hpp"
#include "shadestep/mesh.hpp"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shadestep {

enum class Method {
    flat,     // one evaluation per polygon (glShadeModel(GL_FLAT))
    gouraud,  // lighting at the vertices, I interpolated along edges then the scanline (GL_SMOOTH)
    phong,    // N interpolated along edges then the scanline, renormalized, lit per pixel (the deck's GLSL)
    color,    // plain attribute interpolation: colour = object position (the deck's vertex_color shader)
};
bool parse_method(const std::string& name, Method* out);  // "flat", "gouraud", "phong", "color"
const char* to_string(Method method);

// Where flat shading evaluates the model.
enum class FlatVertex {
    last,      // the provoking vertex, OpenGL's default (GL_LAST_VERTEX_CONVENTION) - the default here
    first,     // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)
    centroid,  // the deck's "centro de massa": centroid position, normalized mean of the corner normals
};
bool parse_flat_vertex(const std::string& name, FlatVertex* out);  // "last", "first", "centroid"
const char* to_string(FlatVertex v);

enum class Interpolation {
    perspective,    // OpenGL: attributes perspective-correct (a no-op under glOrtho, where w = 1)
    screen_linear,  // the deck's formulas taken literally in window space
};
bool parse_interpolation(const std::string& name, Interpolation* out);  // "perspective", "screen-linear"
const char* to_string(Interpolation v);

enum class PolygonFill {
    fan,       // polygons with more than 3 corners become triangle fans first, as Mesa draws GL_POLYGON
    scanline,  // the deck's algorithm on the whole convex polygon (its shading then depends on orientation)
};
bool parse_polygon_fill(const std::string& name, PolygonFill* out);  // "fan", "scanline"
const char* to_string(PolygonFill v);

bool parse_lighting_form(const std::string& name, LightingForm* out);  // "fixed-function", "deck-shader", "deck-shader-clamped"
const char* to_string(LightingForm v);

struct Camera {
    // gluLookAt
    glm::vec3 eye{0, 0, 0};
    glm::vec3 center{0, 0, -1};
    glm::vec3 up{0, 1, 0};
    // Projection: glOrtho or gluPerspective.
    bool perspective = false;
    float left = -1, right = 1, bottom = -1, top = 1;  // glOrtho
    float fovy = 60;                                   // gluPerspective, degrees
    float aspect = 0;                                  // 0: viewport width/height
    float near_val = -1, far_val = 1;                  // both projections

    glm::mat4 modelview() const;                         // look_at(eye, center, up)
    glm::mat4 projection(const Viewport& viewport) const;
};

// How normals reach eye space.
enum class NormalTransform {
    normal_matrix,  // OpenGL: the normal matrix, inverse transpose of the modelview's 3x3 (gl_NormalMatrix)
    modelview,      // the mistake: the modelview's 3x3 itself, as a vertex shader writing
                    // (gl_ModelViewMatrix * vec4(gl_Normal, 0.0)).xyz does (no fixed-function counterpart)
};
bool parse_normal_transform(const std::string& name, NormalTransform* out);  // "normal-matrix", "modelview"
const char* to_string(NormalTransform v);

// The model transform a program issues after gluLookAt and glLightfv, before drawing:
// glTranslatef(translate), then glScalef(scale), so the modelview is look_at * T * S.
// Identity by default (no call).
struct ModelTransform {
    glm::vec3 translate{0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f, 1.0f, 1.0f};
    bool identity() const { return translate == glm::vec3(0.0f) && scale == glm::vec3(1.0f); }
};
// `m` * T * S as Mesa's glTranslatef and glScalef change the current matrix (_math_matrix_translate:
// column 3 += x col0 + y col1 + z col2; _math_matrix_scale: column i *= s_i).
glm::mat4 apply_model_transform(const glm::mat4& m, const ModelTransform& model);

struct ShadingOptions {
    Method method = Method::gouraud;
    FlatVertex flat_vertex = FlatVertex::last;
    Interpolation interpolation = Interpolation::perspective;
    LightingForm lighting = LightingForm::fixed_function;
    PolygonFill polygon_fill = PolygonFill::fan;
};

// A vertex moved on screen (a drag on the stage, `--vertex K=X,Y`): mesh position `position` is
// drawn at window (x, y) in pixels instead of where the camera puts it (shadestep/vertex_move.hpp).
struct WindowOverride {
    std::uint32_t position = 0;  // into Mesh::positions
    float x = 0, y = 0;          // window coordinates, origin bottom-left
    bool operator==(const WindowOverride&) const = default;
};

struct Scene {
    std::string name;                      // file name or generator name, for messages and captions
    Viewport viewport{0, 0, 800, 800};
    Camera camera;
    std::vector<Light> lights;             // EYE space (positions multiplied by the modelview at glLightfv)
    LightModel light_model;
    Material material;
    Mesh mesh;
    glm::vec4 clear_color{0, 0, 0, 0};     // glClearColor
    bool depth_test = false;               // glEnable(GL_DEPTH_TEST); GL_LESS, cleared to 1.0
    bool normalize = false;                // glEnable(GL_NORMALIZE)
    ModelTransform model;                  // glTranslatef / glScalef after the lights are set
    NormalTransform normal_transform = NormalTransform::normal_matrix;
    ShadingOptions shading;
    std::vector<WindowOverride> window_overrides;  // moved vertices, by position (none: the camera's geometry)
};

// The modelview the vertices are drawn with: the camera's, then the model transform. (Lights are
// stored in eye space under the camera's modelview alone, as glLightfv is called before the model
// transform.)
glm::mat4 scene_modelview(const Scene& scene);
// The matrix applied to every glNormal: normal_matrix(scene_modelview) for OpenGL, or the
// modelview's 3x3 under NormalTransform::modelview.
glm::mat3 scene_normal_matrix(const Scene& scene);

// The deck's scene: Gaussian createMatrix(size) with the given normals, gluLookAt(1.5,0.75,1, 0,0,0,
// 0,1,0), glOrtho(-2.5,2.5,-2.5,2.5,-4.5,4.5), light 0 at (1,1.5,-0.5,1) with black ambient and white
// diffuse/specular, material diffuse (0.5,0.5,0.8,1), specular white, shininess 100, white background,
// depth test on, 800x800.
Scene deck_gaussian_scene(int size, NormalOption normals, Method method);

// The deck's Gouraud-figure triangle on a 16x12 pixel grid (glOrtho(0,1,0,1,-1,1)), one directional
// light, distinct vertex normals so I1, I2, I3 differ.
Scene deck_triangle_scene(Method method);

}  // namespace shadestep
