// The scene-file reader: JSON text -> a validated Scene, or one InputError naming the place.
//
// Two stages. (1) A SAX handler builds the nlohmann DOM while tracking the JSON pointer of the
// value being read, so that syntax errors come back as "LINE:COL" and the few errors nlohmann
// raises on valid syntax (a number too large for a double, a duplicate key, excessive nesting)
// come back at their JSON pointer. (2) A small walker reads the DOM against the format: every
// value it visits carries its pointer, every object lists its allowed keys, every number is
// checked for type, finiteness and range. Errors are thrown as a private Failure inside this
// file and turned into a Result at the two entry points; no exception leaves them.
#include "shadestep/scene_io.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace shadestep {

namespace fs = std::filesystem;

namespace {

using json = nlohmann::json;

constexpr int kMaxLights = 8;            // GL_MAX_LIGHTS
constexpr std::size_t kMaxNesting = 64;  // the format needs 4 levels; deeper input is refused
constexpr int kMaxViewportSize = 16384;  // width and height
constexpr int kMaxViewportOffset = 16384;  // x, y >= 0: the window is (x + width) x (y + height)

// Thrown only inside this file; parse_scene() turns it into its Result.
struct Failure {
    InputError error;
};

// --- Formatting for messages -------------------------------------------------------------------

// RFC 6901: "~" -> "~0", "/" -> "~1".
std::string pointer_token(std::string_view key) {
    std::string out;
    out.reserve(key.size());
    for (const char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

// Shortest text that reads back as the same double ("0.1", "128", "1e+300").
std::string number_text(double v) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

// A JSON string for a message: quoted, escaped, cut after `max_bytes` bytes (file paths: never cut).
std::string json_quoted(const std::string& s, std::size_t max_bytes = 40) {
    std::string cut = s;
    bool truncated = false;
    if (cut.size() > max_bytes) {
        std::size_t end = max_bytes;
        while (end > 0 && (static_cast<unsigned char>(cut[end]) & 0xC0u) == 0x80u) --end;  // whole code points
        cut.resize(end);
        truncated = true;
    }
    std::string out = json(cut).dump(-1, ' ', false, json::error_handler_t::replace);
    if (truncated) out.insert(out.size() - 1, "...");
    return out;
}

// What was found, for "expected X, got Y".
std::string describe(const json& v) {
    switch (v.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return v.get<bool>() ? "true" : "false";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float: return v.dump();
        case json::value_t::string: return "a string (" + json_quoted(v.get_ref<const std::string&>()) + ")";
        case json::value_t::array:
            if (v.empty()) return "an empty array";
            return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " value" : " values");
        case json::value_t::object: return "an object";
        default: return "an unsupported value";
    }
}

std::string join(std::initializer_list<const char*> names, const char* quote) {
    std::string out;
    for (const char* name : names) {
        if (!out.empty()) out += ", ";
        out += quote;
        out += name;
        out += quote;
    }
    return out;
}

// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// --- Stage 1: JSON text -> DOM -----------------------------------------------------------------

// "LINE:COL" (both 1-based) of byte `index` in `text`; columns count UTF-8 code points, and an
// index at the end of the text names the position just past the last character.
std::string line_column(const std::string& text, std::size_t index) {
    index = std::min(index, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    std::size_t i = 0;
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0 && index >= 3) i = 3;  // a UTF-8 BOM is not a column
    for (; i < index; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++line;
            column = 1;
        } else if ((c & 0xC0u) != 0x80u) {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

// nlohmann's message without its "[json.exception...] parse error at line L, column C: " prefix
// (the place is reported separately).
std::string syntax_reason(const std::string& what) {
    const std::size_t at = what.find(" at line ");
    if (at != std::string::npos) {
        const std::size_t colon = what.find(": ", at);
        if (colon != std::string::npos) return "invalid JSON: " + what.substr(colon + 2);
    }
    const std::size_t bracket = what.find("] ");
    return "invalid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2));
}

// Builds the DOM, refusing duplicate keys and deep nesting, and records where parsing stopped.
class StrictSax final : public nlohmann::json_sax<json> {
public:
    // `max_array`: no array may hold more values (the mesh limits, enforced while the document
    // is built, so a huge positions or polygons array stops early instead of filling memory).
    StrictSax(const std::string& text, const std::string& file, json* root, std::size_t max_array)
        : text_(text), file_(file), root_(root), max_array_(max_array) {}

    bool null() override { return put(json(nullptr)); }
    bool boolean(bool v) override { return put(json(v)); }
    bool number_integer(number_integer_t v) override { return put(json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
    bool number_float(number_float_t v, const string_t& /*text*/) override { return put(json(v)); }
    bool string(string_t& v) override { return put(json(std::move(v))); }
    bool binary(binary_t& /*v*/) override { return false; }  // cannot occur in JSON text
    bool start_object(std::size_t /*elements*/) override { return open(json::object()); }
    bool start_array(std::size_t /*elements*/) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& k) override {
        Frame& top = frames_.back();
        top.key = k;
        if (top.node->contains(k)) {
            error_ = InputError{file_, pending_pointer(), "duplicate key " + json_quoted(k) + " (each key may appear once)"};
            return false;
        }
        return true;
    }

    bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& ex) override {
        if (ex.id == 406) {
            // out_of_range.406: valid JSON syntax, but the number does not fit a double (1e999).
            error_ = InputError{file_, pending_pointer(),
                                "expected a finite number, got " + token + " (beyond the range of a double)"};
        } else {
            // `position` counts the characters read, the offending one included.
            error_ = InputError{file_, line_column(text_, position > 0 ? position - 1 : 0), syntax_reason(ex.what())};
        }
        return false;
    }

    // Set when sax_parse() returned false.
    const std::optional<InputError>& error() const { return error_; }

private:
    struct Frame {
        json* node;       // an open object or array
        std::string key;  // objects: the key of the member being read
    };

    // The JSON pointer of the value about to be stored.
    std::string pending_pointer() const {
        std::string out;
        for (std::size_t i = 0; i < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            if (f.node->is_object()) {
                out += "/" + pointer_token(f.key);
            } else {
                // Inner frames' child is already stored (last element); the top's is the next one.
                const std::size_t index = i + 1 == frames_.size() ? f.node->size() : f.node->size() - 1;
                out += "/" + std::to_string(index);
            }
        }
        return out;
    }

    json* insert(json v) {
        if (frames_.empty()) {
            *root_ = std::move(v);
            return root_;
        }
        Frame& top = frames_.back();
        if (top.node->is_array()) {
            top.node->push_back(std::move(v));
            return &top.node->back();
        }
        json& slot = (*top.node)[top.key];
        slot = std::move(v);
        return &slot;
    }
    // True (and the error set) when the open array already holds max_array_ values.
    bool array_full() {
        if (frames_.empty() || !frames_.back().node->is_array() || frames_.back().node->size() < max_array_) return false;
        std::string array_pointer = pending_pointer();
        array_pointer.erase(array_pointer.rfind('/'));
        error_ = InputError{file_, array_pointer,
                            "an array of more than " + std::to_string(max_array_) + " values; the limit is " +
                                std::to_string(max_array_) + " polygons or positions per mesh (--max-polygons raises it)"};
        return true;
    }
    bool put(json v) {
        if (array_full()) return false;
        insert(std::move(v));
        return true;
    }
    bool open(json v) {
        if (array_full()) return false;
        if (frames_.size() >= kMaxNesting) {
            error_ = InputError{file_, pending_pointer(),
                                "nesting deeper than " + std::to_string(kMaxNesting) + " levels is not allowed"};
            return false;
        }
        // The parent is not modified while this child is open, so the pointer stays valid.
        frames_.push_back(Frame{insert(std::move(v)), {}});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return true;
    }

    const std::string& text_;
    const std::string& file_;
    json* root_;
    std::size_t max_array_;
    std::vector<Frame> frames_;
    std::optional<InputError> error_;
};

json parse_json(const std::string& text, const std::string& file, const Limits& limits) {
    json root;
    StrictSax sax(text, file, &root, std::max<std::size_t>({limits.max_polygons, limits.max_positions, 16}));
    const bool ok = json::sax_parse(text, &sax, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false);
    if (!ok) {
        if (sax.error()) throw Failure{*sax.error()};
        throw Failure{InputError{file, "", "invalid JSON"}};
    }
    return root;
}

// --- Stage 2: the walker ------------------------------------------------------------------------

struct Context {
    std::string file;   // for messages
    fs::path base_dir;  // OBJ paths resolve here
    Limits limits;      // mesh sizes, OBJ file size
};

// One JSON value and its JSON pointer.
class Node {
public:
    Node(const json& value, std::string pointer, const Context& ctx)
        : value_(&value), pointer_(std::move(pointer)), ctx_(&ctx) {}

    const json& value() const { return *value_; }
    const std::string& pointer() const { return pointer_; }
    const Context& context() const { return *ctx_; }

    [[noreturn]] void fail(const std::string& reason) const { throw Failure{InputError{ctx_->file, pointer_, reason}}; }
    // An error about a key of this object that is absent (a default took part in a check).
    [[noreturn]] void fail_at(std::string_view key, const std::string& reason) const {
        throw Failure{InputError{ctx_->file, pointer_ + "/" + pointer_token(key), reason}};
    }

    Node element(std::size_t i) const { return Node((*value_)[i], pointer_ + "/" + std::to_string(i), *ctx_); }
    Node member(const std::string& key) const {
        return Node(value_->find(key).value(), pointer_ + "/" + pointer_token(key), *ctx_);
    }

    // Arrays: check the type and the length; the message names what the elements should be.
    void expect_array(std::size_t min, std::size_t max, const std::string& what) const {
        if (!value_->is_array() || value_->size() < min || value_->size() > max) {
            fail("expected " + what + ", got " + describe(*value_));
        }
    }

private:
    const json* value_;
    std::string pointer_;
    const Context* ctx_;
};

// An object's members, with every key checked against the allowed list up front.
class Fields {
public:
    Fields(const Node& node, std::initializer_list<const char*> allowed) : node_(node) {
        if (!node.value().is_object()) node.fail("expected an object, got " + describe(node.value()));
        for (const auto& item : node.value().items()) {
            const std::string& key = item.key();  // (clang 14 cannot capture a structured binding)
            const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
            if (known) continue;
            std::string reason = "unknown key " + json_quoted(key) + " (allowed: " + join(allowed, "") + ")";
            const char* best = nullptr;
            std::size_t best_distance = 3;  // suggest only close misspellings
            for (const char* a : allowed) {
                const std::size_t d = edit_distance(key, a);
                if (d < best_distance) {
                    best = a;
                    best_distance = d;
                }
            }
            if (best != nullptr) reason += "; did you mean \"" + std::string(best) + "\"?";
            node.fail_at(key, reason);
        }
    }

    const Node& node() const { return node_; }
    bool has(const char* key) const { return node_.value().contains(key); }
    std::optional<Node> get(const char* key) const {
        if (!has(key)) return std::nullopt;
        return node_.member(key);
    }
    Node required(const char* key, const std::string& what) const {
        if (!has(key)) node_.fail_at(key, "missing required key \"" + std::string(key) + "\" (" + what + ")");
        return node_.member(key);
    }

private:
    Node node_;
};

// --- Scalars -------------------------------------------------------------------------------------

// A closed, open or half-open interval, and how to say it.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false;
    bool hi_open = false;

    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string text() const {
        const bool lo_inf = std::isinf(lo);
        const bool hi_inf = std::isinf(hi);
        if (lo_inf && hi_inf) return "";
        if (hi_inf) return std::string(lo_open ? " > " : " >= ") + number_text(lo);
        if (lo_inf) return std::string(hi_open ? " < " : " <= ") + number_text(hi);
        return std::string(" in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
               (hi_open ? ")" : "]");
    }
};
constexpr Range kAny{};
constexpr Range kUnit{0.0, 1.0, false, false};
constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false};
constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, false};

float read_float(const Node& n, const Range& range = kAny) {
    const json& v = n.value();
    const std::string expected = "expected a" + std::string(range.text().empty() ? " finite" : "") + " number" + range.text();
    if (!v.is_number()) n.fail(expected + ", got " + describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max())) {
        n.fail("expected a finite number, got " + describe(v) + " (beyond the range of a float)");
    }
    if (!range.contains(d)) n.fail(expected + ", got " + describe(v));
    return static_cast<float>(d);
}

long long read_integer(const Node& n, long long lo, long long hi, const std::string& what = "an integer") {
    const json& v = n.value();
    const std::string expected = "expected " + what + " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    long long value = 0;
    if (v.is_number_integer() && !v.is_number_unsigned()) {
        value = v.get<long long>();
    } else if (v.is_number_unsigned()) {
        const auto u = v.get<unsigned long long>();
        if (u > static_cast<unsigned long long>(hi)) n.fail(expected + ", got " + describe(v));
        value = static_cast<long long>(u);
    } else if (v.is_number_float()) {
        // 800.0 is accepted as 800; 800.5 is not an integer.
        const double d = v.get<double>();
        if (!(d >= double(lo) && d <= double(hi)) || std::floor(d) != d) n.fail(expected + ", got " + describe(v));
        value = static_cast<long long>(d);
    } else {
        n.fail(expected + ", got " + describe(v));
    }
    if (value < lo || value > hi) n.fail(expected + ", got " + describe(v));
    return value;
}

int read_int(const Node& n, int lo, int hi) { return static_cast<int>(read_integer(n, lo, hi)); }

bool read_bool(const Node& n) {
    if (!n.value().is_boolean()) n.fail("expected true or false, got " + describe(n.value()));
    return n.value().get<bool>();
}

std::string read_string(const Node& n) {
    if (!n.value().is_string()) n.fail("expected a string, got " + describe(n.value()));
    return n.value().get<std::string>();
}

template <class E>
E read_enum(const Node& n, bool (*parse)(const std::string&, E*), std::initializer_list<const char*> names) {
    const std::string expected = "expected one of " + join(names, "\"");
    if (!n.value().is_string()) n.fail(expected + ", got " + describe(n.value()));
    const std::string& s = n.value().get_ref<const std::string&>();
    E out{};
    if (!parse(s, &out)) n.fail(expected + ", got " + json_quoted(s));
    return out;
}

// --- Vectors and colours ------------------------------------------------------------------------

std::vector<float> read_numbers(const Node& n, std::size_t min, std::size_t max, const std::string& what,
                                const Range& range = kAny) {
    n.expect_array(min, max, what);
    std::vector<float> out;
    out.reserve(n.value().size());
    for (std::size_t i = 0; i < n.value().size(); ++i) out.push_back(read_float(n.element(i), range));
    return out;
}

glm::vec3 read_vec3(const Node& n) {
    const std::vector<float> v = read_numbers(n, 3, 3, "an array of 3 finite numbers");
    return {v[0], v[1], v[2]};
}

glm::vec4 read_vec4(const Node& n, const std::string& what) {
    const std::vector<float> v = read_numbers(n, 4, 4, what);
    return {v[0], v[1], v[2], v[3]};
}

// [r, g, b] (alpha 1) or [r, g, b, a].
glm::vec4 read_color(const Node& n, const Range& range = kAny) {
    const std::string what = range.text().empty() ? "an array of 3 or 4 finite numbers (r, g, b[, a])"
                                                  : "an array of 3 or 4 numbers" + range.text() + " (r, g, b[, a])";
    const std::vector<float> v = read_numbers(n, 3, 4, what, range);
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::mat4& m) { return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]); }

