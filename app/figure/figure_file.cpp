#include "figure_file.hpp"

#include "png.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

namespace shadestep::figure {

namespace {

using fig::Color;
using fig::Font;
using fig::Point;
using fig::Rect;
using fig::Stroke;
using fig::TextStyle;

const char* family(const Font& f) { return f.mono ? "DejaVu Sans Mono" : "DejaVu Sans"; }

// Text is measured and set with the font's own advances (hint metrics off) on every surface: an
// image surface rounds each glyph's advance to whole pixels by default, a PDF or an SVG viewer
// does not, so a line laid out for the PNG ran wider in the PDF and the SVG (out of its box).
void select_font(cairo_t* cr, const Font& f) {
    cairo_select_font_face(cr, family(f), f.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                           f.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, f.size);
    cairo_font_options_t* o = cairo_font_options_create();
    cairo_get_font_options(cr, o);
    cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
    cairo_set_font_options(cr, o);
    cairo_font_options_destroy(o);
}

// Text metrics from Cairo (DejaVu through fontconfig), for both canvases.
class Metrics {
public:
    Metrics() : surface_(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1)), cr_(cairo_create(surface_)) {}
    ~Metrics() {
        cairo_destroy(cr_);
        cairo_surface_destroy(surface_);
    }
    Metrics(const Metrics&) = delete;
    Metrics& operator=(const Metrics&) = delete;
    double width(std::string_view s, const Font& f) {
        select_font(cr_, f);
        cairo_text_extents_t e;
        const std::string z(s);
        cairo_text_extents(cr_, z.c_str(), &e);
        return e.x_advance;
    }
    cairo_font_extents_t extents(const Font& f) {
        select_font(cr_, f);
        cairo_font_extents_t e;
        cairo_font_extents(cr_, &e);
        return e;
    }

private:
    cairo_surface_t* surface_;
    cairo_t* cr_;
};

// The baseline-left point of a text aligned as `style` says.
Point baseline_point(Metrics& m, Point at, std::string_view s, const TextStyle& style, bool anchor_x) {
    const cairo_font_extents_t fe = m.extents(style.font);
    double y = at.y;
    switch (style.v) {
        case fig::VAlign::top: y += fe.ascent; break;
        case fig::VAlign::middle: y += (fe.ascent - fe.descent) / 2; break;
        case fig::VAlign::baseline: break;
        case fig::VAlign::bottom: y -= fe.descent; break;
    }
    double x = at.x;
    if (anchor_x) {
        const double w = m.width(s, style.font);
        if (style.h == fig::HAlign::center) x -= w / 2;
        if (style.h == fig::HAlign::right) x -= w;
    }
    return {x, y};
}

class CairoCanvas final : public fig::Canvas {
public:
    explicit CairoCanvas(cairo_t* cr) : cr_(cr) {}
    void polyline(std::span<const Point> pts, const Stroke& s, bool closed) override {
        if (pts.size() < 2) return;
        cairo_new_path(cr_);
        cairo_move_to(cr_, pts[0].x, pts[0].y);
        for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i].x, pts[i].y);
        if (closed) cairo_close_path(cr_);
        stroke(s);
    }
    void fill_polygon(std::span<const Point> pts, Color c) override {
        if (pts.size() < 3) return;
        cairo_new_path(cr_);
        cairo_move_to(cr_, pts[0].x, pts[0].y);
        for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i].x, pts[i].y);
        cairo_close_path(cr_);
        color(c);
        cairo_fill(cr_);
    }
    void circle(Point c, double r, const Color* fill, const Stroke* s) override {
        cairo_new_path(cr_);
        cairo_arc(cr_, c.x, c.y, r, 0, 2 * M_PI);
        if (fill) {
            color(*fill);
            if (s) cairo_fill_preserve(cr_);
            else cairo_fill(cr_);
        }
        if (s) stroke(*s);
    }
    void text(Point at, std::string_view s, const TextStyle& style) override {
        const Point p = baseline_point(metrics_, at, s, style, true);
        select_font(cr_, style.font);
        color(style.color);
        cairo_move_to(cr_, p.x, p.y);
        const std::string z(s);
        cairo_show_text(cr_, z.c_str());
    }
    double text_width(std::string_view s, const Font& f) override { return metrics_.width(s, f); }
    double ascent(const Font& f) override { return metrics_.extents(f).ascent; }
    double descent(const Font& f) override { return metrics_.extents(f).descent; }
    void image(const Framebuffer& img, Rect dest) override {
        if (img.width <= 0 || img.height <= 0) return;
        cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width, img.height);
        cairo_surface_flush(s);
        unsigned char* data = cairo_image_surface_get_data(s);
        const int stride = cairo_image_surface_get_stride(s);
        for (int y = 0; y < img.height; ++y) {
            auto* row = reinterpret_cast<std::uint32_t*>(data + std::ptrdiff_t(y) * stride);
            for (int x = 0; x < img.width; ++x) {
                const Rgba8 c = img.at(x, img.height - 1 - y);
                row[x] = 0xFF000000u | std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b;
            }
        }
        cairo_surface_mark_dirty(s);
        cairo_save(cr_);
        cairo_translate(cr_, dest.x, dest.y);
        cairo_scale(cr_, dest.w / img.width, dest.h / img.height);
        cairo_set_source_surface(cr_, s, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_NEAREST);
        cairo_rectangle(cr_, 0, 0, img.width, img.height);
        cairo_fill(cr_);
        cairo_restore(cr_);
        cairo_surface_destroy(s);
    }
    void push_clip(Rect r) override {
        cairo_save(cr_);
        cairo_rectangle(cr_, r.x, r.y, r.w, r.h);
        cairo_clip(cr_);
    }
    void pop_clip() override { cairo_restore(cr_); }

