#include "trace_format.hpp"

#include "shadestep/float_chars.hpp"
#include "shadestep/vocabulary.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace shadestep::io {

using json = nlohmann::ordered_json;  // keys in the order written: the deck's order

namespace {

// A float printed with the fewest digits that read back as the same float (0.6125, not
// 0.612500011920929); NaN (the deck's shader on a negative dot) becomes null.
json num(float f) {
    if (!std::isfinite(f)) return nullptr;
    char buf[32];
    const auto r = chars::to_chars(buf, buf + sizeof buf, f);
    *r.ptr = '\0';
    return std::strtod(buf, nullptr);
}
json num(double d) {
    if (!std::isfinite(d)) return nullptr;
    return d;
}
using vocabulary::Level;
using vocabulary::Name;
using vocabulary::Type;

// A value of the deck's vocabulary as JSON: reals as doubles (`single`: held as floats: window
// coordinates, lighting terms), vectors and colours (floats in the recording) with float digits,
// a colour term without its alpha.
json value(const vocabulary::Value& v, bool single = false) {
    const auto f = [](double d) { return num(float(d)); };
    switch (v.type) {
        case Type::scalar: return single ? f(v.v[0]) : num(v.v[0]);
        case Type::integer: return (long long)v.v[0];
        case Type::vec3:
        case Type::rgb: return json::array({f(v.v[0]), f(v.v[1]), f(v.v[2])});
        case Type::rgba: return json::array({f(v.v[0]), f(v.v[1]), f(v.v[2]), f(v.v[3])});
        case Type::rgba8: return json::array({int(v.v[0]), int(v.v[1]), int(v.v[2]), int(v.v[3])});
        case Type::flag: return v.v[0] != 0;
    }
    return nullptr;
}

json vec3(const glm::vec3& v) { return json::array({num(v.x), num(v.y), num(v.z)}); }

// Every name of one level that exists for the method (and, for lighting, the form and whether it
// is a light's term), under its name, in the table's order.
void put_level(json& out, Level level, Method method, const vocabulary::Site& site, LightingForm form = LightingForm::fixed_function,
               bool per_light = false) {
    for (const vocabulary::Entry& e : vocabulary::entries()) {
        if (e.level != level || e.read == nullptr || !vocabulary::exists_for(e.methods, method)) continue;
        if (level == Level::lighting && (e.per_light != per_light || !vocabulary::exists_for_form(e.id, form))) continue;
        out[e.name] = value(e.read(site), level == Level::vertex || level == Level::lighting);  // floats in OpenGL
    }
}

json illumination(const Illumination& il, Method method, LightingForm form) {
    vocabulary::Site site;
    site.lighting = &il;
    json out;
    put_level(out, Level::lighting, method, site, form);
    json lights = json::array();
    for (const LightTerms& t : il.lights) {
        site.light = &t;
        json light;
        put_level(light, Level::lighting, method, site, form, true);
        lights.push_back(light);
    }
    out["lights"] = lights;
    return out;
}

// Pretty-print with arrays of scalars on one line ([0.5, 0.5, 0.8, 1]): a trace is read by people.
void write_pretty(const json& j, std::string& out, int indent) {
    const auto pad = [&](int n) { out.append(std::size_t(n), ' '); };
    if (j.is_object()) {
        if (j.empty()) { out += "{}"; return; }
        out += "{\n";
        bool first = true;
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (!first) out += ",\n";
            first = false;
            pad(indent + 2);
            out += json(it.key()).dump() + ": ";
            write_pretty(it.value(), out, indent + 2);
        }
        out += "\n";
        pad(indent);
        out += "}";
    } else if (j.is_array()) {
        bool scalars = true;
        for (const json& e : j) scalars = scalars && !e.is_structured();
        if (j.empty() || scalars) {
            out += "[";
            for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
            out += "]";
            return;
        }
        out += "[\n";
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (i) out += ",\n";
            pad(indent + 2);
            write_pretty(j[i], out, indent + 2);
        }
        out += "\n";
        pad(indent);
        out += "]";
    } else {
        out += j.dump();
    }
}

}  // namespace

