// Pieces made on threads of their own while a writer waits for them in order.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "ops/made_later.hpp"

namespace shrt {
namespace {

// Piece i: 3i + 1 bytes (or `size`) of value i, in memory that counts its frees.
struct Counted {
    std::atomic<int> made{0}, freed{0};
    MadeLater::Make make(size_t fail_at = SIZE_MAX, size_t size = 0) {  // 0: 3i + 1 bytes
        return [this, fail_at, size](size_t i, MadeLater::Piece& p) {
            ++made;
            p.warnings = {"piece " + std::to_string(i)};
            if (i == fail_at) {
                p.error = "piece " + std::to_string(i) + " cannot be made";
                return;
            }
            const size_t n = size ? size : 3 * i + 1;
            p.bytes = std::shared_ptr<char[]>(new char[n], [this](char* b) {
                delete[] b;
                ++freed;
            });
            std::fill(p.bytes.get(), p.bytes.get() + n, static_cast<char>(i));
        };
    }
};

std::vector<uint64_t> sizes(size_t n) {
    std::vector<uint64_t> out;
    for (size_t i = 0; i < n; ++i) out.push_back(3 * i + 1);
    return out;
}

TEST(MadeLater, GivesEachPieceInOrderAndFreesItOnceWritten) {
    Counted counted;
    std::shared_ptr<MadeLater> later = MadeLater::start(sizes(40), 2, counted.make());
    for (size_t i = 0; i < later->size(); ++i) {
        std::shared_ptr<LateBytes> piece = later->piece(i);
        ASSERT_EQ(piece->size(), 3 * i + 1);
        std::string error;
        std::optional<std::string_view> bytes = piece->wait(error);
        ASSERT_TRUE(bytes) << error;
        EXPECT_EQ(*bytes, std::string(3 * i + 1, static_cast<char>(i)));
        const int freed = counted.freed;
        piece->release();
        EXPECT_EQ(counted.freed, freed + 1) << "piece " << i;
        EXPECT_FALSE(piece->wait(error));  // given once
        EXPECT_EQ(error, "internal: a piece made later was asked for after it was written");
    }
    later->finish();
    EXPECT_FALSE(later->first_failure());
    EXPECT_EQ(later->result(7).warnings, std::vector<std::string>{"piece 7"});
    EXPECT_EQ(counted.made, 40);
}

TEST(MadeLater, BeginsNoPiecePastTheFirstFailure) {
    // One thread, so that which pieces are begun does not depend on timing: those up to
    // the failure, none after it.
    Counted one;
    {
        std::shared_ptr<MadeLater> later = MadeLater::start(sizes(400), 1, one.make(5));
        later->finish();
        EXPECT_EQ(later->first_failure(), std::optional<size_t>(5));
    }
    EXPECT_EQ(one.made, 6);
    Counted counted;
    std::shared_ptr<MadeLater> later = MadeLater::start(sizes(400), 2, counted.make(5));
    std::string error;
    for (size_t i = 0; i < 5; ++i) ASSERT_TRUE(later->piece(i)->wait(error)) << error;
    EXPECT_FALSE(later->piece(5)->wait(error));
    EXPECT_EQ(error, "piece 5 cannot be made");
    // A piece past the failure is never made: waiting for it gives the failure too.
    error.clear();
    EXPECT_FALSE(later->piece(300)->wait(error));
    EXPECT_EQ(error, "piece 5 cannot be made");
    later->finish();
    EXPECT_EQ(later->first_failure(), std::optional<size_t>(5));
    EXPECT_EQ(later->result(4).warnings, std::vector<std::string>{"piece 4"});
}

TEST(MadeLater, GoesWithoutBeingWaitedFor) {
    Counted counted;
    {
        std::shared_ptr<MadeLater> later =
            MadeLater::start(std::vector<uint64_t>(100000, 1), 2, counted.make(SIZE_MAX, 1));
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }  // stops the threads and frees what was made
    EXPECT_LT(counted.made, 100000);
    EXPECT_EQ(counted.freed, counted.made);
}

}  // namespace
}  // namespace shrt
