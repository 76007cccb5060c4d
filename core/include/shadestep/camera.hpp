// Camera maths identical to the GL/GLU calls the deck uses. Matrices are column-major GLM
// matrices in float, as OpenGL keeps them, and each function documents the call it mirrors.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace shadestep {

// gluLookAt(eye, center, up): rows s, u, -f, then a translation by -eye (GLU's own construction).
glm::mat4 look_at(glm::vec3 eye, glm::vec3 center, glm::vec3 up);
// glOrtho(l, r, b, t, n, f).
glm::mat4 ortho(float left, float right, float bottom, float top, float near_val, float far_val);
// glFrustum(l, r, b, t, n, f).
glm::mat4 frustum(float left, float right, float bottom, float top, float near_val, float far_val);
// gluPerspective(fovy in degrees, aspect, zNear, zFar).
glm::mat4 perspective(float fovy_degrees, float aspect, float near_val, float far_val);
// The normal matrix OpenGL applies to glNormal: inverse-transpose of the modelview's upper 3x3.
glm::mat3 normal_matrix(const glm::mat4& modelview);

// glViewport(x, y, width, height) with glDepthRange(near, far).
struct Viewport {
    int x = 0, y = 0;            // lower-left corner, window pixels
    int width = 0, height = 0;   // pixels
    float depth_near = 0.0f;     // glDepthRange
    float depth_far = 1.0f;
};

// glLightfv(GL_POSITION) under a modelview M: Mesa's TRANSFORM_POINT, M * P summed in column
// order (m0 p0 + m4 p1 + m8 p2 + m12 p3), so eye-space light positions match OpenGL's bit for bit.
glm::vec4 light_position_to_eye(const glm::mat4& modelview, const glm::vec4& position);

// Normalized device coordinates to window coordinates (x_w, y_w, z_w): origin bottom-left,
// pixel (i, j) has its centre at (i + 0.5, j + 0.5).
glm::vec3 ndc_to_window(const Viewport& vp, glm::vec3 ndc);

}  // namespace shadestep