std::string vec_text(const glm::vec3& v) {
    return "(" + number_text(v.x) + ", " + number_text(v.y) + ", " + number_text(v.z) + ")";
}

// --- Sections ------------------------------------------------------------------------------------

Viewport read_viewport(const Node& node) {
    const Fields f(node, {"x", "y", "width", "height", "depth_range"});
    Viewport vp{0, 0, 800, 800, 0.0f, 1.0f};
    if (auto n = f.get("x")) vp.x = read_int(*n, 0, kMaxViewportOffset);
    if (auto n = f.get("y")) vp.y = read_int(*n, 0, kMaxViewportOffset);
    if (auto n = f.get("width")) vp.width = read_int(*n, 1, kMaxViewportSize);
    if (auto n = f.get("height")) vp.height = read_int(*n, 1, kMaxViewportSize);
    if (auto n = f.get("depth_range")) {
        const std::vector<float> d = read_numbers(*n, 2, 2, "an array of 2 numbers in [0, 1] (near, far)", kUnit);
        vp.depth_near = d[0];
        vp.depth_far = d[1];
    }
    return vp;
}

void read_look_at(const Node& node, Camera* camera) {
    const Fields f(node, {"eye", "center", "up"});
    if (auto n = f.get("eye")) camera->eye = read_vec3(*n);
    if (auto n = f.get("center")) camera->center = read_vec3(*n);
    if (auto n = f.get("up")) camera->up = read_vec3(*n);

    const glm::dvec3 view = glm::dvec3(camera->center) - glm::dvec3(camera->eye);
    const glm::dvec3 up = glm::dvec3(camera->up);
    if (view == glm::dvec3(0.0)) {
        node.fail_at("center", "center equals eye " + vec_text(camera->eye) + ": gluLookAt has no view direction");
    }
    if (glm::length(glm::cross(view, up)) <= 1e-6 * glm::length(view) * glm::length(up)) {
        node.fail_at("up", "up " + vec_text(camera->up) + " is zero or parallel to the view direction (center - eye)");
    }
}

