// SHADESTEP_GL=osmesa|egl: which headless OpenGL backend draws the reference. One executable
// links one backend (app/gl/CMakeLists.txt says why), so a build with both has two CLIs side by
// side: `shadestep` on the default backend (OSMesa where built, else EGL) and `shadestep-<other>`
// on the other. Each starts by calling follow_gl_choice(), which re-executes the sibling built
// for the backend SHADESTEP_GL names, so users and the window app only ever run `shadestep`.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace shadestep::cli {

// The backends this build has, the default first ("osmesa", "egl"), from CMake.
std::vector<std::string> built_gl_backends();
// The executable's file name for a backend: "shadestep" for the default, else "shadestep-<name>".
std::string cli_name_for(const std::string& backend);

// Reads SHADESTEP_GL. Unset, empty, or naming this executable's backend: returns nullopt (carry
// on here). Naming another built backend: execs its CLI beside this one with the same arguments
// (returns only if that fails: exit code 1 after a message). Naming anything else: a one-line
// message listing the built backends and exit code 2.
std::optional<int> follow_gl_choice(int argc, char** argv);

}  // namespace shadestep::cli
