#include "common/fork_join.h"

#include <chrono>
#include <stdexcept>
#include <string>

namespace kneewear {
namespace {

// How long a helper keeps spinning for the next section before it sleeps:
// longer than the gap between contact evaluations inside a solve, short
// enough that an idle pool costs nothing noticeable.
constexpr std::chrono::microseconds kSpinBeforeSleep{50};

// Tells the core this is a spin-wait, so it yields execution resources to a
// sibling hardware thread (the vCPUs of a virtual machine often are).
inline void pauseSpin() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

}  // namespace

ForkJoinPool::ForkJoinPool(int numThreads) {
    if (numThreads < 1)
        throw std::invalid_argument("ForkJoinPool: numThreads = " + std::to_string(numThreads) +
                                    "; expected >= 1");
    for (int index = 1; index < numThreads; ++index) m_helpers.emplace_back([this, index] { runHelper(index); });
}

ForkJoinPool::~ForkJoinPool() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop.store(true, std::memory_order_release);
        m_generation.fetch_add(1, std::memory_order_release);
    }
    m_wake.notify_all();
    for (std::thread& t : m_helpers) t.join();
}

void ForkJoinPool::runErased(PartFunction call, void* part) {
    if (m_helpers.empty()) {
        call(part, 0);
        return;
    }
    m_call = call;
    m_part = part;
    m_error = nullptr;
    m_pending.store(static_cast<int>(m_helpers.size()), std::memory_order_relaxed);
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_generation.fetch_add(1, std::memory_order_release);
    }
    m_wake.notify_all();
    std::exception_ptr own;
    try {
        call(part, 0);
    } catch (...) {
        own = std::current_exception();
    }
    while (m_pending.load(std::memory_order_acquire) != 0) std::this_thread::yield();
    if (own) std::rethrow_exception(own);
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_error) std::rethrow_exception(m_error);
}

void ForkJoinPool::runHelper(int index) {
    std::uint64_t seen = 0;
    for (;;) {
        const auto spinUntil = std::chrono::steady_clock::now() + kSpinBeforeSleep;
        std::uint64_t generation;
        for (int spins = 0; (generation = m_generation.load(std::memory_order_acquire)) == seen; ++spins) {
            pauseSpin();
            if (spins % 64 != 63 || std::chrono::steady_clock::now() < spinUntil) continue;
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [&] { return m_generation.load(std::memory_order_acquire) != seen; });
        }
        seen = generation;
        if (m_stop.load(std::memory_order_acquire)) return;
        try {
            m_call(m_part, index);
        } catch (...) {
            std::lock_guard<std::mutex> lock(m_mutex);
            if (!m_error) m_error = std::current_exception();
        }
        m_pending.fetch_sub(1, std::memory_order_release);
    }
}

}  // namespace kneewear
