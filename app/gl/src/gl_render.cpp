// The deck's JOGL programs replayed on a shadestep::Scene. Each block below is headed by the
// deck call it stands for; the order of state setting does not matter to the result except for
// the lights, whose positions are multiplied by the modelview current at glLightfv.
#include "shadestep/gl/gl_render.hpp"

#include "glu_compat.hpp"
#include "shadestep_gl_shaders.hpp"  // generated from app/gl/shaders/*.txt

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shadestep::gl {
namespace {

struct NamedShader {
    std::string_view file;
    const char* text;
};
constexpr std::array kShaders{
    NamedShader{"phong_vertex_shader.txt", embedded::phong_vertex_shader},
    NamedShader{"phong_vertex_shader_modelview.txt", embedded::phong_vertex_shader_modelview},
    NamedShader{"phong_fragment_shader.txt", embedded::phong_fragment_shader},
    NamedShader{"phong_fragment_shader_clamped.txt", embedded::phong_fragment_shader_clamped},
    NamedShader{"vertex_color_vertex_shader.txt", embedded::vertex_color_vertex_shader},
    NamedShader{"vertex_color_fragment_shader.txt", embedded::vertex_color_fragment_shader},
};

std::string shader_log(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(length > 0 ? length : 0), '\0');
    if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

std::string program_log(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(length > 0 ? length : 0), '\0');
    if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

// The GL objects of one shader program, deleted when done.
struct Program {
    GLuint program = 0, vertex = 0, fragment = 0;
    Program() = default;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    ~Program() {
        glUseProgram(0);
        if (program) glDeleteProgram(program);
        if (vertex) glDeleteShader(vertex);
        if (fragment) glDeleteShader(fragment);
    }
};

// The deck's shader(): create both shaders, readShader() each file, glShaderSource, compile,
// attach, link, validate, use. The deck checks nothing; here a failed step returns its log.
Result<bool> use_deck_shaders(Program& p, std::string_view vertex_file, std::string_view fragment_file,
                              std::string_view vertex_text, std::string_view fragment_text) {
    p.vertex = glCreateShader(GL_VERTEX_SHADER);
    p.fragment = glCreateShader(GL_FRAGMENT_SHADER);
    const std::pair<GLuint, std::string_view> stages[] = {{p.vertex, vertex_file}, {p.fragment, fragment_file}};
    for (const auto& [shader, file] : stages) {
        const std::string source = read_shader_like_the_deck(shader == p.vertex ? vertex_text : fragment_text);
        const char* text = source.c_str();
        glShaderSource(shader, 1, &text, nullptr);
        glCompileShader(shader);
        GLint ok = GL_FALSE;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (ok != GL_TRUE) return reason_only("compiling " + std::string(file) + ": " + shader_log(shader));
    }
    p.program = glCreateProgram();
    glAttachShader(p.program, p.vertex);
    glAttachShader(p.program, p.fragment);
    glLinkProgram(p.program);
    GLint ok = GL_FALSE;
    glGetProgramiv(p.program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE)
        return reason_only("linking " + std::string(vertex_file) + " + " + std::string(fragment_file) + ": " +
                           program_log(p.program));
    glValidateProgram(p.program);
    glGetProgramiv(p.program, GL_VALIDATE_STATUS, &ok);
    if (ok != GL_TRUE) return reason_only("validating the shader program: " + program_log(p.program));
    glUseProgram(p.program);
    return true;
}

// glLoadIdentity(); gluLookAt(eye, center, up) - the deck's init() - on the current (modelview) matrix.
void load_camera_modelview(const Camera& cam) {
    glLoadIdentity();
    glu_look_at(double(cam.eye.x), double(cam.eye.y), double(cam.eye.z), double(cam.center.x), double(cam.center.y),
                double(cam.center.z), double(cam.up.x), double(cam.up.y), double(cam.up.z));
}

void set_vec4(GLenum light, GLenum pname, const glm::vec4& v) {
    const GLfloat a[4] = {v.x, v.y, v.z, v.w};
    glLightfv(light, pname, a);
}
void set_material(GLenum pname, const glm::vec4& v) {
    const GLfloat a[4] = {v.x, v.y, v.z, v.w};
    glMaterialfv(GL_FRONT_AND_BACK, pname, a);
}

std::string gl_error_name(GLenum e) {
    switch (e) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "GL error " + std::to_string(e);
    }
}

// First pending GL error (and drain the rest), or none.
std::string take_gl_error() {
    GLenum first = glGetError();
    if (first == GL_NO_ERROR) return {};
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {}
    return gl_error_name(first);
}

}  // namespace

