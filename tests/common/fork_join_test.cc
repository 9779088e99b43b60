#include "common/fork_join.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace kneewear {

TEST(ForkJoinPool, EveryPartRunsOncePerSectionAndPart0OnTheCaller) {
    for (int threads : {1, 2, 3}) {
        ForkJoinPool pool(threads);
        ASSERT_EQ(pool.getNumThreads(), threads);
        std::vector<std::atomic<int>> calls(threads);
        std::thread::id part0;
        const int sections = 2000;  // back to back (spinning helpers) and after sleeps
        for (int s = 0; s < sections; ++s) {
            if (s % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
            pool.run([&](int part) {
                ++calls[part];
                if (part == 0) part0 = std::this_thread::get_id();
            });
            ASSERT_EQ(part0, std::this_thread::get_id());
        }
        for (int p = 0; p < threads; ++p) EXPECT_EQ(calls[p], sections) << threads << " threads, part " << p;
    }
}

TEST(ForkJoinPool, RunReturnsOnlyAfterEveryPartFinished) {
    ForkJoinPool pool(2);
    std::vector<int> out(2, 0);
    for (int s = 1; s <= 200; ++s) {
        pool.run([&](int part) {
            if (part == 1) std::this_thread::sleep_for(std::chrono::microseconds(50));
            out[part] = s;
        });
        ASSERT_EQ(out[0], s);
        ASSERT_EQ(out[1], s);
    }
}

TEST(ForkJoinPool, AHelpersExceptionReachesTheCaller) {
    ForkJoinPool pool(2);
    EXPECT_THROW(pool.run([](int part) {
        if (part == 1) throw std::runtime_error("part 1 failed");
    }),
                 std::runtime_error);
    // The pool still works afterwards.
    std::atomic<int> n{0};
    pool.run([&](int) { ++n; });
    EXPECT_EQ(n, 2);
}

TEST(ForkJoinPool, NoThreadsIsAnError) {
    try {
        ForkJoinPool pool(0);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("numThreads = 0"), std::string::npos) << e.what();
    }
}

}  // namespace kneewear
