// The scene-file reader: JSON text -> a validated Scene, or one InputError naming the place.
//
// strict_json (shared with the lesson reader) parses the text into a DOM, with every syntax
// error at its LINE:COL and every other error at its JSON pointer, and provides the walker. This
// file reads the DOM against the scene format: every object lists its allowed keys, every number
// is checked for type, finiteness and range. Errors are thrown as strict_json::Failure and turned
// into a Result at the two entry points; no exception leaves them.
#include "shadestep/scene_io.hpp"

#include "shadestep/json_file.hpp"
#include "strict_json.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace shadestep {

namespace fs = std::filesystem;

namespace {

using json = nlohmann::json;

constexpr int kMaxLights = 8;            // GL_MAX_LIGHTS
constexpr int kMaxViewportSize = 16384;  // width and height
constexpr int kMaxViewportOffset = 16384;  // x, y >= 0: the window is (x + width) x (y + height)

using strict_json::Context;
using strict_json::Failure;
using strict_json::Fields;
using strict_json::Node;
using strict_json::describe;
using strict_json::join;
using strict_json::number_text;
using strict_json::json_quoted;
using strict_json::read_bool;
using strict_json::read_enum;
using strict_json::read_integer;
using strict_json::read_string;

json parse_json(const std::string& text, const std::string& file, const Limits& limits) {
    strict_json::ParseLimits parse_limits;
    parse_limits.max_array = std::max<std::size_t>({limits.max_polygons, limits.max_positions, 16});
    parse_limits.array_limit_reason = "the limit is " + std::to_string(parse_limits.max_array) +
                                      " polygons or positions per mesh (--max-polygons raises it)";
    return strict_json::parse(text, file, parse_limits);
}

// --- Scalars -------------------------------------------------------------------------------------

// A closed, open or half-open interval, and how to say it.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false;
    bool hi_open = false;

    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string text() const {
        const bool lo_inf = std::isinf(lo);
        const bool hi_inf = std::isinf(hi);
        if (lo_inf && hi_inf) return "";
        if (hi_inf) return std::string(lo_open ? " > " : " >= ") + number_text(lo);
        if (lo_inf) return std::string(hi_open ? " < " : " <= ") + number_text(hi);
        return std::string(" in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
               (hi_open ? ")" : "]");
    }
};
constexpr Range kAny{};
constexpr Range kUnit{0.0, 1.0, false, false};
constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false};
constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, false};

float read_float(const Node& n, const Range& range = kAny) {
    const json& v = n.value();
    const std::string expected = "expected a" + std::string(range.text().empty() ? " finite" : "") + " number" + range.text();
    if (!v.is_number()) n.fail(expected + ", got " + describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max())) {
        n.fail("expected a finite number, got " + describe(v) + " (beyond the range of a float)");
    }
    if (!range.contains(d)) n.fail(expected + ", got " + describe(v));
    return static_cast<float>(d);
}

int read_int(const Node& n, int lo, int hi) { return static_cast<int>(read_integer(n, lo, hi)); }

// --- Vectors and colours ------------------------------------------------------------------------

std::vector<float> read_numbers(const Node& n, std::size_t min, std::size_t max, const std::string& what,
                                const Range& range = kAny) {
    n.expect_array(min, max, what);
    std::vector<float> out;
    out.reserve(n.value().size());
    for (std::size_t i = 0; i < n.value().size(); ++i) out.push_back(read_float(n.element(i), range));
    return out;
}

glm::vec3 read_vec3(const Node& n) {
    const std::vector<float> v = read_numbers(n, 3, 3, "an array of 3 finite numbers");
    return {v[0], v[1], v[2]};
}

glm::vec4 read_vec4(const Node& n, const std::string& what) {
    const std::vector<float> v = read_numbers(n, 4, 4, what);
    return {v[0], v[1], v[2], v[3]};
}

// [r, g, b] (alpha 1) or [r, g, b, a].
glm::vec4 read_color(const Node& n, const Range& range = kAny) {
    const std::string what = range.text().empty() ? "an array of 3 or 4 finite numbers (r, g, b[, a])"
                                                  : "an array of 3 or 4 numbers" + range.text() + " (r, g, b[, a])";
    const std::vector<float> v = read_numbers(n, 3, 4, what, range);
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::mat4& m) { return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]); }

