// Figure layout checked from the drawing, not by eye: every figure of every lesson step, in both
// languages and every size preset (slide, inset, column, handout and the default 16:9), drawn on
// the recording canvas (figure::record_figure) through a canvas that also notes each primitive's
// clip rectangle and group. Checked:
//  - every text lies inside the canvas and inside its clip (a clipped text is lost), and a text
//    drawn in a box (a callout, a label's plate, the caption box) lies inside that box;
//  - no two texts overlap, no box covers a text that is not its own, no two boxes overlap;
//  - no text or box covers a vertex, point 4, point 5 or pixel p (the "mark" groups).
#include "cli_runner.hpp"
#include "figure_file.hpp"
#include "figures/figures.hpp"
#include "png.hpp"

#include "shadestep/lesson.hpp"
#include "shadestep/scene_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace shadestep;
using fig::Point;
using fig::Rect;

namespace {

const std::string kLessons = SHADESTEP_LESSONS;

// What the recorder does not keep: per primitive, its clip (the intersection of the clips in
// force) and which group it was drawn in (each begin_group a new one).
struct Noted {
    std::optional<Rect> clip;
    int group = -1;  // -1: outside any group
    std::optional<fig::Stroke> stroke;  // a polyline's
};

Rect intersect(const Rect& a, const Rect& b) {
    const double x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y), x1 = std::min(a.right(), b.right()), y1 = std::min(a.bottom(), b.bottom());
    return Rect{x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

// Forwards everything to the recorder, one primitive for one of its items.
class NotingCanvas final : public fig::Canvas {
public:
    explicit NotingCanvas(fig::Canvas& inner) : in_(inner) {}
    std::vector<Noted> noted;
    void polyline(std::span<const Point> p, const fig::Stroke& s, bool closed) override {
        note();
        noted.back().stroke = s;
        in_.polyline(p, s, closed);
    }
    void fill_polygon(std::span<const Point> p, fig::Color c) override { note(), in_.fill_polygon(p, c); }
    void circle(Point c, double r, const fig::Color* f, const fig::Stroke* s) override { note(), in_.circle(c, r, f, s); }
    void text(Point at, std::string_view s, const fig::TextStyle& st) override { note(), in_.text(at, s, st); }
    double text_width(std::string_view s, const fig::Font& f) override { return in_.text_width(s, f); }
    double ascent(const fig::Font& f) override { return in_.ascent(f); }
    double descent(const fig::Font& f) override { return in_.descent(f); }
    void image(const Framebuffer& img, Rect d) override { note(), in_.image(img, d); }
    void push_clip(Rect r) override {
        clips_.push_back(clips_.empty() || !clips_.back() ? r : intersect(*clips_.back(), r));
        groups_.push_back(std::nullopt);
        in_.push_clip(r);
    }
    void pop_clip() override {
        if (!clips_.empty()) clips_.pop_back();
        if (!groups_.empty()) groups_.pop_back();
        in_.pop_clip();
    }
    void begin_group(std::string_view name) override {
        clips_.push_back(clips_.empty() ? std::nullopt : clips_.back());
        groups_.push_back(next_group_++);
        in_.begin_group(name);
    }
    void end_group() override { pop_clip(); }

private:
    void note() {
        Noted n;
        if (!clips_.empty()) n.clip = clips_.back();
        for (auto it = groups_.rbegin(); it != groups_.rend(); ++it)
            if (*it) {
                n.group = **it;
                break;
            }
        noted.push_back(n);
    }
    fig::Canvas& in_;
    std::vector<std::optional<Rect>> clips_;
    std::vector<std::optional<int>> groups_;  // nullopt: a clip
    int next_group_ = 0;
};

struct Drawn {
    figure::Item item;
    Noted noted;
};

// A box: a filled polygon of a group whose texts it holds (a callout, a plate, the caption).
struct Box {
    Rect r;
    int group;
    std::string name;
};

// Overlap of two rectangles by more than `tol` in both directions.
bool overlap(const Rect& a, const Rect& b, double tol) {
    return std::min(a.right(), b.right()) - std::max(a.x, b.x) > tol && std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y) > tol;
}
bool inside(const Rect& in, const Rect& out, double tol) {
    return in.x >= out.x - tol && in.y >= out.y - tol && in.right() <= out.right() + tol && in.bottom() <= out.bottom() + tol;
}
std::string str(const Rect& r) {
    char b[96];
    std::snprintf(b, sizeof b, "(%.0f, %.0f) %.0f x %.0f", r.x, r.y, r.w, r.h);
    return b;
}

}  // namespace

