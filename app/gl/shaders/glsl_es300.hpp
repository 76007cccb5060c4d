// The page's dialect of the OpenGL reference's shaders: GLSL ES 3.00 for WebGL2, beside the
// desktop's GLSL 1.20 files in this folder (the deck's text, which Mesa compiles as written). What
// each variant computes, and which one draws which scene, is the core's table
// (core/include/shadestep/gl_plan.hpp: GlVertexShader, GlFragmentShader, gl_plan); the ports keep
// the deck's bodies line for line, with the built-ins (gl_Vertex, gl_Normal, the matrices,
// gl_LightSource[0], gl_FrontMaterial, gl_FragColor) as attributes, uniforms and an out.
// WebGL2 has no fixed function: the fixed-function pipeline is emulated by the last pair here.
// Included by app/web/webgl_reference.cpp only.
#pragma once

#include "shadestep/gl_plan.hpp"

#include <string>

namespace shadestep::glsl_es300 {

// app/gl/shaders/phong_vertex_shader.txt in GLSL ES 3.00: gl_Vertex / gl_Normal are attributes,
// gl_NormalMatrix, gl_ModelViewMatrix and gl_ModelViewProjectionMatrix uniforms; the body as written.
inline constexpr const char* kPhongVertex = R"(#version 300 es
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

// app/gl/shaders/phong_vertex_shader_modelview.txt in GLSL ES 3.00: the same with the modelview's
// 3x3 in place of the normal matrix (normal_transform "modelview", the mistake the deck warns against).
inline constexpr const char* kPhongVertexModelview = R"(#version 300 es
/* vertex shader for per-fragment Phong shading */
in vec4 a_vertex;
in vec3 a_normal;
uniform mat4 u_modelview;
uniform mat4 u_modelview_projection;

out vec3 normal;
out vec4 position;

void main(void)
{
    normal = (u_modelview * vec4(a_normal, 0.0)).xyz;
    position = u_modelview * a_vertex;
    gl_Position = u_modelview_projection * a_vertex; //ou = ftransform();
}
)";

// app/gl/shaders/phong_fragment_shader.txt (and _clamped, with PHONG_CLAMPED) in GLSL ES 3.00:
// gl_LightSource[0] and gl_FrontMaterial as uniforms of the same names' fields, gl_FragColor an out.
inline constexpr const char* kPhongFragment = R"(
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
inline constexpr const char* kVertexColorVertex = R"(#version 300 es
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
inline constexpr const char* kVertexColorFragment = R"(#version 300 es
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
inline constexpr const char* kFixedFunctionVertex = R"(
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
inline constexpr const char* kFixedFunctionFragment = R"(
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

// The text of a vertex shader variant (none: the fixed-function emulation's).
inline std::string vertex_text(GlVertexShader shader, GlShadeModel shade_model) {
    switch (shader) {
        case GlVertexShader::phong: return kPhongVertex;
        case GlVertexShader::phong_modelview: return kPhongVertexModelview;
        case GlVertexShader::vertex_color: return kVertexColorVertex;
        case GlVertexShader::none: break;
    }
    return std::string(shade_model == GlShadeModel::flat ? "#version 300 es\n#define FLAT_SHADING 1\n" : "#version 300 es\n") +
           kFixedFunctionVertex;
}

// The text of a fragment shader variant (none: the fixed-function emulation's).
inline std::string fragment_text(GlFragmentShader shader, GlShadeModel shade_model) {
    switch (shader) {
        case GlFragmentShader::phong: return std::string("#version 300 es\n") + kPhongFragment;
        case GlFragmentShader::phong_clamped: return std::string("#version 300 es\n#define PHONG_CLAMPED 1\n") + kPhongFragment;
        case GlFragmentShader::vertex_color: return kVertexColorFragment;
        case GlFragmentShader::none: break;
    }
    return std::string(shade_model == GlShadeModel::flat ? "#version 300 es\n#define FLAT_SHADING 1\n" : "#version 300 es\n") +
           kFixedFunctionFragment;
}

}  // namespace shadestep::glsl_es300