bool parse_gl_method(std::string_view name, GlMethod* out) {
    const std::optional<GlMethod> m = shadestep::parse_gl_method(name);
    if (m) *out = *m;
    return m.has_value();
}

std::string read_shader_like_the_deck(std::string_view file_text) {
    std::string out;
    out.reserve(file_text.size() + 64);
    std::size_t i = 0;
    while (i < file_text.size()) {  // BufferedReader.readLine(): a line ends at \n, \r or \r\n
        std::size_t end = i;
        while (end < file_text.size() && file_text[end] != '\n' && file_text[end] != '\r') ++end;
        out.append(file_text.substr(i, end - i)).append("\r\n");
        if (end < file_text.size() && file_text[end] == '\r' && end + 1 < file_text.size() && file_text[end + 1] == '\n')
            ++end;
        i = end + 1;
    }
    return out;
}

std::string_view embedded_shader(std::string_view file_name) {
    for (const NamedShader& s : kShaders)
        if (s.file == file_name) return s.text;
    return {};
}

Result<Framebuffer> gl_render(const Scene& scene, GlMethod method) {
    auto context = create_headless_context(scene.viewport.x + scene.viewport.width, scene.viewport.y + scene.viewport.height);
    if (!context) return context.error();
    return gl_render(**context, scene, method);
}

namespace {

struct ShaderTexts {
    std::string_view vertex, fragment;  // file texts; readShader() is applied to them
};

// The context fits the scene's window; returns GL_MAX_LIGHTS.
Result<GLint> check_context(HeadlessContext& context, const Scene& scene, const GlPlan& plan) {
    const Viewport& vp = scene.viewport;
    if (context.width() != vp.x + vp.width || context.height() != vp.y + vp.height)
        return reason_only("the context is " + std::to_string(context.width()) + "x" + std::to_string(context.height()) +
                           ", the window (viewport corner + size) " + std::to_string(vp.x + vp.width) + "x" +
                           std::to_string(vp.y + vp.height));
    if (!context.make_current()) return reason_only("could not make the OpenGL context current");
    GLint max_lights = 8;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    if (plan.lights > std::size_t(max_lights))
        return reason_only("the scene has " + std::to_string(plan.lights) + " lights; OpenGL has " +
                           std::to_string(max_lights));
    return max_lights;
}

// State that is OpenGL's default but might have been changed by an earlier draw in this context.
void reset_state() {
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_FOG);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_DITHER);  // llvmpipe does not dither 8-bit targets; off so no driver may
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glUseProgram(0);
}

// init(): glViewport / glDepthRange, gl.glClearColor(...); gl.glEnable(GL.GL_DEPTH_TEST)
void init_window(const Scene& scene) {
    const Viewport& vp = scene.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glDepthRange(double(vp.depth_near), double(vp.depth_far));
    const glm::vec4& cc = scene.clear_color;
    glClearColor(cc.r, cc.g, cc.b, cc.a);
    glClearDepth(1.0);
    if (scene.depth_test) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
}

// gl.glMatrixMode(GL.GL_PROJECTION); gl.glLoadIdentity(); gl.glOrtho(...) or gluPerspective(...)
void load_projection(const Camera& cam, const Viewport& vp) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (cam.perspective) {
        // aspect 0 = the viewport's width/height, computed in float like the scene's other values.
        const float aspect = cam.aspect != 0.0f ? cam.aspect : float(vp.width) / float(vp.height);
        glu_perspective(double(cam.fovy), double(aspect), double(cam.near_val), double(cam.far_val));
    } else {
        glOrtho(double(cam.left), double(cam.right), double(cam.bottom), double(cam.top), double(cam.near_val),
                double(cam.far_val));
    }
}