// Appended piece by piece: gcc 12 at -O3 reports a false -Wrestrict inside the inlined
// `const char* + std::string&&` of one long expression (under -Werror it stops a Release build).
std::string vec_text(const glm::vec3& v) {
    std::string text = "(";
    text += number_text(v.x);
    text += ", ";
    text += number_text(v.y);
    text += ", ";
    text += number_text(v.z);
    text += ")";
    return text;
}

// --- Sections ------------------------------------------------------------------------------------

Viewport read_viewport(const Node& node) {
    const Fields f(node, {"x", "y", "width", "height", "depth_range"});
    Viewport vp{0, 0, 800, 800, 0.0f, 1.0f};
    if (auto n = f.get("x")) vp.x = read_int(*n, 0, kMaxViewportOffset);
    if (auto n = f.get("y")) vp.y = read_int(*n, 0, kMaxViewportOffset);
    if (auto n = f.get("width")) vp.width = read_int(*n, 1, kMaxViewportSize);
    if (auto n = f.get("height")) vp.height = read_int(*n, 1, kMaxViewportSize);
    if (auto n = f.get("depth_range")) {
        const std::vector<float> d = read_numbers(*n, 2, 2, "an array of 2 numbers in [0, 1] (near, far)", kUnit);
        vp.depth_near = d[0];
        vp.depth_far = d[1];
    }
    return vp;
}

void read_look_at(const Node& node, Camera* camera) {
    const Fields f(node, {"eye", "center", "up"});
    if (auto n = f.get("eye")) camera->eye = read_vec3(*n);
    if (auto n = f.get("center")) camera->center = read_vec3(*n);
    if (auto n = f.get("up")) camera->up = read_vec3(*n);

    const glm::dvec3 view = glm::dvec3(camera->center) - glm::dvec3(camera->eye);
    const glm::dvec3 up = glm::dvec3(camera->up);
    if (view == glm::dvec3(0.0)) {
        node.fail_at("center", "center equals eye " + vec_text(camera->eye) + ": gluLookAt has no view direction");
    }
    if (glm::length(glm::cross(view, up)) <= 1e-6 * glm::length(view) * glm::length(up)) {
        node.fail_at("up", "up " + vec_text(camera->up) + " is zero or parallel to the view direction (center - eye)");
    }
}

void read_ortho(const Node& node, Camera* camera) {
    const Fields f(node, {"left", "right", "bottom", "top", "near", "far"});
    camera->perspective = false;
    camera->left = -1.0f;
    camera->right = 1.0f;
    camera->bottom = -1.0f;
    camera->top = 1.0f;
    camera->near_val = -1.0f;
    camera->far_val = 1.0f;
    if (auto n = f.get("left")) camera->left = read_float(*n);
    if (auto n = f.get("right")) camera->right = read_float(*n);
    if (auto n = f.get("bottom")) camera->bottom = read_float(*n);
    if (auto n = f.get("top")) camera->top = read_float(*n);
    if (auto n = f.get("near")) camera->near_val = read_float(*n);
    if (auto n = f.get("far")) camera->far_val = read_float(*n);
    // glOrtho raises GL_INVALID_VALUE for these.
    if (camera->left == camera->right) {
        node.fail_at("right", "right must differ from left (both are " + number_text(camera->left) + ")");
    }
    if (camera->bottom == camera->top) {
        node.fail_at("top", "top must differ from bottom (both are " + number_text(camera->top) + ")");
    }
    if (camera->near_val == camera->far_val) {
        node.fail_at("far", "far must differ from near (both are " + number_text(camera->far_val) + ")");
    }
}

