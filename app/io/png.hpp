// PNG output of a framebuffer (top row first, as image viewers expect: OpenGL's bottom-left
// origin is flipped on the way out).
#pragma once

#include "shadestep/color.hpp"
#include "shadestep/error.hpp"

#include <filesystem>
#include <string>

namespace shadestep::io {

// Encode RGBA8 rows (row 0 = bottom, as in Framebuffer) as PNG bytes.
std::string encode_png(const Framebuffer& image);
// Encode and write atomically.
Result<bool> write_png(const std::filesystem::path& path, const Framebuffer& image);
// Decode a PNG (for tests and golden comparisons) back into a bottom-up framebuffer.
Result<Framebuffer> read_png(const std::filesystem::path& path);

}  // namespace shadestep::io
