// Term maps (shadestep/term_map.hpp): every map value is the trace's at that pixel, exactly
// (the pixel traced alone, as `shadestep trace --pixel X,Y` records it, at the fragment the image
// shows); the difference map is the two methods' traced colours subtracted; the clamp map marks
// exactly the pixels whose sum was clamped on a scene computed by hand; the names parse and
// print back; the colour scales hold their published anchors.
#include "cli_runner.hpp"
#include "raster_fixtures.hpp"

#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"
#include "shadestep/term_map.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace shadestep {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(SHADESTEP_LESSONS) / "scenes";

Scene gaussian40() {
    Result<Scene> s = load_scene(kScenes / "deck-gaussian-40.json");
    EXPECT_TRUE(s.ok());
    return *s;
}

// The pixel traced alone (TraceFilter row and column, as the CLI's trace does), under `method`:
// the explanation of the fragment the image shows there.
PixelTrace traced_pixel(const Scene& scene, Method method, int x, int y) {
    Scene s = scene;
    s.shading.method = method;
    TraceFilter filter;
    filter.row = y;
    filter.column = x;
    Result<Traced> t = render_traced(s, filter);
    EXPECT_TRUE(t.ok());
    std::optional<std::uint32_t> shown;
    for (std::uint32_t i = 0; i < t->recording.pixels.size(); ++i)
        if (t->recording.pixels[i].depth_passed) shown = i;
    EXPECT_TRUE(shown.has_value()) << "pixel " << x << "," << y;
    return explain_pixel(t->recording, shown.value_or(0));
}

// About `n` covered pixels spread over the map.
std::vector<std::pair<int, int>> sample_pixels(const TermMap& m, std::size_t n) {
    std::vector<std::pair<int, int>> out;
    const std::size_t stride = std::max<std::size_t>(1, m.covered_count / n);
    std::size_t k = 0;
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
            if (m.covered[m.index(x, y)] && k++ % stride == stride / 2) out.emplace_back(x, y);
    return out;
}

double mean3(const glm::vec4& c) { return (double(c.r) + double(c.g) + double(c.b)) / 3.0; }

// What the trace says at a pixel, read field by field (the map's contract, written apart from it).
double expected(const std::string& name, const PixelTrace& t) {
    const Illumination& il = t.lighting;
    if (name == "N.L") return il.lights.at(0).N_dot_L;
    if (name == "N.H") return il.lights.at(0).N_dot_H;
    if (name == "N.H^ns") return il.lights.at(0).specular_power;
    if (name == "diffuse") return mean3(il.lights.at(0).diffuse);
    if (name == "diffuse.b") return il.lights.at(0).diffuse.b;
    if (name == "specular") return mean3(il.lights.at(0).specular);
    if (name == "specular.g") return il.lights.at(0).specular.g;
    if (name == "kaIa.r") return il.global_ambient.r;
    if (name == "clamp") return mean3(il.unclamped - il.color);
    if (name == "w4") return t.sample.w4;
    ADD_FAILURE() << "no expectation for " << name;
    return 0;
}

TEST(TermMap, EveryQuantityEqualsTheTraceAtSampledPixelsOfTheGaussian) {
    const Scene scene = gaussian40();
    for (const std::string name : {"N.L", "N.H", "N.H^ns", "diffuse", "diffuse.b", "specular", "specular.g", "kaIa.r", "clamp", "w4"}) {
        SCOPED_TRACE(name);
        const Result<MapSpec> spec = parse_map_quantity(name);
        ASSERT_TRUE(spec.ok()) << spec.error().reason;
        const Result<TermMap> map = compute_term_map(scene, *spec);
        ASSERT_TRUE(map.ok()) << map.error().reason;
        EXPECT_EQ(map->width, 800);
        EXPECT_GT(map->covered_count, 100000u);
        const Method method = name == "w4" ? Method::gouraud : Method::phong;
        EXPECT_EQ(map->evaluated, method);
        const std::vector<std::pair<int, int>> samples = sample_pixels(*map, 8);
        ASSERT_GE(samples.size(), 8u);
        for (const auto& [x, y] : samples) {
            const PixelTrace t = traced_pixel(scene, method, x, y);
            ASSERT_TRUE(map->at(x, y).has_value());
            EXPECT_EQ(*map->at(x, y), expected(name, t)) << "pixel " << x << "," << y;  // exact: the same float
            EXPECT_GE(*map->at(x, y), map->min);
            EXPECT_LE(*map->at(x, y), map->max);
        }
    }
}

