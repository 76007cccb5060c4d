// What the lesson engine's files share (lesson_read.cpp, lesson_placeholders.cpp,
// lesson_claims.cpp, lesson_text.cpp): a placeholder, parsed; whether a step can provide it; its
// value; and the check that every number a text writes is a placeholder or a claim.
// Internal header: not part of the public API.
#pragma once

#include "shadestep/lesson.hpp"
#include "shadestep/vocabulary.hpp"

#include "strict_json.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace shadestep::lesson_detail {

// --- Placeholders ---------------------------------------------------------------------------------
//
//   {NAME}  {NAME.COMPONENT}  {NAME@SITE}  {NAME:.Nf}  (and combinations, in that order)
//   "{{" and "}}" are literal braces.

// The quantities are the deck's vocabulary (shadestep/vocabulary.hpp): one table for the
// placeholders, the trace and the formulas.
using Level = vocabulary::Level;
using Type = vocabulary::Type;
using QuantityInfo = vocabulary::Entry;

// The quantity a placeholder names (the vocabulary's, or a former placeholder spelling such as
// "depth"), or nullptr. A vertex name ("x1") sets *vertex_label.
const QuantityInfo* find_quantity(std::string_view name, int* vertex_label = nullptr);

struct Placeholder {
    const QuantityInfo* quantity = nullptr;
    int vertex = 0;       // a vertex quantity's label 1..3 ("x2": 2)
    int component = -1;   // 0..3, -1: the whole value
    std::string site;     // "", "p", "flat", "1", "2", "3"
    int decimals = -1;    // -1: default
};

// A text as literal pieces and placeholders.
struct Piece {
    bool is_placeholder = false;
    std::string literal;
    std::string source;  // the placeholder as written
    Placeholder placeholder;
};

// The checks below fail with an InputError holding the reason only (reason_only): the caller
// names the file and the place.
//
// Parses a placeholder's body ("Ip.r@1:.3f" without the braces).
Result<Placeholder> parse_placeholder(const std::string& body);
// Splits a text into literal pieces and placeholders.
Result<std::vector<Piece>> split_text(const std::string& text);
// The site a lighting placeholder uses ("" when it has none and none applies).
std::string effective_site(const Placeholder& p, const LessonStep& step);
// Can this step provide this placeholder? True, or why not.
Result<bool> check_available(const Placeholder& p, const LessonStep& step);

// A placeholder's value.
using Value = vocabulary::Value;
// The number as the lesson texts print it (format_number).
std::string number(double d, int decimals, Language lang);
// The value, or one of its components, as the text prints it.
std::string format_value(const Value& value, int component, int decimals, Language lang);
// The placeholder's value at the step's focus `at` (found by locate_focus), or why there is none
// (an InputError with its reason only: the caller names the file and place).
Result<Value> resolve(const Placeholder& p, const LessonStep& step, const Scene& scene, const Recording& rec,
                      const FocusTrace& at);

// lesson_claims.cpp: every number written in `literal_text` (the text without its placeholders)
// is covered by one of the claims: true, or the first that is not.
Result<bool> check_numbers(const std::string& literal_text, const std::vector<Claim>& claims);
// Validates one text of a step: placeholders parse, exist for this step, numbers are covered;
// fails at `where`.
void check_text(const std::string& text, const strict_json::Node& where, const LessonStep& step);

}  // namespace shadestep::lesson_detail
