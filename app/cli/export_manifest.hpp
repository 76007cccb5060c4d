// What an export folder holds, so that exporting lessons one at a time into the same folder keeps
// every lesson: DIR/shadestep-export.json lists every entry index.html, figures.tex and the Beamer
// decks are made of (a lesson's head, a step's narrative, each figure), rewritten atomically by
// each export; re-exporting a lesson (or a step, or one kind of figure) replaces only its entries.
#pragma once

#include "beamer.hpp"

#include "shadestep/error.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadestep::cli {

inline constexpr const char* kManifestName = "shadestep-export.json";

struct ManifestEntry {
    std::string lesson;             // the lesson's stem, or "deck" (the deck's own figures)
    int step = 0;                   // 1..: the step; 0: the lesson's head (title, summary, handouts)
    std::string kind;               // "" : the step's narrative or the lesson's head; else the figure kind
    int order = 0;                  // the figure's place among its step's figures
    std::string lang;               // "pt" / "en": the language it was drawn in
    std::string html, tex;          // its part of index.html and figures.tex
    std::optional<BeamerFrame> frame;  // a figure's frame (PDF or PNG drawn)
};

// What a new export replaces: a whole lesson (step 0), a step (kind ""), or one kind in a step.
struct ManifestScope {
    std::string lesson;
    int step = 0;
    std::string kind;
};

// The folder's manifest (none yet: empty). A manifest that is not shadestep's, or malformed,
// is an error naming the file and the place.
Result<std::vector<ManifestEntry>> read_manifest(const std::filesystem::path& folder);
// `old` without what `scopes` cover and without the keys of `fresh`, plus `fresh`, in the
// teaching order: the deck's figures, then lessons by file name, steps, head, narrative, figures.
std::vector<ManifestEntry> merge_manifest(std::vector<ManifestEntry> old, const std::vector<ManifestScope>& scopes,
                                          std::vector<ManifestEntry> fresh);
std::string manifest_json(const std::vector<ManifestEntry>& entries);
// One frame per lesson step in `lang` (its first figure), in order.
std::vector<BeamerFrame> manifest_frames(const std::vector<ManifestEntry>& entries, const std::string& lang);

}  // namespace shadestep::cli
