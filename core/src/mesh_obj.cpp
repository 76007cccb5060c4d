// Wavefront OBJ: a strict line-by-line pre-scan (tinyobjloader reads bad numbers as 0 and
// accepts indices that point nowhere), then tinyobjloader with triangulation off.
#include "shadestep/mesh.hpp"
#include "shadestep/float_chars.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace shadestep {

namespace {

// --- Reading the file -------------------------------------------------------------------------

std::string mib(std::uintmax_t bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

// The file's text, or why it cannot be read (reason only: the caller names the file).
Result<std::string> read_text(const std::filesystem::path& path, std::uintmax_t max_bytes) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) return reason_only("file not found");
    if (std::filesystem::is_directory(status)) return reason_only("is a directory, not an OBJ file");
    if (!std::filesystem::is_regular_file(status)) return reason_only("is not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) return reason_only("cannot read the file (" + ec.message() + ")");
    if (size > max_bytes) {
        return reason_only("the file is " + mib(size) + "; OBJ files are limited to " + mib(max_bytes) +
                           " (--max-file-mib raises it)");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) return reason_only("cannot open the file for reading");
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.gcount() != static_cast<std::streamsize>(size)) return reason_only("cannot read the whole file");
    if (in.peek() != std::char_traits<char>::eof()) return reason_only("the file changed while it was being read");
    return text;
}

// --- Lines and tokens -------------------------------------------------------------------------

// Calls fn(line) for every line as tinyobjloader's safeGetline splits them: "\n", "\r\n" or a
// lone "\r" ends a line; a last line without an ending counts. Stops when fn returns false.
template <class Fn>
void for_each_line(std::string_view text, Fn&& fn) {
    std::size_t start = 0;
    for (std::size_t k = 0; k < text.size(); ++k) {
        if (text[k] != '\n' && text[k] != '\r') continue;
        if (!fn(text.substr(start, k - start))) return;
        if (text[k] == '\r' && k + 1 < text.size() && text[k + 1] == '\n') ++k;
        start = k + 1;
    }
    if (start < text.size()) fn(text.substr(start));
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Next token separated by spaces/tabs (as tinyobjloader separates them); empty at the end.
std::string_view next_token(std::string_view* rest) {
    std::size_t k = 0;
    while (k < rest->size() && is_space((*rest)[k])) ++k;
    std::size_t e = k;
    while (e < rest->size() && !is_space((*rest)[e])) ++e;
    const std::string_view token = rest->substr(k, e - k);
    rest->remove_prefix(e);
    return token;
}

std::string quoted(std::string_view s) {
    constexpr std::size_t kShown = 40;
    std::string out = "'";
    out += s.substr(0, kShown);
    if (s.size() > kShown) out += "...";
    return out + "'";
}

// A whole token as a finite float-range number, or why not (reason only); `what` names it in the reason.
Result<double> parse_number(std::string_view token, const std::string& what) {
    std::string_view digits = token;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = chars::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) return reason_only(what + " " + quoted(token) + " is out of range for a float");
    if (ec != std::errc() || end != digits.data() + digits.size()) {
        return reason_only(what + " " + quoted(token) + " is not a number");
    }
    if (std::isnan(value)) return reason_only(what + " is NaN; coordinates must be finite numbers");
    if (!std::isfinite(value) || std::fabs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
        return reason_only(what + " " + quoted(token) + " is infinite or out of range for a float");
    }
    return value;
}

// Counts of the elements an index can refer to.
struct ElementCounts {
    std::size_t v = 0, vt = 0, vn = 0;
};

// An element kind's name, singular and plural, for messages.
struct Element {
    const char* one;
    const char* many;
    const char* count(std::size_t n) const { return n == 1 ? one : many; }
};
constexpr Element kVertex{"vertex", "vertices"}, kTexcoord{"texture coordinate", "texture coordinates"},
    kNormal{"normal", "normals"};

