#include "io/mapped_file.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "io/atomic_file.hpp"

namespace shrt {
namespace {

// Mappings in use, for the handler: a fixed table it can read without locks or
// allocation. A slot is claimed by its path pointer, then given its range; emptied in
// the reverse order.
struct Slot {
    std::atomic<uintptr_t> start{0}, end{0};
    std::atomic<char*> path{nullptr};
};
constexpr int kSlots = 1 << 10;
Slot slots[kSlots];
struct sigaction previous {};

void write_text(const char* text) {
    size_t length = std::strlen(text);
    while (length > 0) {
        ssize_t n = ::write(STDERR_FILENO, text, length);
        if (n <= 0) return;
        text += n;
        length -= static_cast<size_t>(n);
    }
}

// Whether the fault at `address` lies in a mapped input; the slot read twice around its
// end so that a slot emptied and filled again meanwhile is not taken for either mapping.
const char* mapped_input_at(uintptr_t address) {
    for (Slot& s : slots) {
        const uintptr_t start = s.start.load();
        if (start == 0 || address < start) continue;
        const uintptr_t end = s.end.load();
        char* path = s.path.load();
        if (s.start.load() == start && address < end) return path ? path : "";
    }
    return nullptr;
}

extern "C" void on_sigbus(int sig, siginfo_t* info, void* context) {
    // A page past the end of a mapped file is BUS_ADRERR (BUS_OBJERR on some file
    // systems); anything else (a machine check, a signal sent by kill) is not a shrunk input.
    const bool fault = info->si_code == BUS_ADRERR || info->si_code == BUS_OBJERR || info->si_code == BUS_ADRALN;
    if (info->si_code == BUS_ADRERR || info->si_code == BUS_OBJERR)
        if (const char* path = mapped_input_at(reinterpret_cast<uintptr_t>(info->si_addr))) {
            remove_temporary_files_now();
            write_text("shrt: error: ");
            write_text(path);
            write_text(": the file shrank while it was being read\n");
            ::_exit(kMappedFileShrankStatus);
        }
    // Not a mapped input: what was there before shrt's handler, which stays installed.
    if ((previous.sa_flags & SA_SIGINFO) && previous.sa_sigaction) {
        previous.sa_sigaction(sig, info, context);
        return;
    }
    if (previous.sa_handler != SIG_DFL && previous.sa_handler != SIG_IGN && previous.sa_handler) {
        previous.sa_handler(sig);
        return;
    }
    if (previous.sa_handler == SIG_IGN && !fault) return;  // a sent signal stays ignored
    // The default (a fault cannot be ignored either): end by the signal. A fault repeats
    // when this returns; a sent signal, blocked while this runs, arrives then.
    ::signal(SIGBUS, SIG_DFL);
    if (!fault) ::raise(sig);
}

void install_handler() {
    static std::once_flag once;
    std::call_once(once, [] {
        struct sigaction sa {};
        sa.sa_sigaction = on_sigbus;
        sa.sa_flags = SA_SIGINFO;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGBUS, &sa, &previous);
    });
}

int claim_slot(const std::string& path) {
    char* copy = ::strdup(path.c_str());
    if (!copy) return -1;
    for (int i = 0; i < kSlots; ++i) {
        char* expected = nullptr;
        if (slots[i].path.compare_exchange_strong(expected, copy)) return i;
    }
    std::free(copy);
    return -1;
}

}  // namespace

std::unique_ptr<MappedFile> MappedFile::map(int fd, uint64_t size, const std::string& path) {
    if (size == 0 || size > SIZE_MAX) return nullptr;
    const int slot = claim_slot(path);
    if (slot < 0) return nullptr;
    install_handler();
    void* p = ::mmap(nullptr, static_cast<size_t>(size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
        std::free(slots[slot].path.exchange(nullptr));
        return nullptr;
    }
    const auto start = reinterpret_cast<uintptr_t>(p);
    slots[slot].end.store(start + size);
    slots[slot].start.store(start);
    return std::unique_ptr<MappedFile>(new MappedFile(static_cast<const char*>(p), size, slot));
}

void MappedFile::release(uint64_t offset, uint64_t length) const {
    if (offset > size_ || length > size_ - offset) return;
    const auto page = static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
    const auto base = reinterpret_cast<uintptr_t>(data_);  // page-aligned, as mmap gives it
    const uint64_t first = (offset + page - 1) / page * page, last = (offset + length) / page * page;
    if (first < last) ::madvise(reinterpret_cast<void*>(base + first), static_cast<size_t>(last - first), MADV_DONTNEED);
}

MappedFile::~MappedFile() {
    slots[slot_].start.store(0);
    slots[slot_].end.store(0);
    ::munmap(const_cast<char*>(data_), static_cast<size_t>(size_));
    std::free(slots[slot_].path.exchange(nullptr));
}

}  // namespace shrt
