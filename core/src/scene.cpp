// Scene enums by their file names, the camera's GL matrices, and the deck's two scenes.
#include "shadestep/scene.hpp"

#include <string>

namespace shadestep {

namespace {

// One table per enum keeps parse_* and to_string from drifting apart.
template <class E>
struct EnumName {
    E value;
    const char* name;
};

constexpr EnumName<Method> kMethodNames[] = {
    {Method::flat, "flat"},
    {Method::gouraud, "gouraud"},
    {Method::phong, "phong"},
    {Method::color, "color"},
};
constexpr EnumName<FlatVertex> kFlatVertexNames[] = {
    {FlatVertex::last, "last"},
    {FlatVertex::first, "first"},
    {FlatVertex::centroid, "centroid"},
};
constexpr EnumName<Interpolation> kInterpolationNames[] = {
    {Interpolation::perspective, "perspective"},
    {Interpolation::screen_linear, "screen-linear"},
};
constexpr EnumName<PolygonFill> kPolygonFillNames[] = {
    {PolygonFill::fan, "fan"},
    {PolygonFill::scanline, "scanline"},
};
constexpr EnumName<LightingForm> kLightingFormNames[] = {
    {LightingForm::fixed_function, "fixed-function"},
    {LightingForm::deck_shader, "deck-shader"},
    {LightingForm::deck_shader_clamped, "deck-shader-clamped"},
    {LightingForm::phong_reflection, "phong-reflection"},
};
constexpr EnumName<NormalTransform> kNormalTransformNames[] = {
    {NormalTransform::normal_matrix, "normal-matrix"},
    {NormalTransform::modelview, "modelview"},
};

template <class E, std::size_t N>
bool parse_by_table(const EnumName<E> (&table)[N], const std::string& name, E* out) {
    for (const EnumName<E>& entry : table) {
        if (name == entry.name) {
            if (out != nullptr) *out = entry.value;
            return true;
        }
    }
    return false;
}

template <class E, std::size_t N>
const char* name_by_table(const EnumName<E> (&table)[N], E value) {
    for (const EnumName<E>& entry : table) {
        if (entry.value == value) return entry.name;
    }
    return "?";
}

}  // namespace

bool parse_method(const std::string& name, Method* out) { return parse_by_table(kMethodNames, name, out); }
const char* to_string(Method method) { return name_by_table(kMethodNames, method); }

bool parse_flat_vertex(const std::string& name, FlatVertex* out) { return parse_by_table(kFlatVertexNames, name, out); }
const char* to_string(FlatVertex v) { return name_by_table(kFlatVertexNames, v); }

bool parse_interpolation(const std::string& name, Interpolation* out) {
    return parse_by_table(kInterpolationNames, name, out);
}
const char* to_string(Interpolation v) { return name_by_table(kInterpolationNames, v); }

bool parse_polygon_fill(const std::string& name, PolygonFill* out) {
    return parse_by_table(kPolygonFillNames, name, out);
}
const char* to_string(PolygonFill v) { return name_by_table(kPolygonFillNames, v); }

bool parse_lighting_form(const std::string& name, LightingForm* out) {
    return parse_by_table(kLightingFormNames, name, out);
}
const char* to_string(LightingForm v) { return name_by_table(kLightingFormNames, v); }

bool parse_normal_transform(const std::string& name, NormalTransform* out) {
    return parse_by_table(kNormalTransformNames, name, out);
}
const char* to_string(NormalTransform v) { return name_by_table(kNormalTransformNames, v); }

// --- Model transform ---------------------------------------------------------------------------

glm::mat4 apply_model_transform(const glm::mat4& m, const ModelTransform& model) {
    glm::mat4 r = m;  // r[column][row]
    // glTranslatef: Mesa's _math_matrix_translate, column 3 += x col0 + y col1 + z col2 (as look_at).
    const glm::vec3 t = model.translate;
    if (t != glm::vec3(0.0f)) {
        for (int i = 0; i < 4; ++i) r[3][i] = r[0][i] * t.x + r[1][i] * t.y + r[2][i] * t.z + r[3][i];
    }
    // glScalef: Mesa's _math_matrix_scale, column i times s_i.
    for (int c = 0; c < 3; ++c) r[c] *= model.scale[c];
    return r;
}

glm::mat4 scene_modelview(const Scene& scene) {
    const glm::mat4 camera = scene.camera.modelview();
    return scene.model.identity() ? camera : apply_model_transform(camera, scene.model);
}

glm::mat3 scene_normal_matrix(const Scene& scene) {
    const glm::mat4 mv = scene_modelview(scene);
    return scene.normal_transform == NormalTransform::modelview ? glm::mat3(mv) : normal_matrix(mv);
}

// --- Camera ------------------------------------------------------------------------------------

glm::mat4 Camera::modelview() const { return look_at(eye, center, up); }

glm::mat4 Camera::projection(const Viewport& viewport) const {
    if (!perspective) return ortho(left, right, bottom, top, near_val, far_val);
    // gluPerspective's aspect; 0 means the viewport's width/height, as programs usually pass.
    float a = aspect;
    if (a <= 0.0f) a = viewport.height > 0 ? float(viewport.width) / float(viewport.height) : 1.0f;
    return shadestep::perspective(fovy, a, near_val, far_val);  // the member `perspective` hides it
}

// --- The deck's scenes -------------------------------------------------------------------------

Scene deck_gaussian_scene(int size, NormalOption normals, Method method) {
    Scene scene;
    scene.name = "deck Gaussian " + std::to_string(size) + "x" + std::to_string(size) + ", " +
                 to_string(normals) + " normals, " + to_string(method);
    scene.viewport = Viewport{0, 0, 800, 800, 0.0f, 1.0f};

    // init(): glClearColor(1,1,1,1); glEnable(GL_DEPTH_TEST)
    scene.clear_color = {1.0f, 1.0f, 1.0f, 1.0f};
    scene.depth_test = true;
    scene.normalize = false;  // the deck never enables GL_NORMALIZE

    // init(): gluLookAt(1.5, 0.75, 1.0, 0, 0, 0, 0, 1, 0) on the identity modelview
    scene.camera.eye = {1.5f, 0.75f, 1.0f};
    scene.camera.center = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 1.0f, 0.0f};
    // init(): glOrtho(-2.5, 2.5, -2.5, 2.5, -4.5, 4.5) on the identity projection
    scene.camera.perspective = false;
    scene.camera.left = -2.5f;
    scene.camera.right = 2.5f;
    scene.camera.bottom = -2.5f;
    scene.camera.top = 2.5f;
    scene.camera.near_val = -4.5f;
    scene.camera.far_val = 4.5f;

