#include "shadestep/ui/theme.hpp"

#include "figures/palette.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace shadestep::ui {

namespace {
constexpr std::uintmax_t kMaxFontBytes = 64u << 20;  // DejaVu is under 1 MB; a CJK font ~20 MB

std::uint32_t be32(const std::vector<char>& d, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(d[at + i]);
    return v;
}

// A font stb_truetype can be handed: an sfnt whose table directory and every table it lists lie
// inside the file, with the tables stb_truetype reads. (stb_truetype trusts the directory and
// reads out of bounds on a file whose directory is garbage.) Version tags: TrueType 0x00010000
// or 'true', OpenType 'OTTO'; a collection ('ttcf') is checked through its first font.
bool looks_like_font(const std::vector<char>& d) {
    if (d.size() < 12) return false;
    auto tag_at = [&](std::size_t at, const char* t) { return std::memcmp(d.data() + at, t, 4) == 0; };
    std::size_t font = 0;
    if (tag_at(0, "ttcf")) {
        if (d.size() < 16 || be32(d, 8) == 0) return false;
        font = be32(d, 12);
        if (font > d.size() - 12) return false;
    }
    if (!(tag_at(font, "\x00\x01\x00\x00") || tag_at(font, "true") || tag_at(font, "OTTO"))) return false;
    const std::size_t tables = (static_cast<unsigned char>(d[font + 4]) << 8) | static_cast<unsigned char>(d[font + 5]);
    if (tables == 0 || font + 12 + 16 * tables > d.size()) return false;
    bool cmap = false, head = false, hhea = false, hmtx = false, maxp = false, glyf = false, loca = false, cff = false;
    for (std::size_t i = 0; i < tables; ++i) {
        const std::size_t rec = font + 12 + 16 * i;
        const std::uint64_t offset = be32(d, rec + 8), length = be32(d, rec + 12);
        if (offset + length > d.size()) return false;
        cmap = cmap || tag_at(rec, "cmap");
        head = head || tag_at(rec, "head");
        hhea = hhea || tag_at(rec, "hhea");
        hmtx = hmtx || tag_at(rec, "hmtx");
        maxp = maxp || tag_at(rec, "maxp");
        glyf = glyf || tag_at(rec, "glyf");
        loca = loca || tag_at(rec, "loca");
        cff = cff || tag_at(rec, "CFF ");
    }
    return cmap && head && hhea && hmtx && maxp && ((glyf && loca) || cff);
}
}  // namespace

std::uint32_t method_color(Method method) {
    const fig::Color c = fig::method_color(method);
    return IM_COL32(c.r, c.g, c.b, c.a);
}

std::string build_fonts(const FontOptions& o) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const float px = o.base_size * (o.scale < 1.0f ? 1.0f : (o.scale > 3.0f ? 3.0f : o.scale));
    std::string warning;
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    // Latin-1 (Portuguese accents), Greek (Σ), punctuation (—), arrows and maths (−, ≤): the lessons' text.
    static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2190, 0x22FF, 0};
    cfg.GlyphRanges = kRanges;
    auto fallback = [&](const std::string& why, const char* what, float size) {
        warning += std::string(warning.empty() ? "" : "; ") + what + " font " + why + ": using ImGui's built-in font";
        ImFontConfig d;
        d.SizePixels = std::max(13.0f, 13.0f * (size / 16.0f));
        io.Fonts->AddFontDefault(&d);
    };
    // Read and check the file here: ImGui asserts on a file it cannot open, and stb_truetype on
    // data that is no font at all.
    auto add = [&](const std::string& path, const char* what, float size) {
        std::error_code ec;
        if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return fallback(path + " not found", what, size);
        const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
        if (ec || bytes < 64 || bytes > kMaxFontBytes) {
            return fallback(path + (ec ? " unreadable" : " has an implausible size (" + std::to_string(bytes) + " bytes)"), what, size);
        }
        std::ifstream in(path, std::ios::binary);
        std::vector<char> data(static_cast<std::size_t>(bytes));
        if (!in.read(data.data(), std::streamsize(bytes))) return fallback(path + " unreadable", what, size);
        if (!looks_like_font(data)) return fallback(path + " is not a TrueType/OpenType font", what, size);
        // The atlas owns (and frees with IM_FREE) the copy it is given.
        void* owned = IM_ALLOC(data.size());
        std::memcpy(owned, data.data(), data.size());
        if (io.Fonts->AddFontFromMemoryTTF(owned, int(data.size()), size, &cfg) == nullptr) {
            fallback(path + " was rejected by ImGui", what, size);
        }
    };
    add(o.sans, "UI", px);
    // Formulas in the mono font, a little smaller: their aligned columns fit the inspector.
    add(o.mono, "formula", std::round(px * (o.scale >= 2.0f ? 0.72f : o.scale > 1.0f ? 0.8f : 0.9f)));
    if (!io.Fonts->Build()) {
        // A font whose tables stb_truetype cannot use: start over with the built-in font alone.
        io.Fonts->Clear();
        fallback(o.sans + " / " + o.mono + " could not be built", "UI and formula", px);
        ImFontConfig d;
        d.SizePixels = std::max(13.0f, 13.0f * (px / 16.0f));
        io.Fonts->AddFontDefault(&d);
        io.Fonts->Build();
    }
    return warning;
}