// lighting(): as the deck's init() calls it, after gluLookAt: a position or spot direction the
// scene gave in world space is issued under the camera's modelview and OpenGL transforms it
// itself; values given in eye space (or left at GL's initial eye-space values) go in under an
// identity modelview. (GL multiplies GL_POSITION by the modelview, GL_SPOT_DIRECTION by its 3x3.)
Result<bool> set_lights(const Scene& scene, const GlPlan& plan, GLint max_lights) {
    const Camera& cam = scene.camera;
    glMatrixMode(GL_MODELVIEW);
    for (GLint i = 0; i < max_lights; ++i) {
        const GLenum id = GLenum(GL_LIGHT0 + i);
        if (std::size_t(i) >= plan.lights) {
            glDisable(id);
            continue;
        }
        const Light& l = scene.lights[std::size_t(i)];
        glLoadIdentity();
        if (l.world_position) {
            load_camera_modelview(cam);
            set_vec4(id, GL_POSITION, *l.world_position);
            glLoadIdentity();
        } else {
            set_vec4(id, GL_POSITION, l.position);
        }
        const glm::vec3 spot = l.world_spot_direction ? *l.world_spot_direction : l.spot_direction;
        if (l.world_spot_direction) load_camera_modelview(cam);
        const GLfloat dir[3] = {spot.x, spot.y, spot.z};
        glLightfv(id, GL_SPOT_DIRECTION, dir);
        glLoadIdentity();
        set_vec4(id, GL_AMBIENT, l.ambient);
        set_vec4(id, GL_DIFFUSE, l.diffuse);
        set_vec4(id, GL_SPECULAR, l.specular);
        glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
        glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
        glEnable(id);
    }
    const GLfloat model_ambient[4] = {scene.light_model.ambient.r, scene.light_model.ambient.g,
                                      scene.light_model.ambient.b, scene.light_model.ambient.a};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, plan.local_viewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    if (plan.lighting) glEnable(GL_LIGHTING);
    else glDisable(GL_LIGHTING);
    if (std::string e = take_gl_error(); !e.empty())
        return reason_only("setting the lights: " + e + " (spot cutoff must be in [0,90] or 180, exponent in [0,128], "
                           "attenuation >= 0)");
    return true;
}

