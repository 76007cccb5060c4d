// Every key press reaches the app, however many share a millisecond.
//
// GLFW 3.3's X11 code drops a key press whose X timestamp is not later than the last reported
// press of the same key (x11_window.c, "HACK: Do not report the key press events duplicated by
// XIM"; applied whenever the window has an input context, which it has in any locale Xlib
// supports). The server stamps events in milliseconds, so presses that reach it within one
// millisecond share a timestamp and GLFW reports only the first: a burst from xdotool
// (`key --delay 0`, 40 Rights: 40 KeyPress events at the client with 11 or 12 distinct times;
// a bare GLFW window reported 9 to 17 of them), a clicker's repeated PageDown, or a loaded
// machine's queue. The duplicates that hack is for never reach the queue scanned here: an input
// method puts its copy back while GLFW's poll handles the original (and the local one's copy
// has keycode 0).
//
// So before each poll the window gives every queued KeyPress of a key a time later than that
// key's previous press, in the queue's order (KeyPressTimes), and GLFW then reports each one,
// with its release, in order. The queue is edited in place from XCheckIfEvent's predicate
// (which sees every queued event, including those it reads from the socket, and removes none):
// no event is taken out, reordered or copied.
#pragma once

#include <array>
#include <cstdint>

namespace shadestep::view {

// The time given to each key's presses: the server's, or one millisecond after that key's
// previous press when the server's is not later (X times are 32-bit milliseconds that wrap).
class KeyPressTimes {
public:
    std::uint32_t separate(unsigned keycode, std::uint32_t server_time) {
        if (keycode >= last_.size()) return server_time;
        std::uint32_t& last = last_[keycode];
        std::uint32_t t = server_time;
        if (last != 0 && std::int32_t(t - last) <= 0) t = last + 1;  // not later than the previous press
        if (t == 0) t = 1;  // GLFW takes 0 for "no press yet"
        last = t;
        return t;
    }

private:
    std::array<std::uint32_t, 256> last_{};  // per X keycode (8..255); 0 = none yet
};

// Window code (x11_key_times.cpp), just before glfwPollEvents: GLFW's X display's queued KeyPress events get
// separate times.
void separate_queued_key_presses(KeyPressTimes* times);

}  // namespace shadestep::view
