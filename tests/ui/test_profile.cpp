// Mach-band maths: the derivative of a Gouraud ramp, the lateral-inhibition overshoot, edges;
// and the Mach panel as the lecture shows it: the synthetic bands' size, the
// strip lined up with its plot (from the draw lists), the default row at End crossing the
// object, the curves' styles, the note on the perceived curve's range.
#include "shadestep/ui/mach_panel.hpp"
#include "shadestep/ui/profile.hpp"
#include "headless_suite.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace shadestep::ui {
namespace {

TEST(UiProfile, DogOfAStepOvershootsOnTheBrightSideAndUndershootsOnTheDark) {
    const int n = 200, s = 100;
    const double a = 0.2, b = 0.8;
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i) v[std::size_t(i)] = i < s ? a : b;
    LateralInhibition m;
    m.sigma_center = 0.0;
    m.sigma_surround = 6.0;
    m.strength = 0.5;
    const std::vector<double> p = perceived_brightness(v, m);
    const double over = step_overshoot(a, b, m);
    // Computable: k (b - a) (1 - W), W the surround's weight on the bright side.
    const std::vector<double> g = gaussian_kernel(m.sigma_surround);
    double w = 0;
    for (std::size_t i = g.size() / 2; i < g.size(); ++i) w += g[i];
    EXPECT_NEAR(over, 0.5 * 0.6 * (1 - w), 1e-12);
    EXPECT_GT(over, 0.0);
    EXPECT_LT(over, 0.5 * 0.6 / 2);  // less than half the step times k
    EXPECT_NEAR(p[s], b + over, 1e-12);        // bright band at the first bright sample
    EXPECT_NEAR(p[s - 1], a - over, 1e-12);    // dark band at the last dark sample
    EXPECT_NEAR(*std::max_element(p.begin(), p.end()), b + over, 1e-12);
    EXPECT_NEAR(*std::min_element(p.begin(), p.end()), a - over, 1e-12);
    EXPECT_NEAR(p[10], a, 1e-12);   // far from the step: seen as it is
    EXPECT_NEAR(p[190], b, 1e-12);
}

TEST(UiProfile, ConstantSignalIsSeenAsItself) {
    const std::vector<double> v(50, 0.4);
    LateralInhibition m;
    m.sigma_center = 1.5;
    for (double x : perceived_brightness(v, m)) EXPECT_NEAR(x, 0.4, 1e-12);
}

TEST(UiProfile, DerivativeOfARampIsConstantAndBreaksAtItsEnds) {
    const std::vector<double> v = bands_ramp(90, 0.2, 0.8);
    const std::vector<double> d = derivative(v);
    ASSERT_EQ(d.size(), 89u);
    EXPECT_NEAR(d[5], 0.0, 1e-12);
    EXPECT_NEAR(d[45], 0.6 / 30.0, 1e-12);
    EXPECT_NEAR(d[40], d[50], 1e-12);
    EXPECT_NEAR(d[80], 0.0, 1e-12);
}

TEST(UiProfile, GouraudIpAlongAScanlineHasAConstantDerivative) {
    const Traced t = testing::trace_scene(deck_triangle_scene(Method::gouraud));
    const Recording& rec = t.recording;
    for (std::uint32_t si = 0; si < rec.scanline_count(); ++si) {
        const ScanlineSpan sl = rec.scanline_span(si);
        if (sl.pixel_count < 4) continue;
        std::vector<double> ip;
        for (std::uint32_t i = 0; i < sl.pixel_count; ++i) ip.push_back(explain_pixel(rec, sl.first_pixel + i).sample.I.r);
        const std::vector<double> d = derivative(ip);
        for (double x : d) EXPECT_NEAR(x, d[0], 1e-5) << "row " << sl.y;
        EXPECT_NE(d[0], 0.0);
    }
}