// gl.glMaterialfv(GL.GL_FRONT, ...): FRONT_AND_BACK, as no two-sided lighting is used the
// back material is never read and the result equals GL_FRONT.
// Then gl.glShadeModel(GL.GL_FLAT / GL.GL_SMOOTH); gl.glEnable(GL.GL_NORMALIZE).
Result<bool> set_material_and_shade_model(const Scene& scene, const GlPlan& plan) {
    const Material& m = scene.material;
    set_material(GL_AMBIENT, m.ambient);
    set_material(GL_DIFFUSE, m.diffuse);
    set_material(GL_SPECULAR, m.specular);
    set_material(GL_EMISSION, m.emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
    if (std::string e = take_gl_error(); !e.empty()) return reason_only("setting the material: " + e + " (shininess must be in [0,128])");
    glShadeModel(plan.shade_model == GlShadeModel::flat ? GL_FLAT : GL_SMOOTH);
    glProvokingVertex(plan.provoking == GlProvokingVertex::first ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
    if (plan.normalize) glEnable(GL_NORMALIZE);
    else glDisable(GL_NORMALIZE);
    return true;
}

// shader(drawable): the plan's shader pair (or the caller's own shaders); none for fixed function.
Result<bool> use_method_shaders(Program& program, const GlPlan& plan, const ShaderTexts* custom) {
    if (custom != nullptr)
        return use_deck_shaders(program, "custom vertex shader", "custom fragment shader", custom->vertex, custom->fragment);
    if (plan.vertex_shader == GlVertexShader::none) return true;
    const std::string_view vs = gl_shader(plan.vertex_shader).file;
    const std::string_view fs = gl_shader(plan.fragment_shader).file;
    return use_deck_shaders(program, vs, fs, embedded_shader(vs), embedded_shader(fs));
}

// display()'s polygons: as GL_TRIANGLES, polygons of more than 3 corners as fans (c0, ck, ck+1) -
// shadestep::triangulate_fan's order, so each triangle's LAST corner is its provoking vertex -
// with glNormal3f before every glVertex3f; the wireframe as line loops.
void draw_mesh(const Mesh& mesh, GlPipeline pipeline) {
    auto emit = [&](std::uint32_t vertex_index) {
        const Vertex& v = mesh.vertices[vertex_index];
        const glm::vec3& p = mesh.positions[v.position];
        glNormal3f(v.normal.x, v.normal.y, v.normal.z);
        glVertex3f(p.x, p.y, p.z);
    };
    if (pipeline == GlPipeline::unlit_lines) {
        // The deck's figure (a): the polygons' edges only, unlit.
        glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
        for (const Polygon& poly : mesh.polygons) {
            glBegin(GL_LINE_LOOP);
            for (std::uint32_t c : mesh.corners(poly)) emit(c);
            glEnd();
        }
    } else {
        glBegin(GL_TRIANGLES);
        for (const Polygon& poly : mesh.polygons) {
            const auto corners = mesh.corners(poly);
            for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
                emit(corners[0]);
                emit(corners[k]);
                emit(corners[k + 1]);
            }
        }
        glEnd();
    }
}

// The polygons after clipping, in window coordinates, from GL_3D feedback.
Result<bool> read_feedback(const std::vector<GLfloat>& feedback_buffer, std::vector<FeedbackPolygon>* feedback) {
    const GLint used = glRenderMode(GL_RENDER);
    if (used < 0) return reason_only("the feedback buffer overflowed");
    feedback->clear();
    for (GLint i = 0; i < used;) {
        const auto token = GLint(feedback_buffer[std::size_t(i++)]);
        if (token != GL_POLYGON_TOKEN) return reason_only("unexpected feedback token " + std::to_string(token));
        const auto n = GLint(feedback_buffer[std::size_t(i++)]);
        FeedbackPolygon poly;
        for (GLint k = 0; k < n; ++k, i += 3)
            poly.window.push_back({feedback_buffer[std::size_t(i)], feedback_buffer[std::size_t(i + 1)],
                                   feedback_buffer[std::size_t(i + 2)]});
        feedback->push_back(std::move(poly));
    }
    return true;
}

Result<Framebuffer> render_impl(HeadlessContext& context, const Scene& scene, GlMethod method, const ShaderTexts* custom,
                                std::vector<FeedbackPolygon>* feedback = nullptr) {
    const Result<GlPlan> plan =
        gl_plan(scene, method, custom != nullptr ? GlProgramSource::caller : GlProgramSource::method);
    if (!plan) return plan.error();
    Result<GLint> max_lights = check_context(context, scene, *plan);
    if (!max_lights) return max_lights.error();
    take_gl_error();  // start clean
    reset_state();
    init_window(scene);
    load_projection(scene.camera, scene.viewport);
    if (auto lit = set_lights(scene, *plan, *max_lights); !lit) return lit.error();
    if (auto set = set_material_and_shade_model(scene, *plan); !set) return set.error();
    Program program;
    if (auto used = use_method_shaders(program, *plan, custom); !used) return used.error();

    // gluLookAt(eye, center, up) on the modelview, then the model transform:
    // glTranslatef(t), glScalef(s).
    load_camera_modelview(scene.camera);
    const ModelTransform& model = scene.model;
    if (model.translate != glm::vec3(0.0f)) glTranslatef(model.translate.x, model.translate.y, model.translate.z);
    if (model.scale != glm::vec3(1.0f)) glScalef(model.scale.x, model.scale.y, model.scale.z);

    // display(): glClear, then the polygons.
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    std::vector<GLfloat> feedback_buffer;
    if (feedback != nullptr) {
        // GL_3D: x_w, y_w, z_w per vertex, after clipping (one GL_POLYGON_TOKEN per triangle).
        feedback_buffer.resize(scene.mesh.triangle_count() * 64 + 1024);
        glFeedbackBuffer(GLsizei(feedback_buffer.size()), GL_3D, feedback_buffer.data());
        glRenderMode(GL_FEEDBACK);
    }
    draw_mesh(scene.mesh, plan->pipeline);
    if (feedback != nullptr) {
        if (auto read = read_feedback(feedback_buffer, feedback); !read) return read.error();
    }

    // gl.glFlush() -> glFinish + glReadPixels.
    Framebuffer image = context.read_back();
    if (std::string e = take_gl_error(); !e.empty()) return reason_only("drawing: " + e);
    return image;
}

}  // namespace

Result<Framebuffer> gl_render(HeadlessContext& context, const Scene& scene, GlMethod method) {
    return render_impl(context, scene, method, nullptr);
}

Result<std::vector<FeedbackPolygon>> gl_feedback(HeadlessContext& context, const Scene& scene) {
    std::vector<FeedbackPolygon> out;
    auto done = render_impl(context, scene, GlMethod::gl_smooth, nullptr, &out);
    if (!done) return done.error();
    return out;
}

Result<Framebuffer> gl_render_with_shaders(HeadlessContext& context, const Scene& scene, std::string_view vertex_text,
                                           std::string_view fragment_text, bool flat) {
    const ShaderTexts texts{vertex_text, fragment_text};
    return render_impl(context, scene, flat ? GlMethod::gl_flat : GlMethod::gl_smooth, &texts);
}

}  // namespace shadestep::gl
