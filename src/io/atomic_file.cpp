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

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

constexpr size_t kWriteChunk = size_t{1} << 20;
std::atomic<AtomicWriteHook> write_hook{nullptr};

// The test hook's say before a write into temporary file `temp` (null: not one) at `at`.
bool hook_allows(const char* temp, uint64_t at, std::string& error) {
    AtomicWriteHook hook = write_hook.load();
    if (temp && hook && !hook(temp, at)) {
        error = std::string("write failed: ") + std::strerror(ENOSPC);
        return false;
    }
    return true;
}

bool write_all(int fd, std::string_view bytes, const char* temp, uint64_t before, std::string& error) {
    size_t done = 0;
    while (done < bytes.size()) {
        if (!hook_allows(temp, before + done, error)) return false;
        ssize_t n = ::write(fd, bytes.data() + done, std::min(bytes.size() - done, kWriteChunk));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = errno_text("write failed");
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}

// The only calls here that wait for the disk, so that another system's can take their
// place: a file's bytes and size (fsync), the names in a folder (fsync of the folder opened
// for reading), and a hint to start writing a range of a file out now (sync_file_range),
// which sync_file then waits for in any case.
bool sync_file(int fd, std::string& error) {
    if (::fsync(fd) == 0) return true;
    error = errno_text("sync failed");
    return false;
}

bool sync_folder(const std::string& folder, std::string& error) {
    int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        error = errno_text(("cannot open folder " + folder + " to sync it").c_str());
        return false;
    }
    // EINVAL: a file system that does not sync folders (its renames are as durable as it
    // makes them), which is not a failure of the output.
    bool ok = ::fsync(fd) == 0 || errno == EINVAL;
    if (!ok) error = errno_text(("cannot sync folder " + folder).c_str());
    ::close(fd);
    return ok;
}

void start_writeback(int fd, uint64_t from, uint64_t length) {
    (void)::sync_file_range(fd, static_cast<off_t>(from), static_cast<off_t>(length), SYNC_FILE_RANGE_WRITE);
}

// A large output that is to be synced is handed to the disk as it grows, so that the final
// sync does not wait for all of it at once: in three runs, bake --fsync of 1 M vertices
// (60 MB) took 8 to 13% less time with it, of 10 M (717 MB) 13 to 28% less. Not for an
// output that is not synced, which the system writes out when it sees fit.
constexpr uint64_t kEarlyWritebackBytes = 8 << 20;

// Temporary files in progress, for the signal handler: a fixed table of pointers to their
// paths, so that the handler only reads memory that is always there, and calls nothing
// but unlink (async-signal-safe). A slot is filled and emptied with the signals blocked in
// the calling thread. An output with many files (a document and the images copied beside
// it) holds one slot per file until it commits.
constexpr int kSlots = 1 << 14;
std::atomic<char*> slots[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

}  // namespace

void remove_temporary_files_now() {
    for (std::atomic<char*>& s : slots)
        if (char* path = s.load()) ::unlink(path);
}

