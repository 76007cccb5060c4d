// The readers' messages in the student's language. The core's readers give an InputError with
// an English reason (the CLI prints it as it is); the window and the page show error_line's
// instead: one line, the file by its own name (never an internal path such as /user/x.json),
// the place as line:column, the OBJ line or the JSON pointer, and the reason worded in pt-BR or
// en from a table of the readers' reason patterns (src/error_words.cpp). A reason the table does
// not know is shown in Portuguese as a general sentence (the place still says where), never in
// English.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/lesson.hpp"

#include <optional>
#include <string>

namespace shadestep::ui {

// "name:place: reason" in `lang` (the parts that are empty left out).
std::string error_line(const InputError& error, Language lang);
// The reason alone in `lang` (a reference's "unavailable" reason, a recording's limit), from the
// table, or in Portuguese a general sentence when the table does not know it.
std::string reason_words(const std::string& reason, Language lang);
// The table's wording of `reason`, or nothing when no pattern of the table matches it (tests).
std::optional<std::string> known_reason_words(const std::string& reason, Language lang);
// The name a message shows for `file`: its file name, and for a lesson's inline scene
// ("/dir/06.json:/steps/3/scene") the lesson's file name and that pointer.
std::string shown_file_name(const std::string& file);

}  // namespace shadestep::ui
