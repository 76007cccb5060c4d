// Term maps (shadestep/term_map.hpp): a quantity at every covered pixel, read from a recording
// by explain_pixel at the fragment the image shows, and the colour scales that draw it.
#include "shadestep/term_map.hpp"

#include "shadestep/render.hpp"
#include "shadestep/trace.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace shadestep {

namespace {

struct QuantityName {
    MapQuantity q;
    const char* name;
};
// The vocabulary's spellings (core/src/vocabulary.cpp: N.L, N.H, N.H^ns, diffuse, specular, kaIa, w4).
constexpr QuantityName kNames[] = {
    {MapQuantity::N_dot_L, "N.L"},       {MapQuantity::N_dot_H, "N.H"},   {MapQuantity::N_dot_H_ns, "N.H^ns"},
    {MapQuantity::diffuse, "diffuse"},   {MapQuantity::specular, "specular"}, {MapQuantity::kaIa, "kaIa"},
    {MapQuantity::clamp, "clamp"},       {MapQuantity::w4, "w4"},
};

std::string valid_names() {
    std::string out;
    for (const std::string& n : map_quantity_names()) out += (out.empty() ? "" : ", ") + n;
    return out + " (a colour term, clamp or a difference may end in .r, .g or .b)";
}

// The difference "a-b" of two methods' names, or nullopt.
std::optional<MapSpec> parse_difference(std::string_view s) {
    const std::size_t dash = s.find('-');
    if (dash == std::string_view::npos) return std::nullopt;
    MapSpec spec;
    spec.quantity = MapQuantity::difference;
    if (!parse_method(std::string(s.substr(0, dash)), &spec.a) || !parse_method(std::string(s.substr(dash + 1)), &spec.b))
        return std::nullopt;
    return spec;
}

double channel_of(const glm::vec4& c, MapChannel ch) {
    switch (ch) {
        case MapChannel::r: return double(c.r);
        case MapChannel::g: return double(c.g);
        case MapChannel::b: return double(c.b);
        case MapChannel::mean: break;
    }
    return (double(c.r) + double(c.g) + double(c.b)) / 3.0;
}

bool saturated_sum(const Illumination& il) {
    for (int c = 0; c < 3; ++c)
        if (std::isfinite(il.unclamped[c]) && il.unclamped[c] != il.color[c]) return true;
    return false;
}

// The value of a lighting or w4 quantity at an explained pixel.
double pixel_value(const MapSpec& spec, const PixelTrace& t) {
    const Illumination& il = t.lighting;
    switch (spec.quantity) {
        case MapQuantity::N_dot_L: return double(il.lights.at(0).N_dot_L);
        case MapQuantity::N_dot_H: return double(il.lights.at(0).N_dot_H);
        case MapQuantity::N_dot_H_ns: return double(il.lights.at(0).specular_power);
        case MapQuantity::diffuse: return channel_of(il.lights.at(0).diffuse, spec.channel);
        case MapQuantity::specular: return channel_of(il.lights.at(0).specular, spec.channel);
        case MapQuantity::kaIa: return channel_of(il.global_ambient, spec.channel);
        case MapQuantity::clamp: return channel_of(il.unclamped - il.color, spec.channel);
        case MapQuantity::w4: return t.sample.w4;
        case MapQuantity::difference: break;
    }
    return 0.0;
}

// For each window pixel, the recording's pixel the image shows there (the last fragment drawn
// that passed the depth test), or -1.
std::vector<std::int64_t> shown_fragments(const Recording& rec, int width, int height) {
    std::vector<std::int64_t> shown(std::size_t(width) * std::size_t(height), -1);
    for (std::size_t i = 0; i < rec.pixels.size(); ++i) {
        const PixelRecord& p = rec.pixels[i];
        if (!p.depth_passed) continue;
        const int y = rec.scanline_row(p.scanline);
        if (int(p.x) >= width || y < 0 || y >= height) continue;
        shown[std::size_t(y) * std::size_t(width) + p.x] = std::int64_t(i);
    }
    return shown;
}

Result<Traced> render_with(const Scene& scene, Method method) {
    Scene s = scene;
    s.shading.method = method;
    return render_traced(s);
}

void finish(TermMap& m) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < m.value.size(); ++i) {
        if (!m.covered[i]) continue;
        ++m.covered_count;
        if (m.saturated[i]) ++m.saturated_count;
        if (!std::isfinite(m.value[i])) continue;
        lo = std::min(lo, m.value[i]);
        hi = std::max(hi, m.value[i]);
    }
    if (lo <= hi) {
        m.min = lo;
        m.max = hi;
    }
}

