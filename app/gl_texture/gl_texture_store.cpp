#include "gl_texture_store.hpp"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>

namespace shadestep {

GlTextureStore::~GlTextureStore() {
    for (auto& [key, e] : textures_) glDeleteTextures(1, &e.id);
}

ui::Texture GlTextureStore::upload(const std::string& key, const Framebuffer& image) {
    Entry& e = textures_[key];
    if (e.id == 0) {
        glGenTextures(1, &e.id);
        glBindTexture(GL_TEXTURE_2D, e.id);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_2D, e.id);
    // Top row first: uv (0,0) is the image's top-left.
    const std::size_t row = std::size_t(image.width) * 4;
    scratch_.resize(row * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
        const auto* src = reinterpret_cast<const std::uint8_t*>(&image.color[image.index(0, image.height - 1 - y)]);
        std::copy(src, src + row, scratch_.data() + row * std::size_t(y));
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (e.w == image.width && e.h == image.height) {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, scratch_.data());
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, scratch_.data());
        e.w = image.width;
        e.h = image.height;
    }
    return ui::Texture{reinterpret_cast<ImTextureID>(std::uintptr_t(e.id)), e.w, e.h};
}

}  // namespace shadestep
