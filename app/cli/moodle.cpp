#include "moodle.hpp"

#include "exercise_figure.hpp"
#include "exercise_words.hpp"
#include "markup.hpp"

#include "shadestep/exercise.hpp"
#include "shadestep/exercise_export.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

namespace shadestep::cli {

namespace {

// The figure's alt text: its description (under the exercise's Concealment), or the generic words
// when the step cannot be described.
std::string exercise_alt(const Lesson& lesson, const ExerciseInstance& ex) {
    const std::string d = exercise_figure_alt(lesson, ex);
    return d.empty() ? std::string(word(ex.lang, XW::figure_alt)) : d;
}

// A category name inside a Moodle path: "/" doubled (qformat_default::split_category_path reads
// "//" as a slash), and a space before a leading or after a trailing slash.
std::string category_name(const std::string& name) {
    std::string out;
    for (const char c : name) out += c == '/' ? std::string("//") : std::string(1, c);
    if (!out.empty() && out.front() == '/') out.insert(0, " ");
    if (!out.empty() && out.back() == '/') out += ' ';
    return out;
}

// <TAG format="html"><text>HTML, XML-escaped</text></TAG>
std::string html_field(const std::string& tag, const std::string& html, const std::string& indent) {
    return indent + "<" + tag + " format=\"html\"><text>" + xml_escape(html) + "</text></" + tag + ">\n";
}

std::string category(const std::string& path, const std::string& info_html) {
    return "  <question type=\"category\">\n    <category><text>" + xml_escape(path) + "</text></category>\n" +
           html_field("info", info_html, "    ") + "  </question>\n";
}

std::string tolerance_line(const ExerciseInstance& ex) {
    const std::string tol = tolerance_text(ex);
    return tol.empty() ? word(ex.lang, XW::exact) : words(ex.lang, XW::tolerance, tol.c_str());
}

std::string answer(int fraction, double value, double tolerance, const std::string& feedback) {
    return "    <answer fraction=\"" + std::to_string(fraction) + "\">\n      <text>" + moodle_number(value) +
           "</text>\n      <tolerance>" + moodle_number(tolerance) + "</tolerance>\n" +
           html_field("feedback", "<p>" + html_text(feedback) + "</p>", "      ") + "    </answer>\n";
}

std::string choice_answer(int fraction, const std::string& body, const std::string& feedback) {
    return "    <answer fraction=\"" + std::to_string(fraction) + "\" format=\"html\">\n      <text>" + xml_escape("<p>" + html_text(body) + "</p>") +
           "</text>\n" + html_field("feedback", "<p>" + html_text(feedback) + "</p>", "      ") + "    </answer>\n";
}

// The answers of a typed number (numerical): the right value first (Moodle, like check_answer,
// takes the first answer a response is within), then each known mistake check_answer names there.
std::string numerical_answers(const ExerciseInstance& ex) {
    std::string out = answer(100, ex.expected, ex.tolerance, check_answer(ex, moodle_number(ex.expected)).message);
    for (const auto& [mistake, value] : ex.mistakes) {
        const ExerciseCheck c = check_answer(ex, moodle_number(value));
        if (c.verdict != Verdict::wrong || c.mistake != mistake) continue;  // not distinguishable at this value
        out += answer(0, value, ex.tolerance, c.message);
    }
    return out;
}

// A pixel (the span's first or last): Moodle has no pixel answer, so its column, on the row the
// question names; check_answer's messages for the pixel (x, row).
std::string pixel_answers(const ExerciseInstance& ex) {
    const auto typed = [&](double x) { return std::to_string(int(x)) + ", " + std::to_string(ex.pixel_y); };
    std::string out = answer(100, ex.expected, 0, check_answer(ex, typed(ex.expected)).message);
    for (const auto& [mistake, value] : ex.mistakes) {
        const ExerciseCheck c = check_answer(ex, typed(value));
        if (c.verdict != Verdict::wrong || c.mistake != mistake) continue;
        out += answer(0, value, 0, c.message);
    }
    return out;
}

// A choice: Moodle letters the options itself (abc, not shuffled), in the seed's order as the window.
std::string choice_answers(const ExerciseInstance& ex) {
    std::string out = "    <single>true</single>\n    <shuffleanswers>false</shuffleanswers>\n    <answernumbering>abc</answernumbering>\n";
    for (const ExerciseInstance::Option& o : ex.options)
        out += choice_answer(o.mistake == ExerciseMistake::none ? 100 : 0, option_body(ex, o), check_answer(ex, std::string(1, o.letter)).message);
    return out;
}

// One variant of one exercise: numerical (a typed value, a pixel's column) or multichoice (a choice).
std::string question(const std::string& stem, const ExerciseInstance& ex, std::size_t variant, const std::string& png, const std::string& alt) {
    const Language lang = ex.lang;
    const bool choice = !ex.options.empty();
    const std::string name = words(lang, XW::variant_name, (stem + " " + ex.id).c_str(), variant, std::to_string(ex.seed).c_str());
    const std::string file = exercise_figure_name(ex);
    std::string text = "<p>" + html_text(ex.prompt) + "</p>\n";
    if (ex.pixel) text += "<p>" + html_escape(words(lang, XW::pixel_column, ex.pixel_y)) + "</p>\n";
    if (!choice) text += "<p>" + html_escape(tolerance_line(ex)) + "</p>\n";
    text += "<p><img src=\"@@PLUGINFILE@@/" + html_escape(file) + "\" alt=\"" + html_escape(alt) + "\"/></p>\n<p><small>" +
            word(lang, XW::figure_note) + "</small></p>";
    std::string feedback = "<p>" + std::string(word(lang, XW::answer)) + ": " + html_escape(answer_text(ex)) +
                           (choice ? "" : " (" + html_escape(tolerance_line(ex)) + ")") + "</p>";
    if (const std::string w = worked_formula(ex); !w.empty())
        feedback += "\n<p>" + std::string(word(lang, XW::worked)) + ": " + html_text(w) + "</p>";
    std::ostringstream q;
    q << "  <question type=\"" << (choice ? "multichoice" : "numerical") << "\">\n    <name><text>" << xml_escape(name) << "</text></name>\n"
      << "    <questiontext format=\"html\">\n      <text>" << xml_escape(text) << "</text>\n"
      << "      <file name=\"" << xml_escape(file) << "\" path=\"/\" encoding=\"base64\">" << base64(png) << "</file>\n"
      << "    </questiontext>\n"
      << html_field("generalfeedback", feedback, "    ") << "    <defaultgrade>1</defaultgrade>\n"
      << "    <penalty>0.3333333</penalty>\n    <hidden>0</hidden>\n";
    q << (choice ? choice_answers(ex) : ex.pixel ? pixel_answers(ex) : numerical_answers(ex));
    for (const std::string& hint : ex.hints) q << html_field("hint", "<p>" + html_text(hint) + "</p>", "    ");
    q << "  </question>\n";
    return q.str();
}

}  // namespace

std::string moodle_number(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.12f", value);
    std::string s = buffer;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

std::string moodle_file_name(Language lang) { return std::string("moodle-") + language_code(lang) + ".xml"; }

Result<std::string> moodle_bank(const Lesson& lesson, const std::string& stem, Language lang, std::size_t variants,
                                const fig::FigureSize& figure_size) {
    // 1. Every variant of every exercise, before any figure is drawn.
    std::vector<std::vector<ExerciseInstance>> exercises;
    for (std::size_t k : exercise_steps(lesson)) {
        std::vector<ExerciseInstance>& seeds = exercises.emplace_back();
        for (std::uint64_t seed = 0; seed < variants; ++seed) {
            Result<ExerciseInstance> ex = make_exercise(lesson, k, seed, lang);
            if (!ex) return ex.error();
            seeds.push_back(std::move(*ex));
        }
    }
    // 2. The categories and the questions.
    const std::string top = std::string("$course$/top/") + word(lang, XW::moodle_category) + "/" + category_name(lesson.title.in(lang));
    std::ostringstream x;
    std::size_t questions = 0;
    for (const auto& seeds : exercises) questions += seeds.size();
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- shadestep: " << exercises.size() << " exercises, " << variants
      << " variants each (seeds 0 to " << (variants - 1) << "), " << questions << " questions -->\n<quiz>\n";
    x << category(top, "<p>" + html_text(lesson.summary.in(lang)) + "</p>\n<p>" + word(lang, XW::moodle_info) + "</p>");
    std::map<std::tuple<std::size_t, int, int>, std::pair<std::string, std::string>> figures;  // seeds that pick the same variant share its figure (PNG, alt)
    for (const auto& seeds : exercises) {
        const ExerciseInstance& first = seeds.front();
        x << category(top + "/" + category_name(first.id), "<p>" + html_escape(lesson.steps[first.step].title.in(lang)) + "</p>");
        for (std::size_t v = 0; v < seeds.size(); ++v) {
            const ExerciseInstance& ex = seeds[v];
            auto& [png, alt] = figures[{ex.step, ex.focus.x, ex.focus.y}];
            if (png.empty()) {
                Result<std::string> drawn = exercise_figure_png(lesson, ex, figure_size);
                if (!drawn) return drawn.error();
                png = std::move(*drawn);
                alt = exercise_alt(lesson, ex);
            }
            x << question(stem, ex, v + 1, png, alt);
        }
    }
    x << "</quiz>\n";
    return x.str();
}

}  // namespace shadestep::cli
