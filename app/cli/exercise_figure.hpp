// The figure an exercise is printed with (the handout, the Moodle bank): the step's stage figure
// at the exercise's variant (its pixel or row), with the open exercise's Concealment, so its
// callouts and captions print "?" for the answer and for what gives it away (lesson 06 step 2:
// "Ip = ?" where the slide's figure says "Ip = (0,794; 0,517; 0,279)"), and show the inputs.
#pragma once

#include "figures/figures.hpp"

#include "shadestep/error.hpp"
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"

#include <string>

namespace shadestep::cli {

inline constexpr FigureKind kExerciseFigure = FigureKind::stage;

// The PNG of the exercise's figure at `size`, in the instance's language.
Result<std::string> exercise_figure_png(const Lesson& lesson, const ExerciseInstance& exercise, const fig::FigureSize& size);

// The figure's description (its alt text) in the instance's language, under the same Concealment:
// "?" where the figure prints "?", never the answer. "" when the step cannot be drawn.
std::string exercise_figure_alt(const Lesson& lesson, const ExerciseInstance& exercise);

// The figure's file name: "exercise-ip-red-pt-seed7.png".
std::string exercise_figure_name(const ExerciseInstance& exercise);

}  // namespace shadestep::cli
