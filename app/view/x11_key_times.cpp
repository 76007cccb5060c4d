#include "x11_key_times.hpp"

#include <X11/Xlib.h>

// GLFW's X display, from libglfw (glfw3native.h declares it, but that header also wants
// Xrandr.h, a package of its own that nothing else here needs).
extern "C" Display* glfwGetX11Display(void);

namespace shadestep::view {

namespace {

// XCheckIfEvent's predicate: every queued event passes through here in order; none is taken.
Bool separate_one(Display* /*display*/, XEvent* event, XPointer arg) {
    if (event->type == KeyPress && event->xkey.keycode != 0) {
        auto* times = reinterpret_cast<KeyPressTimes*>(arg);
        event->xkey.time = times->separate(event->xkey.keycode, std::uint32_t(event->xkey.time));
    }
    return False;
}

}  // namespace

void separate_queued_key_presses(KeyPressTimes* times) {
    Display* display = glfwGetX11Display();
    if (display == nullptr) return;
    XEvent none;
    XCheckIfEvent(display, &none, separate_one, reinterpret_cast<XPointer>(times));
}

}  // namespace shadestep::view
