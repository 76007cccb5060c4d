// Shared pieces of the oracle suite: a reusable GL context, coverage passes, hand-made scenes,
// failure images.
#pragma once

#include "shadestep/compare.hpp"
#include "shadestep/gl/gl_render.hpp"
#include "shadestep/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shadestep::oracle {

// One context per test process, recreated when the size changes (llvmpipe keeps its compiled
// shader variants per context, so reuse makes the suite several times faster).
gl::HeadlessContext& context(int width, int height);

// gl_render into the shared context; ADD_FAILURE-free: returns the error.
Result<Framebuffer> gl_draw(const Scene& scene, gl::GlMethod method);
Result<Framebuffer> gl_draw_with_shaders(const Scene& scene, const std::string& vertex, const std::string& fragment);

// Coverage, the same way for both renderers: draw the scene with the vertex-colour method, depth
// test off, clear alpha 0; every fragment writes alpha 1, so alpha 255 = "some triangle covered
// this pixel" (the union over all triangles, independent of depth and of the shading).
PixelMask gl_coverage(const Scene& scene);
PixelMask core_coverage(const Scene& scene);

// The scene with these shading options.
Scene with_shading(Scene scene, Method method, LightingForm form = LightingForm::fixed_function);

// A mesh of the given polygons (object-space corners, one normal per corner).
struct PolygonSpec {
    std::vector<glm::vec3> corners;
    std::vector<glm::vec3> normals;  // one per corner, or one for all
};
Mesh make_mesh(const std::vector<PolygonSpec>& polygons);

// A w x h viewport with glOrtho(l, r, b, t, -1, 1) and the identity modelview (eye at the origin
// looking down -z), no lights, OpenGL's default material and light model, clear (0,0,0,0).
Scene flat_scene(int w, int h, float l, float r, float b, float t);

// Where failing comparisons write their images (created on demand).
std::filesystem::path failure_dir();
// Write <tag>-core.png, <tag>-gl.png, <tag>-diff.png; returns a message naming the files.
std::string write_failure_images(const std::string& tag, const Framebuffer& core, const Framebuffer& gl,
                                 const CompareOptions& options);

// Top-down ASCII picture of a mask ('#' set, '.' clear), for expectations and messages.
std::string mask_ascii(const PixelMask& mask);

}  // namespace shadestep::oracle
