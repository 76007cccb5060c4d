#include "shadestep/ui/inspector.hpp"

#include "shadestep/ui/stepping.hpp"
#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/theme.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace shadestep::ui {

void FormulaLineText(std::string_view text) {
    const float width = ImGui::GetContentRegionAvail().x;
    const auto measure = [](std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; };
    if (width <= 0 || measure(text) <= width) {
        ImGui::TextUnformatted(text.data(), text.data() + text.size());
        return;
    }
    // The line's own indent, kept by its continuations, plus two spaces.
    std::size_t lead = 0;
    while (lead < text.size() && text[lead] == ' ') ++lead;
    const std::string indent(lead + 2, ' ');
    // Pieces: the line's columns (separated by three spaces or more) each on a line; a column that
    // still does not fit is cut before each " = " (each "= ..." on its own line).
    std::vector<std::string> columns;
    std::size_t from = lead;
    for (std::size_t at = text.find("   ", lead); at != std::string_view::npos; at = text.find("   ", from)) {
        if (at > from) columns.emplace_back(text.substr(from, at - from));
        from = text.find_first_not_of(' ', at);
        if (from == std::string_view::npos) break;
    }
    if (from != std::string_view::npos && from < text.size()) columns.emplace_back(text.substr(from));
    std::vector<std::string> pieces;
    for (const std::string& col : columns) {
        if (measure(std::string(lead, ' ') + col) <= width) {
            pieces.push_back(col);
            continue;
        }
        std::size_t f = 0;
        for (std::size_t at = col.find(" = "); at != std::string::npos; at = col.find(" = ", at + 3)) {
            if (at > f) pieces.push_back(col.substr(f, at - f));
            f = at + 1;  // the next piece starts at its "="
        }
        pieces.push_back(col.substr(f));
    }
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        // A column starts at the line's indent, an "= ..." piece under it, indented.
        const bool result = pieces[i].rfind("= ", 0) == 0;
        const std::string piece = (result ? indent : std::string(lead, ' ')) + pieces[i];
        const std::string cont = indent + "  ";
        bool first = true;
        // Narrower by the continuation's indent, so that the continued lines fit too.
        for (const auto& [a, b] : wrap_at_spaces(piece, std::max(width * 0.5f, width - measure(cont)), measure)) {
            const std::string l = (first ? std::string() : cont) + piece.substr(a, b - a);
            ImGui::TextUnformatted(l.c_str());
            first = false;
        }
    }
}

void LocalizedText(Language lang, const char* format, ...) {
    char buf[2048];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    FormulaLineText(localized(buf, lang));
}

namespace {

// The words of a line (runs of characters between spaces).
std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t at = text.find_first_not_of(' '); at != std::string::npos; at = text.find_first_not_of(' ', at)) {
        const std::size_t end = std::min(text.find(' ', at), text.size());
        out.push_back(text.substr(at, end - at));
        at = end;
    }
    return out;
}

// A term table row (formulas.cpp: the padded name, ":  ", then r, g and b): its name, ':' left
// out, and its three values (the line's last three words). False: not a row.
bool term_row(const std::string& text, std::string* name, std::array<std::string, 3>* values) {
    const std::vector<std::string> w = words(text);
    if (w.size() < 4 || w[w.size() - 4].empty() || w[w.size() - 4].back() != ':') return false;
    for (std::size_t c = 0; c < 3; ++c) (*values)[c] = w[w.size() - 3 + c];
    name->clear();
    for (std::size_t k = 0; k + 3 < w.size(); ++k) *name += (k > 0 ? " " : "") + w[k];
    name->pop_back();  // the ':' (formulas.cpp pads the name before it)
    while (!name->empty() && name->back() == ' ') name->pop_back();
    return !name->empty();
}

