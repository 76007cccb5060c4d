// The OpenGL reference drawn with WebGL2 (see webgl_reference.hpp). Steps:
//   1. The shaders: the deck's programs in GLSL ES 3.00, and the fixed-function emulation.
//   2. Which GL method stands for the scene's shading (the desktop's rules, app/gl gl_method_for).
//   3. The matrices and lights as the deck's init() sets them (gluLookAt, glOrtho / gluPerspective,
//      glLightfv under the modelview current at the call).
//   4. The draw into the FBO and the read-back, with the page's GL state put back.
#include "webgl_reference.hpp"

#include <emscripten/emscripten.h>
#include <GLES3/gl3.h>

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep::web {
namespace {

// --- 1. The shaders --------------------------------------------------------------------------------

// app/gl/shaders/phong_vertex_shader.txt in GLSL ES 3.00: gl_Vertex / gl_Normal are attributes,
// gl_NormalMatrix, gl_ModelViewMatrix and gl_ModelViewProjectionMatrix uniforms; the body as written.
constexpr const char* kPhongVertex = R"(#version 300 es
/* vertex shader for per-fragment Phong shading */
in vec4 a_vertex;
in vec3 a_normal;
uniform mat3 u_normal_matrix;
uniform mat4 u_modelview;
uniform mat4 u_modelview_projection;

out vec3 normal;
out vec4 position;

void main(void)
{
    normal = u_normal_matrix * a_normal;
    position = u_modelview * a_vertex;
    gl_Position = u_modelview_projection * a_vertex; //ou = ftransform();
}
)";

// app/gl/shaders/phong_fragment_shader.txt (and _clamped, with PHONG_CLAMPED) in GLSL ES 3.00:
// gl_LightSource[0] and gl_FrontMaterial as uniforms of the same names' fields, gl_FragColor an out.
constexpr const char* kPhongFragment = R"(
/* fragment shader for per-fragment Phong shading */
precision highp float;
uniform vec4 u_light0_position;   // gl_LightSource[0].position (eye space)
uniform vec4 u_light0_ambient;    // gl_LightSource[0].ambient
uniform vec4 u_light0_diffuse;    // gl_LightSource[0].diffuse
uniform vec4 u_light0_specular;   // gl_LightSource[0].specular
uniform vec4 u_front_ambient;     // gl_FrontMaterial.ambient
uniform vec4 u_front_diffuse;     // gl_FrontMaterial.diffuse
uniform vec4 u_front_specular;    // gl_FrontMaterial.specular
uniform float u_front_shininess;  // gl_FrontMaterial.shininess

in vec3 normal;
in vec4 position;
out vec4 frag_color;              // gl_FragColor

void main()
{
    vec3 normv = normalize(normal); //normal
    vec3 lightv = normalize(u_light0_position.xyz - position.xyz); //luz
    vec3 viewv = normalize(-position.xyz); //direcao de visao
    vec3 halfv = normalize(lightv + viewv); //vetor medio

    //calculando a componente ambiente
    vec4 ambient = u_front_ambient * u_light0_ambient;

    //calculando a componente difusa
    float diff = max(0.0, dot(lightv, normv));
    vec4 diffuse = diff * u_front_diffuse * u_light0_diffuse;

    //calculando a componente especular
#ifdef PHONG_CLAMPED
    float spec = max(0.0, pow(max(dot(halfv, normv), 0.0), u_front_shininess));
#else
    float spec = max(0.0, pow(dot(halfv, normv), u_front_shininess));
#endif
    vec4 specular = spec * u_front_specular * u_light0_specular;

    //calculando a cor final
    frag_color = ambient + diffuse + specular;
}
)";

// app/gl/shaders/vertex_color_vertex_shader.txt and _fragment_shader.txt in GLSL ES 3.00.
constexpr const char* kVertexColorVertex = R"(#version 300 es
/* vertex shader */
in vec4 a_vertex;
uniform mat4 u_modelview_projection;
out vec3 vertex_color;