TEST(UiProfile, PolygonEdgesAreWhereTheCoveringPolygonChanges) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    const int row = 400;
    const std::vector<int> edges = polygon_edges(t.recording, row, t.image.width);
    EXPECT_GT(edges.size(), 20u);  // the 40x40 Gaussian's triangles are about 10-20 pixels wide
    EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end()));
    // The flat image changes colour only at polygon edges (one colour per polygon).
    Scene flat = testing::load("deck-gaussian-40.json");
    flat.shading.method = Method::flat;
    const Framebuffer f = render(flat);
    const std::vector<double> prof = row_profile(f, row);
    for (int x = 1; x < f.width; ++x) {
        if (prof[std::size_t(x)] != prof[std::size_t(x - 1)]) {
            EXPECT_TRUE(std::binary_search(edges.begin(), edges.end(), x)) << "flat colour changes at x = " << x << " off an edge";
        }
    }
}

TEST(UiProfile, ALineAlongARowIsThatRowsProfileAndEdges) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    const int row = 400, w = t.image.width;
    const ProfileLine line{0.5, row + 0.5, w - 0.5, row + 0.5};
    EXPECT_EQ(line_profile(t.image, line), row_profile(t.image, row));
    EXPECT_EQ(line_profile(t.image, line, 1), row_profile(t.image, row, 1));
    EXPECT_EQ(line_polygon_edges(t.recording, line, w, t.image.height), polygon_edges(t.recording, row, w));
    // Drawn from right to left: the same samples reversed, the edges mirrored.
    const ProfileLine back{w - 0.5, row + 0.5, 0.5, row + 0.5};
    std::vector<double> rev = row_profile(t.image, row);
    std::reverse(rev.begin(), rev.end());
    EXPECT_EQ(line_profile(t.image, back), rev);
    std::vector<int> mirrored;
    for (int e : polygon_edges(t.recording, row, w)) mirrored.push_back(w - e);
    std::sort(mirrored.begin(), mirrored.end());
    EXPECT_EQ(line_polygon_edges(t.recording, back, w, t.image.height), mirrored);
}

TEST(UiProfile, ADiagonalLineSamplesAboutOnePixelPerStepAndFindsEdges) {
    const Traced t = testing::trace_scene(testing::load("deck-gaussian-40.json"));
    const ProfileLine diag{100, 100, 700, 700};
    const std::vector<LinePixel> px = line_pixels(diag, t.image.width, t.image.height);
    ASSERT_EQ(px.size(), std::size_t(std::ceil(diag.length())) + 1);
    EXPECT_EQ(px.front().x, 100);
    EXPECT_EQ(px.back().x, 700);  // b = (700, 700) is the corner of pixel (700, 700)
    for (std::size_t i = 1; i < px.size(); ++i) {
        EXPECT_LE(std::abs(px[i].x - px[i - 1].x), 1);
        EXPECT_LE(std::abs(px[i].y - px[i - 1].y), 1);
    }
    const std::vector<int> edges = line_polygon_edges(t.recording, diag, t.image.width, t.image.height);
    EXPECT_GT(edges.size(), 20u);
    // Flat shading changes colour along the line only where the covering polygon changes.
    Scene flat = testing::load("deck-gaussian-40.json");
    flat.shading.method = Method::flat;
    const std::vector<double> prof = line_profile(render(flat), diag);
    for (std::size_t i = 1; i < prof.size(); ++i) {
        if (prof[i] != prof[i - 1]) {
            EXPECT_TRUE(std::binary_search(edges.begin(), edges.end(), int(i))) << "sample " << i;
        }
    }
}

TEST(UiProfile, HostileLinesStayInsideTheImage) {
    const Framebuffer img(16, 12, Rgba8{10, 20, 30, 255});
    for (const ProfileLine& l : {ProfileLine{-1e9, -1e9, 1e9, 1e9}, ProfileLine{5, 5, 5, 5},
                                 ProfileLine{std::nan(""), 0, 3, 3}, ProfileLine{0, 0, INFINITY, 0}}) {
        const std::vector<LinePixel> px = line_pixels(l, img.width, img.height);
        ASSERT_GE(px.size(), 2u);
        EXPECT_LE(px.size(), 2u * 21u + 1u);  // bounded by twice the diagonal
        for (const LinePixel& p : px) {
            EXPECT_TRUE(p.x >= 0 && p.x < 16 && p.y >= 0 && p.y < 12);
        }
        EXPECT_EQ(line_profile(img, l).size(), px.size());
    }
    EXPECT_TRUE(line_pixels(ProfileLine{0, 0, 5, 5}, 0, 0).empty());
}