// Every fault of one figure's drawing, one line each.
std::vector<std::string> layout_faults(const std::vector<Drawn>& d, double width, double height) {
    constexpr double tol = 0.5;  // figure units (a PNG pixel at most)
    std::vector<std::string> out;
    const Rect canvas{0, 0, width, height};
    // The boxes: the first filled polygon of a group that holds a text.
    std::map<int, Box> boxes;
    std::map<int, bool> has_text;
    for (const Drawn& x : d)
        if (x.item.kind == figure::Item::Kind::text && x.noted.group >= 0) has_text[x.noted.group] = true;
    for (const Drawn& x : d)
        if (x.item.kind == figure::Item::Kind::polygon && x.noted.group >= 0 && has_text[x.noted.group] && !boxes.count(x.noted.group))
            boxes[x.noted.group] = Box{x.item.box, x.noted.group, x.item.group};
    std::vector<const Drawn*> texts, marks;
    for (const Drawn& x : d) {
        if (x.item.kind == figure::Item::Kind::text && !x.item.text.empty()) texts.push_back(&x);
        if (x.item.group == "mark" || x.item.group == "mark-p") marks.push_back(&x);
    }
    auto q = [](const Drawn* t) { return "\"" + t->item.text + "\""; };
    for (const Drawn* t : texts) {
        const Rect& b = t->item.box;
        if (!inside(b, canvas, tol)) out.push_back("text " + q(t) + " at " + str(b) + " leaves the canvas");
        else if (t->noted.clip && !inside(b, *t->noted.clip, tol))
            out.push_back("text " + q(t) + " at " + str(b) + " is clipped by " + str(*t->noted.clip));
        const auto own = boxes.find(t->noted.group);
        if (own != boxes.end() && !inside(b, own->second.r, tol))
            out.push_back("text " + q(t) + " at " + str(b) + " leaves its " + own->second.name + " box " + str(own->second.r));
    }
    for (std::size_t i = 0; i < texts.size(); ++i)
        for (std::size_t j = i + 1; j < texts.size(); ++j)
            if (overlap(texts[i]->item.box, texts[j]->item.box, tol))
                out.push_back("texts " + q(texts[i]) + " and " + q(texts[j]) + " overlap at " + str(texts[i]->item.box) + " / " +
                              str(texts[j]->item.box));
    for (const auto& [g, box] : boxes) {
        for (const Drawn* t : texts)
            if (t->noted.group != g && overlap(box.r, t->item.box, tol))
                out.push_back("the " + box.name + " box " + str(box.r) + " covers text " + q(t));
        for (const auto& [g2, other] : boxes)
            if (g2 > g && overlap(box.r, other.r, tol))
                out.push_back("the " + box.name + " box " + str(box.r) + " and the " + other.name + " box " + str(other.r) + " overlap");
        for (const Drawn* m : marks)
            if (overlap(box.r, m->item.box, tol)) out.push_back("the " + box.name + " box " + str(box.r) + " covers a mark at " + str(m->item.box));
    }
    for (const Drawn* t : texts)
        for (const Drawn* m : marks)
            if (overlap(t->item.box, m->item.box, tol)) out.push_back("text " + q(t) + " covers a mark at " + str(m->item.box));
    return out;
}

