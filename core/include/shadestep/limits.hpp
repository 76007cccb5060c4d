// Input limits: how much a scene or OBJ file may ask for. Files are untrusted (lesson packs and
// meshes are passed around), so every reader checks sizes BEFORE it allocates, and input beyond
// a limit is an InputError naming the limit and how to raise it, never an out-of-memory kill.
// The defaults are documented in the README; the CLI raises them with --max-file-mib and
// --max-polygons (the recording cap is TraceFilter::max_bytes, --max-recording-mib).
#pragma once

#include <cstddef>
#include <cstdint>

namespace shadestep {

struct Limits {
    std::uintmax_t max_scene_file_bytes = 64ull << 20;  // scene JSON (file or text): 64 MiB
    std::uintmax_t max_obj_file_bytes = 256ull << 20;   // OBJ file: 256 MiB
    // Polygons in one mesh, and positions (distinct points) in one mesh. 4,000,000 keeps the
    // worst case near 1.2 GB of peak memory (measured: `shadestep render` of a 139 MB OBJ of
    // 3,993,138 triangles over 2,000,000 vertices, normals averaged, about 300 bytes per
    // triangle), and is twice the largest generated mesh (a Gaussian of size 1000 or a
    // 1000x1000 sphere: 2,000,000 triangles). JSON arrays are cut at the same count while the
    // document is built.
    std::size_t max_polygons = 4'000'000;
    std::size_t max_positions = 4'000'000;
};

}  // namespace shadestep