TEST(UiProfile, SyntheticBands) {
    const std::vector<double> st = bands_steps(60, 3, 0.0, 1.0);
    EXPECT_DOUBLE_EQ(st[0], 0.0);
    EXPECT_DOUBLE_EQ(st[30], 0.5);
    EXPECT_DOUBLE_EQ(st[59], 1.0);
    EXPECT_DOUBLE_EQ(luminance(Rgba8{255, 255, 255, 255}), 1.0);
    EXPECT_DOUBLE_EQ(luminance(Rgba8{51, 0, 0, 255}, 0), 0.2);
}

// The vertical distance from p to the polyline `line` (x increasing) at p's x.
double distance_below(const std::vector<PlotPoint>& line, PlotPoint p) {
    for (std::size_t k = 1; k < line.size(); ++k) {
        if (p.x < line[k - 1].x || p.x > line[k].x) continue;
        const double t = line[k].x == line[k - 1].x ? 0.0 : (double(p.x) - line[k - 1].x) / (double(line[k].x) - line[k - 1].x);
        return std::fabs(double(line[k - 1].y) + t * (double(line[k].y) - line[k - 1].y) - double(p.y));
    }
    return 1e300;
}

TEST(UiProfile, SimplifiedPlotsStayWithinTheToleranceAndKeepEverySlopeBreak) {
    // A Mach-band row: a plateau, a Gouraud ramp (a straight line), a smooth Phong-like bump, a
    // step, and 1-pixel noise; 800 samples about 1 screen pixel apart.
    std::vector<PlotPoint> row;
    for (int i = 0; i < 800; ++i) {
        double y = 100.0;
        if (i >= 200 && i < 300) y = 100.0 + 0.8 * (i - 200);
        if (i >= 300 && i < 500) y = 180.0 + 40.0 * std::exp(-std::pow((i - 400) / 30.0, 2));
        if (i >= 500) y = 60.0 + ((i % 7 == 0) ? 1.0 : 0.0);
        row.push_back(PlotPoint{10.0f + 1.125f * float(i), float(y)});
    }
    std::vector<PlotPoint> kept = row;
    simplify_polyline(&kept, 0.25f);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front().x, row.front().x);
    EXPECT_EQ(kept.back().x, row.back().x);
    EXPECT_EQ(kept.back().y, row.back().y);
    for (const PlotPoint& p : row) EXPECT_LE(distance_below(kept, p), 0.25 + 1e-4) << "x " << p.x;
    // The corners survive as points of the polyline: the ramp's start, the step (the ramp's end
    // lies on the line from the ramp into the bump, within the tolerance, so it may go).
    for (int corner : {200, 499, 500}) {
        const PlotPoint c = row[std::size_t(corner)];
        const bool found = std::any_of(kept.begin(), kept.end(), [&](PlotPoint q) { return q.x == c.x && q.y == c.y; });
        EXPECT_TRUE(found) << "corner " << corner;
    }
    // Plateaus and the ramp collapse; the bump and the noise keep what they need.
    EXPECT_LT(kept.size(), row.size() / 2);

    std::vector<PlotPoint> flat = {{0, 5}, {1, 5}, {2, 5}, {3, 5}, {4, 5.1f}};
    simplify_polyline(&flat, 0.25f);
    ASSERT_EQ(flat.size(), 2u);
    EXPECT_EQ(flat[1].y, 5.1f);

    // x that does not increase is kept rather than bridged.
    std::vector<PlotPoint> back = {{0, 0}, {1, 0}, {1, 9}, {2, 9}};
    simplify_polyline(&back, 0.25f);
    EXPECT_EQ(back.size(), 4u);
    std::vector<PlotPoint> two = {{0, 0}, {1, 1}};
    simplify_polyline(&two, 0.25f);
    EXPECT_EQ(two.size(), 2u);
}