void main(void)
{
    gl_Position = u_modelview_projection * a_vertex; // ftransform()
    vertex_color = a_vertex.xyz; //cor sera a posicao do vertice
}
)";
constexpr const char* kVertexColorFragment = R"(#version 300 es
/* fragment shader */
precision highp float;
in vec3 vertex_color;
out vec4 frag_color;

void main(void)
{
    frag_color = vec4(vertex_color, 1.0);
}
)";

// NOT the deck's: an emulation of OpenGL 2.1's fixed-function lighting (eq. 2.4, with Mesa's
// f_i = 0 where n.VP_i <= 0), evaluated per vertex as glShadeModel's GL_SMOOTH / GL_FLAT do;
// with FLAT_SHADING the colour is a `flat` varying, the last (provoking) vertex's.
//   c = e_cm + a_cm*a_cs + sum_i att_i spot_i (a_cm*a_cli + max(n.VP_i,0) d_cm*d_cli + f_i (max(n.h_i,0))^s s_cm*s_cli)
// Not modelled: Mesa's pow(n.VP, n.VP) at shininess 0 with attenuation or a spotlight.
constexpr const char* kFixedFunctionVertex = R"(
precision highp float;
const int kMaxLights = 8;
in vec4 a_vertex;
in vec3 a_normal;
uniform mat3 u_normal_matrix;        // inverse transpose of the modelview's 3x3
uniform mat4 u_modelview;
uniform mat4 u_modelview_projection;
uniform bool u_normalize;            // glEnable(GL_NORMALIZE)
uniform bool u_local_viewer;         // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform vec4 u_model_ambient;        // GL_LIGHT_MODEL_AMBIENT, a_cs
uniform vec4 u_ambient, u_diffuse, u_specular, u_emission;  // the material: a_cm, d_cm, s_cm, e_cm
uniform float u_shininess;
uniform int u_lights;                // enabled lights (0..8)
uniform vec4 u_light_position[kMaxLights];  // eye space, as glLightfv(GL_POSITION) stored it
uniform vec4 u_light_ambient[kMaxLights], u_light_diffuse[kMaxLights], u_light_specular[kMaxLights];
uniform vec3 u_spot_direction[kMaxLights];  // eye space
uniform float u_spot_exponent[kMaxLights], u_spot_cutoff[kMaxLights];  // degrees; 180: no spot
uniform vec3 u_attenuation[kMaxLights];     // k0, k1, k2
#ifdef FLAT_SHADING
flat out vec4 color;
#else
out vec4 color;
#endif

void main(void)
{
    vec4 P = u_modelview * a_vertex;
    vec3 V = P.xyz / P.w;
    vec3 n = u_normal_matrix * a_normal;
    if (u_normalize) n = normalize(n);
    vec4 c = u_emission + u_ambient * u_model_ambient;
    for (int i = 0; i < kMaxLights; ++i) {
        if (i >= u_lights) break;
        vec4 L = u_light_position[i];
        vec3 VP;
        float att = 1.0;
        if (L.w != 0.0) {
            VP = L.xyz / L.w - V;
            float d = length(VP);
            VP = VP / d;
            att = 1.0 / (u_attenuation[i].x + u_attenuation[i].y * d + u_attenuation[i].z * d * d);
        } else {
            VP = normalize(L.xyz);
        }
        float spot = 1.0;
        if (u_spot_cutoff[i] != 180.0) {
            float cs = dot(-VP, normalize(u_spot_direction[i]));
            spot = cs > cos(radians(u_spot_cutoff[i])) ? (u_spot_exponent[i] == 0.0 ? 1.0 : pow(max(cs, 0.0), u_spot_exponent[i])) : 0.0;
        }
        float nvp = dot(n, VP);
        vec3 h = u_local_viewer ? normalize(VP - normalize(V)) : normalize(VP + vec3(0.0, 0.0, 1.0));
        float nh = max(dot(n, h), 0.0);
        float f = nvp > 0.0 ? 1.0 : 0.0;
        float s = clamp(u_shininess, 0.0, 128.0);
        float spec = s == 0.0 ? 1.0 : pow(nh, s);
        c += att * spot * (u_ambient * u_light_ambient[i] + max(nvp, 0.0) * u_diffuse * u_light_diffuse[i] +
                           f * spec * u_specular * u_light_specular[i]);
    }
    color = vec4(clamp(c.rgb, 0.0, 1.0), clamp(u_diffuse.a, 0.0, 1.0));
    gl_Position = u_modelview_projection * a_vertex;
}
)";
constexpr const char* kFixedFunctionFragment = R"(
precision highp float;
#ifdef FLAT_SHADING
flat in vec4 color;
#else
in vec4 color;
#endif
out vec4 frag_color;