void read_perspective(const Node& node, Camera* camera) {
    const Fields f(node, {"fovy", "aspect", "near", "far"});
    camera->perspective = true;
    camera->fovy = 60.0f;
    camera->aspect = 0.0f;
    camera->near_val = 0.1f;
    camera->far_val = 100.0f;
    if (auto n = f.get("fovy")) camera->fovy = read_float(*n, Range{0.0, 180.0, true, true});
    if (auto n = f.get("aspect")) camera->aspect = read_float(*n, kPositive);
    if (auto n = f.get("near")) camera->near_val = read_float(*n, kPositive);
    if (auto n = f.get("far")) camera->far_val = read_float(*n);
    if (!(camera->far_val > camera->near_val)) {
        node.fail_at("far", "expected far > near (" + number_text(camera->near_val) + "), got " +
                                number_text(camera->far_val));
    }
}

// With neither "ortho" nor "perspective" the projection is OpenGL's initial GL_PROJECTION, the
// identity, which is glOrtho(-1, 1, -1, 1, 1, -1) (note near = 1, far = -1).
void set_identity_projection(Camera* camera) {
    camera->perspective = false;
    camera->left = -1.0f;
    camera->right = 1.0f;
    camera->bottom = -1.0f;
    camera->top = 1.0f;
    camera->near_val = 1.0f;
    camera->far_val = -1.0f;
}

Camera read_camera(const std::optional<Node>& node) {
    Camera camera;  // gluLookAt defaults: identity modelview
    set_identity_projection(&camera);
    if (!node) return camera;
    const Fields f(*node, {"look_at", "ortho", "perspective"});
    if (auto n = f.get("look_at")) read_look_at(*n, &camera);
    if (f.has("ortho") && f.has("perspective")) {
        node->fail_at("perspective", "give \"ortho\" or \"perspective\", not both");
    }
    if (auto n = f.get("ortho")) read_ortho(*n, &camera);
    if (auto n = f.get("perspective")) read_perspective(*n, &camera);
    if (f.has("look_at") && !finite(camera.modelview())) {
        node->fail_at("look_at", "the gluLookAt matrix is not finite in float (values too large)");
    }
    return camera;
}

// glTranslatef(translate); glScalef(scale) after the lights, before drawing.
ModelTransform read_model(const Node& node, const Camera& camera) {
    const Fields f(node, {"translate", "scale"});
    ModelTransform model;
    if (auto n = f.get("translate")) model.translate = read_vec3(*n);
    if (auto n = f.get("scale")) {
        model.scale = read_vec3(*n);
        for (int i = 0; i < 3; ++i) {
            if (model.scale[i] == 0.0f) {
                n->element(std::size_t(i)).fail("a scale factor must not be 0 (the modelview would have no inverse, "
                                                 "so no normal matrix)");
            }
        }
    }
    const glm::mat4 mv = apply_model_transform(camera.modelview(), model);
    const glm::mat3 nm = normal_matrix(mv);
    if (!finite(mv) || !finite(nm[0]) || !finite(nm[1]) || !finite(nm[2])) {
        node.fail("the modelview times the model transform, or its normal matrix, is not finite in float (values too "
                  "large or too small)");
    }
    return model;
}