void read_ortho(const Node& node, Camera* camera) {
    const Fields f(node, {"left", "right", "bottom", "top", "near", "far"});
    camera->perspective = false;
    camera->left = -1.0f;
    camera->right = 1.0f;
    camera->bottom = -1.0f;
    camera->top = 1.0f;
    camera->near_val = -1.0f;
    camera->far_val = 1.0f;
    if (auto n = f.get("left")) camera->left = read_float(*n);
    if (auto n = f.get("right")) camera->right = read_float(*n);
    if (auto n = f.get("bottom")) camera->bottom = read_float(*n);
    if (auto n = f.get("top")) camera->top = read_float(*n);
    if (auto n = f.get("near")) camera->near_val = read_float(*n);
    if (auto n = f.get("far")) camera->far_val = read_float(*n);
    // glOrtho raises GL_INVALID_VALUE for these.
    if (camera->left == camera->right) {
        node.fail_at("right", "right must differ from left (both are " + number_text(camera->left) + ")");
    }
    if (camera->bottom == camera->top) {
        node.fail_at("top", "top must differ from bottom (both are " + number_text(camera->top) + ")");
    }
    if (camera->near_val == camera->far_val) {
        node.fail_at("far", "far must differ from near (both are " + number_text(camera->far_val) + ")");
    }
}