// The illumination model's term table (formulas.cpp: a note line "term  R  G  B", then a
// channel line per term) from formula[i], laid out to fit the panel: three value columns as wide
// as their widest number, each header letter over its column, the names in the room left (wrapped
// there; when the values take nearly all the width, each name on a line of its own above them).
// The header is one line at any width. Returns the lines drawn; 0: formula[i] is not the table.
std::size_t TermTable(const Formula& formula, std::size_t i, Language lang) {
    const std::vector<std::string> head = words(localized(formula[i].text, lang));
    if (formula[i].kind != LineKind::note || head.size() != 4 || head[0] != tr(lang, Text::f_term) || head[1] != "R" || head[2] != "G" ||
        head[3] != "B")
        return 0;
    struct Row {
        std::string name;
        std::array<std::string, 3> values;
    };
    std::vector<Row> rows;
    for (std::size_t k = i + 1; k < formula.size() && formula[k].kind == LineKind::channel; ++k) {
        Row r;
        if (!term_row(localized(formula[k].text, lang), &r.name, &r.values)) break;
        rows.push_back(std::move(r));
    }
    const auto measure = [](std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; };
    const float avail = ImGui::GetContentRegionAvail().x, gap = measure("  ");
    std::array<float, 3> width{};
    for (std::size_t c = 0; c < 3; ++c) {
        width[c] = measure(head[c + 1]);
        for (const Row& r : rows) width[c] = std::max(width[c], measure(r.values[c]));
    }
    const float values = width[0] + width[1] + width[2] + 2.0f * gap;
    // The names' column: the room left, unless that is under a quarter of the panel.
    const bool beside = avail - values - gap >= std::max(avail * 0.25f, measure(head[0]));
    const float x0 = ImGui::GetCursorPosX();
    const float names = beside ? avail - values - gap : std::max(measure(head[0]) + gap, measure("  "));
    std::array<float, 3> at{};  // where each value column starts (the window's x, as SameLine takes it)
    at[0] = x0 + (beside ? names + gap : names);
    at[1] = at[0] + width[0] + gap;
    at[2] = at[1] + width[1] + gap;
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextUnformatted(head[0].c_str());
    for (std::size_t c = 0; c < 3; ++c) {
        ImGui::SameLine(at[c]);
        ImGui::TextUnformatted(head[c + 1].c_str());
    }
    ImGui::PopStyleColor();
    for (const Row& r : rows) {
        const std::string name = r.name + ":";
        const auto lines = wrap_at_spaces(name, beside ? names : avail, measure);
        for (std::size_t l = 0; l < lines.size(); ++l) {
            const std::string piece = (l > 0 ? "  " : "") + name.substr(lines[l].first, lines[l].second - lines[l].first);
            ImGui::TextUnformatted(piece.c_str());
            if (beside && l == 0)
                for (std::size_t c = 0; c < 3; ++c) {
                    ImGui::SameLine(at[c]);
                    ImGui::TextUnformatted(r.values[c].c_str());
                }
        }
        if (!beside) {
            ImGui::SetCursorPosX(at[0]);
            ImGui::TextUnformatted(r.values[0].c_str());
            for (std::size_t c = 1; c < 3; ++c) {
                ImGui::SameLine(at[c]);
                ImGui::TextUnformatted(r.values[c].c_str());
            }
        }
    }
    return 1 + rows.size();
}

}  // namespace

void FormulaText(const Formula& formula, Language lang) {
    const ImVec4 accent = ImGui::GetStyleColorVec4(ImGuiCol_PlotHistogram);
    const ImVec4 dim = ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled);
    ImGui::PushFont(formula_font());
    for (std::size_t i = 0; i < formula.size(); ++i) {
        if (const std::size_t drawn = TermTable(formula, i, lang)) {
            i += drawn - 1;
            continue;
        }
        const FormulaLine& l = formula[i];
        const std::string text = localized(l.text, lang);
        switch (l.kind) {
            case LineKind::heading:
                ImGui::Spacing();
                ImGui::PushStyleColor(ImGuiCol_Text, accent);
                WrappedText(text);
                ImGui::PopStyleColor();
                break;
            case LineKind::note:
                ImGui::PushStyleColor(ImGuiCol_Text, dim);
                WrappedText(text);
                ImGui::PopStyleColor();
                break;
            default: FormulaLineText(text); break;
        }
    }
    ImGui::PopFont();
}