ImFont* formula_font() {
    ImGuiIO& io = ImGui::GetIO();
    if (io.Fonts->Fonts.Size > 1) return io.Fonts->Fonts[1];
    return ImGui::GetFont();
}

void apply_theme(bool presentation, float scale) {
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    if (presentation) {
        ImGui::StyleColorsLight(&style);
        ImVec4* c = style.Colors;
        c[ImGuiCol_Text] = ImVec4(0, 0, 0, 1);
        c[ImGuiCol_TextDisabled] = ImVec4(0.25f, 0.25f, 0.25f, 1);
        c[ImGuiCol_WindowBg] = ImVec4(1, 1, 1, 1);
        c[ImGuiCol_ChildBg] = ImVec4(1, 1, 1, 1);
        c[ImGuiCol_FrameBg] = ImVec4(0.90f, 0.90f, 0.90f, 1);
        c[ImGuiCol_Border] = ImVec4(0.35f, 0.35f, 0.35f, 1);
        c[ImGuiCol_TitleBg] = ImVec4(0.80f, 0.80f, 0.80f, 1);
        c[ImGuiCol_TitleBgActive] = ImVec4(0.70f, 0.70f, 0.70f, 1);
        c[ImGuiCol_Button] = ImVec4(0.80f, 0.85f, 0.95f, 1);
        c[ImGuiCol_ButtonHovered] = ImVec4(0.65f, 0.75f, 0.95f, 1);
        c[ImGuiCol_PlotHistogram] = ImVec4(0.0f, 0.25f, 0.70f, 1);  // headings
        style.WindowBorderSize = 2.0f;
        style.FrameBorderSize = 1.0f;
    } else {
        ImGui::StyleColorsDark(&style);
        style.Colors[ImGuiCol_PlotHistogram] = ImVec4(0.45f, 0.75f, 1.0f, 1);
        style.Colors[ImGuiCol_WindowBg] = ImVec4(0.10f, 0.10f, 0.11f, 1);
    }
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.ScaleAllSizes(scale < 1.0f ? 1.0f : scale);
}

std::vector<std::pair<std::size_t, std::size_t>> wrap_at_spaces(std::string_view text, float width,
                                                                const std::function<float(std::string_view)>& measure) {
    std::vector<std::pair<std::size_t, std::size_t>> lines;
    std::size_t para = 0;
    while (para <= text.size()) {
        std::size_t para_end = text.find('\n', para);
        if (para_end == std::string_view::npos) para_end = text.size();
        std::size_t line = para, end = para;  // the line so far: [line, end)
        std::size_t at = para;
        while (at < para_end) {
            std::size_t word_end = text.find(' ', at);
            if (word_end == std::string_view::npos || word_end > para_end) word_end = para_end;
            if (end > line && measure(text.substr(line, word_end - line)) > width) {
                lines.emplace_back(line, end);  // the word goes to the next line
                line = at;
            }
            end = word_end;
            at = word_end + 1;
        }
        lines.emplace_back(line, end);
        if (para_end == text.size()) break;
        para = para_end + 1;
    }
    return lines;
}

void WrappedText(std::string_view text) {
    const float width = ImGui::GetContentRegionAvail().x;
    const auto measure = [](std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; };
    for (const auto& [a, b] : wrap_at_spaces(text, width > 0 ? width : 1e30f, measure))
        ImGui::TextUnformatted(text.data() + a, text.data() + b);
}

void WrappedTextF(const char* format, ...) {
    char buf[2048];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    WrappedText(buf);
}

}  // namespace shadestep::ui
