// Bytes of a known size still being made when an output starts to be written: a writer
// waits for each in turn, writes it and lets it go, so that making the end of a file
// overlaps writing its start, and the memory of what is written serves what is made next.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace shrt {

class LateBytes {
public:
    virtual ~LateBytes() = default;
    // The bytes once they are made (size() of them), or nullopt with `error` when they
    // cannot be: an output that holds them must then not appear.
    virtual std::optional<std::string_view> wait(std::string& error) = 0;
    // Written: the bytes wait() gave may be freed, and are not given again.
    virtual void release() = 0;
    virtual uint64_t size() const = 0;
};

}  // namespace shrt
