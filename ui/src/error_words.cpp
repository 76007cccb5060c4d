// The readers' reasons in pt-BR and en: a table of the patterns the core's readers write
// (strict_json.cpp, json_file.cpp, scene_io.cpp, mesh_obj.cpp, lesson_read.cpp, the state file's
// reader, the OpenGL references' "unavailable" reasons), each with its Portuguese wording and,
// where the core's English carries an internal path or a detail for the CLI, its English one.
#include "shadestep/ui/error_words.hpp"

#include <array>
#include <cctype>
#include <string_view>
#include <vector>

namespace shadestep::ui {

namespace {

// `en` is the core's reason with slots: "{}" a value copied as it is (a key, a number, a quoted
// token), "{~}" a phrase worded again from kPhrases, "{-}" a part left out. `pt` and `en_out`
// name the slots in order as {0}, {1}...; en_out null: the core's English as it is.
struct Pattern {
    const char* en;
    const char* pt;
    const char* en_out;
};

// Whole reasons, tried in order (a more specific pattern before a more general one).
constexpr std::array kReasons = std::to_array<Pattern>({
    // JSON syntax (nlohmann's words after "invalid JSON: ", strict_json.cpp).
    {"invalid JSON: syntax error while parsing {~} - {~}", "JSON inválido: erro de sintaxe ao ler {0}: {1}", nullptr},
    {"invalid JSON: {-}", "JSON inválido neste ponto", "invalid JSON here"},
    {"invalid JSON", "JSON inválido", nullptr},
    {"duplicate key {} (each key may appear once)", "a chave {0} aparece duas vezes (cada chave pode aparecer uma vez só)", nullptr},
    {"expected a finite number, got {} (beyond the range of a double)", "esperava-se um número finito; veio {0} (além do alcance de um double)", nullptr},
    {"an array of more than {} values; {-}", "uma lista de mais de {0} valores", "an array of more than {0} values"},
    {"an array of more than {} values", "uma lista de mais de {0} valores", nullptr},
    {"nesting deeper than {} levels is not allowed", "aninhamento de mais de {0} níveis não é permitido", nullptr},
    {"unknown key {} (allowed: {}); did you mean {}?", "chave desconhecida {0} (aceitas: {1}); você quis dizer {2}?", nullptr},
    {"unknown key {} (allowed: {})", "chave desconhecida {0} (aceitas: {1})", nullptr},
    {"missing required key {} ({~})", "falta a chave obrigatória {0} ({1})", nullptr},
    {"missing required key {} ({-})", "falta a chave obrigatória {0}", "missing required key {0}"},
    {"missing: not a shadestep state file", "falta: não é um arquivo de estado do shadestep", nullptr},
    {"missing: not a shadestep settings file", "falta: não é um arquivo de ajustes do shadestep", nullptr},
    {"unknown value {}", "valor desconhecido {0}", nullptr},
    {"missing", "falta", nullptr},
    // Files (strict_json.cpp, json_file.cpp).
    {"cannot open {-}: no such file", "o arquivo não existe", "no such file"},
    {"cannot open {-}: {-}", "não foi possível abrir o arquivo", "cannot open the file"},
    {"cannot open the {-}", "não foi possível abrir o arquivo", "cannot open the file"},
    {"cannot read the {-}", "não foi possível ler o arquivo", "cannot read the file"},
    {"is a directory, not a {-}", "é uma pasta, não um arquivo", "is a folder, not a file"},
    {"is a folder, not a file; {-}", "é uma pasta, não um arquivo", "is a folder, not a file"},
    {"is an OBJ mesh, not a {-}; a scene file (.json) names it as its mesh (\"mesh\": {\"type\": \"obj\", \"path\": {}})",
     "é uma malha OBJ, não uma cena: abra o arquivo de cena (.json) que a usa como malha (\"mesh\" com \"type\": \"obj\" e \"path\": {1})",
     "is an OBJ mesh, not a scene: open the scene file (.json) that uses it as its mesh (\"mesh\" with \"type\": \"obj\" and \"path\": {1})"},
    {"is an OBJ mesh, not a {-}; a scene file (.json) names it as its mesh {-}",
     "é uma malha OBJ, não uma cena: abra o arquivo de cena (.json) que a usa como malha (\"mesh\" com \"type\": \"obj\" e \"path\")",
     "is an OBJ mesh, not a scene: open the scene file (.json) that uses it as its mesh (\"mesh\" with \"type\": \"obj\" and \"path\")"},
    {"is an image, not a {-}", "é uma imagem, não um arquivo .json", "is an image, not a .json file"},
    {"is a lesson, not a scene file; {-}", "é uma lição, não uma cena: abra-o como lição", "is a lesson, not a scene file: open it as a lesson"},
    {"not a {~}: the file holds a JSON {~}, not an object", "não é {0}: o arquivo contém {1} JSON, não um objeto", nullptr},
    {"{~} is {} bytes; the limit is {}", "{0} tem {1} bytes; o limite é {2}", nullptr},
    // Scene files (scene_io.cpp).
    {"absolute paths are not allowed ({}); give the path relative to the scene file's folder",
     "caminhos absolutos não são aceitos ({0}); dê o caminho a partir da pasta da cena", nullptr},
    {"the path {} contains \"..\"; it must stay inside the scene file's folder", "o caminho {0} contém \"..\"; ele deve ficar dentro da pasta da cena", nullptr},
    {"the path {} leaves the scene file's folder through a symbolic link {-}", "o caminho {0} sai da pasta da cena por um link simbólico",
     "the path {0} leaves the scene file's folder through a symbolic link"},
    {"no such file: {} (looked for {-})", "arquivo não encontrado: {0}", "no such file: {0}"},
    {"{} is not a regular file", "{0} não é um arquivo comum", nullptr},
    {"cannot resolve {-}", "não foi possível achar o caminho", "cannot resolve the path"},
    {"expected a relative path to an .obj file, got an empty string", "esperava-se o caminho de um arquivo .obj; veio um texto vazio", nullptr},
    {"expected at most 8 lights (GL_MAX_LIGHTS), got {}", "esperavam-se no máximo 8 luzes (GL_MAX_LIGHTS); vieram {0}", nullptr},
    {"the attenuation factors must not all be 0", "os fatores de atenuação não podem ser todos 0", nullptr},
    {"the spot direction of a spotlight must not be the zero vector", "a direção de um spot não pode ser o vetor nulo", nullptr},
    {"center equals eye {-}", "center é igual a eye: o gluLookAt não tem direção de visão", "center equals eye: gluLookAt has no view direction"},
    {"the scene is {-}; {-}", "o arquivo de cena passa do limite de tamanho", "the scene file is over the size limit"},
    {"out of memory while reading the {-}", "memória insuficiente para ler o arquivo", nullptr},
    // Lessons (lesson_read.cpp, lesson_text.cpp, lesson_claims.cpp, the player).
    {"the number {} is typed by hand: use a placeholder, or list it in a claim of this step ({})",
     "o número {0} foi digitado à mão: use um marcador ou liste-o numa afirmação (claim) deste passo ({1})", nullptr},
    {"a step that shows a profile line must list the {} panel", "um passo que mostra uma linha de perfil deve listar o painel {0}", nullptr},
    {"the scene path {} is absolute; it must be relative to the lesson's folder", "o caminho da cena {0} é absoluto; ele deve partir da pasta da lição", nullptr},
    {"the scene path {} contains {}; it must stay inside the lesson's folder", "o caminho da cena {0} contém {1}; ele deve ficar dentro da pasta da lição", nullptr},
    {"the scene path {} resolves outside the lesson's folder {-}", "o caminho da cena {0} leva para fora da pasta da lição",
     "the scene path {0} resolves outside the lesson's folder"},
    {"the lesson has {} steps; the limit is {}", "a lição tem {0} passos; o limite é {1}", nullptr},
    {"the lesson has no steps", "a lição não tem passos", nullptr},
    {"no step {}", "não há o passo {0}", nullptr},
    {"placeholder {}: unknown quantity {}", "marcador {0}: grandeza desconhecida {1}", nullptr},
    {"the claim does not hold: {-}", "a afirmação (claim) deste passo não vale para a cena", "the step's claim does not hold for the scene"},
    {"the recording would need more than its cap of {} {-}",
     "a gravação precisaria de mais que o seu limite de {0} (aumente o limite, ou trace um polígono, uma scanline ou um pixel)", nullptr},
    {"cancelled", "cancelado", nullptr},
    {"no pixel in focus", "nenhum pixel em foco", nullptr},
    {"no scanline in focus", "nenhuma scanline em foco", nullptr},
    {"no polygon in focus", "nenhum polígono em foco", nullptr},
    {"no focus", "nada em foco", nullptr},
    {"the model is not evaluated at this pixel", "o modelo não é calculado neste pixel", nullptr},
    {"the scene has no light", "a cena não tem luz", nullptr},
    {"the scene's mesh has no polygon", "a malha da cena não tem polígono", nullptr},
    {"expected a scene path or a scene object", "esperava-se o caminho de uma cena ou um objeto de cena", nullptr},
    // OBJ meshes (mesh_obj.cpp; the place is the line).
    {"{~} '{}' is not a number", "{0} ('{1}') não é um número", nullptr},
    {"{~} '{}' is out of range for a float", "{0} ('{1}') está fora do alcance de um float", nullptr},
    {"{~} '{}' is infinite or out of range for a float", "{0} ('{1}') é infinita ou está fora do alcance de um float", nullptr},
    {"{~} is NaN; coordinates must be finite numbers", "{0} é NaN; as coordenadas devem ser números finitos", nullptr},
    {"{~} is out of range for a float", "{0} está fora do alcance de um float", nullptr},
    {"a normal (vn) needs exactly 3 numbers, found {}", "uma normal (vn) precisa de exatamente 3 números; há {0}", nullptr},
    {"a vertex (v) needs 3 numbers x y z (optionally w, and/or r g b), found {}",
     "um vértice (v) precisa de 3 números x y z (e talvez w e/ou r g b); há {0}", nullptr},
    {"relative {~} index {} in corner {} ({}) is out of range: only {} {~} precede this line",
     "o índice relativo de {0} {1} no canto {2} ({3}) está fora do intervalo: só há {4} {5} antes desta linha", nullptr},
    {"{~} index {} in corner {} ({}) is out of range: the file has {} {~}",
     "o índice de {0} {1} no canto {2} ({3}) está fora do intervalo: o arquivo tem {4} {5}", nullptr},
    {"{~} index {} in corner {} ({}): OBJ indices start at 1 {-}",
     "o índice de {0} {1} no canto {2} ({3}): os índices do OBJ começam em 1 (os negativos contam para trás a partir desta linha)", nullptr},
    {"too many '/' in corner {} ({}); expected v, v/vt, v//vn or v/vt/vn", "'/' demais no canto {0} ({1}); esperava-se v, v/vt, v//vn ou v/vt/vn", nullptr},
    {"a face needs at least 3 corners, found {}", "uma face precisa de pelo menos 3 cantos; há {0}", nullptr},
    {"a face may have at most {} corners, found {}", "uma face pode ter no máximo {0} cantos; há {1}", nullptr},
    {"normals option {} needs a normal (v//vn or v/vt/vn) at every face corner; corner {} has none",
     "a opção de normais {0} precisa de uma normal (v//vn ou v/vt/vn) em todo canto de face; o canto {1} não tem", nullptr},
    {"no faces (the file has no 'f' lines)", "nenhuma face (o arquivo não tem linhas 'f')", nullptr},
    {"the line contains a NUL byte; is this a text OBJ file?", "a linha contém um byte NUL; este é um arquivo OBJ de texto?", nullptr},
    {"the file has {} faces; the limit is {} polygons per mesh {-}", "o arquivo tem {0} faces; o limite é {1} polígonos por malha",
     "the file has {0} faces; the limit is {1} polygons per mesh"},
    {"the OBJ text is {}; OBJ files are limited to {} {-}", "o OBJ tem {0}; o limite dos arquivos OBJ é {1}", "the OBJ text is {0}; OBJ files are limited to {1}"},
    {"normals option {} does not apply to an OBJ mesh; use average, area, angle, face or file",
     "a opção de normais {0} não se aplica a uma malha OBJ; use average, area, angle, face ou file", nullptr},
    {"{-}(internal error)", "erro interno ao ler o OBJ", "internal error while reading the OBJ"},
    // The OpenGL reference, why there is none (app/web/webgl_reference.cpp, app/view/cli_reference.cpp).
    {"screen-linear interpolation under a perspective camera{-}",
     "interpolação linear na tela com câmera em perspectiva: o OpenGL sempre corrige a perspectiva",
     "screen-linear interpolation under a perspective camera: OpenGL always corrects for perspective"},
    {"scanline fill of polygons with more than 3 corners{-}",
     "preenchimento por scanline de polígonos com mais de 3 cantos: o OpenGL desenha polígonos como leques de triângulos",
     "scanline fill of polygons with more than 3 corners: OpenGL draws polygons as triangle fans"},
    {"Phong's original R·V specular{-}", "o especular R·V original de Phong: a equação do OpenGL 2.1 usa o vetor H (N·H)",
     "Phong's original R·V specular: OpenGL 2.1's lighting equation uses the half vector H (N·H)"},
    {"a vertex moved on the stage{-}", "um vértice movido na tela: o OpenGL desenha os vértices do arquivo da cena (0 volta à geometria da lição)",
     "a vertex moved on the stage: OpenGL draws the scene file's vertices (0 brings the lesson's geometry back)"},
    {"flat shading at the centroid{-}", "flat no centro de massa: o OpenGL usa um vértice (o provocante)",
     "flat shading at the centroid: OpenGL uses a vertex (the provoking one)"},
    {"flat shading with the deck's shader equation{-}", "flat com a equação do shader do deck: o GL_FLAT do OpenGL usa a função fixa",
     "flat shading with the deck's shader equation: OpenGL's GL_FLAT uses fixed function"},
    {"Gouraud with the deck's shader equation{-}", "Gouraud com a equação do shader do deck: o GL_SMOOTH do OpenGL usa a função fixa",
     "Gouraud with the deck's shader equation: OpenGL's GL_SMOOTH uses fixed function"},
    {"Phong {-}fixed-function equation{-}", "Phong com a equação da função fixa: o OpenGL não tem função fixa por pixel (escolha um shader do deck)",
     "Phong with the fixed-function equation: OpenGL has no per-pixel fixed function (pick a deck shader)"},
    {"the scene has {} lights; OpenGL has 8", "a cena tem {0} luzes; o OpenGL tem 8", nullptr},
    {"the deck's shader reads gl_LightSource[0]; the scene has no light", "o shader do deck lê gl_LightSource[0]; a cena não tem luz", nullptr},
    {"the window is {}x{}; this WebGL allows up to {}", "a janela tem {0}x{1}; este WebGL aceita até {2}", nullptr},
    {"compiling the {-}", "o shader de referência não compilou neste navegador", "the reference's shader did not compile in this browser"},
    {"linking the {-}", "o programa de referência não ligou neste navegador", "the reference's program did not link in this browser"},
    {"drawing the WebGL reference: {-}", "o WebGL não desenhou a referência", "WebGL did not draw the reference"},
    {"the WebGL framebuffer object for the reference is incomplete", "o framebuffer do WebGL para a referência está incompleto", nullptr},
    {"the CLI {-} was not found", "o programa shadestep não foi encontrado", "the shadestep program was not found"},
    {"cannot create a temporary folder for the OpenGL reference", "não foi possível criar uma pasta temporária para a referência OpenGL", nullptr},
    {"shadestep render --method {} failed{-}", "shadestep render --method {0} falhou", "shadestep render --method {0} failed"},
    {"cannot prepare the OBJ for the OpenGL reference{-}", "não foi possível preparar o OBJ para a referência OpenGL", "cannot prepare the OBJ for the OpenGL reference"},
    {"cannot copy {-} for the OpenGL reference{-}", "não foi possível copiar o OBJ para a referência OpenGL", "cannot copy the OBJ for the OpenGL reference"},
    {"the OBJ path {} is not relative", "o caminho do OBJ {0} não é relativo", nullptr},
    {"the OBJ path {} leaves the scene's folder", "o caminho do OBJ {0} sai da pasta da cena", nullptr},
    {"unknown method", "método desconhecido", nullptr},
    {"unknown {-}method", "método desconhecido", "unknown method"},
    // The general ones last: "expected X, got Y".
    {"expected {~}, got {~}", "esperava-se {0}; veio {1}", nullptr},
    {"expected {-}, got {~}", "valor não aceito aqui: veio {1}", "a value not accepted here: got {1}"},
    {"expected {~}", "esperava-se {0}", nullptr},
});

// Phrases inside a reason ("{~}"): what was expected, what came, an OBJ element.
constexpr std::array kPhrases = std::to_array<Pattern>({
    // JSON syntax: where nlohmann was, and what it found.
    {"value", "um valor", nullptr},
    {"object key", "a chave de um objeto", nullptr},
    {"object separator", "o separador de um objeto", nullptr},
    {"object", "um objeto", nullptr},
    {"array", "uma lista", nullptr},
    {"invalid literal; last read: {}; expected {~}", "palavra inválida; lido por último: {0}; esperava-se {1}", nullptr},
    {"invalid literal; last read: {}", "palavra inválida; lido por último: {0}", nullptr},
    {"unexpected end of input; expected {~}", "o texto acaba antes da hora; esperava-se {0}", nullptr},
    {"unexpected {}; expected {~}", "{0} inesperado; esperava-se {1}", nullptr},
    {"unexpected {}", "{0} inesperado", nullptr},
    {"string literal", "um texto entre aspas", nullptr},
    {"'[', '{', or a literal", "'[', '{' ou um valor", nullptr},
    {"end of input", "o fim do texto", nullptr},
    {"invalid string: missing closing quote; last read: {}", "texto inválido: faltam as aspas do fim; lido por último: {0}", nullptr},
    {"invalid string: {-}; last read: {}", "texto inválido; lido por último: {1}", nullptr},
    {"invalid number; expected {-}; last read: {}", "número inválido; lido por último: {1}", nullptr},
    {"invalid comment; {-}", "comentário inválido (JSON não tem comentários)", nullptr},
    {"{-}; last read: {}", "lido por último: {1}", nullptr},
    // What a value should be.
    {"a finite number", "um número finito", nullptr},
    {"a number", "um número", nullptr},
    {"a string", "um texto", nullptr},
    {"a non-empty text", "um texto não vazio", nullptr},
    {"true or false", "true ou false", nullptr},
    {"an object", "um objeto", nullptr},
    {"a JSON object", "um objeto JSON", nullptr},
    {"an integer in [{}, {}]", "um inteiro em [{0}, {1}]", nullptr},
    {"a number in [{}, {}]", "um número em [{0}, {1}]", nullptr},
    {"a number in [{}, {}] or exactly 180 (no spot)", "um número em [{0}, {1}] ou exatamente 180 (sem spot)", nullptr},
    {"a tolerance in [{}, {}]", "uma tolerância em [{0}, {1}]", nullptr},
    {"{} in [{}, {}]", "{0} em [{1}, {2}]", nullptr},
    {"one of {}", "um de {0}", nullptr},
    {"a non-empty array of steps", "uma lista não vazia de passos", nullptr},
    {"an array of panel names", "uma lista de nomes de painéis", nullptr},
    {"an array of figure names", "uma lista de nomes de figuras", nullptr},
    {"an array of claims", "uma lista de afirmações (claims)", nullptr},
    {"an array of questions", "uma lista de perguntas", nullptr},
    {"an array of hints", "uma lista de dicas", nullptr},
    {"an array of exercise keys", "uma lista de chaves de exercícios", nullptr},
    {"an array of the lecture's slide titles", "uma lista de títulos de slides da aula", nullptr},
    {"an exercise key {}", "uma chave de exercício {0}", nullptr},
    {"a whole number of pixels from {} to {}", "um número inteiro de pixels de {0} a {1}", nullptr},
    {"a pixel [x, y]", "um pixel [x, y]", nullptr},
    {"a scene: a path to a scene file or a scene object", "uma cena: o caminho de um arquivo de cena ou um objeto de cena", nullptr},
    {"a path to a scene file", "o caminho de um arquivo de cena", nullptr},
    {"an array of {} finite numbers{-}", "uma lista de {0} números finitos", nullptr},
    {"an array of {} numbers{-}", "uma lista de {0} números", nullptr},
    {"an array of at most 8 lights (GL_LIGHT0..GL_LIGHT7)", "uma lista de no máximo 8 luzes (GL_LIGHT0..GL_LIGHT7)", nullptr},
    {"a non-empty array of [x, y, z] positions", "uma lista não vazia de posições [x, y, z]", nullptr},
    {"a non-empty array of polygons", "uma lista não vazia de polígonos", nullptr},
    {"an array of at least 3 position indices", "uma lista de pelo menos 3 índices de posição", nullptr},
    {"a position index{-}", "um índice de posição", nullptr},
    {"an id of 1 to 64 characters a-z, 0-9 and -", "um id de 1 a 64 caracteres a-z, 0-9 e -", nullptr},
    // What came (strict_json.cpp's describe).
    {"a string ({})", "um texto ({0})", nullptr},
    {"an empty string", "um texto vazio", nullptr},
    {"an empty array", "uma lista vazia", nullptr},
    {"an array of 1 value", "uma lista de 1 valor", nullptr},
    {"an array of {} values", "uma lista de {0} valores", nullptr},
    {"an unsupported value", "um valor não aceito", nullptr},
    {"string", "um texto", nullptr},
    {"number", "um número", nullptr},
    {"boolean", "um booleano", nullptr},
    {"null", "null", nullptr},
    // What a missing key holds.
    {"the Brazilian Portuguese text", "o texto em português", nullptr},
    {"the English text", "o texto em inglês", nullptr},
    {"the ordered list of steps", "a lista dos passos, em ordem", nullptr},
    {"the .obj file, relative to the scene file's folder", "o arquivo .obj, a partir da pasta da cena", nullptr},
    {"the surface to draw", "a superfície a desenhar", nullptr},
    {"the lesson's title{-}", "o título da lição", nullptr},
    {"the step's title{-}", "o título do passo", nullptr},
    {"the step's narrative{-}", "o texto do passo", nullptr},
    // Files and OBJ elements.
    {"scene file", "um arquivo de cena", nullptr},
    {"lesson file", "um arquivo de lição", nullptr},
    {"state file", "um arquivo de estado", nullptr},
    {"settings file", "um arquivo de ajustes", nullptr},
    {"the {} file", "o arquivo", nullptr},
    {"the {}", "o arquivo", nullptr},
    {"vertex component {}", "a componente {0} do vértice", nullptr},
    {"normal component {}", "a componente {0} da normal", nullptr},
    {"vertex", "vértice", nullptr},
    {"texture coordinate", "coordenada de textura", nullptr},
    {"normal", "normal", nullptr},
    {"vertices", "vértices", nullptr},
    {"texture coordinates", "coordenadas de textura", nullptr},
    {"normals", "normais", nullptr},
});

// Splits an English pattern into its literal parts and its slot kinds.
struct Parsed {
    std::vector<std::string_view> literals;  // one more than slots
    std::vector<char> slots;                 // ' ' copied, '~' a phrase, '-' left out
};

Parsed parse_pattern(std::string_view p) {
    Parsed out;
    std::size_t from = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p[i] != '{') continue;
        char kind = 0;
        std::size_t len = 0;
        if (p.substr(i, 2) == "{}") kind = ' ', len = 2;
        else if (p.substr(i, 3) == "{~}") kind = '~', len = 3;
        else if (p.substr(i, 3) == "{-}") kind = '-', len = 3;
        if (kind == 0) continue;  // a literal brace ("'[', '{', or a literal")
        out.literals.push_back(p.substr(from, i - from));
        out.slots.push_back(kind);
        i += len - 1;
        from = i + 1;
    }
    out.literals.push_back(p.substr(from));
    return out;
}

