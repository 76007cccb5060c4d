// The Okabe-Ito colour-blind-safe palette (Okabe & Ito, "Color Universal Design", 2008), and the
// colour of each shading method in it: the figures and the window use the same ones.
#pragma once

#include "figures/canvas.hpp"

#include "shadestep/scene.hpp"

namespace shadestep::fig {

namespace okabe_ito {
inline constexpr Color black{0, 0, 0};
inline constexpr Color orange{230, 159, 0};
inline constexpr Color sky_blue{86, 180, 233};
inline constexpr Color bluish_green{0, 158, 115};
inline constexpr Color yellow{240, 228, 66};
inline constexpr Color blue{0, 114, 178};
inline constexpr Color vermillion{213, 94, 0};
inline constexpr Color reddish_purple{204, 121, 167};
}  // namespace okabe_ito

// flat orange, Gouraud bluish green, Phong blue, colour (position) reddish purple.
inline Color method_color(Method m) {
    switch (m) {
        case Method::flat: return okabe_ito::orange;
        case Method::gouraud: return okabe_ito::bluish_green;
        case Method::phong: return okabe_ito::blue;
        case Method::color: return okabe_ito::reddish_purple;
    }
    return okabe_ito::black;
}
inline constexpr Color kOpenGlColor = okabe_ito::vermillion;  // OpenGL's image / reference curve
inline constexpr Color kScanlineColor = okabe_ito::blue;      // the scanline and points 4, 5
inline constexpr Color kPixelColor = okabe_ito::vermillion;   // pixel p
inline constexpr Color kInk{20, 20, 20};                      // outlines and text
inline constexpr Color kGrid{150, 150, 150};
inline constexpr Color kPaper{255, 255, 255};
inline constexpr Color kBoxFill{245, 245, 245};

}  // namespace shadestep::fig
