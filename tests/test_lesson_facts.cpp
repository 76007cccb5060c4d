// The lessons' corrections, each checked where a number or a rule is involved.
//   - every sum a lesson shows adds up on the page (within the rounding of its printed terms);
//   - code spans `...` may hold a listing's literals (0.0), prose may not;
//   - gl_version claims (OpenGL 2.1, glProvokingVertex in 3.2) hold, and false ones are reported;
//   - lesson 10 compares the methods on one pixel, and its compare figure's Gouraud uses the
//     deck's fixed function with an infinite viewer while its Phong uses the shader's local viewer;
//   - lesson 04 shows N_V at an interior vertex (six faces) and the border case (three faces) apart,
//     and the border's gap to the exact normal is the larger;
//   - lesson 03's positional-light pixel is not saturated, so its N.L variation shows;
//   - 08/3: under Gouraud the slope jumps at the edges while the intensity is continuous (numbers);
//   - lesson 11 shows gl_NormalMatrix on a non-uniformly scaled sphere, both ways.
// The corrections a lecturer found, each checked where a number or a rule is
// involved (a sum that saturates shows its clamp; lesson 03 agrees with its scene on the three
// conditions; a uniform scale halves the normal; the weights' hints divide by the span; the
// Portuguese numbers and words; where ka, Ia... come from; every last step names the next key).
#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace shadestep {
namespace {

namespace fs = std::filesystem;

const fs::path kLessons = fs::path(SHADESTEP_LESSONS);

Lesson lesson_named(const std::string& file) {
    Result<Lesson> r = load_lesson(kLessons / file);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    return r.ok() ? std::move(r).value() : Lesson{};
}

std::vector<fs::path> lesson_files() {
    std::vector<fs::path> out;
    for (const fs::directory_entry& e : fs::directory_iterator(kLessons))
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// A printed number in either language ("0,434" or "0.434", maybe negative) as a double.
double read_printed(std::string s) {
    for (char& c : s)
        if (c == ',') c = '.';
    return std::stod(s);
}

// Every "a + b (+ c ...) = d" written with printed numbers in a filled text.
struct Sum {
    std::vector<double> terms;
    double total = 0;
    std::string text;
    int decimals = 3;
};
std::vector<Sum> sums_in(const std::string& filled) {
    // A number: optional minus, digits, a decimal mark (. or , followed by a digit), digits.
    static const std::string num = "-?[0-9]+(?:[.,][0-9]+)?";
    static const std::regex sum("(" + num + ")((?:\\s*\\+\\s*" + num + ")+)\\s*=\\s*(" + num + ")");
    static const std::regex term(num);
    std::vector<Sum> out;
    for (auto it = std::sregex_iterator(filled.begin(), filled.end(), sum); it != std::sregex_iterator(); ++it) {
        Sum s;
        s.text = it->str();
        s.terms.push_back(read_printed((*it)[1].str()));
        const std::string rest = (*it)[2].str();
        for (auto t = std::sregex_iterator(rest.begin(), rest.end(), term); t != std::sregex_iterator(); ++t)
            s.terms.push_back(read_printed(t->str()));
        s.total = read_printed((*it)[3].str());
        const std::string first = (*it)[1].str();
        const std::size_t mark = first.find_first_of(".,");
        s.decimals = mark == std::string::npos ? 0 : int(first.size() - mark - 1);
        out.push_back(s);
    }
    return out;
}

TEST(LessonFacts, EverySumALessonShowsAddsUpOnThePage) {
    std::size_t checked = 0;
    for (const fs::path& f : lesson_files()) {
        Result<Lesson> lesson = load_lesson(f);
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        for (std::size_t k = 0; k < lesson->steps.size(); ++k) {
            const LessonStep& step = lesson->steps[k];
            if (step.text.pt.find('+') == std::string::npos) continue;  // no sum: no render needed
            Result<StepRender> r = render_step(*lesson, k);
            ASSERT_TRUE(r.ok()) << r.error().message();
            for (const Language lang : {Language::pt, Language::en}) {
                Result<std::string> t = render_text(*lesson, k, lang, *r);
                ASSERT_TRUE(t.ok()) << t.error().message();
                for (const Sum& s : sums_in(*t)) {
                    double total = 0;
                    for (double x : s.terms) total += x;
                    // Each printed term and the total are rounded to `decimals`: half a unit each.
                    const double unit = std::pow(10.0, -s.decimals);
                    const double slack = 0.5 * unit * double(s.terms.size() + 1) + 1e-9;
                    EXPECT_LE(std::fabs(total - s.total), slack)
                        << f.filename() << step.place << ": \"" << s.text << "\" does not add up (the terms give " << total << ")";
                    ++checked;
                }
            }
        }
    }
    // 01/5 (one channel, both languages) and 09/4 (three channels, both languages) at least.
    EXPECT_GE(checked, 8u);
}

// The index of the step whose Portuguese title is `title` (steps may be added before it).
std::size_t step_titled(const Lesson& lesson, const std::string& title) {
    for (std::size_t k = 0; k < lesson.steps.size(); ++k)
        if (lesson.steps[k].title.pt == title) return k;
    ADD_FAILURE() << lesson.file << ": no step titled \"" << title << "\"";
    return lesson.steps.size();
}

TEST(LessonFacts, TheAmbientTermIsInTheSumsOf01And09) {
    // 01/6 (01/5 before lesson 01 got its OpenGL-parameters step) and 09/4 used to leave ka·Ia out:
    // 0,434 + 0,225 = 0,659 against a colour of 0,700.
    const std::size_t pixel01 = step_titled(lesson_named("01-illumination.json"), "O mesmo modelo num pixel");
    for (const auto& [file, step] : {std::pair<const char*, std::size_t>{"01-illumination.json", pixel01}, {"09-phong.json", 3}}) {
        const Lesson lesson = lesson_named(file);
        ASSERT_GT(lesson.steps.size(), step);
        Result<StepRender> r = render_step(lesson, step);
        ASSERT_TRUE(r.ok()) << r.error().message();
        Result<std::string> t = render_text(lesson, step, Language::pt, *r);
        ASSERT_TRUE(t.ok()) << t.error().message();
        const std::vector<Sum> sums = sums_in(*t);
        ASSERT_FALSE(sums.empty()) << file << ": " << *t;
        EXPECT_EQ(sums[0].terms.size(), 3u) << file << ": ka·Ia + diffuse + specular";
        EXPECT_NE(t->find("ka·Ia"), std::string::npos);
    }
}

const char* kMini = R"({"format": "shadestep-lesson", "title": {"pt": "Mini", "en": "Mini"},
  "scene": "scenes/deck-triangle.json",
  "steps": [{"title": {"pt": "Passo", "en": "Step"}, "text": {"pt": "PT", "en": "EN"}, "method": "gouraud" CLAIMS}]})";

Result<Lesson> mini(const std::string& pt, const std::string& claims = "") {
    std::string text = kMini;
    text.replace(text.find("PT"), 2, pt);
    text.replace(text.find("CLAIMS"), 6, claims);
    return parse_lesson(text, "mini.json", kLessons);
}