std::optional<std::string> phrase_words(std::string_view phrase, Language lang);

// Matches `text` against the literals from `k` on, each slot non-empty and as short as it can be.
bool match_from(const Parsed& p, std::size_t k, std::string_view text, std::vector<std::string_view>* slots) {
    if (k == p.slots.size()) return text == p.literals[k];
    if (!text.starts_with(p.literals[k])) return false;
    text.remove_prefix(p.literals[k].size());
    const std::string_view next = p.literals[k + 1];
    for (std::size_t end = 1; end <= text.size(); ++end) {
        if (k + 1 == p.slots.size() && !next.empty() && end + next.size() != text.size()) continue;
        if (!text.substr(end).starts_with(next)) continue;
        slots->push_back(text.substr(0, end));
        if (match_from(p, k + 1, text.substr(end), slots)) return true;
        slots->pop_back();
    }
    return false;
}

// `out` with {0}, {1}... replaced by the slots.
std::string fill(std::string_view out, const std::vector<std::string>& slots) {
    std::string s;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] == '{' && i + 2 < out.size() && std::isdigit(static_cast<unsigned char>(out[i + 1])) && out[i + 2] == '}') {
            const std::size_t n = std::size_t(out[i + 1] - '0');
            if (n < slots.size()) s += slots[n];
            i += 2;
            continue;
        }
        s += out[i];
    }
    return s;
}

