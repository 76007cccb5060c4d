// gluLookAt and gluPerspective rebuilt on GL's own matrix calls, operation for operation as
// Debian 12's libGLU.so.1.3.1 (SGI's libutil/project.c) performs them - checked against its
// disassembly: lookAt in float, perspective in double, both multiplied onto the current matrix.
// libGLU itself is not an option: it links GLVND's libGL, which clashes with libOSMesa.
#pragma once

namespace shadestep::gl {

// forward = float(center - eye), up = float(up); forward and side = forward x up normalized in
// float (sqrt of the float sum of squares; left alone when zero); up = side x forward;
// glMultMatrixf(rows side, up, -forward); glTranslated(-eye).
void glu_look_at(double eye_x, double eye_y, double eye_z, double center_x, double center_y, double center_z,
                 double up_x, double up_y, double up_z);

// radians = fovy/2*pi/180, cot = cos/sin; glMultMatrixd of
//   [cot/aspect 0 0 0; 0 cot 0 0; 0 0 -(f+n)/(f-n) -2nf/(f-n); 0 0 -1 0]  (does nothing when
// f == n, sin == 0 or aspect == 0, as GLU). NOT glFrustum: GLU never calls it, and glFrustum
// computes its matrix in float, which differs in the last bits.
void glu_perspective(double fovy_degrees, double aspect, double z_near, double z_far);

}  // namespace shadestep::gl
