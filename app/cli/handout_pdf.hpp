// A printed handout as a PDF (Cairo, DejaVu Sans embedded): a list of blocks laid out top to
// bottom on A4 pages, paragraphs wrapped at spaces and split between pages by lines, a heading
// kept on the page of what follows it, images scaled to the text width, and ruled space to write.
// Text is drawn as text (pdftotext reads it back), never interpreted: a lesson's `<script>` or
// `\input` is printed as those characters.
#pragma once

#include "shadestep/error.hpp"

#include <string>
#include <utility>
#include <vector>

namespace shadestep::cli {

struct PdfBlock {
    enum class Kind {
        title,          // the document's heading, large and bold
        heading,        // an exercise's heading, bold; kept with the next block
        paragraph,      // body text; '\n' breaks a line
        note,           // smaller grey text (a figure's note, the seed line)
        image,          // `png`, scaled to the text width (at most `max_height` points high)
        writing_space,  // `lines` ruled lines to write on, with `text` as its label
    };
    Kind kind = Kind::paragraph;
    std::string text;
    std::string png;          // image: the PNG's bytes
    double max_height = 300;  // image: points
    int lines = 0;            // writing_space

    static PdfBlock text_block(Kind kind, std::string text) {
        PdfBlock b;
        b.kind = kind;
        b.text = std::move(text);
        return b;
    }
    static PdfBlock image_block(std::string png, double max_height) {
        PdfBlock b;
        b.kind = Kind::image;
        b.png = std::move(png);
        b.max_height = max_height;
        return b;
    }
    static PdfBlock space_block(std::string label, int lines) {
        PdfBlock b = text_block(Kind::writing_space, std::move(label));
        b.lines = lines;
        return b;
    }
};

// The PDF's bytes; `title` goes in its metadata. Bad PNG bytes are an error (the reason only).
Result<std::string> render_pdf(const std::vector<PdfBlock>& blocks, const std::string& title);

}  // namespace shadestep::cli