// The first pattern of `table` that matches `text`, worded in `lang`.
template <std::size_t N>
std::optional<std::string> table_words(const std::array<Pattern, N>& table, std::string_view text, Language lang) {
    for (const Pattern& pattern : table) {
        const Parsed p = parse_pattern(pattern.en);
        std::vector<std::string_view> raw;
        if (!match_from(p, 0, text, &raw)) continue;
        std::vector<std::string> slots;
        bool ok = true;
        for (std::size_t i = 0; i < raw.size() && ok; ++i) {
            if (p.slots[i] != '~' || (lang == Language::en && pattern.en_out == nullptr)) {
                slots.emplace_back(raw[i]);
                continue;
            }
            std::optional<std::string> w = phrase_words(raw[i], lang);
            if (!w) ok = false;
            else slots.push_back(std::move(*w));
        }
        if (!ok) continue;
        if (lang == Language::en) return pattern.en_out == nullptr ? std::string(text) : fill(pattern.en_out, slots);
        return fill(pattern.pt, slots);
    }
    return std::nullopt;
}

// A value that reads the same in both languages: a number, true / false / null, a quoted token
// (or a list of them joined by commas and "or").
bool language_free(std::string_view s) {
    if (s.empty()) return false;
    if (s == "true" || s == "false" || s == "null") return true;
    bool number = true;
    for (const char c : s)
        if (!std::isdigit(static_cast<unsigned char>(c)) && c != '-' && c != '+' && c != '.' && c != 'e' && c != 'E') number = false;
    if (number) return true;
    return (s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'');
}