// One glLight, converted to eye space the way glLightfv does it under the camera's modelview.
Light read_light(const Node& node, int index, const glm::mat4& modelview) {
    const Fields f(node, {"position", "ambient", "diffuse", "specular", "spot_direction", "spot_exponent",
                          "spot_cutoff", "attenuation", "space"});
    Light light;  // LIGHT0's defaults
    if (index > 0) {
        light.diffuse = {0.0f, 0.0f, 0.0f, 1.0f};
        light.specular = {0.0f, 0.0f, 0.0f, 1.0f};
    }
    bool world = true;
    if (auto n = f.get("space")) {
        const std::string s = read_string(*n);
        if (s == "eye") world = false;
        else if (s != "world") n->fail("expected one of \"world\", \"eye\", got " + json_quoted(s));
    }
    if (auto n = f.get("position")) {
        light.position = read_vec4(*n, "an array of 4 finite numbers (x, y, z, w; w = 0: directional)");
        if (world) {
            light.world_position = light.position;
            light.position = light_position_to_eye(modelview, light.position);
        }
        if (!finite(light.position)) n->fail("the position is not finite in float after the modelview transform");
    }
    if (auto n = f.get("ambient")) light.ambient = read_color(*n);
    if (auto n = f.get("diffuse")) light.diffuse = read_color(*n);
    if (auto n = f.get("specular")) light.specular = read_color(*n);
    if (auto n = f.get("spot_exponent")) light.spot_exponent = read_float(*n, Range{0.0, 128.0});
    if (auto n = f.get("spot_cutoff")) {
        light.spot_cutoff = read_float(*n);
        if (!(light.spot_cutoff == 180.0f || (light.spot_cutoff >= 0.0f && light.spot_cutoff <= 90.0f))) {
            n->fail("expected a number in [0, 90] or exactly 180 (no spot), got " + describe(n->value()));
        }
    }
    if (auto n = f.get("spot_direction")) {
        light.spot_direction = read_vec3(*n);
        if (light.spot() && light.spot_direction == glm::vec3(0.0f)) {
            n->fail("the spot direction of a spotlight must not be the zero vector");
        }
        if (world) {
            light.world_spot_direction = light.spot_direction;
            light.spot_direction = glm::mat3(modelview) * light.spot_direction;
        }
        if (!finite(light.spot_direction)) n->fail("the spot direction is not finite in float after the modelview transform");
    }
    if (auto n = f.get("attenuation")) {
        const std::vector<float> k =
            read_numbers(*n, 3, 3, "an array of 3 numbers >= 0 (constant, linear, quadratic)", kNonNegative);
        if (k[0] == 0.0f && k[1] == 0.0f && k[2] == 0.0f) n->fail("the attenuation factors must not all be 0");
        light.constant_attenuation = k[0];
        light.linear_attenuation = k[1];
        light.quadratic_attenuation = k[2];
    }
    return light;
}

std::vector<Light> read_lights(const std::optional<Node>& node, const glm::mat4& modelview) {
    if (!node) return {Light{}};  // glEnable(GL_LIGHT0) with all its defaults
    if (!node->value().is_array()) {
        node->fail("expected an array of at most 8 lights (GL_LIGHT0..GL_LIGHT7), got " + describe(node->value()));
    }
    if (node->value().size() > std::size_t(kMaxLights)) {
        node->fail("expected at most 8 lights (GL_MAX_LIGHTS), got " + std::to_string(node->value().size()));
    }
    std::vector<Light> lights;
    for (std::size_t i = 0; i < node->value().size(); ++i) {
        lights.push_back(read_light(node->element(i), static_cast<int>(i), modelview));
    }
    return lights;
}

LightModel read_light_model(const Node& node) {
    const Fields f(node, {"ambient", "local_viewer"});
    LightModel model;
    if (auto n = f.get("ambient")) model.ambient = read_color(*n);
    if (auto n = f.get("local_viewer")) model.local_viewer = read_bool(*n);
    return model;
}

Material read_material(const Node& node) {
    const Fields f(node, {"ambient", "diffuse", "specular", "emission", "shininess"});
    Material m;
    if (auto n = f.get("ambient")) m.ambient = read_color(*n);
    if (auto n = f.get("diffuse")) m.diffuse = read_color(*n);
    if (auto n = f.get("specular")) m.specular = read_color(*n);
    if (auto n = f.get("emission")) m.emission = read_color(*n);
    if (auto n = f.get("shininess")) m.shininess = read_float(*n, Range{0.0, 128.0});
    return m;
}

ShadingOptions read_shading(const Node& node) {
    const Fields f(node, {"method", "flat_vertex", "interpolation", "lighting", "polygon_fill"});
    ShadingOptions s;
    if (auto n = f.get("method")) s.method = read_enum(*n, parse_method, {"flat", "gouraud", "phong", "color"});
    if (auto n = f.get("flat_vertex")) s.flat_vertex = read_enum(*n, parse_flat_vertex, {"last", "first", "centroid"});
    if (auto n = f.get("interpolation")) {
        s.interpolation = read_enum(*n, parse_interpolation, {"perspective", "screen-linear"});
    }
    if (auto n = f.get("lighting")) {
        s.lighting = read_enum(*n, parse_lighting_form, {"fixed-function", "deck-shader", "deck-shader-clamped", "phong-reflection"});
    }
    if (auto n = f.get("polygon_fill")) s.polygon_fill = read_enum(*n, parse_polygon_fill, {"fan", "scanline"});
    return s;
}