TEST(LessonFacts, CodeSpansMayHoldLiteralsProseMayNot) {
    EXPECT_TRUE(mini("a forma portável: `pow(max(dot(halfv, normv), 0.0), shininess)`").ok());
    const Result<Lesson> prose = mini("a forma portável: pow(max(dot(halfv, normv), 0.0), shininess)");
    ASSERT_FALSE(prose.ok());
    EXPECT_NE(prose.error().reason.find("the number \"0\" is typed by hand"), std::string::npos) << prose.error().message();
    const Result<Lesson> open = mini("um `max(0, x) sem fim");
    ASSERT_FALSE(open.ok());
    EXPECT_NE(open.error().reason.find("code span"), std::string::npos) << open.error().message();
    // Numbers after a closed span are checked again.
    EXPECT_FALSE(mini("`max(0, x)` e 255").ok());
}

TEST(LessonFacts, GlVersionClaimsHoldAndFalseOnesAreReported) {
    const std::string v21 = R"(, "claims": [{"quantity": "gl_version", "value": [2, 1], "text": "OpenGL 2.1"},
                                 {"quantity": "gl_version", "feature": "glProvokingVertex", "value": [3, 2], "text": "OpenGL 3.2"}])";
    Result<Lesson> ok = mini("no OpenGL 2.1 é fixo; glProvokingVertex veio no OpenGL 3.2", v21);
    ASSERT_TRUE(ok.ok()) << ok.error().message();
    Result<StepRender> r = render_step(*ok, 0);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(check_claims(*ok, 0, r->scene, r->traced.image).empty());

    const std::string wrong = R"(, "claims": [{"quantity": "gl_version", "feature": "glProvokingVertex", "value": [2, 1], "text": "OpenGL 2.1"}])";
    Result<Lesson> bad = mini("glProvokingVertex veio no OpenGL 2.1", wrong);
    ASSERT_TRUE(bad.ok()) << bad.error().message();
    const std::vector<InputError> failures = check_claims(*bad, 0, r->scene, r->traced.image);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_EQ(failures[0].place, "/steps/0/claims/0");
    EXPECT_NE(failures[0].reason.find("gl_version is [3, 2]"), std::string::npos) << failures[0].reason;

    const std::string unknown = R"(, "claims": [{"quantity": "gl_version", "feature": "glFoo", "value": [2, 1], "text": "OpenGL 2.1"}])";
    const Result<Lesson> u = mini("no OpenGL 2.1", unknown);
    ASSERT_FALSE(u.ok());
    EXPECT_EQ(u.error().place, "/steps/0/claims/0/feature");
    EXPECT_NE(u.error().reason.find("glProvokingVertex"), std::string::npos) << u.error().reason;
}

TEST(LessonFacts, Lesson10ComparesOnePixelAndLabelsEachPanelsViewer) {
    const Lesson lesson = lesson_named("10-gaussian-resolution.json");
    ASSERT_GE(lesson.steps.size(), 4u);
    for (const LessonStep& s : lesson.steps) {
        ASSERT_EQ(s.show.kind, FocusKind::pixel) << s.place;
        EXPECT_EQ(s.show.x, lesson.steps[0].show.x) << s.place << ": the methods are compared on one pixel";
        EXPECT_EQ(s.show.y, lesson.steps[0].show.y) << s.place;
    }
    // Step 3: Phong with the deck's shader (local viewer) beside the deck's Gouraud (fixed function, infinite viewer).
    const Scene phong = step_scene(lesson, 2);
    EXPECT_EQ(phong.shading.method, Method::phong);
    EXPECT_EQ(phong.shading.lighting, LightingForm::deck_shader);
    const std::optional<Scene> gouraud = compare_scene(lesson, 2);
    ASSERT_TRUE(gouraud.has_value());
    EXPECT_EQ(gouraud->shading.method, Method::gouraud);
    EXPECT_EQ(gouraud->shading.lighting, LightingForm::fixed_function);
    EXPECT_FALSE(gouraud->light_model.local_viewer);
    for (const Language lang : {Language::pt, Language::en}) {
        const std::string& t = lesson.steps[2].text.in(lang);
        EXPECT_NE(t.find(lang == Language::pt ? "observador local" : "local viewer"), std::string::npos);
        EXPECT_NE(t.find(lang == Language::pt ? "observador no infinito" : "infinite viewer"), std::string::npos);
    }
}

// The centroids of the mesh's polygons that use a position.
std::vector<glm::vec3> faces_at(const Mesh& mesh, std::uint32_t position) {
    std::vector<glm::vec3> out;
    for (const Polygon& p : mesh.polygons) {
        bool uses = false;
        glm::vec3 c(0.0f);
        for (std::uint32_t k = 0; k < p.count; ++k) {
            const Vertex& v = mesh.vertices[mesh.indices[p.first + k]];
            uses = uses || v.position == position;
            c += mesh.positions[v.position] / float(p.count);
        }
        if (uses) out.push_back(c);
    }
    return out;
}

TEST(LessonFacts, Lesson04ShowsAnInteriorVertexAndTheBorderApart) {
    const Lesson lesson = lesson_named("04-vertex-normals.json");
    ASSERT_GE(lesson.steps.size(), 7u);
    // Steps 2-5 at vertex 1 of polygon 10: six faces around it, on both sides in x and in z.
    // Steps 6-7 at vertex 1 of polygon 5: three faces, all on one side (the border).
    auto around = [&](std::size_t step, glm::vec3* at) {
        const Scene s = step_scene(lesson, step);
        const Polygon& p = s.mesh.polygons.at(*lesson.steps[step].show.polygon);
        const std::uint32_t position = s.mesh.vertices[s.mesh.indices[p.first]].position;
        *at = s.mesh.positions[position];
        return faces_at(s.mesh, position);
    };
    for (std::size_t step : {1u, 2u, 3u, 4u}) {
        glm::vec3 p;
        const std::vector<glm::vec3> faces = around(step, &p);
        EXPECT_EQ(faces.size(), 6u) << "step " << step + 1 << ": an interior vertex";
        auto both_sides = [&](int axis) {
            bool below = false, above = false;
            for (const glm::vec3& c : faces) (c[axis] < p[axis] ? below : above) = true;
            return below && above;
        };
        EXPECT_TRUE(both_sides(0) && both_sides(2)) << "step " << step + 1;
    }
    for (std::size_t step : {5u, 6u}) {
        glm::vec3 p;
        const std::vector<glm::vec3> faces = around(step, &p);
        EXPECT_EQ(faces.size(), 3u) << "step " << step + 1 << ": a border vertex";
        bool one_side = true;
        for (const glm::vec3& c : faces) one_side = one_side && c.z > p.z;
        EXPECT_TRUE(one_side) << "step " << step + 1 << ": all its faces on one side";
    }
    // The same vertex in the steps that compare it: the mean (2, 6) and the exact normal (5, 7).
    glm::vec3 a, b;
    around(1, &a);
    around(4, &b);
    EXPECT_EQ(a, b);
    around(5, &a);
    around(6, &b);
    EXPECT_EQ(a, b);
}

TEST(LessonFacts, Lesson03PositionalLightPixelIsNotSaturated) {
    const Lesson lesson = lesson_named("03-flat-gaussian.json");
    ASSERT_GE(lesson.steps.size(), 3u);
    Result<StepRender> r = render_step(lesson, 2);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const Rgba8 px = r->traced.image.at(lesson.steps[2].show.x, lesson.steps[2].show.y);
    EXPECT_LT(int(px.r), 255);
    EXPECT_LT(int(px.g), 255);
    EXPECT_LT(int(px.b), 255);
}

