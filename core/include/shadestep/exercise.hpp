// Exercises: a lesson step may ask the student to compute a value the core computes (a component
// of I4, I5, Ip, N4, N5, Np, a weight w4, N.L, (N.H)^ns, an 8-bit channel, a scanline's first or
// last column). The expected value is read from the step's recording, exactly as a placeholder is;
// a typed answer ("0,726" or "0.726") is right within the exercise's tolerance; a wrong one is
// compared with the values known mistakes give (I4's weights swapped, Np not renormalized,
// (N.H)^ns without the power, a truncated 8-bit channel...) to say which step went wrong.
// A seed picks one of the step's variant pixels or rows, so classmates get different numbers and
// the same seed always gives the same exercise. The format is in lessons/README.md, "Exercises".
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/trace.hpp"
#include "shadestep/vocabulary.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shadestep {

// Reading (used by the lesson reader): whether an answer expression is one an exercise can ask
// for (true, or why not: the reason only, the caller names the file and place), and the
// placeholder expressions it needs at the step.
Result<bool> check_exercise_answer(const std::string& answer);
std::vector<std::string> exercise_answer_needs(const std::string& answer);
// Whether the core writes the answer's formula with the numbers substituted (the last hint).
bool exercise_has_formula(const std::string& answer);
// The tolerance an exercise states when it gives none.
double exercise_default_tolerance(const std::string& answer);

enum class ExerciseMistake {
    none,
    swapped_weights,   // I4, I5, N4, N5, Ip, Np: each end weighted by its own distance instead of the other's
    not_renormalized,  // Np: w4 N4 + w5 N5 without the division by its length
    other_weight,      // w4 given for w5, or w5 for w4
    no_power,          // (N.H)^ns: N.H itself
    times_ns,          // (N.H)^ns: N.H multiplied by ns
    truncated,         // an 8-bit channel: floor(255 c) instead of round(255 c)
    times_256,         // an 8-bit channel: 256 c
    off_by_one,        // a column: x_end (exclusive) for the last column, or a pixel whose centre is outside
    not_divided,       // dI/dx: I5 - I4 without the division by the span's width
    wrong_sign,        // dI/dx: (I4 - I5)/(x5 - x4)
    modelview_normal,  // a vertex's N: the modelview's 3x3 applied instead of gl_NormalMatrix (the inverse transpose)
    authored,          // a "choice" statement the lesson says is wrong, with its own "why"
};
const char* to_string(ExerciseMistake m);

// What an open exercise hides (ask before tell): its answer and everything that gives it away
// at once (vocabulary::gives_away: the answer, the weights that sum to one with it, and what is
// computed from them), at the exercise's place: its pixel, or its scanline's row. The texts, the
// inspector, the formulas and the hovered value print "?" for a hidden value there.
struct Concealment {
    std::vector<vocabulary::Placed> hidden;  // empty: nothing hidden (no exercise, solved, revealed)
    Focus place;                             // the exercise's focus
    bool map = false;                        // the step's term map waits for the answer ("hides": ["map"])
    bool history = false;                    // the pixel's history waits for the answer ("hides": ["history"])

    bool active() const { return !hidden.empty() || map || history; }
    // `name` at `site` ("p", "flat", "1".."3" for a lighting name; a vertex's label; "" otherwise).
    bool hides(vocabulary::Name name, const std::string& site = "") const;
    // Whether what is shown is the exercise's place: its pixel (x, y), or a scanline at its row.
    bool at_pixel(int x, int y) const;
    bool at_row(int y) const;
    bool at(const Focus& f) const;
};

