#include "trace_format.hpp"

#include "shadestep/float_chars.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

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
json vec(const glm::vec3& v) { return json::array({num(v.x), num(v.y), num(v.z)}); }
json vec(const glm::vec4& v) { return json::array({num(v.x), num(v.y), num(v.z), num(v.w)}); }
json rgb(const glm::vec4& v) { return json::array({num(v.x), num(v.y), num(v.z)}); }  // a term's colour (no alpha)
json rgba(const Rgba8& c) { return json::array({c.r, c.g, c.b, c.a}); }

json illumination(const Illumination& il) {
    json lights = json::array();
    for (const LightTerms& t : il.lights) {
        lights.push_back({{"L", vec(t.L)},
                          {"H", vec(t.H)},
                          {"distance", num(t.distance)},
                          {"N.L", num(t.N_dot_L)},
                          {"N.H", num(t.N_dot_H)},
                          {"f", num(t.f)},
                          {"attenuation", num(t.attenuation)},
                          {"spot", num(t.spot)},
                          {"(N.H)^ns", num(t.specular_power)},
                          {"ambient", rgb(t.ambient)},
                          {"diffuse", rgb(t.diffuse)},
                          {"specular", rgb(t.specular)}});
    }
    return {{"P", vec(il.P)},
            {"N", vec(il.N)},
            {"V", vec(il.V)},
            {"emission", rgb(il.emission)},
            {"global_ambient", rgb(il.global_ambient)},
            {"lights", lights},
            {"unclamped", vec(il.unclamped)},
            {"color", vec(il.color)}};
}

json edge(const EdgePoint& e, std::span<const WindowVertex> v) {
    return {{"top", v[e.top].label},
            {"bottom", v[e.bottom].label},
            {"s_top", num(e.s_top)},
            {"s_bottom", num(e.s_bottom)},
            {"w_top", num(e.w_top)},
            {"w_bottom", num(e.w_bottom)}};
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

    json polygons = json::array();
    for (std::uint32_t k = 0; k < rec.polygon_count(); ++k) {
        const PolygonTrace p = rec.polygon(k);
        json vertices = json::array();
        const auto vs = rec.polygon_vertices(k);
        for (std::uint32_t i = 0; i < vs.size(); ++i) {
            const WindowVertex& v = vs[i];
            json jv = {{"label", v.label},
                       {"x", num(float(v.x))},  // window coordinates are float in OpenGL
                       {"y", num(float(v.y))},
                       {"z", num(float(v.z))},
                       {"1/w", num(float(v.q))},
                       {"I", vec(v.I)},
                       {"N", vec(v.N)},
                       {"P", vec(v.P)}};
            if (rec.method == Method::gouraud) {
                Illumination il;
                if (explain_vertex(rec, k, i, &il)) jv["lighting"] = illumination(il);
            }
            vertices.push_back(jv);
        }
        json jp = {{"polygon", p.polygon},
                   {"source_polygon", p.source_polygon},
                   {"vertices", vertices},
                   {"zero_area", p.zero_area},
                   {"clipped", p.clipped},
                   {"culled", p.culled},
                   {"nonconvex", p.nonconvex},
                   {"scanlines", p.scanline_count}};
        if (rec.method == Method::flat) {
            json flat = {{"at", p.flat_source == FlatSource::centroid ? "centroid" : "vertex"},
                         {"P", vec(p.flat_P)},
                         {"N", vec(p.flat_N)},
                         {"I", vec(p.flat_I)},
                         {"lighting", illumination(explain_flat(rec, k))}};
            if (p.flat_source == FlatSource::vertex) flat["vertex"] = p.flat_corner + 1;
            jp["flat"] = flat;
        }
        polygons.push_back(jp);
    }
    out["polygons"] = polygons;

    json scanlines = json::array();
    for (std::uint32_t k = 0; k < rec.scanline_count(); ++k) {
        const auto vs = rec.polygon_vertices(rec.scanline_polygon(k));
        const ScanlineTrace s = rec.scanline(k, vs);
        json js = {{"polygon", s.polygon},
                   {"y", s.y},
                   {"y_centre", s.y + 0.5},
                   {"x4", num(s.p4.x)},
                   {"x5", num(s.p5.x)},
                   {"edge4", edge(s.p4, vs)},
                   {"edge5", edge(s.p5, vs)},
                   {"x_begin", s.x_begin},
                   {"x_end", s.x_end},
                   {"z4", num(s.p4.z)},
                   {"z5", num(s.p5.z)}};
        if (rec.method == Method::phong) {
            js["N4"] = vec(s.p4.N);
            js["N5"] = vec(s.p5.N);
            js["P4"] = vec(s.p4.P);
            js["P5"] = vec(s.p5.P);
        } else {
            js["I4"] = vec(s.p4.I);
            js["I5"] = vec(s.p5.I);
        }
        scanlines.push_back(js);
    }
    out["scanlines"] = scanlines;

    json pixels = json::array();
    for (std::uint32_t i = 0; i < rec.pixels.size(); ++i) {
        const PixelTrace t = explain_pixel(rec, i);
        const PixelSample& s = t.sample;
        json jp = {{"x", s.x},
                   {"y", s.y},
                   {"xp", t.xp},
                   {"yp", t.yp},
                   {"polygon", t.polygon},
                   {"scanline", t.scanline},
                   {"t", num(s.t)},
                   {"w4", num(s.w4)},
                   {"w5", num(s.w5)}};
        if (rec.method == Method::phong) {
            jp["Np_raw"] = vec(s.N);
            jp["Np"] = vec(t.Np);
            jp["P"] = vec(s.P);
            jp["lighting"] = illumination(t.lighting);
        } else {
            jp["Ip"] = vec(s.I);
        }
        jp["color"] = vec(s.color);
        jp["rgba8"] = rgba(s.rgba);
        jp["z"] = num(s.z);
        jp["depth24"] = s.depth;
        jp["depth_passed"] = s.depth_passed;
        pixels.push_back(jp);
    }
    out["pixels"] = pixels;
    std::string text;
    write_pretty(out, text, 0);
    return text + "\n";
}

