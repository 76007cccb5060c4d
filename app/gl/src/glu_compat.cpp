#include "glu_compat.hpp"

#include <GL/gl.h>

#include <cmath>
#include <numbers>

namespace shadestep::gl {
namespace {

void normalize3(float v[3]) {
    const float r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (r == 0.0f) return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

void cross3(const float a[3], const float b[3], float out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

void glu_look_at(double eye_x, double eye_y, double eye_z, double center_x, double center_y, double center_z,
                 double up_x, double up_y, double up_z) {
    float forward[3] = {float(center_x - eye_x), float(center_y - eye_y), float(center_z - eye_z)};
    float up[3] = {float(up_x), float(up_y), float(up_z)};
    normalize3(forward);
    float side[3];
    cross3(forward, up, side);  // side = forward x up
    normalize3(side);
    cross3(side, forward, up);  // up = side x forward

    // Column-major: element (row r, column c) at m[c*4 + r]. Rows: side, up, -forward.
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (int c = 0; c < 3; ++c) {
        m[c * 4 + 0] = side[c];
        m[c * 4 + 1] = up[c];
        m[c * 4 + 2] = -forward[c];
    }
    glMultMatrixf(m);
    glTranslated(-eye_x, -eye_y, -eye_z);
}

void glu_perspective(double fovy_degrees, double aspect, double z_near, double z_far) {
    const double radians = fovy_degrees / 2 * std::numbers::pi / 180;
    const double delta_z = z_far - z_near;
    const double sine = std::sin(radians);
    if (delta_z == 0 || sine == 0 || aspect == 0) return;
    const double cotangent = std::cos(radians) / sine;

    double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m[0 * 4 + 0] = cotangent / aspect;
    m[1 * 4 + 1] = cotangent;
    m[2 * 4 + 2] = -(z_far + z_near) / delta_z;
    m[2 * 4 + 3] = -1;
    m[3 * 4 + 2] = -2 * z_near * z_far / delta_z;
    m[3 * 4 + 3] = 0;
    glMultMatrixd(m);
}

}  // namespace shadestep::gl
