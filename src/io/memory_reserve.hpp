// Memory set aside for running out of it. When an allocation fails, a block of the reserve
// is given back before std::bad_alloc is thrown, so that what the unwinding needs is there:
// the destructor of an nlohmann::json tree allocates a stack for its children, and inside a
// destructor (noexcept) a second bad_alloc would end the program. A command can then say
// "out of memory" on one line and exit 3 instead of aborting. What it cannot prevent: an
// nlohmann::json destroyed in the normal course of work (not while unwinding) whose
// allocation is the one that fails, which happens when another thread's failure has just
// taken the memory there was: that still ends the program.
#pragma once

namespace shrt {

// What is said of an input that needs more memory than there is (exit status 3).
inline constexpr const char* kOutOfMemory = "out of memory: the input is too large for the memory available";

// Sets the reserve aside, or fills it again after blocks were given back, and installs the
// handler that gives them. Call it at start and wherever a bad_alloc is caught and the work
// goes on. Safe on any thread.
void keep_memory_reserve();

}  // namespace shrt
