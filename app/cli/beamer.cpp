#include "beamer.hpp"

#include <cstdint>
#include <sstream>
#include <utility>

namespace shadestep::cli {

namespace {

// One UTF-8 code point from s at i (advancing i); a malformed byte reads as U+FFFD.
std::uint32_t next_code_point(std::string_view s, std::size_t& i) {
    const auto b = static_cast<unsigned char>(s[i]);
    int n = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
    if (n <= 0 || i + std::size_t(n) >= s.size()) return ++i, 0xFFFD;
    std::uint32_t cp = n == 0 ? b : n == 1 ? (b & 0x1F) : n == 2 ? (b & 0x0F) : (b & 0x07);
    for (int k = 1; k <= n; ++k) {
        const auto c = static_cast<unsigned char>(s[i + std::size_t(k)]);
        if ((c >> 6) != 0x2) return ++i, 0xFFFD;
        cp = (cp << 6) | (c & 0x3F);
    }
    i += std::size_t(n) + 1;
    return cp;
}

// Characters beyond Latin-1 that lessons use, as LaTeX (T1 and the kernel's textcomp symbols).
const char* symbol_for(std::uint32_t cp) {
    static const std::pair<std::uint32_t, const char*> table[] = {
        {0x00B7, "\\textperiodcentered{}"}, {0x2212, "\\textminus{}"}, {0x2014, "\\textemdash{}"},
        {0x2013, "\\textendash{}"}, {0x2192, "\\textrightarrow{}"}, {0x2190, "\\textleftarrow{}"},
        {0x00B2, "\\texttwosuperior{}"}, {0x00B3, "\\textthreesuperior{}"}, {0x00D7, "\\texttimes{}"},
        {0x2248, "\\ensuremath{\\approx}"}, {0x2264, "\\ensuremath{\\leq}"}, {0x2265, "\\ensuremath{\\geq}"},
        {0x2016, "\\textbardbl{}"}, {0x221A, "\\textsurd{}"}, {0x2032, "\\ensuremath{'}"},
        {0x201C, "\\textquotedblleft{}"}, {0x201D, "\\textquotedblright{}"}, {0x2018, "\\textquoteleft{}"},
        {0x2019, "\\textquoteright{}"}, {0x2026, "\\dots{}"}, {0x00B0, "\\textdegree{}"},
        {0x03B1, "\\ensuremath{\\alpha}"}, {0x03B8, "\\ensuremath{\\theta}"}, {0x03C0, "\\ensuremath{\\pi}"},
        {0x0394, "\\ensuremath{\\Delta}"}, {0x2202, "\\ensuremath{\\partial}"}, {0x221E, "\\ensuremath{\\infty}"},
        {0x2207, "\\ensuremath{\\nabla}"}, {0x22C5, "\\ensuremath{\\cdot}"}, {0x2225, "\\ensuremath{\\parallel}"},
    };
    for (const auto& [c, tex] : table)
        if (c == cp) return tex;
    return nullptr;
}

// A text inside a LaTeX comment: on one line, so that nothing of it leaves the comment.
std::string comment_text(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

// The figure's height: \shadestepfigureheight, less a line for each line a long caption takes
// beyond its first (about 100 characters to a line of \small text across a 16:9 frame).
std::string figure_height(const std::string& caption) {
    std::size_t chars = 0;
    for (const char c : caption) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // UTF-8 code points
    const std::size_t extra = chars == 0 ? 0 : (chars - 1) / 100;
    if (extra == 0) return "\\shadestepfigureheight";
    return "\\dimexpr\\shadestepfigureheight-" + std::to_string(extra) + "\\baselineskip\\relax";
}

// The frame caption's figure, one \includegraphics; the path is the export's own file name
// (lesson stem, step, kind: letters, digits and - . / only), written as it is.
void write_frame(std::ostringstream& out, const BeamerFrame& f) {
    out << "\\begin{frame}{" << latex_escape(f.title) << "}\n";
    // The figure's description, for whoever edits the deck: alternate text in the deck's PDF needs
    // accsupp or pdfcomment, which Debian's texlive-latex-recommended lacks; the figure's own PDF
    // carries it as its Subject, and the key numbers are in the caption when short.
    if (!f.description.empty()) out << "  % " << comment_text(f.description) << "\n";
    out << "  \\centering\n"
        << "  \\includegraphics[height=" << figure_height(f.caption) << ",width=\\linewidth,keepaspectratio]{" << f.figure << "}\n"
        << "  \\par\\smallskip{\\small " << latex_escape(f.caption) << "\\par}\n"
        << "\\end{frame}\n\n";
}

}  // namespace

std::string latex_escape(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        const char c = s[i];
        if (static_cast<unsigned char>(c) < 0x80) {
            ++i;
            switch (c) {
                case '&': case '%': case '$': case '#': case '_': case '{': case '}': out += '\\'; out += c; break;
                case '~': out += "\\textasciitilde{}"; break;
                case '^': out += "\\textasciicircum{}"; break;
                case '\\': out += "\\textbackslash{}"; break;
                case '\n': case '\r': case '\t': out += ' '; break;
                default:
                    if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7F) out += c;  // other control characters dropped
            }
            continue;
        }
        const std::size_t start = i;
        const std::uint32_t cp = next_code_point(s, i);
        if (cp >= 0xA0 && cp <= 0xFF && cp != 0xB7 && cp != 0xB2 && cp != 0xB3 && cp != 0xD7 && cp != 0xB0)
            out.append(s.substr(start, i - start));  // Latin-1 letters: UTF-8 input, T1 glyphs
        else if (const char* tex = symbol_for(cp))
            out += tex;
        else
            out += "?";  // no glyph in the deck's fonts: a mark instead of a compile error
    }
    return out;
}

