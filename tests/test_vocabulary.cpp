// One table of the deck's vocabulary (shadestep/vocabulary.hpp), and its three users agree on it:
// every placeholder the lesson engine resolves is a name of the table (and has the trace's value),
// every key the trace writer writes for a pixel, a scanline, a vertex and the lighting is the
// table's name at that level, every symbol the inspector's formulas show is in the table, and no
// name is spelled twice. Each checker is also shown to fail on a planted wrong name.
#include "shadestep/lesson.hpp"
#include "shadestep/mesh.hpp"
#include "shadestep/mesh_faces.hpp"
#include "shadestep/render.hpp"
#include "shadestep/scene_io.hpp"
#include "shadestep/ui/formulas.hpp"
#include "shadestep/vocabulary.hpp"
#include "trace_format.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace shadestep {
namespace {

namespace fs = std::filesystem;
namespace v = vocabulary;
using json = nlohmann::ordered_json;

const fs::path kLessons = fs::path(SHADESTEP_LESSONS);

// Every spelling of the table: each name, and each vertex stem with the labels 1, 2, 3.
std::vector<std::string> spellings() {
    std::vector<std::string> out;
    for (const v::Entry& e : v::entries()) {
        if (e.level != v::Level::vertex) out.emplace_back(e.name);
        else
            for (int k = 1; k <= 3; ++k) out.push_back(v::vertex_name(e.id, k));
    }
    return out;
}

// The names a JSON object may hold at a level: the table's names of that level, plus the
// back-references and the structure keys the writer adds there.
std::set<std::string> allowed_keys(v::Level level, bool per_light) {
    std::set<std::string> out;
    for (const v::Entry& e : v::entries())
        if (e.level == level && e.per_light == per_light) out.insert(e.name);
    return out;
}

// The keys of `object` that are neither in `allowed` nor structure keys ("" when all are).
std::string unknown_keys(const json& object, const std::set<std::string>& allowed) {
    std::string out;
    const auto structure = v::trace_structure_keys();
    for (auto it = object.begin(); it != object.end(); ++it) {
        const bool structural = std::find(structure.begin(), structure.end(), it.key()) != structure.end();
        if (!structural && allowed.count(it.key()) == 0) out += " " + it.key();
    }
    return out;
}

// Every key of a trace's pixels, scanlines, vertices and lighting objects that is not the table's
// name at its level, as "where: key" lines ("" when there is none).
std::string trace_key_errors(const json& trace) {
    std::string out;
    auto check = [&](const json& object, std::set<std::string> allowed, const std::string& where) {
        if (const std::string bad = unknown_keys(object, allowed); !bad.empty()) out += where + ":" + bad + "\n";
    };
    auto check_lighting = [&](const json& lit, const std::string& where) {
        check(lit, allowed_keys(v::Level::lighting, false), where + "/lighting");
        for (const json& light : lit["lights"]) check(light, allowed_keys(v::Level::lighting, true), where + "/lighting/lights");
    };
    std::set<std::string> pixel = allowed_keys(v::Level::pixel, false);
    pixel.insert({v::name(v::Name::polygon), v::name(v::Name::scanline)});
    for (const json& p : trace["pixels"]) {
        check(p, pixel, "pixel");
        if (p.contains("lighting")) check_lighting(p["lighting"], "pixel");
    }
    std::set<std::string> scanline = allowed_keys(v::Level::scanline, false);
    scanline.insert(v::name(v::Name::polygon));
    for (const json& s : trace["scanlines"]) check(s, scanline, "scanline");
    for (const json& poly : trace["polygons"]) {
        check(poly, allowed_keys(v::Level::polygon, false), "polygon");
        for (const json& vx : poly["vertices"]) {
            check(vx, allowed_keys(v::Level::vertex, false), "vertex");
            if (vx.contains("lighting")) check_lighting(vx["lighting"], "vertex");
        }
        if (poly.contains("flat")) check_lighting(poly["flat"]["lighting"], "flat");
    }
    return out;
}

// The symbols of a formula line: identifiers and the deck's dotted names (N.L, N.H^ns), with the
// deck's typesetting of a power, "(N.H)^ns", read back as its name.
std::vector<std::string> symbols(std::string text) {
    text = std::regex_replace(text, std::regex(R"(\(([A-Za-z]\.[A-Za-z])\)\^)"), "$1^");
    std::vector<std::string> out;
    const std::regex token(R"([A-Za-z][A-Za-z0-9_]*(\.[A-Za-z])?(\^[a-z]+)?)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), token); it != std::sregex_iterator(); ++it) out.push_back(it->str());
    return out;
}

// The symbols of formula lines that are not the table's names ("" when all are). Lowercase words
// are prose ("sum", "sum_l", "face", "light"); the channel labels R, G, B and the deck program's functions
// (calculateNormal, glNormal3f, normalize) are not quantities; a vertex name with the clipping
// label ("Ic", "yc") is the table's stem.
std::string unknown_symbols(const ui::Formula& f) {
    const std::vector<std::string> all = spellings();
    const std::set<std::string> names(all.begin(), all.end());
    const std::set<std::string> not_quantities = {"R", "G", "B", "NaN", "calculateNormal", "glNormal3f"};
    std::string out;
    for (const ui::FormulaLine& line : f) {
        if (line.kind == ui::LineKind::heading || line.kind == ui::LineKind::note) continue;  // prose
        for (const std::string& s : symbols(line.text)) {
            const bool word = std::all_of(s.begin(), s.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; });
            const bool clipped_vertex = s.size() >= 2 && s.back() == 'c' && names.count(s.substr(0, s.size() - 1) + "1") > 0;
            if (names.count(s) == 0 && !word && !clipped_vertex && not_quantities.count(s) == 0) out += " " + s + " (in \"" + line.text + "\")";
        }
    }
    return out;
}

Traced traced(Method method, LightingForm form = LightingForm::fixed_function) {
    Scene scene = deck_triangle_scene(method);
    scene.shading.lighting = form;
    Result<Traced> r = render_traced(scene);
    EXPECT_TRUE(r.ok());
    return std::move(r).value();
}

// --- The table itself --------------------------------------------------------------------------

TEST(Vocabulary, NoNameIsSpelledTwice) {
    const std::vector<std::string> all = spellings();
    std::set<std::string> seen;
    for (const std::string& s : all) EXPECT_TRUE(seen.insert(s).second) << s << " appears twice";
    EXPECT_GT(all.size(), 100u);
    // The names are the deck's (and the conflicts decided): a pixel's eye point is Pp as Ip and
    // Np, the 24-bit depth is depth24, the specular power N.H^ns.
    for (const char* deck : {"I4", "I5", "N4", "N5", "Ip", "Np", "w4", "w5", "Pp", "depth24", "N.L", "N.H", "N.H^ns", "x1", "I3"})
        EXPECT_NE(v::find(deck), nullptr) << deck;
    for (const char* gone : {"depth", "att", "dist", "y_centre", "global_ambient", "unclamped", "(N.H)^ns", "1/w"})
        EXPECT_EQ(v::find(gone), nullptr) << gone;
    for (const v::Entry& e : v::entries()) {
        EXPECT_EQ(&v::entry(e.id), &e) << e.name;
        EXPECT_NE(std::string(e.meaning), "") << e.name;
        EXPECT_NE(std::string(e.recording), "") << e.name;
        EXPECT_NE(e.methods, 0u) << e.name;
        EXPECT_EQ(e.read == nullptr, e.level == v::Level::mesh) << e.name << ": read from a recording unless a mesh name";
    }
    EXPECT_EQ(v::typeset(v::Name::N_dot_H_ns), "(N.H)^ns");
    EXPECT_EQ(v::vertex_name(v::Name::vertex_I, 0), "Ic");
}

TEST(Vocabulary, FormerSpellingsStandForOneNameAndLessonsReadThem) {
    const std::vector<std::string> all = spellings();
    const std::set<std::string> names(all.begin(), all.end());
    for (const v::FormerSpelling& f : v::former_spellings()) {
        if (f.where == v::Former::lesson) {
            EXPECT_EQ(names.count(f.former), 0u) << f.former << " is a current name: it cannot be a former placeholder";
            ASSERT_NE(v::find_former_placeholder(f.former), nullptr) << f.former;
            EXPECT_EQ(v::find_former_placeholder(f.former)->id, f.now) << f.former;
        }
    }
    EXPECT_EQ(v::find_former_placeholder("depth")->id, v::Name::depth24);
    EXPECT_EQ(v::find_former_placeholder("P"), nullptr) << "P was the trace's pixel key only; in texts it is the lighting P";
}

// --- The lesson placeholders ---------------------------------------------------------------------

TEST(Vocabulary, EveryPlaceholderIsTheTablesName) {
    const std::vector<std::string> all = spellings();
    const std::set<std::string> names(all.begin(), all.end());
    std::size_t printable = 0;
    for (const v::Entry& e : v::entries())
        if (e.read != nullptr && e.type != v::Type::flag) printable += e.level == v::Level::vertex ? 3 : 1;
    const std::vector<std::string> placeholders = placeholder_names();
    EXPECT_EQ(placeholders.size(), printable) << "every name read from a recording (not a flag) is a placeholder";
    for (const std::string& p : placeholders) EXPECT_EQ(names.count(p), 1u) << p << " is not the table's name";
}

// The shipped lessons spell every placeholder as the table does (no former spelling left).
TEST(Vocabulary, LessonFilesUseTheOneSpelling) {
    const std::regex placeholder(R"(\{([A-Za-z][A-Za-z0-9_.^]*)(@[a-z0-9]+)?(:\.[0-9]f)?\})");
    std::size_t seen = 0;
    for (const fs::directory_entry& d : fs::directory_iterator(kLessons)) {
        if (d.path().extension() != ".json") continue;
        std::ifstream in(d.path());
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        for (auto it = std::sregex_iterator(text.begin(), text.end(), placeholder); it != std::sregex_iterator(); ++it) {
            std::string n = (*it)[1].str();
            if (v::find(n) == nullptr && n.rfind('.') != std::string::npos) n.resize(n.rfind('.'));  // a component
            EXPECT_NE(v::find(n), nullptr) << d.path().filename() << ": {" << (*it)[1] << "} is not spelled as the table";
            ++seen;
        }
    }
    EXPECT_GT(seen, 300u);
}

// A placeholder has the number the trace writes under the same name (pixel and scanline names,
// every component), under Gouraud and Phong: the lessons and the trace read one table.
TEST(Vocabulary, PlaceholdersHaveTheTracesValues) {
    for (const Method m : {Method::gouraud, Method::phong, Method::flat}) {
        const std::string method = to_string(m);
        const Result<Lesson> lesson = parse_lesson(
            R"({"format": "shadestep-lesson", "title": {"pt": "L", "en": "L"}, "scene": "scenes/deck-triangle.json", "steps": [
                {"title": {"pt": "P", "en": "P"}, "method": ")" + method + R"(", "show": {"pixel": [8, 4]}, "text": {"pt": "p", "en": "p"}}]})",
            "inline.json", kLessons);
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        const Result<StepRender> r = render_step(lesson.value(), 0);
        ASSERT_TRUE(r.ok());
        const Recording& rec = r->traced.recording;
        const json trace = json::parse(io::trace_to_json(rec, "t"));
        ASSERT_EQ(trace["pixels"].size(), 1u);
        const Focus focus = lesson->steps[0].show;
        std::size_t compared = 0;
        for (const v::Entry& e : v::entries()) {
            if ((e.level != v::Level::pixel && e.level != v::Level::scanline) || e.type == v::Type::flag) continue;
            const json& object = e.level == v::Level::pixel ? trace["pixels"][0] : trace["scanlines"][0];
            ASSERT_EQ(object.contains(e.name), v::exists_for(e.methods, m)) << method << ": " << e.name;
            if (!object.contains(e.name)) continue;
            const json& written = object[e.name];
            const bool vector = written.is_array();
            for (std::size_t c = 0; c < (vector ? written.size() : 1); ++c) {
                static constexpr const char* kVec[] = {"x", "y", "z"};
                static constexpr const char* kColour[] = {"r", "g", "b", "a"};
                const std::string expr = std::string(e.name) + (vector ? std::string(".") + (e.type == v::Type::vec3 ? kVec[c] : kColour[c]) : "");
                const Result<double> value = placeholder_value(lesson.value(), 0, focus, expr, r->scene, rec);
                ASSERT_TRUE(value.ok()) << method << ": " << expr << ": " << value.error().message();
                const double traced_value = (vector ? written[c] : written).get<double>();
                EXPECT_NEAR(value.value(), traced_value, 1e-6 * (1 + std::abs(traced_value))) << method << ": " << expr;
                ++compared;
            }
        }
        EXPECT_GT(compared, 40u) << method;
    }
}