void VectorDiagram(const Illumination& lit, float side, Language lang) {
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(side, side));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, ImVec2(p0.x + side, p0.y + side), ImGui::GetColorU32(ImGuiCol_FrameBg), 4.0f);
    if (lit.lights.empty()) return;
    // The drawing plane: N straight up; the horizontal axis is L's part perpendicular to N,
    // so N and L are drawn true; V and H are projected onto that plane.
    glm::vec3 n = lit.N;
    const float nl = glm::length(n);
    if (nl < 1e-6f) {
        dl->AddText(ImVec2(p0.x + 6, p0.y + 6), ImGui::GetColorU32(ImGuiCol_Text), "N = 0");
        return;
    }
    n /= nl;
    const LightTerms& l = lit.lights[0];
    glm::vec3 u = l.L - glm::dot(l.L, n) * n;
    if (glm::length(u) < 1e-6f) u = glm::vec3(1, 0, 0) - n.x * n;
    if (glm::length(u) < 1e-6f) u = glm::vec3(0, 1, 0) - n.y * n;
    u = glm::normalize(u);
    const ImVec2 o(p0.x + side / 2, p0.y + side - ImGui::GetFontSize() * 1.6f);
    const float r = std::min(side * 0.42f, (o.y - p0.y) - ImGui::GetFontSize() * 1.2f);
    auto to2 = [&](glm::vec3 v) { return ImVec2(o.x + glm::dot(v, u) * r, o.y - glm::dot(v, n) * r); };
    dl->AddLine(ImVec2(p0.x + side * 0.08f, o.y), ImVec2(p0.x + side * 0.92f, o.y), ImGui::GetColorU32(ImGuiCol_TextDisabled), 2.0f);
    struct Arrow {
        glm::vec3 v;
        const char* name;
        ImU32 col;
    };
    const Arrow arrows[] = {{n, "N", IM_COL32(30, 30, 30, 255)},
                            {l.L, "L", IM_COL32(230, 150, 0, 255)},
                            {lit.V, "V", IM_COL32(0, 120, 220, 255)},
                            {l.H, "H", IM_COL32(200, 0, 120, 255)}};
    const float w = std::max(2.0f, side / 70.0f);
    for (const Arrow& a : arrows) {
        const ImVec2 e = to2(a.v);
        dl->AddLine(o, e, a.col, w);
        dl->AddCircleFilled(e, w * 1.6f, a.col);
        const float dx = e.x - o.x, dy = e.y - o.y;
        const float len = std::max(1.0f, std::sqrt(dx * dx + dy * dy));
        const ImVec2 ts = ImGui::CalcTextSize(a.name);
        dl->AddText(ImVec2(e.x + dx / len * ts.y * 0.8f - ts.x / 2, e.y + dy / len * ts.y * 0.8f - ts.y / 2), a.col, a.name);
    }
    const std::string t = localized("N.L " + num(l.N_dot_L) + "  N.H " + num(l.N_dot_H), lang);
    dl->AddText(ImVec2(p0.x + 6, o.y + 4), ImGui::GetColorU32(ImGuiCol_Text), t.c_str());
}

