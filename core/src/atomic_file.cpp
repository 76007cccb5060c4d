#include "shadestep/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shadestep::io {
namespace fs = std::filesystem;

namespace {
InputError sys_error(const fs::path& path, const std::string& what) {
    return InputError{path.string(), "", what + ": " + std::strerror(errno)};
}
}  // namespace

Result<bool> write_file_atomic(const fs::path& path, std::string_view bytes) {
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    // The hidden temporary ".NAME.tmp.XXXXXX" beside NAME. (Appended piece by piece: GCC 12 at -O3
    // reports a false -Wrestrict for "." + std::string.)
    std::string name(".");
    name += path.filename().string();
    name += ".tmp.XXXXXX";
    std::string tmpl = (dir / name).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) return sys_error(path, "cannot create a file in " + dir.string());
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            InputError e = sys_error(path, "write failed");
            ::close(fd);
            ::unlink(tmpl.c_str());
            return e;
        }
        data += n;
        left -= std::size_t(n);
    }
    // mkstemp creates 0600; give the file the usual permissions a plain create would.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        InputError e = sys_error(path, "write failed");
        ::unlink(tmpl.c_str());
        return e;
    }
    if (::rename(tmpl.c_str(), path.c_str()) != 0) {
        InputError e = sys_error(path, "cannot replace the file");
        ::unlink(tmpl.c_str());
        return e;
    }
    return true;
}

Result<bool> check_writable_dir(const fs::path& dir) {
    std::error_code ec;
    const fs::path d = dir.empty() ? fs::path(".") : dir;
    if (!fs::exists(d, ec)) return InputError{d.string(), "", "folder does not exist"};
    if (!fs::is_directory(d, ec)) return InputError{d.string(), "", "not a folder"};
    if (::access(d.c_str(), W_OK | X_OK) != 0) return sys_error(d, "folder is not writable");
    return true;
}

}  // namespace shadestep::io
