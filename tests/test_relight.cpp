// KeptFragments and relight_into (a light drag's shortcut): the image relit from the kept
// fragments is render_into's under the new lights bit for bit (colour and depth), for every
// method, lighting form and flat vertex, with depth test, fans and the deck's scanline fill,
// perspective, an offset viewport, clipped polygons and 1 or 2 threads; kept fragments fit
// only a scene whose polygons did not move; a cancelled render or a moved polygon is refused,
// and the target is then left as it was.
#include "raster_fixtures.hpp"

#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

namespace shadestep {
namespace {

using testing::add_polygon;
using testing::pixel_scene;
using testing::random_grid_mesh;

struct Change {
    std::string what;
    std::function<void(Scene&)> apply;
};

// What a light drag, the light panel and the material panel change.
std::vector<Change> light_changes() {
    return {
        {"light moved", [](Scene& s) { s.lights.at(0).position += glm::vec4(0.7f, -0.4f, 0.3f, 0.0f); }},
        {"light made positional, nearer",
         [](Scene& s) { s.lights.at(0).position = glm::vec4(0.2f, 0.9f, 1.5f, 1.0f); }},
        {"diffuse and specular colours", [](Scene& s) {
             s.lights.at(0).diffuse = glm::vec4(0.9f, 0.3f, 0.6f, 1.0f);
             s.lights.at(0).specular = glm::vec4(0.2f, 1.0f, 0.4f, 1.0f);
         }},
        {"a second light", [](Scene& s) {
             Light l;
             l.position = glm::vec4(-1.0f, 0.5f, 0.5f, 0.0f);
             l.diffuse = glm::vec4(0.3f, 0.3f, 0.9f, 1.0f);
             s.lights.push_back(l);
         }},
        {"local viewer and ambient", [](Scene& s) {
             s.light_model.local_viewer = !s.light_model.local_viewer;
             s.light_model.ambient = glm::vec4(0.4f, 0.1f, 0.1f, 1.0f);
         }},
        {"material", [](Scene& s) {
             s.material.shininess = 7.0f;
             s.material.specular = glm::vec4(0.8f, 0.8f, 0.2f, 1.0f);
             s.material.diffuse = glm::vec4(0.2f, 0.7f, 0.3f, 0.6f);
         }},
        {"clear colour", [](Scene& s) { s.clear_color = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f); }},
    };
}

void expect_same(const Framebuffer& got, const Framebuffer& want, const std::string& what) {
    ASSERT_EQ(got.width, want.width) << what;
    ASSERT_EQ(got.height, want.height) << what;
    std::size_t colour_diff = 0, depth_diff = 0, first = got.color.size();
    for (std::size_t i = 0; i < want.color.size(); ++i) {
        if (!(got.color[i] == want.color[i])) {
            ++colour_diff;
            first = std::min(first, i);
        }
        depth_diff += got.depth[i] == want.depth[i] ? 0 : 1;
    }
    EXPECT_EQ(colour_diff, 0u) << what << " (first at x " << (first % std::size_t(want.width)) << ", y "
                               << (first / std::size_t(want.width)) << ")";
    EXPECT_EQ(depth_diff, 0u) << what;
}

// Render `scene` keeping its fragments, then relight every change from them (each from the
// same kept fragments) and compare with a full render of the changed scene.
void expect_relit_equals_rendered(const Scene& scene, const std::string& what) {
    for (int threads : {1, 2}) {
        RenderOptions options;
        options.threads = threads;
        KeptFragments kept;
        Framebuffer first;
        render_into(first, scene, options, nullptr, &kept);
        expect_same(first, render(scene), what + ": the keeping render");
        ASSERT_TRUE(kept.fit(scene)) << what;
        Framebuffer relit;
        for (const Change& change : light_changes()) {
            Scene changed = scene;
            if (changed.lights.empty()) changed.lights.push_back(Light{});
            change.apply(changed);
            const std::string label = what + ", " + change.what + ", " + std::to_string(threads) + " thread(s)";
            ASSERT_TRUE(kept.fit(changed)) << label;
            ASSERT_TRUE(relight_into(relit, changed, kept, options)) << label;
            expect_same(relit, render(changed), label);
        }
    }
}

Scene with(Scene s, Method method, LightingForm form = LightingForm::fixed_function) {
    s.shading.method = method;
    s.shading.lighting = form;
    return s;
}

TEST(Relight, DeckGaussianEveryMethodAndForm) {
    const Scene flat = deck_gaussian_scene(40, NormalOption::deck_face, Method::flat);
    expect_relit_equals_rendered(flat, "flat, last vertex");
    Scene first = flat;
    first.shading.flat_vertex = FlatVertex::first;
    expect_relit_equals_rendered(first, "flat, first vertex");
    Scene centroid = flat;
    centroid.shading.flat_vertex = FlatVertex::centroid;
    expect_relit_equals_rendered(centroid, "flat, centroid");
    const Scene gouraud = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    expect_relit_equals_rendered(gouraud, "gouraud");
    expect_relit_equals_rendered(with(gouraud, Method::gouraud, LightingForm::deck_shader), "gouraud, deck shader");
    const Scene phong = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::phong);
    expect_relit_equals_rendered(with(phong, Method::phong), "phong, fixed function");
    expect_relit_equals_rendered(with(phong, Method::phong, LightingForm::deck_shader), "phong, deck shader");
    expect_relit_equals_rendered(with(phong, Method::phong, LightingForm::deck_shader_clamped), "phong, deck shader clamped");
    expect_relit_equals_rendered(with(phong, Method::phong, LightingForm::phong_reflection), "phong, V.R");
    expect_relit_equals_rendered(deck_gaussian_scene(40, NormalOption::deck_vertex, Method::color), "color");
}

