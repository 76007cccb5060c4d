// The UI's own labels in pt-BR and English (ui/src/strings.cpp): the table itself (every id in
// both languages, the same placeholders and stable ImGui IDs, glyphs in the fonts), and every
// tab rendered headless in each language with its text read back from the draw lists: the
// chosen language's labels on screen and not the other's; E switches them without losing the
// windows (same ImGui IDs, same scroll position).
#include "shadestep/ui/strings.hpp"
#include "shadestep/ui/theme.hpp"
#include "shadestep/ui/workspace.hpp"
#include "headless_suite.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace shadestep::ui {
namespace {

// The printf conversions of a text, in order ("%d", "%.1f", "%zu"; "%%" is not one).
std::vector<std::string> conversions(const char* s) {
    std::vector<std::string> out;
    for (const char* p = s; *p != 0; ++p) {
        if (*p != '%') continue;
        if (p[1] == '%') {
            ++p;
            continue;
        }
        std::string c = "%";
        while (*++p != 0 && std::strchr("diouxXeEfFgGaAcspn", *p) == nullptr) c += *p;
        if (*p == 0) break;
        c += *p;
        out.push_back(c);
    }
    return out;
}

std::size_t placeholders(const std::string& s) {
    std::size_t n = 0;
    for (std::size_t at = s.find("{}"); at != std::string::npos; at = s.find("{}", at + 2)) ++n;
    return n;
}

std::string id_suffix(const std::string& s) {
    const std::size_t at = s.find("###");
    return at == std::string::npos ? std::string() : s.substr(at);
}

// A combo's items ("a\0b\0c\0"): every item up to the empty one.
std::vector<std::string> items(const char* s) {
    std::vector<std::string> out;
    for (const char* p = s; *p != 0; p += std::strlen(p) + 1) out.emplace_back(p);
    return out;
}
bool is_items(Text id) {
    return id == Text::unit_items || id == Text::method_items || id == Text::model_items || id == Text::flat_at_items ||
           id == Text::mach_channel_items;
}

TEST(UiStrings, EveryIdHasBothLanguagesWithTheSamePlaceholdersAndIds) {
    const auto table = text_table();
    ASSERT_EQ(table.size(), std::size_t(Text::count));
    std::size_t differ = 0;
    std::set<std::string> ids;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const TextEntry& e = table[i];
        SCOPED_TRACE("entry " + std::to_string(i) + ": " + e.en);
        EXPECT_EQ(e.id, Text(i)) << "the table is in enum order";
        ASSERT_NE(e.pt, nullptr);
        ASSERT_NE(e.en, nullptr);
        const std::string pt = e.pt, en = e.en;
        EXPECT_FALSE(pt.empty());
        EXPECT_FALSE(en.empty());
        EXPECT_STREQ(tr(Language::pt, e.id), e.pt);
        EXPECT_STREQ(tr(Language::en, e.id), e.en);
        // What is shown (before "###") is not empty either.
        EXPECT_NE(pt.find_first_not_of(' '), pt.find("###")) << pt;
        EXPECT_EQ(id_suffix(pt), id_suffix(en)) << "an ImGui ID must not change with the language";
        if (!id_suffix(en).empty()) {
            // Play / Pause and Presentation / Desk mode are one button each.
            const bool shared = id_suffix(en) == "###play" || id_suffix(en) == "###presentation";
            EXPECT_TRUE(ids.insert(id_suffix(en)).second || shared) << "two labels share " << id_suffix(en);
        }
        EXPECT_EQ(conversions(e.pt), conversions(e.en));
        EXPECT_EQ(placeholders(pt), placeholders(en));
        if (is_items(e.id)) {
            const std::vector<std::string> a = items(e.pt), b = items(e.en);
            EXPECT_EQ(a.size(), b.size()) << "a combo has the same items in both languages";
            for (const std::string& s : a) EXPECT_FALSE(s.empty());
        }
        differ += pt != en ? 1 : 0;
    }
    EXPECT_GT(differ, table.size() * 3 / 4) << "most labels read differently in Portuguese";
    // The deck's names for the methods; its symbols untouched.
    EXPECT_STREQ(method_label(Method::flat, Language::pt), "constante (flat)");
    EXPECT_STREQ(method_label(Method::gouraud, Language::pt), "Gouraud");
    EXPECT_STREQ(method_label(Method::flat, Language::en), "flat");
    EXPECT_EQ(subst("Ponto {} na aresta {}-{}", {"4", "1", "2"}), "Ponto 4 na aresta 1-2");
    EXPECT_EQ(subst("{} e {}", {"a"}), "a e {}");
    EXPECT_EQ(format("%d de %zu", 3, std::size_t(7)), "3 de 7");
}

