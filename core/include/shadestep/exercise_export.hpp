// Exercises outside the window (`shadestep exercise`, the handouts and answer keys, the Moodle
// bank): a lesson's exercises in order, the answer as the key prints it, and the worked formula
// with its final value. The exercise itself (make_exercise, check_answer) is shadestep/exercise.hpp;
// this only reads an ExerciseInstance, so every place that prints one prints the same thing.
#pragma once

#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace shadestep {

// The steps (0-based) that hold an exercise, in the lesson's order.
std::vector<std::size_t> exercise_steps(const Lesson& lesson);

// How many decimals the window and the key print the answer with: none for an integer answer (an
// 8-bit channel, a column), else three, or more for a finer tolerance (defined in exercise.cpp,
// beside exercise_option_text, which prints with it).
int answer_decimals(const ExerciseInstance& exercise);
// The answer as the key prints it, in the instance's language: "0,460" (pt), "0.460" (en), "202";
// a pixel "(5, 4)"; a choice its option, "b) 0,460".
std::string answer_text(const ExerciseInstance& exercise);
// What a student types to be right (check_answer): "0,460", "5, 4", a choice's letter "b".
std::string typed_answer(const ExerciseInstance& exercise);
// An option without its letter: the value as the key prints it, or the lesson's statement.
std::string option_body(const ExerciseInstance& exercise, const ExerciseInstance::Option& option);
// The tolerance as the window prints it: "±0,002", or "" for an exact answer.
std::string tolerance_text(const ExerciseInstance& exercise);

// The worked formula with its final value: make_exercise's last hint ("Ip.r = ... = ?") with the
// value in place of its closing "?" ("... = 0,460"); "" when the answer has no formula (a choice
// among the lesson's statements).
std::string worked_formula(const ExerciseInstance& exercise);

}  // namespace shadestep