TEST(LessonStructure, EveryLessonStatesObjectivesSlidesAndASummary) {
    for (const fs::path& f : lesson_files()) {
        const Lesson lesson = lesson_named(f.filename().string());
        ASSERT_FALSE(lesson.steps.empty()) << f;
        EXPECT_FALSE(lesson.slides.empty()) << f.filename() << ": names the lecture's slides it follows";
        const LessonStep& first = lesson.steps.front();
        EXPECT_EQ(first.text.pt.rfind("Objetivos: ", 0), 0u) << f.filename();
        EXPECT_EQ(first.text.en.rfind("Objectives: ", 0), 0u) << f.filename();
        for (const std::string& slide : lesson.slides) {
            EXPECT_NE(first.text.pt.find("«" + slide + "»"), std::string::npos) << f.filename() << ": " << slide;
            EXPECT_NE(first.text.en.find("“" + slide + "”"), std::string::npos) << f.filename() << ": " << slide;
        }
        const LessonStep& last = lesson.steps.back();
        EXPECT_NE(last.text.pt.find("Resumo da lição: "), std::string::npos) << f.filename();
        EXPECT_NE(last.text.en.find("Lesson summary: "), std::string::npos) << f.filename();
    }
    // A slide title the lecture does not have is refused.
    const Result<Lesson> bad = parse_lesson(R"({"format": "shadestep-lesson", "title": {"pt": "a", "en": "a"},
        "slides": ["Rendering de Superfície: Blinn shading"], "scene": "scenes/deck-triangle.json",
        "steps": [{"title": {"pt": "p", "en": "s"}, "text": {"pt": "p", "en": "e"}, "method": "gouraud"}]})",
                                            "x.json", kLessons);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().place, "/slides/0");
}

// 08/3 in numbers: along every row of the step's picture, at every edge where one visible triangle
// hands over to the next, Gouraud's intensity is continuous (both triangles reach the same I at
// the shared edge point) while its first derivative, the slope per pixel, jumps; inside a triangle
// the slope is constant (the second derivative is zero there).
TEST(LessonFacts, Lesson08GouraudSlopeJumpsAtEdgesWhileIntensityIsContinuous) {
    const Lesson lesson = lesson_named("08-mach-bands.json");
    ASSERT_GE(lesson.steps.size(), 3u);
    const LessonStep& step = lesson.steps[2];
    ASSERT_EQ(step.method, Method::gouraud);
    ASSERT_NE(step.text.en.find("first derivative (the slope)"), std::string::npos);
    ASSERT_NE(step.text.pt.find("primeira derivada (a inclinação)"), std::string::npos);
    const Scene scene = step_scene(lesson, 2);
    Result<Traced> traced = render_traced(scene);
    ASSERT_TRUE(traced.ok()) << traced.error().message();
    const Recording& rec = traced->recording;

    // The visible fragment of every pixel: the last one drawn that passed the depth test.
    const int width = scene.viewport.width, height = scene.viewport.height;
    std::vector<std::int64_t> visible(std::size_t(width) * std::size_t(height), -1);
    for (std::uint32_t i = 0; i < rec.pixel_count(); ++i) {
        if (!rec.pixels[i].depth_passed) continue;
        const int y = rec.scanline_row(rec.pixels[i].scanline);
        visible[std::size_t(y) * std::size_t(width) + rec.pixels[i].x] = i;
    }
    auto slope = [&](const ScanlineTrace& s) { return (s.p5.I - s.p4.I) / float(s.p5.x - s.p4.x); };
    auto largest = [](const glm::vec4& v) { return std::max({std::fabs(v.r), std::fabs(v.g), std::fabs(v.b)}); };

    int crossings = 0, jumps = 0;
    float largest_jump = 0.0f;
    std::vector<glm::vec4> I(static_cast<std::size_t>(width));
    std::vector<std::int64_t> scanline(static_cast<std::size_t>(width));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::int64_t v = visible[std::size_t(y) * std::size_t(width) + std::size_t(x)];
            scanline[std::size_t(x)] = -1;
            if (v < 0) continue;
            const PixelTrace t = explain_pixel(rec, std::uint32_t(v));
            I[std::size_t(x)] = t.sample.I;
            scanline[std::size_t(x)] = t.scanline;
        }
        for (int x = 2; x + 1 < width; ++x) {
            const std::int64_t a = scanline[std::size_t(x - 1)], b = scanline[std::size_t(x)];
            if (a < 0 || b < 0 || a == b) continue;
            // Two pixels of each triangle on either side of the edge.
            if (scanline[std::size_t(x - 2)] != a || scanline[std::size_t(x + 1)] != b) continue;
            const ScanlineTrace left = rec.scanline(std::uint32_t(a)), right = rec.scanline(std::uint32_t(b));
            if (std::fabs(left.p5.x - right.p4.x) > 1e-4) continue;  // not an edge the two share
            ++crossings;
            SCOPED_TRACE("row " + std::to_string(y) + ", edge at x = " + std::to_string(left.p5.x));
            // The intensity is continuous: both triangles give the same I where they meet.
            EXPECT_LE(largest(left.p5.I - right.p4.I), 1e-5f);
            // Inside each triangle the pixel-to-pixel difference is the triangle's constant slope.
            const glm::vec4 d_left = I[std::size_t(x - 1)] - I[std::size_t(x - 2)];
            const glm::vec4 d_right = I[std::size_t(x + 1)] - I[std::size_t(x)];
            EXPECT_LE(largest(d_left - slope(left)), 1e-5f);
            EXPECT_LE(largest(d_right - slope(right)), 1e-5f);
            // Across the edge the step is no bigger than one pixel's worth of either slope: no jump in I.
            const glm::vec4 d_across = I[std::size_t(x)] - I[std::size_t(x - 1)];
            EXPECT_LE(largest(d_across), std::max(largest(d_left), largest(d_right)) + 1e-5f);
            // The first derivative jumps.
            const float jump = largest(d_right - d_left);
            largest_jump = std::max(largest_jump, jump);
            if (jump > 1e-3f) ++jumps;
        }
    }
    std::printf("08/3: %d shared edges crossed with two pixels on each side, %d slope jumps over 0.001 per pixel, "
                "the largest %.4f\n", crossings, jumps, double(largest_jump));
    // Measured: 1272 crossings, 1070 of them (84%) with a slope jump over 0.001 per pixel (the
    // rest are diagonals across which the gradient barely turns), the largest 0.0129 per pixel,
    // while no crossing's intensity differs by more than 1e-5 between the two triangles.
    EXPECT_GE(crossings, 1000) << "visible edges crossed";
    EXPECT_GE(jumps * 5, crossings * 4) << "the slope jumps at most edges (largest jump " << largest_jump << " per pixel)";
    EXPECT_GT(largest_jump, 0.01f);
}

