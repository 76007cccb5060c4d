#include "shadestep/ui/scene_doc.hpp"

#include "shadestep/json_file.hpp"

#include "shadestep/scene_io.hpp"

#include <algorithm>

namespace shadestep::ui {

using nlohmann::json;

namespace {

template <class V>
V read_vec(const json& j, V fallback) {
    if (!j.is_array()) return fallback;
    V v = fallback;
    const auto n = std::min<std::size_t>(j.size(), std::size_t(V::length()));
    for (std::size_t i = 0; i < n; ++i) {
        if (j[i].is_number()) v[int(i)] = j[i].get<float>();
    }
    return v;
}

const json* find(const json& j, const char* key) {
    if (!j.is_object()) return nullptr;
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
}

json rgb_keep_alpha(const json* old, glm::vec3 rgb) {
    float alpha = 1.0f;
    if (old != nullptr && old->is_array() && old->size() == 4 && (*old)[3].is_number()) alpha = (*old)[3].get<float>();
    return json::array({rgb.r, rgb.g, rgb.b, alpha});
}

}  // namespace

Result<json> read_json_object(const std::filesystem::path& path, const char* what) { return read_json_object_file(path, what); }

SceneControls read_controls(const json& doc) {
    SceneControls c;
    if (const json* s = find(doc, "shading")) {
        if (const json* m = find(*s, "method"); m && m->is_string()) parse_method(m->get<std::string>(), &c.method);
        if (const json* m = find(*s, "lighting"); m && m->is_string()) parse_lighting_form(m->get<std::string>(), &c.lighting);
        if (const json* m = find(*s, "flat_vertex"); m && m->is_string()) parse_flat_vertex(m->get<std::string>(), &c.flat_vertex);
    }
    if (const json* lights = find(doc, "lights"); lights && lights->is_array() && !lights->empty()) {
        const json& l0 = (*lights)[0];
        if (const json* p = find(l0, "position")) c.light_position = read_vec(*p, c.light_position);
        if (const json* sp = find(l0, "space"); sp && sp->is_string()) c.light_in_world = sp->get<std::string>() != "eye";
    }
    if (const json* m = find(doc, "material")) {
        if (const json* d = find(*m, "diffuse")) c.kd = read_vec(*d, c.kd);
        if (const json* d = find(*m, "specular")) c.ks = read_vec(*d, c.ks);
        if (const json* d = find(*m, "shininess"); d && d->is_number()) c.ns = d->get<float>();
    }
    if (const json* lm = find(doc, "light_model")) {
        if (const json* v = find(*lm, "local_viewer"); v && v->is_boolean()) c.local_viewer = v->get<bool>();
    }
    if (const json* mesh = find(doc, "mesh")) {
        if (const json* t = find(*mesh, "type"); t && t->is_string()) c.mesh_type = t->get<std::string>();
        // The reader's default normals per mesh type (deck-triangle: its normals are given).
        if (c.mesh_type == "gaussian") c.normals = NormalOption::deck_vertex;
        else if (c.mesh_type == "sphere") c.normals = NormalOption::analytic;
        else if (c.mesh_type == "polygons") c.normals = find(*mesh, "vertex_normals") ? NormalOption::file : NormalOption::average;
        else c.normals = NormalOption::file;
        if (c.mesh_type != "deck-triangle") {
            if (const json* n = find(*mesh, "normals"); n && n->is_string()) parse_normal_option(n->get<std::string>(), &c.normals);
        }
        if (c.mesh_type == "gaussian") {
            c.is_gaussian = true;
            if (const json* s = find(*mesh, "size"); s && s->is_number()) c.mesh_size = s->get<int>();
        }
    }
    return c;
}

json apply_controls(json doc, const SceneControls& c) {
    json& shading = doc["shading"];
    shading["method"] = to_string(c.method);
    shading["lighting"] = to_string(c.lighting);
    shading["flat_vertex"] = to_string(c.flat_vertex);

    json& lights = doc["lights"];
    if (!lights.is_array()) lights = json::array();
    if (lights.empty()) lights.push_back(json::object());
    lights[0]["position"] = json::array({c.light_position.x, c.light_position.y, c.light_position.z, c.light_position.w});
    lights[0]["space"] = c.light_in_world ? "world" : "eye";

    json& material = doc["material"];
    if (!material.is_object()) material = json::object();
    material["diffuse"] = rgb_keep_alpha(find(material, "diffuse"), c.kd);
    material["specular"] = rgb_keep_alpha(find(material, "specular"), c.ks);
    material["shininess"] = c.ns;

    json& model = doc["light_model"];
    if (!model.is_object()) model = json::object();
    model["local_viewer"] = c.local_viewer;

    if (c.is_gaussian) {
        json& mesh = doc["mesh"];
        mesh["size"] = c.mesh_size;
        mesh["normals"] = to_string(c.normals);
    }
    return doc;
}

Result<Scene> scene_from_doc(const json& doc, const std::string& file, const std::filesystem::path& base_dir) {
    return parse_scene(doc.dump(), file, base_dir);
}

Result<bool> check_scene_doc(const json& doc, const std::string& file, const std::filesystem::path& base_dir) {
    return check_scene(doc.dump(), file, base_dir);
}

const char* method_label(Method m) {
    switch (m) {
        case Method::flat: return "flat";
        case Method::gouraud: return "Gouraud";
        case Method::phong: return "Phong";
        case Method::color: return "colour";
    }
    return "?";
}

}  // namespace shadestep::ui
