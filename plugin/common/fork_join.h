// A fork-join pool for short parallel sections (one contact evaluation:
// 0.1-5 ms). The caller runs part 0 itself; helper threads spin briefly
// between sections before sleeping, so a hand-off costs about a microsecond
// when sections come back to back, where SimTK::ParallelExecutor's
// condition-variable wake-up costs tens (`kneewear bench cycle` prints both).
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace kneewear {

class ForkJoinPool {
public:
    /// `numThreads` >= 1 threads in all, the caller's included.
    explicit ForkJoinPool(int numThreads);
    ~ForkJoinPool();
    ForkJoinPool(const ForkJoinPool&) = delete;
    ForkJoinPool& operator=(const ForkJoinPool&) = delete;

    int getNumThreads() const { return static_cast<int>(m_helpers.size()) + 1; }
    /// Processors on this machine (at least 1): the default thread count.
    static int getNumProcessors() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

    /// Calls part(i) once for every i in [0, getNumThreads()), part(0) on the
    /// calling thread, and returns when all have returned. If parts throw, one
    /// exception is rethrown here: part 0's if it threw, otherwise the one a
    /// helper stored first (first in time, not in index). One caller at a time. `part` is
    /// called by reference, never copied: a section allocates nothing.
    template <class Part>
    void run(Part&& part) {
        using P = std::remove_reference_t<Part>;
        runErased([](void* p, int i) { (*static_cast<P*>(p))(i); },
                  const_cast<void*>(static_cast<const void*>(std::addressof(part))));
    }

private:
    using PartFunction = void (*)(void* part, int index);
    void runErased(PartFunction call, void* part);
    void runHelper(int index);

    std::vector<std::thread> m_helpers;
    PartFunction m_call = nullptr;   // the current section's part, type-erased
    void* m_part = nullptr;
    std::atomic<std::uint64_t> m_generation{0};  // one per run(): helpers wait for it to change
    std::atomic<int> m_pending{0};                // helpers still running the current section
    std::atomic<bool> m_stop{false};
    std::mutex m_mutex;                           // guards sleeping and m_error
    std::condition_variable m_wake;
    std::exception_ptr m_error;
};

}  // namespace kneewear