// Lesson 11's gl_NormalMatrix steps: one vertex of one sphere before glScalef(2, 1, 1), after it
// with the normal matrix, and with the modelview. Before: N1 is glNormal itself. With the normal
// matrix N1 stays perpendicular to the scaled surface; with the modelview it does not, and N.L
// drops, as the text says ("bem menor" / "much less", "mais escura" / "darker").
TEST(LessonFacts, Lesson11ShowsTheNormalMatrixOnAScaledSphereBothWays) {
    const Lesson lesson = lesson_named("11-opengl-shading.json");
    ASSERT_GE(lesson.steps.size(), 11u);
    const std::size_t before = 8, right = 9, wrong = 10;
    struct AtVertex1 {
        Scene scene;
        glm::vec3 glnormal{0}, N1{0};
        float n_dot_l = 0;
        Rgba8 pixel;
    };
    auto at_vertex1 = [&](std::size_t k) {
        AtVertex1 out;
        Result<StepRender> r = render_step(lesson, k);
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
        if (!r.ok()) return out;
        out.scene = r->scene;
        const Recording& rec = r->traced.recording;
        EXPECT_EQ(rec.polygon_count(), 1u) << "step " << k + 1 << " records its polygon";
        const std::vector<WindowVertex> vs = rec.polygon_vertices(0);
        EXPECT_FALSE(vs.empty());
        if (vs.empty()) return out;
        EXPECT_EQ(vs[0].label, 1);
        out.glnormal = out.scene.mesh.vertices[vs[0].mesh_vertex].normal;
        out.N1 = vs[0].N;
        Illumination ill;
        EXPECT_TRUE(explain_vertex(rec, 0, 0, &ill));
        EXPECT_FALSE(ill.lights.empty());
        if (!ill.lights.empty()) out.n_dot_l = ill.lights[0].N_dot_L;
        // The window position of vertex 1, to read the image there.
        out.pixel = r->traced.image.at(int(vs[0].x), int(vs[0].y));
        return out;
    };
    for (std::size_t k : {before, right, wrong}) {
        EXPECT_EQ(lesson.steps[k].method, Method::phong);
        EXPECT_EQ(lesson.steps[k].show.kind, FocusKind::polygon);
        EXPECT_EQ(lesson.steps[k].show.polygon, lesson.steps[before].show.polygon) << "the same triangle each time";
    }
    const AtVertex1 b = at_vertex1(before), r = at_vertex1(right), w = at_vertex1(wrong);
    EXPECT_EQ(b.glnormal, r.glnormal);
    EXPECT_EQ(b.glnormal, w.glnormal);
    EXPECT_TRUE(b.scene.model.identity());
    EXPECT_EQ(r.scene.model.scale, glm::vec3(2.0f, 1.0f, 1.0f));
    EXPECT_EQ(w.scene.model.scale, glm::vec3(2.0f, 1.0f, 1.0f));
    EXPECT_EQ(r.scene.normal_transform, NormalTransform::normal_matrix);
    EXPECT_EQ(w.scene.normal_transform, NormalTransform::modelview);

    // Before: the camera only translates, so N1 is glNormal itself, of length one.
    EXPECT_NEAR(glm::length(b.N1 - b.glnormal), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(b.N1), 1.0f, 1e-6f);
    // Two object-space tangents of the sphere at the vertex, taken to eye space by the modelview.
    const glm::vec3 n = b.glnormal;
    const glm::vec3 t1 = glm::normalize(glm::cross(n, glm::vec3(0, 1, 0)));
    const glm::vec3 t2 = glm::cross(n, t1);
    const glm::mat3 M(scene_modelview(r.scene));
    for (const glm::vec3& t : {t1, t2}) {
        const glm::vec3 te = glm::normalize(M * t);
        EXPECT_NEAR(glm::dot(glm::normalize(r.N1), te), 0.0f, 1e-6f) << "gl_NormalMatrix: perpendicular";
    }
    EXPECT_GT(std::fabs(glm::dot(glm::normalize(w.N1), glm::normalize(M * t1))) +
                  std::fabs(glm::dot(glm::normalize(w.N1), glm::normalize(M * t2))),
              0.3f)
        << "gl_ModelViewMatrix: no longer perpendicular";
    EXPECT_LT(glm::length(r.N1), 1.0f) << "\"tem comprimento menor que um\"";
    EXPECT_GT(r.N1.x, 0.0f);
    EXPECT_NEAR(r.N1.x, n.x / 2.0f, 1e-6f) << "the normal matrix halves x";
    EXPECT_NEAR(w.N1.x, n.x * 2.0f, 1e-6f) << "the modelview doubles it";
    // N.L is much less with the modelview, and the pixel at vertex 1 darker.
    EXPECT_GT(r.n_dot_l - w.n_dot_l, 0.3f) << "right " << r.n_dot_l << ", wrong " << w.n_dot_l;
    EXPECT_LT(int(w.pixel.b), int(r.pixel.b) - 40);
}

TEST(LessonFacts, TheWordingCorrectionsAreInPlace) {
    // 08/3: the first derivative (the slope) jumps under Gouraud, not the second.
    const Lesson mach = lesson_named("08-mach-bands.json");
    EXPECT_NE(mach.steps.at(2).text.en.find("first derivative (the slope)"), std::string::npos);
    EXPECT_NE(mach.steps.at(2).text.pt.find("primeira derivada (a inclinação)"), std::string::npos);
    // 12/5 quotes the portable code with its literal.
    const Lesson glsl = lesson_named("12-glsl-per-fragment.json");
    EXPECT_NE(glsl.steps.at(4).text.en.find("`pow(max(dot(halfv, normv), 0.0), shininess)`"), std::string::npos);
    // 07: (c) heads the odd highlight shapes, not the lost highlight.
    const Lesson problems = lesson_named("07-gouraud-problems.json");
    EXPECT_EQ(problems.steps.at(2).title.pt.find("(c)"), std::string::npos);
    EXPECT_EQ(problems.steps.at(3).title.pt.rfind("(c)", 0), 0u);
    // The lecture is "a aula" in Portuguese; the lessons' pt terms.
    for (const fs::path& f : lesson_files()) {
        const Lesson lesson = lesson_named(f.filename().string());
        std::string all = lesson.title.pt + lesson.summary.pt;
        for (const LessonStep& s : lesson.steps) {
            all += s.title.pt + s.text.pt;
            for (const Question& q : s.questions) all += q.prompt.pt + q.answer.pt;
        }
        for (const char* wrong : {"o slide", "O slide", "do slide", "o deck", "do deck", "vértice provocante", "Um normal",
                                  "diferença para frente", "sombreamento", "quinas", "mais curta que um", "Condição um falha"}) {
            EXPECT_EQ(all.find(wrong), std::string::npos) << f.filename() << ": \"" << wrong << "\"";
        }
    }
}

// --- Corrections a lecturer found in the lesson texts ------------------------

// Every text a student reads in a lesson, in one language, with where it is.
struct Said {
    std::string where;
    std::string text;
};
std::vector<Said> everything_said(const Lesson& lesson, Language lang) {
    std::vector<Said> out{{"/title", lesson.title.in(lang)}, {"/summary", lesson.summary.in(lang)}};
    for (const LessonStep& s : lesson.steps) {
        out.push_back({s.place + "/title", s.title.in(lang)});
        out.push_back({s.place + "/text", s.text.in(lang)});
        for (std::size_t i = 0; i < s.questions.size(); ++i) {
            out.push_back({s.place + "/questions/" + std::to_string(i) + "/prompt", s.questions[i].prompt.in(lang)});
            out.push_back({s.place + "/questions/" + std::to_string(i) + "/answer", s.questions[i].answer.in(lang)});
        }
        if (s.exercise) {
            out.push_back({s.place + "/exercise/prompt", s.exercise->prompt.in(lang)});
            for (std::size_t i = 0; i < s.exercise->hints.size(); ++i)
                out.push_back({s.place + "/exercise/hints/" + std::to_string(i), s.exercise->hints[i].in(lang)});
        }
    }
    return out;
}