namespace {

std::vector<Drawn> draw_noted(FigureKind kind, const fig::FigureInput& in, const fig::FigureSize& size) {
    std::vector<Noted> noted;
    Result<std::vector<figure::Item>> items = figure::record_figure(size, [&](fig::Canvas& c) {
        NotingCanvas n(c);
        Result<bool> r = fig::draw_figure(n, kind, in, size);
        noted = std::move(n.noted);
        return r;
    });
    std::vector<Drawn> out;
    EXPECT_TRUE(items.ok()) << (items.ok() ? "" : items.error().message());
    if (!items.ok()) return out;
    EXPECT_EQ(items->size(), noted.size());
    for (std::size_t i = 0; i < std::min(items->size(), noted.size()); ++i) out.push_back(Drawn{(*items)[i], noted[i]});
    return out;
}

Drawn text_at(Rect r, int group, const std::string& name, const std::string& text) {
    Drawn d;
    d.item.kind = figure::Item::Kind::text, d.item.box = r, d.item.group = name, d.item.text = text;
    d.noted.group = group;
    return d;
}
Drawn polygon_at(Rect r, int group, const std::string& name) {
    Drawn d;
    d.item.kind = figure::Item::Kind::polygon, d.item.box = r, d.item.group = name;
    d.noted.group = group;
    return d;
}
bool says(const std::vector<std::string>& faults, const std::string& part) {
    return std::any_of(faults.begin(), faults.end(), [&](const std::string& f) { return f.find(part) != std::string::npos; });
}

}  // namespace

// The checker catches each fault (so the next test cannot pass by finding nothing).
TEST(FigureLayout, TheCheckCatchesEachFault) {
    std::vector<Drawn> d = {polygon_at({100, 100, 50, 30}, 0, "callout"), text_at({105, 105, 40, 20}, 0, "callout", "I4")};
    EXPECT_TRUE(layout_faults(d, 400, 300).empty());
    d.push_back(text_at({90, 290, 40, 20}, -1, "", "N2"));
    EXPECT_TRUE(says(layout_faults(d, 400, 300), "\"N2\" at (90, 290) 40 x 20 leaves the canvas"));
    d.back().item.box = {10, 10, 40, 20};
    d.back().noted.clip = Rect{20, 0, 100, 100};
    EXPECT_TRUE(says(layout_faults(d, 400, 300), "\"N2\" at (10, 10) 40 x 20 is clipped"));
    d.back().noted.clip.reset();
    d.push_back(text_at({130, 105, 40, 20}, 0, "callout", "I5"));
    EXPECT_TRUE(says(layout_faults(d, 400, 300), "\"I5\" at (130, 105) 40 x 20 leaves its callout box"));
    EXPECT_TRUE(says(layout_faults(d, 400, 300), "texts \"I4\" and \"I5\" overlap"));
    d.pop_back();
    d.push_back(text_at({90, 80, 40, 30}, -1, "", "title"));
    EXPECT_TRUE(says(layout_faults(d, 400, 300), "the callout box (100, 100) 50 x 30 covers text \"title\""));
    d.pop_back();
    Drawn mark;
    mark.item.kind = figure::Item::Kind::circle, mark.item.group = "mark", mark.item.box = {12, 12, 6, 6};
    d.push_back(mark);
    EXPECT_TRUE(says(layout_faults(d, 400, 300), "text \"N2\" covers a mark"));
    d.pop_back();
    d.push_back(polygon_at({140, 120, 50, 30}, 1, "label"));
    d.push_back(text_at({145, 125, 10, 10}, 1, "label", "p"));
    EXPECT_TRUE(says(layout_faults(d, 400, 300), "the callout box (100, 100) 50 x 30 and the label box"));
}

// The figure kinds and sizes whose layout is not clean yet, with the most faults each may have
// (over every lesson step and both languages). The count may only go down: a new fault in a clean
// pair, or more faults in one of these, fails; fewer prints the new ceiling to write here. What
// remains (the vectors figure's number column and the stage's caption at the small presets, sub-
// and superscripts against the line below, a few profile ticks under three-line titles) is the
// work left; a pair leaves this table when it reaches 0.
struct KnownFaults {
    FigureKind kind;
    const char* size;
    std::size_t most;
};
constexpr KnownFaults kKnownFaults[] = {
    {FigureKind::stage, "inset", 2080},   {FigureKind::stage, "slide", 50},     {FigureKind::vectors, "16:9", 4},
    {FigureKind::vectors, "column", 6},   {FigureKind::vectors, "handout", 8},  {FigureKind::vectors, "inset", 2489},
    {FigureKind::vectors, "slide", 721},  {FigureKind::profile, "inset", 16},   {FigureKind::profile, "slide", 8},
    {FigureKind::compare, "column", 2},   {FigureKind::compare, "inset", 6},    {FigureKind::compare, "slide", 2},
};