namespace {

// What each signal did before shrt's handler took it over (SIG_DFL for the command line;
// a fuzzer's or an embedding program's own handler otherwise): after the temporary files
// are gone, that disposition is restored and the signal raised again, so it does what it
// would have done (the default ends the process by that signal).
struct sigaction previous[NSIG];

extern "C" void remove_temporaries_and_reraise(int sig) {
    remove_temporary_files_now();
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
    SignalsBlocked(const SignalsBlocked&) = delete;
    SignalsBlocked& operator=(const SignalsBlocked&) = delete;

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

AtomicFileWriter::~AtomicFileWriter() { abort(); }

bool AtomicFileWriter::goes_through_temporary(const std::string& target) {
    struct stat existing {};
    return target != "-" && (::stat(target.c_str(), &existing) != 0 || S_ISREG(existing.st_mode));
}

bool AtomicFileWriter::open(const std::string& target, std::string& error, Durability durability) {
    abort();
    target_ = target;
    written_ = written_out_ = 0;
    sync_ = false;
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
    fd_ = create_temporary(pattern, slot_);
    if (fd_ < 0) {
        error = "cannot create a file in " + dir.string() + ": " + std::strerror(errno);
        return false;
    }
    owns_fd_ = true;
    temporary_ = pattern;
    folder_ = dir.string();
    sync_ = durability == Durability::synced;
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
    if (!write_all(fd_, bytes, temporary_.empty() ? nullptr : temporary_.c_str(), written_, error)) return false;
    wrote(bytes.size());
    return true;
}

bool AtomicFileWriter::write(const OutputPiece& piece, std::string& error) {
    if (fd_ < 0) {
        error = "write failed: not open";
        return false;
    }
    const char* temp = temporary_.empty() ? nullptr : temporary_.c_str();
    size_t done = 0;
    if (piece.origin.fd >= 0) {
        loff_t from = static_cast<loff_t>(piece.origin.offset);
        while (done < piece.bytes.size()) {
            if (!hook_allows(temp, written_ + done, error)) return false;
            ssize_t n = ::copy_file_range(piece.origin.fd, &from, fd_, nullptr,
                                          std::min(piece.bytes.size() - done, kWriteChunk), 0);
            if (n < 0 && errno == EINTR) continue;
            // Not here (a pipe, a file system that cannot), or the origin ended early: the
            // rest from memory, whose write reports a real error.
            if (n <= 0) break;
            done += static_cast<size_t>(n);
        }
    }
    if (piece.origin.fd < 0) {
        if (!write_all(fd_, piece.bytes, temp, written_, error)) return false;
    } else {
        // The rest through memory of our own: the piece's bytes are a mapped file, and a
        // page of it that the file lost (truncated meanwhile) must fault here, where the
        // SIGBUS handler says so (io/mapped_file), not inside write(), which would fail
        // with EFAULT as if the output were at fault.
        std::string bounce;
        while (done < piece.bytes.size()) {
            const size_t n = std::min(piece.bytes.size() - done, kWriteChunk);
            bounce.assign(piece.bytes.substr(done, n));
            if (!write_all(fd_, bounce, temp, written_ + done, error)) return false;
            done += n;
        }
    }
    wrote(piece.bytes.size());
    return true;
}

void AtomicFileWriter::wrote(uint64_t bytes) {
    written_ += bytes;
    if (sync_ && written_ - written_out_ >= kEarlyWritebackBytes) {
        start_writeback(fd_, written_out_, written_ - written_out_);
        written_out_ = written_;
    }
}

bool AtomicFileWriter::finish(std::string& error) {
    if (fd_ < 0) {
        error = "write failed: not open";
        return false;
    }
    bool ok = !sync_ || sync_file(fd_, error);
    if (owns_fd_ && ::close(fd_) != 0 && ok) {
        error = errno_text("close failed");
        ok = false;
    }
    fd_ = -1;
    if (!ok) abort();
    return ok;
}

bool AtomicFileWriter::rename(std::string& error) {
    if (temporary_.empty()) return true;  // written directly, or already in place
    bool ok = finish_temporary(temporary_, target_.c_str(), slot_) == 0;
    if (!ok) {
        error = errno_text("cannot rename into place");
        finish_temporary(temporary_, nullptr, slot_);
    }
    temporary_.clear();
    // The new name on disk too: until then a crash may leave the folder as it was.
    if (ok && sync_ && !sync_folder(folder_, error)) {
        error = "renamed into place, but " + error;
        ok = false;
    }
    return ok;
}

bool AtomicFileWriter::commit(std::string& error) { return finish(error) && rename(error); }

void AtomicFileWriter::abort() {
    if (fd_ >= 0 && owns_fd_) ::close(fd_);
    fd_ = -1;
    if (!temporary_.empty()) finish_temporary(temporary_, nullptr, slot_);
    temporary_.clear();
}

bool AtomicFile::prepare(const std::string& target, std::string_view bytes, std::string& error,
                         Durability durability) {
    return writer_.open(target, error, durability) && writer_.write(bytes, error) && writer_.finish(error);
}

bool AtomicFile::prepare(const std::string& target, const std::vector<std::string_view>& pieces, std::string& error,
                         Durability durability) {
    std::vector<OutputPiece> in_memory;
    in_memory.reserve(pieces.size());
    for (std::string_view piece : pieces) in_memory.push_back({piece, {}});
    return prepare(target, in_memory, error, durability);
}

bool AtomicFile::prepare(const std::string& target, const std::vector<OutputPiece>& pieces, std::string& error,
                         Durability durability) {
    if (!writer_.open(target, error, durability)) return false;
    // A piece of 64 KiB or more costs less as a system call of its own than copied: one
    // that lies in a file goes file to file, joined with the next where that continues it
    // there and in memory; one in memory is written as it is. Smaller pieces (padding,
    // small views) are gathered, so that each costs no system call.
    constexpr size_t kGather = 1 << 18, kOwnCallAtLeast = 1 << 16;
    std::string gathered;
    OutputPiece run;  // file pieces in a row
    auto flush_gathered = [&] {
        bool ok = gathered.empty() || writer_.write(gathered, error);
        gathered.clear();
        return ok;
    };
    auto flush_run = [&] {
        bool ok = run.bytes.empty() || writer_.write(run, error);
        run = OutputPiece();
        return ok;
    };
    for (const OutputPiece& piece : pieces) {
        if (piece.late) {
            if (!flush_run() || !flush_gathered()) return false;
            const std::optional<std::string_view> made = piece.late->wait(error);
            if (!made || !writer_.write(*made, error)) return false;
            piece.late->release();
            continue;
        }
        if (piece.origin.fd >= 0 && !run.bytes.empty() && piece.origin.fd == run.origin.fd &&
            piece.origin.offset == run.origin.offset + run.bytes.size() &&
            piece.bytes.data() == run.bytes.data() + run.bytes.size()) {
            run.bytes = std::string_view(run.bytes.data(), run.bytes.size() + piece.bytes.size());
            continue;
        }
        if (!flush_run()) return false;
        if (piece.origin.fd >= 0 && piece.bytes.size() >= kOwnCallAtLeast) {
            if (!flush_gathered()) return false;
            run = piece;
            continue;
        }
        if ((gathered.size() + piece.bytes.size() > kGather || piece.bytes.size() >= kOwnCallAtLeast) &&
            !flush_gathered())
            return false;
        if (piece.bytes.size() >= kOwnCallAtLeast) {
            if (!writer_.write(piece.bytes, error)) return false;
        } else {
            gathered += piece.bytes;
        }
    }
    return flush_run() && flush_gathered() && writer_.finish(error);
}

bool write_file_atomically(const std::string& target, std::string_view bytes, std::string& error,
                           Durability durability) {
    AtomicFile file;
    return file.prepare(target, bytes, error, durability) && file.commit(error);
}

bool make_folders(const std::string& folder, std::string& error, Durability durability) {
    const std::filesystem::path path(folder);
    std::error_code ec;
    if (path.empty() || std::filesystem::is_directory(path, ec)) return true;
    const std::filesystem::path parent = path.parent_path();
    if (parent != path && !make_folders(parent.string(), error, durability)) return false;
    if (!std::filesystem::create_directory(path, ec) && ec) {
        error = "cannot create folder " + folder + ": " + ec.message();
        return false;
    }
    return durability == Durability::none || sync_folder(parent.empty() ? "." : parent.string(), error);
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
}

void set_atomic_write_hook(AtomicWriteHook hook) { write_hook.store(hook); }

}  // namespace shrt