std::string trace_to_csv(const Recording& rec) {
    std::ostringstream os;
    os.precision(9);
    const bool phong = rec.method == Method::phong;
    os << "polygon,x,y,xp,yp,x4,x5,edge4,edge5,w_top4,w_bottom4,w_top5,w_bottom5";
    if (phong)
        os << ",N4_x,N4_y,N4_z,N5_x,N5_y,N5_z";
    else
        os << ",I4_r,I4_g,I4_b,I5_r,I5_g,I5_b";
    os << ",t,w4,w5";
    if (phong)
        os << ",Np_raw_x,Np_raw_y,Np_raw_z,Np_x,Np_y,Np_z";
    else
        os << ",Ip_r,Ip_g,Ip_b";
    os << ",color_r,color_g,color_b,r8,g8,b8,a8,z,depth24,depth_passed\n";
    auto v3 = [&](const glm::vec3& v) { os << ',' << v.x << ',' << v.y << ',' << v.z; };
    auto v3c = [&](const glm::vec4& v) { os << ',' << v.r << ',' << v.g << ',' << v.b; };
    for (std::uint32_t i = 0; i < rec.pixels.size(); ++i) {
        const PixelTrace t = explain_pixel(rec, i);
        const auto vs = rec.polygon_vertices(t.polygon);
        const ScanlineTrace s = rec.scanline(t.scanline, vs);
        const PixelSample& p = t.sample;
        os << t.polygon << ',' << p.x << ',' << p.y << ',' << t.xp << ',' << t.yp << ',' << s.p4.x << ',' << s.p5.x << ','
           << vs[s.p4.top].label << '-' << vs[s.p4.bottom].label << ',' << vs[s.p5.top].label << '-' << vs[s.p5.bottom].label
           << ',' << s.p4.w_top << ',' << s.p4.w_bottom << ',' << s.p5.w_top << ',' << s.p5.w_bottom;
        if (phong) {
            v3(s.p4.N);
            v3(s.p5.N);
        } else {
            v3c(s.p4.I);
            v3c(s.p5.I);
        }
        os << ',' << p.t << ',' << p.w4 << ',' << p.w5;
        if (phong) {
            v3(p.N);
            v3(t.Np);
        } else {
            v3c(p.I);
        }
        v3c(p.color);
        os << ',' << int(p.rgba.r) << ',' << int(p.rgba.g) << ',' << int(p.rgba.b) << ',' << int(p.rgba.a) << ',' << p.z << ','
           << p.depth << ',' << (p.depth_passed ? 1 : 0) << '\n';
    }
    return os.str();
}

}  // namespace shadestep::io
