#include "figures/words.hpp"

#include <array>

namespace shadestep::fig {

namespace {

struct Entry {
    W id;
    const char* pt;
    const char* en;
    const char* pt_one = nullptr;  // the singular, for a word that counts (n = 1)
    const char* en_one = nullptr;
};

constexpr std::array<Entry, std::size_t(W::count)> kWords = {{
    {W::method_flat, "flat", "flat"},
    {W::method_gouraud, "Gouraud", "Gouraud"},
    {W::method_phong, "Phong", "Phong"},
    {W::method_color, "cor (posição)", "colour (position)"},
    {W::opengl, "OpenGL", "OpenGL"},
    {W::form_fixed, "função fixa do OpenGL", "OpenGL fixed function"},
    {W::form_deck, "shader GLSL da aula", "the lecture's GLSL shader"},
    {W::form_deck_clamped, "shader da aula, pow(max(N·H, 0), ns)", "the lecture's shader, pow(max(N·H, 0), ns)"},
    {W::form_phong_reflection, "o especular original de Phong, (R·V)^ns", "Phong's original specular, (R·V)^ns"},
    {W::viewer_infinite, "observador infinito", "infinite viewer"},
    {W::viewer_local, "observador local", "local viewer"},
    {W::axis_column, "coluna x (pixels)", "column x (pixels)"},
    {W::axis_along_line, "distância ao longo da linha (pixels)", "distance along the line (pixels)"},
    {W::axis_intensity, "intensidade", "intensity"},
    {W::axis_derivative, "dI/dx", "dI/dx"},
    {W::legend_perceived, "brilho percebido", "perceived brightness"},
    {W::profile_row_title, "Intensidade ao longo da linha y = {}", "Intensity along row y = {}"},
    {W::profile_line_title, "Intensidade de ({}, {}) a ({}, {})", "Intensity from ({}, {}) to ({}, {})"},
    {W::perceived_caption,
     "Brilho percebido: um modelo de inibição lateral, P = C + k (C − S) (C, S: o sinal borrado pelo centro e pela vizinhança). "
     "Não é uma intensidade da imagem: onde a inclinação muda, o olho vê uma faixa mais clara ou mais escura que o sinal, "
     "as bandas de Mach.",
     "Perceived brightness: a lateral-inhibition model, P = C + k (C − S) (C, S: the signal blurred by the centre and the "
     "surround). Not an intensity of the image: where the slope changes the eye sees a band brighter or darker than the "
     "signal, the Mach bands."},
    {W::edges_note, "linhas verticais: arestas entre polígonos", "vertical lines: edges between polygons"},
    {W::compare_diff_title, "|{} − OpenGL|, ampliada", "|{} − OpenGL|, amplified"},
    {W::compare_scale, "diferença por canal (1/255)", "channel difference (1/255)"},
    {W::compare_equal, "igual", "equal"},
    {W::compare_stats, "{} contra {}: {} pixels comparados, {} % iguais; erro máximo {}/255, médio {}/255",
     "{} against {}: {} pixels compared, {} % equal; largest error {}/255, mean {}/255",
     "{} contra {}: {} pixel comparado, {} % igual; erro máximo {}/255, médio {}/255",
     "{} against {}: {} pixel compared, {} % equal; largest error {}/255, mean {}/255"},
    {W::compare_no_reference, "sem imagem do OpenGL para {}", "no OpenGL image for {}"},
    {W::compare_same_size, "as imagens têm tamanhos diferentes", "the images differ in size"},
    {W::compare_differs_by, "desenhado só por um", "drawn by one only"},
    {W::vectors_at_p, "no pixel p = ({}, {})", "at pixel p = ({}, {})"},
    {W::vectors_at_vertex, "no vértice {}", "at vertex {}"},
    {W::vectors_at_flat, "no ponto da avaliação única (flat)", "at the single evaluation point (flat)"},
    {W::vectors_projection, "desenho no plano de N e L; os números são os vetores em 3D (espaço do olho)",
     "drawn in the plane of N and L; the numbers are the 3-D vectors (eye space)"},
    {W::vectors_terms, "I = k_[a]·I_[a] + I_[l] [k_[d] (N·L) + k_[s] (N·H)^ns]", "I = k_[a]·I_[a] + I_[l] [k_[d] (N·L) + k_[s] (N·H)^ns]"},
    {W::term_ambient, "ambiente k_[a]·I_[a]", "ambient k_[a]·I_[a]"},
    {W::term_diffuse, "difusa I_[l]·k_[d]·(N·L)", "diffuse I_[l]·k_[d]·(N·L)"},
    {W::term_specular, "especular I_[l]·k_[s]·(N·H)^ns", "specular I_[l]·k_[s]·(N·H)^ns"},
    {W::term_sum, "soma I", "sum I"},
    {W::vectors_unlit, "N·L ≤ 0: a luz não chega; sem brilho especular", "N·L ≤ 0: the light does not reach; no highlight"},
    {W::stage_flat_at_vertex, "avaliado no vértice {}", "evaluated at vertex {}"},
    {W::stage_flat_at_centroid, "avaliado no centro de massa", "evaluated at the centre of mass"},
    {W::stage_flat_caption, "flat: uma avaliação do modelo para todo o polígono", "flat: one evaluation of the model for the whole polygon"},
    {W::stage_model, "I = k_[a]·I_[a] + I_[l] [k_[d] (N·L) + k_[s] (N·H)^ns]", "I = k_[a]·I_[a] + I_[l] [k_[d] (N·L) + k_[s] (N·H)^ns]"},
    {W::stage_whole_image, "a imagem inteira", "the whole image"},
    {W::wireframe_caption, "(a) wireframe: as arestas dos {} polígonos", "(a) wireframe: the edges of the {} polygons",
     "(a) wireframe: as arestas de {} polígono", "(a) wireframe: the edges of {} polygon"},
    {W::wireframe_too_many, "{} polígonos: arestas demais para desenhar; a imagem no lugar",
     "{} polygons: too many edges to draw; the image instead", "{} polígono: arestas demais para desenhar; a imagem no lugar",
     "{} polygon: too many edges to draw; the image instead"},
    {W::ramp_title, "Bandas de Mach: rampa", "Mach bands: a ramp"},
    {W::staircase_title, "Bandas de Mach: escada de {} degraus", "Mach bands: a staircase of {} steps",
     "Bandas de Mach: escada de {} degrau", "Mach bands: a staircase of {} step"},
    {W::ramp_caption,
     "Patamar escuro, rampa linear, patamar claro. A intensidade só muda de inclinação nos dois joelhos, e ali o olho vê uma "
     "faixa escura e uma faixa clara que não estão na imagem.",
     "A dark plateau, a linear ramp, a bright plateau. The intensity only changes slope at the two knees, and there the eye "
     "sees a dark band and a bright band that are not in the image."},
    {W::staircase_caption,
     "Cada degrau tem intensidade constante, mas parece mais claro junto ao degrau mais escuro e mais escuro junto ao mais "
     "claro: as bandas de Mach.",
     "Each step has a constant intensity, yet looks brighter next to the darker step and darker next to the brighter one: "
     "the Mach bands."},
    {W::signal, "intensidade na imagem", "intensity in the image"},
    {W::normalized, "normalizado", "normalized"},
    {W::no_pixel_lit, "o modelo não é avaliado neste pixel", "the model is not evaluated at this pixel"},
    {W::pixel_label, "pixel ({}, {})", "pixel ({}, {})"},
    {W::scanline_label, "scanline y = {}", "scanline y = {}"},
    {W::polygon_label, "polígono {}", "polygon {}"},
    {W::grey_note, "luz e material cinza: R = G = B, um número por cor", "grey light and material: R = G = B, one number per colour"},
    {W::phong_procedure, "Phong: N4, N5 nas arestas, N'p = w4·N4 + w5·N5, Np = N'p/|N'p| e o modelo em cada pixel",
     "Phong: N4, N5 on the edges, N'p = w4·N4 + w5·N5, Np = N'p/|N'p|, and the model at every pixel"},
    {W::color_caption, "a cor de cada vértice é a sua posição, interpolada como o I de Gouraud",
     "each vertex's colour is its position, interpolated as Gouraud's I"},
    {W::vectors_terms_reflection, "I = k_[a]·I_[a] + I_[l] [k_[d] (N·L) + k_[s] (R·V)^ns]", "I = k_[a]·I_[a] + I_[l] [k_[d] (N·L) + k_[s] (R·V)^ns]"},
    {W::term_specular_reflection, "especular I_[l]·k_[s]·(R·V)^ns", "specular I_[l]·k_[s]·(R·V)^ns"},
    {W::derivative_method,
     "Primeira derivada dI/dx = I(x+1) − I(x), das intensidades em ponto flutuante, antes do "
     "arredondamento para 8 bits (escala própria; os saltos na silhueta ficam fora)",
     "First derivative dI/dx = I(x+1) − I(x), of the floating-point intensities, before rounding to "
     "8 bits (its own scale; jumps at the silhouette left out)"},
    {W::compare_no_fixed_phong, "sem imagem do OpenGL: a função fixa do OpenGL não tem {} (só GL_FLAT e GL_SMOOTH)",
     "no OpenGL image: OpenGL's fixed function has no {} (only GL_FLAT and GL_SMOOTH)"},
    {W::compare_no_reflection, "sem imagem do OpenGL: nenhuma equação do OpenGL usa o especular original de Phong, (R·V)^ns",
     "no OpenGL image: no OpenGL equation uses Phong's original specular, (R·V)^ns"},
    {W::map_title, "Mapa de {} em cada pixel", "Map of {} at every pixel"},
    {W::map_weight_w4, "w4, o peso do ponto 4", "w4, the weight of point 4"},
    {W::map_clamp, "saturação Iraw − I", "clamp Iraw − I"},
    {W::map_difference, "{} − {}, cor escrita", "{} − {}, colour written"},
    {W::map_channel, "canal {}", "channel {}"},
    {W::map_channel_mean, "média de r, g, b", "mean of r, g, b"},
    {W::map_per_pixel,
     "o modelo em cada pixel, no Pp e no Np do Phong (Gouraud só o avalia nos vértices, flat uma vez por polígono)",
     "the model at every pixel, at Phong's Pp and Np (Gouraud evaluates it at the vertices only, flat once per polygon)"},
    {W::map_w4_note, "Ip = w4·I4 + w5·I5: w4 = 1 no ponto 4, 0 no ponto 5",
     "Ip = w4·I4 + w5·I5: w4 = 1 at point 4, 0 at point 5"},
    {W::map_clamp_note, "o que a saturação em [0, 1] cortou da soma; 0 onde nada saturou",
     "what clamping to [0, 1] cut from the sum; 0 where nothing saturated"},
    {W::map_difference_note, "vermelho: {} mais claro; azul: {} mais claro; branco: iguais",
     "red: {} brighter; blue: {} brighter; white: equal"},
    {W::map_range, "mínimo {}, máximo {}", "minimum {}, maximum {}"},
    {W::map_covered, "{} pixels cobertos", "{} pixels covered", "{} pixel coberto", "{} pixel covered"},
    {W::map_saturated, "{} pixels saturados", "{} pixels saturated", "{} pixel saturado", "{} pixel saturated"},
    {W::map_background, "cinza: nenhum polígono", "grey: no polygon"},
    {W::form_fixed_per_pixel, "modelo do OpenGL avaliado por pixel", "OpenGL's model evaluated per pixel"},
    {W::form_deck_vertices, "modelo do shader da aula, nos vértices", "the lecture shader's model, at the vertices"},
    {W::form_deck_once, "modelo do shader da aula, uma vez por polígono", "the lecture shader's model, once per polygon"},
    {W::opengl_flat, "OpenGL, GL_FLAT", "OpenGL, GL_FLAT"},
    {W::opengl_smooth, "OpenGL, GL_SMOOTH", "OpenGL, GL_SMOOTH"},
    {W::opengl_shader, "OpenGL, shader GLSL da aula", "OpenGL, the lecture's GLSL shader"},
    {W::opengl_shader_clamped, "OpenGL, shader da aula com max(N·H, 0)", "OpenGL, the lecture's shader with max(N·H, 0)"},
    {W::opengl_vertex_color, "OpenGL, cor por vértice", "OpenGL, colour per vertex"},
    {W::pixel_centre, "xp = x + {} = {} (o centro do pixel)", "xp = x + {} = {} (the pixel's centre)"},
    {W::compare_and, " e ", " and "},
    {W::compare_summary, "{} lado a lado.", "{} side by side."},
    {W::compare_summary_one, "{}.", "{}."},
    {W::compare_summary_gl, "{} lado a lado; a imagem do {} e a diferença para {} ampliada.",
     "{} side by side; the image of {} and the difference from {} amplified."},
    {W::axis_luminance, "luminância {} R + {} G + {} B", "luminance {} R + {} G + {} B"},
    {W::axis_per_pixel, "(por pixel)", "(per pixel)"},
}};

constexpr bool in_order() {
    for (std::size_t i = 0; i < kWords.size(); ++i)
        if (std::size_t(kWords[i].id) != i) return false;
    return true;
}
static_assert(in_order(), "kWords must list every W in enum order");

}  // namespace

const char* word(Language lang, W id) {
    const Entry& e = kWords[std::size_t(id)];
    return lang == Language::pt ? e.pt : e.en;
}

const char* word(Language lang, W id, long long n) {
    const Entry& e = kWords[std::size_t(id)];
    const char* one = lang == Language::pt ? e.pt_one : e.en_one;
    return n == 1 && one ? one : word(lang, id);
}

bool counts(W id) { return kWords[std::size_t(id)].pt_one != nullptr && kWords[std::size_t(id)].en_one != nullptr; }

std::vector<std::string> all_words(Language lang) {
    std::vector<std::string> out;
    for (const Entry& e : kWords) {
        out.emplace_back(lang == Language::pt ? e.pt : e.en);
        if (const char* one = lang == Language::pt ? e.pt_one : e.en_one) out.emplace_back(one);
    }
    return out;
}

}  // namespace shadestep::fig
