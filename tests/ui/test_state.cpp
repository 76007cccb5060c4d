// The scene document the controls edit, the session's worker, keys, state files, file lookup.
#include "cli_runner.hpp"
#include "headless_suite.hpp"
#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/paths.hpp"
#include "shadestep/ui/scene_doc.hpp"
#include "shadestep/ui/session.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include <fstream>
#include <thread>
#include <chrono>
#include <atomic>

namespace shadestep::ui {
namespace {

const cli_runner::Scratch kScratch("ui-state");

// The scratch folder's `name`, made empty.
std::filesystem::path temp_dir(const std::string& name) { return kScratch.fresh_dir(name); }

TEST(UiSceneDoc, ControlsReadFromTheFileAndWrittenBackAreWhatTheReaderSees) {
    Result<nlohmann::json> doc = read_scene_doc(testing::lesson("deck-gaussian-40.json"));
    ASSERT_TRUE(doc.ok());
    SceneControls c = read_controls(*doc);
    EXPECT_TRUE(c.is_gaussian);
    EXPECT_EQ(c.mesh_size, 40);
    EXPECT_EQ(c.normals, NormalOption::deck_vertex);
    EXPECT_FLOAT_EQ(c.ns, 100.0f);
    EXPECT_FLOAT_EQ(c.kd.b, 0.8f);
    EXPECT_TRUE(c.light_in_world);
    EXPECT_FLOAT_EQ(c.light_position.y, 1.5f);
    // Unchanged controls give the file's scene.
    const Result<Scene> same = scene_from_doc(apply_controls(*doc, c), "x.json", ".");
    ASSERT_TRUE(same.ok()) << same.error().message();
    const Scene file = testing::load("deck-gaussian-40.json");
    EXPECT_EQ(same->lights[0].position, file.lights[0].position);
    EXPECT_EQ(same->mesh.polygons.size(), file.mesh.polygons.size());
    // Edited controls reach the scene.
    c.ns = 20.0f;
    c.kd = glm::vec3(0.1f, 0.2f, 0.3f);
    c.method = Method::phong;
    c.lighting = LightingForm::deck_shader;
    c.local_viewer = true;
    c.mesh_size = 12;
    c.normals = NormalOption::average;
    c.flat_vertex = FlatVertex::centroid;
    const Result<Scene> edited = scene_from_doc(apply_controls(*doc, c), "x.json", ".");
    ASSERT_TRUE(edited.ok()) << edited.error().message();
    EXPECT_FLOAT_EQ(edited->material.shininess, 20.0f);
    EXPECT_FLOAT_EQ(edited->material.diffuse.g, 0.2f);
    EXPECT_FLOAT_EQ(edited->material.diffuse.a, 1.0f);
    EXPECT_EQ(edited->shading.method, Method::phong);
    EXPECT_EQ(edited->shading.lighting, LightingForm::deck_shader);
    EXPECT_EQ(edited->shading.flat_vertex, FlatVertex::centroid);
    EXPECT_TRUE(edited->light_model.local_viewer);
    EXPECT_EQ(edited->mesh.polygons.size(), 2u * 12u * 12u);
    EXPECT_EQ(read_controls(apply_controls(*doc, c)), c);
}

TEST(UiSceneDoc, DeckTriangleHasGivenNormals) {
    Result<nlohmann::json> doc = read_scene_doc(testing::lesson("deck-triangle.json"));
    ASSERT_TRUE(doc.ok());
    const SceneControls c = read_controls(*doc);
    EXPECT_FALSE(c.is_gaussian);
    EXPECT_EQ(c.mesh_type, "deck-triangle");
    EXPECT_FALSE(c.light_in_world);
    const Result<Scene> s = scene_from_doc(apply_controls(*doc, c), "t.json", ".");
    ASSERT_TRUE(s.ok()) << s.error().message();
    EXPECT_EQ(s->lights[0].position, deck_triangle_scene(Method::gouraud).lights[0].position);
}

TEST(UiSession, RendersOnTheWorkerAndRerendersWhenAControlChanges) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    const Snapshot& v = session.view();
    ASSERT_TRUE(v.complete);
    ASSERT_TRUE(v.traced);
    for (const auto& img : v.images) ASSERT_TRUE(img);
    EXPECT_EQ(v.traced->image.color, render(deck_triangle_scene(Method::gouraud)).color);
    EXPECT_EQ(v.images[0]->color, render(deck_triangle_scene(Method::flat)).color);
    EXPECT_FALSE(v.reference.reason.empty());  // no reference renderer given: says so
    const std::uint64_t g = v.generation;
    SceneControls c = session.controls();
    c.kd = glm::vec3(0.2f, 0.9f, 0.2f);
    session.set_controls(c);
    session.wait_idle();
    EXPECT_GT(session.view().generation, g);
    EXPECT_NE(session.view().traced->image.color, render(deck_triangle_scene(Method::gouraud)).color);
    EXPECT_FALSE(session.status().busy);
}

TEST(UiSession, WithADelayTheReferenceWaitsForTheControlsToSettle) {
    // A drag: a new request every frame. With the window app's delay the (counted) reference
    // renderer runs for none of the intermediate steps, once for the last, and its image is the
    // last controls' one.
    std::atomic<int> calls{0};
    std::atomic<float> last_kd{-1.0f};
    Session session([&](const nlohmann::json& doc, const Scene& scene, const std::filesystem::path&) {
        ++calls;
        last_kd = read_controls(doc).kd.x;
        return ReferenceImage{std::make_shared<const Framebuffer>(render(scene)), "fake", ""};
    });
    session.set_reference_delay(std::chrono::milliseconds(400));
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_EQ(calls.load(), 1);
    SceneControls c = session.controls();
    for (int i = 1; i <= 10; ++i) {
        c.kd.x = 0.05f * float(i);
        session.set_controls(c);
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        session.poll();
    }
    session.wait_idle();
    EXPECT_EQ(calls.load(), 2) << "one reference for the whole drag";
    EXPECT_FLOAT_EQ(last_kd.load(), 0.5f);
    ASSERT_TRUE(session.view().complete);
    ASSERT_TRUE(session.view().reference.image);
    EXPECT_EQ(session.view().reference.image->color, session.view().traced->image.color);

    // Without the delay (headless export and tests), every settled request gets its reference.
    Session immediate([&](const nlohmann::json&, const Scene& scene, const std::filesystem::path&) {
        ++calls;
        return ReferenceImage{std::make_shared<const Framebuffer>(render(scene)), "fake", ""};
    });
    calls = 0;
    ASSERT_TRUE(immediate.open(testing::lesson("deck-triangle.json")).ok());
    immediate.wait_idle();
    immediate.set_controls(c);
    immediate.wait_idle();
    EXPECT_EQ(calls.load(), 2);
}

TEST(UiSession, ADragsRendersReuseTheMemoryTheScreenLetGoOf) {
    // Each control step re-renders; once the UI has taken the newer snapshot the older recording
    // and images are drawn into again: two recordings alternate (the one on screen and the one
    // being drawn), and every result is the one a fresh render of those controls gives.
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    std::set<const Traced*> recordings;
    std::set<const Framebuffer*> images;
    SceneControls c = session.controls();
    for (int i = 1; i <= 6; ++i) {
        c.light_position.x = 1.0f + 0.1f * float(i);
        c.method = i % 2 ? Method::phong : Method::gouraud;
        session.set_controls(c);
        session.wait_idle();
        const Snapshot& v = session.view();
        ASSERT_TRUE(v.complete);
        ASSERT_TRUE(v.traced && v.scene);
        recordings.insert(v.traced.get());
        for (const auto& image : v.images) {
            ASSERT_TRUE(image);
            if (image.get() != &v.traced->image) images.insert(image.get());
        }
        const Result<Traced> fresh = render_traced(*v.scene);
        ASSERT_TRUE(fresh.ok());
        EXPECT_EQ(v.traced->image.color, fresh->image.color) << "step " << i;
        EXPECT_EQ(v.traced->recording.step_count(), fresh->recording.step_count()) << "step " << i;
        for (std::size_t m = 0; m < kCompareMethods.size(); ++m) {
            Scene variant = *v.scene;
            variant.shading.method = kCompareMethods[m];
            EXPECT_EQ(v.images[m]->color, render(variant).color) << "step " << i << ", " << method_label(kCompareMethods[m]);
        }
    }
    EXPECT_LE(recordings.size(), 2u) << "the recordings' memory is reused";
    EXPECT_LE(images.size(), 4u) << "the other methods' images are reused";
}

TEST(UiSession, ABadFileIsAnErrorAndKeepsNothingHalfLoaded) {
    const std::filesystem::path d = temp_dir("bad");
    std::ofstream(d / "bad.json") << R"({"mesh": {"type": "gaussian", "size": 0}})";
    Session session;
    const Result<bool> r = session.open(d / "bad.json");
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(testing::contains(r.error().message(), "/mesh/size")) << r.error().message();
    EXPECT_FALSE(session.open(d / "missing.json").ok());
}

TEST(UiKeys, NamesParseAndMoveTheStep) {
    Result<std::vector<Key>> keys = parse_key_list("Right, Right,Up,Space,PageDown,F11");
    ASSERT_TRUE(keys.ok());
    EXPECT_EQ(keys->size(), 6u);
    EXPECT_EQ((*keys)[2], Key::up);
    EXPECT_FALSE(parse_key_list("Right,Sideways").ok());
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    AppState s;
    handle_key(Key::up, &s, &t.recording);
    EXPECT_EQ(t.recording.step(s.view.step).kind, StepKind::scanline);
    handle_key(Key::right, &s, &t.recording);
    EXPECT_EQ(t.recording.step(s.view.step).kind, StepKind::pixel);
    handle_key(Key::end, &s, &t.recording);
    EXPECT_EQ(s.view.step, t.recording.step_count() - 1);
    handle_key(Key::page_up, &s, &t.recording);
    EXPECT_EQ(t.recording.step(s.view.step).kind, StepKind::scanline);
    handle_key(Key::home, &s, &t.recording);
    EXPECT_EQ(s.view.step, 0u);
    handle_key(Key::presentation, &s, &t.recording);
    EXPECT_TRUE(s.view.presentation);
    EXPECT_FLOAT_EQ(s.view.scale, 2.0f);
    handle_key(Key::space, &s, &t.recording);
    EXPECT_TRUE(s.view.playback.playing);
}

TEST(UiStateFile, SavedAndReopenedGivesTheSameView) {
    const std::filesystem::path d = temp_dir("state");
    ViewState s;
    s.step = 17;
    s.tab = Tab::compare;
    s.stage.mode = StageMode::mesh;
    s.stage.zoom = 3.5f;
    s.stage.center = ImVec2(100.5f, 42.0f);
    s.stage.grid = false;
    s.panels.controls = false;
    s.presentation = true;
    s.scale = 2.5f;
    s.mach.row = 123;
    SceneControls c;
    c.method = Method::phong;
    c.ns = 42;
    ASSERT_TRUE(save_state_file(d / "s.json", s, testing::lesson("deck-triangle.json"), c).ok());
    ViewState r;
    Result<LoadedState> loaded = load_state_file(d / "s.json", &r, SceneControls{});
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    EXPECT_EQ(std::filesystem::weakly_canonical(loaded->scene), std::filesystem::weakly_canonical(testing::lesson("deck-triangle.json")));
    ASSERT_TRUE(loaded->controls.has_value());
    EXPECT_EQ(loaded->controls->method, Method::phong);
    EXPECT_FLOAT_EQ(loaded->controls->ns, 42.0f);
    EXPECT_EQ(r.step, 17u);
    EXPECT_EQ(r.tab, Tab::compare);
    EXPECT_EQ(r.stage.mode, StageMode::mesh);
    EXPECT_FLOAT_EQ(r.stage.zoom, 3.5f);
    EXPECT_FLOAT_EQ(r.stage.center.x, 100.5f);
    EXPECT_FALSE(r.stage.grid);
    EXPECT_FALSE(r.panels.controls);
    EXPECT_TRUE(r.presentation);
    EXPECT_FLOAT_EQ(r.scale, 2.5f);
    EXPECT_EQ(r.mach.row, 123);
    // Bad values name the place.
    std::ofstream(d / "bad.json") << R"({"shadestep_state": 1, "stage": {"zoom": "big"}})";
    Result<LoadedState> bad = load_state_file(d / "bad.json", &r, SceneControls{});
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().place, "/stage/zoom");
}

