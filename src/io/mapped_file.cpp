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

extern "C" void on_sigbus(int sig, siginfo_t* info, void* context) {
    const auto address = reinterpret_cast<uintptr_t>(info->si_addr);
    for (Slot& s : slots) {
        if (info->si_code <= 0) break;  // sent (kill, raise): no address
        const uintptr_t start = s.start.load();
        if (start == 0 || address < start || address >= s.end.load()) continue;
        remove_temporary_files_now();
        write_text("shrt: error: ");
        if (const char* path = s.path.load()) write_text(path);
        write_text(": the file shrank while it was being read\n");
        ::_exit(kMappedFileShrankStatus);
    }
    // Not a mapped input: what was there before takes over. A fault repeats when this
    // returns; a signal another process sent is raised again.
    (void)context;
    ::sigaction(SIGBUS, &previous, nullptr);
    if (info->si_code <= 0) ::raise(sig);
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

MappedFile::~MappedFile() {
    slots[slot_].start.store(0);
    slots[slot_].end.store(0);
    ::munmap(const_cast<char*>(data_), static_cast<size_t>(size_));
    std::free(slots[slot_].path.exchange(nullptr));
}

}  // namespace shrt
