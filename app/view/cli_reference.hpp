// The OpenGL reference for the window app: the window cannot link OSMesa (GLVND's libGL is
// already in), so it runs the CLI as a child process on the session's worker thread:
//   shadestep render SCENE.json --method gl-smooth|gl-flat|gl-phong|gl-phong-clamped|gl-vertex-color -o OUT.png
// and reads the PNG back.
#pragma once

#include "shadestep/ui/session.hpp"

#include <filesystem>
#include <string>

namespace shadestep::view {

// What to do without a window: the headless export renders the same UI into PNGs.
inline constexpr const char* kNoWindowHint =
    "without a window, export the figures headless: shadestep export [LESSON.json ...] --out DIR "
    "(or one image: shadestep render SCENE.json -o OUT.png)";

// The CLI's gl-* method for the scene's shading options, or why OpenGL has no twin for them.
Result<std::string> cli_gl_method(const Scene& scene);
ui::ReferenceRenderer cli_reference_renderer(const std::filesystem::path& cli);

}  // namespace shadestep::view