// A mesh of `polygons` polygons over `positions` points must fit the limits; checked before
// anything is allocated for it. `node` is where the size was asked for.
void check_mesh_size(const Node& node, std::size_t polygons, std::size_t positions, const char* what) {
    const Limits& limits = node.context().limits;
    if (polygons > limits.max_polygons) {
        node.fail(std::string(what) + " has " + std::to_string(polygons) + " polygons; the limit is " +
                  std::to_string(limits.max_polygons) + " polygons per mesh (--max-polygons raises it)");
    }
    if (positions > limits.max_positions) {
        node.fail(std::string(what) + " has " + std::to_string(positions) + " positions; the limit is " +
                  std::to_string(limits.max_positions) + " per mesh (--max-polygons raises it)");
    }
}

// --- Meshes --------------------------------------------------------------------------------------

// The "normals" option, restricted to the names that make sense for this mesh type.
NormalOption read_normals(const Fields& f, const char* type, std::initializer_list<const char*> allowed,
                          const char* fallback) {
    std::string name = fallback;
    std::optional<Node> n = f.get("normals");
    if (n) name = read_string(*n);
    const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; });
    NormalOption option{};
    if (!ok) {
        const std::string list = join(allowed, "\"");
        if (parse_normal_option(name, &option)) {
            f.node().fail_at("normals", "normals " + json_quoted(name) + " do not apply to a " + type +
                                            " mesh (allowed for " + type + ": " + list + ")");
        }
        f.node().fail_at("normals", "expected one of " + list + ", got " + json_quoted(name));
    }
    [[maybe_unused]] const bool parsed = parse_normal_option(name, &option);
    assert(parsed && "every name in the allowed lists is a NormalOption");
    return option;
}

bool path_within(const fs::path& folder, const fs::path& p) {
    auto f = folder.begin();
    auto q = p.begin();
    for (; f != folder.end(); ++f) {
        if (f->empty()) continue;  // trailing separator
        if (q == p.end() || *f != *q) return false;
        ++q;
    }
    return true;
}

Mesh read_obj_mesh(const Fields& f, NormalOption normals) {
    const Node path_node = f.required("path", "the .obj file, relative to the scene file's folder");
    const std::string text = read_string(path_node);
    if (text.empty()) path_node.fail("expected a relative path to an .obj file, got an empty string");
    const fs::path rel(text);
    if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory()) {
        path_node.fail("absolute paths are not allowed (" + json_quoted(text, std::string::npos) +
                       "); give the path relative to the scene file's folder");
    }
    for (const fs::path& part : rel) {
        if (part == "..") {
            path_node.fail("the path " + json_quoted(text, std::string::npos) + " contains \"..\"; it must stay inside the scene file's folder");
        }
    }
    const Context& ctx = path_node.context();
    const fs::path base = ctx.base_dir.empty() ? fs::path(".") : ctx.base_dir;
    const fs::path full = base / rel;
    std::error_code ec;
    const fs::path base_canonical = fs::weakly_canonical(base, ec);
    if (ec) path_node.fail("cannot resolve the scene file's folder " + json_quoted(base.string(), std::string::npos) + ": " + ec.message());
    const fs::path full_canonical = fs::weakly_canonical(full, ec);
    if (ec) path_node.fail("cannot resolve " + json_quoted(full.string(), std::string::npos) + ": " + ec.message());
    if (!path_within(base_canonical, full_canonical)) {
        path_node.fail("the path " + json_quoted(text, std::string::npos) + " leaves the scene file's folder through a symbolic link (it resolves to " +
                       json_quoted(full_canonical.string(), std::string::npos) + ")");
    }
    const fs::file_status status = fs::status(full_canonical, ec);
    if (!fs::exists(status)) path_node.fail("no such file: " + json_quoted(text, std::string::npos) + " (looked for " + json_quoted(full.string(), std::string::npos) + ")");
    if (!fs::is_regular_file(status)) path_node.fail(json_quoted(text, std::string::npos) + " is not a regular file");

    const std::string display =
        ctx.file.empty() ? rel.generic_string() : (fs::path(ctx.file).parent_path() / rel).generic_string();
    Result<Mesh> mesh = load_obj(full_canonical, normals, display, ctx.limits);
    if (!mesh) throw Failure{mesh.error()};  // the OBJ's own file and line, as they are
    return std::move(mesh).value();
}