// The lesson's steps ("Passo 3 de 5") and the recording's ("traço: evento 17 de 65") have words of
// their own: every text that counts or moves through the recording says "evento" / "event",
// never the lesson's "passo" / "step".
TEST(UiStrings, TheRecordingsStepsAreEventsTheLessonsAreSteps) {
    const auto lower = [](std::string s) {
        for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
        return s;
    };
    for (const Language lang : {Language::pt, Language::en}) {
        const bool pt = lang == Language::pt;
        const std::string lesson_word = pt ? "passo" : "step", recording_word = pt ? "evento" : "event";
        EXPECT_EQ(lower(tr(lang, Text::lesson_step_counter)).rfind(lesson_word, 0), 0u) << tr(lang, Text::lesson_step_counter);
        for (const Text t : {Text::timeline_format, Text::inspector_step, Text::button_previous_pixel, Text::button_next_pixel,
                             Text::tip_previous_pixel, Text::tip_next_pixel, Text::tip_first_step, Text::tip_last_step, Text::key_pixel,
                             Text::key_first_last, Text::key_mouse, Text::timeline_recording, Text::timeline_empty, Text::recording_pending,
                             Text::pick_outside_polygons, Text::mirror_pixel, Text::mirror_no_pixel}) {
            const std::string text = lower(tr(lang, t));
            EXPECT_EQ(text.find(lesson_word), std::string::npos) << text;
            EXPECT_NE(text.find(recording_word), std::string::npos) << text;
        }
        // The lesson's own texts keep their word; "off the lesson step" names the recording's event.
        const std::string left = lower(tr(lang, Text::lesson_left_step));
        EXPECT_NE(left.find(lesson_word), std::string::npos) << left;
        EXPECT_NE(left.find(recording_word), std::string::npos) << left;
    }
}

TEST(UiStrings, WrappedTextBreaksOnlyAtSpacesSoNumbersStayWhole) {
    // One unit per character: a 12-unit panel.
    const auto measure = [](std::string_view t) { return float(t.size()); };
    const std::string pt = "Verde: 0,420 · 0,433 + 0,580 · 0,578 = 0,517.\nAzul: 0,279.";
    std::vector<std::string> lines;
    for (const auto& [a, b] : wrap_at_spaces(pt, 12.0f, measure)) lines.push_back(pt.substr(a, b - a));
    // Every line fits (or is one word), no number is cut, and the words come back in order.
    std::string joined;
    for (const std::string& l : lines) {
        EXPECT_TRUE(l.size() <= 12 || l.find(' ') == std::string::npos) << l;
        EXPECT_NE(l.front(), ' ') << l;
        EXPECT_NE(l.back(), ' ') << l;
        joined += (joined.empty() ? "" : " ") + l;
    }
    for (const char* number : {"0,420", "0,433", "0,580", "0,578", "0,517.", "0,279."})
        EXPECT_NE(joined.find(number), std::string::npos) << number;
    EXPECT_EQ(joined, "Verde: 0,420 · 0,433 + 0,580 · 0,578 = 0,517. Azul: 0,279.");
    // The explicit line break is kept: "Azul" starts a line.
    EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("Azul", 0) == 0; }));
    // ImGui's own rule would have broken "0,433" after the comma at this width; ours never does.
    const std::string en = "x4 = 5.2674 x5 = 10.8420";
    for (const auto& [a, b] : wrap_at_spaces(en, 7.0f, measure)) {
        const std::string l = en.substr(a, b - a);
        EXPECT_TRUE(l == "x4 =" || l == "5.2674" || l == "x5 =" || l == "10.8420") << l;
    }
    // A word wider than the panel stays whole; empty text is one empty line.
    const auto long_word = wrap_at_spaces("a 0123456789abcdef b", 5.0f, measure);
    ASSERT_EQ(long_word.size(), 3u);
    EXPECT_EQ(long_word[1], (std::pair<std::size_t, std::size_t>(2, 18)));
    EXPECT_EQ(wrap_at_spaces("", 5.0f, measure).size(), 1u);
}