void main(void)
{
    frag_color = color;
}
)";

enum class Method { flat, smooth, phong, phong_clamped, vertex_color };
constexpr int kMethods = 5;

const char* method_name(Method m) {
    switch (m) {
        case Method::flat: return "gl-flat";
        case Method::smooth: return "gl-smooth";
        case Method::phong: return "gl-phong";
        case Method::phong_clamped: return "gl-phong-clamped";
        case Method::vertex_color: return "gl-vertex-color";
    }
    return "?";
}

// --- 2. The GL method for the scene (the desktop's rules) ----------------------------------------

// The GL method that draws `scene`, or why OpenGL has no counterpart for it.
Result<Method> method_for(const Scene& scene) {
    const ShadingOptions& s = scene.shading;
    if (s.interpolation == Interpolation::screen_linear && scene.camera.perspective)
        return reason_only("screen-linear interpolation under a perspective camera has no OpenGL counterpart "
                           "(OpenGL interpolates perspective-correctly)");
    if (s.polygon_fill == PolygonFill::scanline) {
        for (const Polygon& p : scene.mesh.polygons)
            if (p.count > 3)
                return reason_only("scanline fill of polygons with more than 3 corners has no OpenGL counterpart "
                                   "(OpenGL draws polygons as triangle fans)");
    }
    if (s.lighting == LightingForm::phong_reflection && s.method != shadestep::Method::color)
        return reason_only("Phong's original R·V specular (lighting \"phong-reflection\") has no OpenGL counterpart "
                           "(OpenGL 2.1's lighting equation uses the half vector H, N·H)");
    switch (s.method) {
        case shadestep::Method::flat:
            if (s.flat_vertex == FlatVertex::centroid)
                return reason_only("flat shading at the centroid has no OpenGL counterpart (OpenGL uses the provoking vertex)");
            return Method::flat;
        case shadestep::Method::gouraud: return Method::smooth;
        case shadestep::Method::phong:
            if (s.lighting == LightingForm::deck_shader) return Method::phong;
            if (s.lighting == LightingForm::deck_shader_clamped) return Method::phong_clamped;
            return reason_only("Phong shading with the fixed-function equation has no OpenGL counterpart "
                               "(use the deck's shader forms)");
        case shadestep::Method::color: return Method::vertex_color;
    }
    return reason_only("unknown shading method");
}

std::string gl_error_name(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "GL error " + std::to_string(e);
    }
}
std::string take_gl_error() {
    const GLenum first = glGetError();
    if (first == GL_NO_ERROR) return {};
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {}
    return gl_error_name(first);
}

std::string info_log(GLuint object, bool program) {
    GLint length = 0;
    if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(length > 0 ? length : 0), '\0');
    if (length > 0) {
        if (program) glGetProgramInfoLog(object, length, nullptr, log.data());
        else glGetShaderInfoLog(object, length, nullptr, log.data());
    }
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    for (char& ch : log)
        if (ch == '\n') ch = ' ';  // one line
    return log;
}

