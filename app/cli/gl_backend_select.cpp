#include "gl_backend_select.hpp"

#include "export.hpp"  // fail(): the CLI's one way to report bad input

#include "shadestep/gl/headless_context.hpp"
#include "shadestep/ui/paths.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <unistd.h>

#if !defined(SHADESTEP_GL_BUILT) || !defined(SHADESTEP_GL_DEFAULT)
#error "app/CMakeLists.txt defines SHADESTEP_GL_BUILT (e.g. \"osmesa,egl\") and SHADESTEP_GL_DEFAULT"
#endif

namespace shadestep::cli {

std::vector<std::string> built_gl_backends() {
    std::vector<std::string> out;
    std::istringstream list(SHADESTEP_GL_BUILT);
    for (std::string name; std::getline(list, name, ',');)
        if (!name.empty()) out.push_back(name);
    return out;
}

std::string cli_name_for(const std::string& backend) {
    return backend == SHADESTEP_GL_DEFAULT ? std::string("shadestep") : "shadestep-" + backend;
}

std::optional<int> follow_gl_choice(int argc, char** argv) {
    const char* value = std::getenv("SHADESTEP_GL");
    if (value == nullptr || *value == 0 || std::strcmp(value, gl::backend_name()) == 0) return std::nullopt;
    const std::vector<std::string> built = built_gl_backends();
    std::string names;
    for (const std::string& b : built) names += (names.empty() ? "" : ", ") + b;
    bool known = false;
    for (const std::string& b : built) known = known || b == value;
    if (!known) {
        const bool exists = std::strcmp(value, "osmesa") == 0 || std::strcmp(value, "egl") == 0;
        return fail(std::string("SHADESTEP_GL=") + value +
                    (exists ? ": this build has no such backend" : ": not a backend (osmesa | egl)") +
                    "; this build has " + names);
    }
    const std::string sibling = (ui::executable_dir() / cli_name_for(value)).string();
    std::vector<char*> args;
    std::string name = sibling;
    args.push_back(name.data());
    for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    ::execv(sibling.c_str(), args.data());
    const int error = errno;  // before anything else can change it
    fail(std::string("SHADESTEP_GL=") + value + ": cannot start " + sibling + ": " + std::strerror(error));
    return 1;  // not bad input: the sibling executable could not start
}

}  // namespace shadestep::cli