void read_perspective(const Node& node, Camera* camera) {
    const Fields f(node, {"fovy", "aspect", "near", "far"});
    camera->perspective = true;
    camera->fovy = 60.0f;
    camera->aspect = 0.0f;
    camera->near_val = 0.1f;
    camera->far_val = 100.0f;
    if (auto n = f.get("fovy")) camera->fovy = read_float(*n, Range{0.0, 180.0, true, true});
    if (auto n = f.get("aspect")) camera->aspect = read_float(*n, kPositive);
    if (auto n = f.get("near")) camera->near_val = read_float(*n, kPositive);
    if (auto n = f.get("far")) camera->far_val = read_float(*n);
    if (!(camera->far_val > camera->near_val)) {
        node.fail_at("far", "expected far > near (" + number_text(camera->near_val) + "), got " +
                                number_text(camera->far_val));
    }
}

// With neither "ortho" nor "perspective" the projection is OpenGL's initial GL_PROJECTION, the
// identity, which is glOrtho(-1, 1, -1, 1, 1, -1) (note near = 1, far = -1).
void set_identity_projection(Camera* camera) {
    camera->perspective = false;
    camera->left = -1.0f;
    camera->right = 1.0f;
    camera->bottom = -1.0f;
    camera->top = 1.0f;
    camera->near_val = 1.0f;
    camera->far_val = -1.0f;
}

Camera read_camera(const std::optional<Node>& node) {
    Camera camera;  // gluLookAt defaults: identity modelview
    set_identity_projection(&camera);
    if (!node) return camera;
    const Fields f(*node, {"look_at", "ortho", "perspective"});
    if (auto n = f.get("look_at")) read_look_at(*n, &camera);
    if (f.has("ortho") && f.has("perspective")) {
        node->fail_at("perspective", "give \"ortho\" or \"perspective\", not both");
    }
    if (auto n = f.get("ortho")) read_ortho(*n, &camera);
    if (auto n = f.get("perspective")) read_perspective(*n, &camera);
    if (f.has("look_at") && !finite(camera.modelview())) {
        node->fail_at("look_at", "the gluLookAt matrix is not finite in float (values too large)");
    }
    return camera;
}

