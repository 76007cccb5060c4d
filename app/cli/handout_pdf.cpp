#include "handout_pdf.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace shadestep::cli {

namespace {

// A4 in points, its margins, and the type sizes.
constexpr double kPageWidth = 595.276, kPageHeight = 841.89, kMargin = 56;
constexpr double kTitleSize = 18, kHeadingSize = 13, kBodySize = 11, kNoteSize = 9;
constexpr double kLineGap = 1.35;   // line height / font size
constexpr double kBlockGap = 8;     // between blocks
constexpr double kRuleGap = 26;     // between the ruled lines of a writing space

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

struct PngSource {
    const std::string* bytes;
    std::size_t at = 0;
};
cairo_status_t read_png(void* closure, unsigned char* data, unsigned int length) {
    auto* src = static_cast<PngSource*>(closure);
    if (src->at + length > src->bytes->size()) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(data, src->bytes->data() + src->at, length);
    src->at += length;
    return CAIRO_STATUS_SUCCESS;
}

// Lays blocks out on pages: `y` is where the next line goes on the current page.
class Layout {
public:
    explicit Layout(cairo_t* cr) : cr_(cr) {}

    Result<bool> block(const PdfBlock& b, const PdfBlock* next) {
        switch (b.kind) {
            case PdfBlock::Kind::title: text(b.text, kTitleSize, true, 0.0); break;
            case PdfBlock::Kind::heading: {
                // Kept with what follows: the heading's lines and the next block's first part.
                const double need = height_of(b.text, kHeadingSize, true) + (next ? first_part_height(*next) : 0);
                if (y_ + need > kPageHeight - kMargin) new_page();
                text(b.text, kHeadingSize, true, 0.0);
                break;
            }
            case PdfBlock::Kind::paragraph: text(b.text, kBodySize, false, 0.0); break;
            case PdfBlock::Kind::note: text(b.text, kNoteSize, false, 0.35); break;
            case PdfBlock::Kind::image:
                if (Result<bool> r = image(b); !r) return r;
                break;
            case PdfBlock::Kind::writing_space: writing_space(b); break;
        }
        y_ += kBlockGap;
        return true;
    }

private:
    double width() const { return kPageWidth - 2 * kMargin; }

    void font(double size, bool bold) {
        cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr_, size);
    }
    double advance(const std::string& s) {
        cairo_text_extents_t e;
        cairo_text_extents(cr_, s.c_str(), &e);
        return e.x_advance;
    }
    // The lines of `text` at the current font: '\n' breaks, spaces wrap.
    std::vector<std::string> wrap(const std::string& text) {
        std::vector<std::string> out;
        std::istringstream paragraphs(text);
        for (std::string para; std::getline(paragraphs, para);) {
            std::string line;
            std::istringstream ws(para);
            for (std::string word; ws >> word;) {
                const std::string candidate = line.empty() ? word : line + " " + word;
                if (!line.empty() && advance(candidate) > width()) {
                    out.push_back(line);
                    line = word;
                } else {
                    line = candidate;
                }
            }
            out.push_back(line);
        }
        return out;
    }
    double height_of(const std::string& s, double size, bool bold) {
        font(size, bold);
        return double(wrap(s).size()) * size * kLineGap;
    }
    double first_part_height(const PdfBlock& b) {
        switch (b.kind) {
            case PdfBlock::Kind::image: return b.max_height;
            case PdfBlock::Kind::writing_space: return kRuleGap * 2;
            default: return 3 * kBodySize * kLineGap;  // a paragraph's first lines
        }
    }
    void new_page() {
        cairo_show_page(cr_);
        y_ = kMargin;
    }
    void text(const std::string& s, double size, bool bold, double grey) {
        font(size, bold);
        cairo_set_source_rgb(cr_, grey, grey, grey);
        for (const std::string& line : wrap(s)) {
            if (y_ + size * kLineGap > kPageHeight - kMargin) new_page();
            y_ += size * kLineGap;
            cairo_move_to(cr_, kMargin, y_ - size * (kLineGap - 1) - size * 0.2);
            cairo_show_text(cr_, line.c_str());
        }
    }
    Result<bool> image(const PdfBlock& b) {
        PngSource src{&b.png};
        cairo_surface_t* img = cairo_image_surface_create_from_png_stream(read_png, &src);
        if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(img);
            return reason_only("the figure is not a readable PNG");
        }
        const double iw = cairo_image_surface_get_width(img), ih = cairo_image_surface_get_height(img);
        const double k = std::min(width() / iw, b.max_height / ih);
        if (y_ + ih * k > kPageHeight - kMargin) new_page();
        cairo_save(cr_);
        cairo_translate(cr_, kMargin + (width() - iw * k) / 2, y_);
        cairo_scale(cr_, k, k);
        cairo_set_source_surface(cr_, img, 0, 0);
        cairo_rectangle(cr_, 0, 0, iw, ih);
        cairo_fill(cr_);
        cairo_restore(cr_);
        cairo_surface_destroy(img);
        y_ += ih * k;
        return true;
    }
    void writing_space(const PdfBlock& b) {
        const double need = kRuleGap * (b.lines + 1);
        if (y_ + need > kPageHeight - kMargin) new_page();
        font(kBodySize, true);
        cairo_set_source_rgb(cr_, 0, 0, 0);
        y_ += kBodySize * kLineGap;
        cairo_move_to(cr_, kMargin, y_);
        cairo_show_text(cr_, b.text.c_str());
        cairo_set_source_rgb(cr_, 0.6, 0.6, 0.6);
        cairo_set_line_width(cr_, 0.5);
        for (int i = 0; i < b.lines; ++i) {
            y_ += kRuleGap;
            cairo_move_to(cr_, kMargin, y_);
            cairo_line_to(cr_, kMargin + width(), y_);
            cairo_stroke(cr_);
        }
    }

    cairo_t* cr_;
    double y_ = kMargin;
};

}  // namespace

Result<std::string> render_pdf(const std::vector<PdfBlock>& blocks, const std::string& title) {
    std::string bytes;
    cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(append, &bytes, kPageWidth, kPageHeight);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title.c_str());
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "shadestep");
    cairo_t* cr = cairo_create(surface);
    Result<bool> drawn = true;
    {
        Layout layout(cr);
        for (std::size_t i = 0; i < blocks.size() && drawn; ++i)
            drawn = layout.block(blocks[i], i + 1 < blocks.size() ? &blocks[i + 1] : nullptr);
    }
    cairo_show_page(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    const cairo_status_t status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (!drawn) return drawn.error();
    if (status != CAIRO_STATUS_SUCCESS) return reason_only(std::string("cairo: ") + cairo_status_to_string(status));
    return bytes;
}

}  // namespace shadestep::cli
