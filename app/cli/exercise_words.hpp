// Every word `shadestep exercise`, the handouts, the answer keys and the Moodle bank print, in
// both languages: one row per text (pt-BR, en), like ui/src/strings.cpp's table. A text with
// "%s"/"%zu" is a printf pattern; words() fills it.
#pragma once

#include "shadestep/lesson.hpp"

#include <string>

namespace shadestep::cli {

enum class XW {
    step_of,          // "passo %zu de %zu"
    exercise,         // "Exercício"
    exercise_n,       // "Exercício %zu"
    seed,             // "semente"
    tolerance,        // "tolerância %s"
    exact,            // "valor exato"
    hint_n,           // "Dica %zu"
    answer,           // "Resposta"
    worked,           // "Conta"
    mistakes,         // "Erros conhecidos"
    handout,          // "Exercícios"
    answer_key,       // "Gabarito"
    name_line,        // "Nome"
    figure_alt,       // the figure's alt text
    figure_note,      // what the figure shows
    handout_intro,    // a handout's first paragraph
    key_intro,        // an answer key's first paragraph
    list_heading,     // `exercise --list`: "Exercícios de %s"
    variant_name,     // a Moodle question's name: "%s, variante %zu (semente %s)"
    moodle_category,  // the top category: "shadestep (pt-BR)"
    moodle_info,      // a lesson category's description
    pixel_column,     // Moodle: a pixel exercise asks for its column
};

// The text in `lang`.
const char* word(Language lang, XW id);
// A pattern filled (printf): words(lang, XW::step_of, 2, 5) = "passo 2 de 5".
template <class... Args>
std::string words(Language lang, XW id, Args... args);

// The language's tag for HTML and Moodle: "pt-BR", "en".
inline const char* language_tag(Language lang) { return lang == Language::pt ? "pt-BR" : "en"; }
// For file names: "pt", "en".
inline const char* language_code(Language lang) { return lang == Language::pt ? "pt" : "en"; }

}  // namespace shadestep::cli

#include <cstdio>

template <class... Args>
std::string shadestep::cli::words(Language lang, XW id, Args... args) {
    const char* pattern = word(lang, id);
    const int n = std::snprintf(nullptr, 0, pattern, args...);
    std::string out(std::size_t(n > 0 ? n : 0), '\0');
    std::snprintf(out.data(), out.size() + 1, pattern, args...);
    return out;
}