namespace {

// Dim text with the numbers as `lang` writes them, broken to the panel.
void DimText(Language lang, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void DimText(Language lang, const char* fmt, ...) {
    char buf[2048];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    FormulaLineText(localized(buf, lang));
    ImGui::PopStyleColor();
}

// A pixel step's points 4 and 5 in one line, always in view (the derivation is folded below):
// I4 and I5 (Gouraud, colour), N4 and N5 (Phong); flat interpolates nothing.
void points_4_5_summary(const Recording& rec, std::uint32_t scanline, Language lang, const Concealment* hidden) {
    if (rec.method == Method::flat) return;
    const ScanlineTrace sl = rec.scanline(scanline);
    const bool normals = rec.method == Method::phong;
    const glm::vec3 a = normals ? sl.p4.N : glm::vec3(sl.p4.I), b = normals ? sl.p5.N : glm::vec3(sl.p5.I);
    const std::string q = normals ? "N" : "I";
    using vocabulary::Name;
    const auto shown = [&](Name id, const glm::vec3& v) { return hidden != nullptr && hidden->hides(id) ? std::string("?") : vec(v); };
    ImGui::PushFont(formula_font());
    FormulaLineText(localized(q + "4 = " + shown(normals ? Name::N4 : Name::I4, a) + "   " + q + "5 = " + shown(normals ? Name::N5 : Name::I5, b), lang));
    ImGui::PopFont();
}

bool averaged_normals(const SceneControls& c) {
    if (c.mesh_type == "deck-triangle") return false;
    return c.normals == NormalOption::average || c.normals == NormalOption::area_weighted ||
           c.normals == NormalOption::angle_weighted;
}

void lighting_section(const Recording& rec, const Illumination& lit, const InspectorView& view, Language lang,
                      const Concealment* hidden = nullptr, const std::string& site = "") {
    FormulaText(lighting_formula(rec, lit, lang, hidden, site), lang);
    if (view.show_diagram) {
        const float side = std::min(ImGui::GetContentRegionAvail().x, ImGui::GetFontSize() * 12.0f);
        VectorDiagram(lit, std::max(side, 80.0f), lang);
    }
}

// The Gaussian programs' own normals (deck-vertex, deck-face): calculateNormal at the vertex (or
// its cell), then the deck's averaged N_V over the same point's faces for comparison.
void deck_normal_section(const InspectorData& d, const WindowVertex& v, const std::string& eye_normal) {
    const Mesh& mesh = d.scene->mesh;
    if (v.label == 0 || v.mesh_vertex >= mesh.vertices.size()) return;
    const Vertex& mv = mesh.vertices[v.mesh_vertex];
    const int size = d.controls.mesh_size;
    const std::optional<GaussianPoint> at = gaussian_point_of(size, mv.position);
    if (!at) return;
    GaussianPoint source = *at;
    if (d.controls.normals == NormalOption::deck_face) {
        // Four vertices per cell in drawing order: cell c = (i-1) size + (j-1) gave the normal.
        const auto cell = static_cast<int>(v.mesh_vertex / 4);
        source = GaussianPoint{cell / std::max(size, 1) + 1, cell % std::max(size, 1) + 1};
    }
    FormulaText(deck_normal_formula(deck_calculate_normal_at(size, source), d.controls.normals, *at, mv.normal, d.lang), d.lang);
    const VertexNormalExplain avg = explain_vertex_normal(mesh, mv.position, NormalOption::average);
    DimWrappedText(tr(d.lang, Text::deck_normal_comparison));
    FormulaText(vertex_normal_formula(avg, NormalOption::average, d.lang), d.lang);
    const float lu = glm::length(mv.normal), la = glm::length(avg.N_V);
    if (lu > 0 && la > 0) {
        const double c = std::clamp(double(glm::dot(mv.normal, avg.N_V)) / (double(lu) * double(la)), -1.0, 1.0);
        DimText(d.lang, tr(d.lang, Text::normal_angle), num(std::acos(c) * 180.0 / 3.14159265358979323846).c_str());
    }
    DimText(d.lang, tr(d.lang, Text::object_space_note), eye_normal.c_str());
}

// `hidden`: the open exercise's Concealment when this is its polygon (a vertex's normal may be the answer).
void vertex_normal_section(const InspectorData& d, const WindowVertex& v, const Concealment* hidden) {
    if (d.scene == nullptr) return;
    const std::string eye_normal =
        hidden != nullptr && hidden->hides(vocabulary::Name::vertex_N, vertex_name(v)) ? std::string("?") : vec(v.N);
    const Mesh& mesh = d.scene->mesh;
    if (d.controls.is_gaussian && (d.controls.normals == NormalOption::deck_vertex || d.controls.normals == NormalOption::deck_face)) {
        deck_normal_section(d, v, eye_normal);
        return;
    }
    if (!averaged_normals(d.controls)) {
        ImGui::Spacing();
        DimText(d.lang, tr(d.lang, Text::vertex_normal_given),
                            d.controls.mesh_type == "deck-triangle" ? tr(d.lang, Text::normals_given) : to_string(d.controls.normals));
        LocalizedText(d.lang, tr(d.lang, Text::normal_eye_space), eye_normal.c_str());
        return;
    }
    if (v.label == 0 || v.mesh_vertex >= mesh.vertices.size()) return;
    const std::uint32_t position = mesh.vertices[v.mesh_vertex].position;
    FormulaText(vertex_normal_formula(explain_vertex_normal(mesh, position, d.controls.normals), d.controls.normals, d.lang), d.lang);
    DimText(d.lang, tr(d.lang, Text::object_space_note), eye_normal.c_str());
}

// A click that no step answers: outside the image, or on a pixel no polygon covers.
std::string pick_miss_text(const PixelPick& p, const Framebuffer& image, Language lang) {
    if (!p.in_image) return format(tr(lang, Text::pick_outside_image), p.x, p.y, image.width, image.height);
    const Rgba8 c = image.at(p.x, p.y);
    return format(tr(lang, Text::pick_outside_polygons), p.x, p.y, c.r, c.g, c.b);
}

void notice_text(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_PlotHistogram));
    WrappedText(text);
    ImGui::PopStyleColor();
}

}  // namespace

