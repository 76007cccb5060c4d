// Images reach the panels as texture handles. The panels never call GL: each app implements
// TextureStore for its own GL backend (OpenGL 3 in the window, OpenGL 2 under OSMesa).
#pragma once

#include "shadestep/color.hpp"

#include <imgui.h>

#include <string>

namespace shadestep::ui {

struct Texture {
    ImTextureID id = nullptr;  // what ImGui::Image / ImDrawList::AddImage take
    int w = 0, h = 0;          // pixels
    explicit operator bool() const { return id != nullptr; }
};

class TextureStore {
public:
    virtual ~TextureStore() = default;
    // Create or update the texture named `key` with `image` (rows bottom-up, as Framebuffer).
    // The texture is stored top row first, so uv (0,0) is the image's TOP-left corner.
    // Nearest-neighbour sampling: a pixel stays a crisp square when magnified.
    virtual Texture upload(const std::string& key, const Framebuffer& image) = 0;
};

}  // namespace shadestep::ui
