// The deck's illumination model  I = ka*Ia + sum_l Il [ kd (N.L) + ks (N.H)^ns ],
// evaluated the way OpenGL 2.1 fixed function does (spec eq. 2.4, Mesa ffvertex_prog.c):
//   c = e_cm + a_cm*a_cs + sum_i att_i spot_i ( a_cm*a_cli + max(N.L,0) d_cm*d_cli
//                                               + f_i max(N.H,0)^s s_cm*s_cli )
// and, as alternative forms, the deck's GLSL Phong fragment shader exactly as written and
// with its pow() argument clamped. Every term comes back, not only the sum.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <span>
#include <vector>

namespace shadestep {

// One glLight. Position and spot direction are already in EYE space (glLightfv multiplies
// them by the modelview current at the call; the scene loader does that).
struct Light {
    glm::vec4 position{0, 0, 1, 0};         // GL_POSITION; w = 0: directional
    glm::vec4 ambient{0, 0, 0, 1};          // GL_AMBIENT  (a_cli)
    glm::vec4 diffuse{1, 1, 1, 1};          // GL_DIFFUSE  (d_cli) LIGHT0 default; others (0,0,0,1)
    glm::vec4 specular{1, 1, 1, 1};         // GL_SPECULAR (s_cli) LIGHT0 default; others (0,0,0,1)
    glm::vec3 spot_direction{0, 0, -1};     // GL_SPOT_DIRECTION (eye space)
    float spot_exponent = 0.0f;             // GL_SPOT_EXPONENT
    float spot_cutoff = 180.0f;             // GL_SPOT_CUTOFF, degrees; 180 = no spot
    float constant_attenuation = 1.0f;      // k0
    float linear_attenuation = 0.0f;        // k1
    float quadratic_attenuation = 0.0f;     // k2
    // GL_POSITION / GL_SPOT_DIRECTION as the scene file wrote them in world space, before the
    // modelview (set only for values given in world space). The OpenGL reference issues glLightfv
    // with these under its own gluLookAt, as the deck's init() does, so it never depends on the
    // core's matrix maths.
    std::optional<glm::vec4> world_position;
    std::optional<glm::vec3> world_spot_direction;

    bool directional() const { return position.w == 0.0f; }
    bool attenuated() const {
        return !directional() && (constant_attenuation != 1.0f || linear_attenuation != 0.0f ||
                                  quadratic_attenuation != 0.0f);
    }
    // Mesa applies the cone only to positional lights (ffvertex_prog: spot inside the positional branch).
    bool spot() const { return !directional() && spot_cutoff != 180.0f; }
};

struct LightModel {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};  // GL_LIGHT_MODEL_AMBIENT (a_cs), the deck's Ia
    bool local_viewer = false;                  // GL_LIGHT_MODEL_LOCAL_VIEWER
};

struct Material {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};  // a_cm, the deck's ka
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};  // d_cm, the deck's kd (its alpha is the result's alpha)
    glm::vec4 specular{0, 0, 0, 1};             // s_cm, the deck's ks
    glm::vec4 emission{0, 0, 0, 1};             // e_cm
    float shininess = 0.0f;                     // s, the deck's ns; GL clamps to [0,128]
};

// Which equation turns (P, N) into a colour.
enum class LightingForm {
    fixed_function,       // OpenGL 2.1 eq. 2.4 with Mesa's behaviour (all lights, attenuation, spot)
    deck_shader,          // the deck's GLSL fragment shader as written: light 0 only, local viewer,
                          // pow(dot(H,N), ns) of a negative dot is NaN and the channel turns black
    deck_shader_clamped,  // the same shader with pow(max(dot(H,N), 0), ns): the fixed version
    phong_reflection,     // Phong's original specular, the deck's "V·R": fixed_function with (max(R·V, 0))^ns,
                          // R = 2 (N·L) N - L, in place of (N·H)^ns. No OpenGL counterpart (GL 2.1 only has H)
};

// The fixed-function equation (fixed_function, phong_reflection): Phong's pixel normal is
// renormalized before lighting; the deck's shader forms normalize inside the shader.
constexpr bool fixed_equation(LightingForm f) { return f == LightingForm::fixed_function || f == LightingForm::phong_reflection; }

// Everything one light contributes at one point.
struct LightTerms {
    glm::vec3 L{0};             // unit vector from the point to the light (VP_i)
    glm::vec3 H{0};             // unit half vector
    glm::vec3 R{0};             // reflection of L about N, 2 (N.L) N - L (LightingForm::phong_reflection only)
    float R_dot_V = 0;          // R.V (phong_reflection only)
    float distance = 0;         // |VP| before normalization (positional lights)
    float N_dot_L = 0;          // N.L with N as used (not renormalized unless GL_NORMALIZE)
    float N_dot_H = 0;
    float f = 0;                // 1 when N.L > 0, else 0 (no highlight on the unlit side)
    float attenuation = 1;      // 1/(k0 + k1 d + k2 d^2); 1 for directional lights
    float spot = 1;             // spotlight factor
    float specular_power = 0;   // (N.H)^ns as evaluated (NaN possible in LightingForm::deck_shader); (R.V)^ns under phong_reflection
    glm::vec4 ambient{0};       // att*spot*a_cm*a_cli
    glm::vec4 diffuse{0};       // att*spot*max(N.L,0)*d_cm*d_cli
    glm::vec4 specular{0};      // att*spot*f*(N.H)^ns*s_cm*s_cli
};

// The whole evaluation at one point, for the inspector and the trace.
struct Illumination {
    glm::vec3 P{0};                 // eye-space point
    glm::vec3 N{0};                 // normal as used
    glm::vec3 V{0, 0, 1};           // unit vector towards the viewer ((0,0,1) unless local viewer)
    glm::vec4 emission{0};          // e_cm
    glm::vec4 global_ambient{0};    // a_cm * a_cs (the deck's ka*Ia)
    std::vector<LightTerms> lights; // one per light, in light order
    glm::vec4 unclamped{0};         // the sum before clamping (alpha: d_cm alpha)
    glm::vec4 color{0};             // clamped to [0,1] (NaN channels kept as NaN: they write 0)
};

// Inputs shared by every evaluation in one render.
struct LightingSetup {
    std::span<const Light> lights;  // eye space
    LightModel model;
    Material material;
    LightingForm form = LightingForm::fixed_function;
};

// Evaluate the model at eye-space point P with normal N. Returns the clamped colour; when
// `explain` is not null it receives every term (allocates: keep it off hot paths).
glm::vec4 illuminate(const LightingSetup& setup, glm::vec3 P, glm::vec3 N, Illumination* explain = nullptr);

// The deck's shader (LightingForm::deck_shader or deck_shader_clamped) at kShadeBlock points at
// once, one array per coordinate (the rasterizer's span loop shades a block of pixels): lane by
// lane the same operations in the same order as illuminate(), so every colour is the same bit for
// bit, but each line of the shader runs on a vector of points. Only pow() stays one call per lane.
inline constexpr int kShadeBlock = 4;  // one SSE register of floats
struct ShadeBlock {
    float P[3][kShadeBlock];      // eye-space points: P[0] holds x of every lane
    float N[3][kShadeBlock];      // normals as interpolated (the shader normalizes them itself)
    float color[4][kShadeBlock];  // out: the colour illuminate() returns (clamped, NaN kept)
};
void illuminate_deck_shader(const LightingSetup& setup, ShadeBlock& block);

// GLSL pow() as llvmpipe computes it (exp2(log2(x)*y)): NaN for x < 0, 0 for x == 0.
float glsl_pow(float x, float y);

}  // namespace shadestep