void KeyboardScroll(int* lines, float* scroll_y) {
    if (*lines != 0) {
        ImGui::SetScrollY(std::clamp(ImGui::GetScrollY() + float(*lines) * ImGui::GetTextLineHeightWithSpacing(), 0.0f, ImGui::GetScrollMaxY()));
        *lines = 0;
    }
    *scroll_y = ImGui::GetScrollY();
}

// What the pixel's history depends on, cheaply: the pixel, the image there, the viewport, the
// method and the mesh's positions (a dragged vertex moves one).
std::uint64_t history_key(const Scene& scene, const Framebuffer& image, int x, int y) {
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&](const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    const int xy[2] = {x, y};
    mix(xy, sizeof xy);
    if (x >= 0 && y >= 0 && x < image.width && y < image.height) {
        const std::size_t i = image.index(x, y);
        mix(&image.color[i], sizeof(Rgba8));
        mix(&image.depth[i], sizeof(std::uint32_t));
    }
    mix(&scene.viewport, sizeof scene.viewport);
    mix(&scene.shading.method, sizeof scene.shading.method);
    mix(scene.mesh.positions.data(), scene.mesh.positions.size() * sizeof(glm::vec3));
    return h;
}

std::string polygon_label(const PixelHistoryEntry& e, Language lang) {
    std::string s = format(tr(lang, Text::history_polygon), unsigned(e.source_polygon));
    if (e.fan != 0) s += "." + std::to_string(e.fan);
    return s;
}

// The edge's vertices as the deck names them: "1-2", one vertex "3" (made by clipping: "c").
std::string edge_label(const PixelHistoryEntry& e) {
    const auto name = [&](std::uint16_t i) { return vertex_name(e.vertices[i]); };
    return e.edge->a == e.edge->b ? name(e.edge->a) : name(e.edge->a) + "-" + name(e.edge->b);
}

