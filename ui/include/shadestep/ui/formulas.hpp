// The deck's formulas with the recording's numbers substituted, as lines of text. Pure
// functions (no ImGui), so tests can check that the inspector shows exactly the core's numbers.
//
//   I4 = (y4 - y2)/(y1 - y2) I1 + (y1 - y4)/(y1 - y2) I2          (edge point, Gouraud)
//   Ip = (x5 - xp)/(x5 - x4) I4 + (xp - x4)/(x5 - x4) I5          (pixel p, Gouraud)
//   N4, N5, Np the same with normals, Np renormalized              (Phong)
//   I = ka Ia + sum Il [kd (N.L) + ks (N.H)^ns]                    (the illumination model)
//   N_V = sum N_k / |sum N_k|                                     (averaged vertex normal)
#pragma once

#include "shadestep/exercise.hpp"
#include "shadestep/lesson.hpp"
#include "shadestep/mesh.hpp"
#include "shadestep/mesh_faces.hpp"
#include "shadestep/render.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace shadestep::ui {

// Every formula's words are in `lang` (its symbols and numbers are the same in both).
// Numbers as the inspector prints them: fixed 4 decimals ("0.6543", "-1.2500").
std::string num(double v);
// Numbers as `lang` writes them: in Portuguese the decimal comma ("0,6543"), and the list
// separator between numbers becomes "; " ("(0,1000; 0,2000; 0,3000)"); English unchanged. Only a
// '.' between two digits and a ", " between a digit and a digit or '-' change, so words, "N.L",
// file names ("deck-40.json") and sentences stay as they are.
std::string localized(std::string_view text, Language lang);
// A vector "(0.1000, 0.2000, 0.3000)".
std::string vec(const glm::vec3& v);
// The deck's name of a polygon vertex: its label "1", "2", "3" ("c" for a vertex made by clipping).
std::string vertex_name(const WindowVertex& v);

// What a formula line is: a heading, the symbolic formula, the substitution, or one channel.
enum class LineKind { heading, formula, substitution, channel, note };
struct FormulaLine {
    LineKind kind = LineKind::formula;
    std::string text;
};
using Formula = std::vector<FormulaLine>;

// `hidden`: an open exercise's Concealment when the formula is about its place (its pixel, its
// scanline, its polygon): every number it hides prints "?" (ask before tell); null: all shown.
//
// Point 4 (which = 4, the left crossing) or 5 of a scanline: I (Gouraud, colour) or N (Phong),
// per channel / component with the weights applied.
Formula edge_point_formula(const Recording& rec, std::uint32_t scanline, int which, Language lang, const Concealment* hidden = nullptr);
// Pixel p: Ip (Gouraud, colour), the flat colour (flat), or Np raw and renormalized (Phong).
Formula pixel_formula(const Recording& rec, const PixelTrace& pixel, Language lang, const Concealment* hidden = nullptr);
// The illumination model term by term (per light), R G B, and N.L, N.H, (N.H)^ns, evaluated at
// `site` ("p", "flat", a vertex's label "1".."3").
Formula lighting_formula(const Recording& rec, const Illumination& lit, Language lang, const Concealment* hidden = nullptr,
                         const std::string& site = "");
// The float colour and what is written: "R 0.6543 -> 167".
Formula final_color_formula(const glm::vec4& color, const Rgba8& written, Language lang, const Concealment* hidden = nullptr);
// The deck's averaged vertex normal with its faces.
Formula vertex_normal_formula(const VertexNormalExplain& explain, NormalOption option, Language lang);
// One polygon: its vertices 1, 2, 3 with window x, y and I (or N).
// The deck's Gaussian programs' normal at a vertex (options deck-vertex / deck-face):
// calculateNormal's three points and result, or why that vertex got none of its own, and the
// object-space normal the vertex really carries (`used`, as sent with glNormal3f).
Formula deck_normal_formula(const DeckCalculateNormal& deck, NormalOption option, GaussianPoint vertex, const glm::vec3& used,
                            Language lang);
Formula polygon_formula(const Recording& rec, std::uint32_t polygon, Language lang, const Concealment* hidden = nullptr);

}  // namespace shadestep::ui
