#include "exercise_words.hpp"

#include <array>
#include <cstddef>

namespace shadestep::cli {

namespace {

struct Row {
    XW id;
    const char* pt;
    const char* en;
};

// One row per text, in the enum's order (checked below).
constexpr Row kRows[] = {
    {XW::step_of, "passo %zu de %zu", "step %zu of %zu"},
    {XW::exercise, "Exercício", "Exercise"},
    {XW::exercise_n, "Exercício %zu", "Exercise %zu"},
    {XW::seed, "semente", "seed"},
    {XW::tolerance, "tolerância %s", "tolerance %s"},
    {XW::exact, "valor exato", "exact value"},
    {XW::hint_n, "Dica %zu", "Hint %zu"},
    {XW::answer, "Resposta", "Answer"},
    {XW::worked, "Conta", "Working"},
    {XW::mistakes, "Erros conhecidos (o que cada um dá e o que a ferramenta responde)",
     "Known mistakes (what each gives and what the tool answers)"},
    {XW::handout, "Exercícios", "Exercises"},
    {XW::answer_key, "Gabarito", "Answer key"},
    {XW::name_line, "Nome", "Name"},
    {XW::figure_alt, "A figura do passo, sem a resposta", "The step's figure, without the answer"},
    {XW::figure_note,
     "A figura mostra só as arestas dos polígonos; os valores de que você precisa estão no enunciado.",
     "The figure shows the polygons' edges only; the values you need are in the question."},
    {XW::handout_intro,
     "Calcule cada valor à mão, com os números do enunciado, e escreva a conta no espaço abaixo dele. Use vírgula ou ponto decimal.",
     "Compute each value by hand, with the numbers in the question, and write your working in the space below it. Use a decimal point or comma."},
    {XW::key_intro, "O gabarito dos exercícios desta lição para a mesma semente: a resposta e a conta com os números.",
     "The answers to this lesson's exercises for the same seed: the answer and the working with the numbers."},
    {XW::list_heading, "Exercícios de %s", "Exercises of %s"},
    {XW::variant_name, "%s, variante %zu (semente %s)", "%s, variant %zu (seed %s)"},
    {XW::moodle_category, "shadestep (pt-BR)", "shadestep (en)"},
    {XW::moodle_info, "Exercícios da lição, exportados pelo shadestep; cada subcategoria é um exercício, com uma questão por semente.",
     "The lesson's exercises, exported by shadestep; each subcategory is one exercise, with one question per seed."},
    {XW::pixel_column, "Responda com a coluna x desse pixel (ele está na linha y = %d).",
     "Answer with that pixel's column x (it is on row y = %d)."},
};

constexpr bool rows_in_order() {
    for (std::size_t i = 0; i < std::size(kRows); ++i)
        if (static_cast<std::size_t>(kRows[i].id) != i) return false;
    return true;
}
static_assert(rows_in_order(), "kRows: one row per XW, in the enum's order");
static_assert(std::size(kRows) == static_cast<std::size_t>(XW::pixel_column) + 1, "kRows: a row for every XW");

}  // namespace

const char* word(Language lang, XW id) {
    const Row& r = kRows[static_cast<std::size_t>(id)];
    return lang == Language::pt ? r.pt : r.en;
}

}  // namespace shadestep::cli