    // lighting(): glLightfv(GL_LIGHT0, GL_POSITION, {1, 1.5, -0.5, 1}) while the modelview holds the
    // lookAt matrix, so GL stores the position in eye space. GL_SPOT_DIRECTION is never set: it
    // keeps its initial eye-space (0,0,-1).
    Light light0;
    light0.world_position = glm::vec4(1.0f, 1.5f, -0.5f, 1.0f);
    light0.position = light_position_to_eye(scene.camera.modelview(), *light0.world_position);
    light0.ambient = {0.0f, 0.0f, 0.0f, 1.0f};   // black
    light0.diffuse = {1.0f, 1.0f, 1.0f, 1.0f};   // white
    light0.specular = {1.0f, 1.0f, 1.0f, 1.0f};  // white
    scene.lights = {light0};
    scene.light_model = LightModel{};  // GL defaults: ambient (0.2,0.2,0.2,1), infinite viewer

    // display(): glMaterialfv(GL_FRONT, GL_DIFFUSE / GL_SPECULAR), glMaterialf(GL_SHININESS);
    // ambient and emission keep GL's defaults.
    scene.material = Material{};
    scene.material.diffuse = {0.5f, 0.5f, 0.8f, 1.0f};
    scene.material.specular = {1.0f, 1.0f, 1.0f, 1.0f};
    scene.material.shininess = 100.0f;

    // display(): createMatrix(size), calculateNormal(m), the triangle strips
    scene.mesh = make_gaussian(size, normals);
    scene.shading = ShadingOptions{};
    scene.shading.method = method;
    return scene;
}

Scene deck_triangle_scene(Method method) {
    Scene scene;
    scene.name = std::string("deck triangle, ") + to_string(method);
    scene.viewport = Viewport{0, 0, 16, 12, 0.0f, 1.0f};
    scene.clear_color = {1.0f, 1.0f, 1.0f, 1.0f};
    scene.depth_test = false;
    scene.normalize = false;

    // Identity modelview (gluLookAt from the origin down -z), glOrtho(0, 1, 0, 1, -1, 1).
    scene.camera.eye = {0.0f, 0.0f, 0.0f};
    scene.camera.center = {0.0f, 0.0f, -1.0f};
    scene.camera.up = {0.0f, 1.0f, 0.0f};
    scene.camera.perspective = false;
    scene.camera.left = 0.0f;
    scene.camera.right = 1.0f;
    scene.camera.bottom = 0.0f;
    scene.camera.top = 1.0f;
    scene.camera.near_val = -1.0f;
    scene.camera.far_val = 1.0f;

    // One directional light, given in eye space; LIGHT0's white diffuse and specular.
    Light light0;
    light0.position = {0.3f, 0.4f, 1.0f, 0.0f};
    light0.diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
    light0.specular = {1.0f, 1.0f, 1.0f, 1.0f};
    scene.lights = {light0};
    scene.light_model = LightModel{};

    scene.material = Material{};
    scene.material.diffuse = {0.9f, 0.5f, 0.2f, 1.0f};
    scene.material.specular = {0.6f, 0.6f, 0.6f, 1.0f};
    scene.material.shininess = 20.0f;

    scene.mesh = make_deck_triangle();
    scene.shading = ShadingOptions{};
    scene.shading.method = method;
    return scene;
}

}  // namespace shadestep