TEST(UiStrings, FormulasKeepTheirSymbolsAndNumbersInBothLanguages) {
    const Scene scene = testing::load("deck-triangle.json");
    const Traced t = testing::trace_scene(scene);
    const Recording& rec = t.recording;
    ASSERT_FALSE(rec.pixels.empty());
    const PixelTrace px = explain_pixel(rec, std::uint32_t(rec.pixels.size() / 2));
    auto joined = [](const Formula& f) {
        std::string s;
        for (const FormulaLine& l : f) s += l.text + "\n";
        return s;
    };
    const std::string pt = joined(pixel_formula(rec, px, Language::pt)) + joined(edge_point_formula(rec, px.scanline, 4, Language::pt)) +
                           joined(final_color_formula(px.sample.color, px.sample.rgba, Language::pt));
    const std::string en = joined(pixel_formula(rec, px, Language::en)) + joined(edge_point_formula(rec, px.scanline, 4, Language::en)) +
                           joined(final_color_formula(px.sample.color, px.sample.rgba, Language::en));
    for (const std::string& s : {pt, en}) {
        EXPECT_TRUE(testing::contains(s, "Ip = (x5 - xp)/(x5 - x4) I4 + (xp - x4)/(x5 - x4) I5")) << s;
        EXPECT_TRUE(testing::contains(s, num(px.sample.I.r))) << s;  // the numbers with a decimal point
    }
    EXPECT_TRUE(testing::contains(pt, "Ponto 4 na aresta")) << pt;
    EXPECT_TRUE(testing::contains(pt, "Cor: float exato")) << pt;
    EXPECT_FALSE(testing::contains(pt, "Point 4 on edge")) << pt;
    EXPECT_TRUE(testing::contains(en, "Point 4 on edge")) << en;
    EXPECT_FALSE(testing::contains(en, "Ponto 4")) << en;
    // The term table stays aligned in Portuguese (the names padded in characters, not bytes).
    const std::string lit = joined(lighting_formula(rec, explain_flat(rec, 0), Language::pt));
    EXPECT_TRUE(testing::contains(lit, "emissão                :  ")) << lit;
    EXPECT_TRUE(testing::contains(lit, "ka Ia (ambiente global):  ")) << lit;
}

class UiStringsHeadless : public testing::HeadlessSuite<1280, 800> {};

TEST_F(UiStringsHeadless, TheFontsHaveEveryCharacterOfTheTable) {
    ASSERT_EQ(ui_->set_fonts(FontOptions{}), "");
    fonts_changed();
    ImGui::SetCurrentContext(ui_->imgui());
    ImGuiIO& io = ImGui::GetIO();
    ASSERT_GE(io.Fonts->Fonts.Size, 2);
    std::size_t checked = 0;
    for (const TextEntry& e : text_table()) {
        for (const char* lang_text : {e.pt, e.en}) {
            for (const std::string& s : is_items(e.id) ? items(lang_text) : std::vector<std::string>{lang_text})
                checked += expect_glyphs(s, e.en);
        }
    }
    EXPECT_GT(checked, 100u);  // ç, ã, é, ó, í, ú, â, ê, à
}

// Labels drawn in one language and not the other, per tab (no spaces: the draw lists have none).
struct Expect {
    Tab tab;
    std::vector<std::string> pt, en;
};

TEST_F(UiStringsHeadless, EveryTabShowsTheChosenLanguageOnly) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    ASSERT_TRUE(session.view().traced);
    const Recording& rec = session.view().traced->recording;
    const std::vector<Expect> expect = {
        {Tab::step,
         {"Controlesdacena", "Rasterização", "Inspetor", "Reproduzir", "1Passo", "2Comparação", "3BandasdeMach", "Malhainteira",
          "Grade", "Anotações", "Passo", "método", "Observador", "Cor:floatexato", "Pontos4e5destascanline"},
         {"Scenecontrols", "Stage", "Inspector", "Play", "1Step", "2Compare", "3Machbands", "Wholemesh", "Grid", "Overlays",
          "method", "Viewer", "Colour:exactfloat", "Points4and5ofthisscanline"}},
        {Tab::compare,
         {"constante(flat)", "Passeomouse", "ReferênciaOpenGL", "indisponível"},
         {"flat", "Hoverapixel", "OpenGLreference", "notavailable"}},
        {Tab::mach,
         {"seguirascanlineatual", "Modeloeintervalo", "Bandassintéticas", "Primeiraderivada", "aolongodalinha", "rampa", "escada"},
         {"followthecurrentscanline", "Modelandrange", "Syntheticbands", "Firstderivative", "alongtherow", "ramp", "staircase"}},
    };
    for (const Language lang : {Language::pt, Language::en}) {
        for (const Expect& e : expect) {
            AppState state;
            state.view.lang = lang;
            state.view.tab = e.tab;
            state.view.step = step_forward(rec, rec.step_count() / 2, StepUnit::pixel);
            WorkspaceCache cache;
            frames(session, state, cache, 3);
            const std::string text = drawn_text();
            const std::vector<std::string>& want = lang == Language::pt ? e.pt : e.en;
            const std::vector<std::string>& not_want = lang == Language::pt ? e.en : e.pt;
            for (const std::string& w : want) EXPECT_TRUE(testing::contains(text, w)) << w << " in tab " << int(e.tab) << ":\n" << text;
            for (const std::string& w : not_want) {
                // Some English words are inside Portuguese ones ("flat" in "constante(flat)"): only the
                // ones that are not.
                bool inside = false;
                for (const std::string& o : want) inside |= testing::contains(o, w);
                if (!inside) {
                    EXPECT_FALSE(testing::contains(text, w)) << w << " in tab " << int(e.tab) << ":\n" << text;
                }
            }
        }
    }
    // The key table.
    for (const Language lang : {Language::pt, Language::en}) {
        AppState state;
        state.view.lang = lang;
        state.modes.show_help = true;
        WorkspaceCache cache;
        frames(session, state, cache, 2);
        const std::string text = drawn_text();
        EXPECT_EQ(testing::contains(text, "passoseguinte/anterior"), lang == Language::pt) << text;
        EXPECT_EQ(testing::contains(text, "next/previousstep"), lang == Language::en) << text;
        EXPECT_EQ(testing::contains(text, "idioma:português(pt-BR)/English"), lang == Language::pt) << text;
    }
}

