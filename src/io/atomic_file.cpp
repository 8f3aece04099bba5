#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace shrt {
namespace {

constexpr size_t kWriteChunk = size_t{1} << 20;
std::atomic<AtomicWriteHook> write_hook{nullptr};

bool write_all(int fd, std::string_view bytes, const char* temp, std::string& error) {
    size_t done = 0;
    while (done < bytes.size()) {
        AtomicWriteHook hook = write_hook.load();
        if (temp && hook && !hook(temp, done)) {
            error = std::string("write failed: ") + std::strerror(ENOSPC);
            return false;
        }
        ssize_t n = ::write(fd, bytes.data() + done, std::min(bytes.size() - done, kWriteChunk));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = std::string("write failed: ") + std::strerror(errno);
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}

// Temporary files in progress, for the signal handler: a fixed table of pointers to their
// paths, so that the handler only reads memory that is always there, and calls nothing
// but unlink (async-signal-safe). A slot is filled and emptied with the signals blocked in
// the writing thread; shrt writes its outputs from one thread. An output with many files
// (a document and the images copied beside it) holds one slot per file until it commits.
constexpr int kSlots = 1 << 14;
std::atomic<char*> slots[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// What each signal did before shrt's handler took it over (SIG_DFL for the command line;
// a fuzzer's or an embedding program's own handler otherwise): after the temporary files
// are gone, that disposition is restored and the signal raised again, so it does what it
// would have done (the default ends the process by that signal).
struct sigaction previous[NSIG];

extern "C" void remove_temporaries_and_reraise(int sig) {
    for (std::atomic<char*>& s : slots)
        if (char* path = s.load()) ::unlink(path);
    ::sigaction(sig, &previous[sig], nullptr);
    ::raise(sig);  // delivered when this handler returns (the signal is blocked until then)
}

// Called before each temporary file is made, with the signals blocked: takes over each
// signal unless it is ignored (as under nohup) or already ours.
void install_handlers() {
    for (int sig : kSignals) {
        struct sigaction current {};
        if (::sigaction(sig, nullptr, &current) != 0 || current.sa_handler == SIG_IGN ||
            current.sa_handler == remove_temporaries_and_reraise)
            continue;
        previous[sig] = current;
        struct sigaction sa {};
        sa.sa_handler = remove_temporaries_and_reraise;
        sigemptyset(&sa.sa_mask);
        for (int other : kSignals) sigaddset(&sa.sa_mask, other);
        ::sigaction(sig, &sa, nullptr);
    }
}

class SignalsBlocked {
public:
    SignalsBlocked() {
        sigset_t set;
        sigemptyset(&set);
        for (int sig : kSignals) sigaddset(&set, sig);
        ::pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~SignalsBlocked() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

private:
    sigset_t old_;
};

// mkstemp and the slot together, so that no signal falls between them. -1 when every
// slot is taken or the file cannot be made (errno says which).
int create_temporary(std::string& pattern, int& slot) {
    char* path = ::strdup(pattern.c_str());
    if (!path) return -1;
    SignalsBlocked blocked;
    install_handlers();
    slot = -1;
    for (int i = 0; i < kSlots; ++i)
        if (!slots[i].load()) {
            slot = i;
            break;
        }
    int fd = slot < 0 ? (errno = EMFILE, -1) : ::mkstemp(path);
    if (fd < 0) {
        int saved = errno;
        std::free(path);
        slot = -1;
        errno = saved;
        return -1;
    }
    pattern = path;
    slots[slot].store(path);
    return fd;
}

// Renames (or, with `to` null, removes) the temporary file and empties its slot.
int finish_temporary(const std::string& temp, const char* to, int& slot) {
    SignalsBlocked blocked;
    int rc = to ? ::rename(temp.c_str(), to) : ::unlink(temp.c_str());
    int saved = errno;
    if (slot >= 0) std::free(slots[slot].exchange(nullptr));
    slot = -1;
    errno = saved;
    return rc;
}

}  // namespace

AtomicFile::~AtomicFile() {
    if (!temp_.empty()) finish_temporary(temp_, nullptr, slot_);
}

bool AtomicFile::prepare(const std::string& target, std::string_view bytes, std::string& error) {
    target_ = target;
    if (target == "-") return write_all(STDOUT_FILENO, bytes, nullptr, error);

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
        bool ok = write_all(fd, bytes, nullptr, error);
        if (::close(fd) != 0 && ok) {
            error = std::string("close failed: ") + std::strerror(errno);
            ok = false;
        }
        return ok;
    }

    std::filesystem::path path(target);
    std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::string pattern = (dir / ("." + path.filename().string() + ".shrt-XXXXXX")).string();
    int fd = create_temporary(pattern, slot_);
    if (fd < 0) {
        error = std::string("cannot create a file in ") + dir.string() + ": " + std::strerror(errno);
        return false;
    }
    temp_ = pattern;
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
    bool ok = write_all(fd, bytes, temp_.c_str(), error);
    if (ok && ::fsync(fd) != 0) {
        error = std::string("sync failed: ") + std::strerror(errno);
        ok = false;
    }
    if (::close(fd) != 0 && ok) {
        error = std::string("close failed: ") + std::strerror(errno);
        ok = false;
    }
    if (!ok) {
        finish_temporary(temp_, nullptr, slot_);
        temp_.clear();
    }
    return ok;
}

bool AtomicFile::commit(std::string& error) {
    if (temp_.empty()) return true;
    bool ok = finish_temporary(temp_, target_.c_str(), slot_) == 0;
    if (!ok) {
        error = std::string("cannot rename into place: ") + std::strerror(errno);
        finish_temporary(temp_, nullptr, slot_);
    }
    temp_.clear();
    return ok;
}

bool write_file_atomically(const std::string& target, std::string_view bytes, std::string& error) {
    AtomicFile file;
    return file.prepare(target, bytes, error) && file.commit(error);
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
}

void set_atomic_write_hook(AtomicWriteHook hook) { write_hook.store(hook); }

}  // namespace shrt
