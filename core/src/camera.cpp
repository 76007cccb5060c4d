#include "shadestep/camera.hpp"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace shadestep {

namespace {
// GLU's normalize(): float components, a double sqrt, left alone when zero.
glm::vec3 glu_normalize(glm::vec3 v) {
    const float r = static_cast<float>(std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z));
    if (r == 0.0f) return v;
    return {v.x / r, v.y / r, v.z / r};
}
glm::vec3 glu_cross(glm::vec3 a, glm::vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
}  // namespace

glm::mat4 look_at(glm::vec3 eye, glm::vec3 center, glm::vec3 up) {
    // GLU: forward = normalize(center - eye); side = normalize(forward x up); up' = side x forward;
    // rows (side, up', -forward), then glTranslated(-eye).
    const glm::vec3 f = glu_normalize(center - eye);
    const glm::vec3 s = glu_normalize(glu_cross(f, up));
    const glm::vec3 u = glu_cross(s, f);
    glm::mat4 m(1.0f);  // m[column][row]
    m[0][0] = s.x; m[1][0] = s.y; m[2][0] = s.z;
    m[0][1] = u.x; m[1][1] = u.y; m[2][1] = u.z;
    m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
    // glTranslate as Mesa's _math_matrix_translate: column 3 += x*col0 + y*col1 + z*col2.
    const float x = -eye.x, y = -eye.y, z = -eye.z;
    for (int r = 0; r < 4; ++r) m[3][r] = m[0][r] * x + m[1][r] * y + m[2][r] * z + m[3][r];
    return m;
}

glm::mat4 ortho(float left, float right, float bottom, float top, float near_val, float far_val) {
    // Mesa _math_matrix_ortho.
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / (right - left);
    m[3][0] = -(right + left) / (right - left);
    m[1][1] = 2.0f / (top - bottom);
    m[3][1] = -(top + bottom) / (top - bottom);
    m[2][2] = -2.0f / (far_val - near_val);
    m[3][2] = -(far_val + near_val) / (far_val - near_val);
    return m;
}

glm::mat4 frustum(float left, float right, float bottom, float top, float near_val, float far_val) {
    // Mesa _math_matrix_frustum.
    glm::mat4 m(0.0f);
    m[0][0] = (2.0f * near_val) / (right - left);
    m[2][0] = (right + left) / (right - left);
    m[1][1] = (2.0f * near_val) / (top - bottom);
    m[2][1] = (top + bottom) / (top - bottom);
    m[2][2] = -(far_val + near_val) / (far_val - near_val);
    m[3][2] = -(2.0f * far_val * near_val) / (far_val - near_val);
    m[2][3] = -1.0f;
    return m;
}

glm::mat4 perspective(float fovy_degrees, float aspect, float near_val, float far_val) {
    // gluPerspective expressed as the glFrustum it is equivalent to (ymax = near tan(fovy/2)),
    // which is also how the GL reference issues it without GLU.
    const double ymax = double(near_val) * std::tan(double(fovy_degrees) * 3.14159265358979323846 / 360.0);
    const double xmax = ymax * double(aspect);
    return frustum(float(-xmax), float(xmax), float(-ymax), float(ymax), near_val, far_val);
}

glm::mat3 normal_matrix(const glm::mat4& modelview) {
    return glm::transpose(glm::inverse(glm::mat3(modelview)));
}

glm::vec4 light_position_to_eye(const glm::mat4& m, const glm::vec4& p) {
    glm::vec4 q;
    for (int r = 0; r < 4; ++r) q[r] = m[0][r] * p.x + m[1][r] * p.y + m[2][r] * p.z + m[3][r] * p.w;
    return q;
}

glm::vec3 ndc_to_window(const Viewport& vp, glm::vec3 ndc) {
    // Mesa's viewport scale/translate: x_w = x_ndc * w/2 + (x + w/2), z_w = z_ndc (f-n)/2 + (n+f)/2.
    const float sx = float(vp.width) * 0.5f, tx = float(vp.x) + sx;
    const float sy = float(vp.height) * 0.5f, ty = float(vp.y) + sy;
    const float sz = (vp.depth_far - vp.depth_near) * 0.5f, tz = (vp.depth_far + vp.depth_near) * 0.5f;
    // llvmpipe's draw module evaluates scale*ndc + translate as one fused multiply-add
    // (lp_build_fmuladd on an FMA-capable CPU): one rounding, not two.
    return {std::fma(ndc.x, sx, tx), std::fma(ndc.y, sy, ty), std::fma(ndc.z, sz, tz)};
}

}  // namespace shadestep