// A text's prose: code spans `...` and placeholders {...} blanked out.
std::string prose(const std::string& text) {
    static const std::regex code("`[^`]*`"), placeholder("\\{[^}]*\\}");
    return std::regex_replace(std::regex_replace(text, code, " "), placeholder, " ");
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A number as the lesson prints it: three decimals, the language's decimal mark.
std::string printed(double v, Language lang) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    std::string s = buf;
    if (lang == Language::pt) std::replace(s.begin(), s.end(), '.', ',');
    return s;
}

// "A sum that saturates is written out: 0,040 + 0,878 + 0,214 = 1,132 → 1,000 (saturado)". Every sum
// a lesson prints whose total leaves [0, 1] is followed by its clamp, and every clamp it prints
// follows a sum that does leave [0, 1] and lands on the bound.
TEST(LessonFacts, EverySumThatSaturatesShowsItsClamp) {
    static const std::string num = "-?[0-9]+(?:[.,][0-9]+)?";
    static const std::regex sum("(" + num + ")((?:\\s*\\+\\s*" + num + ")+)\\s*=\\s*(" + num + ")(\\s*→\\s*(" + num +
                                ")\\s*\\((saturado|saturated)\\))?");
    int clamps[2] = {0, 0};
    for (const fs::path& f : lesson_files()) {
        const Lesson lesson = lesson_named(f.filename().string());
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            if (!has(lesson.steps[k].text.pt, "+")) continue;
            Result<StepRender> r = render_step(lesson, k);
            ASSERT_TRUE(r.ok()) << r.error().message();
            for (const Language lang : {Language::pt, Language::en}) {
                Result<std::string> t = render_text(lesson, k, lang, *r);
                ASSERT_TRUE(t.ok()) << t.error().message();
                for (auto it = std::sregex_iterator(t->begin(), t->end(), sum); it != std::sregex_iterator(); ++it) {
                    const std::smatch& m = *it;
                    const double total = read_printed(m[3].str());
                    const bool saturates = total > 1.0 || total < 0.0;
                    SCOPED_TRACE(f.filename().string() + lesson.steps[k].place + ": \"" + m.str() + "\"");
                    if (!m[4].matched) {
                        EXPECT_FALSE(saturates) << "a sum that saturates must show its clamp (\"→ 1,000 (saturado)\")";
                        continue;
                    }
                    ++clamps[lang == Language::pt ? 0 : 1];
                    EXPECT_TRUE(saturates) << "a clamp after a sum inside [0, 1]";
                    EXPECT_EQ(read_printed(m[5].str()), total > 1.0 ? 1.0 : 0.0);
                    EXPECT_EQ(m[6].str(), lang == Language::pt ? "saturado" : "saturated");
                }
            }
        }
    }
    // 01's pixel (red), 09/4 (red) and 12/2 (all three channels), in each language.
    EXPECT_GE(clamps[0], 5);
    EXPECT_GE(clamps[1], 5);
}

// 12/2 printed gl_FragColor = ambient + diffuse + specular = (1,000; 1,000; 1,000): now the sum
// before the clamp, (1,298; 1,298; 1,494), channel by channel, then the clamp at the shader's output.
TEST(LessonFacts, Lesson12ShowsTheFragmentShadersSumBeforeTheClamp) {
    const Lesson lesson = lesson_named("12-glsl-per-fragment.json");
    const std::size_t k = step_titled(lesson, "O fragment shader");
    ASSERT_LT(k, lesson.steps.size());
    Result<StepRender> r = render_step(lesson, k);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->scene.shading.lighting, LightingForm::deck_shader);
    for (const Language lang : {Language::pt, Language::en}) {
        Result<std::string> t = render_text(lesson, k, lang, *r);
        ASSERT_TRUE(t.ok()) << t.error().message();
        for (const char* c : {"r", "g", "b"}) {
            Result<double> raw = placeholder_value(lesson, k, lesson.steps[k].show, std::string("Iraw.") + c, r->scene, r->traced.recording);
            ASSERT_TRUE(raw.ok()) << raw.error().message();
            EXPECT_GT(*raw, 1.0) << c << ": the deck's pixel saturates";
            const std::string clamp = printed(*raw, lang) + " → " + printed(1.0, lang) +
                                      (lang == Language::pt ? " (saturado)" : " (saturated)");
            EXPECT_TRUE(has(*t, clamp)) << "\"" << clamp << "\" in: " << *t;
        }
        EXPECT_TRUE(has(*t, lang == Language::pt ? "saída do fragment shader" : "fragment shader's output")) << *t;
        EXPECT_FALSE(has(*t, lang == Language::pt ? "especular = (" : "specular = (")) << "the clamped colour as the sum";
    }
}

// 03/1 and 03/5 said the three conditions fail and spoke of a near viewer, while 03/4 says the
// third one (the infinite viewer) holds. The scene: a positional light, the viewer at infinity.
TEST(LessonFacts, Lesson03AgreesWithItsSceneOnTheThreeConditions) {
    const Lesson lesson = lesson_named("03-flat-gaussian.json");
    ASSERT_EQ(lesson.steps.size(), 5u);
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
        const Scene s = step_scene(lesson, k);
        EXPECT_FALSE(s.light_model.local_viewer) << "step " << k + 1 << ": the viewer is at infinity";
        EXPECT_EQ(s.shading.lighting, LightingForm::fixed_function) << "step " << k + 1;
        ASSERT_FALSE(s.lights.empty());
        EXPECT_EQ(s.lights[0].position.w, 1.0f) << "step " << k + 1 << ": the light is positional";
    }
    // Step 4: V is +z at the flat point, the third condition's constant V.
    Result<StepRender> r = render_step(lesson, 3);
    ASSERT_TRUE(r.ok()) << r.error().message();
    for (const char* c : {"V.x@flat", "V.y@flat", "V.z@flat"}) {
        Result<double> v = placeholder_value(lesson, 3, lesson.steps[3].show, c, r->scene, r->traced.recording);
        ASSERT_TRUE(v.ok()) << v.error().message();
        EXPECT_DOUBLE_EQ(*v, c[2] == 'z' ? 1.0 : 0.0) << c;
    }
    for (const Language lang : {Language::pt, Language::en}) {
        const bool pt = lang == Language::pt;
        for (const Said& s : everything_said(lesson, lang)) {
            for (const char* wrong : {"observador próximo", "nearby viewer", "near viewer", "condições do flat falharem",
                                      "see the three flat-shading conditions fail", "as condições do flat não valem", "the flat conditions do not hold"})
                EXPECT_FALSE(has(s.text, wrong)) << s.where << ": \"" << wrong << "\"";
        }
        for (std::size_t k : {0u, 4u}) {
            const std::string& t = lesson.steps[k].text.in(lang);
            EXPECT_TRUE(has(t, pt ? "observador no infinito" : "infinite viewer")) << "step " << k + 1 << ": " << t;
            EXPECT_TRUE(has(t, pt ? "terceira" : "third")) << "step " << k + 1 << ": " << t;
        }
        EXPECT_TRUE(has(lesson.steps[3].text.in(lang), pt ? "a terceira condição vale" : "the third condition holds"));
    }
}