// One index field of a face/line/point corner: non-zero integer, in range, negative = relative
// to the elements defined before this line. Positive indices may refer forward (tinyobjloader
// resolves them against the whole file).
// True, or why not (reason only).
Result<bool> check_index(std::string_view field, const Element& kind, std::size_t before_line, std::size_t in_file,
                         const std::string& corner) {
    const char* element = kind.one;
    if (field.empty()) return reason_only(std::string("missing ") + element + " index in " + corner);
    std::string_view digits = field;
    if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
    long long index = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (ec != std::errc() || end != digits.data() + digits.size()) {
        return reason_only(std::string(element) + " index " + quoted(field) + " in " + corner + " is not a valid integer");
    }
    if (index == 0) {
        return reason_only(std::string(element) + " index 0 in " + corner +
                           ": OBJ indices start at 1 (negative ones count back from this line)");
    }
    if (index > 0 && static_cast<unsigned long long>(index) > in_file) {
        return reason_only(std::string(element) + " index " + std::to_string(index) + " in " + corner +
                           " is out of range: the file has " + std::to_string(in_file) + " " + kind.count(in_file));
    }
    if (index < 0 && static_cast<unsigned long long>(-(index + 1)) >= before_line) {
        return reason_only(std::string("relative ") + element + " index " + std::to_string(index) + " in " + corner +
                           " is out of range: only " + std::to_string(before_line) + " " + kind.count(before_line) +
                           (before_line == 1 ? " precedes" : " precede") + " this line");
    }
    return true;
}

// Trailing comments ("v 1 2 3 # top") are blanked out on the data lines (v, vn, vt, f, l, p),
// where '#' cannot be data: tinyobjloader would read '#' as a 0 index in a face and fail.
void blank_trailing_comments(std::string* text) {
    const char* base = text->data();
    std::vector<std::pair<std::size_t, std::size_t>> spans;  // [begin, end) offsets to blank
    for_each_line(*text, [&](std::string_view line) {
        std::string_view rest = line;
        const std::string_view keyword = next_token(&rest);
        const bool data = keyword == "v" || keyword == "vn" || keyword == "vt" || keyword == "f" || keyword == "l" || keyword == "p";
        const std::size_t hash = line.find('#');
        if (data && hash != std::string_view::npos) {
            const auto begin = static_cast<std::size_t>(line.data() - base) + hash;
            spans.emplace_back(begin, static_cast<std::size_t>(line.data() - base) + line.size());
        }
        return true;
    });
    for (const auto& [begin, end] : spans) std::fill(text->begin() + static_cast<std::ptrdiff_t>(begin), text->begin() + static_cast<std::ptrdiff_t>(end), ' ');
}

// What the pre-scan learnt, to cross-check tinyobjloader's reading.
struct ScanResult {
    ElementCounts counts;
    std::vector<std::size_t> face_lines;    // line number of every face, in file order
    std::vector<std::uint32_t> face_sizes;  // its number of corners
};