std::string trace_to_json(const Recording& rec, const std::string& scene_name) {
    json out;
    out["scene"] = scene_name;
    out["method"] = to_string(rec.method);
    out["interpolation"] = to_string(rec.shading.interpolation);
    out["lighting_form"] = to_string(rec.shading.lighting);
    out["coordinates"] = "OpenGL window coordinates: origin bottom-left, pixel (x, y) centred at (x+0.5, y+0.5)";
    out["viewport"] = {{"x", rec.viewport.x}, {"y", rec.viewport.y}, {"width", rec.viewport.width}, {"height", rec.viewport.height}};
    const Method m = rec.method;
    const LightingForm form = rec.shading.lighting;

    json polygons = json::array();
    for (std::uint32_t k = 0; k < rec.polygon_count(); ++k) {
        const PolygonTrace p = rec.polygon(k);
        const auto vs = rec.polygon_vertices(k);
        vocabulary::Site site;
        site.polygon = &p;
        site.polygon_index = k;
        site.vertices = vs;
        json vertices = json::array();
        for (std::uint32_t i = 0; i < vs.size(); ++i) {
            site.vertex = &vs[i];
            json jv = {{"label", vs[i].label}};
            put_level(jv, Level::vertex, m, site);
            if (m == Method::gouraud) {
                Illumination il;
                if (explain_vertex(rec, k, i, &il)) jv["lighting"] = illumination(il, m, form);
            }
            vertices.push_back(jv);
        }
        json jp;
        put_level(jp, Level::polygon, m, site);
        jp.erase(vocabulary::name(Name::If));  // the flat colour is the flat object's I
        jp["vertices"] = vertices;
        if (m == Method::flat) {
            json flat = {{"at", p.flat_source == FlatSource::centroid ? "centroid" : "vertex"},
                         {vocabulary::name(Name::P), vec3(p.flat_P)},
                         {vocabulary::name(Name::N), vec3(p.flat_N)},
                         {vocabulary::name(Name::I), value(vocabulary::entry(Name::If).read(site))},
                         {"lighting", illumination(explain_flat(rec, k), m, form)}};
            if (p.flat_source == FlatSource::vertex) flat["vertex"] = p.flat_corner + 1;
            jp["flat"] = flat;
        }
        polygons.push_back(jp);
    }
    out["polygons"] = polygons;

    json scanlines = json::array();
    for (std::uint32_t k = 0; k < rec.scanline_count(); ++k) {
        vocabulary::Site site;
        site.polygon_index = rec.scanline_polygon(k);
        const auto vs = rec.polygon_vertices(site.polygon_index);
        const ScanlineTrace s = rec.scanline(k, vs);
        site.vertices = vs;
        site.scanline = &s;
        site.scanline_index = k;
        json js = {{vocabulary::name(Name::polygon), site.polygon_index}};
        put_level(js, Level::scanline, m, site);
        scanlines.push_back(js);
    }
    out["scanlines"] = scanlines;

    json pixels = json::array();
    for (std::uint32_t i = 0; i < rec.pixels.size(); ++i) {
        const PixelTrace t = explain_pixel(rec, i);
        vocabulary::Site site;
        site.pixel = &t;
        json jp = {{vocabulary::name(Name::polygon), t.polygon}, {vocabulary::name(Name::scanline), t.scanline}};
        put_level(jp, Level::pixel, m, site);
        if (m == Method::phong) jp["lighting"] = illumination(t.lighting, m, form);
        pixels.push_back(jp);
    }
    out["pixels"] = pixels;
    std::string text;
    write_pretty(out, text, 0);
    return text + "\n";
}

namespace {

json rgba8_json(Rgba8 c) { return json::array({int(c.r), int(c.g), int(c.b), int(c.a)}); }

// The clip planes of a bit set (bit i: right, left, top, bottom, near, far).
json plane_names(unsigned planes) {
    static constexpr const char* kNames[6] = {"right", "left", "top", "bottom", "near", "far"};
    json out = json::array();
    for (int i = 0; i < 6; ++i)
        if (planes & (1u << i)) out.push_back(kNames[i]);
    return out;
}

json history_entry(const PixelHistory& h, const PixelHistoryEntry& e) {
    using vocabulary::name;
    json j = {{name(Name::polygon), e.source_polygon}, {"fan", e.fan}, {"drawn_polygon", e.polygon},
              {"outcome", outcome_name(e.outcome)}, {name(Name::clipped), e.clipped}};
    if (e.nonconvex) j[name(Name::nonconvex)] = true;
    if (e.outcome == PixelOutcome::culled || e.clipped) j["planes"] = plane_names(e.planes);
    json vertices = json::array();
    for (const WindowVertex& v : e.vertices)
        vertices.push_back({{"label", v.label}, {name(Name::x), num(float(v.x))}, {name(Name::y), num(float(v.y))},
                            {name(Name::z), num(float(v.z))}});
    j["vertices"] = vertices;
    if (e.outcome == PixelOutcome::drawn || e.outcome == PixelOutcome::depth_failed) {
        j[name(Name::z)] = num(e.z);
        j[name(Name::depth24)] = e.depth24;
        if (h.depth_test) j["buffer_depth24"] = e.stored24;  // what GL_LESS compared it with
        j[name(Name::depth_passed)] = e.outcome == PixelOutcome::drawn;
        j[name(Name::rgba8)] = rgba8_json(e.rgba);
        j["last_written"] = e.last_written;
    }
    if (e.edge) {
        const EdgeTest& t = *e.edge;
        j["edge"] = {{"side", side_name(t.side)},
                     {"vertices", json::array({t.a, t.b})},
                     {"labels", json::array({e.vertices[t.a].label, e.vertices[t.b].label})},
                     {"distance", num(t.distance)},
                     {"on_edge", t.on_edge}};
    }
    if (e.owner) j["owner"] = {{"entry", *e.owner}, {name(Name::polygon), h.entries[*e.owner].source_polygon}};
    return j;
}

}  // namespace

