#include "shadestep/lighting.hpp"

#include "lanes.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <limits>

namespace shadestep {

namespace {

// normalize() that leaves the zero vector alone instead of producing NaN.
glm::vec3 normalize_or_zero(glm::vec3 v) {
    const float len2 = glm::dot(v, v);
    return len2 > 0.0f ? v / std::sqrt(len2) : glm::vec3(0.0f);
}

glm::vec4 clamp01(glm::vec4 c) {
    // NaN channels stay NaN (they are written as 0 by unorm8); everything else into [0,1].
    for (int i = 0; i < 4; ++i) {
        if (std::isnan(c[i])) continue;
        c[i] = c[i] < 0.0f ? 0.0f : (c[i] > 1.0f ? 1.0f : c[i]);
    }
    return c;
}

// GLSL max() as llvmpipe computes it: when one argument is NaN the other one is returned
// (NIR fmax -> gallivm lp_build_max_ext(..., GALLIVM_NAN_RETURN_OTHER)). So the deck's
// max(0.0, pow(negative, ns)) is 0.0: the specular term vanishes, the pixel is NOT black
// (oracle: GlFacts.GlslPowOfNegativeIsNaNAndMaxOfNaNIsTheOtherOperand).
float glsl_max_nan(float a, float b) {
    if (std::isnan(a)) return b;
    if (std::isnan(b)) return a;
    return a > b ? a : b;
}

// OpenGL 2.1 eq. 2.4, term by term.
glm::vec4 fixed_function(const LightingSetup& s, glm::vec3 P, glm::vec3 N, Illumination* ex) {
    const Material& m = s.material;
    // Emission plus the global ambient a_cm * a_cs: the deck's ka*Ia.
    const glm::vec4 emission = m.emission;
    const glm::vec4 global_ambient = m.ambient * s.model.ambient;
    glm::vec4 c = emission + global_ambient;
    // V: towards the viewer. Infinite viewer (the default): (0,0,1); local viewer: normalize(-P).
    const glm::vec3 V = s.model.local_viewer ? normalize_or_zero(-P) : glm::vec3(0, 0, 1);
    if (ex) {
        ex->P = P;
        ex->N = N;
        ex->V = V;
        ex->emission = emission;
        ex->global_ambient = global_ambient;
        ex->lights.clear();
        ex->lights.reserve(s.lights.size());
    }
    for (const Light& light : s.lights) {
        LightTerms t;
        // L: unit vector from P to the light (VP_i); directional lights point along their position.
        if (light.directional()) {
            t.L = normalize_or_zero(glm::vec3(light.position));
        } else {
            const glm::vec3 to_light = glm::vec3(light.position) / light.position.w - P;
            t.distance = std::sqrt(glm::dot(to_light, to_light));
            t.L = t.distance > 0.0f ? to_light / t.distance : glm::vec3(0.0f);
            if (light.attenuated())
                t.attenuation = 1.0f / (light.constant_attenuation + light.linear_attenuation * t.distance +
                                        light.quadratic_attenuation * t.distance * t.distance);
        }
        // Spotlight: inside the cone when cos(cutoff) < -L.s (strict), factor (-L.s)^exponent.
        if (light.spot()) {
            const float cos_angle = glm::dot(-t.L, normalize_or_zero(light.spot_direction));
            const float cos_cutoff = std::cos(light.spot_cutoff * 3.14159265358979323846f / 180.0f);
            t.spot = cos_angle > cos_cutoff ? std::pow(cos_angle, light.spot_exponent) : 0.0f;
        }
        // N.L, and f = 0 on the unlit side (no highlight there).
        t.N_dot_L = glm::dot(N, t.L);
        t.f = t.N_dot_L > 0.0f ? 1.0f : 0.0f;
        // H: the half vector between L and V.
        t.H = normalize_or_zero(t.L + V);
        t.N_dot_H = glm::dot(N, t.H);
        // Phong's original: R, the reflection of L about N, against V (the deck's "V·R (ou N·H)").
        const bool reflection = s.form == LightingForm::phong_reflection;
        if (reflection) {
            t.R = 2.0f * t.N_dot_L * N - t.L;
            t.R_dot_V = glm::dot(t.R, V);
        }
        const float spec_dot = reflection ? t.R_dot_V : t.N_dot_H;
        // (N.H)^ns. At ns = 0 Mesa's LIT gives 1, except with attenuation or a spotlight, where its
        // program computes pow(N.L, N.L) instead (GL-FACTS.md: modelled to match).
        if (m.shininess == 0.0f)
            t.specular_power = (light.attenuated() || light.spot()) ? std::pow(t.N_dot_L, t.N_dot_L) : 1.0f;
        else  // may overflow to inf for N.H > 1 (unnormalized normals), as llvmpipe's pow does
            t.specular_power = std::pow(spec_dot > 0.0f ? spec_dot : 0.0f, m.shininess);
        const float k = t.attenuation * t.spot;
        t.ambient = k * (m.ambient * light.ambient);
        t.diffuse = k * (t.N_dot_L > 0.0f ? t.N_dot_L : 0.0f) * (m.diffuse * light.diffuse);
        t.specular = t.f > 0.0f ? k * t.specular_power * (m.specular * light.specular) : glm::vec4(0.0f);
        c += t.ambient + t.diffuse + t.specular;
        if (ex) ex->lights.push_back(t);
    }
    c.a = m.diffuse.a;  // the lit colour's alpha is the material's diffuse alpha
    // The vertex colour clamp. llvmpipe saturates with max(min(c, 1), 0) where min/max return the
    // non-NaN operand, so a NaN channel (inf * 0: an overflowing (N.H)^ns times a zero specular
    // colour) becomes 1, not 0 (seen against llvmpipe: oracle random scene 155).
    glm::vec4 result = c;
    for (int i = 0; i < 4; ++i)
        if (std::isnan(result[i])) result[i] = 1.0f;
    result = clamp01(result);
    if (ex) {
        ex->unclamped = c;
        ex->color = result;
    }
    return result;
}

// The deck's fragment shader, line by line (light 0 only, local viewer, no attenuation or spot).
glm::vec4 deck_shader(const LightingSetup& s, glm::vec3 P, glm::vec3 N, bool clamped, Illumination* ex) {
    const Material& m = s.material;
    static const Light kUnsetLight0{};  // gl_LightSource[0] keeps its state (referenced, not copied per pixel)
    const Light& light0 = s.lights.empty() ? kUnsetLight0 : s.lights.front();
    LightTerms t;
    const glm::vec3 normv = normalize_or_zero(N);                                  // normalize(normal)
    t.L = normalize_or_zero(glm::vec3(light0.position) - P);                       // lightv
    const glm::vec3 viewv = normalize_or_zero(-P);                                 // viewv
    t.H = normalize_or_zero(t.L + viewv);                                          // halfv
    t.ambient = m.ambient * light0.ambient;                                        // ambient
    t.N_dot_L = glm::dot(t.L, normv);
    const float diff = t.N_dot_L > 0.0f ? t.N_dot_L : 0.0f;                        // max(0.0, dot(lightv, normv))
    t.diffuse = diff * m.diffuse * light0.diffuse;
    t.N_dot_H = glm::dot(t.H, normv);
    t.f = 1.0f;  // the shader does not gate the highlight by N.L
    const float base = clamped ? (t.N_dot_H > 0.0f ? t.N_dot_H : 0.0f) : t.N_dot_H;
    t.specular_power = glsl_max_nan(0.0f, glsl_pow(base, m.shininess));           // max(0.0, pow(dot(halfv, normv), ns))
    t.specular = t.specular_power * m.specular * light0.specular;
    const glm::vec4 c = t.ambient + t.diffuse + t.specular;                        // gl_FragColor
    const glm::vec4 result = clamp01(c);
    if (ex) {
        ex->P = P;
        ex->N = normv;
        ex->V = viewv;
        ex->emission = glm::vec4(0.0f);
        ex->global_ambient = glm::vec4(0.0f);
        ex->lights.assign(1, t);
        ex->unclamped = c;
        ex->color = result;
    }
    return result;
}

}  // namespace

void illuminate_deck_shader(const LightingSetup& s, ShadeBlock& block) {
    // deck_shader() above, line by line, on kShadeBlock points at once.
    using detail::Floats;
    using detail::Ints;
    using detail::Vec3Lanes;
    const Material& m = s.material;
    static const Light kUnsetLight0{};
    const Light& light0 = s.lights.empty() ? kUnsetLight0 : s.lights.front();
    Vec3Lanes P, N;
    std::memcpy(&P.x, block.P[0], sizeof P.x);
    std::memcpy(&P.y, block.P[1], sizeof P.y);
    std::memcpy(&P.z, block.P[2], sizeof P.z);
    std::memcpy(&N.x, block.N[0], sizeof N.x);
    std::memcpy(&N.y, block.N[1], sizeof N.y);
    std::memcpy(&N.z, block.N[2], sizeof N.z);
    Vec3Lanes normv, lightv, viewv, halfv;
    detail::normalize_lanes(N, normv);                                             // normalize(normal)
    detail::normalize_lanes({light0.position.x - P.x, light0.position.y - P.y, light0.position.z - P.z}, lightv);
    detail::normalize_lanes({-P.x, -P.y, -P.z}, viewv);                            // viewv
    detail::normalize_lanes({lightv.x + viewv.x, lightv.y + viewv.y, lightv.z + viewv.z}, halfv);  // halfv
    const glm::vec4 ambient = m.ambient * light0.ambient;                          // ambient
    Floats N_dot_L, N_dot_H;
    detail::dot_lanes(lightv, normv, N_dot_L);
    detail::dot_lanes(halfv, normv, N_dot_H);
    const Floats zero{};
    const Floats diff = N_dot_L > 0.0f ? N_dot_L : zero;                           // max(0.0, dot(lightv, normv))
    const Floats base = s.form == LightingForm::deck_shader_clamped ? (N_dot_H > 0.0f ? N_dot_H : zero) : N_dot_H;
    Floats power;
    for (int l = 0; l < detail::kLanes; ++l)  // max(0.0, pow(dot(halfv, normv), ns)): one call per lane
        power[l] = glsl_max_nan(0.0f, glsl_pow(base[l], m.shininess));
    for (int c = 0; c < 4; ++c) {
        const Floats sum = (ambient[c] + (diff * m.diffuse[c]) * light0.diffuse[c]) +
                           (power * m.specular[c]) * light0.specular[c];           // gl_FragColor
        const Floats limited = sum < 0.0f ? zero : (sum > 1.0f ? zero + 1.0f : sum);
        const Floats color = sum != sum ? sum : limited;                           // clamp01: NaN stays NaN
        std::memcpy(block.color[c], &color, sizeof color);
    }
}

float glsl_pow(float x, float y) {
    if (x < 0.0f || std::isnan(x)) return std::numeric_limits<float>::quiet_NaN();
    if (x == 0.0f) return 0.0f;
    const float e = std::log2(x) * y;
    // exp2f of anything below -151 is 0 (its exact value is under a quarter of the smallest
    // subnormal): answered here, without libm's underflow path (it sets errno, slowly).
    if (e < -151.0f) return 0.0f;
    return std::exp2(e);
}

glm::vec4 illuminate(const LightingSetup& setup, glm::vec3 P, glm::vec3 N, Illumination* explain) {
    switch (setup.form) {
        case LightingForm::fixed_function:
        case LightingForm::phong_reflection: return fixed_function(setup, P, N, explain);
        case LightingForm::deck_shader: return deck_shader(setup, P, N, false, explain);
        case LightingForm::deck_shader_clamped: return deck_shader(setup, P, N, true, explain);
    }
    return glm::vec4(0.0f);
}

}  // namespace shadestep
