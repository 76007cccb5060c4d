#include "png.hpp"

#include "shadestep/atomic_file.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>

namespace shadestep::io {

namespace {
void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}
}  // namespace

std::string encode_png(const Framebuffer& image) {
    std::string out;
    if (image.width <= 0 || image.height <= 0) return out;
    const int stride = image.width * 4;
    // Row 0 of the framebuffer is the bottom row: hand stb the last row first with a negative stride.
    const auto* bottom = reinterpret_cast<const unsigned char*>(image.color.data());
    const unsigned char* top_row = bottom + std::size_t(image.height - 1) * std::size_t(stride);
    stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 4, top_row, -stride);
    return out;
}

Result<bool> write_png(const std::filesystem::path& path, const Framebuffer& image) {
    const std::string bytes = encode_png(image);
    if (bytes.empty()) return InputError{path.string(), "", "cannot encode an empty image"};
    return write_file_atomic(path, bytes);
}

Result<Framebuffer> read_png(const std::filesystem::path& path) {
    int w = 0, h = 0, n = 0;
    unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!pixels) return InputError{path.string(), "", std::string("cannot read PNG: ") + stbi_failure_reason()};
    Framebuffer fb(w, h, Rgba8{});
    for (int y = 0; y < h; ++y)
        std::memcpy(&fb.color[fb.index(0, h - 1 - y)], pixels + std::size_t(y) * std::size_t(w) * 4, std::size_t(w) * 4);
    stbi_image_free(pixels);
    return fb;
}

}  // namespace shadestep::io
