#include "fuzz_entry.hpp"

#include "shadestep/mesh.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"
#include "shadestep/trace.hpp"
#ifdef SHADESTEP_FUZZ_LESSON
#include "shadestep/lesson.hpp"
#endif
#include "shadestep/json_file.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace shadestep::fuzz {

namespace {

// Small limits keep every execution fast (a generated Gaussian of size 1000 takes a second)
// and exercise the limit checks themselves.
Limits fuzz_limits() {
    Limits limits;
    limits.max_scene_file_bytes = 1u << 20;
    limits.max_obj_file_bytes = 1u << 20;
    limits.max_polygons = 20000;
    limits.max_positions = 20000;
    return limits;
}
constexpr std::size_t kMaxRenderedPolygons = 2000;  // larger accepted meshes are checked, not drawn
constexpr int kMaxSide = 24;                        // the viewport is cut to this for drawing

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
}
void require(bool ok, const char* what) {
    if (!ok) broken(what);
}

void check_mesh(const Mesh& mesh, const Limits& limits) {
    require(mesh.polygons.size() <= limits.max_polygons, "more polygons than the limit");
    require(mesh.positions.size() <= limits.max_positions, "more positions than the limit");
    for (const glm::vec3& p : mesh.positions) {
        require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "a position is not finite");
    }
    for (const Vertex& v : mesh.vertices) {
        require(v.position < mesh.positions.size(), "a vertex's position index is out of range");
        require(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z), "a normal is not finite");
    }
    for (const Polygon& p : mesh.polygons) {
        require(p.count >= 3 && p.count <= kMaxPolygonCorners, "a polygon's corner count is out of range");
        require(std::size_t(p.first) + p.count <= mesh.indices.size(), "a polygon's corners run past the indices");
    }
    for (const std::uint32_t i : mesh.indices) require(i < mesh.vertices.size(), "a corner's vertex index is out of range");
}

// Draw (and record) an accepted scene on a small viewport, then explain a few pixels.
void draw(Scene scene) {
    if (scene.mesh.polygons.size() > kMaxRenderedPolygons) return;
    scene.viewport.x = std::min(scene.viewport.x, 4);
    scene.viewport.y = std::min(scene.viewport.y, 4);
    scene.viewport.width = std::min(scene.viewport.width, kMaxSide);
    scene.viewport.height = std::min(scene.viewport.height, kMaxSide);
    const Framebuffer image = render(scene);
    require(image.width == scene.viewport.x + scene.viewport.width && image.height == scene.viewport.y + scene.viewport.height,
            "the framebuffer is not the window's size");
    TraceFilter filter;
    filter.max_bytes = 8u << 20;
    Result<Traced> traced = render_traced(scene, filter);
    if (!traced) return;  // the cap: a clear error, which is fine
    require(traced->image.color == image.color, "the traced image differs from the untraced one");
    const Recording& rec = traced->recording;
    const std::size_t n = std::min<std::size_t>(rec.pixels.size(), 16);
    for (std::size_t k = 0; k < n; ++k) {
        const auto pixel = static_cast<std::uint32_t>(rec.pixels.size() * k / n);
        const PixelTrace t = explain_pixel(rec, pixel);
        require(t.sample.rgba == rec.pixels[pixel].rgba, "explain_pixel disagrees with the recorded pixel");
    }
    for (std::uint32_t p = 0; p < rec.polygon_count() && p < 8; ++p) {
        for (std::uint32_t v = 0; v < rec.polygon(p).vertex_count; ++v) {
            Illumination out;
            explain_vertex(rec, p, v, &out);
        }
    }
}