std::string history_to_json(const PixelHistory& h, const std::string& scene_name) {
    using vocabulary::name;
    json out;
    out["scene"] = scene_name;
    out["coordinates"] = "OpenGL window coordinates: origin bottom-left, pixel (x, y) centred at (x+0.5, y+0.5)";
    out["pixel"] = {{name(Name::x), h.x}, {name(Name::y), h.y}, {name(Name::xp), h.xp}, {name(Name::yp), h.yp}};
    out["depth_test"] = h.depth_test;
    out[name(Name::rgba8)] = rgba8_json(h.rgba);
    out[name(Name::depth24)] = h.depth24;
    out["written_by"] = h.written ? json(*h.written) : json(nullptr);
    out["covering"] = h.covering();
    json entries = json::array();
    for (const PixelHistoryEntry& e : h.entries) entries.push_back(history_entry(h, e));
    out["history"] = entries;
    std::string text;
    write_pretty(out, text, 0);
    return text + "\n";
}

namespace {

// The CSV's columns: one per number, named NAME or NAME_COMPONENT (I4_r, Np_x, rgba8_a).
std::vector<Name> csv_columns(Method m) {
    const bool phong = m == Method::phong;
    std::vector<Name> out = {Name::polygon, Name::x,      Name::y,       Name::xp,     Name::yp,        Name::x4,     Name::x5,
                             Name::top4,    Name::bottom4, Name::top5,   Name::bottom5, Name::w4_top,   Name::w4_bottom,
                             Name::w5_top,  Name::w5_bottom};
    for (const Name n : phong ? std::vector<Name>{Name::N4, Name::N5} : std::vector<Name>{Name::I4, Name::I5}) out.push_back(n);
    for (const Name n : {Name::t, Name::w4, Name::w5}) out.push_back(n);
    for (const Name n : phong ? std::vector<Name>{Name::Np_raw, Name::Np} : std::vector<Name>{Name::Ip}) out.push_back(n);
    for (const Name n : {Name::color, Name::rgba8, Name::z, Name::depth24, Name::depth_passed}) out.push_back(n);
    return out;
}

std::size_t numbers(Type t) {
    switch (t) {
        case Type::vec3:
        case Type::rgb:
        case Type::rgba: return 3;  // a colour's r, g, b
        case Type::rgba8: return 4;
        default: return 1;
    }
}

}  // namespace

std::string trace_to_csv(const Recording& rec) {
    std::ostringstream os;
    os.precision(9);
    const std::vector<Name> columns = csv_columns(rec.method);
    static constexpr const char* kVec[] = {"x", "y", "z"};
    static constexpr const char* kColour[] = {"r", "g", "b", "a"};
    for (std::size_t c = 0; c < columns.size(); ++c) {
        const vocabulary::Entry& e = vocabulary::entry(columns[c]);
        const std::size_t n = numbers(e.type);
        for (std::size_t k = 0; k < n; ++k) {
            os << (c + k ? "," : "") << e.name;
            if (n > 1) os << '_' << (e.type == Type::vec3 ? kVec[k] : kColour[k]);
        }
    }
    os << '\n';
    for (std::uint32_t i = 0; i < rec.pixels.size(); ++i) {
        const PixelTrace t = explain_pixel(rec, i);
        const auto vs = rec.polygon_vertices(t.polygon);
        const ScanlineTrace s = rec.scanline(t.scanline, vs);
        vocabulary::Site site;
        site.polygon_index = t.polygon;
        site.vertices = vs;
        site.scanline = &s;
        site.scanline_index = t.scanline;
        site.pixel = &t;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const vocabulary::Entry& e = vocabulary::entry(columns[c]);
            const vocabulary::Value v = e.read(site);
            const std::size_t n = numbers(e.type);
            for (std::size_t k = 0; k < n; ++k) {
                if (c + k) os << ',';
                if (e.type == Type::vec3 || e.type == Type::rgb || e.type == Type::rgba) os << float(v.v[k]);
                else os << v.v[k];
            }
        }
        os << '\n';
    }
    return os.str();
}

}  // namespace shadestep::io