TEST(TermMap, TheHighlightIsWhereNdotHnsIsLargestAndOnlyCoveredPixelsHaveValues) {
    const Result<TermMap> map = compute_term_map(gaussian40(), *parse_map_quantity("N.H^ns"));
    ASSERT_TRUE(map.ok());
    EXPECT_GT(map->max, 0.9);  // Phong at every pixel finds the highlight (ns = 100)
    EXPECT_GE(map->min, 0.0);
    // Covered: where the depth buffer was written (the scene tests depth; the background stays cleared).
    const Framebuffer image = render(gaussian40());
    std::size_t background = 0;
    for (int y = 0; y < map->height; ++y)
        for (int x = 0; x < map->width; ++x) {
            const bool clear = image.depth[image.index(x, y)] == kDepthClear;
            background += clear ? 1 : 0;
            EXPECT_EQ(map->at(x, y).has_value(), !clear) << x << "," << y;
        }
    EXPECT_EQ(map->covered_count + background, std::size_t(800 * 800));
}

TEST(TermMap, TheDifferenceMapIsGouraudMinusPhongAsTraced) {
    const Scene scene = gaussian40();
    for (const std::string name : {"gouraud-phong", "gouraud-phong.b", "flat-gouraud.r"}) {
        SCOPED_TRACE(name);
        const Result<MapSpec> spec = parse_map_quantity(name);
        ASSERT_TRUE(spec.ok());
        const Result<TermMap> map = compute_term_map(scene, *spec);
        ASSERT_TRUE(map.ok());
        EXPECT_LT(map->min, 0.0);  // Gouraud misses the highlight: below Phong there
        for (const auto& [x, y] : sample_pixels(*map, 8)) {
            const PixelTrace a = traced_pixel(scene, spec->a, x, y);
            const PixelTrace b = traced_pixel(scene, spec->b, x, y);
            const glm::vec4 d = a.sample.color - b.sample.color;
            const double want = spec->channel == MapChannel::b ? double(d.b) : spec->channel == MapChannel::r ? double(d.r) : mean3(d);
            EXPECT_EQ(*map->at(x, y), want) << "pixel " << x << "," << y;
        }
        const MapScale scale = map_scale(*map);
        EXPECT_TRUE(scale.diverging);
        EXPECT_EQ(scale.lo, -scale.hi);
        EXPECT_EQ(scale.color(0.0), (Rgba8{247, 247, 247, 255}));  // white is 0
    }
}

// Two triangles lit by hand: light 0 directional along +z with diffuse 1.5, kd = 0.8, ka Ia =
// 0.2 x 0.2. Left, N = (0, 0, 1): 0.04 + 0.8 x 1.5 x 1 = 1.24, clamped to 1 (0.24 removed).
// Right, N = (0.8, 0, 0.6): 0.04 + 0.8 x 1.5 x 0.6 = 0.76, not clamped. The left one holds the 28
// centres below the diagonal x + y = 8; the 8 centres on it belong to the right one (its left
// edge), which holds 36.
TEST(TermMap, TheClampMapMarksExactlyThePixelsWhoseSumSaturated) {
    Scene s = testing::pixel_scene(16, 8, Method::gouraud);
    s.lights.at(0).diffuse = glm::vec4(1.5f, 1.5f, 1.5f, 1.0f);
    const glm::vec3 up(0, 0, 1), tilted(0.8f, 0, 0.6f);
    testing::add_polygon(s.mesh, {{0, 0, 0}, {8, 0, 0}, {0, 8, 0}}, {up, up, up});
    testing::add_polygon(s.mesh, {{8, 0, 0}, {16, 0, 0}, {16, 8, 0}}, {tilted, tilted, tilted});
    const Result<TermMap> map = compute_term_map(s, *parse_map_quantity("clamp"));
    ASSERT_TRUE(map.ok()) << map.error().reason;
    std::size_t left = 0, right = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            if (!map->covered[map->index(x, y)]) continue;
            const bool in_left = x < 8;
            (in_left ? left : right)++;
            EXPECT_EQ(map->saturated[map->index(x, y)], in_left ? 1 : 0) << x << "," << y;
            EXPECT_NEAR(*map->at(x, y), in_left ? 0.24 : 0.0, 1e-6) << x << "," << y;
        }
    EXPECT_EQ(left, 28u);
    EXPECT_EQ(right, 36u);
    EXPECT_EQ(map->saturated_count, left);
    const Result<TermMap> ndotl = compute_term_map(s, *parse_map_quantity("N.L"));
    ASSERT_TRUE(ndotl.ok());
    EXPECT_NEAR(*ndotl->at(2, 2), 1.0, 1e-6);
    EXPECT_NEAR(*ndotl->at(14, 2), 0.6, 1e-6);
}