// Compile and link: the program, or why not (naming the shader and its log).
Result<GLuint> build_program(const std::string& vertex, const std::string& fragment, const char* name) {
    GLuint shaders[2] = {glCreateShader(GL_VERTEX_SHADER), glCreateShader(GL_FRAGMENT_SHADER)};
    const std::string* sources[2] = {&vertex, &fragment};
    for (int i = 0; i < 2; ++i) {
        const char* text = sources[i]->c_str();
        glShaderSource(shaders[i], 1, &text, nullptr);
        glCompileShader(shaders[i]);
        GLint ok = GL_FALSE;
        glGetShaderiv(shaders[i], GL_COMPILE_STATUS, &ok);
        if (ok != GL_TRUE) {
            const std::string log = info_log(shaders[i], false);
            glDeleteShader(shaders[0]);
            glDeleteShader(shaders[1]);
            return reason_only(std::string("compiling the ") + name + (i == 0 ? " vertex" : " fragment") + " shader: " + log);
        }
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, shaders[0]);
    glAttachShader(program, shaders[1]);
    glBindAttribLocation(program, 0, "a_vertex");
    glBindAttribLocation(program, 1, "a_normal");
    glLinkProgram(program);
    glDeleteShader(shaders[0]);  // flagged; freed with the program
    glDeleteShader(shaders[1]);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        const std::string log = info_log(program, true);
        glDeleteProgram(program);
        return reason_only(std::string("linking the ") + name + " program: " + log);
    }
    return program;
}

// --- 3. The matrices as GLU and glOrtho build them -------------------------------------------------

// gluLookAt: the rotation rows s, u, -f, then glTranslated(-eye) (float, as Mesa's matrix stack).
glm::mat4 look_at(const Camera& cam) {
    const glm::vec3 f = glm::normalize(cam.center - cam.eye);
    const glm::vec3 s = glm::normalize(glm::cross(f, cam.up));
    const glm::vec3 u = glm::cross(s, f);
    glm::mat4 r(1.0f);
    r[0][0] = s.x; r[1][0] = s.y; r[2][0] = s.z;
    r[0][1] = u.x; r[1][1] = u.y; r[2][1] = u.z;
    r[0][2] = -f.x; r[1][2] = -f.y; r[2][2] = -f.z;
    glm::mat4 t(1.0f);
    t[3] = glm::vec4(-cam.eye, 1.0f);
    return r * t;
}

// glOrtho / gluPerspective, computed in double as GL and GLU do, stored in float.
glm::mat4 projection(const Camera& cam, const Viewport& vp) {
    glm::dmat4 m(0.0);
    const double n = cam.near_val, f = cam.far_val;
    if (cam.perspective) {
        const double aspect = cam.aspect != 0.0f ? double(cam.aspect) : double(float(vp.width) / float(vp.height));
        const double radians = double(cam.fovy) / 2.0 * 3.14159265358979323846 / 180.0;
        const double cot = std::cos(radians) / std::sin(radians);
        m[0][0] = cot / aspect;
        m[1][1] = cot;
        m[2][2] = -(f + n) / (f - n);
        m[2][3] = -1.0;
        m[3][2] = -2.0 * n * f / (f - n);
    } else {
        const double l = cam.left, r = cam.right, b = cam.bottom, t = cam.top;
        m[0][0] = 2.0 / (r - l);
        m[1][1] = 2.0 / (t - b);
        m[2][2] = -2.0 / (f - n);
        m[3][0] = -(r + l) / (r - l);
        m[3][1] = -(t + b) / (t - b);
        m[3][2] = -(f + n) / (f - n);
        m[3][3] = 1.0;
    }
    return glm::mat4(m);
}

EM_JS(char*, js_webgl_renderer, (), {
    const gl = GLctx;  // emscripten's current WebGL context (the page's canvas)
    let name = gl.getParameter(gl.RENDERER);
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    if (info) {
        const unmasked = gl.getParameter(info.UNMASKED_RENDERER_WEBGL);
        if (unmasked) name = unmasked;
    }
    name = String(name || "?");
    const n = lengthBytesUTF8(name) + 1;
    const p = _malloc(n);
    stringToUTF8(name, p, n);
    return p;
});

}  // namespace

struct WebGlReference::Gl {
    std::array<GLuint, kMethods> programs{};
    std::array<std::string, kMethods> errors;  // a program that did not build: why
    GLuint vao = 0, buffer = 0, fbo = 0, color = 0, depth = 0;
    int width = 0, height = 0;

    Gl() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &buffer);
        glGenFramebuffers(1, &fbo);
        glGenRenderbuffers(1, &color);
        glGenRenderbuffers(1, &depth);
    }
    // The method's program, built on first use, or why it did not build (kept: not built again).
    Result<GLuint> program(Method method);
    // The FBO bound, sized width x height; true, or why it cannot be used.
    Result<bool> bind_target(int width, int height);
};

