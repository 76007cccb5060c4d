// A start-up error in a window of its own: launched from the desktop menu
// (packaging/shadestep.desktop runs `shadestep view --error-window %f`) nobody reads stderr, so
// a lesson or state file that does not open, or a bad option, is shown in a small GLFW + ImGui
// window titled "shadestep: error" ("shadestep: erro") with the message and an OK button (Enter,
// Esc or closing the window also end it). The message still goes to stderr first.
#pragma once

#include "shadestep/lesson.hpp"

#include <string>

namespace shadestep::view {

// Blocks until the user dismisses it. Needs glfwInit() done; does nothing when no window opens.
void show_error_window(const std::string& message, Language lang);

}  // namespace shadestep::view