private:
    void color(Color c) { cairo_set_source_rgba(cr_, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0); }
    void stroke(const Stroke& s) {
        color(s.color);
        cairo_set_line_width(cr_, s.width);
        cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
        cairo_set_line_cap(cr_, s.dashed ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
        const double dash[2] = {s.width * 4, s.width * 3};
        cairo_set_dash(cr_, dash, s.dashed ? 2 : 0, 0);
        cairo_stroke(cr_);
    }
    cairo_t* cr_;
    Metrics metrics_;
};

std::string hex(Color c) {
    char b[8];
    std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
    return b;
}
std::string n(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    std::string s = b;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}
std::string xml(std::string_view s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}
std::string base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = unsigned(static_cast<unsigned char>(in[i])) << 16 | unsigned(static_cast<unsigned char>(in[i + 1])) << 8 |
                           static_cast<unsigned char>(in[i + 2]);
        out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
    }
    if (i < in.size()) {
        unsigned v = unsigned(static_cast<unsigned char>(in[i])) << 16;
        if (i + 1 < in.size()) v |= unsigned(static_cast<unsigned char>(in[i + 1])) << 8;
        out += k[v >> 18], out += k[(v >> 12) & 63];
        out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// SVG with real text: every string of the figure is one <text> element.
class SvgCanvas final : public fig::Canvas {
public:
    SvgCanvas(const fig::FigureSize& size, const FigureMeta& meta) {
        const bool desc = !meta.description.empty();
        out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                "xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\""
             << n(size.width) << "\" height=\"" << n(size.height) << "\" viewBox=\"0 0 " << n(size.width) << " " << n(size.height)
             << "\" role=\"img\" aria-labelledby=\"figure-title" << (desc ? " figure-desc" : "") << "\">\n<title id=\"figure-title\">"
             << xml(meta.title) << "</title>\n";
        if (desc) out_ << "<desc id=\"figure-desc\">" << xml(meta.description) << "</desc>\n";
    }
    std::string finish() {
        while (open_groups_-- > 0) out_ << "</g>\n";
        out_ << "</svg>\n";
        return out_.str();
    }
    void polyline(std::span<const Point> pts, const Stroke& s, bool closed) override {
        if (pts.size() < 2) return;
        out_ << (closed ? "<polygon" : "<polyline") << " points=\"" << points(pts) << "\" fill=\"none\"" << stroke(s) << "/>\n";
    }
    void fill_polygon(std::span<const Point> pts, Color c) override {
        if (pts.size() < 3) return;
        out_ << "<polygon points=\"" << points(pts) << "\"" << fill(c) << "/>\n";
    }
    void circle(Point c, double r, const Color* f, const Stroke* s) override {
        out_ << "<circle cx=\"" << n(c.x) << "\" cy=\"" << n(c.y) << "\" r=\"" << n(r) << "\"" << (f ? fill(*f) : " fill=\"none\"")
             << (s ? stroke(*s) : "") << "/>\n";
    }
    void text(Point at, std::string_view s, const TextStyle& st) override {
        const Point p = baseline_point(metrics_, at, s, st, false);
        const char* anchor = st.h == fig::HAlign::left ? "start" : st.h == fig::HAlign::center ? "middle" : "end";
        out_ << "<text x=\"" << n(p.x) << "\" y=\"" << n(p.y) << "\" font-family=\""
             << (st.font.mono ? "DejaVu Sans Mono, monospace" : "DejaVu Sans, Verdana, sans-serif") << "\" font-size=\"" << n(st.font.size)
             << "\"" << (st.font.bold ? " font-weight=\"bold\"" : "") << (st.font.italic ? " font-style=\"italic\"" : "")
             << " text-anchor=\"" << anchor << "\"" << fill(st.color) << " xml:space=\"preserve\">" << xml(s) << "</text>\n";
    }
    double text_width(std::string_view s, const Font& f) override { return metrics_.width(s, f); }
    double ascent(const Font& f) override { return metrics_.extents(f).ascent; }
    double descent(const Font& f) override { return metrics_.extents(f).descent; }
    void image(const Framebuffer& img, Rect d) override {
        out_ << "<image x=\"" << n(d.x) << "\" y=\"" << n(d.y) << "\" width=\"" << n(d.w) << "\" height=\"" << n(d.h)
             << "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated;image-rendering:crisp-edges\" "
                "xlink:href=\"data:image/png;base64,"
             << base64(io::encode_png(img)) << "\"/>\n";
    }
    void push_clip(Rect r) override {
        const int id = ++clips_;
        out_ << "<clipPath id=\"c" << id << "\"><rect x=\"" << n(r.x) << "\" y=\"" << n(r.y) << "\" width=\"" << n(r.w)
             << "\" height=\"" << n(r.h) << "\"/></clipPath>\n<g clip-path=\"url(#c" << id << ")\">\n";
        ++open_groups_;
    }
    void pop_clip() override {
        if (open_groups_ > 0) {
            out_ << "</g>\n";
            --open_groups_;
        }
    }
    void begin_group(std::string_view name) override {
        out_ << "<g class=\"" << xml(name) << "\">\n";
        ++open_groups_;
    }
    void end_group() override { pop_clip(); }

private:
    static std::string points(std::span<const Point> pts) {
        std::string s;
        for (const Point& p : pts) s += n(p.x) + "," + n(p.y) + " ";
        if (!s.empty()) s.pop_back();
        return s;
    }
    static std::string fill(Color c) {
        std::string s = " fill=\"" + hex(c) + "\"";
        if (c.a != 255) s += " fill-opacity=\"" + n(c.a / 255.0) + "\"";
        return s;
    }
    static std::string stroke(const Stroke& s) {
        std::string o = " stroke=\"" + hex(s.color) + "\" stroke-width=\"" + n(s.width) + "\" stroke-linejoin=\"round\"";
        o += s.dashed ? " stroke-dasharray=\"" + n(s.width * 4) + " " + n(s.width * 3) + "\"" : " stroke-linecap=\"round\"";
        if (s.color.a != 255) o += " stroke-opacity=\"" + n(s.color.a / 255.0) + "\"";
        return o;
    }
    std::ostringstream out_;
    Metrics metrics_;
    int clips_ = 0, open_groups_ = 0;
};

// Records every primitive (Item) instead of drawing it; text measured with the same metrics.
class RecordingCanvas final : public fig::Canvas {
public:
    std::vector<Item> items;
    void polyline(std::span<const Point> pts, const Stroke& s, bool closed) override {
        Item it = base(Item::Kind::polyline, pts);
        it.closed = closed, it.dashed = s.dashed;
        items.push_back(it);
    }
    void fill_polygon(std::span<const Point> pts, Color) override { items.push_back(base(Item::Kind::polygon, pts)); }
    void circle(Point c, double r, const Color*, const Stroke*) override {
        Item it;
        it.kind = Item::Kind::circle, it.group = group();
        it.points = {c};
        it.box = Rect{c.x - r, c.y - r, 2 * r, 2 * r};
        items.push_back(it);
    }
    void text(Point at, std::string_view s, const TextStyle& style) override {
        const Point p = baseline_point(metrics_, at, s, style, true);
        const cairo_font_extents_t fe = metrics_.extents(style.font);
        Item it;
        it.kind = Item::Kind::text, it.group = group(), it.text = std::string(s);
        it.box = Rect{p.x, p.y - fe.ascent, metrics_.width(s, style.font), fe.ascent + fe.descent};
        items.push_back(it);
    }
    double text_width(std::string_view s, const Font& f) override { return metrics_.width(s, f); }
    double ascent(const Font& f) override { return metrics_.extents(f).ascent; }
    double descent(const Font& f) override { return metrics_.extents(f).descent; }
    void image(const Framebuffer&, Rect dest) override {
        Item it;
        it.kind = Item::Kind::image, it.group = group(), it.box = dest;
        items.push_back(it);
    }
    void push_clip(Rect) override { groups_.push_back(std::nullopt); }
    void pop_clip() override {
        if (!groups_.empty()) groups_.pop_back();
    }
    void begin_group(std::string_view name) override { groups_.push_back(std::string(name)); }
    void end_group() override { pop_clip(); }

private:
    std::string group() const {
        for (auto it = groups_.rbegin(); it != groups_.rend(); ++it)
            if (*it) return **it;
        return "";
    }
    Item base(Item::Kind k, std::span<const Point> pts) const {
        Item it;
        it.kind = k, it.group = group();
        it.points.assign(pts.begin(), pts.end());
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        for (const Point& p : pts) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
        if (!pts.empty()) it.box = Rect{x0, y0, x1 - x0, y1 - y0};
        return it;
    }
    Metrics metrics_;
    std::vector<std::optional<std::string>> groups_;  // nullopt: a clip
};

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

}  // namespace

