// io/platform.hpp on POSIX systems (Linux; macOS and the BSDs through the portable path).
#include "io/platform.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#if defined(__linux__) && !defined(SHRT_PORTABLE_IO)
#define SHRT_LINUX_IO 1
#endif
#if defined(__GLIBC__) && !defined(SHRT_PORTABLE_IO)
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace shrt::platform {
namespace {

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

constexpr size_t kLargestCall = size_t{1} << 30;  // what one read or write is asked for at most

FileStamp stamp_of(const struct stat& st) {
    FileStamp s;
    s.size = static_cast<uint64_t>(st.st_size);
#if defined(__APPLE__)
    s.modified_s = st.st_mtimespec.tv_sec, s.modified_ns = st.st_mtimespec.tv_nsec;
    s.changed_s = st.st_ctimespec.tv_sec, s.changed_ns = st.st_ctimespec.tv_nsec;
#else
    s.modified_s = st.st_mtim.tv_sec, s.modified_ns = st.st_mtim.tv_nsec;
    s.changed_s = st.st_ctim.tv_sec, s.changed_ns = st.st_ctim.tv_nsec;
#endif
    return s;
}

FileStatus status_from(const struct stat& st) {
    FileStatus s;
    s.exists = true;
    s.regular = S_ISREG(st.st_mode);
    s.directory = S_ISDIR(st.st_mode);
    s.size = static_cast<uint64_t>(st.st_size);
    s.permissions = st.st_mode & 07777;
    s.stamp = stamp_of(st);
    return s;
}

}  // namespace

std::vector<std::string> utf8_arguments(int argc, char** argv) { return {argv, argv + argc}; }

void use_binary_standard_streams() {}

FileStatus status_of(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? status_from(st) : FileStatus{};
}

bool status_of(int fd, FileStatus& status, std::string& error) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        error = errno_text("cannot stat");
        return false;
    }
    status = status_from(st);
    return true;
}

int open_for_reading(const std::string& path, std::string& error) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) error = errno_text("cannot open");
    return fd;
}

int open_for_writing(const std::string& path, std::string& error) {
    int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) error = errno_text("cannot open");
    return fd;
}

void close_file(int fd) { ::close(fd); }

bool close_written(int fd, std::string& error) {
    if (::close(fd) == 0) return true;
    error = errno_text("close failed");
    return false;
}

namespace {

// A read retried while a signal interrupts it.
template <class Read>
bool read_retried(Read read, size_t& got, std::string& error) {
    for (;;) {
        ssize_t n = read();
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = errno_text("read failed");
            return false;
        }
        got = static_cast<size_t>(n);
        return true;
    }
}

}  // namespace

bool read_some(int fd, char* buffer, size_t capacity, size_t& got, std::string& error) {
    return read_retried([&] { return ::read(fd, buffer, std::min(capacity, kLargestCall)); }, got, error);
}

bool read_at(int fd, uint64_t offset, char* buffer, size_t capacity, size_t& got, std::string& error) {
    return read_retried([&] { return ::pread(fd, buffer, std::min(capacity, kLargestCall), static_cast<off_t>(offset)); },
                        got, error);
}

bool write_all(int fd, const char* bytes, size_t length, std::string& error) {
    size_t done = 0;
    while (done < length) {
        ssize_t n = ::write(fd, bytes + done, std::min(length - done, kLargestCall));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = errno_text("write failed");
            return false;
        }
        done += static_cast<size_t>(n);
    }
    return true;
}

size_t copy_in_system(int from, uint64_t offset, int to, size_t length) {
#if SHRT_LINUX_IO
    loff_t at = static_cast<loff_t>(offset);
    for (;;) {
        ssize_t n = ::copy_file_range(from, &at, to, nullptr, std::min(length, kLargestCall), 0);
        if (n < 0 && errno == EINTR) continue;
        return n < 0 ? 0 : static_cast<size_t>(n);
    }
#else
    (void)from, (void)offset, (void)to, (void)length;
    return 0;
#endif
}

int create_unique(std::string& path, std::string& error) {
    std::string pattern = path + "XXXXXX";
    int fd = ::mkstemp(pattern.data());
    if (fd < 0) {
        error = std::strerror(errno);
        return -1;
    }
    ::fcntl(fd, F_SETFD, FD_CLOEXEC);
    path = std::move(pattern);
    return fd;
}

