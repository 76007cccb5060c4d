// The deck's vocabulary table (shadestep/vocabulary.hpp): each name spelled once, with what it
// is and how to read it from a recording.
#include "shadestep/vocabulary.hpp"

#include <algorithm>
#include <cassert>
#include <optional>
#include <iterator>

namespace shadestep::vocabulary {

unsigned method_bit(Method m) {
    switch (m) {
        case Method::flat: return kFlat;
        case Method::gouraud: return kGouraud;
        case Method::phong: return kPhong;
        case Method::color: return kColor;
    }
    return 0;
}

namespace {

using L = Level;
using T = Type;
using N = Name;

Value scalar(double d) { return Value{T::scalar, {d, 0, 0, 0}}; }
Value integer(long long i) { return Value{T::integer, {double(i), 0, 0, 0}}; }
Value vec3(const glm::vec3& a) { return Value{T::vec3, {a.x, a.y, a.z, 0}}; }
Value rgba(const glm::vec4& a) { return Value{T::rgba, {a.r, a.g, a.b, a.a}}; }
Value rgb(const glm::vec4& a) { return Value{T::rgb, {a.r, a.g, a.b, a.a}}; }
Value flag(bool b) { return Value{T::flag, {b ? 1.0 : 0.0, 0, 0, 0}}; }

// The readers, by level: what each site pointer holds.
const Material& material(const Site& s) { return s.scene->material; }
const PixelSample& sample(const Site& s) { return s.pixel->sample; }
const EdgePoint& p4(const Site& s) { return s.scanline->p4; }
const EdgePoint& p5(const Site& s) { return s.scanline->p5; }
int label(const Site& s, std::uint16_t index) { return s.vertices[index].label; }

constexpr const char* kVertex = "the vertex labelled k: Recording::polygon_vertices(polygon)[i] with label k";

constexpr Entry kTable[] = {
    // --- scene -----------------------------------------------------------------------------------
    {N::triangles, "triangles", L::scene, T::integer, kAll, false, "triangles in the scene's mesh", "Scene::mesh.triangle_count()",
     [](const Site& s) { return integer((long long)s.scene->mesh.triangle_count()); }},
    {N::polygons, "polygons", L::scene, T::integer, kAll, false, "polygons in the scene's mesh", "Scene::mesh.polygons.size()",
     [](const Site& s) { return integer((long long)s.scene->mesh.polygons.size()); }},
    {N::width, "width", L::scene, T::integer, kAll, false, "viewport width, pixels", "Scene::viewport.width",
     [](const Site& s) { return integer(s.scene->viewport.width); }},
    {N::height, "height", L::scene, T::integer, kAll, false, "viewport height, pixels", "Scene::viewport.height",
     [](const Site& s) { return integer(s.scene->viewport.height); }},
    {N::lights, "lights", L::scene, T::integer, kAll, false, "lights enabled", "Scene::lights.size()",
     [](const Site& s) { return integer((long long)s.scene->lights.size()); }},
    {N::ns, "ns", L::scene, T::scalar, kAll, false, "the material's specular exponent (GL_SHININESS)", "Scene::material.shininess",
     [](const Site& s) { return scalar(material(s).shininess); }},
    {N::ka, "ka", L::scene, T::rgba, kAll, false, "the material's ambient colour", "Scene::material.ambient",
     [](const Site& s) { return rgba(material(s).ambient); }},
    {N::kd, "kd", L::scene, T::rgba, kAll, false, "the material's diffuse colour", "Scene::material.diffuse",
     [](const Site& s) { return rgba(material(s).diffuse); }},
    {N::ks, "ks", L::scene, T::rgba, kAll, false, "the material's specular colour", "Scene::material.specular",
     [](const Site& s) { return rgba(material(s).specular); }},
    {N::ke, "ke", L::scene, T::rgba, kAll, false, "the material's emission", "Scene::material.emission",
     [](const Site& s) { return rgba(material(s).emission); }},
    {N::Ia, "Ia", L::scene, T::rgba, kAll, false, "the global ambient light (GL_LIGHT_MODEL_AMBIENT)", "Scene::light_model.ambient",
     [](const Site& s) { return rgba(s.scene->light_model.ambient); }},
    {N::Il, "Il", L::scene, T::rgba, kAll, false, "light 0's diffuse colour", "Scene::lights[0].diffuse",
     [](const Site& s) { return rgba(s.scene->lights.at(0).diffuse); }},
    {N::Lpos, "Lpos", L::scene, T::vec3, kAll, false, "light 0's position, eye space", "Scene::lights[0].position",
     [](const Site& s) { return vec3(glm::vec3(s.scene->lights.at(0).position)); }},
    // --- mesh (explain_vertex_normal, explain_deck_normal; not in a recording) ---------------------
    {N::N_V, "N_V", L::mesh, T::vec3, kAll, false, "the averaged unit normal at a vertex", "VertexNormalExplain::N_V", nullptr},
    {N::N_k, "N_k", L::mesh, T::vec3, kAll, false, "the normal of face k sharing the vertex", "VertexNormalExplain::face_normals", nullptr},
    {N::w_k, "w_k", L::mesh, T::scalar, kAll, false, "face k's weight (area or angle)", "VertexNormalExplain::weights", nullptr},
    {N::m, "m", L::mesh, T::vec3, kAll, false, "the deck program's grid of points m[i][j]", "DeckCalculateNormal::at", nullptr},
    {N::V1, "V1", L::mesh, T::vec3, kAll, false, "calculateNormal's point m[i][j]", "DeckCalculateNormal::V1", nullptr},
    {N::V2, "V2", L::mesh, T::vec3, kAll, false, "calculateNormal's point m[i][j+1]", "DeckCalculateNormal::V2", nullptr},
    {N::V3, "V3", L::mesh, T::vec3, kAll, false, "calculateNormal's point m[i+1][j]", "DeckCalculateNormal::V3", nullptr},
    // --- polygon ---------------------------------------------------------------------------------
    {N::polygon, "polygon", L::polygon, T::integer, kAll, false, "the polygon's index in the recording", "Recording::polygon(k)",
     [](const Site& s) { return integer(s.polygon_index); }},
    {N::source_polygon, "source_polygon", L::polygon, T::integer, kAll, false, "the scene's polygon it comes from (before the fan split)",
     "PolygonTrace::source_polygon", [](const Site& s) { return integer(s.polygon->source_polygon); }},
    {N::zero_area, "zero_area", L::polygon, T::flag, kAll, false, "collinear after snapping: nothing drawn", "PolygonTrace::zero_area",
     [](const Site& s) { return flag(s.polygon->zero_area); }},
    {N::clipped, "clipped", L::polygon, T::flag, kAll, false, "clipping changed the polygon", "PolygonTrace::clipped",
     [](const Site& s) { return flag(s.polygon->clipped); }},
    {N::culled, "culled", L::polygon, T::flag, kAll, false, "entirely outside the view volume", "PolygonTrace::culled",
     [](const Site& s) { return flag(s.polygon->culled); }},
    {N::nonconvex, "nonconvex", L::polygon, T::flag, kAll, false, "not convex on screen (scanline fill): drawn as a fan", "PolygonTrace::nonconvex",
     [](const Site& s) { return flag(s.polygon->nonconvex); }},
    {N::scanlines, "scanlines", L::polygon, T::integer, kAll, false, "how many scanlines the polygon has", "PolygonTrace::scanline_count",
     [](const Site& s) { return integer(s.polygon->scanline_count); }},
    {N::If, "If", L::polygon, T::rgba, kAll, false, "the polygon's flat colour", "PolygonTrace::flat_I",
     [](const Site& s) { return rgba(s.polygon->flat_I); }},
    // --- vertex k (x1, I2...) ----------------------------------------------------------------------
    {N::vertex_x, "x", L::vertex, T::scalar, kAll, false, "window x of vertex k", kVertex, [](const Site& s) { return scalar(s.vertex->x); }},
    {N::vertex_y, "y", L::vertex, T::scalar, kAll, false, "window y of vertex k", kVertex, [](const Site& s) { return scalar(s.vertex->y); }},
    {N::vertex_z, "z", L::vertex, T::scalar, kAll, false, "window depth z of vertex k", kVertex, [](const Site& s) { return scalar(s.vertex->z); }},
    {N::vertex_q, "q", L::vertex, T::scalar, kAll, false, "1/w of vertex k", kVertex, [](const Site& s) { return scalar(s.vertex->q); }},
    {N::vertex_I, "I", L::vertex, T::rgba, kNotPhong, false, "the colour at vertex k (the model under Gouraud; flat: the polygon's colour)", kVertex,
     [](const Site& s) { return rgba(s.vertex->I); }},
    {N::vertex_N, "N", L::vertex, T::vec3, kAll, false, "the eye-space normal at vertex k", kVertex, [](const Site& s) { return vec3(s.vertex->N); }},
    {N::vertex_P, "P", L::vertex, T::vec3, kAll, false, "the eye-space position of vertex k", kVertex, [](const Site& s) { return vec3(s.vertex->P); }},
    // --- scanline: points 4 (left) and 5 (right) ---------------------------------------------------
    {N::scanline, "scanline", L::scanline, T::integer, kAll, false, "the scanline's index in the recording", "Recording::scanline(k)",
     [](const Site& s) { return integer(s.scanline_index); }},
    {N::row, "row", L::scanline, T::integer, kAll, false, "the scanline's row (at row + 0.5)", "ScanlineTrace::y",
     [](const Site& s) { return integer(s.scanline->y); }},
    {N::y4, "y4", L::scanline, T::scalar, kAll, false, "y of point 4: the scanline's centre", "ScanlineTrace::y + 0.5",
     [](const Site& s) { return scalar(double(s.scanline->y) + 0.5); }},
    {N::y5, "y5", L::scanline, T::scalar, kAll, false, "y of point 5: the scanline's centre", "ScanlineTrace::y + 0.5",
     [](const Site& s) { return scalar(double(s.scanline->y) + 0.5); }},
    {N::x4, "x4", L::scanline, T::scalar, kAll, false, "x of point 4, where the scanline meets the left edge", "ScanlineTrace::p4.x",
     [](const Site& s) { return scalar(p4(s).x); }},
    {N::x5, "x5", L::scanline, T::scalar, kAll, false, "x of point 5, on the right edge", "ScanlineTrace::p5.x",
     [](const Site& s) { return scalar(p5(s).x); }},
    {N::top4, "top4", L::scanline, T::integer, kAll, false, "the label of point 4's edge's upper vertex (the deck's 1)", "ScanlineTrace::p4.top",
     [](const Site& s) { return integer(label(s, p4(s).top)); }},
    {N::bottom4, "bottom4", L::scanline, T::integer, kAll, false, "the label of point 4's edge's lower vertex (the deck's 2)",
     "ScanlineTrace::p4.bottom", [](const Site& s) { return integer(label(s, p4(s).bottom)); }},
    {N::s4_top, "s4_top", L::scanline, T::scalar, kAll, false, "the screen weight of the top vertex at 4: (y4 - y2)/(y1 - y2)",
     "ScanlineTrace::p4.s_top", [](const Site& s) { return scalar(p4(s).s_top); }},
    {N::s4_bottom, "s4_bottom", L::scanline, T::scalar, kAll, false, "the screen weight of the bottom vertex at 4: (y1 - y4)/(y1 - y2)",
     "ScanlineTrace::p4.s_bottom", [](const Site& s) { return scalar(p4(s).s_bottom); }},
    {N::w4_top, "w4_top", L::scanline, T::scalar, kAll, false, "the weight applied to the top vertex at 4 (perspective-corrected if so)",
     "ScanlineTrace::p4.w_top", [](const Site& s) { return scalar(p4(s).w_top); }},
    {N::w4_bottom, "w4_bottom", L::scanline, T::scalar, kAll, false, "the weight applied to the bottom vertex at 4",
     "ScanlineTrace::p4.w_bottom", [](const Site& s) { return scalar(p4(s).w_bottom); }},
    {N::top5, "top5", L::scanline, T::integer, kAll, false, "the label of point 5's edge's upper vertex", "ScanlineTrace::p5.top",
     [](const Site& s) { return integer(label(s, p5(s).top)); }},
    {N::bottom5, "bottom5", L::scanline, T::integer, kAll, false, "the label of point 5's edge's lower vertex", "ScanlineTrace::p5.bottom",
     [](const Site& s) { return integer(label(s, p5(s).bottom)); }},
    {N::s5_top, "s5_top", L::scanline, T::scalar, kAll, false, "the screen weight of the top vertex at 5", "ScanlineTrace::p5.s_top",
     [](const Site& s) { return scalar(p5(s).s_top); }},
    {N::s5_bottom, "s5_bottom", L::scanline, T::scalar, kAll, false, "the screen weight of the bottom vertex at 5",
     "ScanlineTrace::p5.s_bottom", [](const Site& s) { return scalar(p5(s).s_bottom); }},
    {N::w5_top, "w5_top", L::scanline, T::scalar, kAll, false, "the weight applied to the top vertex at 5", "ScanlineTrace::p5.w_top",
     [](const Site& s) { return scalar(p5(s).w_top); }},
    {N::w5_bottom, "w5_bottom", L::scanline, T::scalar, kAll, false, "the weight applied to the bottom vertex at 5",
     "ScanlineTrace::p5.w_bottom", [](const Site& s) { return scalar(p5(s).w_bottom); }},
    {N::x_begin, "x_begin", L::scanline, T::integer, kAll, false, "the first column drawn", "ScanlineTrace::x_begin",
     [](const Site& s) { return integer(s.scanline->x_begin); }},
    {N::x_end, "x_end", L::scanline, T::integer, kAll, false, "one past the last column drawn", "ScanlineTrace::x_end",
     [](const Site& s) { return integer(s.scanline->x_end); }},
    {N::z4, "z4", L::scanline, T::scalar, kAll, false, "window depth at point 4", "ScanlineTrace::p4.z", [](const Site& s) { return scalar(p4(s).z); }},
    {N::z5, "z5", L::scanline, T::scalar, kAll, false, "window depth at point 5", "ScanlineTrace::p5.z", [](const Site& s) { return scalar(p5(s).z); }},
    {N::q4, "q4", L::scanline, T::scalar, kAll, false, "1/w at point 4", "ScanlineTrace::p4.q", [](const Site& s) { return scalar(p4(s).q); }},
    {N::q5, "q5", L::scanline, T::scalar, kAll, false, "1/w at point 5", "ScanlineTrace::p5.q", [](const Site& s) { return scalar(p5(s).q); }},
    {N::I4, "I4", L::scanline, T::rgba, kNotPhong, false, "the intensity at point 4: I4 = w1 I1 + w2 I2", "ScanlineTrace::p4.I",
     [](const Site& s) { return rgba(p4(s).I); }},
    {N::I5, "I5", L::scanline, T::rgba, kNotPhong, false, "the intensity at point 5", "ScanlineTrace::p5.I",
     [](const Site& s) { return rgba(p5(s).I); }},
    {N::N4, "N4", L::scanline, T::vec3, kPhong, false, "the normal at point 4, interpolated, not renormalized", "ScanlineTrace::p4.N",
     [](const Site& s) { return vec3(p4(s).N); }},
    {N::N5, "N5", L::scanline, T::vec3, kPhong, false, "the normal at point 5", "ScanlineTrace::p5.N", [](const Site& s) { return vec3(p5(s).N); }},
    {N::P4, "P4", L::scanline, T::vec3, kPhong, false, "the eye-space position at point 4", "ScanlineTrace::p4.P",
     [](const Site& s) { return vec3(p4(s).P); }},
    {N::P5, "P5", L::scanline, T::vec3, kPhong, false, "the eye-space position at point 5", "ScanlineTrace::p5.P",
     [](const Site& s) { return vec3(p5(s).P); }},
    // --- pixel p ---------------------------------------------------------------------------------
    {N::x, "x", L::pixel, T::integer, kAll, false, "the pixel's column", "PixelTrace::sample.x", [](const Site& s) { return integer(sample(s).x); }},
    {N::y, "y", L::pixel, T::integer, kAll, false, "the pixel's row", "PixelTrace::sample.y", [](const Site& s) { return integer(sample(s).y); }},
    {N::xp, "xp", L::pixel, T::scalar, kAll, false, "x of the pixel's centre (x + 0.5)", "PixelTrace::xp", [](const Site& s) { return scalar(s.pixel->xp); }},
    {N::yp, "yp", L::pixel, T::scalar, kAll, false, "y of the pixel's centre", "PixelTrace::yp", [](const Site& s) { return scalar(s.pixel->yp); }},
    {N::t, "t", L::pixel, T::scalar, kAll, false, "the screen weight of point 5: (xp - x4)/(x5 - x4)", "PixelTrace::sample.t",
     [](const Site& s) { return scalar(sample(s).t); }},
    {N::w4, "w4", L::pixel, T::scalar, kAll, false, "the weight of point 4 in Ip = w4 I4 + w5 I5", "PixelTrace::sample.w4",
     [](const Site& s) { return scalar(sample(s).w4); }},
    {N::w5, "w5", L::pixel, T::scalar, kAll, false, "the weight of point 5", "PixelTrace::sample.w5", [](const Site& s) { return scalar(sample(s).w5); }},
    {N::Ip, "Ip", L::pixel, T::rgba, kNotPhong, false, "the intensity at p: Ip = w4 I4 + w5 I5 (flat: the polygon's colour)",
     "PixelTrace::sample.I", [](const Site& s) { return rgba(sample(s).I); }},
    {N::Np_raw, "Np_raw", L::pixel, T::vec3, kPhong, false, "the normal at p before renormalizing: w4 N4 + w5 N5", "PixelTrace::sample.N",
     [](const Site& s) { return vec3(sample(s).N); }},
    {N::Np, "Np", L::pixel, T::vec3, kPhong, false, "the normal at p, renormalized", "PixelTrace::Np", [](const Site& s) { return vec3(s.pixel->Np); }},
    {N::Pp, "Pp", L::pixel, T::vec3, kPhong, false, "the eye-space position at p", "PixelTrace::sample.P", [](const Site& s) { return vec3(sample(s).P); }},
    {N::color, "color", L::pixel, T::rgba, kAll, false, "the float colour before the 8-bit conversion", "PixelTrace::sample.color",
     [](const Site& s) { return rgba(sample(s).color); }},
    {N::rgba8, "rgba8", L::pixel, T::rgba8, kAll, false, "the 8-bit value written", "PixelTrace::sample.rgba",
     [](const Site& s) {
         const Rgba8& c = sample(s).rgba;
         return Value{T::rgba8, {double(c.r), double(c.g), double(c.b), double(c.a)}};
     }},
    {N::z, "z", L::pixel, T::scalar, kAll, false, "window depth at p", "PixelTrace::sample.z", [](const Site& s) { return scalar(sample(s).z); }},
    {N::depth24, "depth24", L::pixel, T::integer, kAll, false, "the 24-bit depth value compared with GL_LESS", "PixelTrace::sample.depth",
     [](const Site& s) { return integer(sample(s).depth); }},
    {N::depth_passed, "depth_passed", L::pixel, T::flag, kAll, false, "whether the depth test passed (false: computed, not written)",
     "PixelTrace::sample.depth_passed", [](const Site& s) { return flag(sample(s).depth_passed); }},
    // --- the illumination model at a site (@p, @flat, @1..@3) --------------------------------------
    {N::P, "P", L::lighting, T::vec3, kLit, false, "the eye-space point", "Illumination::P", [](const Site& s) { return vec3(s.lighting->P); }},
    {N::N, "N", L::lighting, T::vec3, kLit, false, "the normal as used", "Illumination::N", [](const Site& s) { return vec3(s.lighting->N); }},
    {N::V, "V", L::lighting, T::vec3, kLit, false, "the unit vector towards the viewer", "Illumination::V", [](const Site& s) { return vec3(s.lighting->V); }},
    {N::emission, "emission", L::lighting, T::rgb, kLit, false, "the emission term", "Illumination::emission",
     [](const Site& s) { return rgb(s.lighting->emission); }},
    {N::kaIa, "kaIa", L::lighting, T::rgb, kLit, false, "the global ambient term ka Ia", "Illumination::global_ambient",
     [](const Site& s) { return rgb(s.lighting->global_ambient); }},
    {N::Iraw, "Iraw", L::lighting, T::rgba, kLit, false, "the sum of the terms before clamping", "Illumination::unclamped",
     [](const Site& s) { return rgba(s.lighting->unclamped); }},
    {N::I, "I", L::lighting, T::rgba, kLit, false, "the model's result, clamped to [0, 1]", "Illumination::color",
     [](const Site& s) { return rgba(s.lighting->color); }},
    {N::L, "L", L::lighting, T::vec3, kLit, true, "the unit vector towards the light", "LightTerms::L", [](const Site& s) { return vec3(s.light->L); }},
    {N::H, "H", L::lighting, T::vec3, kLit, true, "the unit half vector", "LightTerms::H", [](const Site& s) { return vec3(s.light->H); }},
    {N::distance, "distance", L::lighting, T::scalar, kLit, true, "the distance to a positional light", "LightTerms::distance",
     [](const Site& s) { return scalar(s.light->distance); }},
    {N::N_dot_L, "N.L", L::lighting, T::scalar, kLit, true, "N.L", "LightTerms::N_dot_L", [](const Site& s) { return scalar(s.light->N_dot_L); }},
    {N::N_dot_H, "N.H", L::lighting, T::scalar, kLit, true, "N.H", "LightTerms::N_dot_H", [](const Site& s) { return scalar(s.light->N_dot_H); }},
    {N::f, "f", L::lighting, T::scalar, kLit, true, "1 when N.L > 0, else 0 (no highlight on the unlit side)", "LightTerms::f",
     [](const Site& s) { return scalar(s.light->f); }},
    {N::attenuation, "attenuation", L::lighting, T::scalar, kLit, true, "1/(k0 + k1 d + k2 d^2); 1 for a directional light",
     "LightTerms::attenuation", [](const Site& s) { return scalar(s.light->attenuation); }},
    {N::spot, "spot", L::lighting, T::scalar, kLit, true, "the spotlight factor", "LightTerms::spot", [](const Site& s) { return scalar(s.light->spot); }},
    {N::N_dot_H_ns, "N.H^ns", L::lighting, T::scalar, kLit, true, "(N.H)^ns as evaluated ((R.V)^ns under phong-reflection)",
     "LightTerms::specular_power", [](const Site& s) { return scalar(s.light->specular_power); }},
    {N::R, "R", L::lighting, T::vec3, kLit, true, "2 (N.L) N - L (lighting phong-reflection only)", "LightTerms::R",
     [](const Site& s) { return vec3(s.light->R); }},
    {N::R_dot_V, "R.V", L::lighting, T::scalar, kLit, true, "R.V (phong-reflection only)", "LightTerms::R_dot_V",
     [](const Site& s) { return scalar(s.light->R_dot_V); }},
    {N::R_dot_V_ns, "R.V^ns", L::lighting, T::scalar, kLit, true, "(R.V)^ns (phong-reflection only)", "LightTerms::specular_power",
     [](const Site& s) { return scalar(s.light->specular_power); }},
    {N::ambient, "ambient", L::lighting, T::rgb, kLit, true, "the light's ambient term", "LightTerms::ambient",
     [](const Site& s) { return rgb(s.light->ambient); }},
    {N::diffuse, "diffuse", L::lighting, T::rgb, kLit, true, "the light's diffuse term Il kd (N.L)", "LightTerms::diffuse",
     [](const Site& s) { return rgb(s.light->diffuse); }},
    {N::specular, "specular", L::lighting, T::rgb, kLit, true, "the light's specular term Il ks (N.H)^ns", "LightTerms::specular",
     [](const Site& s) { return rgb(s.light->specular); }},
};
static_assert(std::size(kTable) == std::size_t(Name::count), "one entry per Name");

constexpr bool in_order() {
    for (std::size_t i = 0; i < std::size(kTable); ++i)
        if (std::size_t(kTable[i].id) != i) return false;
    return true;
}
static_assert(in_order(), "the table is in Name's order");

constexpr FormerSpelling kFormer[] = {
    // Lesson placeholders before the table.
    {"depth", N::depth24, Former::lesson},
    {"att", N::attenuation, Former::lesson},
    {"dist", N::distance, Former::lesson},
    // Trace JSON keys before the table (app/README.md, "trace").
    {"P", N::Pp, Former::trace},  // a pixel's eye-space point
    {"y", N::row, Former::trace},  // a scanline's row
    {"y_centre", N::y4, Former::trace},
    {"edge4.top", N::top4, Former::trace},
    {"edge4.bottom", N::bottom4, Former::trace},
    {"edge4.s_top", N::s4_top, Former::trace},
    {"edge4.s_bottom", N::s4_bottom, Former::trace},
    {"edge4.w_top", N::w4_top, Former::trace},
    {"edge4.w_bottom", N::w4_bottom, Former::trace},
    {"edge5.top", N::top5, Former::trace},
    {"edge5.bottom", N::bottom5, Former::trace},
    {"edge5.s_top", N::s5_top, Former::trace},
    {"edge5.s_bottom", N::s5_bottom, Former::trace},
    {"edge5.w_top", N::w5_top, Former::trace},
    {"edge5.w_bottom", N::w5_bottom, Former::trace},
    {"1/w", N::vertex_q, Former::trace},
    {"(N.H)^ns", N::N_dot_H_ns, Former::trace},
    {"global_ambient", N::kaIa, Former::trace},
    {"unclamped", N::Iraw, Former::trace},
    {"color", N::I, Former::trace},  // inside a "lighting" object
};

constexpr const char* kStructure[] = {"lighting", "lights", "vertices", "flat", "label", "at", "vertex"};

// --- How each quantity is computed (the deck's formulas; lighting.cpp, raster_steps.hpp) --------
constexpr std::size_t kMaxInputs = 6;
struct Derivation {
    Name id;
    std::array<Name, kMaxInputs> from;  // padded with Name::count
};
constexpr Name X = N::count;  // no input
constexpr Derivation kDerivations[] = {
    // Point 4 on the edge 1-2: s4_top = (y4 - y2)/(y1 - y2), s4_bottom = (y1 - y4)/(y1 - y2); the
    // weights applied (perspective-corrected if so); I4 = w I1 + w I2, N4, P4, z4 and q4 alike.
    {N::x4, {N::vertex_x, N::vertex_y, N::y4, X, X, X}},
    {N::x5, {N::vertex_x, N::vertex_y, N::y5, X, X, X}},
    {N::s4_top, {N::vertex_y, N::y4, X, X, X, X}},
    {N::s4_bottom, {N::vertex_y, N::y4, X, X, X, X}},
    {N::s5_top, {N::vertex_y, N::y5, X, X, X, X}},
    {N::s5_bottom, {N::vertex_y, N::y5, X, X, X, X}},
    {N::w4_top, {N::s4_top, N::s4_bottom, N::vertex_q, X, X, X}},
    {N::w4_bottom, {N::s4_top, N::s4_bottom, N::vertex_q, X, X, X}},
    {N::w5_top, {N::s5_top, N::s5_bottom, N::vertex_q, X, X, X}},
    {N::w5_bottom, {N::s5_top, N::s5_bottom, N::vertex_q, X, X, X}},
    {N::I4, {N::vertex_I, N::w4_top, N::w4_bottom, X, X, X}},
    {N::I5, {N::vertex_I, N::w5_top, N::w5_bottom, X, X, X}},
    {N::N4, {N::vertex_N, N::w4_top, N::w4_bottom, X, X, X}},
    {N::N5, {N::vertex_N, N::w5_top, N::w5_bottom, X, X, X}},
    {N::P4, {N::vertex_P, N::w4_top, N::w4_bottom, X, X, X}},
    {N::P5, {N::vertex_P, N::w5_top, N::w5_bottom, X, X, X}},
    {N::z4, {N::vertex_z, N::s4_top, N::s4_bottom, X, X, X}},
    {N::z5, {N::vertex_z, N::s5_top, N::s5_bottom, X, X, X}},
    {N::q4, {N::vertex_q, N::s4_top, N::s4_bottom, X, X, X}},
    {N::q5, {N::vertex_q, N::s5_top, N::s5_bottom, X, X, X}},
    // The span: the first column whose centre is not left of x4, one past the last left of x5.
    {N::x_begin, {N::x4, X, X, X, X, X}},
    {N::x_end, {N::x5, X, X, X, X, X}},
    // Pixel p: t = (xp - x4)/(x5 - x4); w4 = (x5 - xp)/(x5 - x4), w5 = (xp - x4)/(x5 - x4) (with
    // 1/w corrected); Ip = w4 I4 + w5 I5; Np = normalize(w4 N4 + w5 N5).
    {N::t, {N::xp, N::x4, N::x5, X, X, X}},
    {N::w4, {N::xp, N::x4, N::x5, N::q4, N::q5, X}},
    {N::w5, {N::xp, N::x4, N::x5, N::q4, N::q5, X}},
    {N::Ip, {N::I4, N::I5, N::w4, N::w5, N::If, X}},
    {N::Np_raw, {N::N4, N::N5, N::w4, N::w5, X, X}},
    {N::Np, {N::Np_raw, X, X, X, X, X}},
    {N::Pp, {N::P4, N::P5, N::w4, N::w5, X, X}},
    {N::z, {N::z4, N::z5, N::t, X, X, X}},
    {N::depth24, {N::z, X, X, X, X, X}},
    {N::color, {N::Ip, N::I, X, X, X, X}},  // Gouraud and flat: Ip; Phong: the model at p
    {N::rgba8, {N::color, X, X, X, X, X}},
    // The illumination model: I = ke + ka Ia + sum_l att spot (ka Il + kd Il (N.L) + f ks Il (N.H)^ns).
    {N::N, {N::Np, N::vertex_N, X, X, X, X}},
    {N::V, {N::P, X, X, X, X, X}},
    {N::L, {N::P, N::Lpos, X, X, X, X}},
    {N::H, {N::L, N::V, X, X, X, X}},
    {N::distance, {N::P, N::Lpos, X, X, X, X}},
    {N::attenuation, {N::distance, X, X, X, X, X}},
    {N::N_dot_L, {N::N, N::L, X, X, X, X}},
    {N::N_dot_H, {N::N, N::H, X, X, X, X}},
    {N::f, {N::N_dot_L, X, X, X, X, X}},
    {N::N_dot_H_ns, {N::N_dot_H, N::ns, X, X, X, X}},
    {N::R, {N::N, N::L, N::N_dot_L, X, X, X}},
    {N::R_dot_V, {N::R, N::V, X, X, X, X}},
    {N::R_dot_V_ns, {N::R_dot_V, N::ns, X, X, X, X}},
    {N::kaIa, {N::ka, N::Ia, X, X, X, X}},
    {N::ambient, {N::ka, N::attenuation, N::spot, X, X, X}},
    {N::diffuse, {N::kd, N::Il, N::N_dot_L, N::attenuation, N::spot, X}},
    {N::specular, {N::ks, N::N_dot_H_ns, N::R_dot_V_ns, N::f, N::attenuation, N::spot}},
    {N::Iraw, {N::emission, N::kaIa, N::ambient, N::diffuse, N::specular, X}},
    {N::I, {N::Iraw, X, X, X, X, X}},
    // The model's result where it was evaluated: a vertex's I (Gouraud), the polygon's flat colour.
    {N::vertex_I, {N::I, X, X, X, X, X}},
    {N::If, {N::I, X, X, X, X, X}},
};

// Weights that sum to one: t is w5 before the 1/w correction (the same under glOrtho).
struct Complement {
    Name a, b;
};
constexpr Complement kComplements[] = {
    {N::w4, N::w5}, {N::w4, N::t}, {N::w5, N::t},
    {N::s4_top, N::s4_bottom}, {N::s5_top, N::s5_bottom}, {N::w4_top, N::w4_bottom}, {N::w5_top, N::w5_bottom},
};

const Derivation* derivation(Name id) {
    for (const Derivation& d : kDerivations)
        if (d.id == id) return &d;
    return nullptr;
}

// The site `to` has when computed from `from` at `site`; nullopt when that edge does not apply
// there (a vertex's I comes from the model at that vertex only).
std::optional<std::string> site_through(Name to, const Entry& from_entry, const std::string& site) {
    const Entry& to_entry = entry(to);
    const bool from_lit = from_entry.level == L::lighting;
    const bool to_lit = to_entry.level == L::lighting;
    const bool vertex_site = site.size() == 1 && site[0] >= '1' && site[0] <= '3';
    if (from_lit && to_lit) return site;
    if (from_lit) {  // the model's result leaves its site
        if (to == N::vertex_I) return vertex_site ? std::optional<std::string>(site) : std::nullopt;
        if (to == N::If) return site == "flat" ? std::optional<std::string>("") : std::nullopt;
        if (to == N::color) return site == "p" ? std::optional<std::string>("") : std::nullopt;
        return std::nullopt;
    }
    if (to_lit) {  // the pixel's or a vertex's normal into the model
        if (from_entry.id == N::Np) return std::string("p");
        if (from_entry.id == N::vertex_N) return site;
        return std::nullopt;
    }
    return std::string("");  // a vertex's value into points 4 and 5, and on to p: the focus's
}

}  // namespace

std::span<const Entry> entries() { return kTable; }
const Entry& entry(Name id) {
    assert(id != Name::count);
    return kTable[std::size_t(id)];
}
const char* name(Name id) { return entry(id).name; }

const Entry* find(std::string_view spelling, int* vertex_label) {
    for (const Entry& e : kTable)
        if (e.level != Level::vertex && spelling == e.name) return &e;
    if (spelling.size() >= 2) {
        const char digit = spelling.back();
        const std::string_view stem = spelling.substr(0, spelling.size() - 1);
        if (digit >= '1' && digit <= '3') {
            for (const Entry& e : kTable) {
                if (e.level == Level::vertex && stem == e.name) {
                    if (vertex_label != nullptr) *vertex_label = digit - '0';
                    return &e;
                }
            }
        }
    }
    return nullptr;
}

std::string vertex_label(int label) { return label == 0 ? std::string("c") : std::to_string(label); }

std::string vertex_name(Name stem, int label) {
    assert(entry(stem).level == Level::vertex);
    return name(stem) + vertex_label(label);
}

std::string typeset(Name id) {
    const std::string n = name(id);
    const std::size_t hat = n.find('^');
    if (hat == std::string::npos) return n;
    return "(" + n.substr(0, hat) + ")" + n.substr(hat);
}

std::span<const FormerSpelling> former_spellings() { return kFormer; }

const Entry* find_former_placeholder(std::string_view spelling) {
    for (const FormerSpelling& f : kFormer)
        if (f.where == Former::lesson && spelling == f.former) return &entry(f.now);
    return nullptr;
}

bool exists_for_form(Name id, LightingForm form) {
    const bool reflection = form == LightingForm::phong_reflection;
    if (id == N::R || id == N::R_dot_V || id == N::R_dot_V_ns) return reflection;
    if (id == N::N_dot_H_ns) return !reflection;
    return true;
}

std::span<const char* const> trace_structure_keys() { return kStructure; }

std::span<const Name> computed_from(Name id) {
    const Derivation* d = derivation(id);
    if (d == nullptr) return {};
    std::size_t n = 0;
    while (n < kMaxInputs && d->from[n] != X) ++n;
    return std::span<const Name>(d->from.data(), n);
}

std::vector<Name> complements(Name id) {
    std::vector<Name> out;
    for (const Complement& c : kComplements) {
        if (c.a == id) out.push_back(c.b);
        if (c.b == id) out.push_back(c.a);
    }
    return out;
}

std::vector<Placed> gives_away(Name answer, const std::string& site) {
    const bool vertex_answer = entry(answer).level == L::vertex;
    const bool lit_answer = entry(answer).level == L::lighting;
    auto own_site = [&](Name n) { return (entry(n).level == L::lighting || (vertex_answer && entry(n).level == L::vertex)) ? site : std::string(); };
    std::vector<Placed> out{{answer, lit_answer || vertex_answer ? site : std::string()}};
    for (const Name c : complements(answer)) out.push_back({c, own_site(c)});
    // Follow the table forward until nothing new is found (it is small: a few passes).
    for (bool grew = true; grew;) {
        grew = false;
        for (const Derivation& d : kDerivations) {
            for (const Name in : computed_from(d.id)) {
                for (std::size_t k = 0; k < out.size(); ++k) {
                    if (out[k].name != in) continue;
                    const std::optional<std::string> at = site_through(d.id, entry(in), out[k].site);
                    if (!at) continue;
                    const Placed found{d.id, *at};
                    if (std::find(out.begin(), out.end(), found) != out.end()) continue;
                    out.push_back(found);
                    grew = true;
                }
            }
        }
    }
    return out;
}

}  // namespace shadestep::vocabulary