std::size_t known_ceiling(FigureKind kind, const std::string& size) {
    for (const KnownFaults& k : kKnownFaults)
        if (k.kind == kind && size == k.size) return k.most;
    return 0;
}

// Every figure of every lesson step, pt and en, every size preset and 16:9.
TEST(FigureLayout, EveryFigureOfEveryLessonInEverySizeAndLanguage) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kLessons))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<std::pair<std::string, fig::FigureSize>> sizes = {{"16:9", *fig::parse_figure_size("16:9")}};
    for (const fig::SizePreset& p : fig::kSizePresets) sizes.push_back({p.name, *fig::parse_figure_size(p.name)});
    std::size_t figures = 0, faults = 0;
    std::map<std::pair<FigureKind, std::string>, std::size_t> counted;
    std::map<std::pair<FigureKind, std::string>, std::string> first;  // the first fault of each pair, to say what it is
    for (const fs::path& file : files) {
        const Result<Lesson> lesson = load_lesson(file);
        ASSERT_TRUE(lesson.ok()) << file;
        for (std::size_t s = 0; s < lesson->steps.size(); ++s) {
            const Result<StepRender> r = render_step(*lesson, s);
            ASSERT_TRUE(r.ok()) << file << " step " << s + 1;
            for (FigureKind kind : fig::step_figures(lesson->steps[s]))
                for (Language lang : {Language::pt, Language::en})
                    for (const auto& [name, size] : sizes) {
                        fig::FigureInput in;
                        in.lesson = &*lesson;
                        in.step = s;
                        in.render = &*r;
                        in.lang = lang;
                        in.title = lesson->steps[s].title.in(lang);
                        ++figures;
                        for (const std::string& f : layout_faults(draw_noted(kind, in, size), size.width, size.height)) {
                            ++faults;
                            const std::string where = file.filename().string() + " step " + std::to_string(s + 1) + " " +
                                                      to_string(kind) + " " + (lang == Language::pt ? "pt " : "en ") + name + ": " + f;
                            if (known_ceiling(kind, name) == 0) ADD_FAILURE() << where;
                            if (counted[{kind, name}]++ == 0) first[{kind, name}] = where;
                        }
                    }
        }
    }
    EXPECT_GE(figures, 2u * 5u * 140u);
    for (const KnownFaults& k : kKnownFaults) {
        const std::size_t n = counted[{k.kind, k.size}];
        EXPECT_LE(n, k.most) << to_string(k.kind) << " at " << k.size << ": " << n << " faults, more than the " << k.most
                             << " known; the first: " << first[{k.kind, k.size}];
        if (n < k.most) std::printf("%s at %s: %zu faults, fewer than the %zu known: lower its ceiling\n", to_string(k.kind), k.size, n, k.most);
    }
    std::printf("%zu figures, %zu faults\n", figures, faults);
    for (const auto& [key, n] : counted) std::printf("  {FigureKind::%s, \"%s\", %zu},\n", to_string(key.first), key.second.c_str(), n);
}

// ---- Profiles: the perceived brightness on any scene and row, axes with units, ticks ----------