TEST(Relight, TheLightingFormMayChangeToo) {
    const Scene phong = with(deck_gaussian_scene(40, NormalOption::deck_vertex, Method::phong), Method::phong);
    KeptFragments kept;
    Framebuffer image;
    render_into(image, phong, RenderOptions{}, nullptr, &kept);
    for (LightingForm form : {LightingForm::deck_shader, LightingForm::deck_shader_clamped, LightingForm::phong_reflection}) {
        const Scene changed = with(phong, Method::phong, form);
        ASSERT_TRUE(relight_into(image, changed, kept));
        expect_same(image, render(changed), std::string("phong as ") + to_string(form));
    }
}

TEST(Relight, DeckTrianglePerspectiveOffsetViewportAndRandomMeshes) {
    for (Method m : {Method::flat, Method::gouraud, Method::phong}) {
        expect_relit_equals_rendered(deck_triangle_scene(m), std::string("deck triangle ") + to_string(m));
        Scene p = deck_gaussian_scene(40, NormalOption::deck_vertex, m);
        p.camera.perspective = true;
        p.camera.fovy = 50.0f;
        p.camera.near_val = 0.5f;
        p.camera.far_val = 9.0f;
        p.camera.eye = glm::vec3(3.0f, 1.5f, 2.0f);
        p.viewport = Viewport{13, 29, 331, 297, 0.0f, 1.0f};
        expect_relit_equals_rendered(p, std::string("perspective, offset viewport ") + to_string(m));
    }
    std::mt19937 rng(5);
    for (Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        Scene s = pixel_scene(97, 83, m);
        s.mesh = random_grid_mesh(rng, 97, 83, 9, 7);
        expect_relit_equals_rendered(s, std::string("grid ") + to_string(m));
        s.depth_test = true;
        expect_relit_equals_rendered(s, std::string("grid with depth ") + to_string(m));
    }
}

TEST(Relight, QuadsAsFansAndByTheDecksScanlineFill) {
    for (PolygonFill fill : {PolygonFill::fan, PolygonFill::scanline}) {
        for (Method m : {Method::flat, Method::gouraud, Method::phong}) {
            Scene q = pixel_scene(120, 90, m);
            q.depth_test = true;
            q.shading.polygon_fill = fill;
            add_polygon(q.mesh, {{5, 3, 0.5f}, {110, 10, -0.5f}, {100, 85, 0.2f}, {12, 70, 0.0f}},
                        {{0, 0, 1}, {0.3f, 0, 1}, {0, 0.4f, 1}, {-0.2f, 0.1f, 1}});
            add_polygon(q.mesh, {{60, 5, -0.9f}, {118, 40, 0.9f}, {80, 88, -0.1f}, {30, 60, 0.3f}, {40, 20, 0.0f}},
                        {{0.1f, 0, 1}, {0, 0.2f, 1}, {0, 0, 1}, {-0.3f, 0, 1}, {0, -0.2f, 1}});
            for (FlatVertex v : {FlatVertex::last, FlatVertex::first, FlatVertex::centroid}) {
                q.shading.flat_vertex = v;
                expect_relit_equals_rendered(q, std::string("quads, ") + to_string(fill) + ", " + to_string(m) + ", " +
                                                    to_string(v));
                if (m != Method::flat) break;
            }
        }
    }
}

// The deck's Gaussian seen through a window narrower than the surface: polygons cross the view
// volume's sides and are clipped.
Scene clipped(Method m) {
    Scene s = deck_gaussian_scene(40, NormalOption::deck_vertex, m);
    s.camera.left = -1.0f;
    s.camera.right = 1.0f;
    return s;
}