// --- Mach bands as the lecture shows them ---------------------------------

// The band at sample `at`, bright (sign +1: P above I) or dark (sign -1): its depth |P - I|
// there and its width, the run of samples around `at` where it stays above half that depth.
struct Band {
    double peak = 0;
    int width = 0;
};
Band band(const std::vector<double>& signal, const std::vector<double>& seen, int at, int sign) {
    Band b;
    auto depth = [&](int i) { return sign * (seen[std::size_t(i)] - signal[std::size_t(i)]); };
    b.peak = depth(at);
    const int n = int(signal.size());
    for (int i = at; i >= 0 && depth(i) > b.peak / 2; --i) ++b.width;
    for (int i = at + 1; i < n && depth(i) > b.peak / 2; ++i) ++b.width;
    return b;
}

TEST(UiMachBands, SyntheticShapesAreTheirSamples) {
    for (const bool staircase : {false, true}) {
        const SyntheticBands b = synthetic_bands(staircase, 6);
        ASSERT_EQ(b.samples.size(), std::size_t(kBandsSamples));
        for (int i = 0; i < kBandsSamples; ++i) EXPECT_DOUBLE_EQ(shape_at(b.shape, i + 0.5), b.samples[std::size_t(i)]) << i;
        EXPECT_DOUBLE_EQ(b.shape.front().x, 0.0);
        EXPECT_DOUBLE_EQ(b.shape.back().x, double(kBandsSamples));
    }
    // The staircase is bands_steps, each riser at a cell boundary.
    const SyntheticBands st = synthetic_bands(true, 5);
    EXPECT_EQ(st.samples, bands_steps(kBandsSamples, 5));
    ASSERT_EQ(st.shape.size(), 2u + 2u * 4u);
    for (std::size_t k = 1; k + 1 < st.shape.size(); k += 2) {
        EXPECT_EQ(st.shape[k].x, st.shape[k + 1].x);
        EXPECT_EQ(st.shape[k].x, std::floor(st.shape[k].x));
    }
    // The ramp rises over the middle fifth.
    const SyntheticBands r = synthetic_bands(false, 6);
    ASSERT_EQ(r.shape.size(), 4u);
    EXPECT_DOUBLE_EQ(r.shape[1].x, 0.4 * kBandsSamples);
    EXPECT_DOUBLE_EQ(r.shape[2].x, 0.6 * kBandsSamples);
    EXPECT_DOUBLE_EQ(shape_at(r.shape, 48.0), 0.5);
}

// The issue: the ramp's perceived curve was nearly its intensity (5 % of the rise at its knees,
// a ramp over the middle third), its bands about 1 px wide.
TEST(UiMachBands, TheRampsKneesShowADarkAndABrightBand) {
    const SyntheticBands r = synthetic_bands(false, 6);
    const std::vector<double> seen = perceived_brightness(r.samples, LateralInhibition{});
    const double rise = r.shape.back().y - r.shape.front().y;
    const int low_knee = int(r.shape[1].x), high_knee = int(r.shape[2].x);
    // The dark band just before the low knee, the bright one just after the high knee.
    const Band dark = band(r.samples, seen, low_knee - 1, -1);
    const Band bright = band(r.samples, seen, high_knee, +1);
    EXPECT_LE(*std::min_element(seen.begin(), seen.end()) - r.shape.front().y, -0.08 * rise);
    EXPECT_GE(*std::max_element(seen.begin(), seen.end()) - r.shape.back().y, 0.08 * rise);
    EXPECT_GE(-(seen[std::size_t(low_knee - 1)] - r.samples[std::size_t(low_knee - 1)]), 0.08 * rise);
    EXPECT_GE(bright.peak, 0.08 * rise);
    EXPECT_GE(dark.width, 7);
    EXPECT_GE(bright.width, 7);
    // Far from the knees the plateaus are seen as they are.
    EXPECT_NEAR(seen[2], r.samples[2], 1e-3);
    EXPECT_NEAR(seen[93], r.samples[93], 1e-3);
}

