// JSON documents through the strict reader (shadestep/json_file.hpp).
#include "shadestep/json_file.hpp"

#include "strict_json.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <system_error>

namespace shadestep {

std::string not_json_reason(const std::filesystem::path& path, const char* what) {
    std::error_code ec;
    const std::string want = std::string("give a ") + what + " (.json)";
    if (std::filesystem::is_directory(path, ec)) return "is a folder, not a file; " + want;
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj") return std::string("is an OBJ mesh, not a ") + what + "; a scene file (.json) names it as its mesh (\"mesh\": {\"type\": \"obj\", \"path\": \"" +
                              path.filename().string() + "\"})";
    if (ext == ".png" || ext == ".pdf" || ext == ".svg") return std::string("is an image, not a ") + what + "; " + want;
    return "";
}

Result<nlohmann::json> parse_json_object(const std::string& text, const std::string& file, const char* what) {
    nlohmann::json doc;
    try {
        doc = strict_json::parse(text, file);
    } catch (const strict_json::Failure& f) {
        return f.error;
    }
    if (!doc.is_object())
        return InputError{file, "", std::string("not a ") + what + ": the file holds a JSON " + doc.type_name() + ", not an object"};
    return doc;
}

Result<nlohmann::json> read_json_object_file(const std::filesystem::path& path, const char* what, std::uintmax_t max_bytes) {
    if (const std::string reason = not_json_reason(path, what); !reason.empty()) return InputError{path.string(), "", reason};
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes)
        return InputError{path.string(), "", std::string("the ") + what + " is " + std::to_string(size) + " bytes; the limit is " +
                                                 std::to_string(max_bytes)};
    std::ifstream in(path, std::ios::binary);
    if (!in) return InputError{path.string(), "", std::string("cannot open the ") + what};
    std::ostringstream text;
    text << in.rdbuf();
    if (!in.good() && !in.eof()) return InputError{path.string(), "", std::string("cannot read the ") + what};
    return parse_json_object(text.str(), path.string(), what);
}

}  // namespace shadestep
