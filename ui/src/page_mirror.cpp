#include "shadestep/ui/page_mirror.hpp"

#include "shadestep/ui/formulas.hpp"
#include "shadestep/ui/stepping.hpp"
#include "shadestep/ui/strings.hpp"
#include "shadestep/vocabulary.hpp"

#include <algorithm>
#include <charconv>

namespace shadestep::ui {

namespace {

namespace fs = std::filesystem;
using vocabulary::Name;

std::string rgb(const glm::vec4& c) { return "(" + num(c.r) + ", " + num(c.g) + ", " + num(c.b) + ")"; }

// "name = value", or "name = ?" where the open exercise hides it.
void add(std::string* line, Name id, const std::string& value, const Concealment* hidden, const std::string& site = "") {
    if (!line->empty()) line->push_back(';');
    *line += " " + vocabulary::typeset(id) + " = " + (hidden != nullptr && hidden->hides(id, site) ? std::string("?") : value);
}

// A value from an address, quoted in a message: one line, at most 40 characters.
std::string shown_value(const std::string& v) {
    std::string s;
    for (char c : v) s.push_back(static_cast<unsigned char>(c) < 0x20 ? ' ' : c);
    return s.size() > 40 ? s.substr(0, 40) + "..." : s;
}

std::optional<long> whole_number(const std::string& s) {
    long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

// The address's short name of a catalog lesson: the digits before its first '-' ("06"), else its stem.
std::string short_name(const fs::path& file) {
    const std::string stem = file.stem().string();
    const std::size_t dash = stem.find('-');
    const std::string head = stem.substr(0, dash);
    const bool digits = dash != std::string::npos && !head.empty() && std::all_of(head.begin(), head.end(), [](char c) { return c >= '0' && c <= '9'; });
    return digits ? head : stem;
}

const LessonEntry* find_lesson(const std::vector<LessonEntry>& catalog, const std::string& name) {
    for (const LessonEntry& e : catalog) {
        if (!e.error.empty()) continue;
        const std::string file = e.file.filename().string(), stem = e.file.stem().string();
        if (name == file || name == stem || name == short_name(e.file)) return &e;
    }
    return nullptr;
}

void append(std::string* message, const std::string& part) { *message += (message->empty() ? "" : "; ") + part; }

}  // namespace

std::string pixel_line(const Recording& rec, std::size_t step, Language lang, const Concealment* hidden) {
    if (rec.empty()) return tr(lang, Text::recording_empty);
    step = std::min(step, rec.step_count() - 1);
    const StepContext ctx = context_of(rec, step);
    if (!ctx.pixel) {
        return format(tr(lang, Text::mirror_no_pixel), step + 1, rec.step_count(),
                      tr(lang, ctx.scanline ? Text::unit_scanline : Text::unit_polygon));
    }
    const PixelTrace px = explain_pixel(rec, *ctx.pixel);
    const ScanlineTrace sl = rec.scanline(px.scanline);
    const Concealment* at_p = hidden != nullptr && hidden->at_pixel(px.sample.x, px.sample.y) ? hidden : nullptr;
    const Concealment* at_row = hidden != nullptr && hidden->at_row(px.sample.y) ? hidden : nullptr;
    std::string values;
    switch (rec.method) {
        case Method::flat:
            add(&values, Name::Ip, rgb(px.sample.I), at_p);
            break;
        case Method::phong:
            add(&values, Name::N4, vec(sl.p4.N), at_row);
            add(&values, Name::N5, vec(sl.p5.N), at_row);
            add(&values, Name::w4, num(px.sample.w4), at_p);
            add(&values, Name::Np, vec(px.Np), at_p);
            if (px.lit_here && !px.lighting.lights.empty()) add(&values, Name::N_dot_L, num(px.lighting.lights[0].N_dot_L), at_p, "p");
            add(&values, Name::Ip, rgb(px.sample.color), at_p);
            break;
        default:  // Gouraud, colour: intensities interpolated
            add(&values, Name::I4, rgb(sl.p4.I), at_row);
            add(&values, Name::I5, rgb(sl.p5.I), at_row);
            add(&values, Name::w4, num(px.sample.w4), at_p);
            add(&values, Name::Ip, rgb(px.sample.I), at_p);
            break;
    }
    const Rgba8 c = px.sample.rgba;
    add(&values, Name::rgba8, "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")", at_p);
    const std::string head = format(tr(lang, Text::mirror_pixel), px.sample.x, px.sample.y, step + 1, rec.step_count(), method_label(rec.method, lang));
    return head + localized(values, lang);  // the pixel's x, y as the address writes them
}

PageMirror page_mirror(const LessonPlayer& player, const Session& session, const ViewState& view) {
    const Language lang = view.lang;
    PageMirror m;
    m.lang = lang == Language::pt ? "pt-BR" : "en";
    m.open_label = tr(lang, Text::page_button_open);
    m.copy_link_label = tr(lang, Text::page_button_copy_link);
    m.png_label = tr(lang, Text::page_button_png);
    m.canvas_name = tr(lang, Text::page_canvas_name);
    const Snapshot& snap = session.view();
    if (player.has_lesson()) {
        const StepTexts& t = player.texts();
        m.title = player.lesson()->title.in(lang) + (t.title.empty() ? "" : ": " + t.title);
        m.text = player.detached() ? format(tr(lang, Text::lesson_detached), player.detached_scene().c_str())
                 : !t.ready        ? tr(lang, Text::mirror_rendering)
                 : t.error.empty() ? t.text
                                   : t.text + "\n" + t.error;
        const std::optional<std::size_t> at = player.catalog_index();
        m.progress = format(tr(lang, Text::mirror_progress), (at ? *at : 0) + 1, std::max<std::size_t>(player.catalog().size(), 1),
                            player.file().filename().string().c_str(), player.step() + 1, player.step_count());
    } else {
        m.title = session.path().filename().string();
        m.progress = format(tr(lang, Text::mirror_progress_scene), m.title.c_str());
    }
    if (snap.traced) m.pixel = pixel_line(snap.traced->recording, view.step, lang, player.concealment(view));
    return m;
}

PagePlace read_place(const std::map<std::string, std::string>& q, const std::vector<LessonEntry>& catalog, const fs::path& current,
                     Language lang) {
    PagePlace p;
    const auto get = [&](const char* key) -> const std::string* {
        const auto it = q.find(key);
        return it == q.end() ? nullptr : &it->second;
    };
    std::string bad_lang;
    if (const std::string* v = get("lang")) {
        if (*v == "pt" || *v == "pt-BR" || *v == "pt-br") p.lang = Language::pt;
        else if (*v == "en") p.lang = Language::en;
        else bad_lang = *v;
    }
    const Language ml = p.lang.value_or(lang);
    if (!bad_lang.empty()) append(&p.message, format(tr(ml, Text::link_bad_lang), shown_value(bad_lang).c_str()));
    // The lesson: the address's, else the current one, else the catalog's first that loads.
    const LessonEntry* entry = nullptr;
    for (const LessonEntry& e : catalog) {
        if (e.error.empty() && e.file == current) entry = &e;
    }
    if (entry == nullptr) {
        for (const LessonEntry& e : catalog) {
            if (e.error.empty() && entry == nullptr) entry = &e;
        }
    }
    if (const std::string* v = get("lesson")) {
        p.named = true;
        if (const LessonEntry* e = find_lesson(catalog, *v)) entry = e;
        else if (entry != nullptr) append(&p.message, format(tr(ml, Text::link_bad_lesson), shown_value(*v).c_str(), short_name(entry->file).c_str()));
    }
    if (entry == nullptr) {
        append(&p.message, tr(ml, Text::link_no_lesson));
        return p;
    }
    p.lesson = entry->file;
    if (const std::string* v = get("step")) {
        p.named = true;
        const std::size_t n = std::max<std::size_t>(entry->steps, 1);
        const std::optional<long> k = whole_number(*v);
        p.step = !k || *k < 1 ? 0 : std::min<std::size_t>(std::size_t(*k), n) - 1;
        if (!k || *k < 1 || std::size_t(*k) > n) append(&p.message, format(tr(ml, Text::link_bad_step), shown_value(*v).c_str(), n, p.step + 1));
    }
    if (const std::string* v = get("tab")) {
        if (*v == "step") p.tab = Tab::step;
        else if (*v == "compare") p.tab = Tab::compare;
        else if (*v == "mach") p.tab = Tab::mach;
        else if (*v == "maps") p.tab = Tab::maps;
        else {
            p.tab = Tab::step;
            append(&p.message, format(tr(ml, Text::link_bad_tab), shown_value(*v).c_str()));
        }
    }
    if (const std::string* v = get("pixel")) {
        const std::size_t comma = v->find(',');
        const std::optional<long> x = comma == std::string::npos ? std::nullopt : whole_number(v->substr(0, comma));
        const std::optional<long> y = comma == std::string::npos ? std::nullopt : whole_number(v->substr(comma + 1));
        if (x && y && *x > -1000000 && *x < 1000000 && *y > -1000000 && *y < 1000000) p.pixel = std::array<int, 2>{int(*x), int(*y)};
        else append(&p.message, format(tr(ml, Text::link_bad_pixel), shown_value(*v).c_str()));
    }
    return p;
}

std::string place_query(const LessonPlayer& player, const Session& session, const ViewState& view) {
    std::string q;
    if (player.has_lesson() && !player.detached() && player.catalog_index()) {  // a scene of one's own: no lesson step
        q = "lesson=" + short_name(player.file()) + "&step=" + std::to_string(player.step() + 1) + "&";
    }
    q += std::string("lang=") + (view.lang == Language::pt ? "pt" : "en");
    q += std::string("&tab=") + (view.tab == Tab::compare ? "compare" : view.tab == Tab::mach ? "mach" : view.tab == Tab::maps ? "maps" : "step");
    const Traced* traced = session.view().traced.get();
    if (traced == nullptr || traced->recording.empty()) return q;
    const Recording& rec = traced->recording;
    const std::optional<PixelPick>& pick = view.stage.picked;
    if (pick && pick->at_step == view.step && (!pick->step || *pick->step == view.step)) {
        return q + "&pixel=" + std::to_string(pick->x) + "," + std::to_string(pick->y);
    }
    const StepContext ctx = context_of(rec, std::min(view.step, rec.step_count() - 1));
    if (ctx.pixel && !(player.focus_step() && *player.focus_step() == view.step)) {
        const PixelRecord& px = rec.pixels[*ctx.pixel];
        q += "&pixel=" + std::to_string(px.x) + "," + std::to_string(rec.scanline_row(px.scanline));
    }
    return q;
}

std::string select_pixel(int x, int y, const Traced& traced, ViewState* view) {
    const int w = traced.image.width, h = traced.image.height;
    if (w <= 0 || h <= 0) return "";
    PixelPick pick;
    pick.x = std::clamp(x, 0, w - 1);
    pick.y = std::clamp(y, 0, h - 1);
    pick.in_image = true;
    pick.step = step_for_pixel(traced.recording, pick.x, pick.y);
    pick.at_step = pick.step ? *pick.step : view->step;
    if (pick.step) {
        view->step = *pick.step;
        view->playback.playing = false;
    }
    view->stage.picked = pick;
    if (pick.x == x && pick.y == y) return "";
    return format(tr(view->lang, Text::link_pixel_outside), x, y, w, h, pick.x, pick.y);
}

}  // namespace shadestep::ui