TEST(UiMachBands, EveryStaircaseStepOvershootsByAQuarterOfTheStep) {
    for (const int steps : {2, 3, 6}) {
        const SyntheticBands st = synthetic_bands(true, steps);
        const std::vector<double> seen = perceived_brightness(st.samples, LateralInhibition{});
        int risers = 0;
        for (int i = 1; i < kBandsSamples; ++i) {
            const double step = st.samples[std::size_t(i)] - st.samples[std::size_t(i - 1)];
            if (step == 0) continue;
            ++risers;
            const Band bright = band(st.samples, seen, i, +1), dark = band(st.samples, seen, i - 1, -1);
            EXPECT_GE(bright.peak, 0.25 * step) << steps << " steps, riser at " << i;
            EXPECT_GE(-(seen[std::size_t(i - 1)] - st.samples[std::size_t(i - 1)]), 0.25 * step) << steps << " steps, riser at " << i;
            EXPECT_GE(bright.width, 4) << steps << " steps, riser at " << i;
            EXPECT_GE(dark.width, 4) << steps << " steps, riser at " << i;
        }
        EXPECT_EQ(risers, steps - 1);
    }
}

// Thin against "wide, faint" in one colour was hard to tell apart: each method's curves share
// its colour and differ by style (dashed perception), all opaque and equally wide; the methods'
// colours are far apart.
TEST(UiMachBands, CurvesDifferByStyleNotOnlyColour) {
    auto rgb = [](std::uint32_t c) { return std::array<int, 4>{int(c & 0xFF), int((c >> 8) & 0xFF), int((c >> 16) & 0xFF), int(c >> 24)}; };
    std::vector<std::optional<Method>> owners = {Method::flat, Method::gouraud, Method::phong, std::nullopt};
    for (const std::optional<Method>& m : owners) {
        const CurveStyle i = mach_curve_style(MachCurve::intensity, m);
        const CurveStyle p = mach_curve_style(MachCurve::perceived, m);
        const CurveStyle d = mach_curve_style(MachCurve::derivative, m);
        EXPECT_EQ(i.dash, 0.0f);
        EXPECT_EQ(d.dash, 0.0f);
        EXPECT_GE(p.dash, 0.3f) << "the perceived curve is dashed";
        EXPECT_EQ(p.thickness, i.thickness) << "not thin against wide";
        EXPECT_EQ(rgb(p.color)[3], 255) << "not faint";
        EXPECT_EQ(rgb(i.color)[3], 255);
        if (m) {
            EXPECT_EQ(p.color, i.color) << "a method's curves share its colour";
            EXPECT_EQ(i.color, method_color(*m)) << "the figures' Okabe-Ito colours";
        }
    }
    for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = a + 1; b < 3; ++b) {
            const auto ca = rgb(mach_curve_style(MachCurve::intensity, owners[a]).color);
            const auto cb = rgb(mach_curve_style(MachCurve::intensity, owners[b]).color);
            int far = 0;
            for (int k = 0; k < 3; ++k) far = std::max(far, std::abs(ca[std::size_t(k)] - cb[std::size_t(k)]));
            EXPECT_GE(far, 60) << a << " " << b;
        }
    const CurveStyle demo_i = mach_curve_style(MachCurve::intensity, std::nullopt);
    const CurveStyle demo_p = mach_curve_style(MachCurve::perceived, std::nullopt);
    EXPECT_NE(demo_i.color, demo_p.color);
}

constexpr int kMachW = 1280, kMachH = 800;

