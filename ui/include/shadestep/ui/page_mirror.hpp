// What a page around the workspace (app/web) shows outside its canvas, from the same state the
// workspace draws: the text a screen reader reads (the step's title and text, the lesson's
// progress, the inspector's key values at the step's pixel in the deck's names) and the place an
// address names (lesson, step, language, tab, pixel), read and written. Plain strings: no ImGui
// call, no window; the page inserts them as text, never as markup.
#pragma once

#include "shadestep/ui/app_state.hpp"
#include "shadestep/ui/lesson_panel.hpp"
#include "shadestep/ui/session.hpp"

#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::ui {

struct PageMirror {
    std::string lang;      // the page's <html lang>: "pt-BR" or "en"
    std::string title;     // "lesson title: step title" (a bare scene: its file name)
    std::string text;      // the step's text, placeholders filled ("Rendering the step..." meanwhile)
    std::string progress;  // "Lesson 6 of 17 (06-...json), step 3 of 5"
    std::string pixel;     // the step's pixel: I4, I5, w4, Ip (Gouraud), N4, N5, Np, N.L, Ip (Phong)...
    // The page's labels in the language: its buttons and the canvas's accessible name.
    std::string open_label, copy_link_label, png_label, canvas_name;
};

// The mirror of what the workspace shows now. What an open exercise hides (player.concealment)
// prints "?", as in the inspector.
PageMirror page_mirror(const LessonPlayer& player, const Session& session, const ViewState& view);

// The inspector's key values at one pixel of a recording, one line: "Pixel p (x, y), recording
// step k of n, Gouraud: I4 = (...); I5 = (...); w4 = ...; Ip = (...); rgba8 = (...)".
std::string pixel_line(const Recording& rec, std::size_t step, Language lang, const Concealment* hidden);

// A place an address names: ?lesson=06&step=3&lang=pt&tab=compare&pixel=8,4 (the parameters
// already decoded). lesson: a catalog file whose name is it or starts with "it-" ("06"), step:
// the lesson's step from 1, lang: pt or en, tab: step, compare or mach, pixel: image x,y.
struct PagePlace {
    std::filesystem::path lesson;           // the lesson to open ("" = none loads)
    std::size_t step = 0;                   // its step, from 0
    bool named = false;                     // the address names a lesson or a step
    std::optional<Language> lang;
    std::optional<Tab> tab;
    std::optional<std::array<int, 2>> pixel;
    std::string message;                    // what was wrong, one line ("" = nothing)
};
// Every bad or unknown value gives the nearest valid place (an unknown lesson: `current`; a step
// out of range: the nearest end; a bad language, tab or pixel: left as they are) and is named in
// `message`, in `lang` (the address's language when it names a good one). `current`: the lesson
// the page would open without the address (the saved one, else the first).
PagePlace read_place(const std::map<std::string, std::string>& query, const std::vector<LessonEntry>& catalog,
                     const std::filesystem::path& current, Language lang);

// The address's query for what is shown ("lesson=06&step=3&lang=pt&tab=compare&pixel=8,4"):
// pixel when the step is a pixel other than the lesson step's own, or a clicked miss.
std::string place_query(const LessonPlayer& player, const Session& session, const ViewState& view);

// The pixel an address names, selected as a click selects it (the recording's step that writes
// it, the inspector's explanation of a miss); a pixel outside the image is moved to its nearest
// pixel and the returned message says so ("" = none).
std::string select_pixel(int x, int y, const Traced& traced, ViewState* view);

}  // namespace shadestep::ui