// --- The trace writer ----------------------------------------------------------------------------

TEST(Vocabulary, EveryTraceKeyIsTheTablesName) {
    for (const Method m : {Method::flat, Method::gouraud, Method::phong, Method::color}) {
        const json trace = json::parse(io::trace_to_json(traced(m).recording, "t"));
        ASSERT_FALSE(trace["pixels"].empty());
        EXPECT_EQ(trace_key_errors(trace), "") << to_string(m);
        // And every name of the pixel and scanline levels that exists for the method is written.
        for (const v::Entry& e : v::entries()) {
            if (!v::exists_for(e.methods, m)) continue;
            if (e.level == v::Level::pixel) {
                EXPECT_TRUE(trace["pixels"][0].contains(e.name)) << e.name;
            } else if (e.level == v::Level::scanline) {
                EXPECT_TRUE(trace["scanlines"][0].contains(e.name)) << e.name;
            }
        }
    }
    // Phong's original specular writes R, R.V and R.V^ns in place of N.H^ns.
    const json reflection = json::parse(io::trace_to_json(traced(Method::phong, LightingForm::phong_reflection).recording, "t"));
    const json& light = reflection["pixels"][0]["lighting"]["lights"][0];
    EXPECT_TRUE(light.contains("R.V^ns") && light.contains("R") && !light.contains("N.H^ns")) << light.dump();
    EXPECT_EQ(trace_key_errors(reflection), "");
}

