#include "shadestep/ui/strings.hpp"

#include <array>
#include <cstdarg>
#include <cstdio>

namespace shadestep::ui {

namespace {

using T = Text;

// {id, pt-BR, en}. The Portuguese follows the deck's wording (ICMC-USP SCC0250): "scanline",
// "intensidade", "modelo de iluminação", "normal média do vértice", "Bandas de Mach",
// "intensidade constante (flat)", "observador", "centro de massa".
constexpr std::array<TextEntry, std::size_t(Text::count)> kTable = {{
    // Toolbar.
    {T::tip_first_step, "primeiro evento do traço (Home)", "first event of the recording (Home)"},
    {T::button_previous_polygon, "<polígono###prev_poly", "<poly###prev_poly"},
    {T::tip_previous_polygon, "polígono anterior (B)", "previous polygon (B)"},
    {T::button_previous_line, "<linha###prev_line", "<line###prev_line"},
    {T::tip_previous_line, "scanline anterior (Down, PageUp)", "previous scanline (Down, PageUp)"},
    {T::button_previous_pixel, "<evento###prev_px", "<event###prev_px"},
    {T::tip_previous_pixel, "evento anterior do traço (Left): pixel, scanline ou polígono, na ordem da gravação", "previous event of the recording (Left): pixel, scanline or polygon, in the recording's order"},
    {T::button_play, "Reproduzir###play", "Play###play"},
    {T::button_pause, "Pausar###play", "Pause###play"},
    {T::tip_play_pause, "reproduzir / pausar (Space)", "play / pause (Space)"},
    {T::button_next_pixel, "evento>###next_px", "event>###next_px"},
    {T::tip_next_pixel, "próximo evento do traço (Right): polígono, sua 1ª scanline, os pixels dela, a scanline seguinte...", "next event of the recording (Right): polygon, its first scanline, its pixels, the next scanline..."},
    {T::button_next_line, "linha>###next_line", "line>###next_line"},
    {T::tip_next_line, "próxima scanline (Up, PageDown)", "next scanline (Up, PageDown)"},
    {T::button_next_polygon, "polígono>###next_poly", "poly>###next_poly"},
    {T::tip_next_polygon, "próximo polígono (N)", "next polygon (N)"},
    {T::tip_last_step, "último evento do traço (End)", "last event of the recording (End)"},
    {T::timeline_format, "traço: evento %%d de %zu", "trace: event %%d of %zu"},
    {T::tip_speed, "velocidade de reprodução, na unidade à direita (. mais rápido, , mais lento)",
     "playback speed, in the unit at the right (. faster, , slower)"},
    {T::unit_items, "pixels\0scanlines\0polígonos\0", "pixels\0scanlines\0polygons\0"},
    {T::tab_step, "1 Passo###tab_step", "1 Step###tab_step"},
    {T::tab_compare, "2 Comparação###tab_compare", "2 Compare###tab_compare"},
    {T::tab_mach, "3 Bandas de Mach###tab_mach", "3 Mach bands###tab_mach"},
    {T::button_desk_mode, "Modo mesa (P)###presentation", "Desk mode (P)###presentation"},
    {T::button_presentation, "Apresentação (P)###presentation", "Presentation (P)###presentation"},
    {T::button_keys, "Teclas (?)###keys", "Keys (?)###keys"},
    // Render progress.
    {T::stage_reading_scene, "lendo a cena", "reading the scene"},
    {T::stage_recording, "gravando %s", "recording %s"},
    {T::stage_image, "imagem %s", "%s image"},
    {T::stage_reference, "referência OpenGL", "OpenGL reference"},
    // Windows.
    {T::window_controls, "Controles da cena###Scene controls", "Scene controls###Scene controls"},
    {T::window_stage, "Rasterização###Stage", "Stage###Stage"},
    {T::window_inspector, "Inspetor###Inspector", "Inspector###Inspector"},
    {T::window_compare, "Comparação###Compare", "Compare###Compare"},
    {T::window_mach, "Bandas de Mach###Mach bands", "Mach bands###Mach bands"},
    {T::window_keys, "Teclas###Keys", "Keys###Keys"},
    {T::window_lesson, "Lição###Lesson", "Lesson###Lesson"},
    // Scene controls.
    {T::control_method, "método###method", "method###method"},
    {T::method_items, "constante (flat)\0Gouraud\0Phong\0cor (posição)\0", "flat\0Gouraud\0Phong\0colour (position)\0"},
    {T::control_model, "modelo###model", "model###model"},
    {T::model_items, "função fixa do OpenGL\0shader GLSL da aula\0shader da aula, limitado\0Phong original, V·R (sem OpenGL)\0",
     "OpenGL fixed function\0deck GLSL shader\0deck shader, clamped\0Phong's original V·R (no OpenGL)\0"},
    {T::light_position_world, "Posição da luz 0 (mundo)", "Light 0 position (world)"},
    {T::light_position_eye, "Posição da luz 0 (olho)", "Light 0 position (eye)"},
    {T::control_directional, "direcional (w = 0)###directional", "directional (w = 0)###directional"},
    {T::heading_material, "Material", "Material"},
    {T::heading_viewer, "Observador", "Viewer"},
    {T::viewer_infinite, "no infinito###infinite", "infinite###infinite"},
    {T::viewer_local, "local###local", "local###local"},
    {T::control_flat_at, "flat em###flat_at", "flat at###flat_at"},
    {T::flat_at_items, "último vértice (GL)\0primeiro vértice\0centro de massa\0", "last vertex (GL)\0first vertex\0centroid\0"},
    {T::heading_gaussian, "Malha gaussiana (a aula: 40 e 400)", "Gaussian mesh (the deck: 40 and 400)"},
    {T::control_cells, "células###cells", "cells###cells"},
    {T::cells_format, "%d por lado", "%d per side"},
    {T::control_normals, "normais###normals", "normals###normals"},
    {T::scene_error, "Erro na cena: %s", "Scene error: %s"},
    {T::no_recording_stepping_off, "Sem gravação (passo a passo desligado): %s", "No recording (stepping off): %s"},
    {T::scene_summary, "%zu polígonos, %dx%d pixels", "%zu polygons, %dx%d pixels"},
    {T::scene_summary_one, "%zu polígono, %dx%d pixels", "%zu polygon, %dx%d pixels"},
    // Methods and step units.
    {T::method_flat, "constante (flat)", "flat"},
    {T::method_gouraud, "Gouraud", "Gouraud"},
    {T::method_phong, "Phong", "Phong"},
    {T::method_color, "cor (posição)", "colour"},
    {T::unit_pixel, "pixel", "pixel"},
    {T::unit_scanline, "scanline", "scanline"},
    {T::unit_polygon, "polígono", "polygon"},
    // Stage.
    {T::stage_polygon, "Polígono###mode_polygon", "Polygon###mode_polygon"},
    {T::stage_whole_mesh, "Malha inteira###mode_mesh", "Whole mesh###mode_mesh"},
    {T::stage_grid, "Grade###grid", "Grid###grid"},
    {T::stage_overlays, "Anotações###overlays", "Overlays###overlays"},
    {T::stage_fit, "Ajustar###fit", "Fit###fit"},
    {T::stage_px_per_cell, "%.3g px/célula", "%.3g px/cell"},
    {T::no_recording, "Sem gravação: %s", "No recording: %s"},
    {T::rendering_lower, "desenhando...", "rendering..."},
    {T::rendering, "Desenhando...", "Rendering..."},
    // Status messages.
    {T::message_state_saved, "estado salvo em %s", "state saved to %s"},
    {T::message_keyboard_controls, "teclado nos widgets: setas, Space, Esc; Tab volta ao passo a passo",
     "keyboard on the widgets: arrows, Space, Esc; Tab returns to stepping"},
    // Inspector.
    {T::no_recording_yet, "Ainda sem gravação.", "No recording yet."},
    {T::pick_outside_image, "O pixel (%d, %d) está fora da imagem de %d x %d: nada a explicar.",
     "Pixel (%d, %d) is outside the %d x %d image: nothing to explain."},
    {T::pick_outside_polygons,
     "O pixel (%d, %d) está fora de todos os polígonos: nenhum evento do traço o escreve.\n"
     "Ele mantém a cor de fundo %d %d %d; o evento atual não muda.",
     "Pixel (%d, %d) is outside every polygon: no event of the recording writes it.\n"
     "It keeps the clear colour %d %d %d; the current event is unchanged."},
    {T::recording_empty, "A gravação está vazia: nenhum polígono da malha alcança um pixel da viewport.",
     "The recording is empty: no polygon of the mesh reaches a pixel of the viewport."},
    {T::inspector_step, "Traço: evento %zu de %zu  (%s)  método %s", "Trace: event %zu of %zu  (%s)  method %s"},
    {T::header_points_4_5, "Pontos 4 e 5 desta scanline###points_4_5", "Points 4 and 5 of this scanline###points_4_5"},
    {T::gouraud_vertices_only, "Gouraud: o modelo só roda nos vértices\n(volte ao polígono, N/B, para vê-lo).",
     "Gouraud: the model ran at the vertices only\n(step back to the polygon, N/B, to see it)."},
    {T::depth_line, "profundidade z = %s  (24 bits %s)\n%s", "depth z = %s  (24-bit %s)\n%s"},
    {T::depth_passed, "passou no GL_LESS: escrito", "passed GL_LESS: written"},
    {T::depth_failed, "falhou no GL_LESS: não escrito", "failed GL_LESS: not written"},
    {T::scanline_line, "Scanline y = %d (passa por y = %s), cobre x = %s .. %s", "Scanline y = %d (through y = %s), covers x = %s .. %s"},
    {T::explain_vertex, "Explicar o vértice:", "Explain vertex:"},
    {T::flat_once, "Flat: o modelo é calculado uma única vez para o polígono", "Flat: the model evaluated once for the polygon"},
    {T::vertex_from_model, "Vértice %s: I%s pelo modelo de iluminação", "Vertex %s: I%s from the model"},
    {T::vertex_from_clipping, "Vértice criado pelo recorte (clipping): seus atributos são interpolados, não iluminados.",
     "Vertex made by clipping: its attributes are interpolated, not lit."},
    {T::deck_normal_comparison, "Para comparar, a normal média do vértice da aula no mesmo ponto:",
     "For comparison, the deck's averaged normal at the same point:"},
    {T::normal_angle, "ângulo entre a normal enviada e N_V: %s graus", "angle between the normal sent and N_V: %s degrees"},
    {T::object_space_note, "(espaço do objeto; a matriz de normais dá então N = %s no espaço do olho)",
     "(object space; the normal matrix then gives N = %s in eye space)"},
    {T::vertex_normal_given, "Normal do vértice: normais \"%s\", dadas por vértice (não a normal média N_V da aula)",
     "Vertex normal: \"%s\" normals, given per vertex (not the deck's average N_V)"},
    {T::normals_given, "dadas", "given"},
    {T::normal_eye_space, "N (espaço do olho) = %s", "N (eye space) = %s"},
    {T::header_history, "Histórico do pixel (%zu polígonos)###history", "Pixel history (%zu polygons)###history"},
    {T::history_polygon, "polígono %u", "polygon %u"},
    {T::history_drawn, "%s: desenhado, z = %.4f (24 bits %u < %u)", "%s: drawn, z = %.4f (24-bit %u < %u)"},
    {T::history_image, "  é a cor da imagem", "  is the image's colour"},
    {T::history_depth_failed, "%s: falhou no GL_LESS, 24 bits %u >= %u no buffer",
     "%s: failed GL_LESS, 24-bit %u >= %u in the buffer"},
    {T::history_left_of, "%s: não cobre, centro %.3f px à esquerda da aresta esquerda %s",
     "%s: not covered, centre %.3f px left of its left edge %s"},
    {T::history_right_of, "%s: não cobre, centro %.3f px à direita da aresta direita %s",
     "%s: not covered, centre %.3f px right of its right edge %s"},
    {T::history_above_top, "%s: não cobre, centro %.3f px acima do topo %s", "%s: not covered, centre %.3f px above its top %s"},
    {T::history_below_bottom, "%s: não cobre, centro %.3f px abaixo da base %s",
     "%s: not covered, centre %.3f px below its bottom %s"},
    {T::history_on_left, "  centro sobre a aresta esquerda %s: desenha (regra top-left)",
     "  centre on its left edge %s: drawn (top-left rule)"},
    {T::history_on_bottom, "  centro sobre a base %s: desenha (regra top-left)", "  centre on its bottom %s: drawn (top-left rule)"},
    {T::history_on_right, "%s: não cobre, centro sobre a aresta direita %s (regra top-left: fora)",
     "%s: not covered, centre on its right edge %s (top-left rule: out)"},
    {T::history_on_top, "%s: não cobre, centro sobre o topo %s (regra top-left: fora)",
     "%s: not covered, centre on its top %s (top-left rule: out)"},
    {T::history_owner, "  dono do pixel: %s", "  the pixel's owner: %s"},
    {T::history_clipped, "%s: recortado (%s), a parte sobre o pixel foi cortada", "%s: clipped (%s), its part over the pixel cut away"},
    {T::history_culled, "%s: descartado, fora do volume de visão (%s)", "%s: culled, outside the view volume (%s)"},
    {T::history_zero_area, "%s: área zero, nada desenhado", "%s: zero area, nothing drawn"},
    {T::history_none, "Nenhum polígono alcança este pixel: fica a cor de fundo.", "No polygon reaches this pixel: it keeps the clear colour."},
    {T::history_covering, "%zu polígono(s) cobrem o centro (%.1f, %.1f)", "%zu polygon(s) cover the centre (%.1f, %.1f)"},
    {T::history_after_answer, "Responda primeiro ao exercício da lição: o histórico do pixel aparece depois da sua resposta.",
     "Answer the lesson's exercise first: the pixel's history appears after your answer."},
    // Formulas.
    {T::f_point_on_edge, "Ponto {} na aresta {}-{}", "Point {} on edge {}-{}"},
    {T::f_perspective_weights, "com correção de perspectiva (como o OpenGL): pesos aplicados {} e {}",
     "perspective-correct (as OpenGL): weights applied {} and {}"},
    {T::f_flat_interpolates_nothing, "o flat shading não interpola nada: todo pixel recebe a única cor do polígono",
     "flat shading interpolates nothing: every pixel takes the polygon's one colour"},
    {T::f_the_centroid, "o centro de massa", "the centroid"},
    {T::f_vertex_n, "o vértice {}", "vertex {}"},
    {T::f_flat_pixel, "Ip = I (flat: o modelo calculado uma única vez, em {})", "Ip = I (flat: the model evaluated once, at {})"},
    {T::f_weights_applied, "pesos aplicados {} e {}{}", "weights applied {} and {}{}"},
    {T::f_x5_equals_x4, " (x5 = x4: os valores do ponto 4)", " (x5 = x4: point 4's values)"},
    {T::f_perspective_as_gl, " (com correção de perspectiva, como o OpenGL)", " (perspective-correct, as OpenGL)"},
    {T::f_renormalized, "renormalizada: Np = Np / |Np|,  |Np| = {}", "renormalized: Np = Np / |Np|,  |Np| = {}"},
    {T::f_before, "   antes  {}", "   before {}"},
    {T::f_after, "   depois {}", "   after  {}"},
    {T::f_illumination_heading, "Modelo de iluminação no ponto", "Illumination model at the point"},
    {T::f_opengl_adds, "(o OpenGL soma a emissão e o termo ambiente de cada luz)", "(OpenGL adds the emission and each light's ambient term)"},
    {T::f_light_n, "luz {}: ", "light {}: "},
    {T::f_no_highlight, "   (N.L <= 0: sem reflexão especular)", "   (N.L <= 0: no highlight)"},
    {T::f_attenuation, "   atenuação = {}   spot = {}", "   attenuation = {}   spot = {}"},
    {T::f_term, "termo", "term"},
    {T::f_emission, "emissão", "emission"},
    {T::f_global_ambient, "ka Ia (ambiente global)", "ka Ia (global ambient)"},
    {T::f_light_ambient, "luz {} ambiente", "light {} ambient"},
    {T::f_light_diffuse, "luz {} kd (N.L) Il", "light {} kd (N.L) Il"},
    {T::f_light_specular, "luz {} ks (N.H)^ns Il", "light {} ks (N.H)^ns Il"},
    {T::f_sum, "soma", "sum"},
    {T::f_clamped, "limitada a [0, 1]", "clamped to [0, 1]"},
    {T::f_colour_heading, "Cor: float exato -> valor de 8 bits escrito", "Colour: exact float -> 8-bit value written"},
    {T::f_vertex_normal_heading, "Normal média do vértice N_V na posição {} ({} faces a compartilham)",
     "Vertex normal N_V at position {} ({} faces share it)"},
    {T::f_sum_is, "soma = {}   |soma| = {}", "sum = {}   |sum| = {}"},
    {T::f_deck_face_heading, "deck-face (o primeiro programa da aula): glNormal3f({}.n) uma vez por célula, vértice {}",
     "deck-face (the deck's first program): glNormal3f({}.n) once for the cell, vertex {}"},
    {T::f_deck_vertex_heading, "deck-vertex (o segundo programa da aula): glNormal3f({}.n) por vértice",
     "deck-vertex (the deck's second program): glNormal3f({}.n) per vertex"},
    {T::f_last_row_or_column, "{} está na última linha ou coluna: a aula não calcula a normal ali, então nenhum",
     "{} is on the last row or column: the deck computes no normal there, so no"},
    {T::f_normal_kept, "glNormal3f é enviado e o GL mantém a normal corrente (a do vértice anterior)",
     "glNormal3f is sent and GL keeps its current normal (the previous vertex's)"},
    {T::f_sent_with_glnormal, "enviada com glNormal3f (espaço do objeto): {}", "sent with glNormal3f (object space): {}"},
    {T::f_polygon_heading, "Polígono {} (face {} da malha, antes da divisão em triângulos), {} vértices", "Polygon {} (mesh face {}, before the split into triangles), {} vertices"},
    {T::f_zero_area, ", área nula: nada desenhado", ", zero area: nothing drawn"},
    {T::f_culled, ", descartado (culling)", ", culled"},
    {T::f_clipped, ", recortado (clipping)", ", clipped"},
    {T::f_vertex_line, "vértice {}:  x = {}  y = {}", "vertex {}:  x = {}  y = {}"},
    {T::f_flat_one_evaluation, "flat: uma única avaliação, em {}, I = {}", "flat: one evaluation at {}, I = {}"},
    // Compare.
    {T::compare_reference, "Referência OpenGL###reference", "OpenGL reference###reference"},
    {T::compare_reference_for, "%s para %s", "%s for %s"},
    {T::compare_not_available, "indisponível (%s)", "not available (%s)"},
    {T::compare_none, "nenhuma", "none"},
    {T::compare_diff_title, "|%s - OpenGL| (preto = igual)", "|%s - OpenGL| (black = equal)"},
    {T::compare_no_renderer, "este programa não tem o renderizador de referência do OpenGL", "this app has no OpenGL reference renderer"},
    {T::compare_pixel, "Pixel (%d, %d)%s", "Pixel (%d, %d)%s"},
    {T::compare_pinned, "  (fixado: clique para soltar)", "  (pinned: click to release)"},
    {T::compare_click_to_pin, "  (clique para fixar)", "  (click to pin)"},
    {T::column_image, "imagem###image", "image###image"},
    {T::column_luminance, "luminância###luminance", "luminance###luminance"},
    {T::compare_hover_hint, "Passe o mouse sobre um pixel de qualquer imagem: ele é destacado em todas e seus valores aparecem aqui.",
     "Hover a pixel in any image: it is outlined in all of them and its values listed here."},
    {T::compare_size_mismatch, "a imagem do OpenGL tem %dx%d, a do núcleo %dx%d: sem diferença",
     "OpenGL's image is %dx%d, the core's %dx%d: no diff"},
    {T::compare_summary,
     "%zu px: %zu comparados, %.4f%% iguais, máx. %d/255, média %.5f, %zu divergências de cobertura (%.4f%% de %zu cobertos)",
     "%zu px: %zu compared, %.4f%% equal, max %d/255, mean %.5f, %zu coverage mismatches (%.4f%% of %zu covered)"},
    // Mach bands.
    {T::mach_synthetic, "Bandas sintéticas (a aula: faixas claras e escuras onde o gradiente muda)",
     "Synthetic bands (the deck: bright and dark bands where the gradient changes)"},
    {T::mach_ramp, "rampa###ramp", "ramp###ramp"},
    {T::mach_staircase, "escada###staircase", "staircase###staircase"},
    {T::mach_steps, "degraus###steps", "steps###steps"},
    {T::mach_intensity, "intensidade", "intensity"},
    {T::mach_perceived_model, "percebida (inibição lateral)", "perceived (lateral inhibition)"},
    {T::mach_follow_scanline, "seguir a scanline atual###follow", "follow the current scanline###follow"},
    {T::mach_row, "linha y###row", "row y###row"},
    {T::mach_channel_items, "luminância\0R\0G\0B\0", "luminance\0R\0G\0B\0"},
    {T::mach_model_and_range, "Modelo e intervalo###model_range", "Model and range###model_range"},
    {T::mach_edges, "arestas###edges", "edges###edges"},
    {T::mach_perceived, "percebida###perceived", "perceived###perceived"},
    {T::mach_centre_sigma, "sigma do centro###centre_sigma", "centre sigma###centre_sigma"},
    {T::mach_surround_sigma, "sigma do entorno###surround_sigma", "surround sigma###surround_sigma"},
    {T::mach_columns, "colunas###columns", "columns###columns"},
    {T::mach_from, "de %d", "from %d"},
    {T::mach_to, "até %d", "to %d"},
    {T::mach_whole_row, "linha inteira###whole_row", "whole row###whole_row"},
    {T::mach_around_p, "em torno de p###around_p", "around p###around_p"},
    {T::mach_along_row, "ao longo da linha###along_row", "along the row###along_row"},
    {T::mach_along_line, "ao longo de um segmento###along_line", "along a line###along_line"},
    {T::mach_line_text,
     "Segmento de a (%.1f, %.1f) a b (%.1f, %.1f), %.1f px. Arraste sobre a imagem para traçar outro; marcas cinza: onde muda o "
     "polígono que cobre o segmento.",
     "Line a (%.1f, %.1f) to b (%.1f, %.1f), %.1f px. Drag on the picture to draw another; grey marks: where the covering polygon "
     "changes along it."},
    {T::mach_row_text,
     "Linha y = %d. As quebras de inclinação nas arestas dos polígonos (marcas cinza: onde muda o polígono que cobre a linha, "
     "segundo a gravação) viram faixas claras ou escuras no olho (inibição lateral). Arraste sobre a imagem para escolher uma linha.",
     "Row y = %d. Slope breaks at polygon edges (grey marks: where the covering polygon changes, from the recording) become bright "
     "or dark bands in the eye (lateral inhibition). Drag on the picture to pick a row."},
    {T::mach_plot_line, "Intensidade ao longo do segmento a -> b (contínua) e brilho percebido (tracejado)",
     "Intensity along the line a -> b (solid) and perceived brightness (dashed)"},
    {T::mach_plot_row, "Intensidade ao longo da linha (contínua) e brilho percebido (tracejado)",
     "Intensity along the row (solid) and perceived brightness (dashed)"},
    {T::mach_derivative_line, "Primeira derivada d[i] = I[i+1] - I[i] ao longo do segmento",
     "First derivative d[i] = I[i+1] - I[i] along the line"},
    {T::mach_derivative_row, "Primeira derivada d[x] = I[x+1] - I[x]", "First derivative d[x] = I[x+1] - I[x]"},
    // Lesson panel.
    {T::lesson_draws_nothing, "o polígono, a scanline ou o pixel deste passo não desenha nada na gravação",
     "this step's polygon, scanline or pixel draws nothing in the recording"},
    {T::lesson_does_not_load, "  (não carrega)", "  (does not load)"},
    {T::lesson_none_open, "Nenhuma lição aberta.", "No lesson is open."},
    {T::lesson_previous_lesson, "<< Lição###previous_lesson", "<< Lesson###previous_lesson"},
    {T::lesson_previous_step, "< Passo###previous_step", "< Step###previous_step"},
    {T::lesson_next_step, "Passo >###next_step", "Step >###next_step"},
    {T::lesson_next_lesson, "Lição >>###next_lesson", "Lesson >>###next_lesson"},
    {T::lesson_step_counter, "Passo %zu de %zu", "Step %zu of %zu"},
    {T::lesson_rendering_step, "Desenhando o passo...", "Rendering the step..."},
    {T::lesson_questions, "Perguntas:", "Questions:"},
    {T::lesson_answer, "Resposta", "Answer"},
    {T::lesson_unfilled, "Alguns números não puderam ser preenchidos com os ajustes atuais:",
     "Some numbers could not be filled in for the current settings:"},
    {T::lesson_controls_differ, "Os controles diferem dos ajustes deste passo; os números seguem os controles.",
     "The controls differ from this step's settings; the numbers follow the controls."},
    {T::lesson_back_to_step, "Voltar aos ajustes do passo###back_to_step", "Back to the step's settings###back_to_step"},
    // Key help.
    {T::key_pixel, "evento seguinte / anterior do traço, na ordem: polígono, sua 1ª scanline, os pixels dela, a scanline seguinte, ..., o polígono seguinte", "next / previous event of the recording, in order: polygon, its first scanline, its pixels, the next scanline, ..., the next polygon"},
    {T::key_scanline, "scanline seguinte / anterior (de um pixel: a scanline antes da dele)", "next / previous scanline (from a pixel: the scanline before its own)"},
    {T::key_clickers, "scanline seguinte / anterior (passadores de slides)", "next / previous scanline (presentation clickers)"},
    {T::key_polygon, "polígono seguinte / anterior (de dentro de um: o polígono antes dele)", "next / previous polygon (from inside one: the polygon before it)"},
    {T::key_first_last, "primeiro / último evento do traço", "first / last event of the recording"},
    {T::key_play, "reproduzir / pausar", "play / pause"},
    {T::key_speed, "reproduzir mais rápido / mais devagar", "play faster / slower"},
    {T::key_tabs, "Passo, Comparação, Mach, Mapas", "Step, Compare, Mach, Maps"},
    {T::key_grid, "grade liga / desliga", "grid on / off"},
    {T::key_overlays, "anotações liga / desliga (contorno, 1 2 3, scanline, 4 5, p)", "overlays on / off (outline, 1 2 3, scanline, 4 5, p)"},
    {T::key_stage_mode, "rasterização: polígono / malha inteira", "stage: polygon view / whole mesh"},
    {T::key_zoom, "zoom da rasterização", "zoom the stage"},
    {T::key_presentation, "modo de apresentação (tema claro, 2x)", "presentation mode (light theme, 2x)"},
    {T::key_text_size, "texto maior / menor", "larger / smaller text"},
    {T::key_panels, "mostrar / ocultar controles, inspetor, barra de ferramentas", "show / hide controls, inspector, toolbar"},
    {T::key_lesson_step, "lição: passo seguinte / anterior", "lesson: next / previous step"},
    {T::key_lesson, "lição seguinte / anterior", "next / previous lesson"},
    {T::key_language, "idioma: português (pt-BR) / English", "language: português (pt-BR) / English"},
    {T::key_lesson_panel, "mostrar / ocultar o painel da lição", "show / hide the lesson panel"},
    {T::key_save, "salvar o arquivo de estado (com a lição, o passo e o idioma)", "save the state file (with the lesson, step and language)"},
    {T::key_fullscreen, "tela cheia", "fullscreen"},
    {T::key_screenshot, "salvar uma captura da janela em PNG (a linha de status diz onde)",
     "save a screenshot of the window as a PNG (the status line says where)"},
    {T::key_quit, "sair", "quit"},
    {T::key_scroll, "rolar o inspetor (Passo), os valores (Comparação), os gráficos (Bandas de Mach) para baixo / cima",
     "scroll the inspector (Step), the values (Compare), the plots (Mach bands) down / up"},
    {T::key_keyboard,
     "teclado nos widgets dos painéis (setas movem e alteram, Space ativa); Tab ou Esc: de volta ao passo a passo",
     "keyboard on the panels' widgets (arrows move and change, Space activates); Tab or Esc: back to stepping"},
    {T::key_mouse, "a roda dá zoom, arrastar move, clicar num pixel vai ao seu evento do traço",
     "wheel zooms, drag pans, click a pixel to jump to its event of the recording"},
    // The exercise in the lesson panel.
    {T::ex_heading, "Exercício", "Exercise"},
    {T::ex_solved, "resolvido", "solved"},
    {T::ex_seed, "Semente", "Seed"},
    {T::ex_seed_new, "Outra semente", "Another seed"},
    {T::ex_answer, "Resposta", "Answer"},
    {T::ex_check, "Conferir", "Check"},
    {T::ex_hint, "Dica", "Hint"},
    {T::ex_no_more_hints, "sem mais dicas", "no more hints"},
    {T::ex_tolerance, "tolerância ±%s", "tolerance ±%s"},
    {T::ex_exact, "valor exato", "exact value"},
    {T::ex_progress, "%zu de %zu exercícios desta lição resolvidos", "%zu of %zu exercises of this lesson solved"},
    {T::ex_not_ready, "O exercício espera a renderização do passo.", "The exercise waits for the step's render."},
    // The window in a classroom and at a desk.
    {T::badge_widgets, "TECLADO NOS WIDGETS  (Tab ou Esc: voltar ao passo a passo)", "KEYBOARD ON THE WIDGETS  (Tab or Esc: back to stepping)"},
    {T::message_screenshot_saved, "captura salva em %s", "screenshot saved to %s"},
    {T::scanline_covers_none, "Scanline y = %d (passa por y = %s): não cobre nenhum pixel", "Scanline y = %d (through y = %s): covers no pixel"},
    {T::vertex_phong, "Vértice %s: o Phong leva N%s = %s até os pixels e calcula o modelo em cada pixel",
     "Vertex %s: Phong carries N%s = %s to the pixels and evaluates the model at each pixel"},
    {T::header_vertex_model_unused, "I%s pelo modelo (o que o Gouraud usaria; o Phong não o usa)###vertex_model_unused",
     "I%s by the model (what Gouraud would use; Phong does not)###vertex_model_unused"},
    {T::lesson_left_step, "Fora do passo (evento %zu, não %zu): Enter volta", "Off the lesson step (event %zu, not %zu): Enter returns"},
    {T::mach_perceived_range,
     "Tracejado: o brilho percebido P = C + k (C - S) do modelo de inibição lateral (C e S: a intensidade borrada pelo centro e "
     "pelo entorno). Não é uma intensidade de tela, e sua faixa de valores não é a da tela: P pode passar de 1 ou ficar abaixo de 0 "
     "(o eixo se alarga para contê-lo). Só a distância até a curva contínua tem sentido: acima dela, aquele trecho parece mais claro "
     "do que é; abaixo, mais escuro. Seus picos nas quebras de inclinação são as Bandas de Mach.",
     "Dashed: the perceived brightness P = C + k (C - S) of the lateral-inhibition model (C and S: the intensity blurred by the "
     "centre and by the surround). It is not a screen intensity, and its range is not the screen's: P may go above 1 or below 0 "
     "(the axis widens to hold it). Only its distance from the solid curve means something: above it, that stretch looks brighter "
     "than it is; below it, darker. Its peaks at the slope breaks are the Mach bands."},
    {T::compare_diff_scale, "Escala do mapa de diferenças: maior diferença por canal, em níveis de 255 (preto = idêntico ao OpenGL)",
     "Difference map scale: largest difference per channel, in levels of 255 (black = identical to OpenGL)"},
    {T::key_answers, "lição: mostrar / ocultar as respostas das perguntas", "lesson: show / hide the questions' answers"},
    // Status lines.
    {T::message_state_not_saved, "estado não salvo: %s", "state not saved: %s"},
    {T::message_screenshot_not_saved, "captura não salva: %s", "screenshot not saved: %s"},
    {T::message_fonts_fallback, "fontes: %s", "fonts: %s"},
    // The image first, the recording after.
    {T::recording_pending, "Gravando o traço... A imagem já é a destes controles; os eventos e os números aparecem quando a gravação terminar.",
     "Recording... The image is already these controls' one; the events and their numbers appear once the recording is complete."},
    {T::recording_pending_stage, "gravando... (imagem da renderização rápida)", "recording... (the fast path's image)"},
    // The Mach legend and X (the exercise's answer field).
    {T::mach_perceived_dashed, "percebida", "perceived"},
    {T::key_answer_field, "exercício: X digita a resposta (Return confere; Esc ou Tab volta); R mostra a resposta",
     "exercise: X types the answer (Return checks; Esc or Tab back); R shows the answer"},
    {T::message_no_exercise, "este passo da lição não tem exercício", "this lesson step has no exercise"},
    {T::message_exercise_not_ready, "o exercício deste passo sai com a imagem do passo, ainda em cálculo: R de novo em seguida",
     "this step's exercise comes with the step's image, still being made: R again in a moment"},
    {T::message_exercise_answered, "o exercício deste passo já foi respondido: a resposta está à vista",
     "this step's exercise is answered already: the answer is in view"},
    {T::ex_keys, "X: digitar a resposta; Return confere; Esc: voltar ao passo a passo", "X: type the answer; Return checks; Esc: back to stepping"},
    // Key table: the rows of the keys that had none (Esc, ?).
    {T::key_escape, "fechar a tabela de teclas; o teclado de volta ao passo a passo",
     "close the key table; the keyboard back to stepping"},
    {T::key_help_table, "esta tabela de teclas", "this key table"},
    {T::key_vertex, "vértice: setas 0,1 px (Shift 1 px) / ao centro / desfazer",
     "vertex: arrows 0.1 px (Shift 1 px) / to the centre / undo"},
    // The toolbar's timeline while the recording fills.
    {T::timeline_recording, "traço: gravando os eventos...", "trace: recording the events..."},
    {T::timeline_empty, "traço: nenhum evento", "trace: no events"},
    // Ask before tell.
    {T::ex_reveal, "Ver (R)", "Show (R)"},
    {T::ex_revealed, "resposta vista", "answer shown"},
    {T::ex_hidden_note, "Enquanto o exercício está aberto, o valor pedido aparece como ? no texto, no inspetor e na tela.",
     "While the exercise is open, the value it asks for shows as ? in the text, the inspector and the stage."},
    {T::message_revealed, "resposta mostrada: %s", "answer shown: %s"},
    {T::ex_progress_revealed, "%zu de %zu exercícios desta lição resolvidos, %zu com a resposta vista",
     "%zu of %zu exercises of this lesson solved, %zu with the answer shown"},
    {T::ex_click_pixel, "Clique no pixel na tela (ou escreva x, y).", "Click the pixel on the stage (or type x, y)."},
    // The lesson text's page keys, clicker mode, the stage while it re-renders.
    {T::key_lesson_page, "rolar o texto da lição uma página para baixo / cima", "scroll the lesson text a page down / up"},
    {T::key_clicker_steps, "modo passador: lição, passo seguinte / anterior", "clicker mode: lesson, next / previous step"},
    {T::key_blank, "modo passador: tela preta (qualquer tecla volta)", "clicker mode: blank the screen (any key returns)"},
    {T::key_next_polygon_only, "polígono seguinte (B: tela preta no modo passador)", "next polygon (B blanks the screen in clicker mode)"},
    {T::key_slower_only, "reproduzir mais devagar", "play slower"},
    {T::keys_clicker_mode, "Modo passador de slides (PageDown / PageUp: passos da lição; B ou .: tela preta)###clicker",
     "Clicker mode (PageDown / PageUp: lesson steps; B or .: blank screen)###clicker"},
    {T::stage_rerendering, "desenhando a nova imagem...", "drawing the new image..."},
    // The remembered settings, the start-up error's window.
    {T::message_settings_not_read, "configurações não lidas (usando as padrão): %s", "settings not read (using the defaults): %s"},
    {T::error_window_title, "shadestep: erro", "shadestep: error"},
    {T::error_window_ok, "OK", "OK"},
    // What a student may not know a word for (the tooltips of the seed, the exact value, "flat at").
    {T::tip_seed, "Semente: escolhe a variante do exercício (os números da cena mudam com ela); a mesma semente dá sempre a mesma pergunta",
     "Seed: picks the exercise's variant (the scene's numbers change with it); the same seed always gives the same question"},
    {T::tip_exact, "valor exato: a resposta deve ser igual à do núcleo, sem tolerância (um nível de 0 a 255, por exemplo)",
     "exact value: the answer must equal the core's, with no tolerance (a level from 0 to 255, for example)"},
    {T::tip_flat_at, "flat em: de qual vértice o sombreamento constante tira a cor do polígono. O OpenGL usa o último vértice (o 'provoking vertex' de glShadeModel(GL_FLAT)); o primeiro e o centro de massa são para comparar",
     "flat at: which vertex flat shading takes the polygon's colour from. OpenGL uses the last vertex (glShadeModel(GL_FLAT)'s provoking vertex); the first and the centroid are there to compare"},
    {T::link_bad_lesson, "endereço: não há lição \"%s\"; aberta a lição %s", "address: no lesson \"%s\"; opened lesson %s"},
    {T::link_bad_step, "endereço: passo \"%s\" fora de 1 a %zu; aberto o passo %zu", "address: step \"%s\" is not 1 to %zu; opened step %zu"},
    {T::link_bad_lang, "endereço: idioma \"%s\" desconhecido (pt ou en)", "address: unknown language \"%s\" (pt or en)"},
    {T::link_bad_tab, "endereço: aba \"%s\" desconhecida (step, compare, mach ou maps); aberta a aba Passo",
     "address: unknown tab \"%s\" (step, compare, mach or maps); opened the Step tab"},
    {T::link_bad_pixel, "endereço: pixel \"%s\" não é x,y (dois inteiros)", "address: pixel \"%s\" is not x,y (two integers)"},
    {T::link_pixel_outside, "endereço: pixel (%d, %d) fora da imagem de %dx%d; selecionado (%d, %d)",
     "address: pixel (%d, %d) is outside the %dx%d image; selected (%d, %d)"},
    {T::link_no_lesson, "endereço: nenhuma lição carrega", "address: no lesson loads"},
    {T::page_button_open, "Abrir (Ctrl+O)", "Open (Ctrl+O)"},
    {T::page_button_copy_link, "Copiar link", "Copy link"},
    {T::page_button_png, "PNG (F12)", "PNG (F12)"},
    {T::page_link_copied, "link copiado: %s", "link copied: %s"},
    {T::page_downloaded, "baixado: %s", "downloaded: %s"},
    {T::page_canvas_name, "shadestep: a lição no palco, o inspetor e os controles (desenhados; o texto está abaixo). "
                          "Shift+Tab: os botões da página",
     "shadestep: the lesson on the stage, the inspector and the controls (drawn; the text is below). "
     "Shift+Tab: the page's buttons"},
    {T::mirror_progress, "Lição %zu de %zu (%s), passo %zu de %zu", "Lesson %zu of %zu (%s), step %zu of %zu"},
    {T::mirror_progress_scene, "Cena %s, sem lição", "Scene %s, no lesson"},
    {T::mirror_pixel, "Pixel p (%d, %d), evento %zu de %zu do traço, %s:", "Pixel p (%d, %d), recording event %zu of %zu, %s:"},
    {T::mirror_no_pixel, "Evento %zu de %zu do traço (%s): nenhum pixel", "Recording event %zu of %zu (%s): no pixel"},
    {T::mirror_rendering, "Desenhando o passo...", "Rendering the step..."},
    // The Maps tab.
    {T::tab_maps, "4 Mapas###tab_maps", "4 Maps###tab_maps"},
    {T::window_maps, "Mapas###Maps", "Maps###Maps"},
    {T::maps_quantity, "Quantidade###maps_quantity", "Quantity###maps_quantity"},
    {T::maps_channel, "Canal###maps_channel", "Channel###maps_channel"},
    {T::maps_first, "−###maps_a", "−###maps_a"},
    {T::maps_second, "(cor escrita)###maps_b", "(colour written)###maps_b"},
    {T::maps_computing, "calculando o mapa...", "computing the map..."},
    {T::maps_after_answer, "Responda primeiro ao exercício da lição: o mapa responde à pergunta e aparece depois da sua resposta.",
     "Answer the lesson's exercise first: the map answers its question and appears after your answer."},
    {T::maps_hover, "Pixel (%d, %d): %s", "Pixel (%d, %d): %s"},
    {T::maps_no_polygon, "nenhum polígono o cobre", "no polygon covers it"},
    {T::maps_hover_hint, "Passe o mouse sobre o mapa para ler o valor de um pixel.", "Hover over the map to read a pixel's value."},
    {T::maps_error, "Sem mapa: %s", "No map: %s"},
    {T::lesson_detached, "Você abriu a sua cena %s: a lição ficou de lado, e o que se vê agora é a sua cena (não o texto deste passo).",
     "You opened your scene %s: the lesson is set aside, and what you see now is your scene (not this step's text)."},
    {T::lesson_back_to_lesson, "Voltar ao passo %zu da lição###back_to_lesson", "Back to step %zu of the lesson###back_to_lesson"},
    {T::message_opened, "aberto: %s", "opened: %s"},
}};

constexpr bool in_enum_order() {
    for (std::size_t i = 0; i < kTable.size(); ++i) {
        if (kTable[i].id != Text(i) || kTable[i].pt == nullptr || kTable[i].en == nullptr) return false;
    }
    return true;
}
static_assert(in_enum_order(), "the UI string table must list every Text id once, in enum order");

}  // namespace

const char* tr(Language lang, Text id) {
    const std::size_t i = std::size_t(id);
    if (i >= kTable.size()) return "?";
    return lang == Language::pt ? kTable[i].pt : kTable[i].en;
}

std::span<const TextEntry> text_table() { return kTable; }

std::string subst(std::string_view pattern, std::initializer_list<std::string_view> args) {
    std::string out;
    out.reserve(pattern.size() + 32);
    auto arg = args.begin();
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] == '{' && i + 1 < pattern.size() && pattern[i + 1] == '}' && arg != args.end()) {
            out += *arg++;
            ++i;
        } else {
            out += pattern[i];
        }
    }
    return out;
}

std::string format(const char* fmt, ...) {
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0) return {};
    if (std::size_t(n) < sizeof buf) return std::string(buf, std::size_t(n));
    std::string big(std::size_t(n) + 1, '\0');
    va_start(ap, fmt);
    std::vsnprintf(big.data(), big.size(), fmt, ap);
    va_end(ap);
    big.resize(std::size_t(n));
    return big;
}

const char* method_label(Method m, Language lang) {
    switch (m) {
        case Method::flat: return tr(lang, Text::method_flat);
        case Method::gouraud: return tr(lang, Text::method_gouraud);
        case Method::phong: return tr(lang, Text::method_phong);
        case Method::color: return tr(lang, Text::method_color);
    }
    return "?";
}

}  // namespace shadestep::ui