std::string text_of(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace

int scene_one(const std::uint8_t* data, std::size_t size) {
    const Limits limits = fuzz_limits();
    // OBJ paths resolve in the scene fixtures' folder (its models/ hold small OBJ files).
    const std::string text = text_of(data, size);
    Result<Scene> scene = parse_scene(text, "fuzz.json", SHADESTEP_FUZZ_SCENE_DIR, limits);
    // The check without the generated meshes gives the same verdict and message.
    const Result<bool> checked = check_scene(text, "fuzz.json", SHADESTEP_FUZZ_SCENE_DIR, limits);
    require(checked.ok() == scene.ok(), "check_scene and parse_scene disagree");
    if (!scene) {
        require(!scene.error().reason.empty(), "an error without a reason");
        require(checked.error().message() == scene.error().message(), "check_scene's message differs from parse_scene's");
        return 0;
    }
    check_mesh(scene->mesh, limits);
    require(scene->viewport.width >= 1 && scene->viewport.height >= 1, "an empty viewport was accepted");
    draw(std::move(*scene));
    return 0;
}

int obj_one(const std::uint8_t* data, std::size_t size) {
    const Limits limits = fuzz_limits();
    // The normals option comes from the input's length, so every option sees every shape of file.
    static constexpr NormalOption kOptions[] = {NormalOption::file, NormalOption::average, NormalOption::area_weighted,
                                                NormalOption::angle_weighted, NormalOption::face};
    const NormalOption option = kOptions[size % std::size(kOptions)];
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Result<Mesh> mesh = parse_obj(text, option, "fuzz.obj", limits);
    if (!mesh) {
        require(!mesh.error().reason.empty(), "an error without a reason");
        return 0;
    }
    check_mesh(*mesh, limits);
    std::vector<std::uint32_t> source;
    const Mesh fan = triangulate_fan(*mesh, &source);
    require(fan.polygons.size() == mesh->triangle_count() && source.size() == fan.polygons.size(), "fan split lost triangles");
    Scene scene;
    scene.mesh = std::move(*mesh);
    scene.lights = {Light{}};
    scene.depth_test = true;
    scene.viewport = Viewport{0, 0, kMaxSide, kMaxSide, 0.0f, 1.0f};
    draw(std::move(scene));
    return 0;
}

int lesson_one([[maybe_unused]] const std::uint8_t* data, [[maybe_unused]] std::size_t size) {
#ifdef SHADESTEP_FUZZ_LESSON
    Result<Lesson> lesson = parse_lesson(text_of(data, size), "fuzz.lesson.json", SHADESTEP_FUZZ_LESSON_DIR);
    if (!lesson) {
        require(!lesson.error().reason.empty(), "an error without a reason");
        return 0;
    }
    require(!lesson->scenes.empty(), "a lesson without its scene was accepted");
    for (std::size_t k = 0; k < lesson->steps.size(); ++k) {
        require(lesson->steps[k].scene < lesson->scenes.size(), "a step's scene index is out of range");
        const Scene s = step_scene(*lesson, k);
        check_mesh(s.mesh, Limits{});
        (void)step_filter(*lesson, k);
    }
#endif
    return 0;
}

int state_one(const std::uint8_t* data, std::size_t size) {
    // The window's path for a state file: the core's strict reader, then the state's reader.
    Result<nlohmann::json> j = parse_json_object(text_of(data, size), "fuzz.state.json", "state file");
    if (!j) {
        require(!j.error().reason.empty(), "an error without a reason");
        return 0;
    }
    ui::ViewState view;
    Result<ui::LoadedState> loaded = ui::state_from_json(*j, "fuzz.state.json", &view, ui::SceneControls{});
    if (!loaded) {
        require(!loaded.error().reason.empty(), "an error without a reason");
        return 0;
    }
    // What was read is written back and read again as the same state.
    const nlohmann::json again = ui::state_to_json(view, loaded->scene, loaded->controls.value_or(ui::SceneControls{}));
    ui::ViewState view2;
    Result<ui::LoadedState> reloaded = ui::state_from_json(again, "fuzz.state.json", &view2, ui::SceneControls{});
    require(reloaded.ok(), "a state written by state_to_json does not read back");
    require(ui::state_to_json(view2, reloaded->scene, reloaded->controls.value_or(ui::SceneControls{})) == again,
            "a state read back writes differently");
    return 0;
}

int settings_one(const std::uint8_t* data, std::size_t size) {
    Result<nlohmann::json> j = parse_json_object(text_of(data, size), "fuzz.settings.json", "settings file");
    if (!j) return 0;
    Result<ui::Settings> s = ui::settings_from_json(*j, "fuzz.settings.json", ui::Settings{});
    if (!s) {
        require(!s.error().reason.empty(), "an error without a reason");
        return 0;
    }
    Result<ui::Settings> again = ui::settings_from_json(ui::settings_to_json(*s), "fuzz.settings.json", ui::Settings{});
    require(again.ok() && *again == *s, "settings written by settings_to_json do not read back the same");
    return 0;
}

Entry entry(std::string_view target) {
    if (target == "state") return state_one;
    if (target == "settings") return settings_one;
    if (target == "scene") return scene_one;
    if (target == "obj") return obj_one;
#ifdef SHADESTEP_FUZZ_LESSON
    if (target == "lesson") return lesson_one;
#endif
    return nullptr;
}

}  // namespace shadestep::fuzz
