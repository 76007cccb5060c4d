// The page's text outside the canvas (ui/page_mirror.hpp): the step's title, text and progress,
// the inspector's key values at the step's pixel in the deck's names; the address's place read
// (every bad value named, the nearest valid place) and written.
#include "shadestep/ui/page_mirror.hpp"

#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/stepping.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace shadestep::ui {
namespace {

using testing::contains;
namespace fs = std::filesystem;

fs::path lessons() { return fs::path(SHADESTEP_LESSONS); }

struct Opened {
    Session session;
    LessonPlayer player;
    ViewState view;
};

void open(Opened* o, const std::string& name, std::size_t step, Language lang) {
    o->view.lang = lang;
    o->player.set_catalog(list_lessons(lessons()));
    ASSERT_TRUE(o->player.open(lessons() / name, step, o->session, &o->view).ok());
    o->session.wait_idle();
    o->player.update(o->session, &o->view);
    ASSERT_TRUE(o->player.texts().ready);
}

TEST(PageMirror, TheStepsTitleTextAndProgressInBothLanguages) {
    for (Language lang : {Language::pt, Language::en}) {
        Opened o;
        open(&o, "06-gouraud-scanline.json", 2, lang);
        const PageMirror m = page_mirror(o.player, o.session, o.view);
        EXPECT_EQ(m.lang, lang == Language::pt ? "pt-BR" : "en");
        EXPECT_EQ(m.title, o.player.lesson()->title.in(lang) + ": " + o.player.texts().title);
        EXPECT_EQ(m.title, lang == Language::pt ? "Gouraud: ao longo da scanline: Canal por canal" : "Gouraud: along the scanline: Channel by channel");
        EXPECT_EQ(m.text, o.player.texts().text);
        EXPECT_FALSE(contains(m.text, "{")) << m.text;
        const std::size_t n = o.player.step_count();
        EXPECT_EQ(m.progress, (lang == Language::pt ? "Lição 6 de 17 (06-gouraud-scanline.json), passo 3 de " : "Lesson 6 of 17 (06-gouraud-scanline.json), step 3 of ") +
                                  std::to_string(n));
        EXPECT_EQ(m.copy_link_label, lang == Language::pt ? "Copiar link" : "Copy link");
    }
}

// Gouraud: I4, I5, w4, Ip and the 8-bit value, the core's numbers as the inspector prints them.
TEST(PageMirror, GouraudPixelsValuesAreTheRecordings) {
    Opened o;
    open(&o, "06-gouraud-scanline.json", 0, Language::pt);
    const Recording& rec = o.session.view().traced->recording;
    const std::size_t step = rec.step_of(StepKind::pixel, 3);
    const PixelTrace px = explain_pixel(rec, context_of(rec, step).pixel.value());
    const ScanlineTrace sl = rec.scanline(px.scanline);
    const std::string line = pixel_line(rec, step, Language::pt, nullptr);
    const auto rgb = [](const glm::vec4& c) { return localized("(" + num(c.r) + ", " + num(c.g) + ", " + num(c.b) + ")", Language::pt); };
    EXPECT_TRUE(contains(line, "Pixel p (" + std::to_string(px.sample.x) + ", " + std::to_string(px.sample.y) + ")")) << line;
    EXPECT_TRUE(contains(line, "I4 = " + rgb(sl.p4.I))) << line;
    EXPECT_TRUE(contains(line, "I5 = " + rgb(sl.p5.I))) << line;
    EXPECT_TRUE(contains(line, "w4 = " + localized(num(px.sample.w4), Language::pt))) << line;
    EXPECT_TRUE(contains(line, "Ip = " + rgb(px.sample.I))) << line;
    EXPECT_TRUE(contains(line, "rgba8 = (" + std::to_string(px.sample.rgba.r) + "; ")) << line;
    EXPECT_TRUE(contains(rgb(px.sample.I), ",")) << "decimal comma in pt";
    EXPECT_EQ(line.find('\n'), std::string::npos);
    // A polygon step has no pixel: said so.
    EXPECT_EQ(pixel_line(rec, 0, Language::en, nullptr), "Recording event 1 of " + std::to_string(rec.step_count()) + " (polygon): no pixel");
}

TEST(PageMirror, PhongPixelHasNormalsAndNDotL) {
    Opened o;
    open(&o, "09-phong.json", 0, Language::en);
    const Recording& rec = o.session.view().traced->recording;
    ASSERT_EQ(rec.method, Method::phong);
    const std::size_t step = rec.step_of(StepKind::pixel, 0);
    const PixelTrace px = explain_pixel(rec, context_of(rec, step).pixel.value());
    const std::string line = pixel_line(rec, step, Language::en, nullptr);
    for (const char* name : {"N4 = (", "N5 = (", "w4 = ", "Np = (", "Ip = ("}) EXPECT_TRUE(contains(line, name)) << line;
    EXPECT_TRUE(contains(line, "Np = " + vec(px.Np))) << line;
    ASSERT_TRUE(px.lit_here);
    EXPECT_TRUE(contains(line, "N.L = " + num(px.lighting.lights[0].N_dot_L))) << line;
}

TEST(PagePlace, AGoodAddressIsThatPlace) {
    const std::vector<LessonEntry> catalog = list_lessons(lessons());
    const PagePlace p = read_place({{"lesson", "06"}, {"step", "3"}, {"lang", "pt"}, {"tab", "compare"}, {"pixel", "8,4"}}, catalog,
                                   lessons() / "01-illumination.json", Language::en);
    EXPECT_EQ(p.lesson.filename(), "06-gouraud-scanline.json");
    EXPECT_EQ(p.step, 2u);
    EXPECT_TRUE(p.named);
    EXPECT_EQ(p.lang, Language::pt);
    EXPECT_EQ(p.tab, Tab::compare);
    ASSERT_TRUE(p.pixel);
    EXPECT_EQ((*p.pixel)[0], 8);
    EXPECT_EQ((*p.pixel)[1], 4);
    EXPECT_EQ(p.message, "");
    // The whole file name and the stem name it too; no address: the current lesson.
    EXPECT_EQ(read_place({{"lesson", "09-phong"}}, catalog, {}, Language::en).lesson.filename(), "09-phong.json");
    EXPECT_EQ(read_place({{"lesson", "09-phong.json"}}, catalog, {}, Language::en).lesson.filename(), "09-phong.json");
    const PagePlace none = read_place({}, catalog, lessons() / "04-vertex-normals.json", Language::en);
    EXPECT_EQ(none.lesson.filename(), "04-vertex-normals.json");
    EXPECT_FALSE(none.named);
}

TEST(PagePlace, BadValuesGiveTheNearestPlaceAndOneLine) {
    const std::vector<LessonEntry> catalog = list_lessons(lessons());
    const fs::path current = lessons() / "02-flat-shading.json";
    const PagePlace p = read_place({{"lesson", "<img src=x onerror=alert(1)>"}, {"step", "99"}, {"lang", "xx"}, {"tab", "<script>"}, {"pixel", "a,b"}},
                                   catalog, current, Language::en);
    EXPECT_EQ(p.lesson, current);
    const std::size_t n = catalog[1].steps;
    EXPECT_EQ(p.step, n - 1);
    EXPECT_FALSE(p.lang);
    EXPECT_EQ(p.tab, Tab::step);
    EXPECT_FALSE(p.pixel);
    EXPECT_EQ(p.message, "address: unknown language \"xx\" (pt or en); address: no lesson \"<img src=x onerror=alert(1)>\"; opened lesson 02; "
                         "address: step \"99\" is not 1 to " + std::to_string(n) + "; opened step " + std::to_string(n) +
                         "; address: unknown tab \"<script>\" (step, compare, mach or maps); opened the Step tab; address: pixel \"a,b\" is not x,y (two integers)");
    // In the address's language; a step below 1 is the first; a line break never reaches the message.
    const PagePlace q = read_place({{"lang", "pt"}, {"lesson", "06"}, {"step", "0"}, {"pixel", "1\n,2"}}, catalog, current, Language::en);
    EXPECT_EQ(q.step, 0u);
    EXPECT_EQ(q.message, "endereço: passo \"0\" fora de 1 a " + std::to_string(catalog[5].steps) +
                             "; aberto o passo 1; endereço: pixel \"1 ,2\" não é x,y (dois inteiros)");
}

TEST(PagePlace, TheAddressFollowsTheViewAndAPixelIsSelectedAsAClick) {
    Opened o;
    open(&o, "06-gouraud-scanline.json", 2, Language::pt);
    o.view.tab = Tab::compare;
    ASSERT_TRUE(o.player.focus_step());
    ASSERT_EQ(o.view.step, *o.player.focus_step());
    EXPECT_EQ(place_query(o.player, o.session, o.view), "lesson=06&step=3&lang=pt&tab=compare");
    o.view.tab = Tab::maps;  // the Maps tab has its address too, and reads back
    EXPECT_EQ(place_query(o.player, o.session, o.view), "lesson=06&step=3&lang=pt&tab=maps");
    EXPECT_EQ(read_place({{"tab", "maps"}}, list_lessons(lessons()), {}, Language::pt).tab, Tab::maps);
    o.view.tab = Tab::compare;
    const Traced& t = *o.session.view().traced;
    const Recording& rec = t.recording;
    const std::size_t other = rec.step_of(StepKind::pixel, 1);
    const PixelRecord& px = rec.pixels[context_of(rec, other).pixel.value()];
    const int x = px.x, y = rec.scanline_row(px.scanline);
    EXPECT_EQ(select_pixel(x, y, t, &o.view), "");
    EXPECT_EQ(o.view.step, step_for_pixel(rec, x, y).value());
    ASSERT_TRUE(o.view.stage.picked);
    EXPECT_EQ(place_query(o.player, o.session, o.view),
              "lesson=06&step=3&lang=pt&tab=compare&pixel=" + std::to_string(x) + "," + std::to_string(y));
    // Outside the image: its nearest pixel, said so.
    EXPECT_EQ(select_pixel(-5, 100000, t, &o.view),
              "endereço: pixel (-5, 100000) fora da imagem de " + std::to_string(t.image.width) + "x" + std::to_string(t.image.height) +
                  "; selecionado (0, " + std::to_string(t.image.height - 1) + ")");
    EXPECT_EQ(o.view.stage.picked->x, 0);
    EXPECT_EQ(o.view.stage.picked->y, t.image.height - 1);
}

}  // namespace
}  // namespace shadestep::ui
