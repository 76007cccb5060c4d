// JSON documents that are not scenes or lessons read as data (the window's scene document, the
// state file), through the same strict reader as scene and lesson files (core/src/strict_json):
// no comments, no trailing commas, no duplicate keys, numbers that fit a double, bounded nesting.
// Every failure is an InputError naming the file and its place ("3:17", or a JSON pointer); no
// exception leaves the core. A file that is not a JSON document at all (a folder, an OBJ mesh,
// a PNG) is named as what it is, with what to give instead.
#pragma once

#include "shadestep/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

namespace shadestep {

inline constexpr std::uintmax_t kMaxJsonDocumentBytes = 64u * 1024u * 1024u;  // as kMaxSceneFileBytes

// What `path` is when it cannot be a JSON document (a folder, an OBJ mesh, an image), with what
// to give instead ("is a folder, not a file; give a scene file (.json)"); "" when it may be one.
// `what` names the file wanted ("scene file"). read_json_object_file and load_scene say it.
std::string not_json_reason(const std::filesystem::path& path, const char* what);

// `text` as one JSON object; `file` names it in messages; `what` says what it should be
// ("scene file", "state file") in the message when it is not an object.
Result<nlohmann::json> parse_json_object(const std::string& text, const std::string& file, const char* what);
// The file's text as one JSON object (at most `max_bytes`).
Result<nlohmann::json> read_json_object_file(const std::filesystem::path& path, const char* what,
                                             std::uintmax_t max_bytes = kMaxJsonDocumentBytes);

}  // namespace shadestep
