// ui::TextureStore over OpenGL textures, using only GL 1.1 entry points, so the same code serves
// the window app (libGL, OpenGL 3 context) and the headless renderer (libOSMesa, OpenGL 2 context).
// Compiled into each of them as a source file, not a library: each resolves gl* from its own GL.
#pragma once

#include "shadestep/ui/texture.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace shadestep {

class GlTextureStore final : public ui::TextureStore {
public:
    ~GlTextureStore() override;
    // Upload (or update) the texture for `key`; nearest filtering, top row first (uv (0,0) = top-left).
    ui::Texture upload(const std::string& key, const Framebuffer& image) override;

private:
    struct Entry {
        unsigned id = 0;  // GLuint
        int w = 0, h = 0;
    };
    std::map<std::string, Entry> textures_;
    std::vector<std::uint8_t> scratch_;
};

}  // namespace shadestep