void set_new_file_permissions(int fd, const FileStatus& like) {
    mode_t mode;
    if (like.exists && like.regular) {
        mode = static_cast<mode_t>(like.permissions);
    } else {
        mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    (void)::fchmod(fd, mode);  // a failed chmod is not worth losing the output
}

bool replace_file(const std::string& from, const std::string& to, std::string& error) {
    if (::rename(from.c_str(), to.c_str()) == 0) return true;
    error = errno_text("cannot rename into place");
    return false;
}

void remove_file_now(const char* path) { ::unlink(path); }

void start_write_back(int fd, uint64_t offset, uint64_t length) {
#if SHRT_LINUX_IO
    (void)::sync_file_range(fd, static_cast<off_t>(offset), static_cast<off_t>(length), SYNC_FILE_RANGE_WRITE);
#else
    (void)fd, (void)offset, (void)length;
#endif
}

bool sync_file(int fd, std::string& error) {
    if (::fsync(fd) == 0) return true;
    error = errno_text("sync failed");
    return false;
}

bool sync_folder(const std::string& folder, std::string& error) {
    int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_CLOEXEC | O_DIRECTORY);
    if (fd < 0) {
        error = errno_text(("cannot open folder " + folder + " to sync it").c_str());
        return false;
    }
    // EINVAL: a file system that does not sync folders (its renames are as durable as it
    // makes them), which is not a failure of the output.
    const bool ok = ::fsync(fd) == 0 || errno == EINVAL;
    if (!ok) error = errno_text(("cannot sync folder " + folder).c_str());
    ::close(fd);
    return ok;
}

// --- Interruption and mapped pages lost ------------------------------------------------
namespace {

std::atomic<void (*)()> interruption_cleanup{nullptr};
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// What each signal did before shrt's handler took it over (SIG_DFL for the command line;
// a fuzzer's or an embedding program's own handler otherwise): after the cleanup, that
// disposition is restored and the signal raised again, so it does what it would have
// done (the default ends the process by that signal).
struct sigaction previous[NSIG];

extern "C" void clean_up_and_reraise(int sig) {
    if (void (*cleanup)() = interruption_cleanup.load()) cleanup();
    ::sigaction(sig, &previous[sig], nullptr);
    ::raise(sig);  // delivered when this handler returns (the signal is blocked until then)
}

thread_local int held_depth = 0;
thread_local sigset_t held_previous;

}  // namespace

void on_interruption(void (*cleanup)()) {
    interruption_cleanup.store(cleanup);
    // Takes over each signal unless it is ignored (as under nohup) or already ours; again
    // at each call, for a handler installed meanwhile by someone else.
    InterruptionsHeld held;
    for (int sig : kSignals) {
        struct sigaction current {};
        if (::sigaction(sig, nullptr, &current) != 0 || current.sa_handler == SIG_IGN ||
            current.sa_handler == clean_up_and_reraise)
            continue;
        previous[sig] = current;
        struct sigaction sa {};
        sa.sa_handler = clean_up_and_reraise;
        sigemptyset(&sa.sa_mask);
        for (int other : kSignals) sigaddset(&sa.sa_mask, other);
        ::sigaction(sig, &sa, nullptr);
    }
}

InterruptionsHeld::InterruptionsHeld() {
    if (held_depth++ > 0) return;
    sigset_t set;
    sigemptyset(&set);
    for (int sig : kSignals) sigaddset(&set, sig);
    ::pthread_sigmask(SIG_BLOCK, &set, &held_previous);
}

InterruptionsHeld::~InterruptionsHeld() {
    if (--held_depth == 0) ::pthread_sigmask(SIG_SETMASK, &held_previous, nullptr);
}

