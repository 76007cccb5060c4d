#include "handout.hpp"

#include "exercise_figure.hpp"
#include "exercise_words.hpp"
#include "handout_pdf.hpp"
#include "markup.hpp"

#include "shadestep/exercise_export.hpp"

#include <sstream>

namespace shadestep::cli {

namespace {

std::string seed_part(Language lang, std::uint64_t seed) { return std::string(language_code(lang)) + "-seed" + std::to_string(seed); }

// "Exercício 1 — passo 2 de 5: A fórmula de Ip"
std::string exercise_heading(const Lesson& lesson, const ExerciseInstance& ex, std::size_t n, Language lang) {
    return words(lang, XW::exercise_n, n) + " — " + words(lang, XW::step_of, ex.step + 1, lesson.steps.size()) + ": " +
           lesson.steps[ex.step].title.in(lang);
}

// "" for a choice (its options are the answers).
std::string tolerance_line(const ExerciseInstance& ex) {
    if (!ex.options.empty()) return "";
    const std::string tol = tolerance_text(ex);
    return tol.empty() ? word(ex.lang, XW::exact) : words(ex.lang, XW::tolerance, tol.c_str());
}

// A choice's options, lettered in the seed's order ("a) 0,794"); "" for a typed answer.
std::string options_text(const ExerciseInstance& ex) {
    std::string out;
    for (const ExerciseInstance::Option& o : ex.options) out += (out.empty() ? "" : "\n") + exercise_option_text(ex, o);
    return out;
}
std::string options_html(const ExerciseInstance& ex) {
    return ex.options.empty() ? "" : "<p class=\"options\">" + html_text(options_text(ex)) + "</p>\n";
}

// The page's head: language, title, a style that prints well.
// The figure's alt text: its description (under the exercise's Concealment), or the generic words
// when the step cannot be described.
std::string figure_alt(const Lesson& lesson, const ExerciseInstance& ex) {
    const std::string d = exercise_figure_alt(lesson, ex);
    return d.empty() ? std::string(word(ex.lang, XW::figure_alt)) : d;
}

std::string html_head(Language lang, const std::string& title) {
    return "<!DOCTYPE html>\n<html lang=\"" + std::string(language_tag(lang)) + "\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>" +
           html_escape(title) +
           "</title>\n<style>body{font-family:'DejaVu Sans',sans-serif;max-width:50em;margin:2em auto;padding:0 1em;color:#111}"
           "section{border-top:1px solid #999;margin-top:1.5em}figure{margin:1em 0}figure img{max-width:100%;max-height:22em}"
           "figcaption,.note{color:#555;font-size:90%}.space{min-height:12em;border:1px solid #bbb;margin:.5em 0;padding:.3em}"
           ".answer{font-size:110%}@media print{section{break-inside:avoid}}</style>\n</head>\n<body>\n";
}

std::string handout_html(const Lesson& lesson, const std::vector<ExerciseInstance>& exs, std::uint64_t seed, Language lang) {
    const std::string title = lesson.title.in(lang) + " — " + word(lang, XW::handout);
    std::ostringstream h;
    h << html_head(lang, title) << "<h1>" << html_escape(title) << "</h1>\n"
      << "<p class=\"note\">" << word(lang, XW::name_line) << ": ______________________________ · " << word(lang, XW::seed) << " "
      << seed << "</p>\n<p>" << word(lang, XW::handout_intro) << "</p>\n";
    for (std::size_t i = 0; i < exs.size(); ++i) {
        const ExerciseInstance& ex = exs[i];
        h << "<section class=\"exercise\" id=\"" << html_escape(ex.id) << "\">\n<h2>"
          << html_escape(exercise_heading(lesson, ex, i + 1, lang)) << "</h2>\n"
          << "<figure><img src=\"" << html_escape(exercise_figure_name(ex)) << "\" alt=\"" << html_escape(figure_alt(lesson, ex))
          << "\"/><figcaption>" << word(lang, XW::figure_note) << "</figcaption></figure>\n"
          << "<p class=\"prompt\">" << html_text(ex.prompt) << "</p>\n" << options_html(ex)
          << (tolerance_line(ex).empty() ? "" : "<p class=\"tolerance\">" + html_escape(tolerance_line(ex)) + "</p>\n")
          << "<div class=\"space\">" << word(lang, XW::answer) << ":</div>\n</section>\n";
    }
    h << "</body>\n</html>\n";
    return h.str();
}

// What each known mistake gives and the message the tool answers with.
std::vector<std::pair<std::string, std::string>> mistake_lines(const ExerciseInstance& ex) {
    std::vector<std::pair<std::string, std::string>> out;
    if (!ex.options.empty()) {  // a choice: each wrong option and why
        for (const ExerciseInstance::Option& o : ex.options)
            if (o.mistake != ExerciseMistake::none)
                out.emplace_back(exercise_option_text(ex, o), check_answer(ex, std::string(1, o.letter)).message);
        return out;
    }
    for (const auto& [m, value] : ex.mistakes) {
        const std::string typed = ex.pixel ? std::to_string(int(value)) + ", " + std::to_string(ex.pixel_y)
                                           : format_number(value, answer_decimals(ex), ex.lang);
        out.emplace_back(ex.pixel ? "(" + typed + ")" : typed, check_answer(ex, typed).message);
    }
    return out;
}

std::string answers_html(const Lesson& lesson, const std::vector<ExerciseInstance>& exs, std::uint64_t seed, Language lang) {
    const std::string title = lesson.title.in(lang) + " — " + word(lang, XW::answer_key);
    std::ostringstream h;
    h << html_head(lang, title) << "<h1>" << html_escape(title) << "</h1>\n<p class=\"note\">" << word(lang, XW::seed) << " " << seed
      << "</p>\n<p>" << word(lang, XW::key_intro) << "</p>\n";
    for (std::size_t i = 0; i < exs.size(); ++i) {
        const ExerciseInstance& ex = exs[i];
        h << "<section class=\"exercise\" id=\"" << html_escape(ex.id) << "\">\n<h2>"
          << html_escape(exercise_heading(lesson, ex, i + 1, lang)) << "</h2>\n"
          << "<p class=\"prompt\">" << html_text(ex.prompt) << "</p>\n" << options_html(ex)
          << "<p class=\"answer\">" << word(lang, XW::answer) << ": <b>" << html_escape(answer_text(ex)) << "</b>"
          << (tolerance_line(ex).empty() ? "" : " (" + html_escape(tolerance_line(ex)) + ")") << "</p>\n";
        if (const std::string w = worked_formula(ex); !w.empty())
            h << "<p class=\"worked\">" << word(lang, XW::worked) << ": " << html_text(w) << "</p>\n";
        if (const auto ms = mistake_lines(ex); !ms.empty()) {
            h << "<p>" << word(lang, XW::mistakes) << ":</p>\n<ul>\n";
            for (const auto& [typed, message] : ms) h << "<li>" << html_escape(typed) << ": " << html_text(message) << "</li>\n";
            h << "</ul>\n";
        }
        h << "</section>\n";
    }
    h << "</body>\n</html>\n";
    return h.str();
}

}  // namespace

Result<std::vector<ExerciseInstance>> lesson_exercises(const Lesson& lesson, std::uint64_t seed, Language lang) {
    std::vector<ExerciseInstance> out;
    for (std::size_t k : exercise_steps(lesson)) {
        Result<ExerciseInstance> ex = make_exercise(lesson, k, seed, lang);
        if (!ex) return ex.error();
        out.push_back(std::move(*ex));
    }
    return out;
}

std::string handout_stem(Language lang, std::uint64_t seed) { return "handout-" + seed_part(lang, seed); }
std::string answers_stem(Language lang, std::uint64_t seed) { return "answers-" + seed_part(lang, seed); }

Result<std::vector<OutFile>> handout_files(const Lesson& lesson, const std::vector<ExerciseInstance>& exs, std::uint64_t seed,
                                           Language lang, const fig::FigureSize& figure_size) {
    std::vector<OutFile> files;
    // 1. The figures, shown by the HTML and embedded in the PDF.
    std::vector<std::string> pngs;
    for (const ExerciseInstance& ex : exs) {
        Result<std::string> png = exercise_figure_png(lesson, ex, figure_size);
        if (!png) return png.error();
        pngs.push_back(*png);
        files.push_back({exercise_figure_name(ex), *png});
    }
    // 2. HTML.
    files.push_back({handout_stem(lang, seed) + ".html", handout_html(lesson, exs, seed, lang)});
    files.push_back({answers_stem(lang, seed) + ".html", answers_html(lesson, exs, seed, lang)});
    // 3. PDF: the same content as blocks.
    using K = PdfBlock::Kind;
    const auto block = PdfBlock::text_block;
    std::vector<PdfBlock> student{block(K::title, lesson.title.in(lang) + " — " + word(lang, XW::handout)),
                                  block(K::note, std::string(word(lang, XW::name_line)) + ": ______________________________ · " +
                                                     word(lang, XW::seed) + " " + std::to_string(seed)),
                                  block(K::paragraph, word(lang, XW::handout_intro))};
    std::vector<PdfBlock> key{block(K::title, lesson.title.in(lang) + " — " + word(lang, XW::answer_key)),
                              block(K::note, std::string(word(lang, XW::seed)) + " " + std::to_string(seed)),
                              block(K::paragraph, word(lang, XW::key_intro))};
    for (std::size_t i = 0; i < exs.size(); ++i) {
        const ExerciseInstance& ex = exs[i];
        const std::string heading = exercise_heading(lesson, ex, i + 1, lang);
        student.push_back(block(K::heading, heading));
        student.push_back(PdfBlock::image_block(pngs[i], 200));
        student.push_back(block(K::note, word(lang, XW::figure_note)));
        student.push_back(block(K::paragraph, ex.prompt));
        if (!ex.options.empty()) student.push_back(block(K::paragraph, options_text(ex)));
        if (!tolerance_line(ex).empty()) student.push_back(block(K::note, tolerance_line(ex)));
        student.push_back(PdfBlock::space_block(std::string(word(lang, XW::answer)) + ":", 6));

        key.push_back(block(K::heading, heading));
        key.push_back(block(K::paragraph, ex.prompt));
        key.push_back(block(K::paragraph, std::string(word(lang, XW::answer)) + ": " + answer_text(ex) +
                                              (tolerance_line(ex).empty() ? "" : " (" + tolerance_line(ex) + ")")));
        if (const std::string w = worked_formula(ex); !w.empty())
            key.push_back(block(K::paragraph, std::string(word(lang, XW::worked)) + ": " + w));
        if (const auto ms = mistake_lines(ex); !ms.empty()) {
            std::string text = std::string(word(lang, XW::mistakes)) + ":";
            for (const auto& [typed, message] : ms) text += "\n• " + typed + ": " + message;
            key.push_back(block(K::note, text));
        }
    }
    Result<std::string> student_pdf = render_pdf(student, lesson.title.in(lang) + " — " + word(lang, XW::handout));
    if (!student_pdf) return student_pdf.error();
    Result<std::string> key_pdf = render_pdf(key, lesson.title.in(lang) + " — " + word(lang, XW::answer_key));
    if (!key_pdf) return key_pdf.error();
    files.push_back({handout_stem(lang, seed) + ".pdf", *student_pdf});
    files.push_back({answers_stem(lang, seed) + ".pdf", *key_pdf});
    return files;
}

}  // namespace shadestep::cli