TEST(TermMap, NamesParseAndPrintBackAndAnUnknownNameListsTheValidOnes) {
    for (const std::string name : {"N.L", "N.H", "N.H^ns", "diffuse", "specular.r", "kaIa.g", "clamp.b", "w4", "gouraud-phong",
                                   "flat-phong.r", "phong-color"}) {
        const Result<MapSpec> spec = parse_map_quantity(name);
        ASSERT_TRUE(spec.ok()) << name;
        EXPECT_EQ(map_quantity_name(*spec), name);
    }
    const Result<MapSpec> bad = parse_map_quantity("N.V");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().reason,
              "unknown quantity 'N.V' (expected one of N.L, N.H, N.H^ns, diffuse, specular, kaIa, clamp, w4, gouraud-phong "
              "(a colour term, clamp or a difference may end in .r, .g or .b))");
    EXPECT_FALSE(parse_map_quantity("N.L.r").ok());  // a number has no channel
    EXPECT_FALSE(parse_map_quantity("gouraud-").ok());
    EXPECT_FALSE(compute_term_map(gaussian40(), *parse_map_quantity("phong-phong")).ok());
    Scene dark = gaussian40();
    dark.lights.clear();
    const Result<TermMap> no_light = compute_term_map(dark, *parse_map_quantity("N.L"));
    ASSERT_FALSE(no_light.ok());
    EXPECT_EQ(no_light.error().reason, "the scene has no light: N.L is light 0's");
    EXPECT_TRUE(compute_term_map(dark, *parse_map_quantity("kaIa")).ok());
}

TEST(TermMap, TheScalesHoldTheirPublishedAnchors) {
    EXPECT_EQ(viridis(0.0), (Rgba8{68, 1, 84, 255}));
    EXPECT_EQ(viridis(0.5), (Rgba8{33, 144, 141, 255}));
    EXPECT_EQ(viridis(1.0), (Rgba8{253, 231, 37, 255}));
    EXPECT_EQ(viridis(2.0), viridis(1.0));
    EXPECT_EQ(diverging_rdbu(-1.0), (Rgba8{5, 48, 97, 255}));
    EXPECT_EQ(diverging_rdbu(0.0), (Rgba8{247, 247, 247, 255}));
    EXPECT_EQ(diverging_rdbu(1.0), (Rgba8{103, 0, 31, 255}));
    // Viridis rises in lightness all along (a perceptually uniform map is monotonic in it).
    double last = -1;
    for (int i = 0; i <= 64; ++i) {
        const Rgba8 c = viridis(i / 64.0);
        const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        EXPECT_GT(luma, last) << i;
        last = luma;
    }
}