// One glLight, converted to eye space the way glLightfv does it under the camera's modelview.
Light read_light(const Node& node, int index, const glm::mat4& modelview) {
    const Fields f(node, {"position", "ambient", "diffuse", "specular", "spot_direction", "spot_exponent",
                          "spot_cutoff", "attenuation", "space"});
    Light light;  // LIGHT0's defaults
    if (index > 0) {
        light.diffuse = {0.0f, 0.0f, 0.0f, 1.0f};
        light.specular = {0.0f, 0.0f, 0.0f, 1.0f};
    }
    bool world = true;
    if (auto n = f.get("space")) {
        const std::string s = read_string(*n);
        if (s == "eye") world = false;
        else if (s != "world") n->fail("expected one of \"world\", \"eye\", got " + json_quoted(s));
    }
    if (auto n = f.get("position")) {
        light.position = read_vec4(*n, "an array of 4 finite numbers (x, y, z, w; w = 0: directional)");
        if (world) {
            light.world_position = light.position;
            light.position = light_position_to_eye(modelview, light.position);
        }
        if (!finite(light.position)) n->fail("the position is not finite in float after the modelview transform");
    }
    if (auto n = f.get("ambient")) light.ambient = read_color(*n);
    if (auto n = f.get("diffuse")) light.diffuse = read_color(*n);
    if (auto n = f.get("specular")) light.specular = read_color(*n);
    if (auto n = f.get("spot_exponent")) light.spot_exponent = read_float(*n, Range{0.0, 128.0});
    if (auto n = f.get("spot_cutoff")) {
        light.spot_cutoff = read_float(*n);
        if (!(light.spot_cutoff == 180.0f || (light.spot_cutoff >= 0.0f && light.spot_cutoff <= 90.0f))) {
            n->fail("expected a number in [0, 90] or exactly 180 (no spot), got " + describe(n->value()));
        }
    }
    if (auto n = f.get("spot_direction")) {
        light.spot_direction = read_vec3(*n);
        if (light.spot() && light.spot_direction == glm::vec3(0.0f)) {
            n->fail("the spot direction of a spotlight must not be the zero vector");
        }
        if (world) {
            light.world_spot_direction = light.spot_direction;
            light.spot_direction = glm::mat3(modelview) * light.spot_direction;
        }
        if (!finite(light.spot_direction)) n->fail("the spot direction is not finite in float after the modelview transform");
    }
    if (auto n = f.get("attenuation")) {
        const std::vector<float> k =
            read_numbers(*n, 3, 3, "an array of 3 numbers >= 0 (constant, linear, quadratic)", kNonNegative);
        if (k[0] == 0.0f && k[1] == 0.0f && k[2] == 0.0f) n->fail("the attenuation factors must not all be 0");
        light.constant_attenuation = k[0];
        light.linear_attenuation = k[1];
        light.quadratic_attenuation = k[2];
    }
    return light;
}

std::vector<Light> read_lights(const std::optional<Node>& node, const glm::mat4& modelview) {
    if (!node) return {Light{}};  // glEnable(GL_LIGHT0) with all its defaults
    if (!node->value().is_array()) {
        node->fail("expected an array of at most 8 lights (GL_LIGHT0..GL_LIGHT7), got " + describe(node->value()));
    }
    if (node->value().size() > std::size_t(kMaxLights)) {
        node->fail("expected at most 8 lights (GL_MAX_LIGHTS), got " + std::to_string(node->value().size()));
    }
    std::vector<Light> lights;
    for (std::size_t i = 0; i < node->value().size(); ++i) {
        lights.push_back(read_light(node->element(i), static_cast<int>(i), modelview));
    }
    return lights;
}

LightModel read_light_model(const Node& node) {
    const Fields f(node, {"ambient", "local_viewer"});
    LightModel model;
    if (auto n = f.get("ambient")) model.ambient = read_color(*n);
    if (auto n = f.get("local_viewer")) model.local_viewer = read_bool(*n);
    return model;
}

Material read_material(const Node& node) {
    const Fields f(node, {"ambient", "diffuse", "specular", "emission", "shininess"});
    Material m;
    if (auto n = f.get("ambient")) m.ambient = read_color(*n);
    if (auto n = f.get("diffuse")) m.diffuse = read_color(*n);
    if (auto n = f.get("specular")) m.specular = read_color(*n);
    if (auto n = f.get("emission")) m.emission = read_color(*n);
    if (auto n = f.get("shininess")) m.shininess = read_float(*n, Range{0.0, 128.0});
    return m;
}

ShadingOptions read_shading(const Node& node) {
    const Fields f(node, {"method", "flat_vertex", "interpolation", "lighting", "polygon_fill"});
    ShadingOptions s;
    if (auto n = f.get("method")) s.method = read_enum(*n, parse_method, {"flat", "gouraud", "phong", "color"});
    if (auto n = f.get("flat_vertex")) s.flat_vertex = read_enum(*n, parse_flat_vertex, {"last", "first", "centroid"});
    if (auto n = f.get("interpolation")) {
        s.interpolation = read_enum(*n, parse_interpolation, {"perspective", "screen-linear"});
    }
    if (auto n = f.get("lighting")) {
        s.lighting = read_enum(*n, parse_lighting_form, {"fixed-function", "deck-shader", "deck-shader-clamped"});
    }
    if (auto n = f.get("polygon_fill")) s.polygon_fill = read_enum(*n, parse_polygon_fill, {"fan", "scanline"});
    return s;
}

