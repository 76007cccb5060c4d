// The figure an exercise is printed with (the handout, the Moodle bank). Ask before tell: it must
// not show the answer. The stage figure, as exported today, prints the step's values with their
// names (lesson 06 step 2 at seed 0: "Ip = (0,794; 0,517; 0,279)" in the callout at p and its caption,
// the exact Ip.r the exercise asks), because ui/figures fills its placeholders with render_text,
// which knows no Concealment. Until the figures take one (FigureInput would carry the open
// exercise's Concealment and fill through render_text_at), exercises are printed with the
// wireframe figure: the step's polygons' edges and their count, no value. The figure is drawn at
// the exercise's variant (its focus), so a figure that does show the focus follows the seed.
#pragma once

#include "figures/figures.hpp"

#include "shadestep/error.hpp"
#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"

#include <string>

namespace shadestep::cli {

inline constexpr FigureKind kExerciseFigure = FigureKind::wireframe;  // prints no value (see above)

// The PNG of the exercise's figure at `size`, in the instance's language.
Result<std::string> exercise_figure_png(const Lesson& lesson, const ExerciseInstance& exercise, const fig::FigureSize& size);

// The figure's file name: "exercise-ip-red-pt-seed7.png".
std::string exercise_figure_name(const ExerciseInstance& exercise);

}  // namespace shadestep::cli
