// Strict JSON reading shared by the scene reader (scene_io.cpp) and the lesson reader
// (lesson_read.cpp). Internal to the core: not installed with the public headers.
//
// Two stages. (1) parse(): a SAX handler builds the nlohmann DOM while tracking the JSON pointer
// of the value being read, so that syntax errors come back as "LINE:COL" and the errors nlohmann
// raises on valid syntax (a number too large for a double, a duplicate key, excessive nesting, an
// array over its limit) come back at their JSON pointer. (2) Node and Fields: a small walker that
// reads the DOM against a format. Every value visited carries its pointer, every object lists
// its allowed keys (an unknown one is an error with a "did you mean"), and the scalar readers
// check type and range. Errors are thrown as Failure; each reader's entry point catches it and
// returns its Result, so no exception leaves the core.
#pragma once

#include "shadestep/error.hpp"
#include "shadestep/limits.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace shadestep::strict_json {

using json = nlohmann::json;

// Thrown by everything below; caught at the readers' entry points.
struct Failure {
    InputError error;
};

// --- Text for messages ---------------------------------------------------------------------------

// RFC 6901: "~" -> "~0", "/" -> "~1".
std::string pointer_token(std::string_view key);
// Shortest text that reads back as the same double ("0.1", "128", "1e+300").
std::string number_text(double v);
// A JSON string for a message: quoted, escaped, cut after `max_bytes` bytes at a code point
// boundary with "..." (pass std::string::npos for file paths: never cut).
std::string json_quoted(const std::string& s, std::size_t max_bytes = 40);
// What was found, for "expected X, got Y".
std::string describe(const json& v);
// "a, b, c" with each name between `quote`s.
std::string join(std::initializer_list<const char*> names, const char* quote);
// "LINE:COL" (1-based; columns count UTF-8 code points; a UTF-8 BOM is not a column) of byte
// `index` of `text`.
std::string line_column(const std::string& text, std::size_t index);

// --- Stage 1: text -> DOM ---------------------------------------------------------------------

struct ParseLimits {
    std::size_t max_nesting = 64;
    // No array may hold more values; checked while the document is built, so a huge array stops
    // early instead of filling memory. `array_limit_reason` ends the message ("the limit is ...").
    std::size_t max_array = std::numeric_limits<std::size_t>::max();
    std::string array_limit_reason;
};

// Strict JSON (no comments, no trailing commas), duplicate keys refused. Throws Failure.
json parse(const std::string& text, const std::string& file, const ParseLimits& limits = {});

// --- Stage 2: the walker --------------------------------------------------------------------

// What every value of one document shares.
struct Context {
    std::string file;                 // for messages
    std::filesystem::path base_dir;   // relative paths resolve here
    Limits limits;
};

// One JSON value and its JSON pointer.
class Node {
public:
    Node(const json& value, std::string pointer, const Context& ctx)
        : value_(&value), pointer_(std::move(pointer)), ctx_(&ctx) {}

    const json& value() const { return *value_; }
    const std::string& pointer() const { return pointer_; }
    const Context& context() const { return *ctx_; }
    const std::string& file() const { return ctx_->file; }

    [[noreturn]] void fail(const std::string& reason) const;
    // An error about a key of this object, present or not (a default took part in a check).
    [[noreturn]] void fail_at(std::string_view key, const std::string& reason) const;

    // Callers check the index / key exists first.
    Node element(std::size_t i) const;
    Node member(const std::string& key) const;

    // Arrays: check the type and the length; the message names what the elements should be.
    void expect_array(std::size_t min, std::size_t max, const std::string& what) const;

private:
    const json* value_;
    std::string pointer_;
    const Context* ctx_;
};

// An object's members, every key checked against the allowed list up front.
class Fields {
public:
    Fields(const Node& node, std::initializer_list<const char*> allowed);

    const Node& node() const { return node_; }
    bool has(const char* key) const { return node_.value().contains(key); }
    std::optional<Node> get(const char* key) const;
    // `what` says what the key holds, for the "missing required key" message.
    Node required(const char* key, const std::string& what) const;

private:
    Node node_;
};

// --- Scalars ---------------------------------------------------------------------------------

bool read_bool(const Node& n);
std::string read_string(const Node& n);
// An integer in [lo, hi]; 800.0 reads as 800, 800.5 does not. `what` names it in the message.
long long read_integer(const Node& n, long long lo, long long hi, const std::string& what = "an integer");
// Any finite number, as a double.
double read_number(const Node& n);

// A string naming one of `names`, parsed by `parse`.
template <class E>
E read_enum(const Node& n, bool (*parse)(const std::string&, E*), std::initializer_list<const char*> names) {
    const std::string expected = "expected one of " + join(names, "\"");
    if (!n.value().is_string()) n.fail(expected + ", got " + describe(n.value()));
    const std::string& s = n.value().get_ref<const std::string&>();
    E out{};
    if (!parse(s, &out)) n.fail(expected + ", got " + json_quoted(s));
    return out;
}

// --- Files --------------------------------------------------------------------------------

// The whole file as text, or an InputError naming `path`: missing, a directory, unreadable, or
// larger than `max_bytes` (checked on the size before reading, and again while reading, so a file
// growing underneath cannot pass it). `noun` is "scene" or "lesson"; `limit_text` says the limit
// and how to raise it ("64 MiB (67108864 bytes; --max-file-mib raises it)").
Result<std::string> read_text_file(const std::filesystem::path& path, const char* noun, std::uintmax_t max_bytes,
                                   const std::string& limit_text);

}  // namespace shadestep::strict_json