Mesh read_polygons_mesh(const Fields& f) {
    const Node& mesh_node = f.node();
    const Node pos_node = f.required("positions", "an array of [x, y, z]");
    pos_node.expect_array(1, std::numeric_limits<std::uint32_t>::max(), "a non-empty array of [x, y, z] positions");
    check_mesh_size(pos_node, 0, pos_node.value().size(), "the mesh");
    std::vector<glm::vec3> positions;
    positions.reserve(pos_node.value().size());
    for (std::size_t i = 0; i < pos_node.value().size(); ++i) positions.push_back(read_vec3(pos_node.element(i)));

    std::vector<glm::vec3> vertex_normals;
    const std::optional<Node> normals_node = f.get("vertex_normals");
    if (normals_node) {
        if (!normals_node->value().is_array() || normals_node->value().size() != positions.size()) {
            normals_node->fail("expected an array of " + std::to_string(positions.size()) +
                               " [x, y, z] normals (one per position), got " + describe(normals_node->value()));
        }
        vertex_normals.reserve(positions.size());
        for (std::size_t i = 0; i < positions.size(); ++i) vertex_normals.push_back(read_vec3(normals_node->element(i)));
    }
    if (!normals_node && f.has("normals") && f.node().value()["normals"] == "file") {
        mesh_node.fail_at("normals", "normals \"file\" needs \"vertex_normals\" (one [x, y, z] per position)");
    }
    const NormalOption option = normals_node
        ? read_normals(f, "polygons", {"file", "average", "area", "angle", "face"}, "file")
        : read_normals(f, "polygons", {"average", "area", "angle", "face"}, "average");
    if (normals_node && option != NormalOption::file) {
        mesh_node.fail_at("normals", "\"vertex_normals\" are given, so normals must be \"file\" (or leave out vertex_normals)");
    }

    const Node poly_node = f.required("polygons", "an array of polygons, each a list of position indices");
    poly_node.expect_array(1, std::numeric_limits<std::uint32_t>::max(), "a non-empty array of polygons");
    check_mesh_size(poly_node, poly_node.value().size(), 0, "the mesh");
    std::vector<std::vector<std::uint32_t>> polygons;
    polygons.reserve(poly_node.value().size());
    const auto last_index = static_cast<long long>(positions.size()) - 1;
    for (std::size_t i = 0; i < poly_node.value().size(); ++i) {
        const Node p = poly_node.element(i);
        p.expect_array(3, std::numeric_limits<std::uint32_t>::max(), "an array of at least 3 position indices");
        std::vector<std::uint32_t> corners;
        corners.reserve(p.value().size());
        for (std::size_t k = 0; k < p.value().size(); ++k) {
            corners.push_back(static_cast<std::uint32_t>(
                read_integer(p.element(k), 0, last_index, "a position index")));
        }
        polygons.push_back(std::move(corners));
    }
    Result<Mesh> mesh = make_polygons(positions, option == NormalOption::file ? vertex_normals : std::vector<glm::vec3>{},
                                      polygons, option, mesh_node.context().file, mesh_node.pointer());
    if (!mesh) throw Failure{mesh.error()};
    return std::move(mesh).value();
}

