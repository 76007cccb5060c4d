// Hand-built scenes for rasterizer tests: glOrtho(0,W,0,H,-1,1) with an identity modelview,
// so object x, y ARE window coordinates and expectations can be computed by hand.
#pragma once

#include "shadestep/render.hpp"
#include "shadestep/scene.hpp"

#include <random>
#include <stdexcept>
#include <vector>

namespace shadestep::testing {

inline Scene pixel_scene(int width, int height, Method method) {
    Scene s;
    s.name = "test";
    s.viewport = Viewport{0, 0, width, height, 0.0f, 1.0f};
    s.camera.eye = {0, 0, 0};
    s.camera.center = {0, 0, -1};
    s.camera.up = {0, 1, 0};
    s.camera.perspective = false;
    s.camera.left = 0;
    s.camera.right = float(width);
    s.camera.bottom = 0;
    s.camera.top = float(height);
    s.camera.near_val = -1;
    s.camera.far_val = 1;
    s.lights = {Light{}};
    s.clear_color = {0, 0, 0, 0};
    s.shading.method = method;
    return s;
}

// Append a polygon with its own vertices (positions and normals given per corner).
inline void add_polygon(Mesh& m, const std::vector<glm::vec3>& corners, const std::vector<glm::vec3>& normals = {}) {
    if (!normals.empty() && normals.size() != corners.size()) throw std::invalid_argument("add_polygon: one normal per corner");
    Polygon p;
    p.first = std::uint32_t(m.indices.size());
    p.count = std::uint32_t(corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) {
        m.positions.push_back(corners[i]);
        Vertex v;
        v.position = std::uint32_t(m.positions.size() - 1);
        v.normal = normals.empty() ? glm::vec3(0, 0, 1) : normals[i];
        m.vertices.push_back(v);
        m.indices.push_back(std::uint32_t(m.vertices.size() - 1));
    }
    m.polygons.push_back(p);
}

// A grid of (nx+1) x (ny+1) points covering [0,W]x[0,H] exactly at the border, interior points
// jittered (some placed exactly on pixel centres or pixel edges), split into triangles with a
// random diagonal per cell. Shared positions make it a watertight mesh.
inline Mesh random_grid_mesh(std::mt19937& rng, int W, int H, int nx, int ny) {
    Mesh m;
    std::uniform_real_distribution<float> jitter(-0.25f, 0.25f);
    std::uniform_int_distribution<int> kind(0, 3);
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            float x = float(W) * float(i) / float(nx), y = float(H) * float(j) / float(ny);
            if (i > 0 && i < nx && j > 0 && j < ny) {
                const float cx = float(W) / float(nx), cy = float(H) / float(ny);
                x += jitter(rng) * cx;
                y += jitter(rng) * cy;
                switch (kind(rng)) {
                    case 0: x = std::floor(x) + 0.5f; y = std::floor(y) + 0.5f; break;  // on a pixel centre
                    case 1: y = std::floor(y) + 0.5f; break;                            // on a centre row
                    default: break;
                }
            }
            m.positions.push_back({x, y, 0});
            Vertex v;
            v.position = std::uint32_t(m.positions.size() - 1);
            v.normal = glm::normalize(glm::vec3(jitter(rng), jitter(rng), 1.0f));
            m.vertices.push_back(v);
        }
    }
    auto at = [&](int i, int j) { return std::uint32_t(j * (nx + 1) + i); };
    std::bernoulli_distribution diag(0.5);
    auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        m.polygons.push_back(Polygon{std::uint32_t(m.indices.size()), 3});
        m.indices.insert(m.indices.end(), {a, b, c});
    };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            if (diag(rng)) {
                tri(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                tri(at(i, j), at(i + 1, j + 1), at(i, j + 1));
            } else {
                tri(at(i, j), at(i + 1, j), at(i, j + 1));
                tri(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            }
        }
    return m;
}

}  // namespace shadestep::testing
