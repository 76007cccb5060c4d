#include "cli_reference.hpp"

#include "png.hpp"
#include "shadestep/gl_plan.hpp"

#include <sys/wait.h>
#include <spawn.h>
#include <unistd.h>
#include <fcntl.h>

#include <atomic>
#include <fstream>
#include <sstream>

extern char** environ;

namespace shadestep::view {

Result<std::string> cli_gl_method(const Scene& scene) {
    const Result<GlMethod> method = gl_method_for(scene);
    if (!method) return method.error();
    return std::string(to_string(*method));
}

namespace {

// Run argv, stderr to a file; returns the exit status (-1: could not start).
int run(const std::vector<std::string>& args, const std::filesystem::path& err_file) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return -1;
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string first_line(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    return line;
}

// Put the scene's OBJ file (if it has one) under `dir` at its relative path. The session's
// reader accepted the path already: relative, without "..", inside base_dir. True, or why not.
Result<bool> place_obj(const nlohmann::json& doc, const std::filesystem::path& base_dir, const std::filesystem::path& dir) {
    if (!doc.is_object() || !doc.contains("mesh") || !doc["mesh"].is_object()) return true;
    const nlohmann::json& mesh = doc["mesh"];
    if (mesh.value("type", "") != "obj" || !mesh.contains("path") || !mesh["path"].is_string()) return true;
    const std::filesystem::path rel(mesh["path"].get<std::string>());
    if (rel.empty() || rel.is_absolute() || rel.has_root_name()) return reason_only("the OBJ path " + rel.string() + " is not relative");
    for (const auto& part : rel) {
        if (part == "..") return reason_only("the OBJ path " + rel.string() + " leaves the scene's folder");
    }
    const std::filesystem::path from = (base_dir.empty() ? std::filesystem::path(".") : base_dir) / rel;
    const std::filesystem::path to = dir / rel;
    std::error_code ec;
    std::filesystem::create_directories(to.parent_path(), ec);
    if (ec) return reason_only("cannot prepare the OBJ for the OpenGL reference: " + ec.message());
    std::filesystem::create_hard_link(from, to, ec);
    if (ec) {
        ec.clear();
        std::filesystem::copy_file(from, to, ec);
        if (ec) return reason_only("cannot copy " + from.string() + " for the OpenGL reference: " + ec.message());
    }
    return true;
}

}  // namespace

ui::ReferenceRenderer cli_reference_renderer(const std::filesystem::path& cli) {
    auto counter = std::make_shared<std::atomic<int>>(0);
    return [cli, counter](const nlohmann::json& doc, const Scene& scene, const std::filesystem::path& base_dir) {
        ui::ReferenceImage out;
        const Result<std::string> gl_method = cli_gl_method(scene);
        if (!gl_method) {
            out.reason = gl_method.error().reason;
            return out;
        }
        const std::string& method = *gl_method;
        out.label = method;
        std::error_code ec;
        if (!std::filesystem::is_regular_file(cli, ec)) {
            out.reason = "the CLI " + cli.string() + " was not found";
            return out;
        }
        // A private folder (mkdtemp: unpredictable name, mode 0700) so nothing in a shared /tmp can
        // be pre-placed or symlinked where the scratch files go.
        std::string dir = (std::filesystem::temp_directory_path(ec) / "shadestep-view-XXXXXX").string();
        if (::mkdtemp(dir.data()) == nullptr) {
            out.reason = "cannot create a temporary folder for the OpenGL reference";
            return out;
        }
        const std::string stem = "reference-" + std::to_string(++*counter);
        const std::filesystem::path scene_file = std::filesystem::path(dir) / (stem + ".json"),
                                    png = std::filesystem::path(dir) / (stem + ".png"),
                                    err = std::filesystem::path(dir) / (stem + ".err");
        {
            std::ofstream f(scene_file, std::ios::binary);
            f << doc.dump();
        }
        // An OBJ mesh is named relative to the scene file's folder: give the temporary copy the
        // same file at the same relative path (a hard link, or a copy across file systems).
        if (const Result<bool> placed = place_obj(doc, base_dir, dir); !placed) {
            out.reason = placed.error().reason;
            std::filesystem::remove_all(dir, ec);
            return out;
        }
        const int rc = run({cli.string(), "render", scene_file.string(), "--method", method, "-o", png.string()}, err);
        if (rc != 0) {
            const std::string line = first_line(err);
            out.reason = "shadestep render --method " + method + " failed" + (line.empty() ? "" : ": " + line);
        } else {
            Result<Framebuffer> image = io::read_png(png);
            if (image) out.image = std::make_shared<const Framebuffer>(std::move(*image));
            else out.reason = image.error().message();
        }
        std::filesystem::remove_all(dir, ec);
        return out;
    };
}

}  // namespace shadestep::view