// Checks one line; `total` counts the whole file, `seen_counts` the lines before this one (and
// is updated). A valid line gives its corner count when it is a face (0 otherwise); a bad one
// the reason only (the caller names the file and the line).
Result<std::uint32_t> check_line(std::string_view line, NormalOption option, const ElementCounts& total,
                                 ElementCounts* seen_counts) {
    ElementCounts& seen = *seen_counts;
    const auto fail = [](std::string reason) { return Result<std::uint32_t>(reason_only(std::move(reason))); };
    constexpr std::uint32_t kNotAFace = 0;
    if (line.find('\0') != std::string_view::npos) return fail("the line contains a NUL byte; is this a text OBJ file?");
    std::string_view rest = line;
    const std::string_view keyword = next_token(&rest);

    if (keyword == "v" || keyword == "vn") {
        // v x y z [w] or v x y z [w] r g b; vn x y z.
        const bool is_normal = keyword == "vn";
        int count = 0;
        for (std::string_view token = next_token(&rest); !token.empty(); token = next_token(&rest)) {
            ++count;
            const std::string what = std::string(is_normal ? "normal" : "vertex") + " component " + std::to_string(count);
            if (const Result<double> value = parse_number(token, what); !value) return value.error();
        }
        if (is_normal && count != 3) return fail("a normal (vn) needs exactly 3 numbers, found " + std::to_string(count));
        if (!is_normal && count != 3 && count != 4 && count != 6 && count != 7) {
            return fail("a vertex (v) needs 3 numbers x y z (optionally w, and/or r g b), found " + std::to_string(count));
        }
        (is_normal ? seen.vn : seen.v) += 1;
        return kNotAFace;
    }
    if (keyword == "vt") {  // texture coordinates are not used; only counted for index checks
        ++seen.vt;
        return kNotAFace;
    }
    if (keyword != "f" && keyword != "l" && keyword != "p") return kNotAFace;  // comments, groups, materials...

    // f/l/p corners: v, v/vt, v//vn or v/vt/vn.
    const bool is_face = keyword == "f";
    std::uint32_t corners = 0;
    bool all_have_normals = true;
    std::uint32_t first_without_normal = 0;
    for (std::string_view token = next_token(&rest); !token.empty(); token = next_token(&rest)) {
        ++corners;
        const std::string corner = "corner " + std::to_string(corners) + " (" + quoted(token) + ")";
        std::string_view fields[3];
        std::size_t n_fields = 0;
        std::string_view remaining = token;
        while (true) {
            const std::size_t slash = remaining.find('/');
            if (n_fields == 3) return fail("too many '/' in " + corner + "; expected v, v/vt, v//vn or v/vt/vn");
            fields[n_fields++] = remaining.substr(0, slash);
            if (slash == std::string_view::npos) break;
            remaining.remove_prefix(slash + 1);
        }
        if (const Result<bool> v = check_index(fields[0], kVertex, seen.v, total.v, corner); !v) return v.error();
        if (n_fields == 2 || (n_fields == 3 && !fields[1].empty())) {
            if (const Result<bool> vt = check_index(fields[1], kTexcoord, seen.vt, total.vt, corner); !vt) return vt.error();
        }
        if (n_fields == 3) {
            if (const Result<bool> vn = check_index(fields[2], kNormal, seen.vn, total.vn, corner); !vn) return vn.error();
        } else if (all_have_normals) {
            all_have_normals = false;
            first_without_normal = corners;
        }
    }
    if (!is_face) return kNotAFace;
    if (corners < 3) return fail("a face needs at least 3 corners, found " + std::to_string(corners));
    if (corners > kMaxPolygonCorners) {
        return fail("a face may have at most " + std::to_string(kMaxPolygonCorners) + " corners, found " + std::to_string(corners));
    }
    if (option == NormalOption::file && !all_have_normals) {
        return fail("normals option \"file\" needs a normal (v//vn or v/vt/vn) at every face corner; corner " +
                    std::to_string(first_without_normal) + " has none");
    }
    return corners;
}

