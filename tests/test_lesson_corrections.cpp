// Issue 15, item 1: the lessons' corrections, each checked where a number or a rule is involved.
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
#include "shadestep/lesson.hpp"
#include "shadestep/render.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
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

TEST(LessonCorrections, EverySumALessonShowsAddsUpOnThePage) {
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

TEST(LessonCorrections, TheAmbientTermIsInTheSumsOf01And09) {
    // 01/5 and 09/4 used to leave ka·Ia out: 0,434 + 0,225 = 0,659 against a colour of 0,700.
    for (const auto& [file, step] : {std::pair<const char*, std::size_t>{"01-illumination.json", 4}, {"09-phong.json", 3}}) {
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

TEST(LessonCorrections, CodeSpansMayHoldLiteralsProseMayNot) {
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

TEST(LessonCorrections, GlVersionClaimsHoldAndFalseOnesAreReported) {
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

TEST(LessonCorrections, Lesson10ComparesOnePixelAndLabelsEachPanelsViewer) {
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

TEST(LessonCorrections, Lesson04ShowsAnInteriorVertexAndTheBorderApart) {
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

TEST(LessonCorrections, Lesson03PositionalLightPixelIsNotSaturated) {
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
TEST(LessonCorrections, Lesson08GouraudSlopeJumpsAtEdgesWhileIntensityIsContinuous) {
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
TEST(LessonCorrections, Lesson11ShowsTheNormalMatrixOnAScaledSphereBothWays) {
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

TEST(LessonCorrections, TheWordingCorrectionsAreInPlace) {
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
    // The lecture is "a aula" in Portuguese; the pt terms of issue 15.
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

}  // namespace
}  // namespace shadestep