// A mesh of `polygons` polygons over `positions` points must fit the limits; checked before
// anything is allocated for it. `node` is where the size was asked for.
void check_mesh_size(const Node& node, std::size_t polygons, std::size_t positions, const char* what) {
    const Limits& limits = node.context().limits;
    if (polygons > limits.max_polygons) {
        node.fail(std::string(what) + " has " + std::to_string(polygons) + " polygons; the limit is " +
                  std::to_string(limits.max_polygons) + " polygons per mesh (--max-polygons raises it)");
    }
    if (positions > limits.max_positions) {
        node.fail(std::string(what) + " has " + std::to_string(positions) + " positions; the limit is " +
                  std::to_string(limits.max_positions) + " per mesh (--max-polygons raises it)");
    }
}

// --- Meshes --------------------------------------------------------------------------------------

// The "normals" option, restricted to the names that make sense for this mesh type.
NormalOption read_normals(const Fields& f, const char* type, std::initializer_list<const char*> allowed,
                          const char* fallback) {
    std::string name = fallback;
    std::optional<Node> n = f.get("normals");
    if (n) name = read_string(*n);
    const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; });
    NormalOption option{};
    if (!ok) {
        const std::string list = join(allowed, "\"");
        if (parse_normal_option(name, &option)) {
            f.node().fail_at("normals", "normals " + json_quoted(name) + " do not apply to a " + type +
                                            " mesh (allowed for " + type + ": " + list + ")");
        }
        f.node().fail_at("normals", "expected one of " + list + ", got " + json_quoted(name));
    }
    [[maybe_unused]] const bool parsed = parse_normal_option(name, &option);
    assert(parsed && "every name in the allowed lists is a NormalOption");
    return option;
}

bool path_within(const fs::path& folder, const fs::path& p) {
    auto f = folder.begin();
    auto q = p.begin();
    for (; f != folder.end(); ++f) {
        if (f->empty()) continue;  // trailing separator
        if (q == p.end() || *f != *q) return false;
        ++q;
    }
    return true;
}

Mesh read_obj_mesh(const Fields& f, NormalOption normals) {
    const Node path_node = f.required("path", "the .obj file, relative to the scene file's folder");
    const std::string text = read_string(path_node);
    if (text.empty()) path_node.fail("expected a relative path to an .obj file, got an empty string");
    const fs::path rel(text);
    if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory()) {
        path_node.fail("absolute paths are not allowed (" + json_quoted(text, std::string::npos) +
                       "); give the path relative to the scene file's folder");
    }
    for (const fs::path& part : rel) {
        if (part == "..") {
            path_node.fail("the path " + json_quoted(text, std::string::npos) + " contains \"..\"; it must stay inside the scene file's folder");
        }
    }
    const Context& ctx = path_node.context();
    const fs::path base = ctx.base_dir.empty() ? fs::path(".") : ctx.base_dir;
    const fs::path full = base / rel;
    std::error_code ec;
    const fs::path base_canonical = fs::weakly_canonical(base, ec);
    if (ec) path_node.fail("cannot resolve the scene file's folder " + json_quoted(base.string(), std::string::npos) + ": " + ec.message());
    const fs::path full_canonical = fs::weakly_canonical(full, ec);
    if (ec) path_node.fail("cannot resolve " + json_quoted(full.string(), std::string::npos) + ": " + ec.message());
    if (!path_within(base_canonical, full_canonical)) {
        path_node.fail("the path " + json_quoted(text, std::string::npos) + " leaves the scene file's folder through a symbolic link (it resolves to " +
                       json_quoted(full_canonical.string(), std::string::npos) + ")");
    }
    const fs::file_status status = fs::status(full_canonical, ec);
    if (!fs::exists(status)) path_node.fail("no such file: " + json_quoted(text, std::string::npos) + " (looked for " + json_quoted(full.string(), std::string::npos) + ")");
    if (!fs::is_regular_file(status)) path_node.fail(json_quoted(text, std::string::npos) + " is not a regular file");

    const std::string display =
        ctx.file.empty() ? rel.generic_string() : (fs::path(ctx.file).parent_path() / rel).generic_string();
    Result<Mesh> mesh = load_obj(full_canonical, normals, display, ctx.limits);
    if (!mesh) throw Failure{mesh.error()};  // the OBJ's own file and line, as they are
    return std::move(mesh).value();
}