// The strict pre-scan: what it learnt, or the first problem in the file with its line as the
// place ("line 12"); a limit passed has no line (place ""). The caller names the file.
Result<ScanResult> prescan(std::string_view text, NormalOption option, const Limits& limits) {
    // Pass 1: element totals (positive indices may refer to elements defined later), and the
    // limits, checked before anything is allocated per face or per vertex.
    ScanResult out;
    ElementCounts total;
    std::size_t faces = 0;
    for_each_line(text, [&](std::string_view line) {
        const std::string_view keyword = next_token(&line);
        if (keyword == "v") ++total.v;
        if (keyword == "vt") ++total.vt;
        if (keyword == "vn") ++total.vn;
        if (keyword == "f") ++faces;
        return true;
    });
    out.counts = total;
    if (faces > limits.max_polygons) {
        return reason_only("the file has " + std::to_string(faces) + " faces; the limit is " +
                           std::to_string(limits.max_polygons) + " polygons per mesh (--max-polygons raises it)");
    }
    if (total.v > limits.max_positions || total.vn > limits.max_positions) {
        return reason_only("the file has " + std::to_string(std::max(total.v, total.vn)) + " vertices or normals; the limit is " +
                           std::to_string(limits.max_positions) + " per mesh (--max-polygons raises it)");
    }
    out.face_lines.reserve(faces);
    out.face_sizes.reserve(faces);

    // Pass 2: every line in order, so the first problem in the file is the one reported.
    ElementCounts seen;
    std::size_t line_number = 0;
    Result<bool> scanned = true;  // false at the first bad line
    for_each_line(text, [&](std::string_view line) {
        ++line_number;
        const Result<std::uint32_t> face_corners = check_line(line, option, total, &seen);
        if (!face_corners) {
            scanned = InputError{"", "line " + std::to_string(line_number), face_corners.error().reason};
            return false;
        }
        if (*face_corners > 0) {
            out.face_lines.push_back(line_number);
            out.face_sizes.push_back(*face_corners);
        }
        return true;
    });
    if (!scanned) return scanned.error();
    return out;
}


std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ' || s.back() == '.')) s.pop_back();
    for (char& c : s) {
        if (c == '\n') c = ' ';
    }
    return s;
}

Result<Mesh> parse_obj_text(const std::string& text, NormalOption normals, const std::string& display_name, const Limits& limits);

}  // namespace

Result<Mesh> load_obj(const std::filesystem::path& path, NormalOption normals, const std::string& display_name,
                      const Limits& limits) {
    if (!normal_option_supported(MeshSource::obj, normals)) {
        return InputError{display_name, "", std::string("normals option \"") + to_string(normals) +
                                                "\" does not apply to an OBJ mesh; use average, area, angle, face or file"};
    }
    // Read the whole file (bounded).
    const Result<std::string> text = read_text(path, limits.max_obj_file_bytes);
    if (!text) return InputError{display_name, "", text.error().reason};
    return parse_obj(*text, normals, display_name, limits);
}

Result<Mesh> parse_obj(std::string_view input, NormalOption normals, const std::string& display_name, const Limits& limits) {
    const auto error = [&](std::string place, std::string reason) {
        return InputError{display_name, std::move(place), std::move(reason)};
    };
    if (!normal_option_supported(MeshSource::obj, normals)) {
        return error("", std::string("normals option \"") + to_string(normals) +
                             "\" does not apply to an OBJ mesh; use average, area, angle, face or file");
    }
    if (input.size() > limits.max_obj_file_bytes) {
        return error("", "the OBJ text is " + mib(input.size()) + "; OBJ files are limited to " + mib(limits.max_obj_file_bytes) +
                             " (--max-file-mib raises it)");
    }
    try {
        // Drop a UTF-8 byte order mark.
        if (input.starts_with("\xEF\xBB\xBF")) input.remove_prefix(3);
        std::string text(input);
        blank_trailing_comments(&text);
        return parse_obj_text(text, normals, display_name, limits);
    } catch (const std::bad_alloc&) {
        return error("", "out of memory while reading the OBJ file");
    } catch (const std::exception& e) {
        return error("", std::string("unexpected error while reading the OBJ file: ") + e.what());
    }
}