// 04/7 said the extra rows and columns give the drawn points neighbours on both sides; with the
// deck's forward difference that is false, and 17/5 shows the last ones drawn without a normal.
TEST(LessonFacts, Lesson04AndLesson17AgreeOnTheExtraRowsAndColumns) {
    const Lesson normals = lesson_named("04-vertex-normals.json");
    const LessonStep& last = normals.steps.back();
    EXPECT_FALSE(has(last.text.pt, "para que os pontos desenhados tenham vizinhos dos dois lados"));
    EXPECT_FALSE(has(last.text.en, "so that the points it draws have neighbours on both sides"));
    EXPECT_TRUE(has(last.text.pt, "diferença finita progressiva"));
    EXPECT_TRUE(has(last.text.en, "forward difference"));
    EXPECT_TRUE(has(last.text.pt, "sem normal calculada"));
    EXPECT_TRUE(has(last.text.en, "no computed normal"));
    // 17/5: a vertex of the last column drawn with the normal of the vertex before it.
    const Lesson deck = lesson_named("17-deck-programs.json");
    const std::size_t k = step_titled(deck, "A última coluna não tem normal");
    ASSERT_LT(k, deck.steps.size());
    Result<StepRender> r = render_step(deck, k);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const std::vector<WindowVertex> vs = r->traced.recording.polygon_vertices(0);
    ASSERT_GE(vs.size(), 2u);
    EXPECT_EQ(vs[1].N, vs[0].N) << "vertex 2 inherits the current normal";
}

// 12/7 said readShader returns null when the file is missing: `new InputStreamReader(null)`
// throws a NullPointerException first, which `catch (IOException ex)` does not catch.
TEST(LessonFacts, Lesson12ReadShaderThrowsOnAMissingFile) {
    const Lesson lesson = lesson_named("12-glsl-per-fragment.json");
    const std::size_t k = step_titled(lesson, "Carregando os shaders: o que o código da aula não confere");
    ASSERT_LT(k, lesson.steps.size());
    for (const Language lang : {Language::pt, Language::en}) {
        const std::string& t = lesson.steps[k].text.in(lang);
        EXPECT_TRUE(has(t, "`new InputStreamReader(null)`")) << t;
        EXPECT_TRUE(has(t, "NullPointerException")) << t;
        EXPECT_TRUE(has(t, "`catch (IOException ex)`")) << t;
        EXPECT_FALSE(has(t, lang == Language::pt ? "devolve null quando o arquivo não existe" : "returns null when the file does not exist"));
    }
}

// 12/3 says "the lecture's figure, vertices on the left, fragments on the right": its compare side
// is now the lecture's right half, Phong with the deck's shader (a local viewer), next to the
// fixed-function Gouraud with the viewer at infinity; the text says which is which.
TEST(LessonFacts, Lesson12ComparesTheLecturesTwoHalves) {
    const Lesson lesson = lesson_named("12-glsl-per-fragment.json");
    const std::size_t k = step_titled(lesson, "A figura: vértices à esquerda");
    ASSERT_LT(k, lesson.steps.size());
    const Scene left = step_scene(lesson, k);
    EXPECT_EQ(left.shading.method, Method::gouraud);
    EXPECT_EQ(left.shading.lighting, LightingForm::fixed_function);
    EXPECT_FALSE(left.light_model.local_viewer);
    const std::optional<Scene> right = compare_scene(lesson, k);
    ASSERT_TRUE(right.has_value());
    EXPECT_EQ(right->shading.method, Method::phong);
    EXPECT_EQ(right->shading.lighting, LightingForm::deck_shader) << "the lecture's shader, not fixed-function Phong";
    for (const Language lang : {Language::pt, Language::en}) {
        const std::string& t = lesson.steps[k].text.in(lang);
        EXPECT_TRUE(has(t, lang == Language::pt ? "observador no infinito" : "infinite viewer")) << t;
        EXPECT_TRUE(has(t, lang == Language::pt ? "observador local" : "local viewer")) << t;
        EXPECT_TRUE(has(t, lang == Language::pt ? "shader da aula" : "deck's shader")) << t;
    }
}

// 17/8's summary said the light depends on the current matrix, against 17/7: glLightfv(GL_POSITION)
// always uses the modelview. The lesson's summary (now in its last step) says so, and 17/7's claim,
// the world position times the modelview, holds.
TEST(LessonFacts, Lesson17SummaryAgreesThatTheLightUsesTheModelview) {
    const Lesson lesson = lesson_named("17-deck-programs.json");
    for (const LessonStep& s : lesson.steps) {
        EXPECT_FALSE(has(s.text.pt, "a luz depende da matriz corrente")) << s.place;
        EXPECT_FALSE(has(s.text.en, "the light depends on the current matrix")) << s.place;
    }
    const LessonStep& last = lesson.steps.back();
    EXPECT_TRUE(has(last.text.pt, "Resumo da lição: "));
    EXPECT_TRUE(has(last.text.pt, "pela modelview, qualquer que seja a matriz corrente"));
    EXPECT_TRUE(has(last.text.en, "by the modelview, whatever the current matrix"));
    const std::size_t k = step_titled(lesson, "A luz e a matriz corrente");
    ASSERT_LT(k, lesson.steps.size());
    Result<StepRender> r = render_step(lesson, k);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_TRUE(check_claims(lesson, k, r->scene, r->traced.image).empty());
    ASSERT_EQ(lesson.steps[k].claims.size(), 2u) << "the world position, written in each language";
    EXPECT_EQ(lesson.steps[k].claims[0].text, "(1,0; 1,5; −0,5; 1,0)");
    EXPECT_EQ(lesson.steps[k].claims[1].text, "(1.0, 1.5, −0.5, 1.0)");
}

// Hints said "o peso de I4 é a distância de p até o ponto 5": the weight is that distance divided
// by the span (x5 − x4); 05/3's is divided by the edge's height (y1 − y2).
TEST(LessonFacts, HintsDivideTheDistanceByTheSpanOrTheHeight) {
    int hints = 0;
    for (const fs::path& f : lesson_files()) {
        const Lesson lesson = lesson_named(f.filename().string());
        for (const LessonStep& s : lesson.steps) {
            if (!s.exercise) continue;
            for (const LocalText& h : s.exercise->hints) {
                if (has(h.pt, "distância")) {
                    ++hints;
                    EXPECT_TRUE(has(h.pt, "dividida pela")) << f.filename() << s.place << ": " << h.pt;
                    EXPECT_TRUE(has(h.en, "divided by")) << f.filename() << s.place << ": " << h.en;
                    EXPECT_TRUE(has(h.pt, "x5 − x4") || has(h.pt, "y1 − y2")) << f.filename() << s.place << ": " << h.pt;
                }
            }
        }
    }
    EXPECT_GE(hints, 3) << "05/3, 06/2 and 07/3";
}