TEST(Vocabulary, EveryCsvColumnIsTheTablesName) {
    for (const Method m : {Method::gouraud, Method::phong}) {
        const std::string csv = io::trace_to_csv(traced(m).recording);
        std::string header = csv.substr(0, csv.find('\n'));
        std::stringstream in(header);
        std::size_t columns = 0;
        for (std::string col; std::getline(in, col, ',');) {
            ++columns;
            const v::Entry* e = v::find(col);
            if (e == nullptr && col.rfind('_') != std::string::npos) e = v::find(col.substr(0, col.rfind('_')));  // I4_r, Np_x
            EXPECT_NE(e, nullptr) << col;
        }
        EXPECT_GT(columns, 30u);
    }
}

// --- The formulas ----------------------------------------------------------------------------------

TEST(Vocabulary, EveryFormulaSymbolIsInTheTable) {
    for (const Method m : {Method::flat, Method::gouraud, Method::phong}) {
        const Traced t = traced(m);
        const Recording& rec = t.recording;
        ASSERT_FALSE(rec.pixels.empty());
        const PixelTrace px = explain_pixel(rec, std::uint32_t(rec.pixels.size() / 2));
        for (const Language lang : {Language::en, Language::pt}) {
            EXPECT_EQ(unknown_symbols(ui::edge_point_formula(rec, px.scanline, 4, lang)), "") << to_string(m);
            EXPECT_EQ(unknown_symbols(ui::edge_point_formula(rec, px.scanline, 5, lang)), "") << to_string(m);
            EXPECT_EQ(unknown_symbols(ui::pixel_formula(rec, px, lang)), "") << to_string(m);
            EXPECT_EQ(unknown_symbols(ui::polygon_formula(rec, px.polygon, lang)), "") << to_string(m);
            EXPECT_EQ(unknown_symbols(ui::final_color_formula(px.sample.color, px.sample.rgba, lang)), "");
            Illumination lit;
            ASSERT_TRUE(explain_vertex(rec, px.polygon, 0, &lit));
            EXPECT_EQ(unknown_symbols(ui::lighting_formula(rec, lit, lang)), "") << to_string(m);
        }
    }
    const Mesh mesh = make_gaussian(4, NormalOption::deck_vertex);
    for (const NormalOption o : {NormalOption::average, NormalOption::area_weighted}) {
        EXPECT_EQ(unknown_symbols(ui::vertex_normal_formula(explain_vertex_normal(mesh, gaussian_position(4, 2, 2), o), o, Language::en)), "");
    }
    const GaussianPoint at{1, 1};
    EXPECT_EQ(unknown_symbols(ui::deck_normal_formula(deck_calculate_normal_at(4, at), NormalOption::deck_vertex, at, glm::vec3(0, 1, 0),
                                                      Language::en)),
              "");
}