std::string plane_list(unsigned planes, Language lang) {
    static constexpr const char* kPt[6] = {"direita", "esquerda", "topo", "base", "near", "far"};
    static constexpr const char* kEn[6] = {"right", "left", "top", "bottom", "near", "far"};
    std::string out;
    for (int i = 0; i < 6; ++i)
        if (planes & (1u << i)) out += (out.empty() ? "" : ", ") + std::string(lang == Language::pt ? kPt[i] : kEn[i]);
    return out;
}

// One polygon of the history in a line or two.
void history_entry_text(const PixelHistory& h, const PixelHistoryEntry& e, Language lang) {
    const std::string who = polygon_label(e, lang);
    const std::optional<EdgeTest>& t = e.edge;
    switch (e.outcome) {
        case PixelOutcome::drawn:
            LocalizedText(lang, tr(lang, Text::history_drawn), who.c_str(), e.z, e.depth24, e.stored24);
            if (t && t->side == EdgeSide::left) LocalizedText(lang, tr(lang, Text::history_on_left), edge_label(e).c_str());
            if (t && t->side == EdgeSide::bottom) LocalizedText(lang, tr(lang, Text::history_on_bottom), edge_label(e).c_str());
            if (e.last_written) DimText(lang, "%s", tr(lang, Text::history_image));
            return;
        case PixelOutcome::depth_failed:
            LocalizedText(lang, tr(lang, Text::history_depth_failed), who.c_str(), e.depth24, e.stored24);
            return;
        case PixelOutcome::culled: LocalizedText(lang, tr(lang, Text::history_culled), who.c_str(), plane_list(e.planes, lang).c_str()); return;
        case PixelOutcome::zero_area: LocalizedText(lang, tr(lang, Text::history_zero_area), who.c_str()); return;
        case PixelOutcome::clipped: LocalizedText(lang, tr(lang, Text::history_clipped), who.c_str(), plane_list(e.planes, lang).c_str()); return;
        case PixelOutcome::not_covered: break;
    }
    if (!t) return;
    const std::string edge = edge_label(e);
    if (t->on_edge) {
        const bool right = t->side == EdgeSide::right;
        LocalizedText(lang, tr(lang, right ? Text::history_on_right : Text::history_on_top), who.c_str(), edge.c_str());
    } else {
        const Text what = t->side == EdgeSide::left    ? Text::history_left_of
                          : t->side == EdgeSide::right ? Text::history_right_of
                          : t->side == EdgeSide::top   ? Text::history_above_top
                                                       : Text::history_below_bottom;
        LocalizedText(lang, tr(lang, what), who.c_str(), std::abs(t->distance), edge.c_str());
    }
    if (e.owner) LocalizedText(lang, tr(lang, Text::history_owner), polygon_label(h.entries[*e.owner], lang).c_str());
}