// 11/8 said a rotation or a uniform scale changes nothing. A uniform scale halves the normal under
// glScalef(2, 2, 2) (gl_NormalMatrix divides by the scale), which changes N·L and the colour under
// fixed function as 11/5 shows, unless GL_NORMALIZE is on.
TEST(LessonFacts, Lesson11AUniformScaleChangesTheNormalsLength) {
    const Lesson lesson = lesson_named("11-opengl-shading.json");
    const std::size_t k = step_titled(lesson, "Antes do glScalef: a normal da esfera");
    ASSERT_LT(k, lesson.steps.size());
    struct Seen {
        float length = 0, n_dot_l = 0;
        glm::vec4 I{0};
    };
    auto vertex1 = [&](float scale, bool normalize) {
        Scene s = step_scene(lesson, k);
        s.shading.method = Method::gouraud;
        s.shading.lighting = LightingForm::fixed_function;
        s.model.scale = glm::vec3(scale);
        s.normalize = normalize;
        Seen out;
        Result<Traced> t = render_traced(s, step_filter(lesson, k));
        EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message());
        if (!t.ok()) return out;
        const std::vector<WindowVertex> vs = t->recording.polygon_vertices(0);
        EXPECT_FALSE(vs.empty());
        if (vs.empty()) return out;
        out.length = glm::length(vs[0].N);
        out.I = vs[0].I;
        Illumination ill;
        EXPECT_TRUE(explain_vertex(t->recording, 0, 0, &ill));
        if (!ill.lights.empty()) out.n_dot_l = ill.lights[0].N_dot_L;
        return out;
    };
    const Seen plain = vertex1(1.0f, false), scaled = vertex1(2.0f, false), normalized = vertex1(2.0f, true);
    EXPECT_NEAR(plain.length, 1.0f, 1e-5f);
    EXPECT_NEAR(scaled.length, 0.5f, 1e-5f) << "a uniform scale by two halves the normal";
    EXPECT_NEAR(scaled.n_dot_l, plain.n_dot_l / 2.0f, 1e-5f);
    EXPECT_GT(plain.n_dot_l, 0.1f);
    EXPECT_GT(std::fabs(scaled.I.b - plain.I.b), 0.05f) << "and the colour changes";
    EXPECT_NEAR(normalized.length, 1.0f, 1e-5f);
    EXPECT_NEAR(normalized.n_dot_l, plain.n_dot_l, 1e-5f) << "GL_NORMALIZE restores it";
    const std::size_t why = step_titled(lesson, "Normais unitárias e gl_NormalMatrix");
    ASSERT_LT(why, lesson.steps.size());
    const LessonStep& s = lesson.steps[why];
    EXPECT_FALSE(has(s.text.pt, "escala uniforme não muda nada"));
    EXPECT_FALSE(has(s.text.en, "uniform scale changes nothing"));
    EXPECT_TRUE(has(s.text.pt, "divide a normal por dois"));
    EXPECT_TRUE(has(s.text.en, "halves the normal"));
}

// 02/1 said "por padrão o último": in OpenGL 2.1 the provoking vertex is fixed, not a default
// (glProvokingVertex came in 3.2, as 02/2 says).
TEST(LessonFacts, Lesson02ProvokingVertexIsFixedInOpenGL21) {
    const Lesson lesson = lesson_named("02-flat-shading.json");
    const LessonStep& s = lesson.steps.at(0);
    EXPECT_FALSE(has(s.text.pt, "por padrão"));
    EXPECT_FALSE(has(s.text.en, "by default"));
    EXPECT_TRUE(has(s.text.pt, "no OpenGL 2.1 é fixo"));
    EXPECT_TRUE(has(s.text.en, "OpenGL 2.1 fixes"));
    Result<StepRender> r = render_step(lesson, 0);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_TRUE(check_claims(lesson, 0, r->scene, r->traced.image).empty());
    ASSERT_FALSE(s.claims.empty());
    EXPECT_EQ(s.claims[0].quantity, ClaimQuantity::gl_version);
    EXPECT_EQ(s.claims[0].text, "OpenGL 2.1");
}

// The Portuguese slips: one word per idea, the language's own numbers, no project jargon; and in
// both languages the minus sign "−" in prose numbers.
TEST(LessonFacts, ThePortugueseUsesOneWordPerIdeaAndItsOwnNumbers) {
    static const std::regex ascii_minus("(^|[\\s(;,])-[0-9]");
    static const std::regex long_number("(^|[^0-9.,])[0-9]{4,}");  // 3200, 320000: no separator
    static const std::regex pt_decimal_point("[0-9]\\.[0-9]");
    static const std::regex pt_thousands_or_version("[0-9]{1,3}(\\.[0-9]{3})+(?![0-9])|OpenGL [0-9]\\.[0-9]");
    static const std::regex en_thousands_comma("[0-9],[0-9]{3}(?![0-9])");
    bool saw_leque = false, saw_thousands[2] = {false, false};
    for (const fs::path& f : lesson_files()) {
        const Lesson lesson = lesson_named(f.filename().string());
        for (const Language lang : {Language::pt, Language::en}) {
            const bool pt = lang == Language::pt;
            for (const Said& s : everything_said(lesson, lang)) {
                const std::string p = prose(s.text);
                const std::string at = f.filename().string() + s.where + (pt ? " (pt): " : " (en): ");
                EXPECT_FALSE(std::regex_search(p, ascii_minus)) << at << "write \"−\" for minus: " << p;
                EXPECT_FALSE(std::regex_search(p, long_number)) << at << "a thousands separator: " << p;
                if (pt) {
                    const std::string rest = std::regex_replace(p, pt_thousands_or_version, " ");
                    EXPECT_FALSE(std::regex_search(rest, pt_decimal_point)) << at << "a decimal point in Portuguese: " << p;
                    if (has(p, "320.000")) saw_thousands[0] = true;
                    for (const char* wrong : {"strips", "strip ", "fans", " fan ", " span", "oráculo", "núcleo", "textura do piso",
                                              "aproximação perspectiva", "≤ zero", "(shininess", "por padrão o último"})
                        EXPECT_FALSE(has(p, wrong)) << at << "\"" << wrong << "\"";
                    if (has(p, "leque")) saw_leque = true;
                } else {
                    if (std::regex_search(p, en_thousands_comma)) saw_thousands[1] = true;
                    for (const char* wrong : {"oracle", "the core", "the OpenGL reference", "≤ zero", "(shininess"})
                        EXPECT_FALSE(has(p, wrong)) << at << "\"" << wrong << "\"";
                }
                // No code identifier shown to a student (placeholders such as {x_begin} are numbers).
                for (const char* id : {"x_begin", "x_end", "x_last"}) EXPECT_FALSE(has(p, id)) << at << id;
            }
        }
    }
    EXPECT_TRUE(saw_leque) << "lesson 14's word for a fan";
    EXPECT_TRUE(saw_thousands[0] && saw_thousands[1]) << "320.000 / 320,000";
    // The triangle fans and strips of lessons 02 and 11 use lesson 14's "leque".
    for (const char* file : {"02-flat-shading.json", "11-opengl-shading.json"}) {
        const Lesson lesson = lesson_named(file);
        bool said = false;
        for (const LessonStep& s : lesson.steps) said = said || has(s.text.pt, "tiras e leques");
        EXPECT_TRUE(said) << file;
    }
    // 01/1: N·L ≤ 0, not "≤ zero".
    EXPECT_TRUE(has(lesson_named("01-illumination.json").steps.at(0).text.pt, "`N·L ≤ 0`"));
}