namespace {

Result<Mesh> parse_obj_text(const std::string& text, NormalOption normals, const std::string& display_name, const Limits& limits) {
    const auto error = [&](std::string place, std::string reason) {
        return InputError{display_name, std::move(place), std::move(reason)};
    };
    // Strict pre-scan: limits, numbers, indices, corner counts, normals for `file`.
    const Result<ScanResult> scanned = prescan(text, normals, limits);
    if (!scanned) return error(scanned.error().place, scanned.error().reason);
    const ScanResult& scan = *scanned;
    if (scan.face_lines.empty()) return error("", "no faces (the file has no 'f' lines)");

    // tinyobjloader, polygons kept as polygons.
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, std::string(), config)) {
        return error("", "tinyobjloader: " + trimmed(reader.Error()));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const std::size_t n_positions = attrib.vertices.size() / 3;
    const std::size_t n_normals = attrib.normals.size() / 3;
    if (n_positions != scan.counts.v || n_normals != scan.counts.vn) {
        return error("", "tinyobjloader read " + std::to_string(n_positions) + " vertices and " + std::to_string(n_normals) +
                             " normals where the pre-scan counted " + std::to_string(scan.counts.v) + " and " +
                             std::to_string(scan.counts.vn) + " (internal error)");
    }

    Mesh mesh;
    mesh.positions.resize(n_positions);
    for (std::size_t k = 0; k < n_positions; ++k) {
        mesh.positions[k] = {attrib.vertices[3 * k], attrib.vertices[3 * k + 1], attrib.vertices[3 * k + 2]};
        if (!std::isfinite(mesh.positions[k].x) || !std::isfinite(mesh.positions[k].y) || !std::isfinite(mesh.positions[k].z)) {
            return error("", "vertex " + std::to_string(k + 1) + " is out of range for a float");
        }
    }
    if (normals != NormalOption::file) {
        mesh.vertices.resize(n_positions);
        for (std::size_t k = 0; k < n_positions; ++k) mesh.vertices[k] = Vertex{static_cast<std::uint32_t>(k), glm::vec3(0, 0, 1)};
    }

    // Faces in file order (shapes follow the file's o/g order), cross-checked with the pre-scan.
    std::unordered_map<std::uint64_t, std::uint32_t> vertex_of_pair;  // (v, vn) -> vertex, for `file`
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        std::size_t offset = 0;
        for (const unsigned char corner_count : shape.mesh.num_face_vertices) {
            if (face >= scan.face_lines.size() || corner_count != scan.face_sizes[face]) {
                const std::string place = face < scan.face_lines.size() ? "line " + std::to_string(scan.face_lines[face]) : "";
                return error(place, "tinyobjloader read this face differently from the pre-scan (internal error)");
            }
            mesh.polygons.push_back(Polygon{static_cast<std::uint32_t>(mesh.indices.size()), corner_count});
            for (std::size_t k = 0; k < corner_count; ++k) {
                const tinyobj::index_t& index = shape.mesh.indices[offset + k];
                const bool bad_v = index.vertex_index < 0 || static_cast<std::size_t>(index.vertex_index) >= n_positions;
                const bool bad_vn = normals == NormalOption::file &&
                                    (index.normal_index < 0 || static_cast<std::size_t>(index.normal_index) >= n_normals);
                if (bad_v || bad_vn) {
                    return error("line " + std::to_string(scan.face_lines[face]),
                                 "tinyobjloader resolved an index out of range (internal error)");
                }
                const auto v = static_cast<std::uint32_t>(index.vertex_index);
                if (normals != NormalOption::file) {
                    mesh.indices.push_back(v);
                    continue;
                }
                const auto vn = static_cast<std::uint32_t>(index.normal_index);
                const std::uint64_t key = (static_cast<std::uint64_t>(v) << 32) | vn;
                const auto [it, inserted] = vertex_of_pair.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
                if (inserted) {
                    const glm::vec3 n(attrib.normals[3 * vn], attrib.normals[3 * vn + 1], attrib.normals[3 * vn + 2]);
                    mesh.vertices.push_back(Vertex{v, n});
                }
                mesh.indices.push_back(it->second);
            }
            offset += corner_count;
            ++face;
        }
    }
    if (face != scan.face_lines.size()) {
        return error("", "tinyobjloader read " + std::to_string(face) + " faces where the pre-scan counted " +
                             std::to_string(scan.face_lines.size()) + " (internal error)");
    }

    compute_vertex_normals(mesh, normals);  // no-op for `file`
    return mesh;
}

}  // namespace

}  // namespace shadestep
