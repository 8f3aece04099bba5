#include "io/memory_reserve.hpp"

#include <array>
#include <atomic>
#include <exception>
#include <new>

#include <sys/mman.h>

namespace shrt {
namespace {

// Blocks of 4 MiB, so that each can serve any allocation up to its size once given back
// (nlohmann's destructor flattening an array of 100,000 values takes 2 then 4 MiB, its
// stack growing by doubling), six of them whatever the number of cores: threads failing at
// once need one each only to unwind. Mapped and never touched, they cost address space
// (24 MiB), not memory; the first time in one mapping, so that start-up pays one call.
constexpr size_t kBlock = size_t{4} << 20;
std::array<std::atomic<void*>, 6> blocks{};

void* map(size_t bytes) {
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    return p == MAP_FAILED ? nullptr : p;
}

// Called by operator new when an allocation fails, instead of throwing at once. The first
// failure gives a block back and throws; one met while a thread unwinds (from that throw,
// in a destructor, where another would end the program) gives back the next block and
// lets the allocation try again.
void give_back_and_fail() {
    bool freed = false;
    for (std::atomic<void*>& b : blocks)
        if (void* block = b.exchange(nullptr)) {
            ::munmap(block, kBlock);
            freed = true;
            break;
        }
    if (freed && std::uncaught_exceptions() > 0) return;
    throw std::bad_alloc();
}

}  // namespace

void keep_memory_reserve() {
    static std::atomic<bool> mapped_once{false};
    char* const first = mapped_once.exchange(true) ? nullptr : static_cast<char*>(map(blocks.size() * kBlock));
    for (size_t i = 0; i < blocks.size(); ++i) {
        if (blocks[i].load()) continue;
        void* block = nullptr;
        if (first) {
            block = first + i * kBlock;
        } else if (!(block = map(kBlock))) {
            continue;
        }
        void* none = nullptr;
        if (!blocks[i].compare_exchange_strong(none, block)) ::munmap(block, kBlock);
    }
    std::set_new_handler(give_back_and_fail);
}

}  // namespace shrt