// `make`: false checks a generated mesh's parameters without making it (check_scene).
Mesh read_mesh(const Node& node, bool make) {
    if (!node.value().is_object()) node.fail("expected an object with a \"type\", got " + describe(node.value()));
    const std::initializer_list<const char*> kTypes = {"gaussian", "deck-triangle", "sphere", "obj", "polygons"};
    if (!node.value().contains("type")) {
        // A misspelt key ("typ") is the likelier mistake: report it against every mesh key first.
        const Fields any(node, {"type", "size", "normals", "slices", "stacks", "radius", "path", "positions",
                                "vertex_normals", "polygons"});
        node.fail_at("type", "missing required key \"type\" (one of " + join(kTypes, "\"") + ")");
    }
    const Node type_node = node.member("type");
    const std::string type = read_string(type_node);

    if (type == "gaussian") {
        const Fields f(node, {"type", "size", "normals"});
        int size = 40;
        std::optional<Node> size_node = f.get("size");
        if (size_node) size = read_int(*size_node, kMinGaussianSize, kMaxGaussianSize);
        const auto cells = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
        const auto points = static_cast<std::size_t>(size + 1) * static_cast<std::size_t>(size + 1);
        check_mesh_size(size_node ? *size_node : node, 2 * cells, points, ("a Gaussian of size " + std::to_string(size)).c_str());
        const NormalOption normals = read_normals(
            f, "gaussian", {"deck-vertex", "deck-face", "analytic", "average", "area", "angle", "face"}, "deck-vertex");
        return make ? make_gaussian(size, normals) : Mesh{};
    }
    if (type == "deck-triangle") {
        const Fields f(node, {"type"});
        return make_deck_triangle();
    }
    if (type == "sphere") {
        const Fields f(node, {"type", "slices", "stacks", "radius", "normals"});
        int slices = 32;
        int stacks = 16;
        float radius = 1.0f;
        if (auto n = f.get("slices")) slices = read_int(*n, kMinSphereSlices, kMaxSphereSlices);
        if (auto n = f.get("stacks")) stacks = read_int(*n, kMinSphereStacks, kMaxSphereStacks);
        if (auto n = f.get("radius")) radius = read_float(*n, kPositive);
        const auto slices_z = static_cast<std::size_t>(slices), rings = static_cast<std::size_t>(stacks - 1);
        check_mesh_size(node, 2 * slices_z * rings, 2 + slices_z * rings,
                        ("a sphere of " + std::to_string(slices) + " slices and " + std::to_string(stacks) + " stacks").c_str());
        const NormalOption normals = read_normals(f, "sphere", {"analytic", "average", "area", "angle", "face"}, "analytic");
        return make ? make_sphere(slices, stacks, radius, normals) : Mesh{};
    }
    if (type == "obj") {
        const Fields f(node, {"type", "path", "normals"});
        const NormalOption normals = read_normals(f, "obj", {"file", "average", "area", "angle", "face"}, "file");
        return read_obj_mesh(f, normals);
    }
    if (type == "polygons") {
        const Fields f(node, {"type", "positions", "vertex_normals", "polygons", "normals"});
        return read_polygons_mesh(f);
    }
    type_node.fail("expected one of " + join(kTypes, "\"") + ", got " + json_quoted(type));
}

// --- The whole scene -----------------------------------------------------------------------------

Scene read_scene(const Node& root, bool make_meshes) {
    const Fields f(root, {"name", "viewport", "clear_color", "depth_test", "normalize", "camera", "lights",
                          "light_model", "material", "model", "normal_transform", "mesh", "shading"});
    const Node mesh_node = f.required("mesh", "the surface to draw");

    Scene scene;
    if (auto n = f.get("name")) {
        scene.name = read_string(*n);
    } else {
        scene.name = fs::path(root.context().file).stem().string();
        if (scene.name.empty()) scene.name = "scene";
    }
    scene.viewport = Viewport{0, 0, 800, 800, 0.0f, 1.0f};
    if (auto n = f.get("viewport")) scene.viewport = read_viewport(*n);
    if (auto n = f.get("clear_color")) scene.clear_color = read_color(*n, kUnit);
    if (auto n = f.get("depth_test")) scene.depth_test = read_bool(*n);
    if (auto n = f.get("normalize")) scene.normalize = read_bool(*n);

    const std::optional<Node> camera_node = f.get("camera");
    scene.camera = read_camera(camera_node);
    if (camera_node && !finite(scene.camera.projection(scene.viewport))) {
        camera_node->fail_at(scene.camera.perspective ? "perspective" : "ortho",
                             "the projection matrix is not finite in float (the volume is too thin or too large)");
    }

    scene.lights = read_lights(f.get("lights"), scene.camera.modelview());
    if (auto n = f.get("light_model")) scene.light_model = read_light_model(*n);
    if (auto n = f.get("material")) scene.material = read_material(*n);
    if (auto n = f.get("model")) scene.model = read_model(*n, scene.camera);
    if (auto n = f.get("normal_transform")) {
        scene.normal_transform = read_enum(*n, parse_normal_transform, {"normal-matrix", "modelview"});
    }
    if (auto n = f.get("shading")) scene.shading = read_shading(*n);
    scene.mesh = read_mesh(mesh_node, make_meshes);
    return scene;
}