class MachPanelHeadless : public testing::HeadlessSuite<kMachW, kMachH> {
protected:
    struct Quad {
        float x0, x1, y0, y1;
        ImU32 left, right;
    };
    struct Drawn {
        std::vector<Quad> strip;             // the synthetic strip's pieces (the tall row), left to right
        std::vector<ImVec2> curve;           // the intensity curve's points (then its legend's)
        float font = 0;
    };
    // BandsDemo alone in a window as wide as the Mach panel at 1280x800 beside the scene controls,
    // and what it drew: the strip's rectangles (4 vertices, the white pixel, grey, as tall as
    // the strip) and the intensity curve's points (each point's vertices averaged).
    static Drawn draw_bands(MachView* view, Language lang) {
        Drawn out;
        const Result<Framebuffer> f = ui_->frame(kMachW, kMachH, [&] {
            ImGui::SetNextWindowPos(ImVec2(283, 70));
            ImGui::SetNextWindowSize(ImVec2(990, 720));
            ImGui::Begin("bands", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground);
            out.font = ImGui::GetFontSize();
            BandsDemo(view, lang);
            ImGui::End();
        });
        EXPECT_TRUE(f.ok());
        ImGui::SetCurrentContext(ui_->imgui());
        const ImVec2 white = ImGui::GetIO().Fonts->TexUvWhitePixel;
        const ImDrawData* data = ImGui::GetDrawData();
        const std::uint32_t curve = mach_curve_style(MachCurve::intensity, std::nullopt).color & 0x00FFFFFF;
        const float strip_h = out.font * 2.2f;
        float strip_bottom = 1e9f;
        std::vector<ImDrawVert> curve_vertices;
        for (int l = 0; data != nullptr && l < data->CmdListsCount; ++l) {
            const ImDrawList* dl = data->CmdLists[l];
            const ImVector<ImDrawVert>& v = dl->VtxBuffer;
            out.curve.clear();
            for (int i = 0; i + 3 < v.Size; ++i) {
                const ImDrawVert* q = &v[i];
                bool rect = q[0].pos.y == q[1].pos.y && q[2].pos.y == q[3].pos.y && q[0].pos.x == q[3].pos.x && q[1].pos.x == q[2].pos.x &&
                            q[1].pos.x > q[0].pos.x && std::fabs(q[3].pos.y - q[0].pos.y - strip_h) < 0.01f;
                for (int k = 0; k < 4 && rect; ++k) {
                    const ImU32 c = q[k].col;
                    rect = q[k].uv.x == white.x && q[k].uv.y == white.y && (c & 0xFF) == ((c >> 8) & 0xFF) && (c & 0xFF) == ((c >> 16) & 0xFF);
                }
                if (!rect) continue;
                out.strip.push_back(Quad{q[0].pos.x, q[1].pos.x, q[0].pos.y, q[3].pos.y, q[0].col, q[1].col});
                strip_bottom = std::min(strip_bottom, q[3].pos.y + strip_h * 0.5f);
                i += 3;
            }
            for (int i = 0; i < v.Size; ++i)
                if ((v[i].col & 0x00FFFFFF) == curve && (v[i].col >> 24) != 0 && v[i].pos.y > strip_bottom) curve_vertices.push_back(v[i]);
            // Anti-aliased thick lines: each point's opaque vertices lie symmetrically about it
            // (2 a point, the baked line texture's or the inner two of four).
            if (curve_vertices.empty()) continue;
            const std::size_t g = 2;
            EXPECT_EQ(curve_vertices.size() % g, 0u);
            for (std::size_t k = 0; k + g <= curve_vertices.size(); k += g) {
                ImVec2 m(0, 0);
                for (std::size_t j = 0; j < g; ++j) m = ImVec2(m.x + curve_vertices[k + j].pos.x / float(g), m.y + curve_vertices[k + j].pos.y / float(g));
                out.curve.push_back(m);
            }
            curve_vertices.clear();
        }
        std::sort(out.strip.begin(), out.strip.end(), [](const Quad& a, const Quad& b) { return a.x0 < b.x0; });
        return out;
    }
};