// `shadestep trace --pixel X,Y --method phong` prints the map's values (its floats, as JSON).
TEST(TermMapCli, TheTracePrintsTheMapsValues) {
    const cli_runner::Scratch scratch("term-map");
    const Scene scene = gaussian40();
    const Result<TermMap> ndoth = compute_term_map(scene, *parse_map_quantity("N.H^ns"));
    const Result<TermMap> diffuse = compute_term_map(scene, *parse_map_quantity("diffuse.b"));
    ASSERT_TRUE(ndoth.ok() && diffuse.ok());
    for (const auto& [x, y] : sample_pixels(*ndoth, 3)) {
        const std::string scene_path = (kScenes / "deck-gaussian-40.json").string();
        const cli_runner::Run r = cli_runner::run_cli({"trace", scene_path, "--pixel", std::to_string(x) + "," + std::to_string(y),
                                                       "--method", "phong"},
                                                      scratch.root());
        ASSERT_EQ(r.code, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        const nlohmann::json& light = j.at("pixels").back().at("lighting").at("lights").at(0);
        EXPECT_EQ(float(light.at("N.H^ns").get<double>()), float(*ndoth->at(x, y))) << x << "," << y;
        EXPECT_EQ(float(light.at("diffuse").at(2).get<double>()), float(*diffuse->at(x, y))) << x << "," << y;
    }
}

TEST(TermMapCli, AnUnknownQuantityIsOneClearMessage) {
    const cli_runner::Scratch scratch("term-map");
    const std::string scene_path = (kScenes / "deck-gaussian-40.json").string();
    const std::string out = scratch.path("map.png").string();
    const cli_runner::Run r =
        cli_runner::run_cli({"figure", scene_path, "--kind", "map", "--quantity", "N.X", "-o", out}, scratch.root());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err,
              "shadestep: figure: --quantity: unknown quantity 'N.X' (expected one of N.L, N.H, N.H^ns, diffuse, specular, kaIa, "
              "clamp, w4, gouraud-phong (a colour term, clamp or a difference may end in .r, .g or .b))\n");
    EXPECT_FALSE(std::filesystem::exists(out));
    const cli_runner::Run missing = cli_runner::run_cli({"figure", scene_path, "--kind", "map", "-o", out}, scratch.root());
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("--kind map needs --quantity"), std::string::npos) << missing.err;
    const cli_runner::Run ok =
        cli_runner::run_cli({"figure", scene_path, "--kind", "map", "--quantity", "N.H^ns", "-o", out}, scratch.root());
    EXPECT_EQ(ok.code, 0) << ok.err;
    EXPECT_TRUE(std::filesystem::exists(out));
}

// The figure in SVG: its title, the colour bar's ticks with the decimal comma in pt (the point in
// en), the counts, the note and the map itself as an image.
TEST(TermMapCli, TheMapFigureIsLabelledInEachLanguage) {
    const cli_runner::Scratch scratch("term-map");
    const std::string scene_path = (kScenes / "deck-gaussian-40.json").string();
    for (const std::string lang : {"pt", "en"}) {
        const std::string out = scratch.path("map-" + lang + ".svg").string();
        const cli_runner::Run r =
            cli_runner::run_cli({"figure", scene_path, "--kind", "map", "--quantity", "N.H^ns", "--lang", lang, "-o", out}, scratch.root());
        ASSERT_EQ(r.code, 0) << r.err;
        const std::string svg = cli_runner::slurp(out);
        const bool pt = lang == "pt";
        EXPECT_NE(svg.find(pt ? "Mapa de (N.H)^ns em cada pixel" : "Map of (N.H)^ns at every pixel"), std::string::npos);
        EXPECT_NE(svg.find(pt ? ">0,000<" : ">0.000<"), std::string::npos);  // the bar's lowest tick
        EXPECT_NE(svg.find(pt ? ">0,500<" : ">0.500<"), std::string::npos);
        EXPECT_NE(svg.find(pt ? "143386 pixels cobertos" : "143386 pixels covered"), std::string::npos);
        EXPECT_NE(svg.find("class=\"color-bar\""), std::string::npos);
        EXPECT_NE(svg.find("<image"), std::string::npos);
        EXPECT_EQ(svg.find(pt ? "0.500" : "0,500"), std::string::npos);
    }
}

}  // namespace
}  // namespace shadestep
