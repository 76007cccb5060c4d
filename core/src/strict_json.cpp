// Strict JSON reading shared by the scene and lesson readers: see strict_json.hpp.
#include "strict_json.hpp"

#include "shadestep/float_chars.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>
#include <utility>
#include <vector>

namespace shadestep::strict_json {

namespace fs = std::filesystem;

// --- Text for messages ---------------------------------------------------------------------------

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

std::string number_text(double v) {
    char buffer[64];
    const auto result = chars::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string json_quoted(const std::string& s, std::size_t max_bytes) {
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

std::string line_column(const std::string& text, std::size_t index) {
    index = std::min(index, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    std::size_t i = 0;
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0 && index >= 3) i = 3;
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

namespace {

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

// Builds the DOM, refusing duplicate keys, deep nesting and long arrays, and records where
// parsing stopped.
class StrictSax final : public nlohmann::json_sax<json> {
public:
    StrictSax(const std::string& text, const std::string& file, json* root, const ParseLimits& limits)
        : text_(text), file_(file), root_(root), limits_(limits) {}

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

    // Why the parse stopped: the error this handler found, else nlohmann's own verdict `otherwise`.
    InputError failure(const InputError& otherwise) const { return error_ ? *error_ : otherwise; }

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
            // '/' appended on its own, not "/" + token: gcc 12 -O3's false -Wrestrict (scene_io.cpp vec_text).
            out += '/';
            if (f.node->is_object()) {
                out += pointer_token(f.key);
            } else {
                // Inner frames' child is already stored (last element); the top's is the next one.
                const std::size_t index = i + 1 == frames_.size() ? f.node->size() : f.node->size() - 1;
                out += std::to_string(index);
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
    // True (and the error set) when the open array already holds max_array values.
    bool array_full() {
        if (frames_.empty() || !frames_.back().node->is_array() || frames_.back().node->size() < limits_.max_array) {
            return false;
        }
        std::string array_pointer = pending_pointer();
        array_pointer.erase(array_pointer.rfind('/'));
        std::string reason = "an array of more than " + std::to_string(limits_.max_array) + " values";
        if (!limits_.array_limit_reason.empty()) reason += "; " + limits_.array_limit_reason;
        error_ = InputError{file_, array_pointer, reason};
        return true;
    }
    bool put(json v) {
        if (array_full()) return false;
        insert(std::move(v));
        return true;
    }
    bool open(json v) {
        if (array_full()) return false;
        if (frames_.size() >= limits_.max_nesting) {
            error_ = InputError{file_, pending_pointer(),
                                "nesting deeper than " + std::to_string(limits_.max_nesting) + " levels is not allowed"};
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
    const ParseLimits& limits_;
    std::vector<Frame> frames_;
    std::optional<InputError> error_;  // the first error found (the parse stops there)
};

}  // namespace

json parse(const std::string& text, const std::string& file, const ParseLimits& limits) {
    json root;
    StrictSax sax(text, file, &root, limits);
    const bool ok = json::sax_parse(text, &sax, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false);
    if (!ok) throw Failure{sax.failure(InputError{file, "", "invalid JSON"})};
    return root;
}

// --- The walker ------------------------------------------------------------------------------

void Node::fail(const std::string& reason) const { throw Failure{InputError{ctx_->file, pointer_, reason}}; }

void Node::fail_at(std::string_view key, const std::string& reason) const {
    throw Failure{InputError{ctx_->file, pointer_ + "/" + pointer_token(key), reason}};
}

Node Node::element(std::size_t i) const { return Node((*value_)[i], pointer_ + "/" + std::to_string(i), *ctx_); }

Node Node::member(const std::string& key) const {
    return Node(value_->find(key).value(), pointer_ + "/" + pointer_token(key), *ctx_);
}

void Node::expect_array(std::size_t min, std::size_t max, const std::string& what) const {
    if (!value_->is_array() || value_->size() < min || value_->size() > max) {
        fail("expected " + what + ", got " + describe(*value_));
    }
}

Fields::Fields(const Node& node, std::initializer_list<const char*> allowed) : node_(node) {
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

std::optional<Node> Fields::get(const char* key) const {
    if (!has(key)) return std::nullopt;
    return node_.member(key);
}

Node Fields::required(const char* key, const std::string& what) const {
    if (!has(key)) node_.fail_at(key, "missing required key \"" + std::string(key) + "\" (" + what + ")");
    return node_.member(key);
}

// --- Scalars ---------------------------------------------------------------------------------

bool read_bool(const Node& n) {
    if (!n.value().is_boolean()) n.fail("expected true or false, got " + describe(n.value()));
    return n.value().get<bool>();
}

std::string read_string(const Node& n) {
    if (!n.value().is_string()) n.fail("expected a string, got " + describe(n.value()));
    return n.value().get<std::string>();
}

long long read_integer(const Node& n, long long lo, long long hi, const std::string& what) {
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
        const double d = v.get<double>();
        if (!(d >= double(lo) && d <= double(hi)) || std::floor(d) != d) n.fail(expected + ", got " + describe(v));
        value = static_cast<long long>(d);
    } else {
        n.fail(expected + ", got " + describe(v));
    }
    if (value < lo || value > hi) n.fail(expected + ", got " + describe(v));
    return value;
}

double read_number(const Node& n) {
    const json& v = n.value();
    if (!v.is_number() || !std::isfinite(v.get<double>())) n.fail("expected a finite number, got " + describe(v));
    return v.get<double>();
}

// --- Files --------------------------------------------------------------------------------

Result<std::string> read_text_file(const fs::path& path, const char* noun, std::uintmax_t max_bytes,
                                   const std::string& limit_text) {
    const std::string file = path.string();
    const std::string what = std::string("the ") + noun + " file";
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) return InputError{file, "", "cannot open " + what + ": no such file"};
    if (fs::is_directory(status)) return InputError{file, "", std::string("is a directory, not a ") + noun + " file"};
    if (fs::is_regular_file(status)) {
        const std::uintmax_t size = fs::file_size(path, ec);
        if (!ec && size > max_bytes) {
            return InputError{file, "", what + " is " + std::to_string(size) + " bytes; the limit is " + limit_text};
        }
    }
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        return InputError{file, "", "cannot open " + what + ": " +
                                        (err != 0 ? std::generic_category().message(err) : std::string("open failed"))};
    }
    // Read in chunks so that a file growing under us (or a device) cannot pass the cap.
    std::string text;
    std::vector<char> chunk(1 << 16);
    while (in) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_bytes) return InputError{file, "", what + " is larger than the limit of " + limit_text};
    }
    if (in.bad()) return InputError{file, "", "read error on " + what};
    return text;
}

}  // namespace shadestep::strict_json
