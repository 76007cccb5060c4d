// The window app's main loop: GLFW window, ImGui glfw + OpenGL 3 backends, the workspace.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace shadestep::view {

struct ViewOptions {
    std::filesystem::path scene;        // a scene or a lesson; "" = the state file's lesson or scene, else the first lesson
    bool fullscreen = false;            // start fullscreen
    float scale = 0.0f;                 // 1..3 (0: the state file's or 1)
    bool presentation = false;          // start in presentation mode
    bool clicker = false;               // clicker mode: PageDown / PageUp step the lesson, B or . blank the screen
    std::filesystem::path state;        // state file: loaded at start when it exists, S saves to it
    std::filesystem::path screenshot;   // write the back buffer of the last frame here and exit
    std::filesystem::path screenshot_dir = ".";  // where F12 saves screenshots
    int frames = 0;                     // frames to run before exiting (with --screenshot or --frame-times)
    std::string keys;                   // "Right,Right,Space": injected one per frame through the key handler
    bool frame_times = false;           // print frame-time statistics at exit
    bool drag_light = false;            // move the light control every frame (a simulated drag, for timing)
    bool paced = false;                 // --frames runs start a frame every 1/60 s, as a 60 Hz display's
                                        // vsync would (default: back to back, a stress test)
    bool no_preview = false;            // for timing: a large scene's image lands with its recording, not
                                        // before it
    bool error_window = false;          // a start-up error also in a window (the desktop entry's: no terminal)
    int frame_delay_ms = 0;             // tests: each frame sleeps this long after its work, as a loaded
                                        // machine's frames run late (the keys of a burst pile up in one poll)
    int width = 0, height = 0;          // window size (--size); 0: the remembered size, else 1280x800,
                                        // either within the monitor's work area
};

// Returns the process exit code (0 ok, 1 failure, 2 bad input or no display).
int run_view(const ViewOptions& options);

}  // namespace shadestep::view
