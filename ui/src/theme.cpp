#include "shadestep/ui/theme.hpp"

#include "figures/palette.hpp"
#include "shadestep/ui/formulas.hpp"  // localized

#include <imgui.h>
#include <imgui_internal.h>  // TempInputIsActive, RenderTextClipped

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

void PushWidgetScale(float factor) {
    ImGui::SetWindowFontScale(factor);
    if (factor == 1.0f) return;
    const ImGuiStyle& st = ImGui::GetStyle();
    ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(st.FramePadding.x * factor, st.FramePadding.y * factor));
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(st.ItemSpacing.x * factor, st.ItemSpacing.y * factor));
    ImGui::PushStyleVar(ImGuiStyleVar_ItemInnerSpacing, ImVec2(st.ItemInnerSpacing.x * factor, st.ItemInnerSpacing.y * factor));
}

void PopWidgetScale(float factor) {
    if (factor != 1.0f) ImGui::PopStyleVar(3);
    ImGui::SetWindowFontScale(1.0f);
}

bool WrappedCollapsingHeader(const char* label, int flags) {
    const char* end = ImGui::FindRenderedTextEnd(label);
    const ImGuiStyle& st = ImGui::GetStyle();
    const float arrow = ImGui::GetFontSize() + st.FramePadding.x * 3.0f;  // ImGui's: padding, arrow, padding
    if (ImGui::CalcTextSize(label, end).x + arrow + st.FramePadding.x <= ImGui::GetContentRegionAvail().x)
        return ImGui::CollapsingHeader(label, flags);
    // The same id as the plain header's ("###x" when the label has one), no visible label.
    const char* id = std::strstr(label, "###");
    const std::string hidden = id != nullptr ? std::string(id) : "###" + std::string(label);
    const float x = ImGui::GetCursorPosX();
    const bool open = ImGui::CollapsingHeader(hidden.c_str(), flags);
    ImGui::SameLine(x + arrow);
    WrappedText(std::string_view(label, std::size_t(end - label)));
    return open;
}

void SameLineIfFits(float width) {
    // Decided before SameLine, from the last item's right edge: SameLine then NewLine would leave
    // ImGui's NewLine recording the cursor after SameLine (the last item's end plus the item
    // spacing) as content, so a row whose last item ends within one spacing of the edge made the
    // window that much wider than itself (it scrolled sideways by up to ItemSpacing.x: 8 px at
    // 1x, 24 px at 3x).
    const float right = ImGui::GetCursorScreenPos().x + ImGui::GetContentRegionAvail().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

void DimWrappedText(std::string_view text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    WrappedText(text);
    ImGui::PopStyleColor();
}

void TipWrapped(std::string_view text) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text.data(), text.data() + text.size());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

void OneLineBadge(std::string_view text, float factor) {
    const float full = ImGui::GetFontSize();  // the window's font size at its font scale
    const float avail = ImGui::GetContentRegionAvail().x;
    const float natural = ImGui::CalcTextSize(text.data(), text.data() + text.size()).x / full;  // width per pixel of size
    float size = std::floor(full * factor);
    const float pad_of = 0.35f;  // padding in font sizes
    // Smaller until it fits on one line (never under 10 px: then the panel's edge clips it).
    while (size > 10.0f && size * (natural + 2.0f * pad_of) > avail) size -= 1.0f;
    const float pad = std::round(size * pad_of);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const ImVec2 box(std::min(avail, std::ceil(size * natural) + 2.0f * pad), size + pad);
    ImGui::Dummy(box);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(at, ImVec2(at.x + box.x, at.y + box.y), ImGui::GetColorU32(ImGuiCol_PlotHistogram), pad * 0.6f);
    dl->AddText(ImGui::GetFont(), size, ImVec2(at.x + pad, at.y + std::floor(pad * 0.5f)), IM_COL32(0, 0, 0, 255), text.data(),
                text.data() + text.size());
}