const char* to_string(Format f) {
    switch (f) {
        case Format::svg: return "svg";
        case Format::pdf: return "pdf";
        case Format::png: return "png";
    }
    return "";
}

Result<Format> parse_format(const std::string& name) {
    for (Format f : {Format::svg, Format::pdf, Format::png})
        if (name == to_string(f)) return f;
    return reason_only("expected svg, pdf or png, got '" + name + "'");
}

Result<Format> format_from_path(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext.size() > 1)
        if (Result<Format> f = parse_format(ext.substr(1)); f) return f;
    return reason_only("the extension must be .svg, .pdf or .png");
}

Result<std::vector<Item>> record_figure(const fig::FigureSize&, const DrawFn& draw) {
    RecordingCanvas canvas;
    if (Result<bool> r = draw(canvas); !r) return r.error();
    return std::move(canvas.items);
}

Result<std::string> render_figure(Format format, const fig::FigureSize& size, const std::string& title, const DrawFn& draw) {
    return render_figure(format, size, FigureMeta{title, ""}, draw);
}

Result<std::string> render_figure(Format format, const fig::FigureSize& size, const FigureMeta& meta, const DrawFn& draw) {
    std::string bytes;
    if (format == Format::svg) {
        SvgCanvas canvas(size, meta);
        if (Result<bool> r = draw(canvas); !r) return r.error();
        return canvas.finish();
    }
    cairo_surface_t* surface = nullptr;
    if (format == Format::pdf) {
        const double k = size.pdf_points_per_unit;
        surface = cairo_pdf_surface_create_for_stream(append, &bytes, size.width * k, size.height * k);
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, meta.title.c_str());
        if (!meta.description.empty()) cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT, meta.description.c_str());
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "shadestep");
    } else {
        surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(std::lround(size.width)), int(std::lround(size.height)));
    }
    cairo_t* cr = cairo_create(surface);
    if (format == Format::pdf) cairo_scale(cr, size.pdf_points_per_unit, size.pdf_points_per_unit);
    Result<bool> drawn = true;
    {
        CairoCanvas canvas(cr);
        drawn = draw(canvas);
    }
    cairo_destroy(cr);
    if (drawn && format == Format::png) cairo_surface_write_to_png_stream(surface, append, &bytes);
    cairo_surface_finish(surface);
    const cairo_status_t status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (!drawn) return drawn.error();
    if (status != CAIRO_STATUS_SUCCESS) return reason_only(std::string("cairo: ") + cairo_status_to_string(status));
    return bytes;
}

}  // namespace shadestep::figure