namespace {

const std::string kTriangle = kLessons + "/scenes/deck-triangle.json";
const cli_runner::Scratch kLayoutScratch("figure-layout");

fig::FigureInput input_for(const Lesson& lesson, std::size_t step, const StepRender& r, Language lang) {
    fig::FigureInput in;
    in.lesson = &lesson;
    in.step = step;
    in.render = &r;
    in.lang = lang;
    in.title = lesson.steps[step].title.in(lang);
    return in;
}

// A plot's frame: a closed four-corner outline drawn outside any group that holds no text (the
// caption box holds its lines).
std::vector<Rect> plot_frames(const std::vector<Drawn>& d) {
    std::vector<Rect> out;
    for (const Drawn& x : d) {
        if (x.item.kind != figure::Item::Kind::polyline || !x.item.closed || x.item.points.size() != 4 || x.noted.group >= 0) continue;
        const Rect& r = x.item.box;
        const bool holds_text = std::any_of(d.begin(), d.end(), [&](const Drawn& t) {
            const Point c = t.item.box.center();
            return t.item.kind == figure::Item::Kind::text && c.x > r.x && c.x < r.right() && c.y > r.y && c.y < r.bottom();
        });
        if (!holds_text) out.push_back(r);
    }
    return out;
}

// Every way a profile's ticks go wrong: per frame, fewer than three y ticks or (under the
// last frame, the shared x axis) three x ticks, a tick on the frame, a tick label touching it.
std::vector<std::string> tick_faults(const std::vector<Drawn>& d, double u) {
    std::vector<std::string> out;
    const std::vector<Rect> frames = plot_frames(d);
    if (frames.empty()) out.push_back("no plot frame");
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const Rect& r = frames[f];
        int y_ticks = 0, x_ticks = 0, y_labels = 0;
        for (const Drawn& x : d) {
            if (x.item.kind == figure::Item::Kind::polyline && x.item.points.size() == 2 && x.noted.group < 0) {
                const Point a = x.item.points[0], b = x.item.points[1];
                // A y tick: a short horizontal stroke ending on the frame's left side.
                if (std::fabs(a.y - b.y) < 1e-6 && std::fabs(b.x - r.x) < 1e-6 && a.x < r.x && a.y >= r.y - 1 && a.y <= r.bottom() + 1) {
                    ++y_ticks;
                    if (a.y < r.y + 2 || a.y > r.bottom() - 2) out.push_back("frame " + std::to_string(f) + ": a y tick on the frame");
                }
                // An x tick: a short vertical stroke down from the frame's bottom.
                if (std::fabs(a.x - b.x) < 1e-6 && std::fabs(a.y - r.bottom()) < 1e-6 && b.y > a.y && a.x >= r.x - 1 && a.x <= r.right() + 1) {
                    ++x_ticks;
                    if (a.x < r.x + 2 || a.x > r.right() - 2) out.push_back("frame " + std::to_string(f) + ": an x tick on the frame");
                }
            }
            if (x.item.kind == figure::Item::Kind::text && x.item.box.right() <= r.x && x.item.box.right() > r.x - u) {
                const Rect& b = x.item.box;
                if (b.center().y < r.y || b.center().y > r.bottom()) continue;
                ++y_labels;
                if (b.y < r.y + 1 || b.bottom() > r.bottom() - 1 || b.right() > r.x - 1)
                    out.push_back("frame " + std::to_string(f) + ": y label \"" + x.item.text + "\" touches the frame");
            }
        }
        if (y_ticks < 3 || y_labels < 3) out.push_back("frame " + std::to_string(f) + ": " + std::to_string(y_labels) + " y tick labels");
        if (x_ticks < 3) out.push_back("frame " + std::to_string(f) + ": " + std::to_string(x_ticks) + " x ticks");
    }
    return out;
}

bool has_text(const std::vector<Drawn>& d, const std::string& s) {
    return std::any_of(d.begin(), d.end(), [&](const Drawn& x) { return x.item.kind == figure::Item::Kind::text && x.item.text == s; });
}

}  // namespace

