#include "io/memory_reserve.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <new>

#include "io/platform.hpp"

namespace shrt {
namespace {

// Six blocks of 4 MiB, so that each can serve any allocation up to its size once given
// back (nlohmann's destructor flattening an array of 100,000 values takes 2 then 4 MiB, its
// stack growing by doubling), whatever the number of cores: threads failing at once need
// one each only to unwind. Under an address-space limit (ulimit -v) they are smaller, an
// eighth of the limit in all. Mapped and never touched, they cost address space, not
// memory; the first time in one mapping, so that start-up pays one call.
constexpr size_t kMaxBlock = size_t{4} << 20;
std::array<std::atomic<void*>, 6> blocks{};
size_t block_size = kMaxBlock;  // set once, before any block is mapped

// Called by operator new when an allocation fails, instead of throwing at once. The first
// failure gives a block back and throws; one met while a thread unwinds (from that throw,
// in a destructor, where another would end the program) gives back the next block and
// lets the allocation try again.
void give_back_and_fail() {
    bool freed = false;
    for (std::atomic<void*>& b : blocks)
        if (void* block = b.exchange(nullptr)) {
            platform::give_back_memory(block, block_size);
            freed = true;
            break;
        }
    if (freed && std::uncaught_exceptions() > 0) return;
    throw std::bad_alloc();
}

}  // namespace

void keep_memory_reserve() {
    // At start, the whole reserve in one mapping or none: under a limit too tight for it,
    // blocks mapped one by one would take the room the command needs.
    // Refilled only if it was set at start.
    static std::atomic<bool> started{false}, reserved{false};
    if (!started.exchange(true)) {
        if (const std::optional<uint64_t> limit = platform::address_space_limit()) {
            const size_t page = 4096;
            block_size = static_cast<size_t>(std::min<uint64_t>(kMaxBlock, *limit / 8 / blocks.size() / page * page));
        }
        char* first =
            block_size > 0 ? static_cast<char*>(platform::take_untouched_memory(blocks.size() * block_size)) : nullptr;
        if (first) {
            for (size_t i = 0; i < blocks.size(); ++i) blocks[i] = first + i * block_size;
            reserved = true;
        }
    } else if (reserved) {
        for (std::atomic<void*>& b : blocks) {
            if (b.load()) continue;
            void* block = platform::take_untouched_memory(block_size);
            if (!block) break;
            void* none = nullptr;
            if (!b.compare_exchange_strong(none, block)) platform::give_back_memory(block, block_size);
        }
    }
    std::set_new_handler(give_back_and_fail);
}

}  // namespace shrt
