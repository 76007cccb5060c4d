#include "export_manifest.hpp"

#include "shadestep/json_file.hpp"

#include <algorithm>
#include <tuple>

namespace fs = std::filesystem;

namespace shadestep::cli {

namespace {

constexpr const char* kFormat = "shadestep-export";
constexpr int kVersion = 1;

// A string member of `o` at `place`, or the error naming it.
Result<std::string> text_at(const nlohmann::json& o, const char* key, const std::string& file, const std::string& place) {
    const auto it = o.find(key);
    if (it == o.end() || !it->is_string()) return InputError{file, place + "/" + key, "expected a string"};
    return it->get<std::string>();
}
Result<int> int_at(const nlohmann::json& o, const char* key, const std::string& file, const std::string& place) {
    const auto it = o.find(key);
    if (it == o.end() || !it->is_number_integer() || it->get<long long>() < -1 || it->get<long long>() > 100000)
        return InputError{file, place + "/" + key, "expected an integer from -1 to 100000"};
    return int(it->get<long long>());
}

Result<ManifestEntry> entry_from(const nlohmann::json& e, const std::string& file, const std::string& place) {
    if (!e.is_object()) return InputError{file, place, "expected an object"};
    ManifestEntry m;
    for (auto [key, out] : {std::pair{"lesson", &m.lesson}, {"kind", &m.kind}, {"lang", &m.lang}, {"html", &m.html}, {"tex", &m.tex}}) {
        Result<std::string> s = text_at(e, key, file, place);
        if (!s) return s.error();
        *out = std::move(*s);
    }
    Result<int> step = int_at(e, "step", file, place), order = int_at(e, "order", file, place);
    if (!step) return step.error();
    if (!order) return order.error();
    m.step = *step;
    m.order = *order;
    if (const auto f = e.find("frame"); f != e.end()) {
        if (!f->is_object()) return InputError{file, place + "/frame", "expected an object"};
        BeamerFrame b;
        b.lesson = m.lesson;
        for (auto [key, out] : {std::pair{"lesson_title", &b.lesson_title}, {"title", &b.title}, {"figure", &b.figure}, {"caption", &b.caption}}) {
            Result<std::string> s = text_at(*f, key, file, place + "/frame");
            if (!s) return s.error();
            *out = std::move(*s);
        }
        if (const auto d = f->find("description"); d != f->end()) {  // manifests written before it have none
            if (!d->is_string()) return InputError{file, place + "/frame/description", "expected a string"};
            b.description = d->get<std::string>();
        }
        m.frame = std::move(b);
    }
    return m;
}

auto sort_key(const ManifestEntry& e) {
    return std::make_tuple(e.lesson != "deck", e.lesson, e.step, !e.kind.empty(), e.order, e.kind);
}
bool same_key(const ManifestEntry& a, const ManifestEntry& b) {
    return a.lesson == b.lesson && a.step == b.step && a.kind == b.kind;
}

}  // namespace

Result<std::vector<ManifestEntry>> read_manifest(const fs::path& folder) {
    const fs::path path = folder / kManifestName;
    std::error_code ec;
    if (!fs::exists(path, ec)) return std::vector<ManifestEntry>{};
    Result<nlohmann::json> doc = read_json_object_file(path, "shadestep export manifest");
    if (!doc) return doc.error();
    const std::string file = path.string();
    const auto fmt = doc->find("format");
    if (fmt == doc->end() || *fmt != kFormat) return InputError{file, "/format", std::string("expected \"") + kFormat + "\" (not shadestep's export manifest)"};
    const auto ver = doc->find("version");
    if (ver == doc->end() || *ver != kVersion) return InputError{file, "/version", "expected 1"};
    const auto list = doc->find("entries");
    if (list == doc->end() || !list->is_array()) return InputError{file, "/entries", "expected an array"};
    std::vector<ManifestEntry> out;
    for (std::size_t i = 0; i < list->size(); ++i) {
        Result<ManifestEntry> e = entry_from((*list)[i], file, "/entries/" + std::to_string(i));
        if (!e) return e.error();
        out.push_back(std::move(*e));
    }
    return out;
}

std::vector<ManifestEntry> merge_manifest(std::vector<ManifestEntry> old, const std::vector<ManifestScope>& scopes,
                                          std::vector<ManifestEntry> fresh) {
    const auto replaced = [&](const ManifestEntry& e) {
        for (const ManifestScope& s : scopes)
            if (e.lesson == s.lesson && (s.step == 0 || (e.step == s.step && (s.kind.empty() || e.kind == s.kind)))) return true;
        for (const ManifestEntry& f : fresh)
            if (same_key(e, f)) return true;
        return false;
    };
    old.erase(std::remove_if(old.begin(), old.end(), replaced), old.end());
    for (ManifestEntry& f : fresh) old.push_back(std::move(f));
    std::stable_sort(old.begin(), old.end(), [](const ManifestEntry& a, const ManifestEntry& b) { return sort_key(a) < sort_key(b); });
    return old;
}

std::string manifest_json(const std::vector<ManifestEntry>& entries) {
    nlohmann::json list = nlohmann::json::array();
    for (const ManifestEntry& e : entries) {
        nlohmann::json o{{"lesson", e.lesson}, {"step", e.step}, {"kind", e.kind}, {"order", e.order},
                         {"lang", e.lang}, {"html", e.html}, {"tex", e.tex}};
        if (e.frame)
            o["frame"] = {{"lesson_title", e.frame->lesson_title}, {"title", e.frame->title},
                          {"figure", e.frame->figure}, {"caption", e.frame->caption},
                          {"description", e.frame->description}};
        list.push_back(std::move(o));
    }
    const nlohmann::json doc{{"format", kFormat}, {"version", kVersion}, {"entries", std::move(list)}};
    return doc.dump(1) + "\n";
}

std::vector<BeamerFrame> manifest_frames(const std::vector<ManifestEntry>& entries, const std::string& lang) {
    std::vector<BeamerFrame> out;
    const ManifestEntry* last = nullptr;  // the step whose frame is out
    for (const ManifestEntry& e : entries) {
        if (!e.frame || e.lang != lang) continue;
        if (last && last->lesson == e.lesson && last->step == e.step) continue;
        out.push_back(*e.frame);
        last = &e;
    }
    return out;
}

}  // namespace shadestep::cli
