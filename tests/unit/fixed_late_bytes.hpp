// Late bytes for tests: given bytes, or an error, counting waits and releases.
#pragma once

#include <string>

#include "io/late_bytes.hpp"

namespace shrt::test {

class FixedLateBytes final : public LateBytes {
public:
    explicit FixedLateBytes(std::string bytes, std::string error = {})
        : bytes_(std::move(bytes)), error_(std::move(error)) {}
    std::optional<std::string_view> wait(std::string& error) override {
        ++waits;
        if (!error_.empty()) {
            error = error_;
            return std::nullopt;
        }
        return std::string_view(bytes_);
    }
    void release() override { ++releases; }
    uint64_t size() const override { return bytes_.size(); }
    int waits = 0, releases = 0;

private:
    std::string bytes_, error_;
};

}  // namespace shrt::test
