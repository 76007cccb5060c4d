// A lesson's exercises as a Moodle XML question bank, one file per language (a course is taught
// in one; Moodle would put two languages' copies side by side in the same categories). Checked
// against Moodle's reader, question/format/xml/format.php (qformat_xml: import_category,
// import_headers, import_text_with_files, import_files_as_draft, import_numerical, import_answer,
// import_hint):
//
//   <quiz>
//     <question type="category">   $course$/top/shadestep (pt-BR)/<lesson title>, its summary as <info>
//     <question type="category">   .../<lesson title>/<exercise id>: one per exercise, so that a quiz's
//                                  "random question" from it gives each student one variant
//     <question type="numerical">  one per seed 0..N-1 (variant k has seed k-1; seed 0 is the step's own
//                                  pixel or row, the lesson's text), named "<lesson> <id>, variante k (semente s)";
//                                  a pixel exercise asks its column (the row is named); a choice is
//                                  type="multichoice" (single, not shuffled, abc: the seed's order and letters),
//                                  each option an <answer> with check_answer's message for its letter:
//       <questiontext format="html"> the prompt with that seed's numbers, the tolerance and the figure:
//                                  <img src="@@PLUGINFILE@@/NAME"> with <file name="NAME" path="/" encoding="base64">
//       <generalfeedback>          the answer and the worked formula with its final value
//       <answer fraction="100">    the core's value (12 decimals), <tolerance>, check_answer's message as <feedback>
//       <answer fraction="0">      each known mistake check_answer names at that value, its message as feedback
//       <hint>                     make_exercise's hints in order (the last: the formula up to "= ?")
//
// Every text is HTML-escaped, then XML-escaped (markup.hpp); no CDATA, so `]]>` is plain text.
#pragma once

#include "figures/figures.hpp"

#include "shadestep/error.hpp"
#include "shadestep/lesson.hpp"

#include <cstddef>
#include <string>

namespace shadestep::cli {

inline constexpr std::size_t kMaxMoodleVariants = 1000;

// The bank of `lesson` (its file name stem `stem`) in `lang`, with `variants` seeds per exercise.
// A lesson without exercises gives a bank with its category only.
Result<std::string> moodle_bank(const Lesson& lesson, const std::string& stem, Language lang, std::size_t variants,
                                const fig::FigureSize& figure_size);

// The bank's file name: "moodle-pt.xml".
std::string moodle_file_name(Language lang);

// A number as Moodle reads it: '.' decimal, up to 12 decimals (trailing zeros dropped), an
// integer without any; within 5e-13 of `value`.
std::string moodle_number(double value);

}  // namespace shadestep::cli