// Every profile figure of every lesson, every size and language, and the deck triangle's row 4:
// the intensity axis names the luminance's weights, dI/dx is per pixel, each plot has at least
// three ticks on each axis, none on the frame and no label touching it.
TEST(FigureProfileAxes, UnitsAndAtLeastThreeTicksNoneTouchingTheFrame) {
    std::vector<std::pair<std::string, fig::FigureSize>> sizes = {{"16:9", *fig::parse_figure_size("16:9")}};
    for (const fig::SizePreset& p : fig::kSizePresets) sizes.push_back({p.name, *fig::parse_figure_size(p.name)});
    std::size_t figures = 0;
    auto check = [&](const std::string& where, const Lesson& lesson, std::size_t s, const StepRender& r) {
        for (Language lang : {Language::pt, Language::en})
            for (const auto& [name, size] : sizes) {
                const std::vector<Drawn> d = draw_noted(FigureKind::profile, input_for(lesson, s, r, lang), size);
                ++figures;
                const bool pt = lang == Language::pt;
                const std::string lum = pt ? "luminância 0,299 R + 0,587 G + 0,114 B" : "luminance 0.299 R + 0.587 G + 0.114 B";
                EXPECT_TRUE(has_text(d, lum) || has_text(d, (pt ? "intensidade (" : "intensity (") + lum + ")")) << where << " " << name;
                EXPECT_TRUE(has_text(d, pt ? "dI/dx (por pixel)" : "dI/dx (per pixel)")) << where << " " << name;
                for (const std::string& f : tick_faults(d, size.base_text() * 4))
                    ADD_FAILURE() << where << " " << (pt ? "pt " : "en ") << name << ": " << f;
            }
    };
    for (const auto& e : fs::directory_iterator(kLessons)) {
        if (e.path().extension() != ".json") continue;
        const Result<Lesson> lesson = load_lesson(e.path());
        ASSERT_TRUE(lesson.ok());
        for (std::size_t s = 0; s < lesson->steps.size(); ++s) {
            const std::vector<FigureKind> kinds = fig::step_figures(lesson->steps[s]);
            if (std::find(kinds.begin(), kinds.end(), FigureKind::profile) == kinds.end()) continue;
            const Result<StepRender> r = render_step(*lesson, s);
            ASSERT_TRUE(r.ok());
            check(e.path().filename().string() + " step " + std::to_string(s + 1), *lesson, s, *r);
        }
    }
    const Result<Scene> scene = load_scene(kTriangle);
    ASSERT_TRUE(scene.ok());
    Focus f;
    f.kind = FocusKind::scanline;
    f.y = 4;
    const Lesson lesson = fig::single_step_lesson(*scene, f, Method::gouraud);
    const Result<StepRender> r = render_step(lesson, 0);
    ASSERT_TRUE(r.ok());
    check("deck-triangle row 4", lesson, 0, *r);
    EXPECT_GE(figures, 9u * 10u);
}

namespace {

// The perceived-brightness curves of a profile figure: dashed polylines of its intensity plot.
std::vector<std::vector<Point>> perceived_curves(const std::vector<Drawn>& d) {
    std::vector<std::vector<Point>> out;
    for (const Drawn& x : d)
        if (x.item.group == "intensity" && x.item.kind == figure::Item::Kind::polyline && x.item.dashed) out.push_back(x.item.points);
    return out;
}

}  // namespace

// `shadestep figure --kind profile --perceived` draws the perceived brightness on any scene and
// row (the deck's triangle, row 4: no Mach-band step), named in the legend; without it, not;
// with another kind, one line and exit 2.
TEST(FigureProfileAxes, PerceivedOnAnySceneAndRow) {
    const fs::path with = kLayoutScratch.fresh("perceived.svg"), without = kLayoutScratch.fresh("plain.svg");
    const cli_runner::Run a =
        cli_runner::run_cli(cli_runner::words("figure " + kTriangle + " --kind profile --scanline 4 --perceived --lang pt -o " + with.string()),
                            kLayoutScratch.root());
    ASSERT_EQ(a.code, 0) << a.err;
    const cli_runner::Run b = cli_runner::run_cli(
        cli_runner::words("figure " + kTriangle + " --kind profile --scanline 4 --lang pt -o " + without.string()), kLayoutScratch.root());
    ASSERT_EQ(b.code, 0) << b.err;
    auto intensity_group = [](const std::string& svg) {
        const auto at = svg.find("<g class=\"intensity\">");
        return at == std::string::npos ? std::string() : svg.substr(at, svg.find("</g>", at) - at);
    };
    const std::string s = cli_runner::slurp(with), p = cli_runner::slurp(without);
    EXPECT_NE(intensity_group(s).find("stroke-dasharray"), std::string::npos);
    EXPECT_NE(s.find(">brilho percebido</text>"), std::string::npos);
    EXPECT_EQ(intensity_group(p).find("stroke-dasharray"), std::string::npos);
    EXPECT_EQ(p.find("brilho percebido"), std::string::npos);
    const fs::path bad = kLayoutScratch.fresh("bad.svg");
    const cli_runner::Run c = cli_runner::run_cli(
        cli_runner::words("figure " + kTriangle + " --kind stage --perceived -o " + bad.string()), kLayoutScratch.root());
    EXPECT_EQ(c.code, 2);
    EXPECT_NE(c.err.find("--perceived is for --kind profile"), std::string::npos) << c.err;
    EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
    EXPECT_FALSE(fs::exists(bad));
}