TEST_F(UiStringsHeadless, TheLanguageKeySwitchesEverythingAndKeepsTheWindows) {
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-gaussian-40.json"));
    const Recording& rec = session.view().traced->recording;
    AppState state;
    ASSERT_EQ(state.view.lang, Language::pt);  // the default, as the lessons
    state.view.scale = 2.0f;                   // the inspector overflows: it can scroll
    WorkspaceCache cache;
    for (int i = 0; i < 1700; ++i) handle_key(Key::next_polygon, &state, &rec);
    frames(session, state, cache, 3);
    ImGui::SetCurrentContext(ui_->imgui());
    const ImGuiWindow* inspector = ImGui::FindWindowByName("###Inspector");
    const ImGuiWindow* controls = ImGui::FindWindowByName("###Scene controls");
    ASSERT_NE(inspector, nullptr);
    ASSERT_NE(controls, nullptr);
    for (int i = 0; i < 3; ++i) keys_.push_back(Key::scroll_down);
    frames(session, state, cache, 3);
    const float scrolled = state.view.inspector.scroll_y;
    EXPECT_GT(scrolled, 0.0f);
    EXPECT_TRUE(testing::contains(drawn_text(), "Inspetor"));

    keys_.push_back(Key::language);  // E
    frames(session, state, cache, 3);
    EXPECT_EQ(state.view.lang, Language::en);
    const std::string text = drawn_text();
    EXPECT_TRUE(testing::contains(text, "Inspector")) << text;
    EXPECT_TRUE(testing::contains(text, "Scenecontrols")) << text;
    EXPECT_FALSE(testing::contains(text, "Controlesdacena")) << text;
    ImGui::SetCurrentContext(ui_->imgui());
    EXPECT_EQ(ImGui::FindWindowByName("###Inspector"), inspector) << "the same window, not a new one";
    EXPECT_EQ(ImGui::FindWindowByName("###Scene controls"), controls);
    EXPECT_EQ(state.view.inspector.scroll_y, scrolled) << "the switch keeps the scroll position";

    keys_.push_back(Key::language);
    frames(session, state, cache, 3);
    EXPECT_EQ(state.view.lang, Language::pt);
    EXPECT_TRUE(testing::contains(drawn_text(), "Controlesdacena"));
    EXPECT_EQ(state.view.inspector.scroll_y, scrolled);
}

TEST_F(UiStringsHeadless, AnOpenHeaderStaysOpenAcrossTheSwitch) {
    // "Pontos 4 e 5 desta scanline###points_4_5": the header's open state is kept under its ID.
    Session session;
    ASSERT_TRUE(testing::open_scene(session, "deck-triangle.json"));
    const Recording& rec = session.view().traced->recording;
    AppState state;
    state.view.step = step_forward(rec, rec.step_count() / 2, StepUnit::pixel);
    WorkspaceCache cache;
    frames(session, state, cache, 2);
    EXPECT_FALSE(testing::contains(drawn_text(), "Ponto4naaresta")) << "folded by default";
    ImGui::SetCurrentContext(ui_->imgui());
    ImGuiWindow* inspector = ImGui::FindWindowByName("###Inspector");
    ASSERT_NE(inspector, nullptr);
    inspector->StateStorage.SetInt(inspector->GetID("###points_4_5"), 1);  // as a click on it
    frames(session, state, cache, 2);
    EXPECT_TRUE(testing::contains(drawn_text(), "Ponto4naaresta"));
    keys_.push_back(Key::language);
    frames(session, state, cache, 2);
    const std::string en = drawn_text();
    EXPECT_TRUE(testing::contains(en, "Point4onedge")) << en;
    EXPECT_FALSE(testing::contains(en, "Ponto4naaresta")) << en;
}

}  // namespace
}  // namespace shadestep::ui