// The thousands separators are claims' texts: 320.000 (pt) and 320,000 (en) triangles both hold.
TEST(LessonFacts, TheSeparatedTriangleCountsAreClaimsThatHold) {
    for (const auto& [file, step] : {std::pair<const char*, std::size_t>{"03-flat-gaussian.json", 4}, {"10-gaussian-resolution.json", 1}}) {
        const Lesson lesson = lesson_named(file);
        ASSERT_GT(lesson.steps.size(), step);
        const LessonStep& s = lesson.steps[step];
        EXPECT_TRUE(has(s.text.pt, "(320.000 triângulos)")) << file;
        EXPECT_TRUE(has(s.text.en, "(320,000 triangles)")) << file;
        int counted = 0;
        for (const Claim& c : s.claims)
            if (c.quantity == ClaimQuantity::triangles && (c.text == "320.000" || c.text == "320,000")) ++counted;
        EXPECT_EQ(counted, 2) << file;
        Result<StepRender> r = render_step(lesson, step);
        ASSERT_TRUE(r.ok()) << r.error().message();
        for (const InputError& e : check_claims(lesson, step, r->scene, r->traced.image)) ADD_FAILURE() << e.message();
    }
}

// The untaught parts: where ka, kd, ks, ns, Ia and Il are set in OpenGL, and where the 0,2 defaults
// behind ka·Ia = 0,040 come from (lesson 01); ftransform() and GLSL's portability (lesson 12);
// double buffering against display()'s glFlush (lesson 17).
TEST(LessonFacts, Lesson01TeachesWhereTheModelsParametersAndKaIaComeFrom) {
    const Lesson lesson = lesson_named("01-illumination.json");
    const std::size_t k = step_titled(lesson, "Os parâmetros do modelo no OpenGL");
    ASSERT_LT(k, lesson.steps.size());
    for (const Language lang : {Language::pt, Language::en}) {
        const std::string& t = lesson.steps[k].text.in(lang);
        for (const char* call : {"glMaterialfv(GL_FRONT, GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "glMaterialf(GL_FRONT, GL_SHININESS",
                                 "glLightfv(GL_LIGHT0, GL_DIFFUSE", "glLightModelfv(GL_LIGHT_MODEL_AMBIENT", "{ka}", "{Ia}", "{kaIa@1}"})
            EXPECT_TRUE(has(t, call)) << call << " in " << t;
    }
    // This scene and the deck's program set neither the material's ambient nor the light model's:
    // OpenGL's initial 0.2 each, so ka·Ia = 0.04; the deck's light ambient is black.
    const Lesson deck = lesson_named("17-deck-programs.json");
    const Scene scenes[] = {step_scene(lesson, k), step_scene(deck, step_titled(deck, "A luz e a matriz corrente"))};
    for (const Scene& s : scenes) {
        EXPECT_EQ(s.material.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f)) << s.name;
        EXPECT_EQ(s.light_model.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f)) << s.name;
        ASSERT_FALSE(s.lights.empty());
        EXPECT_EQ(s.lights[0].ambient, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)) << s.name;
    }
    Result<StepRender> r = render_step(lesson, k);
    ASSERT_TRUE(r.ok()) << r.error().message();
    Result<double> kaIa = placeholder_value(lesson, k, lesson.steps[k].show, "kaIa.r@1", r->scene, r->traced.recording);
    ASSERT_TRUE(kaIa.ok()) << kaIa.error().message();
    EXPECT_NEAR(*kaIa, 0.2 * 0.2, 1e-6);
}

TEST(LessonFacts, Lesson12TeachesFtransformAndPortability) {
    const Lesson lesson = lesson_named("12-glsl-per-fragment.json");
    const LessonStep& vertex = lesson.steps.at(step_titled(lesson, "O vertex shader"));
    const LessonStep& glsl = lesson.steps.at(step_titled(lesson, "GLSL: a linguagem e o shader verde"));
    for (const Language lang : {Language::pt, Language::en}) {
        const bool pt = lang == Language::pt;
        const std::string& v = vertex.text.in(lang);
        EXPECT_TRUE(has(v, "//ou = ftransform();")) << v;
        EXPECT_TRUE(has(v, "gl_ModelViewProjectionMatrix * gl_Vertex")) << v;
        EXPECT_TRUE(has(v, pt ? "invariante" : "invariant")) << v;
        const std::string& g = glsl.text.in(lang);
        for (const char* os : {"Linux", "Mac OS", "Windows", "driver"}) EXPECT_TRUE(has(g, os)) << os << " in " << g;
    }
}

TEST(LessonFacts, Lesson17TeachesDoubleBufferingAgainstGlFlush) {
    const Lesson lesson = lesson_named("17-deck-programs.json");
    const LessonStep& last = lesson.steps.back();
    for (const Language lang : {Language::pt, Language::en}) {
        const std::string& t = last.text.in(lang);
        EXPECT_TRUE(has(t, "`caps.setDoubleBuffered(true)`")) << t;
        EXPECT_TRUE(has(t, "`gl.glFlush()`")) << t;
        EXPECT_TRUE(has(t, lang == Language::pt ? "troca de buffers" : "buffer swap")) << t;
    }
}

// A lesson's last step says it is the end and which key opens the next lesson (the window's keys,
// ui/src/keys.cpp: L the next lesson, K the previous one); the last lesson says it is the last.
TEST(LessonFacts, EveryLastStepSaysItIsTheEndAndWhichKeyOpensTheNext) {
    // The keys as the window binds them, read from its source when the source tree is at hand.
    std::string next_key = "L", previous_key = "K";
    std::ifstream keys(kLessons.parent_path() / "ui" / "src" / "keys.cpp");
    if (keys) {
        std::stringstream all;
        all << keys.rdbuf();
        std::smatch m;
        const std::string src = all.str();
        ASSERT_TRUE(std::regex_search(src, m, std::regex("Key::next_lesson, \"([^\"]+)\"")));
        next_key = m[1];
        ASSERT_TRUE(std::regex_search(src, m, std::regex("Key::previous_lesson, \"([^\"]+)\"")));
        previous_key = m[1];
    }
    const std::vector<fs::path> files = lesson_files();
    ASSERT_EQ(files.size(), 17u);
    for (std::size_t i = 0; i < files.size(); ++i) {
        const Lesson lesson = lesson_named(files[i].filename().string());
        ASSERT_FALSE(lesson.steps.empty());
        for (std::size_t k = 0; k + 1 < lesson.steps.size(); ++k)
            EXPECT_FALSE(has(lesson.steps[k].text.pt, "Fim da lição")) << files[i].filename() << lesson.steps[k].place;
        const LocalText& t = lesson.steps.back().text;
        EXPECT_TRUE(has(t.pt, "Fim da lição")) << files[i].filename();
        EXPECT_TRUE(has(t.en, "End of the lesson")) << files[i].filename();
        if (i + 1 < files.size()) {
            const Lesson next = lesson_named(files[i + 1].filename().string());
            EXPECT_TRUE(has(t.pt, "a tecla " + next_key + " abre a próxima, «" + next.title.pt + "»")) << files[i].filename() << ": " << t.pt;
            EXPECT_TRUE(has(t.en, "the " + next_key + " key opens the next one, “" + next.title.en + "”")) << files[i].filename() << ": " << t.en;
        } else {
            EXPECT_TRUE(has(t.pt, "esta é a última")) << t.pt;
            EXPECT_TRUE(has(t.en, "this is the last one")) << t.en;
            EXPECT_FALSE(has(t.pt, "abre a próxima"));
        }
        if (i > 0) {
            EXPECT_TRUE(has(t.pt, previous_key + " volta à anterior")) << files[i].filename();
            EXPECT_TRUE(has(t.en, previous_key + " goes back to the previous one")) << files[i].filename();
        }
    }
}

}  // namespace
}  // namespace shadestep