// Lesson 08 step 2 (the sphere's row under Gouraud, a Mach-band step): the perceived curve is
// drawn, and it is visible where it runs on the intensity it follows (within a stroke's width of
// it nearly everywhere): thinner than the solid curve, in a darker colour (its luminance at
// least 15 % of white below the solid curve's).
TEST(FigureProfileAxes, ThePerceivedCurveIsVisibleOnLesson08Step2) {
    const Result<Lesson> lesson = load_lesson(kLessons + "/08-mach-bands.json");
    ASSERT_TRUE(lesson.ok());
    const Result<StepRender> r = render_step(*lesson, 1);
    ASSERT_TRUE(r.ok());
    for (const char* name : {"16:9", "slide", "column"}) {
        const fig::FigureSize size = *fig::parse_figure_size(name);
        const std::vector<Drawn> d = draw_noted(FigureKind::profile, input_for(*lesson, 1, *r, Language::pt), size);
        const std::vector<std::vector<Point>> seen = perceived_curves(d);
        ASSERT_FALSE(seen.empty()) << name;
        std::vector<Point> solid;
        for (const Drawn& x : d)
            if (x.item.group == "intensity" && x.item.kind == figure::Item::Kind::polyline && !x.item.dashed)
                solid.insert(solid.end(), x.item.points.begin(), x.item.points.end());
        ASSERT_FALSE(solid.empty());
        std::optional<fig::Stroke> solid_stroke, dashed_stroke;
        for (const Drawn& x : d)
            if (x.item.group == "intensity" && x.noted.stroke) (x.item.dashed ? dashed_stroke : solid_stroke) = x.noted.stroke;
        ASSERT_TRUE(solid_stroke && dashed_stroke) << name;
        auto lum = [](fig::Color c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b; };
        EXPECT_LE(dashed_stroke->width, 0.7 * solid_stroke->width) << name;
        EXPECT_GE(lum(solid_stroke->color) - lum(dashed_stroke->color), 0.15 * 255) << name;
    }
}

// ---- The PDF and the SVG set text as wide as the PNG (the layout's metrics) ---------------------

namespace {

// The ink's left and right ends (pixels darker than mid grey) in rows [y0, y1) of an image
// (Framebuffer rows bottom-up; y figure units top-down).
std::pair<int, int> ink_span(const Framebuffer& img, int y0, int y1) {
    int lo = img.width, hi = -1;
    for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
        for (int x = 0; x < img.width; ++x) {
            const Rgba8 p = img.at(x, img.height - 1 - y);
            if (p.r + p.g + p.b < 3 * 128) lo = std::min(lo, x), hi = std::max(hi, x);
        }
    return {lo, hi};
}

}  // namespace

