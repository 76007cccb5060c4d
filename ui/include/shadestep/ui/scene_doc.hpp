// The scene as a JSON document the controls edit. The window keeps the scene file's JSON and
// changes only the keys a control owns (light 0's position, the material, the viewer, the
// shading options, the Gaussian's size and normals); the core's own reader (parse_scene) then
// validates and builds the Scene, and the same text is what the CLI receives for the OpenGL
// reference. So every scene the UI renders is a scene file the CLI accepts, key for key.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/scene.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace shadestep::ui {

// What the controls panel edits, with the scene file's values (or OpenGL's defaults) as start.
struct SceneControls {
    Method method = Method::gouraud;                      // shading/method
    LightingForm lighting = LightingForm::fixed_function; // shading/lighting
    FlatVertex flat_vertex = FlatVertex::last;            // shading/flat_vertex: the flat evaluation point
    glm::vec4 light_position{0, 0, 1, 0};                 // lights/0/position, in the file's space
    bool light_in_world = true;                           // lights/0/space == "world" (the reader's default)
    glm::vec3 kd{0.8f};                                   // material/diffuse rgb (alpha kept)
    glm::vec3 ks{0.0f};                                   // material/specular rgb
    float ns = 0.0f;                                      // material/shininess, [0, 128]
    bool local_viewer = false;                            // light_model/local_viewer
    std::string mesh_type;                                // mesh/type ("gaussian", "deck-triangle", ...)
    bool is_gaussian = false;                             // mesh/type == "gaussian": size and normals apply
    int mesh_size = 40;                                   // mesh/size (the deck: 40, 400)
    NormalOption normals = NormalOption::deck_vertex;     // mesh/normals, or the type's default (deck-triangle: file = given)
    // Vertices dragged on the stage (not in the document: the session writes them into the
    // scene it makes, Scene::window_overrides; read_controls leaves them empty, so a step's or a
    // file's own controls are its own geometry).
    std::vector<WindowOverride> moved_vertices;
    friend bool operator==(const SceneControls&, const SceneControls&) = default;
};

// A file's text parsed as one JSON object (errors name the file; `what` says what it is, e.g.
// "scene file"). read_scene_doc is the scene's; the controls are read from it.
Result<nlohmann::json> read_json_object(const std::filesystem::path& path, const char* what);
inline Result<nlohmann::json> read_scene_doc(const std::filesystem::path& path) { return read_json_object(path, "scene file"); }
SceneControls read_controls(const nlohmann::json& doc);
// The document with the controls written into it (other keys untouched).
nlohmann::json apply_controls(nlohmann::json doc, const SceneControls& controls);
// parse_scene on the document's text; OBJ paths resolve against base_dir.
Result<Scene> scene_from_doc(const nlohmann::json& doc, const std::string& file, const std::filesystem::path& base_dir);
// The same checks and messages without making a generated mesh (the core's check_scene).
Result<bool> check_scene_doc(const nlohmann::json& doc, const std::string& file, const std::filesystem::path& base_dir);

// Method <-> JSON names used by the CLI and scene files.
const char* method_label(Method m);  // "flat", "Gouraud", "Phong", "colour"

}  // namespace shadestep::ui
