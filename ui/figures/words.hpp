// The figures' own words in Brazilian Portuguese and English (the deck's terms in Portuguese: scanline,
// intensidade, observador, Bandas de Mach). No widget label or hint of the window is among them
// (tests/figures checks it against ui/strings).
#pragma once

#include "shadestep/lesson.hpp"

#include <string>
#include <vector>

namespace shadestep::fig {

enum class W {
    method_flat, method_gouraud, method_phong, method_color, opengl,
    form_fixed, form_deck, form_deck_clamped, form_phong_reflection, viewer_infinite, viewer_local,
    axis_column, axis_along_line, axis_intensity, axis_derivative, legend_perceived,
    profile_row_title, profile_line_title, perceived_caption, edges_note,
    compare_diff_title, compare_scale, compare_equal, compare_stats, compare_no_reference, compare_same_size,
    compare_differs_by, vectors_at_p, vectors_at_vertex, vectors_at_flat, vectors_projection, vectors_terms,
    term_ambient, term_diffuse, term_specular, term_sum, vectors_unlit, stage_flat_at_vertex, stage_flat_at_centroid,
    stage_flat_caption, stage_model, stage_whole_image, wireframe_caption, wireframe_too_many,
    ramp_title, staircase_title, ramp_caption, staircase_caption, signal, normalized, no_pixel_lit,
    pixel_label, scanline_label, polygon_label, grey_note, phong_procedure, color_caption,
    vectors_terms_reflection, term_specular_reflection, derivative_method, compare_no_fixed_phong, compare_no_reflection,
    map_title, map_weight_w4, map_clamp, map_difference, map_channel, map_channel_mean, map_per_pixel, map_w4_note,
    map_clamp_note, map_difference_note, map_range, map_covered, map_saturated, map_background,
    form_fixed_per_pixel, form_deck_vertices, form_deck_once, opengl_flat, opengl_smooth, opengl_shader, opengl_shader_clamped,
    opengl_vertex_color, pixel_centre, compare_and, compare_summary, compare_summary_one, compare_summary_gl, axis_luminance, axis_per_pixel,
    count
};

const char* word(Language lang, W id);
// A word that counts something ("{} polígonos"), in the form for n: the singular for n = 1 in both
// languages ("1 polígono", "1 polygon"; pt and en both say "0 polígonos", "0 polygons"). A word
// that counts nothing has one form.
const char* word(Language lang, W id, long long n);
// Whether `id` has a singular form (the tests check every counting word in both forms).
bool counts(W id);
std::vector<std::string> all_words(Language lang);

}  // namespace shadestep::fig