Result<GLuint> WebGlReference::Gl::program(Method method) {
    const std::size_t mi = std::size_t(method);
    if (programs[mi] != 0) return programs[mi];
    if (!errors[mi].empty()) return reason_only(errors[mi]);
    Result<GLuint> p = reason_only("unknown GL method");
    switch (method) {
        case Method::flat:
            p = build_program(std::string("#version 300 es\n#define FLAT_SHADING 1\n") + kFixedFunctionVertex,
                              std::string("#version 300 es\n#define FLAT_SHADING 1\n") + kFixedFunctionFragment,
                              "fixed-function emulation (flat)");
            break;
        case Method::smooth:
            p = build_program(std::string("#version 300 es\n") + kFixedFunctionVertex,
                              std::string("#version 300 es\n") + kFixedFunctionFragment, "fixed-function emulation (smooth)");
            break;
        case Method::phong:
            p = build_program(kPhongVertex, std::string("#version 300 es\n") + kPhongFragment, "deck's Phong");
            break;
        case Method::phong_clamped:
            p = build_program(kPhongVertex, std::string("#version 300 es\n#define PHONG_CLAMPED 1\n") + kPhongFragment,
                              "deck's Phong (clamped)");
            break;
        case Method::vertex_color: p = build_program(kVertexColorVertex, kVertexColorFragment, "deck's vertex_color"); break;
    }
    if (p) programs[mi] = *p;
    else errors[mi] = p.error().reason;
    return p;
}

Result<bool> WebGlReference::Gl::bind_target(int w, int h) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (w <= 0 || h <= 0 || w > max_size || h > max_size)
        return reason_only("the window is " + std::to_string(w) + "x" + std::to_string(h) + "; this WebGL allows up to " +
                           std::to_string(max_size));
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    if (width != w || height != h) {
        glBindRenderbuffer(GL_RENDERBUFFER, color);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        width = w;
        height = h;
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return reason_only("the WebGL framebuffer object for the reference is incomplete");
    return true;
}

namespace {

// The page's state back: its own framebuffer, no depth test, dithering as GL starts.
void restore_page_state() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUseProgram(0);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_DITHER);
}

// The state the draw depends on, set explicitly (the page's ImGui frame set its own).
void set_draw_state(const Scene& scene) {
    const Viewport& vp = scene.viewport;
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_DITHER);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glDepthRangef(vp.depth_near, vp.depth_far);
    const glm::vec4& cc = scene.clear_color;
    glClearColor(cc.r, cc.g, cc.b, cc.a);
    glClearDepthf(1.0f);
    if (scene.depth_test) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
}

// The emulation's uniforms: the whole of OpenGL 2.1's light model, every light.
void set_fixed_function_uniforms(GLuint program, const Scene& scene, const std::vector<glm::vec4>& positions,
                                 const std::vector<glm::vec3>& spots) {
    auto loc = [&](const std::string& name) { return glGetUniformLocation(program, name.c_str()); };
    auto vec4 = [&](const char* name, const glm::vec4& v) { glUniform4f(loc(name), v.x, v.y, v.z, v.w); };
    const Material& m = scene.material;
    glUniform1i(loc("u_normalize"), scene.normalize ? 1 : 0);
    glUniform1i(loc("u_local_viewer"), scene.light_model.local_viewer ? 1 : 0);
    vec4("u_model_ambient", scene.light_model.ambient);
    vec4("u_ambient", m.ambient);
    vec4("u_diffuse", m.diffuse);
    vec4("u_specular", m.specular);
    vec4("u_emission", m.emission);
    glUniform1f(loc("u_shininess"), m.shininess);
    glUniform1i(loc("u_lights"), GLint(scene.lights.size()));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const std::string k = "[" + std::to_string(i) + "]";
        glUniform4fv(loc("u_light_position" + k), 1, &positions[i].x);
        glUniform4fv(loc("u_light_ambient" + k), 1, &l.ambient.x);
        glUniform4fv(loc("u_light_diffuse" + k), 1, &l.diffuse.x);
        glUniform4fv(loc("u_light_specular" + k), 1, &l.specular.x);
        glUniform3fv(loc("u_spot_direction" + k), 1, &spots[i].x);
        glUniform1f(loc("u_spot_exponent" + k), l.spot_exponent);
        glUniform1f(loc("u_spot_cutoff" + k), l.spot_cutoff);
        glUniform3f(loc("u_attenuation" + k), l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation);
    }
}