namespace {

// `widget` (one slider or drag labelled `label`, width CalcItemWidth()) with its value drawn by
// `lang`'s rules: ImGui's value text is hidden (a transparent text colour draws no glyph), then
// the localized text is drawn centred in the frame and the visible part of the label after it.
template <class Widget>
bool localized_value(Language lang, const char* label, const char* format, const float& value, Widget widget) {
    if (lang == Language::en) return widget();
    const ImGuiID id = ImGui::GetID(label);
    if (ImGui::TempInputIsActive(id)) return widget();  // typing: ImGui's text field
    const float frame_w = ImGui::CalcItemWidth();
    ImVec4 hidden = ImGui::GetStyleColorVec4(ImGuiCol_Text);
    hidden.w = 0.0f;
    ImGui::PushStyleColor(ImGuiCol_Text, hidden);
    const bool edited = widget();
    ImGui::PopStyleColor();
    if (!ImGui::IsItemVisible()) return edited;
    char buf[64];
    std::snprintf(buf, sizeof buf, format, double(value));
    const std::string text = localized(buf, lang);
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 max(min.x + frame_w, min.y + ImGui::GetFrameHeight());
    ImGui::RenderTextClipped(min, max, text.c_str(), nullptr, nullptr, ImVec2(0.5f, 0.5f));
    const char* label_end = ImGui::FindRenderedTextEnd(label);
    if (label_end != label) {
        const ImGuiStyle& st = ImGui::GetStyle();
        ImGui::RenderText(ImVec2(max.x + st.ItemInnerSpacing.x, min.y + st.FramePadding.y), label, label_end);
    }
    return edited;
}

}  // namespace

bool LocalizedSliderFloat(Language lang, const char* label, float* v, float v_min, float v_max, const char* format, int flags) {
    return localized_value(lang, label, format, *v, [&] { return ImGui::SliderFloat(label, v, v_min, v_max, format, flags); });
}

bool LocalizedDragFloat(Language lang, const char* label, float* v, float speed, float v_min, float v_max, const char* format) {
    return localized_value(lang, label, format, *v, [&] { return ImGui::DragFloat(label, v, speed, v_min, v_max, format); });
}

namespace {

// A widget group's label after it, as ImGui draws one ("##" and what follows it hidden).
void trailing_label(const char* label) {
    const char* label_end = ImGui::FindRenderedTextEnd(label);
    if (label_end == label) return;
    ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextEx(label, label_end);
}

// Three localized drags in ImGui's DragFloat3 layout, the i-th with format `formats[i]`.
bool drag3(Language lang, const char* label, float v[3], float speed, float v_min, float v_max, const char* const* formats) {
    bool edited = false;
    const ImGuiStyle& st = ImGui::GetStyle();
    ImGui::BeginGroup();
    ImGui::PushID(label);
    ImGui::PushMultiItemsWidths(3, ImGui::CalcItemWidth());
    for (int i = 0; i < 3; ++i) {
        ImGui::PushID(i);
        if (i > 0) ImGui::SameLine(0, st.ItemInnerSpacing.x);
        edited |= LocalizedDragFloat(lang, "##v", &v[i], speed, v_min, v_max, formats[i]);
        ImGui::PopID();
        ImGui::PopItemWidth();
    }
    ImGui::PopID();
    trailing_label(label);
    ImGui::EndGroup();
    return edited;
}

}  // namespace

bool LocalizedDragFloat3(Language lang, const char* label, float v[3], float speed, float v_min, float v_max, const char* format) {
    const char* const formats[3] = {format, format, format};
    return drag3(lang, label, v, speed, v_min, v_max, formats);
}

bool LocalizedColorEdit3(Language lang, const char* label, float rgb[3]) {
    const ImGuiStyle& st = ImGui::GetStyle();
    const float swatch = ImGui::GetFrameHeight();
    ImGui::BeginGroup();
    ImGui::PushID(label);
    ImGui::PushItemWidth(std::max(1.0f, ImGui::CalcItemWidth() - swatch - st.ItemInnerSpacing.x));
    // The channel prefixes when three fields have room for them (as ImGui's ColorEdit3 decides),
    // else the bare values, else two decimals.
    const float one = (ImGui::CalcItemWidth() - st.ItemInnerSpacing.x * 2.0f) / 3.0f - st.FramePadding.x * 2.0f;
    const char* const prefixed[3] = {"R:%0.3f", "G:%0.3f", "B:%0.3f"};
    const char* const bare[3] = {"%0.3f", "%0.3f", "%0.3f"};
    const char* const short2[3] = {"%0.2f", "%0.2f", "%0.2f"};
    const char* const* formats = one >= ImGui::CalcTextSize("M:0,000").x ? prefixed : one >= ImGui::CalcTextSize("0,000").x ? bare : short2;
    const bool edited = drag3(lang, "##rgb", rgb, 1.0f / 255.0f, 0.0f, 1.0f, formats);
    ImGui::PopItemWidth();
    ImGui::SameLine(0, st.ItemInnerSpacing.x);
    ImGui::ColorButton("##swatch", ImVec4(rgb[0], rgb[1], rgb[2], 1.0f), ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                       ImVec2(swatch, swatch));
    ImGui::PopID();
    trailing_label(label);
    ImGui::EndGroup();
    return edited;
}

}  // namespace shadestep::ui