// The selected pixel's history: every polygon whose box covers it and what happened there.
void history_section(const InspectorData& d, InspectorView* view, int x, int y, const Concealment* hidden) {
    using vocabulary::Name;
    if (d.scene == nullptr) return;
    if (hidden != nullptr && (hidden->hides(Name::z) || hidden->hides(Name::depth24))) return;  // its depths would tell
    const std::uint64_t key = history_key(*d.scene, d.traced->image, x, y);
    if (!view->history || view->history_key != key) {
        Result<PixelHistory> made = pixel_history(*d.scene, x, y);
        view->history.reset();
        if (made) view->history = std::move(*made);
        view->history_key = key;
    }
    if (!view->history) return;
    const PixelHistory& h = *view->history;
    if (hidden != nullptr && hidden->history && hidden->at_pixel(x, y)) {  // the exercise asks what it tells
        if (WrappedCollapsingHeader(format(tr(d.lang, Text::header_history), h.entries.size()).c_str(), ImGuiTreeNodeFlags_DefaultOpen))
            DimWrappedText(tr(d.lang, Text::history_after_answer));
        return;
    }
    const std::string header = format(tr(d.lang, Text::header_history), h.entries.size());
    if (!WrappedCollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (h.entries.empty()) {
        DimWrappedText(tr(d.lang, Text::history_none));
        return;
    }
    LocalizedText(d.lang, tr(d.lang, Text::history_covering), h.covering(), h.xp, h.yp);
    for (const PixelHistoryEntry& e : h.entries) history_entry_text(h, e, d.lang);
}

bool InspectorPanel(const InspectorData& d, InspectorView* view) {
    bool edited = false;
    KeyboardScroll(&view->scroll_lines, &view->scroll_y);
    view->notice.clear();
    if (d.traced == nullptr) {
        DimWrappedText(tr(d.lang, Text::no_recording_yet));
        return false;
    }
    const Recording& rec = d.traced->recording;
    if (d.picked && !d.picked->step && d.picked->at_step == d.step) {
        view->notice = pick_miss_text(*d.picked, d.traced->image, d.lang);
        notice_text(view->notice);
        ImGui::Separator();
    }
    if (rec.empty()) {
        const std::string empty = tr(d.lang, Text::recording_empty);
        view->notice += (view->notice.empty() ? "" : "\n") + empty;
        DimWrappedText(empty);
        return false;
    }
    const std::size_t step = std::min(d.step, rec.step_count() - 1);
    const StepContext ctx = context_of(rec, step);
    LocalizedText(d.lang, tr(d.lang, Text::inspector_step), step + 1, rec.step_count(),
                tr(d.lang, ctx.pixel ? Text::unit_pixel : ctx.scanline ? Text::unit_scanline : Text::unit_polygon),
                method_label(rec.method, d.lang));
    ImGui::Separator();

    using vocabulary::Name;
    // What the open exercise hides, where this section is about its place.
    const auto hidden_at_row = [&](int row) { return d.hidden != nullptr && d.hidden->at_row(row) ? d.hidden : nullptr; };
    if (ctx.pixel) {
        const PixelTrace px = explain_pixel(rec, *ctx.pixel);
        const Concealment* at_p = d.hidden != nullptr && d.hidden->at_pixel(px.sample.x, px.sample.y) ? d.hidden : nullptr;
        const Concealment* at_row = hidden_at_row(px.sample.y);
        points_4_5_summary(rec, px.scanline, d.lang, at_row);
        if (WrappedCollapsingHeader(tr(d.lang, Text::header_points_4_5))) {
            FormulaText(edge_point_formula(rec, px.scanline, 4, d.lang, at_row), d.lang);
            FormulaText(edge_point_formula(rec, px.scanline, 5, d.lang, at_row), d.lang);
        }
        FormulaText(pixel_formula(rec, px, d.lang, at_p), d.lang);
        if (px.lit_here) {
            lighting_section(rec, px.lighting, *view, d.lang, at_p, "p");
        } else if (rec.method == Method::gouraud) {
            DimWrappedText(tr(d.lang, Text::gouraud_vertices_only));
        }
        FormulaText(final_color_formula(px.sample.color, px.sample.rgba, d.lang, at_p), d.lang);
        const bool depth_hidden = at_p != nullptr && at_p->hides(Name::depth24);
        LocalizedText(d.lang, tr(d.lang, Text::depth_line), at_p != nullptr && at_p->hides(Name::z) ? "?" : num(px.sample.z).c_str(),
                      depth_hidden ? "?" : std::to_string(px.sample.depth).c_str(),
                      tr(d.lang, px.sample.depth_passed ? Text::depth_passed : Text::depth_failed));
        history_section(d, view, px.sample.x, px.sample.y, at_p);
        return edited;
    }
    if (ctx.scanline) {
        const ScanlineSpan sl = rec.scanline_span(*ctx.scanline);
        const Concealment* at_row = hidden_at_row(sl.y);
        const auto column = [&](Name id, int x) { return at_row != nullptr && at_row->hides(id) ? std::string("?") : std::to_string(x); };
        if (sl.x_end > sl.x_begin)
            LocalizedText(d.lang, tr(d.lang, Text::scanline_line), sl.y, num(sl.y + 0.5).c_str(), column(Name::x_begin, sl.x_begin).c_str(),
                          column(Name::x_end, sl.x_end - 1).c_str());
        else LocalizedText(d.lang, tr(d.lang, Text::scanline_covers_none), sl.y, num(sl.y + 0.5).c_str());
        FormulaText(edge_point_formula(rec, *ctx.scanline, 4, d.lang, at_row), d.lang);
        FormulaText(edge_point_formula(rec, *ctx.scanline, 5, d.lang, at_row), d.lang);
        return edited;
    }
    const std::uint32_t pi = *ctx.polygon;
    // The polygon the exercise's pixel or scanline lies in: its vertices' values may be hidden.
    const Concealment* at_polygon = nullptr;
    if (d.hidden != nullptr) {
        const Focus& f = d.hidden->place;
        if (f.kind == FocusKind::polygon) {
            if (f.polygon && rec.source_polygon(pi) == *f.polygon) at_polygon = d.hidden;
        } else if (const std::optional<std::size_t> s = step_for_pixel(rec, f.x, f.y); s && context_of(rec, *s).polygon == pi) {
            at_polygon = d.hidden;
        }
    }
    FormulaText(polygon_formula(rec, pi, d.lang, at_polygon), d.lang);
    const auto verts = rec.polygon_vertices(pi);
    if (verts.empty()) return edited;
    view->vertex = std::clamp(view->vertex, 0, int(verts.size()) - 1);
    ImGui::Spacing();
    ImGui::TextUnformatted(tr(d.lang, Text::explain_vertex));
    for (int i = 0; i < int(verts.size()); ++i) {
        ImGui::SameLine();
        const std::string name = vertex_name(verts[std::size_t(i)]) + "##v" + std::to_string(i);
        if (ImGui::RadioButton(name.c_str(), view->vertex == i)) {
            view->vertex = i;
            edited = true;
        }
    }
    const WindowVertex& v = verts[std::size_t(view->vertex)];
    if (rec.method == Method::flat) {
        const Illumination flat = explain_flat(rec, pi);
        ImGui::Spacing();
        WrappedText(tr(d.lang, Text::flat_once));
        lighting_section(rec, flat, *view, d.lang, at_polygon, "flat");
        FormulaText(final_color_formula(flat.color, to_rgba8(flat.color), d.lang, at_polygon), d.lang);
    } else {
        Illumination lit;
        if (rec.method == Method::phong) {
            // Phong interpolates the vertices' normals: the model's I at a vertex is not used.
            ImGui::Spacing();
            const std::string n = vertex_name(v);
            const bool normal_hidden = at_polygon != nullptr && at_polygon->hides(vocabulary::Name::vertex_N, n);
            LocalizedText(d.lang, tr(d.lang, Text::vertex_phong), n.c_str(), n.c_str(), normal_hidden ? "?" : vec(v.N).c_str());
            if (explain_vertex(rec, pi, std::uint32_t(view->vertex), &lit)) {
                const std::string header = format(tr(d.lang, Text::header_vertex_model_unused), n.c_str());
                if (WrappedCollapsingHeader(header.c_str())) lighting_section(rec, lit, *view, d.lang, at_polygon, vertex_name(v));
            }
        } else if (explain_vertex(rec, pi, std::uint32_t(view->vertex), &lit)) {
            ImGui::Spacing();
            LocalizedText(d.lang, tr(d.lang, Text::vertex_from_model), vertex_name(v).c_str(), vertex_name(v).c_str());
            lighting_section(rec, lit, *view, d.lang, at_polygon, vertex_name(v));
        } else {
            DimWrappedText(tr(d.lang, Text::vertex_from_clipping));
        }
    }
    vertex_normal_section(d, v, at_polygon);
    return edited;
}

}  // namespace shadestep::ui