std::string add_graphicspath(const std::filesystem::path& folder) {
    std::string dir = folder.generic_string();
    if (dir.empty() || dir.back() != '/') dir += '/';
    return "\\makeatletter\\providecommand*{\\Ginput@path}{}\\g@addto@macro\\Ginput@path{{" + dir + "}}\\makeatother\n";
}

std::string beamer_frames(const std::vector<BeamerFrame>& frames, Language lang, const std::filesystem::path& folder) {
    std::ostringstream out;
    out << "% shadestep: " << (lang == Language::pt ? "os quadros das lições" : "the lessons' frames")
        << ", one per step. \\input this file into a Beamer deck (16:9, \\usepackage{graphicx});\n"
        << "% the export folder is added to \\graphicspath. The figures' height is \\shadestepfigureheight\n"
        << "% (define your own before \\input to change it).\n"
        << "\\providecommand{\\shadestepfigureheight}{0.75\\textheight}\n" << add_graphicspath(folder) << "\n";
    std::string lesson;
    for (const BeamerFrame& f : frames) {
        if (f.lesson != lesson) {
            out << "\\section{" << latex_escape(f.lesson_title) << "}\n\n";
            lesson = f.lesson;
        }
        write_frame(out, f);
    }
    return out.str();
}

std::string beamer_deck(const std::vector<BeamerFrame>& frames, Language lang, const std::filesystem::path& folder) {
    const bool pt = lang == Language::pt;
    std::ostringstream out;
    out << "% shadestep: " << (pt ? "as lições em quadros Beamer" : "the lessons as Beamer frames")
        << ". Compile with pdflatex (from any folder).\n"
        << "\\documentclass[aspectratio=169,11pt]{beamer}\n"
        << "\\usepackage[T1]{fontenc}\n\\usepackage{lmodern}\n\\usepackage{graphicx}\n"
        << "\\setbeamertemplate{navigation symbols}{}\n"
        << "\\graphicspath{{./}}\n"
        << "\\begin{document}\n\n"
        << beamer_frames(frames, lang, folder) << "\\end{document}\n";
    return out.str();
}

std::string graphicspath_problem(const std::filesystem::path& folder) {
    for (const char c : folder.generic_string())
        if (std::string_view("%#{}\\^~$&\"").find(c) != std::string_view::npos || static_cast<unsigned char>(c) < 0x20)
            return std::string("the folder's path holds '") + c + "', which LaTeX's \\graphicspath cannot hold; export --beamer into another folder";
    return "";
}

std::string beamer_file_name(Language lang, bool frames_only) {
    return std::string(frames_only ? "frames-" : "slides-") + (lang == Language::pt ? "pt" : "en") + ".tex";
}

}  // namespace shadestep::cli