// The matrices and lights (glLightfv multiplies GL_POSITION by the modelview current at the
// call, GL_SPOT_DIRECTION by its 3x3: the scene's world-space values go in under gluLookAt).
void set_uniforms(GLuint program, const Scene& scene, Method method) {
    // The lights go in under gluLookAt alone; the scene's model transform (glTranslatef,
    // glScalef after the lights) and its normal transform are the core's own matrices, the ones
    // the desktop reference issues too (core/scene.hpp: scene_modelview, scene_normal_matrix).
    const glm::mat4 view = look_at(scene.camera);
    const bool plain = scene.model.identity() && scene.normal_transform == NormalTransform::normal_matrix;
    const glm::mat4 modelview = scene.model.identity() ? view : scene_modelview(scene);
    const glm::mat4 mvp = projection(scene.camera, scene.viewport) * modelview;
    const glm::mat3 normal_matrix = plain ? glm::transpose(glm::inverse(glm::mat3(view))) : scene_normal_matrix(scene);
    glUseProgram(program);
    auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
    auto vec4 = [&](const char* name, const glm::vec4& v) { glUniform4f(loc(name), v.x, v.y, v.z, v.w); };
    glUniformMatrix4fv(loc("u_modelview_projection"), 1, GL_FALSE, &mvp[0][0]);
    glUniformMatrix4fv(loc("u_modelview"), 1, GL_FALSE, &modelview[0][0]);
    glUniformMatrix3fv(loc("u_normal_matrix"), 1, GL_FALSE, &normal_matrix[0][0]);
    std::vector<glm::vec4> positions;
    std::vector<glm::vec3> spots;
    for (const Light& l : scene.lights) {
        positions.push_back(l.world_position ? view * *l.world_position : l.position);
        spots.push_back(l.world_spot_direction ? glm::mat3(view) * *l.world_spot_direction : l.spot_direction);
    }
    const Material& m = scene.material;
    if (method == Method::flat || method == Method::smooth) {
        set_fixed_function_uniforms(program, scene, positions, spots);
    } else if (method != Method::vertex_color) {
        const Light& l0 = scene.lights[0];
        vec4("u_light0_position", positions[0]);
        vec4("u_light0_ambient", l0.ambient);
        vec4("u_light0_diffuse", l0.diffuse);
        vec4("u_light0_specular", l0.specular);
        vec4("u_front_ambient", m.ambient);
        vec4("u_front_diffuse", m.diffuse);
        vec4("u_front_specular", m.specular);
        glUniform1f(loc("u_front_shininess"), m.shininess);
    }
}

// The polygons as GL_TRIANGLES, fans (c0, ck, ck+1) as on the desktop, so each triangle's last
// corner is its provoking vertex. WebGL's provoking vertex is always the last: where the scene
// asks for GL_FIRST_VERTEX_CONVENTION, the same triangle goes in as (ck, ck+1, c0) (same winding).
// x y z nx ny nz per vertex, three per triangle (not kept: 23 MB for the 400x400 Gaussian).
std::vector<GLfloat> triangle_vertices(const Scene& scene, Method method) {
    const Mesh& mesh = scene.mesh;
    const bool first_provokes = method == Method::flat && scene.shading.flat_vertex == FlatVertex::first;
    std::vector<GLfloat> vertices;
    vertices.reserve(mesh.triangle_count() * 18);
    auto emit = [&](std::uint32_t vertex_index) {
        const Vertex& v = mesh.vertices[vertex_index];
        const glm::vec3& p = mesh.positions[v.position];
        vertices.insert(vertices.end(), {p.x, p.y, p.z, v.normal.x, v.normal.y, v.normal.z});
    };
    for (const Polygon& poly : mesh.polygons) {
        const auto corners = mesh.corners(poly);
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
            if (first_provokes) {
                emit(corners[k]);
                emit(corners[k + 1]);
                emit(corners[0]);
            } else {
                emit(corners[0]);
                emit(corners[k]);
                emit(corners[k + 1]);
            }
        }
    }
    return vertices;
}

