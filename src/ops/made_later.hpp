// Pieces of an output made on threads of their own while the output is written: a bake's
// large vertex data, whose sizes are known once it is planned, is made while the JSON and
// the data before it are written, each piece freed once written, so that its memory serves
// the next (io/late_bytes.hpp).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "io/late_bytes.hpp"

namespace shrt {

class MadeLater : public std::enable_shared_from_this<MadeLater> {
public:
    // What make(i) gives: sizes[i] bytes, or an error; warnings either way.
    struct Piece {
        std::shared_ptr<char[]> bytes;
        std::string error;
        std::vector<std::string> warnings;
    };
    // It must hold no owner of the MadeLater: the last owner's destructor joins the thread
    // that make() runs on.
    using Make = std::function<void(size_t, Piece&)>;

    // make(i) for every i in [0, sizes.size()), in order of i on up to `threads` threads
    // (run_in_order, on a thread of its own), started at once. make(i) must touch only what
    // belongs to i. Once a piece has failed, no piece after it is begun (those begun
    // meanwhile are finished, not given): the first failure is what the operation reports.
    static std::shared_ptr<MadeLater> start(std::vector<uint64_t> sizes, unsigned threads, Make make);
    ~MadeLater();  // stops the work (pieces not begun are not made) and joins its threads

    MadeLater(const MadeLater&) = delete;
    MadeLater& operator=(const MadeLater&) = delete;

    size_t size() const { return sizes_.size(); }
    // Piece i as late bytes for an output.
    std::shared_ptr<LateBytes> piece(size_t i);
    // Waits until every piece up to the first failure (all, if none fails) is made. Then:
    // the first failure, and each piece's warnings.
    void finish();
    std::optional<size_t> first_failure() const;
    const Piece& result(size_t i) const { return pieces_[i]; }  // for i below the first failure

private:
    MadeLater(std::vector<uint64_t> sizes, Make make);
    class Late;
    enum class State : uint8_t { waiting, made, failed, released };
    void make(size_t i);  // run_in_order's work(i): throws Failed when piece i failed
    struct Failed {};
    std::optional<std::string_view> wait(size_t i, std::string& error);
    void release(size_t i);

    const std::vector<uint64_t> sizes_;
    const Make make_;
    std::vector<Piece> pieces_;
    std::vector<State> states_;  // guarded by mutex_, as is the one below
    size_t stop_at_;             // no piece at or past it is given (the first failure + 1, or all)
    std::atomic<bool> stopped_{false};  // the destructor's: no piece is begun any more
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::thread runner_;
};

}  // namespace shrt