// One exercise for one seed, in one language: everything check_answer needs.
struct ExerciseInstance {
    std::string key;                   // "06-gouraud-scanline.json#ip-red": the progress key
    std::string id;                    // the exercise's id
    std::size_t step = 0;
    std::uint64_t seed = 0;
    std::size_t variant = 0;           // 0: the step's own focus; k: the k-th "vary" entry
    Focus focus;                       // what the exercise is about (the variant's pixel or row)
    Language lang = Language::en;
    std::string prompt;                // filled at the variant
    std::vector<std::string> hints;    // filled; with a formula, the last is the formula with the numbers
    std::string answer;                // "Ip.r"
    double expected = 0;               // the core's value
    double tolerance = 0;              // right when |typed - expected| <= tolerance
    bool integer = false;              // an 8-bit channel or a column
    std::vector<std::pair<ExerciseMistake, double>> mistakes;  // the values known mistakes give
    Concealment concealment;           // what the window hides while the exercise is open
    // "pixel:first" / "pixel:last": the answer is the pixel (expected, pixel_y); the student
    // clicks it on the stage or types "x, y"; the known mistakes are columns on that row.
    bool pixel = false;
    int pixel_y = 0;
    // "choice": the options, in the seed's order, lettered a, b, c...: the right value and each
    // known mistake's (those the tolerance tells apart).
    struct Option {
        char letter = 'a';
        double value = 0;
        ExerciseMistake mistake = ExerciseMistake::none;  // none: the right one
        std::string text;  // answer "choice": the lesson's statement ("" for a value)
        std::string why;   // a wrong statement: why it is wrong
    };
    std::vector<Option> options;
};

// How the answer is named to a student ("Ip.r", "(N·H)^ns", "a primeira coluna"...): the deck's
// names, never a code identifier.
std::string exercise_answer_label(const ExerciseInstance& ex);
// The answer as the window shows it once solved or revealed: "Ip.r = 0,794", "(5, 4)", "b) 0,794".
std::string exercise_answer_text(const ExerciseInstance& ex);
// The decimals an answer is shown with: 3, more for a finer tolerance (a slope: 0,0026), 0 for a whole number.
int answer_decimals(const ExerciseInstance& ex);
// An option as a student reads it: "b) 0,794".
std::string exercise_option_text(const ExerciseInstance& ex, const ExerciseInstance::Option& o);

// What the exercise's answer hides (make_exercise fills ExerciseInstance::concealment with it).
Result<Concealment> exercise_concealment(const Lesson& lesson, std::size_t step, std::uint64_t seed);

// The variant a seed picks (seed 0: the step's own focus; any other seed hashes with the id).
std::size_t exercise_variant(const Lesson& lesson, std::size_t step, std::uint64_t seed);
Focus exercise_focus(const Lesson& lesson, std::size_t step, std::uint64_t seed);

// Build the exercise from a recording that holds its focus: a full recording of step_scene, or one
// filtered with focus_filter(exercise_focus(...)). The step must have an exercise.
Result<ExerciseInstance> make_exercise(const Lesson& lesson, std::size_t step, std::uint64_t seed, Language lang,
                                       const Scene& scene, const Recording& recording);
// The same, rendering the step's scene filtered for the exercise's focus.
Result<ExerciseInstance> make_exercise(const Lesson& lesson, std::size_t step, std::uint64_t seed, Language lang);

// A typed pixel: two whole numbers, separated by a comma, a semicolon or spaces, optionally in
// parentheses: "5, 4", "(5; 4)", "5 4".
std::optional<std::array<int, 2>> parse_pixel_answer(std::string_view typed);

// A typed number: optional spaces and sign, digits, one decimal mark ('.' or ','), digits.
// "0,726", "0.726", " -1.5 ", ",5" and "7" read; "", "abc", "0,7,2", "1e3", "0.7x" do not.
std::optional<double> parse_answer(std::string_view typed);

enum class Verdict { right, wrong, malformed };
const char* to_string(Verdict v);
struct ExerciseCheck {
    Verdict verdict = Verdict::malformed;
    ExerciseMistake mistake = ExerciseMistake::none;  // a wrong answer a known mistake explains
    double typed = 0;
    std::string message;  // in the instance's language: what was right or which step went wrong
};
ExerciseCheck check_answer(const ExerciseInstance& exercise, std::string_view typed);

}  // namespace shadestep
