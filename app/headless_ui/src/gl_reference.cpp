#include "shadestep/gl/gl_render.hpp"
#include "shadestep/headless_ui/headless_ui.hpp"

namespace shadestep::headless_ui {

ui::ReferenceRenderer gl_reference_renderer() {
    return [](const nlohmann::json&, const Scene& scene, const std::filesystem::path&) {
        ui::ReferenceImage out;
        Result<gl::GlMethod> method = gl::gl_method_for(scene);
        if (!method) {
            out.reason = method.error().reason;
            return out;
        }
        out.label = gl::to_string(*method);
        // gl_render makes its own context current on this (worker) thread.
        Result<Framebuffer> image = gl::gl_render(scene, *method);
        if (!image) {
            out.reason = image.error().message();
            return out;
        }
        out.image = std::make_shared<const Framebuffer>(std::move(*image));
        return out;
    };
}

}  // namespace shadestep::headless_ui
