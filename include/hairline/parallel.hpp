// The little parallelism the scene needs: chunked loops over rays and a two-way fork for the BVH
// build. With oneTBB (the CMake target defines HAIRLINE_HAS_TBB when it links TBB::tbb) both run
// on TBB's work-stealing scheduler; without it, loops use std::thread and forks run serially, so
// the header also builds where TBB is absent.
//
// threads: 0 (or negative) means every hardware thread, 1 runs inline on the caller's thread.
// Work is split into chunks by index only, never by timing, so results that depend only on the
// index (every query here) come out identical for any thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#ifdef HAIRLINE_HAS_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>
#endif

namespace hairline::parallel {

inline int hardware_threads() {
#ifdef HAIRLINE_HAS_TBB
    return std::max(1, tbb::this_task_arena::max_concurrency());
#else
    return std::max(1u, std::thread::hardware_concurrency());
#endif
}

inline int resolve_threads(int threads) { return threads <= 0 ? hardware_threads() : threads; }

// fn(begin, end) over [0, n) in chunks of at most `grain` indices.
template <class Fn>
void for_chunks(std::size_t n, std::size_t grain, int threads, Fn&& fn) {
    if (n == 0) return;
    grain = std::max<std::size_t>(grain, 1);
    const int nt = resolve_threads(threads);
    if (nt == 1 || n <= grain) {
        fn(std::size_t{0}, n);
        return;
    }
#ifdef HAIRLINE_HAS_TBB
    auto body = [&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                          [&](const tbb::blocked_range<std::size_t>& r) { fn(r.begin(), r.end()); });
    };
    if (threads <= 0) {
        body();
    } else {
        tbb::task_arena arena(nt);
        arena.execute(body);
    }
#else
    const std::size_t chunks = (n + grain - 1) / grain;
    const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(nt), chunks));
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto work = [&] {
        try {
            for (std::size_t c; (c = next.fetch_add(1)) < chunks;) fn(c * grain, std::min(n, (c + 1) * grain));
        } catch (...) {
            const std::lock_guard<std::mutex> lock(error_mutex);
            if (!error) error = std::current_exception();
            next = chunks;
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(workers - 1));
    for (int i = 1; i < workers; ++i) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
#endif
}

// Runs a() and b(), in parallel when `fork` (and TBB) allows; both have returned afterwards.
template <class A, class B>
void invoke(bool fork, A&& a, B&& b) {
#ifdef HAIRLINE_HAS_TBB
    if (fork) {
        tbb::parallel_invoke(a, b);
        return;
    }
#else
    (void)fork;
#endif
    a();
    b();
}

// Runs fn() with at most `threads` worker threads available to the parallel calls inside it.
template <class Fn>
void with_threads(int threads, Fn&& fn) {
#ifdef HAIRLINE_HAS_TBB
    if (threads > 0) {
        tbb::task_arena arena(threads);
        arena.execute(fn);
        return;
    }
#else
    (void)threads;
#endif
    fn();
}

}  // namespace hairline::parallel
