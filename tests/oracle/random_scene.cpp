#include "random_scene.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <sstream>

namespace shadestep::oracle {
namespace {

// splitmix64: tiny, well mixed, identical everywhere.
class Rng {
public:
    // Seeds are hashed first: nearby seeds must not give shifted copies of one stream.
    explicit Rng(std::uint64_t seed) : state_(seed ^ 0x5DEECE66Dull) { state_ = next() ^ (seed << 17); next(); }
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    float unit() { return float(next() >> 40) / float(1u << 24); }                 // [0, 1)
    float range(float lo, float hi) { return lo + (hi - lo) * unit(); }
    int integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }  // [lo, hi]
    bool chance(float p) { return unit() < p; }
    glm::vec3 vec(float lo, float hi) { return {range(lo, hi), range(lo, hi), range(lo, hi)}; }
    glm::vec3 direction() {
        for (;;) {
            const glm::vec3 v = vec(-1, 1);
            const float l2 = glm::dot(v, v);
            if (l2 > 0.01f && l2 <= 1.0f) return v / std::sqrt(l2);
        }
    }
    glm::vec4 color(float lo, float hi) { return {range(lo, hi), range(lo, hi), range(lo, hi), 1.0f}; }

private:
    std::uint64_t state_;
};

struct Choices {
    std::string text;
};

void add_polygon(Mesh& mesh, const std::vector<glm::vec3>& corners, const std::vector<glm::vec3>& normals) {
    Polygon poly;
    poly.first = std::uint32_t(mesh.indices.size());
    poly.count = std::uint32_t(corners.size());
    for (std::size_t k = 0; k < corners.size(); ++k) {
        mesh.positions.push_back(corners[k]);
        Vertex v;
        v.position = std::uint32_t(mesh.positions.size() - 1);
        v.normal = normals[k];
        mesh.vertices.push_back(v);
        mesh.indices.push_back(std::uint32_t(mesh.vertices.size() - 1));
    }
    mesh.polygons.push_back(poly);
}

Scene generate(std::uint64_t seed, Choices* why) {
    Rng rng(seed);
    std::ostringstream text;
    Scene s;
    s.name = "random-" + std::to_string(seed);

    // Viewport and camera.
    const int w = rng.integer(24, 128), h = rng.integer(24, 128);
    s.viewport = {0, 0, w, h, 0.0f, 1.0f};
    if (rng.chance(0.2f)) {  // a viewport away from the window's corner: nothing may be drawn outside it
        s.viewport.x = rng.integer(1, 9);
        s.viewport.y = rng.integer(1, 9);
    }
    if (rng.chance(0.15f)) {  // a non-default depth range now and then
        s.viewport.depth_near = rng.range(0.0f, 0.3f);
        s.viewport.depth_far = rng.range(0.7f, 1.0f);
    }
    const glm::vec3 center = rng.vec(-0.5f, 0.5f);
    const float distance = rng.range(3.0f, 6.0f);
    s.camera.eye = center + rng.direction() * distance;
    s.camera.center = center;
    s.camera.up = glm::normalize(glm::vec3(0, 1, 0) + rng.vec(-0.3f, 0.3f));
    if (std::abs(glm::dot(glm::normalize(s.camera.center - s.camera.eye), s.camera.up)) > 0.95f)
        s.camera.up = {1, 0, 0};
    s.camera.perspective = rng.chance(0.5f);
    if (s.camera.perspective) {
        s.camera.fovy = rng.range(30.0f, 90.0f);
        s.camera.aspect = rng.chance(0.5f) ? 0.0f : rng.range(0.6f, 1.8f);
        s.camera.near_val = rng.range(0.5f, 2.5f);
        s.camera.far_val = distance + rng.range(1.0f, 8.0f);
    } else {
        const float half = rng.range(1.5f, 3.0f);
        const float aspect = float(w) / float(h);
        const glm::vec2 shift = {rng.range(-0.5f, 0.5f), rng.range(-0.5f, 0.5f)};
        s.camera.left = -half * aspect + shift.x;
        s.camera.right = half * aspect + shift.x;
        s.camera.bottom = -half + shift.y;
        s.camera.top = half + shift.y;
        s.camera.near_val = distance - rng.range(1.0f, 4.0f);
        s.camera.far_val = distance + rng.range(1.0f, 4.0f);
    }
    text << "seed " << seed << ": viewport " << s.viewport.x << "," << s.viewport.y << " " << w << "x" << h
         << (s.camera.perspective ? " perspective" : " ortho");

    // Geometry around the centre: ordinary, thin, large (off-screen), sub-pixel triangles and quads.
    const int count = rng.integer(4, 48);
    int kinds[5] = {0, 0, 0, 0, 0};
    const bool unit_normals = rng.chance(0.6f);
    for (int i = 0; i < count; ++i) {
        const float pick = rng.unit();
        const glm::vec3 c = center + rng.vec(-2.0f, 2.0f);
        std::vector<glm::vec3> corners;
        int kind = 0;
        if (pick < 0.40f) {  // ordinary
            const float size = rng.range(0.2f, 1.5f);
            for (int k = 0; k < 3; ++k) corners.push_back(c + rng.vec(-size, size));
        } else if (pick < 0.55f) {  // thin: a sliver along a random direction
            kind = 1;
            const glm::vec3 d = rng.direction() * rng.range(1.0f, 3.0f);
            const glm::vec3 e = rng.direction() * rng.range(0.002f, 0.03f);
            corners = {c - d, c + d, c + e};
        } else if (pick < 0.68f) {  // large, mostly off-screen
            kind = 2;
            for (int k = 0; k < 3; ++k) corners.push_back(c + rng.vec(-12.0f, 12.0f));
        } else if (pick < 0.80f) {  // sub-pixel
            kind = 3;
            const float size = rng.range(0.0005f, 0.02f);
            for (int k = 0; k < 3; ++k) corners.push_back(c + rng.vec(-size, size));
        } else {  // a planar convex quad (drawn as a fan)
            kind = 4;
            const glm::vec3 a = rng.direction(), b0 = rng.direction();
            const glm::vec3 b = glm::normalize(b0 - a * glm::dot(a, b0) + glm::vec3(1e-3f));
            const float sa = rng.range(0.3f, 1.5f), sb = rng.range(0.3f, 1.5f);
            corners = {c - a * sa - b * sb, c + a * sa - b * sb * rng.range(0.5f, 1.0f), c + a * sa + b * sb,
                       c - a * sa * rng.range(0.5f, 1.0f) + b * sb};
        }
        ++kinds[kind];
        std::vector<glm::vec3> normals;
        const bool one_normal = rng.chance(0.3f);
        const glm::vec3 shared = rng.direction();
        for (std::size_t k = 0; k < corners.size(); ++k) {
            glm::vec3 n = one_normal ? shared : rng.direction();
            if (!unit_normals) n *= rng.range(0.3f, 2.5f);
            normals.push_back(n);
        }
        add_polygon(s.mesh, corners, normals);
    }
    s.normalize = unit_normals ? rng.chance(0.3f) : rng.chance(0.6f);
    text << ", " << count << " polygons (" << kinds[0] << " ordinary, " << kinds[1] << " thin, " << kinds[2] << " large, "
         << kinds[3] << " sub-pixel, " << kinds[4] << " quads)" << (s.normalize ? ", GL_NORMALIZE" : "")
         << (unit_normals ? "" : ", non-unit normals");

    // Lights, in eye space: 1-3, positional or directional, attenuation, spotlights.
    const int lights = rng.integer(1, 3);
    text << ", " << lights << " lights (";
    for (int i = 0; i < lights; ++i) {
        Light l;
        const bool positional = rng.chance(0.6f);
        if (positional) {
            const glm::vec3 p = rng.vec(-4.0f, 4.0f) + glm::vec3(0, 0, -distance + rng.range(-2.0f, 2.0f));
            l.position = {p, 1.0f};
        } else {
            l.position = {rng.direction() * rng.range(0.5f, 2.0f), 0.0f};
        }
        l.ambient = rng.chance(0.5f) ? glm::vec4(0, 0, 0, 1) : rng.color(0.0f, 0.3f);
        l.diffuse = rng.color(0.2f, 1.0f);
        l.specular = rng.color(0.0f, 1.0f);
        text << (i ? ", " : "") << (positional ? "positional" : "directional");
        if (positional && rng.chance(0.4f)) {
            l.constant_attenuation = rng.range(0.5f, 1.5f);
            l.linear_attenuation = rng.chance(0.7f) ? rng.range(0.0f, 0.4f) : 0.0f;
            l.quadratic_attenuation = rng.chance(0.5f) ? rng.range(0.0f, 0.1f) : 0.0f;
            text << "+attenuation";
        }
        if (positional && rng.chance(0.35f)) {
            const glm::vec3 target = glm::vec3(0, 0, -distance) + rng.vec(-1.0f, 1.0f);
            l.spot_direction = target - glm::vec3(l.position);
            l.spot_cutoff = rng.chance(0.2f) ? 90.0f : rng.range(10.0f, 80.0f);
            l.spot_exponent = rng.chance(0.3f) ? 0.0f : rng.range(0.0f, 64.0f);
            text << "+spot";
        }
        s.lights.push_back(l);
    }
    text << ")";

    s.light_model.ambient = rng.color(0.0f, 0.3f);
    s.light_model.local_viewer = rng.chance(0.5f);
    s.material.ambient = rng.color(0.0f, 1.0f);
    s.material.diffuse = rng.color(0.0f, 1.0f);
    s.material.diffuse.a = rng.chance(0.5f) ? 1.0f : rng.range(0.3f, 1.0f);
    s.material.specular = rng.chance(0.15f) ? glm::vec4(0, 0, 0, 1) : rng.color(0.0f, 1.0f);
    s.material.emission = rng.chance(0.7f) ? glm::vec4(0, 0, 0, 1) : rng.color(0.0f, 0.2f);
    const float shine_pick = rng.unit();
    s.material.shininess = shine_pick < 0.12f   ? 0.0f
                           : shine_pick < 0.2f  ? 128.0f
                           : shine_pick < 0.45f ? float(rng.integer(1, 128))
                                                : rng.range(0.0f, 128.0f);
    text << (s.light_model.local_viewer ? ", local viewer" : ", infinite viewer") << ", shininess "
         << s.material.shininess;

    // Clear colour: exact multiples of 1/255 (no ambiguity in its conversion), alpha 0.
    s.clear_color = {float(rng.integer(0, 255)) / 255.0f, float(rng.integer(0, 255)) / 255.0f,
                     float(rng.integer(0, 255)) / 255.0f, 0.0f};
    s.depth_test = rng.chance(0.75f);
    text << (s.depth_test ? ", depth test" : ", no depth test");
    if (why) why->text = text.str();
    return s;
}

}  // namespace

Scene random_scene(std::uint64_t seed) { return generate(seed, nullptr); }

std::string describe_random_scene(std::uint64_t seed) {
    Choices why;
    generate(seed, &why);
    return why.text;
}

}  // namespace shadestep::oracle
