// A figure made of one image (the deck's own figures, drawn by OpenGL): its title line, the image
// as large as the figure allows (aspect kept, pixels as sharp squares), and a caption box, drawn
// with the same title and caption as the lesson figures so that SVG, PDF and PNG match them.
#pragma once

#include "figures/canvas.hpp"
#include "figures/figures.hpp"

#include <string>
#include <vector>

namespace shadestep::fig {

struct ImageFigure {
    const Framebuffer* image = nullptr;
    std::string title;                  // "": none
    std::vector<std::string> caption;   // empty: no caption box
};

void draw_image_figure(Canvas& canvas, const ImageFigure& figure, const FigureSize& size);

}  // namespace shadestep::fig
