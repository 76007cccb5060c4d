// A lesson's exercises on paper, for one seed and one language: the student's handout (each
// exercise with its figure, the numbers of that seed, room to write) and, apart, the lecturer's
// answer key (the answer, the worked formula with its final value, what each known mistake gives
// and what the tool answers to it), each as HTML and PDF, plus the figures the HTML shows.
// Written by `shadestep export` into DIR/<lesson>/ (app/README.md, "Export").
#pragma once

#include "figures/figures.hpp"

#include "shadestep/error.hpp"
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shadestep::cli {

// A file to write, by name inside the lesson's output folder.
struct OutFile {
    std::string name;
    std::string bytes;
};

// Every exercise of the lesson at `seed` in `lang`, in step order (make_exercise for each).
Result<std::vector<ExerciseInstance>> lesson_exercises(const Lesson& lesson, std::uint64_t seed, Language lang);

// "handout-pt-seed0" and "answers-pt-seed0" (+ ".html", ".pdf").
std::string handout_stem(Language lang, std::uint64_t seed);
std::string answers_stem(Language lang, std::uint64_t seed);

// The handout and the answer key (HTML, PDF) and the figures, for `exercises` (lesson_exercises
// of one language and seed). Every text from the lesson is escaped (markup.hpp).
Result<std::vector<OutFile>> handout_files(const Lesson& lesson, const std::vector<ExerciseInstance>& exercises,
                                           std::uint64_t seed, Language lang, const fig::FigureSize& figure_size);

}  // namespace shadestep::cli
