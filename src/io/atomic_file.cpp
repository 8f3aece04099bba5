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

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool write_all(int fd, std::string_view bytes, std::string& error) {
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = errno_text("write failed");
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}

// A large output handed to the disk as it grows, so that the final fsync does not wait
// for all of it at once and dirty pages do not pile up.
constexpr uint64_t kEarlyFlushBytes = 8 << 20;

}  // namespace

AtomicFileWriter::~AtomicFileWriter() { abort(); }

bool AtomicFileWriter::open(const std::string& target, std::string& error) {
    abort();
    target_ = target;
    written_ = flushed_ = 0;
    if (target == "-") {
        fd_ = STDOUT_FILENO;
        owns_fd_ = false;
        return true;
    }
    // A device, FIFO or socket (/dev/stdout, /dev/null, a pipe) is written to, never
    // replaced: renaming over it would put a regular file where the device was.
    struct stat existing {};
    const bool exists = ::stat(target.c_str(), &existing) == 0;
    if (exists && S_ISDIR(existing.st_mode)) {
        error = "is a directory";
        return false;
    }
    if (exists && !S_ISREG(existing.st_mode)) {
        fd_ = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd_ < 0) {
            error = errno_text("cannot open");
            return false;
        }
        owns_fd_ = true;
        return true;
    }

    std::filesystem::path path(target);
    std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::string pattern = (dir / ("." + path.filename().string() + ".shrt-XXXXXX")).string();
    fd_ = ::mkstemp(pattern.data());
    if (fd_ < 0) {
        error = "cannot create a file in " + dir.string() + ": " + std::strerror(errno);
        return false;
    }
    owns_fd_ = true;
    temporary_ = pattern;
    // Keep the permissions an existing target had; new files get the usual 0666 & ~umask.
    mode_t mode;
    if (exists) {
        mode = existing.st_mode & 07777;
    } else {
        mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    (void)::fchmod(fd_, mode);  // a failed chmod is not worth losing the output
    return true;
}

bool AtomicFileWriter::write(std::string_view bytes, std::string& error) {
    if (fd_ < 0) {
        error = "write failed: not open";
        return false;
    }
    if (!write_all(fd_, bytes, error)) return false;
    written_ += bytes.size();
    if (!temporary_.empty() && written_ - flushed_ >= kEarlyFlushBytes) {
        // Only a hint: the fsync of commit() is what guarantees the bytes.
        (void)::sync_file_range(fd_, static_cast<off_t>(flushed_), static_cast<off_t>(written_ - flushed_),
                                SYNC_FILE_RANGE_WRITE);
        flushed_ = written_;
    }
    return true;
}

bool AtomicFileWriter::commit(std::string& error) {
    if (fd_ < 0) {
        error = "write failed: not open";
        return false;
    }
    bool ok = true;
    if (!temporary_.empty() && ::fsync(fd_) != 0) {
        error = errno_text("sync failed");
        ok = false;
    }
    if (owns_fd_ && ::close(fd_) != 0 && ok) {
        error = errno_text("close failed");
        ok = false;
    }
    fd_ = -1;
    if (ok && !temporary_.empty() && ::rename(temporary_.c_str(), target_.c_str()) != 0) {
        error = errno_text("cannot rename into place");
        ok = false;
    }
    if (!ok && !temporary_.empty()) ::unlink(temporary_.c_str());
    temporary_.clear();
    return ok;
}

void AtomicFileWriter::abort() {
    if (fd_ >= 0 && owns_fd_) ::close(fd_);
    fd_ = -1;
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
    temporary_.clear();
}

bool write_file_atomically(const std::string& target, std::string_view bytes, std::string& error) {
    AtomicFileWriter out;
    return out.open(target, error) && out.write(bytes, error) && out.commit(error);
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
}

}  // namespace shrt
