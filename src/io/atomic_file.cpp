#include "io/atomic_file.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "io/platform.hpp"
#include "io/file_path.hpp"

namespace shrt {
namespace {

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
    for (size_t done = 0; done < bytes.size();) {
        if (!hook_allows(temp, before + done, error)) return false;
        const size_t n = std::min(bytes.size() - done, kWriteChunk);
        if (!platform::write_all(fd, bytes.data() + done, n, error)) return false;
        done += n;
    }
    return true;
}

// A large output that is to be synced is handed to the disk as it grows, so that the final
// sync does not wait for all of it at once: in three runs, bake --fsync of 1 M vertices
// (60 MB) took 8 to 13% less time with it, of 10 M (717 MB) 13 to 28% less. Not for an
// output that is not synced, which the system writes out when it sees fit.
constexpr uint64_t kEarlyWritebackBytes = 8 << 20;

// Temporary files in progress, for the interruption handler: a fixed table of pointers to
// their paths, so that the handler only reads memory that is always there, and calls
// nothing but the removal of a file (async-signal-safe on POSIX). A slot is filled and
// emptied with interruptions held in the calling thread. An output with many files (a
// document and the images copied beside it) holds one slot per file until it commits.
constexpr int kSlots = 1 << 14;
std::atomic<char*> slots[kSlots];

}  // namespace

void remove_temporary_files_now() {
    for (std::atomic<char*>& s : slots)
        if (char* path = s.load()) platform::remove_file_now(path);
}

namespace {

// The file and its slot together, so that no interruption falls between them. -1 with
// `error` set when every slot is taken or the file cannot be made.
int create_temporary(std::string& path, int& slot, std::string& error) {
    platform::InterruptionsHeld held;
    platform::on_interruption(remove_temporary_files_now);
    slot = -1;
    for (int i = 0; i < kSlots; ++i)
        if (!slots[i].load()) {
            slot = i;
            break;
        }
    if (slot < 0) {
        error = std::strerror(EMFILE);
        return -1;
    }
    const int fd = platform::create_unique(path, error);
    char* copy = fd >= 0 ? ::strdup(path.c_str()) : nullptr;
    if (fd >= 0 && !copy) {
        platform::close_file(fd);
        platform::remove_file_now(path.c_str());
        error = std::strerror(ENOMEM);
    }
    if (!copy) {
        slot = -1;
        return -1;
    }
    slots[slot].store(copy);
    return fd;
}

// Renames (or, with `to` null, removes) the temporary file and empties its slot.
bool finish_temporary(const std::string& temp, const char* to, int& slot, std::string& error) {
    platform::InterruptionsHeld held;
    bool ok = true;
    if (to)
        ok = platform::replace_file(temp, to, error);
    else
        platform::remove_file_now(temp.c_str());
    if (slot >= 0) std::free(slots[slot].exchange(nullptr));
    slot = -1;
    return ok;
}

}  // namespace

AtomicFileWriter::~AtomicFileWriter() { abort(); }

bool AtomicFileWriter::goes_through_temporary(const std::string& target) {
    if (target == "-") return false;
    const platform::FileStatus existing = platform::status_of(target);
    return !existing.exists || existing.regular;
}

bool AtomicFileWriter::open(const std::string& target, std::string& error, Durability durability) {
    abort();
    target_ = target;
    written_ = written_out_ = 0;
    sync_ = false;
    if (target == "-") {
        fd_ = platform::kStandardOutput;
        owns_fd_ = false;
        return true;
    }
    // A device, FIFO or socket (/dev/stdout, /dev/null, a pipe) is written to, never
    // replaced: renaming over it would put a regular file where the device was.
    const platform::FileStatus existing = platform::status_of(target);
    if (existing.directory) {
        error = "is a directory";
        return false;
    }
    if (existing.exists && !existing.regular) {
        fd_ = platform::open_for_writing(target, error);
        if (fd_ < 0) return false;
        owns_fd_ = true;
        return true;
    }

    const std::filesystem::path path = path_from_utf8(target);
    std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::string temporary = utf8_of(dir / path_from_utf8("." + utf8_of(path.filename()) + ".shrt-"));
    std::string reason;
    fd_ = create_temporary(temporary, slot_, reason);
    if (fd_ < 0) {
        error = "cannot create a file in " + utf8_of(dir) + ": " + reason;
        return false;
    }
    owns_fd_ = true;
    temporary_ = temporary;
    folder_ = utf8_of(dir);
    sync_ = durability == Durability::synced;
    // Keep the permissions an existing target had; new files get the usual 0666 & ~umask.
    platform::set_new_file_permissions(fd_, existing);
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
        while (done < piece.bytes.size()) {
            if (!hook_allows(temp, written_ + done, error)) return false;
            const size_t n = platform::copy_in_system(piece.origin.fd, piece.origin.offset + done, fd_,
                                                      std::min(piece.bytes.size() - done, kWriteChunk));
            // Not here (a pipe, a file system that cannot), or the origin ended early: the
            // rest from memory, whose write reports a real error.
            if (n == 0) break;
            done += n;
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
        platform::start_write_back(fd_, written_out_, written_ - written_out_);
        written_out_ = written_;
    }
}

bool AtomicFileWriter::finish(std::string& error) {
    if (fd_ < 0) {
        error = "write failed: not open";
        return false;
    }
    bool ok = !sync_ || platform::sync_file(fd_, error);
    std::string close_error;
    if (owns_fd_ && !platform::close_written(fd_, close_error) && ok) {
        error = close_error;
        ok = false;
    }
    fd_ = -1;
    if (!ok) abort();
    return ok;
}

bool AtomicFileWriter::rename(std::string& error) {
    if (temporary_.empty()) return true;  // written directly, or already in place
    std::string ignored;
    bool ok = finish_temporary(temporary_, target_.c_str(), slot_, error);
    if (!ok) finish_temporary(temporary_, nullptr, slot_, ignored);
    temporary_.clear();
    // The new name on disk too: until then a crash may leave the folder as it was.
    if (ok && sync_ && !platform::sync_folder(folder_, error)) {
        error = "renamed into place, but " + error;
        ok = false;
    }
    return ok;
}

bool AtomicFileWriter::commit(std::string& error) { return finish(error) && rename(error); }

void AtomicFileWriter::abort() {
    if (fd_ >= 0 && owns_fd_) platform::close_file(fd_);
    fd_ = -1;
    std::string ignored;
    if (!temporary_.empty()) finish_temporary(temporary_, nullptr, slot_, ignored);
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
    const std::filesystem::path path = path_from_utf8(folder);
    std::error_code ec;
    if (path.empty() || std::filesystem::is_directory(path, ec)) return true;
    const std::filesystem::path parent = path.parent_path();
    if (parent != path && !make_folders(utf8_of(parent), error, durability)) return false;
    if (!std::filesystem::create_directory(path, ec) && ec) {
        error = "cannot create folder " + folder + ": " + ec.message();
        return false;
    }
    return durability == Durability::none || platform::sync_folder(parent.empty() ? "." : utf8_of(parent), error);
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(path_from_utf8(a), path_from_utf8(b), ec) && !ec;
}

void set_atomic_write_hook(AtomicWriteHook hook) { write_hook.store(hook); }

}  // namespace shrt