InputError unexpected(const std::string& file, const char* what) {
    return InputError{file, "", std::string("unexpected error while reading the scene: ") + what};
}

std::string size_text(std::uintmax_t bytes) { return std::to_string(bytes) + " bytes"; }
// "64 MiB" (whole MiB; other sizes in bytes).
std::string mib_text(std::uintmax_t bytes) {
    if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    return size_text(bytes);
}

}  // namespace

namespace {

Result<Scene> read_scene_text(const std::string& text, const std::string& file, const fs::path& base_dir,
                              const Limits& limits, bool make_meshes) {
    try {
        if (text.size() > limits.max_scene_file_bytes) {
            return InputError{file, "", "the scene is " + size_text(text.size()) + "; the limit is " +
                                            mib_text(limits.max_scene_file_bytes) + " (" + size_text(limits.max_scene_file_bytes) +
                                            "; --max-file-mib raises it)"};
        }
        const json root = parse_json(text, file, limits);
        const Context ctx{file, base_dir, limits};
        return read_scene(Node(root, "", ctx), make_meshes);
    } catch (Failure& failure) {
        return std::move(failure.error);
    } catch (const std::bad_alloc&) {
        return InputError{file, "", "out of memory while reading the scene"};
    } catch (const std::exception& e) {
        return unexpected(file, e.what());
    } catch (...) {
        return unexpected(file, "unknown exception");
    }
}

}  // namespace

Result<Scene> parse_scene(const std::string& text, const std::string& file, const fs::path& base_dir,
                          const Limits& limits) {
    return read_scene_text(text, file, base_dir, limits, true);
}

Result<bool> check_scene(const std::string& text, const std::string& file, const fs::path& base_dir,
                         const Limits& limits) {
    Result<Scene> r = read_scene_text(text, file, base_dir, limits, false);
    if (!r) return r.error();
    return true;
}

namespace {

// A lesson where a scene is expected (the scene reader refused its "format" key): what it is,
// its scene and how to open it. Anything else keeps the scene reader's error.
InputError lesson_given(const std::string& text, const fs::path& path, InputError scene_error) {
    const std::string file = path.string();
    Result<nlohmann::json> j = parse_json_object(text, file, "lesson file");
    if (!j || j->value("format", nlohmann::json()) != "shadestep-lesson") return scene_error;
    std::string give;
    if (const auto s = j->find("scene"); s != j->end() && s->is_string())
        give = "give its scene, " + (path.parent_path() / s->get<std::string>()).lexically_normal().string() + ", or ";
    return InputError{file, "", "is a lesson, not a scene file; " + give + "open the lesson with `shadestep view " + file + "`"};
}

}  // namespace

Result<Scene> load_scene(const fs::path& path, const Limits& limits) {
    const std::string file = path.string();
    try {
        const std::string limit = mib_text(limits.max_scene_file_bytes) + " (" + size_text(limits.max_scene_file_bytes) +
                                  "; --max-file-mib raises it)";
        // Not a scene at all (a folder, an OBJ mesh, an image): say what it is and what to give.
        if (const std::string reason = not_json_reason(path, "scene file"); !reason.empty()) return InputError{file, "", reason};
        Result<std::string> text = strict_json::read_text_file(path, "scene", limits.max_scene_file_bytes, limit);
        if (!text) return text.error();
        const fs::path folder = path.parent_path();
        Result<Scene> scene = parse_scene(*text, file, folder.empty() ? fs::path(".") : folder, limits);
        if (!scene && scene.error().place == "/format") return lesson_given(*text, path, scene.error());
        return scene;
    } catch (const std::bad_alloc&) {
        return InputError{file, "", "out of memory while reading the scene file"};
    } catch (const std::exception& e) {
        return unexpected(file, e.what());
    } catch (...) {
        return unexpected(file, "unknown exception");
    }
}

}  // namespace shadestep
