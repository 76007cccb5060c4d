// `shadestep exercise LESSON [--step N] [--seed S] [--lang pt|en] [--hints] [--key] [--answer V] [--list]`:
// a lesson's exercise on the command line, as the window's lesson panel gives it. The question is
// make_exercise's (shadestep/exercise.hpp) for that seed; --answer checks a typed answer with
// check_answer and prints the window's message. Exit codes: 0 right (or the question printed),
// 1 wrong, 2 malformed answer or bad input (one line on stderr naming the file and the place).
#pragma once

#include "shadestep/lesson.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace shadestep::cli {

inline constexpr int kExitWrong = 1;      // --answer: a wrong answer
inline constexpr int kExitMalformed = 2;  // --answer: not a number (the same code as bad input)

struct ExerciseOptions {
    std::filesystem::path lesson;       // a lesson file
    std::optional<std::size_t> step;    // 1-based, as the window's "Passo 2 de 5"; none: the first with an exercise
    std::uint64_t seed = 0;             // 0: the step's own pixel or row
    Language lang = Language::pt;
    std::optional<std::string> answer;  // check this typed answer
    bool hints = false;                 // also print the hints (the last: the formula up to "= ?")
    bool key = false;                   // also print the answer and the worked formula with it
    bool list = false;                  // every exercise of the lesson instead
};

// Returns the exit code; prints to stdout (the question, the list, the verdict's message).
int run_exercise(const ExerciseOptions& options);

}  // namespace shadestep::cli
