#include "oracle_support.hpp"

#include "png.hpp"
#include "shadestep/render.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace shadestep::oracle {

namespace {
std::unique_ptr<gl::HeadlessContext>& shared_context() {
    static std::unique_ptr<gl::HeadlessContext> ctx;
    return ctx;
}

// Release the shared context when the tests end, before exit(): destroying an OSMesa context from
// a static destructor runs after Mesa's own exit-time teardown and crashes inside Mesa.
class ReleaseSharedContext : public ::testing::Environment {
public:
    void TearDown() override { shared_context().reset(); }
};
[[maybe_unused]] const auto* const kRelease = ::testing::AddGlobalTestEnvironment(new ReleaseSharedContext);

// Every image the suite draws with OpenGL, for GlBackends.OracleImagesAreIdentical: per test, one
// line per draw (its size and an FNV-1a hash of its colour and its 24-bit depth), written to
// SHADESTEP_ORACLE_IMAGES/<backend>/<Suite.Test>.txt when the test ends. The suite is built once
// per backend (OSMesa, EGL); the ctest compares the two folders file by file.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = 1469598103934665603ull) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
    return h;
}

class ImageLog : public ::testing::EmptyTestEventListener {
public:
    void add(const Framebuffer& fb) {
        char line[96];
        std::snprintf(line, sizeof line, "%dx%d colour %016llx depth %016llx\n", fb.width, fb.height,
                      static_cast<unsigned long long>(fnv1a(fb.color.data(), fb.color.size() * sizeof(Rgba8))),
                      static_cast<unsigned long long>(fnv1a(fb.depth.data(), fb.depth.size() * sizeof(fb.depth[0]))));
        lines_ += line;
    }
    void OnTestStart(const ::testing::TestInfo&) override { lines_.clear(); }
    void OnTestEnd(const ::testing::TestInfo& info) override {
        if (lines_.empty()) return;
        std::string name = std::string(info.test_suite_name()) + "." + info.name();
        for (char& c : name)
            if (c == '/') c = '_';
        const std::filesystem::path dir = std::filesystem::path(SHADESTEP_ORACLE_IMAGES) / gl::backend_name();
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        std::ofstream(dir / (name + ".txt"), std::ios::binary | std::ios::trunc) << lines_;
    }

private:
    std::string lines_;
};

ImageLog& image_log() {
    // Owned by GoogleTest's listener list once appended (it deletes its listeners at exit).
    static ImageLog* log = [] {
        auto* l = new ImageLog;
        ::testing::UnitTest::GetInstance()->listeners().Append(l);
        return l;
    }();
    return *log;
}
[[maybe_unused]] ImageLog& kImageLog = image_log();  // registered before main's RUN_ALL_TESTS

Result<Framebuffer> logged(Result<Framebuffer> image) {
    if (image) image_log().add(*image);
    return image;
}
}  // namespace

gl::HeadlessContext& context(int width, int height) {
    auto& ctx = shared_context();
    if (!ctx || ctx->width() != width || ctx->height() != height) {
        ctx.reset();
        auto made = gl::create_headless_context(width, height);
        if (!made) throw std::runtime_error(made.error().message());
        ctx = std::move(*made);
    }
    return *ctx;
}

Result<Framebuffer> gl_draw(const Scene& scene, gl::GlMethod method) {
    return logged(gl::gl_render(context(scene.viewport.x + scene.viewport.width, scene.viewport.y + scene.viewport.height), scene, method));
}

Result<Framebuffer> gl_draw_with_shaders(const Scene& scene, const std::string& vertex, const std::string& fragment) {
    return logged(gl::gl_render_with_shaders(context(scene.viewport.x + scene.viewport.width, scene.viewport.y + scene.viewport.height), scene, vertex, fragment));
}

PixelMask gl_coverage(const Scene& scene) {
    auto image = gl_draw(coverage_scene(scene), gl::GlMethod::gl_vertex_color);
    if (!image) throw std::runtime_error(image.error().message());
    return coverage_from_alpha(*image, 0);
}

PixelMask core_coverage(const Scene& scene) { return shadestep::core_coverage(scene); }

Scene with_shading(Scene scene, Method method, LightingForm form) {
    scene.shading.method = method;
    scene.shading.lighting = form;
    return scene;
}

Mesh make_mesh(const std::vector<PolygonSpec>& polygons) {
    Mesh mesh;
    for (const PolygonSpec& p : polygons) {
        Polygon poly;
        poly.first = std::uint32_t(mesh.indices.size());
        poly.count = std::uint32_t(p.corners.size());
        for (std::size_t k = 0; k < p.corners.size(); ++k) {
            mesh.positions.push_back(p.corners[k]);
            Vertex v;
            v.position = std::uint32_t(mesh.positions.size() - 1);
            v.normal = p.normals.size() == p.corners.size() ? p.normals[k] : p.normals.at(0);
            mesh.vertices.push_back(v);
            mesh.indices.push_back(std::uint32_t(mesh.vertices.size() - 1));
        }
        mesh.polygons.push_back(poly);
    }
    return mesh;
}

Scene flat_scene(int w, int h, float l, float r, float b, float t) {
    Scene s;
    s.name = "hand-made";
    s.viewport = {0, 0, w, h, 0.0f, 1.0f};
    s.camera.eye = {0, 0, 0};
    s.camera.center = {0, 0, -1};
    s.camera.up = {0, 1, 0};
    s.camera.perspective = false;
    s.camera.left = l;
    s.camera.right = r;
    s.camera.bottom = b;
    s.camera.top = t;
    s.camera.near_val = -1;
    s.camera.far_val = 1;
    s.clear_color = {0, 0, 0, 0};
    return s;
}

std::filesystem::path failure_dir() {
    const std::filesystem::path dir = SHADESTEP_ORACLE_OUT;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return dir;
}

std::string write_failure_images(const std::string& tag, const Framebuffer& core, const Framebuffer& gl,
                                 const CompareOptions& options) {
    const std::filesystem::path dir = failure_dir();
    const auto core_path = dir / (tag + "-core.png");
    const auto gl_path = dir / (tag + "-gl.png");
    const auto diff_path = dir / (tag + "-diff.png");
    std::string note;
    for (const auto& [path, image] : {std::pair{core_path, &core}, std::pair{gl_path, &gl}}) {
        if (auto w = io::write_png(path, *image); !w) note += " (" + w.error().message() + ")";
    }
    if (auto w = io::write_png(diff_path, diff_heat_map(core, gl, options)); !w) note += " (" + w.error().message() + ")";
    return "images: " + core_path.string() + ", " + gl_path.string() + ", " + diff_path.string() + note;
}

std::string mask_ascii(const PixelMask& mask) {
    std::string out;
    for (int y = mask.height - 1; y >= 0; --y) {
        for (int x = 0; x < mask.width; ++x) out += mask.at(x, y) ? '#' : '.';
        out += '\n';
    }
    return out;
}

}  // namespace shadestep::oracle
