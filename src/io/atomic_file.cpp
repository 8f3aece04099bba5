#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace shrt {
namespace {

bool write_all(int fd, std::string_view bytes, std::string& error) {
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = std::string("write failed: ") + std::strerror(errno);
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}

}  // namespace

bool write_file_atomically(const std::string& target, std::string_view bytes, std::string& error) {
    if (target == "-") return write_all(STDOUT_FILENO, bytes, error);

    // A device, FIFO or socket (/dev/stdout, /dev/null, a pipe) is written to, never
    // replaced: renaming over it would put a regular file where the device was.
    struct stat existing {};
    if (::stat(target.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
        if (S_ISDIR(existing.st_mode)) {
            error = "is a directory";
            return false;
        }
        int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0) {
            error = std::string("cannot open: ") + std::strerror(errno);
            return false;
        }
        bool ok = write_all(fd, bytes, error);
        if (::close(fd) != 0 && ok) {
            error = std::string("close failed: ") + std::strerror(errno);
            ok = false;
        }
        return ok;
    }

    std::filesystem::path path(target);
    std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::string pattern = (dir / ("." + path.filename().string() + ".shrt-XXXXXX")).string();
    int fd = ::mkstemp(pattern.data());
    if (fd < 0) {
        error = std::string("cannot create a file in ") + dir.string() + ": " + std::strerror(errno);
        return false;
    }
    // Keep the permissions an existing target had; new files get the usual 0666 & ~umask.
    struct stat st {};
    mode_t mode;
    if (::stat(target.c_str(), &st) == 0) {
        mode = st.st_mode & 07777;
    } else {
        mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    (void)::fchmod(fd, mode);  // a failed chmod is not worth losing the output
    bool ok = write_all(fd, bytes, error);
    if (ok && ::fsync(fd) != 0) {
        error = std::string("sync failed: ") + std::strerror(errno);
        ok = false;
    }
    if (::close(fd) != 0 && ok) {
        error = std::string("close failed: ") + std::strerror(errno);
        ok = false;
    }
    if (ok && ::rename(pattern.c_str(), target.c_str()) != 0) {
        error = std::string("cannot rename into place: ") + std::strerror(errno);
        ok = false;
    }
    if (!ok) ::unlink(pattern.c_str());
    return ok;
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
}

}  // namespace shrt