TEST(UiPaths, LessonsAreFoundFromTheConfiguredSourceTreeOrTheInstallPrefix) {
    namespace fs = std::filesystem;
    const fs::path d = temp_dir("paths");
    const auto scene_in = [](const fs::path& lessons) {
        fs::create_directories(lessons / "scenes");
        std::ofstream(lessons / "scenes" / "deck-triangle.json") << "{}";
        return fs::weakly_canonical(lessons / "scenes" / "deck-triangle.json");
    };
    // A build folder anywhere (here not beside the sources): its executables read the sources' lessons.
    const fs::path source_scene = scene_in(d / "src" / "lessons");
    fs::create_directories(d / "elsewhere" / "build" / "app");
    const ConfiguredTree tree{d / "elsewhere" / "build", d / "src" / "lessons"};
    EXPECT_EQ(find_lesson_scene(d / "elsewhere" / "build" / "app", "deck-triangle.json", tree), source_scene);
    EXPECT_EQ(find_lessons_dir(d / "elsewhere" / "build" / "app", tree), fs::weakly_canonical(d / "src" / "lessons"));
    // Installed: <prefix>/bin reads <prefix>/share/shadestep/lessons, never the source tree.
    fs::create_directories(d / "prefix" / "bin");
    EXPECT_FALSE(find_lesson_scene(d / "prefix" / "bin", "deck-triangle.json", tree).has_value());
    const fs::path installed_scene = scene_in(d / "prefix" / "share" / "shadestep" / "lessons");
    EXPECT_EQ(find_lesson_scene(d / "prefix" / "bin", "deck-triangle.json", tree), installed_scene);
    EXPECT_EQ(lesson_dirs(d / "prefix" / "bin", tree), (std::vector<fs::path>{d / "prefix" / "bin" / ".." / "share" / "shadestep" / "lessons"}));
    // A folder whose name merely starts like the build folder's is not inside it.
    fs::create_directories(d / "elsewhere" / "build2" / "app");
    EXPECT_FALSE(find_lesson_scene(d / "elsewhere" / "build2" / "app", "deck-triangle.json", tree).has_value());
    EXPECT_FALSE(find_lesson_scene(d / "nowhere", "deck-triangle.json", tree).has_value());
    // This build's own executables find this source tree's lessons, wherever the build folder is.
    const auto own = find_lessons_dir(fs::path(SHADESTEP_VIEW).parent_path());
    ASSERT_TRUE(own.has_value());
    EXPECT_EQ(*own, fs::weakly_canonical(SHADESTEP_LESSONS));
}

}  // namespace
}  // namespace shadestep::ui