Mesh read_polygons_mesh(const Fields& f) {
    const Node& mesh_node = f.node();
    const Node pos_node = f.required("positions", "an array of [x, y, z]");
    pos_node.expect_array(1, std::numeric_limits<std::uint32_t>::max(), "a non-empty array of [x, y, z] positions");
    check_mesh_size(pos_node, 0, pos_node.value().size(), "the mesh");
    std::vector<glm::vec3> positions;
    positions.reserve(pos_node.value().size());
    for (std::size_t i = 0; i < pos_node.value().size(); ++i) positions.push_back(read_vec3(pos_node.element(i)));

    std::vector<glm::vec3> vertex_normals;
    const std::optional<Node> normals_node = f.get("vertex_normals");
    if (normals_node) {
        if (!normals_node->value().is_array() || normals_node->value().size() != positions.size()) {
            normals_node->fail("expected an array of " + std::to_string(positions.size()) +
                               " [x, y, z] normals (one per position), got " + describe(normals_node->value()));
        }
        vertex_normals.reserve(positions.size());
        for (std::size_t i = 0; i < positions.size(); ++i) vertex_normals.push_back(read_vec3(normals_node->element(i)));
    }
    if (!normals_node && f.has("normals") && f.node().value()["normals"] == "file") {
        mesh_node.fail_at("normals", "normals \"file\" needs \"vertex_normals\" (one [x, y, z] per position)");
    }
    const NormalOption option = normals_node
        ? read_normals(f, "polygons", {"file", "average", "area", "angle", "face"}, "file")
        : read_normals(f, "polygons", {"average", "area", "angle", "face"}, "average");
    if (normals_node && option != NormalOption::file) {
        mesh_node.fail_at("normals", "\"vertex_normals\" are given, so normals must be \"file\" (or leave out vertex_normals)");
    }

    const Node poly_node = f.required("polygons", "an array of polygons, each a list of position indices");
    poly_node.expect_array(1, std::numeric_limits<std::uint32_t>::max(), "a non-empty array of polygons");
    check_mesh_size(poly_node, poly_node.value().size(), 0, "the mesh");
    std::vector<std::vector<std::uint32_t>> polygons;
    polygons.reserve(poly_node.value().size());
    const auto last_index = static_cast<long long>(positions.size()) - 1;
    for (std::size_t i = 0; i < poly_node.value().size(); ++i) {
        const Node p = poly_node.element(i);
        p.expect_array(3, std::numeric_limits<std::uint32_t>::max(), "an array of at least 3 position indices");
        std::vector<std::uint32_t> corners;
        corners.reserve(p.value().size());
        for (std::size_t k = 0; k < p.value().size(); ++k) {
            corners.push_back(static_cast<std::uint32_t>(
                read_integer(p.element(k), 0, last_index, "a position index")));
        }
        polygons.push_back(std::move(corners));
    }
    Result<Mesh> mesh = make_polygons(positions, option == NormalOption::file ? vertex_normals : std::vector<glm::vec3>{},
                                      polygons, option, mesh_node.context().file, mesh_node.pointer());
    if (!mesh) throw Failure{mesh.error()};
    return std::move(mesh).value();
}

Mesh read_mesh(const Node& node) {
    if (!node.value().is_object()) node.fail("expected an object with a \"type\", got " + describe(node.value()));
    const std::initializer_list<const char*> kTypes = {"gaussian", "deck-triangle", "sphere", "obj", "polygons"};
    if (!node.value().contains("type")) {
        // A misspelt key ("typ") is the likelier mistake: report it against every mesh key first.
        const Fields any(node, {"type", "size", "normals", "slices", "stacks", "radius", "path", "positions",
                                "vertex_normals", "polygons"});
        node.fail_at("type", "missing required key \"type\" (one of " + join(kTypes, "\"") + ")");
    }
    const Node type_node = node.member("type");
    const std::string type = read_string(type_node);

    if (type == "gaussian") {
        const Fields f(node, {"type", "size", "normals"});
        int size = 40;
        std::optional<Node> size_node = f.get("size");
        if (size_node) size = read_int(*size_node, kMinGaussianSize, kMaxGaussianSize);
        const auto cells = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
        const auto points = static_cast<std::size_t>(size + 1) * static_cast<std::size_t>(size + 1);
        check_mesh_size(size_node ? *size_node : node, 2 * cells, points, ("a Gaussian of size " + std::to_string(size)).c_str());
        const NormalOption normals = read_normals(
            f, "gaussian", {"deck-vertex", "deck-face", "analytic", "average", "area", "angle", "face"}, "deck-vertex");
        return make_gaussian(size, normals);
    }
    if (type == "deck-triangle") {
        const Fields f(node, {"type"});
        return make_deck_triangle();
    }
    if (type == "sphere") {
        const Fields f(node, {"type", "slices", "stacks", "radius", "normals"});
        int slices = 32;
        int stacks = 16;
        float radius = 1.0f;
        if (auto n = f.get("slices")) slices = read_int(*n, kMinSphereSlices, kMaxSphereSlices);
        if (auto n = f.get("stacks")) stacks = read_int(*n, kMinSphereStacks, kMaxSphereStacks);
        if (auto n = f.get("radius")) radius = read_float(*n, kPositive);
        const auto slices_z = static_cast<std::size_t>(slices), rings = static_cast<std::size_t>(stacks - 1);
        check_mesh_size(node, 2 * slices_z * rings, 2 + slices_z * rings,
                        ("a sphere of " + std::to_string(slices) + " slices and " + std::to_string(stacks) + " stacks").c_str());
        const NormalOption normals = read_normals(f, "sphere", {"analytic", "average", "area", "angle", "face"}, "analytic");
        return make_sphere(slices, stacks, radius, normals);
    }
    if (type == "obj") {
        const Fields f(node, {"type", "path", "normals"});
        const NormalOption normals = read_normals(f, "obj", {"file", "average", "area", "angle", "face"}, "file");
        return read_obj_mesh(f, normals);
    }
    if (type == "polygons") {
        const Fields f(node, {"type", "positions", "vertex_normals", "polygons", "normals"});
        return read_polygons_mesh(f);
    }
    type_node.fail("expected one of " + join(kTypes, "\"") + ", got " + json_quoted(type));
}