// Clear, draw the triangles from `buffer` through `vao`, read the FBO back; true, or the GL error.
Result<bool> draw_and_read(GLuint vao, GLuint buffer, const std::vector<GLfloat>& vertices, Framebuffer& image) {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(GLfloat)), vertices.data(), GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(GLfloat), nullptr);  // w = 1, as glVertex3f
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(GLfloat), reinterpret_cast<const void*>(3 * sizeof(GLfloat)));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size() / 6));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.color.data());
    const std::string error = take_gl_error();
    glBufferData(GL_ARRAY_BUFFER, 0, nullptr, GL_STREAM_DRAW);  // the vertices' storage is not kept either
    glDisableVertexAttribArray(0);
    glDisableVertexAttribArray(1);
    if (!error.empty()) return reason_only(error);
    return true;
}

}  // namespace

WebGlReference::~WebGlReference() {
    if (gl_ == nullptr) return;
    for (GLuint p : gl_->programs)
        if (p) glDeleteProgram(p);
    glDeleteVertexArrays(1, &gl_->vao);
    glDeleteBuffers(1, &gl_->buffer);
    glDeleteFramebuffers(1, &gl_->fbo);
    glDeleteRenderbuffers(1, &gl_->color);
    glDeleteRenderbuffers(1, &gl_->depth);
    delete gl_;
}

const std::string& WebGlReference::renderer() {
    if (renderer_.empty()) {
        char* name = js_webgl_renderer();
        renderer_ = name;
        std::free(name);
    }
    return renderer_;
}

ui::ReferenceImage WebGlReference::render(const Scene& scene) {
    ui::ReferenceImage out;
    const Result<Method> chosen = method_for(scene);
    if (!chosen) {
        out.reason = chosen.error().reason;
        return out;
    }
    const Method method = *chosen;
    const bool emulated = method == Method::flat || method == Method::smooth;
    out.label = std::string(method_name(method)) + (emulated ? " (emulated fixed function)" : " (deck's GLSL in ES 3.00)") +
                " on WebGL2 " + renderer();
    if (scene.lights.size() > 8) {
        out.reason = "the scene has " + std::to_string(scene.lights.size()) + " lights; OpenGL has 8";
        return out;
    }
    if ((method == Method::phong || method == Method::phong_clamped) && scene.lights.empty()) {
        out.reason = "the deck's shader reads gl_LightSource[0]; the scene has no light";
        return out;
    }
    if (gl_ == nullptr) gl_ = new Gl;
    Gl& g = *gl_;
    const Result<GLuint> program = g.program(method);
    if (!program) {
        out.reason = program.error().reason;
        return out;
    }
    const Viewport& vp = scene.viewport;
    const int width = vp.x + vp.width, height = vp.y + vp.height;
    take_gl_error();  // start clean
    if (const Result<bool> bound = g.bind_target(width, height); !bound) {
        restore_page_state();
        out.reason = bound.error().reason;
        return out;
    }
    set_draw_state(scene);
    set_uniforms(*program, scene, method);
    Framebuffer image(width, height, Rgba8{});
    const Result<bool> drawn = draw_and_read(g.vao, g.buffer, triangle_vertices(scene, method), image);
    restore_page_state();
    if (!drawn) {
        out.reason = "drawing the WebGL reference: " + drawn.error().reason;
        return out;
    }
    out.image = std::make_shared<const Framebuffer>(std::move(image));
    return out;
}

ui::ReferenceRenderer webgl_reference_renderer(WebGlReference& reference) {
    return [&reference](const nlohmann::json&, const Scene& scene, const std::filesystem::path&) { return reference.render(scene); };
}

}  // namespace shadestep::web