TermMap empty_map(const MapSpec& spec, const Framebuffer& image, Method evaluated) {
    TermMap m;
    m.spec = spec;
    m.width = image.width;
    m.height = image.height;
    m.evaluated = evaluated;
    const std::size_t n = std::size_t(m.width) * std::size_t(m.height);
    m.value.assign(n, 0.0);
    m.covered.assign(n, 0);
    m.saturated.assign(n, 0);
    return m;
}

Result<TermMap> difference_map(const Scene& scene, const MapSpec& spec) {
    Result<Traced> a = render_with(scene, spec.a);
    if (!a) return a.error();
    Result<Traced> b = render_with(scene, spec.b);
    if (!b) return b.error();
    TermMap m = empty_map(spec, a->image, spec.a);
    const std::vector<std::int64_t> fa = shown_fragments(a->recording, m.width, m.height);
    const std::vector<std::int64_t> fb = shown_fragments(b->recording, m.width, m.height);
    for (std::size_t i = 0; i < fa.size(); ++i) {
        if (fa[i] < 0 || fb[i] < 0) continue;
        const PixelTrace ta = explain_pixel(a->recording, std::uint32_t(fa[i]));
        const PixelTrace tb = explain_pixel(b->recording, std::uint32_t(fb[i]));
        m.covered[i] = 1;
        m.value[i] = channel_of(ta.sample.color - tb.sample.color, spec.channel);
    }
    finish(m);
    return m;
}

}  // namespace

std::vector<std::string> map_quantity_names() {
    std::vector<std::string> out;
    for (const QuantityName& n : kNames) out.push_back(n.name);
    out.push_back("gouraud-phong");
    return out;
}

bool colour_quantity(MapQuantity q) {
    return q == MapQuantity::diffuse || q == MapQuantity::specular || q == MapQuantity::kaIa || q == MapQuantity::clamp ||
           q == MapQuantity::difference;
}
bool lighting_quantity(MapQuantity q) { return q != MapQuantity::w4 && q != MapQuantity::difference; }
bool diverging(const MapSpec& spec) { return spec.quantity == MapQuantity::difference; }

Result<MapSpec> parse_map_quantity(std::string_view name) {
    const auto bad = [&] {
        return reason_only("unknown quantity '" + std::string(name) + "' (expected one of " + valid_names() + ")");
    };
    MapChannel channel = MapChannel::mean;
    std::string_view base = name;
    if (name.size() > 2 && name[name.size() - 2] == '.') {
        const char c = name.back();
        const bool rgb = c == 'r' || c == 'g' || c == 'b';
        if (rgb) {
            channel = c == 'r' ? MapChannel::r : c == 'g' ? MapChannel::g : MapChannel::b;
            base = name.substr(0, name.size() - 2);
        }
    }
    std::optional<MapSpec> spec;
    for (const QuantityName& n : kNames)
        if (base == n.name) spec = MapSpec{n.q};
    if (!spec) spec = parse_difference(base);
    if (!spec) return bad();
    if (channel != MapChannel::mean && !colour_quantity(spec->quantity))
        return reason_only("the quantity '" + std::string(base) + "' is a number, not a colour: it takes no ." + std::string(1, name.back()));
    spec->channel = channel;
    return *spec;
}

std::string map_quantity_name(const MapSpec& spec) {
    std::string out;
    if (spec.quantity == MapQuantity::difference) {
        out = std::string(to_string(spec.a)) + "-" + to_string(spec.b);
    } else {
        for (const QuantityName& n : kNames)
            if (n.q == spec.quantity) out = n.name;
    }
    if (colour_quantity(spec.quantity) && spec.channel != MapChannel::mean)
        out += spec.channel == MapChannel::r ? ".r" : spec.channel == MapChannel::g ? ".g" : ".b";
    return out;
}

std::optional<double> TermMap::at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height || !covered[index(x, y)]) return std::nullopt;
    return value[index(x, y)];
}