std::optional<std::string> phrase_words(std::string_view phrase, Language lang) {
    if (language_free(phrase)) return std::string(phrase);
    // Quoted tokens joined by ", " and " or " / ", or ": the joints worded.
    if (phrase.front() == '\'' || phrase.front() == '"') {
        std::string s(phrase);
        bool quoted = false;
        std::string out;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const char c = s[i];
            if (c == '\'' || c == '"') quoted = !quoted;
            if (!quoted && s.compare(i, 5, ", or ") == 0) out += lang == Language::pt ? " ou " : ", or ", i += 4;
            else if (!quoted && s.compare(i, 4, " or ") == 0) out += lang == Language::pt ? " ou " : " or ", i += 3;
            else if (!quoted && c != ',' && c != ' ' && c != '\'' && c != '"') return table_words(kPhrases, phrase, lang);
            else out += c;
        }
        return out;
    }
    return table_words(kPhrases, phrase, lang);
}

// "line 12" (an OBJ's) as "12"; line:column and JSON pointers as they are.
std::string shown_place(const std::string& place) {
    if (place.rfind("line ", 0) == 0) return place.substr(5);
    return place;
}

}  // namespace

std::string shown_file_name(const std::string& file) {
    const std::size_t inline_scene = file.find(":/");
    const std::string base = inline_scene == std::string::npos ? file : file.substr(0, inline_scene);
    const std::size_t slash = base.find_last_of('/');
    std::string name = slash == std::string::npos ? base : base.substr(slash + 1);
    if (inline_scene != std::string::npos) name += file.substr(inline_scene);
    return name;
}