TEST(Relight, ClippedPolygonsAreClippedAgainUnderTheNewLights) {
    for (Method m : {Method::gouraud, Method::color, Method::phong, Method::flat})
        expect_relit_equals_rendered(clipped(m), std::string("clipped ") + to_string(m));
    Scene near = clipped(Method::gouraud);  // the near plane too: the deck's surface cut in depth
    near.camera.near_val = -0.3f;
    expect_relit_equals_rendered(near, "clipped at the sides and the near plane");
}

TEST(Relight, KeptFragmentsFitOnlyTheSameGeometry) {
    const Scene scene = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    KeptFragments kept;
    EXPECT_FALSE(kept.fit(scene)) << "nothing kept yet";
    Framebuffer image;
    render_into(image, scene, RenderOptions{}, nullptr, &kept);
    ASSERT_TRUE(kept.fit(scene));
    const std::vector<Change> moves = {
        {"the eye", [](Scene& s) { s.camera.eye.x += 0.01f; }},
        {"the projection", [](Scene& s) { s.camera.top = 2.4f; }},
        {"the viewport", [](Scene& s) { s.viewport.width -= 1; }},
        {"the method", [](Scene& s) { s.shading.method = Method::phong; }},
        {"the interpolation", [](Scene& s) { s.shading.interpolation = Interpolation::screen_linear; }},
        {"the depth test", [](Scene& s) { s.depth_test = !s.depth_test; }},
        {"GL_NORMALIZE", [](Scene& s) { s.normalize = !s.normalize; }},
        {"the model transform", [](Scene& s) { s.model.scale.y = 1.5f; }},
        {"the normal transform", [](Scene& s) { s.normal_transform = NormalTransform::modelview; }},
        {"one mesh position", [](Scene& s) { s.mesh.positions[17].y += 1e-3f; }},
        {"one vertex normal", [](Scene& s) { s.mesh.vertices[17].normal.x += 1e-3f; }},
        {"one polygon less", [](Scene& s) { s.mesh.polygons.pop_back(); }},
    };
    for (const Change& move : moves) {
        Scene moved = scene;
        move.apply(moved);
        EXPECT_FALSE(kept.fit(moved)) << move.what;
        Framebuffer target = image;
        target.color[5] = Rgba8{1, 2, 3, 4};
        const Framebuffer before = target;
        EXPECT_FALSE(relight_into(target, moved, kept)) << move.what;
        EXPECT_EQ(target.color, before.color) << move.what << ": the target is left as it was";
        EXPECT_EQ(target.depth, before.depth) << move.what;
    }
    kept.clear();
    EXPECT_FALSE(kept.fit(scene)) << "cleared";
}

TEST(Relight, ARenderInSlicesKeepsTheSameFragments) {
    for (Method m : {Method::gouraud, Method::phong, Method::flat}) {
        const Scene scene = clipped(m);
        KeptFragments kept;
        Framebuffer image;
        {
            SlicedRender slices(image, scene, &kept);
            int polls = 0;
            while (!slices.advance(37)) {
                ++polls;
                ASSERT_FALSE(kept.fit(scene)) << "fits before the last slice";
            }
            EXPECT_GT(polls, 10);
        }
        EXPECT_EQ(image.color, render(scene).color) << to_string(m);
        ASSERT_TRUE(kept.fit(scene)) << to_string(m);
        for (const Change& change : light_changes()) {
            Scene changed = scene;
            change.apply(changed);
            Framebuffer relit;
            ASSERT_TRUE(relight_into(relit, changed, kept));
            expect_same(relit, render(changed), std::string("sliced ") + to_string(m) + ", " + change.what);
        }
    }
    // Given up half way (a newer request): nothing fits.
    const Scene scene = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    KeptFragments kept;
    Framebuffer image;
    SlicedRender slices(image, scene, &kept);
    slices.advance(100);
    EXPECT_FALSE(kept.fit(scene));
}

TEST(Relight, ACancelledRenderKeepsNothing) {
    const Scene scene = deck_gaussian_scene(40, NormalOption::deck_vertex, Method::gouraud);
    KeptFragments kept;
    Framebuffer image;
    render_into(image, scene, RenderOptions{}, nullptr, &kept);
    ASSERT_TRUE(kept.fit(scene));
    RenderControl control;
    control.cancel = true;
    render_into(image, scene, RenderOptions{}, &control, &kept);
    EXPECT_FALSE(kept.fit(scene));
}

}  // namespace
}  // namespace shadestep
