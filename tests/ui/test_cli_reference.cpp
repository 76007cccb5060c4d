// The window app's OpenGL reference (the CLI run as a child on a temporary copy of the scene):
// an OBJ scene, whose mesh path is relative to the scene's folder, gets its picture too, and
// it is the same picture the in-process OSMesa reference draws.
#include "cli_reference.hpp"
#include "headless_suite.hpp"
#include "shadestep/headless_ui/headless_ui.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace shadestep::ui {
namespace {

std::filesystem::path obj_scene_dir() {
    const std::filesystem::path d = std::filesystem::path(SHADESTEP_UI_TEST_OUT) / "obj-scene";
    std::filesystem::create_directories(d / "models" / "deeper");
    std::filesystem::copy_file(std::filesystem::path(SHADESTEP_TEST_DATA) / "scenes/good/models/quad.obj",
                               d / "models" / "deeper" / "quad.obj", std::filesystem::copy_options::overwrite_existing);
    std::ofstream(d / "quad-scene.json") << R"({
      "name": "OBJ quad",
      "viewport": {"x": 0, "y": 0, "width": 48, "height": 32},
      "camera": {"look_at": {"eye": [0.5, 0.5, 3], "center": [0.5, 0.5, 0], "up": [0, 1, 0]},
                 "perspective": {"fovy": 40, "aspect": 1.5, "near": 1, "far": 10}},
      "lights": [{"space": "eye", "position": [0.3, 0.4, 1, 0], "diffuse": [1, 1, 1, 1], "specular": [1, 1, 1, 1]}],
      "material": {"diffuse": [0.9, 0.5, 0.2, 1], "specular": [0.6, 0.6, 0.6, 1], "shininess": 20},
      "mesh": {"type": "obj", "path": "models/deeper/quad.obj", "normals": "average"},
      "shading": {"method": "gouraud"}
    })";
    return d;
}

TEST(UiCliReference, AnObjSceneGetsTheSameOpenGlPictureAsInProcess) {
    const std::filesystem::path dir = obj_scene_dir();
    const std::filesystem::path file = dir / "quad-scene.json";
    Session session;
    ASSERT_TRUE(testing::open_file(session, file));
    ASSERT_TRUE(session.view().scene);
    const Scene& scene = *session.view().scene;
    const ReferenceImage cli = view::cli_reference_renderer(SHADESTEP_CLI)(session.document(), scene, dir);
    ASSERT_TRUE(cli.image) << cli.reason;
    EXPECT_EQ(cli.label, "gl-smooth");
    const ReferenceImage in_process = headless_ui::gl_reference_renderer()(session.document(), scene, dir);
    ASSERT_TRUE(in_process.image) << in_process.reason;
    ASSERT_EQ(cli.image->width, 48);
    ASSERT_EQ(cli.image->height, 32);
    EXPECT_EQ(cli.image->color, in_process.image->color);
    // Something was drawn: the quad is not all clear colour.
    std::size_t lit = 0;
    for (const Rgba8& c : cli.image->color) lit += !(c == cli.image->color.front());
    EXPECT_GT(lit, 100u);
}

TEST(UiCliReference, AMissingObjIsAReasonNotACrash) {
    const std::filesystem::path dir = obj_scene_dir();
    Session session;
    ASSERT_TRUE(testing::open_file(session, dir / "quad-scene.json"));
    // The file vanished after the scene was read: the reference says why, naming the file.
    const std::filesystem::path elsewhere = std::filesystem::path(SHADESTEP_UI_TEST_OUT) / "obj-scene-empty";
    std::filesystem::create_directories(elsewhere);
    const ReferenceImage r = view::cli_reference_renderer(SHADESTEP_CLI)(session.document(), *session.view().scene, elsewhere);
    EXPECT_FALSE(r.image);
    EXPECT_TRUE(testing::contains(r.reason, "quad.obj")) << r.reason;
}

}  // namespace
}  // namespace shadestep::ui