namespace {

// Mappings in use, for the SIGBUS handler: a fixed table it can read without locks or
// allocation. A slot is claimed by its path pointer, then given its range and the status
// to exit with; emptied in the reverse order.
struct MappingSlot {
    std::atomic<uintptr_t> start{0}, end{0};
    std::atomic<char*> path{nullptr};
    std::atomic<int> status{0};
};
constexpr int kMappingSlots = 1 << 10;
MappingSlot mappings[kMappingSlots];
struct sigaction previous_sigbus {};

void write_to_standard_error(const char* text) {
    size_t length = std::strlen(text);
    while (length > 0) {
        ssize_t n = ::write(STDERR_FILENO, text, length);
        if (n <= 0) return;
        text += n;
        length -= static_cast<size_t>(n);
    }
}

// The slot of the mapping holding `address`, read twice around its end so that a slot
// emptied and filled again meanwhile is not taken for either mapping; null for none.
MappingSlot* mapping_at(uintptr_t address) {
    for (MappingSlot& s : mappings) {
        const uintptr_t start = s.start.load();
        if (start == 0 || address < start) continue;
        const uintptr_t end = s.end.load();
        if (s.start.load() == start && address < end) return &s;
    }
    return nullptr;
}

extern "C" void on_sigbus(int sig, siginfo_t* info, void* context) {
    // A page past the end of a mapped file is BUS_ADRERR (BUS_OBJERR on some file
    // systems); anything else (a machine check, a signal sent by kill) is not a shrunk input.
    const bool fault = info->si_code == BUS_ADRERR || info->si_code == BUS_OBJERR || info->si_code == BUS_ADRALN;
    if (info->si_code == BUS_ADRERR || info->si_code == BUS_OBJERR)
        if (MappingSlot* m = mapping_at(reinterpret_cast<uintptr_t>(info->si_addr))) {
            if (void (*cleanup)() = interruption_cleanup.load()) cleanup();
            const char* path = m->path.load();
            write_to_standard_error("shrt: error: ");
            write_to_standard_error(path ? path : "");
            write_to_standard_error(": the file shrank while it was being read\n");
            ::_exit(m->status.load());
        }
    // Not a mapped input: what was there before shrt's handler, which stays installed.
    if ((previous_sigbus.sa_flags & SA_SIGINFO) && previous_sigbus.sa_sigaction) {
        previous_sigbus.sa_sigaction(sig, info, context);
        return;
    }
    if (previous_sigbus.sa_handler != SIG_DFL && previous_sigbus.sa_handler != SIG_IGN && previous_sigbus.sa_handler) {
        previous_sigbus.sa_handler(sig);
        return;
    }
    if (previous_sigbus.sa_handler == SIG_IGN && !fault) return;  // a sent signal stays ignored
    // The default (a fault cannot be ignored either): end by the signal. A fault repeats
    // when this returns; a sent signal, blocked while this runs, arrives then.
    ::signal(SIGBUS, SIG_DFL);
    if (!fault) ::raise(sig);
}

void install_sigbus_handler() {
    static std::once_flag once;
    std::call_once(once, [] {
        struct sigaction sa {};
        sa.sa_sigaction = on_sigbus;
        sa.sa_flags = SA_SIGINFO;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGBUS, &sa, &previous_sigbus);
    });
}

MappingSlot* claim_mapping_slot(const std::string& path) {
    char* copy = ::strdup(path.c_str());
    if (!copy) return nullptr;
    for (MappingSlot& s : mappings) {
        char* expected = nullptr;
        if (s.path.compare_exchange_strong(expected, copy)) return &s;
    }
    std::free(copy);
    return nullptr;
}

MappingSlot* slot_of(const char* data) {
    for (MappingSlot& s : mappings)
        if (s.start.load() == reinterpret_cast<uintptr_t>(data)) return &s;
    return nullptr;
}

}  // namespace

const char* map_file(int fd, uint64_t size, const std::string& path, int shrank_status) {
    if (size == 0 || size > SIZE_MAX) return nullptr;
    MappingSlot* slot = claim_mapping_slot(path);
    if (!slot) return nullptr;  // read instead: no page of it could be told apart
    install_sigbus_handler();
    void* p = ::mmap(nullptr, static_cast<size_t>(size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
        std::free(slot->path.exchange(nullptr));
        return nullptr;
    }
    const auto start = reinterpret_cast<uintptr_t>(p);
    slot->status.store(shrank_status);
    slot->end.store(start + size);
    slot->start.store(start);
    return static_cast<const char*>(p);
}

void unmap_file(const char* data, uint64_t size) {
    MappingSlot* slot = slot_of(data);
    if (slot) {
        slot->start.store(0);
        slot->end.store(0);
    }
    ::munmap(const_cast<char*>(data), static_cast<size_t>(size));
    if (slot) std::free(slot->path.exchange(nullptr));
}

void drop_mapped_pages(const char* data, uint64_t size, uint64_t offset, uint64_t length) {
#if SHRT_LINUX_IO
    if (offset > size || length > size - offset) return;
    const auto page = static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
    const auto base = reinterpret_cast<uintptr_t>(data);  // page-aligned, as mmap gives it
    const uint64_t first = (offset + page - 1) / page * page, last = (offset + length) / page * page;
    if (first < last) ::madvise(reinterpret_cast<void*>(base + first), static_cast<size_t>(last - first), MADV_DONTNEED);
#else
    (void)data, (void)size, (void)offset, (void)length;
#endif
}

// --- Memory -----------------------------------------------------------------------------

std::optional<uint64_t> address_space_limit() {
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
    return static_cast<uint64_t>(limit.rlim_cur);
}

void* take_untouched_memory(size_t bytes) {
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    return p == MAP_FAILED ? nullptr : p;
}

void give_back_memory(void* start, size_t bytes) { ::munmap(start, bytes); }

void keep_freed_heap_memory() {
#if defined(__GLIBC__) && !defined(SHRT_PORTABLE_IO)
    // By default glibc serves large blocks from fresh mappings and hands the freed top of
    // the heap back to the kernel, so that every page is faulted in and zeroed again: a
    // 1,000,000-vertex bake took 27,100 page faults, 17,500 with the heap kept (up to
    // 256 MiB, for this short-lived process), at the same peak memory.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace shrt::platform