// --- The checks can fail -----------------------------------------------------------------------

TEST(Vocabulary, TheChecksFindAWrongName) {
    json trace = json::parse(io::trace_to_json(traced(Method::phong).recording, "t"));
    trace["pixels"][0]["P"] = trace["pixels"][0]["Pp"];  // the trace's former key for the pixel's eye point
    trace["scanlines"][0]["y_centre"] = 4.5;
    trace["pixels"][0]["lighting"]["lights"][0]["(N.H)^ns"] = 0.5;
    EXPECT_EQ(trace_key_errors(trace), "pixel: P\npixel/lighting/lights: (N.H)^ns\nscanline: y_centre\n");
    const ui::Formula wrong = {{ui::LineKind::formula, "Ip = (x5 - xp)/(x5 - x4) I4 + (xp - x4)/(x5 - x4) I_5"},
                               {ui::LineKind::substitution, "(N.H)^ns = 0.5   N.V = 1"}};
    EXPECT_EQ(unknown_symbols(wrong), " I_5 (in \"" + wrong[0].text + "\") N.V (in \"" + wrong[1].text + "\")");
    EXPECT_EQ(symbols("ks (N.H)^ns Il"), (std::vector<std::string>{"ks", "N.H^ns", "Il"}));
}

}  // namespace
}  // namespace shadestep
