// Every file the project writes goes to a temporary name in the same folder and is renamed
// over the target only when complete: an interrupted or failed write leaves no half-written file
// and the previous file intact. In core (plain POSIX file calls, no GL, no UI) because both ui/
// (the state file) and app/ (PNGs, traces, exports) write files: ui/ must not include app/.
#pragma once

#include "shadestep/error.hpp"

#include <filesystem>
#include <string_view>

namespace shadestep::io {

// Write `bytes` to `path` atomically. Errors name the path and the system's reason.
Result<bool> write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// Check that a file can be created in `dir` (exists, is a folder, is writable) before any work.
Result<bool> check_writable_dir(const std::filesystem::path& dir);

}  // namespace shadestep::io