Result<TermMap> compute_term_map(const Scene& scene, const MapSpec& spec) {
    if (spec.quantity == MapQuantity::difference) {
        if (spec.a == spec.b) return reason_only(std::string("a difference of ") + to_string(spec.a) + " with itself is 0 everywhere: name two methods");
        return difference_map(scene, spec);
    }
    const bool per_light = spec.quantity != MapQuantity::kaIa && spec.quantity != MapQuantity::clamp;
    if (lighting_quantity(spec.quantity) && per_light && scene.lights.empty())
        return reason_only("the scene has no light: " + map_quantity_name(spec) + " is light 0's");
    if (spec.quantity == MapQuantity::N_dot_H_ns && scene.shading.lighting == LightingForm::phong_reflection)
        return reason_only("under lighting phong-reflection the specular power is (R.V)^ns, not (N.H)^ns");
    const Method method = lighting_quantity(spec.quantity) ? Method::phong : scene.shading.method;
    Result<Traced> traced = render_with(scene, method);
    if (!traced) return traced.error();
    TermMap m = empty_map(spec, traced->image, method);
    const std::vector<std::int64_t> shown = shown_fragments(traced->recording, m.width, m.height);
    for (std::size_t i = 0; i < shown.size(); ++i) {
        if (shown[i] < 0) continue;
        const PixelTrace t = explain_pixel(traced->recording, std::uint32_t(shown[i]));
        m.covered[i] = 1;
        m.value[i] = pixel_value(spec, t);
        if (lighting_quantity(spec.quantity)) m.saturated[i] = saturated_sum(t.lighting) ? 1 : 0;
    }
    finish(m);
    return m;
}

// --- Colour scales ----------------------------------------------------------------------------

namespace {

struct Rgb {
    double r, g, b;
};
// matplotlib's viridis (bids/colormap), entries 0, 32, 64, ... 255 of its 256, in 8 bits.
constexpr std::array<Rgb, 9> kViridis = {{
    {68, 1, 84}, {71, 44, 122}, {59, 81, 139}, {44, 113, 142}, {33, 144, 141},
    {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37},
}};
// ColorBrewer RdBu, 11 classes, from blue (negative) to red (positive).
constexpr std::array<Rgb, 11> kRdBu = {{
    {5, 48, 97}, {33, 102, 172}, {67, 147, 195}, {146, 197, 222}, {209, 229, 240}, {247, 247, 247},
    {253, 219, 199}, {244, 165, 130}, {214, 96, 77}, {178, 24, 43}, {103, 0, 31},
}};

template <std::size_t N>
Rgba8 interpolate(const std::array<Rgb, N>& table, double t) {
    if (!(t > 0.0)) t = 0.0;  // NaN too
    if (t > 1.0) t = 1.0;
    const double f = t * double(N - 1);
    const std::size_t i = std::min<std::size_t>(std::size_t(f), N - 2);
    const double u = f - double(i);
    const auto mix = [&](double a, double b) { return std::uint8_t(std::lround(a + (b - a) * u)); };
    const Rgb& a = table[i];
    const Rgb& b = table[i + 1];
    return Rgba8{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 255};
}

}  // namespace

Rgba8 viridis(double t) { return interpolate(kViridis, t); }
Rgba8 diverging_rdbu(double t) { return interpolate(kRdBu, (t + 1.0) / 2.0); }

Rgba8 MapScale::color(double v) const {
    if (!std::isfinite(v)) return Rgba8{128, 128, 128, 255};
    if (diverging) return diverging_rdbu(hi > 0 ? v / hi : 0.0);
    return viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5);
}

MapScale map_scale(const TermMap& map) {
    MapScale s;
    s.diverging = diverging(map.spec);
    if (s.diverging) {
        const double m = std::max(std::abs(map.min), std::abs(map.max));
        s.lo = -m;
        s.hi = m;
        return s;
    }
    s.lo = map.min;
    s.hi = map.max;
    return s;
}

Framebuffer term_map_image(const TermMap& map, const MapScale& scale, Rgba8 background) {
    Framebuffer img(map.width, map.height, background);
    for (std::size_t i = 0; i < map.value.size(); ++i)
        if (map.covered[i]) img.color[i] = scale.color(map.value[i]);
    return img;
}

}  // namespace shadestep
