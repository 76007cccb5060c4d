#include "figures/image_figure.hpp"

#include "figures/common.hpp"

#include <algorithm>

namespace shadestep::fig {

void draw_image_figure(Canvas& canvas, const ImageFigure& figure, const FigureSize& size) {
    canvas.fill_rect(Rect{0, 0, size.width, size.height}, kPaper);
    FigureInput in;  // no lesson: only the title and caption helpers are used
    in.title = figure.title;
    in.caption = !figure.caption.empty();
    Ctx x{canvas, in, size, {}};
    const double top = x.title();
    const double bottom = x.caption_box(figure.caption) - x.u() * 0.4;
    if (!figure.image || figure.image->width <= 0 || figure.image->height <= 0) return;
    const double m = x.u() * 0.8, w = size.width - 2 * m, h = std::max(1.0, bottom - top);
    const double k = std::min(w / figure.image->width, h / figure.image->height);
    const double iw = figure.image->width * k, ih = figure.image->height * k;
    canvas.image(*figure.image, Rect{m + (w - iw) / 2, top + (h - ih) / 2, iw, ih});
}

}  // namespace shadestep::fig
