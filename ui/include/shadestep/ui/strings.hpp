// The visualizer's own labels in Brazilian Portuguese and English: one table of {id, pt, en}
// (ui/src/strings.cpp), read with tr(lang, Text::...). The language is ViewState::lang (key E),
// passed down to the panels through their data structs; there is no global language.
//
// Conventions of the table (tests/ui/test_strings.cpp checks them):
//  - a widget or window whose label changes with the language ends both texts with the same
//    "###stable_id", so ImGui's ID (open headers, scroll, keyboard focus) survives a switch;
//  - printf conversions (%d, %s, %zu, ...) and "{}" placeholders (subst) are the same, in the
//    same order, in both languages;
//  - the deck's terms in Portuguese (scanline, intensidade, normal média do vértice, modelo de
//    iluminação, Bandas de Mach, observador) and its symbols untranslated (I4, I5, Ip, N4, N5,
//    Np, N_V, ka, kd, ks, ns). Numbers are formatted by the callers, the same in both languages.
#pragma once

#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

namespace shadestep::ui {

enum class Text {
    // Toolbar (TransportBar).
    tip_first_step, button_previous_polygon, tip_previous_polygon, button_previous_line, tip_previous_line,
    button_previous_pixel, tip_previous_pixel, button_play, button_pause, tip_play_pause, button_next_pixel,
    tip_next_pixel, button_next_line, tip_next_line, button_next_polygon, tip_next_polygon, tip_last_step,
    timeline_format, tip_speed, unit_items, tab_step, tab_compare, tab_mach, button_desk_mode,
    button_presentation, button_keys,
    // Render progress (RenderStatus).
    stage_reading_scene, stage_recording, stage_image, stage_reference,
    // Windows.
    window_controls, window_stage, window_inspector, window_compare, window_mach, window_keys, window_lesson,
    // Scene controls.
    control_method, method_items, control_model, model_items, light_position_world, light_position_eye,
    control_directional, heading_material, heading_viewer, viewer_infinite, viewer_local, control_flat_at,
    flat_at_items, heading_gaussian, control_cells, cells_format, control_normals, scene_error,
    no_recording_stepping_off, scene_summary, scene_summary_one,
    // Methods and step units.
    method_flat, method_gouraud, method_phong, method_color, unit_pixel, unit_scanline, unit_polygon,
    // Stage and its header.
    stage_polygon, stage_whole_mesh, stage_grid, stage_overlays, stage_fit, stage_px_per_cell, no_recording,
    rendering_lower, rendering,
    // Status messages.
    message_state_saved, message_keyboard_controls,
    // Inspector.
    no_recording_yet, pick_outside_image, pick_outside_polygons, recording_empty, inspector_step,
    header_points_4_5, gouraud_vertices_only, depth_line, depth_passed, depth_failed, scanline_line,
    explain_vertex, flat_once, vertex_from_model, vertex_from_clipping, deck_normal_comparison, normal_angle,
    object_space_note, vertex_normal_given, normals_given, normal_eye_space,
    header_history, history_polygon, history_drawn, history_image, history_depth_failed, history_left_of,
    history_right_of, history_above_top, history_below_bottom, history_on_left, history_on_bottom, history_on_right,
    history_on_top, history_owner, history_clipped, history_culled, history_zero_area, history_none, history_covering, history_after_answer,
    // Formulas (subst placeholders "{}").
    f_point_on_edge, f_perspective_weights, f_flat_interpolates_nothing, f_the_centroid, f_vertex_n,
    f_flat_pixel, f_weights_applied, f_x5_equals_x4, f_perspective_as_gl, f_renormalized, f_before, f_after,
    f_illumination_heading, f_opengl_adds, f_light_n, f_no_highlight, f_attenuation, f_term, f_emission,
    f_global_ambient, f_light_ambient, f_light_diffuse, f_light_specular, f_sum, f_clamped, f_colour_heading,
    f_vertex_normal_heading, f_sum_is, f_deck_face_heading, f_deck_vertex_heading, f_last_row_or_column,
    f_normal_kept, f_sent_with_glnormal, f_polygon_heading, f_zero_area, f_culled, f_clipped, f_vertex_line,
    f_flat_one_evaluation,
    // Compare.
    compare_reference, compare_reference_for, compare_not_available, compare_none, compare_diff_title,
    compare_no_renderer, compare_pixel, compare_pinned, compare_click_to_pin, column_image, column_luminance, compare_hover_hint,
    compare_size_mismatch, compare_summary,
    // Mach bands.
    mach_synthetic, mach_ramp, mach_staircase, mach_steps, mach_intensity, mach_perceived_model,
    mach_follow_scanline, mach_row, mach_channel_items, mach_model_and_range, mach_edges, mach_perceived,
    mach_centre_sigma, mach_surround_sigma, mach_columns, mach_from, mach_to, mach_whole_row, mach_around_p,
    mach_along_row, mach_along_line, mach_line_text, mach_row_text, mach_plot_line, mach_plot_row,
    mach_derivative_line, mach_derivative_row,
    // Lesson panel.
    lesson_draws_nothing, lesson_does_not_load, lesson_none_open, lesson_previous_lesson, lesson_previous_step,
    lesson_next_step, lesson_next_lesson, lesson_step_counter, lesson_rendering_step, lesson_questions,
    lesson_answer, lesson_unfilled, lesson_controls_differ, lesson_back_to_step,
    // Key help (the action column; the key names are the keys' own).
    key_pixel, key_scanline, key_clickers, key_polygon, key_first_last, key_play, key_speed, key_tabs, key_grid,
    key_overlays, key_stage_mode, key_zoom, key_presentation, key_text_size, key_panels, key_lesson_step,
    key_lesson, key_language, key_lesson_panel, key_save, key_fullscreen, key_screenshot, key_quit, key_scroll, key_keyboard, key_mouse,
    // The exercise in the lesson panel.
    ex_heading, ex_solved, ex_seed, ex_seed_new, ex_answer, ex_check, ex_hint, ex_no_more_hints, ex_tolerance,
    ex_exact, ex_progress, ex_not_ready,
    // The window in a classroom and at a desk.
    badge_widgets, message_screenshot_saved, scanline_covers_none, vertex_phong, header_vertex_model_unused,
    lesson_left_step, mach_perceived_range, compare_diff_scale, key_answers,
    // Every status line in the UI's language (the error after it is the
    // reader's or writer's own, naming file and place).
    message_state_not_saved, message_screenshot_not_saved, message_fonts_fallback,
    // A large scene's image is shown before its recording is complete.
    recording_pending, recording_pending_stage,
    // The Mach legend and X (the exercise's answer field).
    mach_perceived_dashed, key_answer_field, message_no_exercise, message_exercise_not_ready, message_exercise_answered, ex_keys,
    // Key table: the rows of the keys that had none (Esc, ?).
    key_escape, key_help_table, key_vertex,
    // The toolbar's timeline while the recording fills (it said
    // "trace: step 1 of 0") and when there is none.
    timeline_recording, timeline_empty,
    // Ask before tell: the answer hidden until it is solved or revealed.
    ex_reveal, ex_revealed, ex_hidden_note, message_revealed, ex_progress_revealed, ex_click_pixel,
    // The lesson text's page keys, clicker mode, the stage while it re-renders.
    key_lesson_page, key_clicker_steps, key_blank, key_next_polygon_only, key_slower_only, keys_clicker_mode,
    stage_rerendering,
    // The remembered settings, the start-up error's window.
    message_settings_not_read, error_window_title, error_window_ok,
    // Tooltips of the words a student may not know.
    tip_seed, tip_exact, tip_flat_at,
    // The page (app/web): its address, its buttons, the text mirrored outside the canvas (page_mirror.hpp).
    link_bad_lesson, link_bad_step, link_bad_lang, link_bad_tab, link_bad_pixel, link_pixel_outside, link_no_lesson,
    page_button_open, page_button_copy_link, page_button_png, page_link_copied, page_downloaded, page_canvas_name,
    mirror_progress, mirror_progress_scene, mirror_pixel, mirror_no_pixel, mirror_rendering,
    // The Maps tab (maps_panel.hpp).
    tab_maps, window_maps, maps_quantity, maps_channel, maps_first, maps_second, maps_computing, maps_after_answer, maps_hover,
    maps_no_polygon, maps_hover_hint, maps_error,
    // A scene of one's own opened during a lesson (the lesson is set aside); a file opened.
    lesson_detached, lesson_back_to_lesson, message_opened,
    count
};

struct TextEntry {
    Text id;
    const char* pt;
    const char* en;
};

// The text of `id` in `lang` (never null, never empty).
const char* tr(Language lang, Text id);
// The whole table, in enum order (tests).
std::span<const TextEntry> text_table();

// `pattern` with each "{}" replaced by the next argument, in order (missing ones: "{}").
std::string subst(std::string_view pattern, std::initializer_list<std::string_view> args);
// printf into a string (for the table's printf texts).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// A method as the UI names it: "constante (flat)" / "flat", "Gouraud", "Phong", "cor (posição)".
const char* method_label(Method method, Language lang);

}  // namespace shadestep::ui
