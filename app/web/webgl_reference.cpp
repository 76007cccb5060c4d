// The OpenGL reference drawn with WebGL2 (see webgl_reference.hpp). Steps:
//   1. Which GL method stands for the scene's shading and how it is drawn: the core's table
//      (shadestep/gl_plan.hpp), the same rules as the desktop's reference.
//   2. The plan's program: the deck's shaders in GLSL ES 3.00, or the fixed-function emulation
//      (app/gl/shaders/glsl_es300.hpp, beside the desktop's GLSL 1.20 files).
//   3. The matrices and lights as the deck's init() sets them (gluLookAt, glOrtho / gluPerspective,
//      glLightfv under the modelview current at the call).
//   4. The draw into the FBO and the read-back, with the page's GL state put back.
#include "webgl_reference.hpp"

#include "../gl/shaders/glsl_es300.hpp"
#include "shadestep/gl_plan.hpp"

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

// The programs a plan can ask for: the fixed-function emulation flat or smooth, or one of the
// deck's vertex x fragment shader pairs.
constexpr std::size_t kPrograms = 2 + 4 * 4;
std::size_t program_index(const GlPlan& plan) {
    if (plan.vertex_shader == GlVertexShader::none) return plan.shade_model == GlShadeModel::flat ? 0 : 1;
    return 2 + std::size_t(plan.vertex_shader) * 4 + std::size_t(plan.fragment_shader);
}

}  // namespace

struct WebGlReference::Gl {
    std::array<GLuint, kPrograms> programs{};
    std::array<std::string, kPrograms> errors;  // a program that did not build: why
    GLuint vao = 0, buffer = 0, fbo = 0, color = 0, depth = 0;
    int width = 0, height = 0;

    Gl() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &buffer);
        glGenFramebuffers(1, &fbo);
        glGenRenderbuffers(1, &color);
        glGenRenderbuffers(1, &depth);
    }
    // The plan's program, built on first use, or why it did not build (kept: not built again).
    Result<GLuint> program(const GlPlan& plan);
    // The FBO bound, sized width x height; true, or why it cannot be used.
    Result<bool> bind_target(int width, int height);
};

Result<GLuint> WebGlReference::Gl::program(const GlPlan& plan) {
    const std::size_t pi = program_index(plan);
    if (programs[pi] != 0) return programs[pi];
    if (!errors[pi].empty()) return reason_only(errors[pi]);
    const bool emulated = plan.pipeline == GlPipeline::fixed_function;
    const std::string name = emulated ? std::string("fixed-function emulation (") +
                                            (plan.shade_model == GlShadeModel::flat ? "flat)" : "smooth)")
                                      : "deck's " + std::string(gl_shader(plan.vertex_shader).file) + " + " +
                                            std::string(gl_shader(plan.fragment_shader).file);
    Result<GLuint> p = build_program(glsl_es300::vertex_text(plan.vertex_shader, plan.shade_model),
                                     glsl_es300::fragment_text(plan.fragment_shader, plan.shade_model), name.c_str());
    if (p) programs[pi] = *p;
    else errors[pi] = p.error().reason;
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
void set_fixed_function_uniforms(GLuint program, const Scene& scene, const GlPlan& plan,
                                 const std::vector<glm::vec4>& positions, const std::vector<glm::vec3>& spots) {
    auto loc = [&](const std::string& name) { return glGetUniformLocation(program, name.c_str()); };
    auto vec4 = [&](const char* name, const glm::vec4& v) { glUniform4f(loc(name), v.x, v.y, v.z, v.w); };
    const Material& m = scene.material;
    glUniform1i(loc("u_normalize"), plan.normalize ? 1 : 0);
    glUniform1i(loc("u_local_viewer"), plan.local_viewer ? 1 : 0);
    vec4("u_model_ambient", scene.light_model.ambient);
    vec4("u_ambient", m.ambient);
    vec4("u_diffuse", m.diffuse);
    vec4("u_specular", m.specular);
    vec4("u_emission", m.emission);
    glUniform1f(loc("u_shininess"), m.shininess);
    glUniform1i(loc("u_lights"), GLint(plan.lights));
    for (std::size_t i = 0; i < plan.lights; ++i) {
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
void set_uniforms(GLuint program, const Scene& scene, const GlPlan& plan) {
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
    if (plan.lights_read == GlLightsRead::all) {
        set_fixed_function_uniforms(program, scene, plan, positions, spots);
    } else if (plan.lights_read == GlLightsRead::light0) {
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
std::vector<GLfloat> triangle_vertices(const Scene& scene, const GlPlan& plan) {
    const Mesh& mesh = scene.mesh;
    const bool first_provokes = plan.provoking == GlProvokingVertex::first;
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
    const Result<GlMethod> chosen = gl_method_for(scene);
    if (!chosen) {
        out.reason = chosen.error().reason;
        return out;
    }
    const bool emulated = gl_method_row(*chosen).pipeline == GlPipeline::fixed_function;
    out.label = std::string(to_string(*chosen)) + (emulated ? " (emulated fixed function)" : " (deck's GLSL in ES 3.00)") +
                " on WebGL2 " + renderer();
    const Result<GlPlan> plan = gl_plan(scene, *chosen);
    if (!plan) {
        out.reason = plan.error().reason;
        return out;
    }
    if (gl_ == nullptr) gl_ = new Gl;
    Gl& g = *gl_;
    const Result<GLuint> program = g.program(*plan);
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
    set_uniforms(*program, scene, *plan);
    Framebuffer image(width, height, Rgba8{});
    const Result<bool> drawn = draw_and_read(g.vao, g.buffer, triangle_vertices(scene, *plan), image);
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