// --- The whole scene -----------------------------------------------------------------------------

Scene read_scene(const Node& root) {
    const Fields f(root, {"name", "viewport", "clear_color", "depth_test", "normalize", "camera", "lights",
                          "light_model", "material", "mesh", "shading"});
    const Node mesh_node = f.required("mesh", "the surface to draw");

    Scene scene;
    if (auto n = f.get("name")) {
        scene.name = read_string(*n);
    } else {
        scene.name = fs::path(root.context().file).stem().string();
        if (scene.name.empty()) scene.name = "scene";
    }
    scene.viewport = Viewport{0, 0, 800, 800, 0.0f, 1.0f};
    if (auto n = f.get("viewport")) scene.viewport = read_viewport(*n);
    if (auto n = f.get("clear_color")) scene.clear_color = read_color(*n, kUnit);
    if (auto n = f.get("depth_test")) scene.depth_test = read_bool(*n);
    if (auto n = f.get("normalize")) scene.normalize = read_bool(*n);

    const std::optional<Node> camera_node = f.get("camera");
    scene.camera = read_camera(camera_node);
    if (camera_node && !finite(scene.camera.projection(scene.viewport))) {
        camera_node->fail_at(scene.camera.perspective ? "perspective" : "ortho",
                             "the projection matrix is not finite in float (the volume is too thin or too large)");
    }

    scene.lights = read_lights(f.get("lights"), scene.camera.modelview());
    if (auto n = f.get("light_model")) scene.light_model = read_light_model(*n);
    if (auto n = f.get("material")) scene.material = read_material(*n);
    if (auto n = f.get("shading")) scene.shading = read_shading(*n);
    scene.mesh = read_mesh(mesh_node);
    return scene;
}

InputError unexpected(const std::string& file, const char* what) {
    return InputError{file, "", std::string("unexpected error while reading the scene: ") + what};
}

std::string size_text(std::uintmax_t bytes) { return std::to_string(bytes) + " bytes"; }
// "64 MiB" (whole MiB; other sizes in bytes).
std::string mib_text(std::uintmax_t bytes) {
    if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    return size_text(bytes);
}

}  // namespace

Result<Scene> parse_scene(const std::string& text, const std::string& file, const fs::path& base_dir,
                          const Limits& limits) {
    try {
        if (text.size() > limits.max_scene_file_bytes) {
            return InputError{file, "", "the scene is " + size_text(text.size()) + "; the limit is " +
                                            mib_text(limits.max_scene_file_bytes) + " (" + size_text(limits.max_scene_file_bytes) +
                                            "; --max-file-mib raises it)"};
        }
        const json root = parse_json(text, file, limits);
        const Context ctx{file, base_dir, limits};
        return read_scene(Node(root, "", ctx));
    } catch (Failure& failure) {
        return std::move(failure.error);
    } catch (const std::bad_alloc&) {
        return InputError{file, "", "out of memory while reading the scene"};
    } catch (const std::exception& e) {
        return unexpected(file, e.what());
    } catch (...) {
        return unexpected(file, "unknown exception");
    }
}

Result<Scene> load_scene(const fs::path& path, const Limits& limits) {
    const std::string file = path.string();
    try {
        std::error_code ec;
        const fs::file_status status = fs::status(path, ec);
        if (!fs::exists(status)) {
            return InputError{file, "", "cannot open the scene file: no such file"};
        }
        if (fs::is_directory(status)) return InputError{file, "", "is a directory, not a scene file"};
        if (fs::is_regular_file(status)) {
            const std::uintmax_t size = fs::file_size(path, ec);
            if (!ec && size > limits.max_scene_file_bytes) {
                return InputError{file, "", "the scene file is " + size_text(size) + "; the limit is " +
                                                mib_text(limits.max_scene_file_bytes) + " (" + size_text(limits.max_scene_file_bytes) +
                                                "; --max-file-mib raises it)"};
            }
        }
        errno = 0;
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            const int err = errno;
            return InputError{file, "", "cannot open the scene file: " +
                                            (err != 0 ? std::generic_category().message(err) : std::string("open failed"))};
        }
        // Read in chunks so that a file growing under us (or a device) cannot pass the cap.
        std::string text;
        std::vector<char> chunk(1 << 16);
        while (in) {
            in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
            text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
            if (text.size() > limits.max_scene_file_bytes) {
                return InputError{file, "", "the scene file is larger than the limit of " + mib_text(limits.max_scene_file_bytes) +
                                                " (" + size_text(limits.max_scene_file_bytes) + "; --max-file-mib raises it)"};
            }
        }
        if (in.bad()) return InputError{file, "", "read error on the scene file"};
        const fs::path folder = path.parent_path();
        return parse_scene(text, file, folder.empty() ? fs::path(".") : folder, limits);
    } catch (const std::bad_alloc&) {
        return InputError{file, "", "out of memory while reading the scene file"};
    } catch (const std::exception& e) {
        return unexpected(file, e.what());
    } catch (...) {
        return unexpected(file, "unknown exception");
    }
}

}  // namespace shadestep