std::optional<std::string> known_reason_words(const std::string& reason, Language lang) { return table_words(kReasons, reason, lang); }

std::string reason_words(const std::string& reason, Language lang) {
    if (std::optional<std::string> w = known_reason_words(reason, lang)) return *w;
    return lang == Language::pt ? "o conteúdo neste ponto não é aceito" : reason;
}

std::string error_line(const InputError& error, Language lang) {
    std::string name = shown_file_name(error.file);
    std::string place = shown_place(error.place);
    // A lesson's inline scene: its pointer goes before the place inside the scene.
    if (const std::size_t at = name.find(":/"); at != std::string::npos) {
        place = name.substr(at + 1) + place;
        name.resize(at);
    }
    std::string reason = reason_words(error.reason, lang);
    // Whatever path the reason still carries of the file, by its name.
    if (const std::size_t slash = error.file.find_last_of('/'); slash != std::string::npos && slash > 0) {
        const std::string dir = error.file.substr(0, slash + 1);
        for (std::size_t at = reason.find(dir); at != std::string::npos; at = reason.find(dir)) reason.erase(at, dir.size());
    }
    std::string out = name;
    if (!place.empty()) out += (out.empty() ? "" : ":") + place;
    if (!out.empty()) out += ": ";
    out += reason;
    for (char& c : out)
        if (c == '\n' || c == '\r') c = ' ';
    return out;
}

}  // namespace shadestep::ui
