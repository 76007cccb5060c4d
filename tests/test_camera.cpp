// Camera maths against the GL/GLU definitions, worked by hand.
#include "shadestep/camera.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

using namespace shadestep;

TEST(Camera, LookAtOfTheDeck) {
    // gluLookAt(1.5, 0.75, 1, 0, 0, 0, 0, 1, 0): f = -(1.5, 0.75, 1)/|.|, |.| = sqrt(3.8125);
    // s = f x up normalized = (1, 0, -1.5)/sqrt(3.25) after sign; rows (s, u, -f), then -eye.
    const glm::mat4 m = look_at({1.5f, 0.75f, 1.0f}, {0, 0, 0}, {0, 1, 0});
    const glm::vec3 eye{1.5f, 0.75f, 1.0f};
    const glm::vec3 f = -eye / std::sqrt(3.8125f);
    const glm::vec3 s = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
    EXPECT_NEAR(s.x, 1.0 / std::sqrt(3.25), 1e-6);
    EXPECT_NEAR(s.z, -1.5 / std::sqrt(3.25), 1e-6);
    const glm::vec3 u = glm::cross(s, f);
    // Row 0 = s, row 1 = u, row 2 = -f (m[column][row]).
    EXPECT_NEAR(m[0][0], s.x, 1e-6);
    EXPECT_NEAR(m[2][0], s.z, 1e-6);
    EXPECT_NEAR(m[1][1], u.y, 1e-6);
    EXPECT_NEAR(m[0][2], -f.x, 1e-6);
    // The eye maps to the origin; the centre lies straight ahead at distance |eye|.
    const glm::vec4 e = m * glm::vec4(eye, 1.0f);
    EXPECT_NEAR(glm::length(glm::vec3(e)), 0.0, 1e-6);
    const glm::vec4 c = m * glm::vec4(0, 0, 0, 1);
    EXPECT_NEAR(c.x, 0.0, 1e-6);
    EXPECT_NEAR(c.y, 0.0, 1e-6);
    EXPECT_NEAR(c.z, -std::sqrt(3.8125), 1e-6);
}

TEST(Camera, OrthoOfTheDeck) {
    // glOrtho(-2.5, 2.5, -2.5, 2.5, -4.5, 4.5): diag(2/5, 2/5, -2/9), no translation.
    const glm::mat4 m = ortho(-2.5f, 2.5f, -2.5f, 2.5f, -4.5f, 4.5f);
    EXPECT_FLOAT_EQ(m[0][0], 0.4f);
    EXPECT_FLOAT_EQ(m[1][1], 0.4f);
    EXPECT_FLOAT_EQ(m[2][2], -2.0f / 9.0f);
    EXPECT_FLOAT_EQ(m[3][0], 0.0f);
    EXPECT_FLOAT_EQ(m[3][3], 1.0f);
    // glOrtho(0, 16, 0, 12, -1, 1) maps x = 16 to +1.
    const glm::vec4 p = ortho(0, 16, 0, 12, -1, 1) * glm::vec4(16, 12, 0, 1);
    EXPECT_FLOAT_EQ(p.x, 1.0f);
    EXPECT_FLOAT_EQ(p.y, 1.0f);
}

TEST(Camera, PerspectiveIsTheFrustum) {
    // gluPerspective(90, 2, 1, 10): ymax = tan(45 deg) = 1, xmax = 2; m00 = n/xmax = 0.5, m11 = 1,
    // m22 = -(f+n)/(f-n) = -11/9, m32 = -2fn/(f-n) = -20/9, m23 = -1.
    const glm::mat4 m = perspective(90, 2, 1, 10);
    EXPECT_NEAR(m[0][0], 0.5, 1e-6);
    EXPECT_NEAR(m[1][1], 1.0, 1e-6);
    EXPECT_NEAR(m[2][2], -11.0 / 9.0, 1e-6);
    EXPECT_NEAR(m[3][2], -20.0 / 9.0, 1e-6);
    EXPECT_EQ(m[2][3], -1.0f);
    EXPECT_EQ(m[3][3], 0.0f);
    // A point on the near plane's top edge maps to y_ndc = 1, z_ndc = -1.
    const glm::vec4 c = m * glm::vec4(0, 1, -1, 1);
    EXPECT_NEAR(c.y / c.w, 1.0, 1e-6);
    EXPECT_NEAR(c.z / c.w, -1.0, 1e-6);
}

TEST(Camera, NormalMatrixIsInverseTranspose) {
    // Scale x by 2: a normal (1,1,0) becomes (0.5, 1, 0) (not (2, 1, 0)), still perpendicular to the surface.
    glm::mat4 mv(1.0f);
    mv[0][0] = 2.0f;
    const glm::vec3 n = normal_matrix(mv) * glm::vec3(1, 1, 0);
    EXPECT_NEAR(n.x, 0.5, 1e-6);
    EXPECT_NEAR(n.y, 1.0, 1e-6);
    const glm::vec3 tangent = glm::vec3(mv * glm::vec4(1, -1, 0, 0));
    EXPECT_NEAR(glm::dot(n, tangent), 0.0, 1e-6);
}

TEST(Camera, ViewportMapping) {
    // glViewport(10, 20, 100, 50), glDepthRange(0.2, 0.6): ndc (-1,-1,-1) -> (10, 20, 0.2),
    // (1, 1, 1) -> (110, 70, 0.6), the centre -> (60, 45, 0.4).
    const Viewport vp{10, 20, 100, 50, 0.2f, 0.6f};
    const glm::vec3 a = ndc_to_window(vp, {-1, -1, -1});
    const glm::vec3 b = ndc_to_window(vp, {1, 1, 1});
    const glm::vec3 c = ndc_to_window(vp, {0, 0, 0});
    EXPECT_FLOAT_EQ(a.x, 10);
    EXPECT_FLOAT_EQ(a.y, 20);
    EXPECT_FLOAT_EQ(a.z, 0.2f);
    EXPECT_FLOAT_EQ(b.x, 110);
    EXPECT_FLOAT_EQ(b.y, 70);
    EXPECT_FLOAT_EQ(b.z, 0.6f);
    EXPECT_FLOAT_EQ(c.x, 60);
    EXPECT_FLOAT_EQ(c.z, 0.4f);
}