// The issue: the staircase strip's steps were at x = 176 and 350, its plot's at 229 and 390.
TEST_F(MachPanelHeadless, TheStripsStepsAndKneesAreThePlotsWithinAPixel) {
    for (const Language lang : {Language::pt, Language::en}) {
        MachView view;
        view.demo = 1;
        view.demo_steps = 6;
        draw_bands(&view, lang);  // the first frame lays the window out
        Drawn d = draw_bands(&view, lang);
        ASSERT_GE(d.strip.size(), 6u);
        std::vector<float> strip_risers, plot_risers;
        for (std::size_t k = 1; k < d.strip.size(); ++k) {
            EXPECT_NEAR(d.strip[k].x0, d.strip[k - 1].x1, 0.01f) << "the strip has no gap";
            if (d.strip[k].left != d.strip[k - 1].right) strip_risers.push_back(d.strip[k].x0);
        }
        for (std::size_t k = 1; k < d.curve.size(); ++k)
            if (std::fabs(d.curve[k].x - d.curve[k - 1].x) < 0.5f && std::fabs(d.curve[k].y - d.curve[k - 1].y) > 2.0f) plot_risers.push_back(d.curve[k].x);
        ASSERT_EQ(strip_risers.size(), 5u);
        ASSERT_EQ(plot_risers.size(), 5u);
        for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(strip_risers[k], plot_risers[k], 1.0f) << "step " << k;
        // At the panel's scale each staircase band is at least 4 samples wide (30 px or more), each
        // ramp band 7 (50 px or more).
        const float cell = (d.strip.back().x1 - d.strip.front().x0) / float(kBandsSamples);
        EXPECT_GE(4 * cell, 30.0f);

        // The ramp: the strip's knees (where its pieces meet) are the curve's corners.
        view.demo = 0;
        draw_bands(&view, lang);
        d = draw_bands(&view, lang);
        ASSERT_EQ(d.strip.size(), 3u);
        ASSERT_GE(d.curve.size(), 4u);
        EXPECT_NEAR(d.strip[1].x0, d.curve[1].x, 1.0f);
        EXPECT_NEAR(d.strip[2].x0, d.curve[2].x, 1.0f);
        EXPECT_NEAR(d.strip[1].x0 - d.strip[0].x0, 0.4f * kBandsSamples * cell, 1.0f);
        EXPECT_GE(7 * cell, 50.0f);
    }
}

// The issue: on the 400x400 Gaussian at End the profile followed a background row (a flat line
// on a 0.999-1.001 axis). The default row at End crosses the object.
TEST_F(MachPanelHeadless, TheDefaultRowAtEndCrossesTheObject) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-400.json"));
    const Snapshot snap = session.view();
    ASSERT_TRUE(snap.traced);
    AppState state;
    WorkspaceCache cache;
    state.view.tab = Tab::mach;
    keys_ = {Key::end};
    frames(session, state, cache, 2);
    ASSERT_EQ(state.view.step, snap.traced->recording.step_count() - 1);
    ASSERT_TRUE(state.view.mach.follow_scanline);
    const std::vector<double> row = row_profile(snap.traced->image, state.view.mach.row);
    const Rgba8 clear = to_rgba8(snap.scene->clear_color);
    int covered = 0;
    for (int x = 0; x < snap.traced->image.width; ++x) covered += !(snap.traced->image.at(x, state.view.mach.row) == clear);
    EXPECT_GT(covered, snap.traced->image.width / 2) << "row " << state.view.mach.row;
    EXPECT_GT(*std::max_element(row.begin(), row.end()) - *std::min_element(row.begin(), row.end()), 0.3) << "row " << state.view.mach.row;
    // The note on the perceived curve's range is on the panel, in each language.
    for (const Language lang : {Language::pt, Language::en}) {
        state.view.lang = lang;
        frames(session, state, cache, 2);
        const std::string text = drawn_text();
        EXPECT_NE(text.find(lang == Language::pt ? "suafaixadevaloresnãoéadatela" : "itsrangeisnotthescreen's"), std::string::npos);
        EXPECT_NE(text.find(lang == Language::pt ? "(contínua)" : "(solid)"), std::string::npos);
    }
}

}  // namespace
}  // namespace shadestep::ui