// Lines of the figures' kinds of text (mono formulas, bold titles, labels) at the smallest size
// and larger, on a column figure (0.2625 pt a unit): the PDF's words span the width the layout
// measured (pdftotext -bbox) within 1 %; the PNG's ink, the PDF's and the SVG's (rasterized at
// one pixel a unit by pdftoppm and rsvg-convert) are as wide within 1 %.
TEST(FigureMetrics, PdfAndSvgSetTextAsWideAsThePng) {
    const fig::FigureSize size = *fig::parse_figure_size("column");
    struct Line {
        std::string text;
        fig::Font font;
    };
    std::vector<Line> lines;
    for (double pt_size : {24.0, 31.0})
        for (bool mono : {false, true})
            for (bool bold : {false, true}) {
                fig::Font f;
                f.size = pt_size, f.mono = mono, f.bold = bold;
                lines.push_back({mono ? "N4 = (−0,083; −0,168; 0,910)" : "Intensidade ao longo da linha y = 120", f});
            }
    const auto draw = [&](fig::Canvas& c) -> Result<bool> {
        c.fill_rect(Rect{0, 0, size.width, size.height}, fig::Color{255, 255, 255});
        for (std::size_t i = 0; i < lines.size(); ++i)
            c.text({40, 60 + 80.0 * double(i)}, lines[i].text, fig::TextStyle{lines[i].font, fig::Color{0, 0, 0}, fig::HAlign::left, fig::VAlign::baseline});
        return true;
    };
    const Result<std::vector<figure::Item>> items = figure::record_figure(size, draw);
    ASSERT_TRUE(items.ok());
    std::vector<Rect> boxes;
    for (const figure::Item& it : *items)
        if (it.kind == figure::Item::Kind::text) boxes.push_back(it.box);
    ASSERT_EQ(boxes.size(), lines.size());
    const fs::path png = kLayoutScratch.fresh("metrics.png"), pdf = kLayoutScratch.fresh("metrics.pdf"), svg = kLayoutScratch.fresh("metrics.svg");
    for (const auto& [format, path] : {std::pair{figure::Format::png, png}, {figure::Format::pdf, pdf}, {figure::Format::svg, svg}}) {
        const Result<std::string> bytes = figure::render_figure(format, size, "metrics", draw);
        ASSERT_TRUE(bytes.ok());
        std::ofstream(path, std::ios::binary) << *bytes;
    }
    // The PDF's words, in points.
    const fs::path bbox = kLayoutScratch.fresh("metrics.html");
    ASSERT_EQ(cli_runner::run_installed("pdftotext", {"-bbox", pdf.string(), bbox.string()}, kLayoutScratch.root()).code, 0);
    const std::string html = cli_runner::slurp(bbox);
    static const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">)re");
    const double k = size.pdf_points_per_unit;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        double lo = 1e300, hi = -1e300;
        for (auto it = std::sregex_iterator(html.begin(), html.end(), word); it != std::sregex_iterator(); ++it) {
            const double y = (std::stod((*it)[2]) + std::stod((*it)[4])) / 2 / k;
            if (y < boxes[i].y || y > boxes[i].bottom()) continue;
            lo = std::min(lo, std::stod((*it)[1]) / k), hi = std::max(hi, std::stod((*it)[3]) / k);
        }
        ASSERT_LT(lo, hi) << lines[i].text;
        EXPECT_NEAR(hi - lo, boxes[i].w, 0.01 * boxes[i].w) << "PDF, line " << i << ": " << lines[i].text;
    }
    // The ink of the three, at one pixel a unit.
    const fs::path pdf_png = kLayoutScratch.fresh("metrics-pdf"), svg_png = kLayoutScratch.fresh("metrics-svg.png");
    ASSERT_EQ(cli_runner::run_installed("pdftoppm", {"-r", std::to_string(72.0 / k), "-png", "-singlefile", pdf.string(), pdf_png.string()},
                                        kLayoutScratch.root()).code, 0);
    ASSERT_EQ(cli_runner::run_installed("rsvg-convert", {"-w", "960", "-h", "720", "-o", svg_png.string(), svg.string()}, kLayoutScratch.root()).code, 0);
    const Result<Framebuffer> a = io::read_png(png), b = io::read_png(pdf_png.string() + ".png"), c = io::read_png(svg_png);
    ASSERT_TRUE(a.ok() && b.ok() && c.ok());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const int y0 = int(boxes[i].y), y1 = int(boxes[i].bottom()) + 1;
        const auto [pl, ph] = ink_span(*a, y0, y1);
        const double w = ph - pl + 1;
        for (const auto& [name, img] : {std::pair<const char*, const Framebuffer*>{"PDF", &*b}, {"SVG", &*c}}) {
            const auto [l, h] = ink_span(*img, y0, y1);
            EXPECT_NEAR(h - l + 1, w, 0.01 * w) << name << " ink against the PNG's, line " << i << ": " << lines[i].text;
        }
    }
}
