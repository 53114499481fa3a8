// The one place that owns OpenMP parallelism: a parallel loop and a sum whose
// result does not depend on the number of threads (fixed chunks, summed in order).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dsph {

void set_thread_count(int threads);
int thread_count();

template <class Body> void parallel_for(std::ptrdiff_t n, Body&& body) {
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    body(i);
}

// [0, n) cut into `parts` contiguous ranges of about equal work (work_before: see
// parallel_for_ranges): range k is [start[k], start[k + 1]), each boundary the index
// whose work before it is nearest k / parts of the whole.
std::vector<std::ptrdiff_t> equal_work_ranges(std::ptrdiff_t n, const std::int64_t* work_before,
                                              int parts);

// The indices of one range [begin, end), claimed one at a time by its owner from the
// front and by the threads that have finished their own ranges from the back.
class RangeClaims {
public:
  void reset(std::ptrdiff_t begin, std::ptrdiff_t end) {
    bounds_.store(pack(begin, end), std::memory_order_relaxed);
  }
  // The next index from the front, or -1 once the range is used up.
  std::ptrdiff_t from_front() { return claim(true); }
  // The next index from the back, or -1 once the range is used up.
  std::ptrdiff_t from_back() { return claim(false); }

private:
  std::atomic<std::uint64_t> bounds_{0}; // begin in the low 32 bits, end in the high
  static std::uint64_t pack(std::ptrdiff_t begin, std::ptrdiff_t end) {
    return static_cast<std::uint64_t>(begin) | static_cast<std::uint64_t>(end) << 32;
  }
  std::ptrdiff_t claim(bool front) {
    std::uint64_t now = bounds_.load(std::memory_order_relaxed);
    for (;;) {
      const auto begin = static_cast<std::ptrdiff_t>(now & 0xffffffffu);
      const auto end = static_cast<std::ptrdiff_t>(now >> 32);
      if (begin >= end)
        return -1;
      const std::uint64_t next = front ? pack(begin + 1, end) : pack(begin, end - 1);
      if (bounds_.compare_exchange_weak(now, next, std::memory_order_relaxed))
        return front ? begin : end - 1;
    }
  }
};

// body(i) for every i of [0, n) (n < 2^31), each thread starting on its own contiguous
// range of about equal work (equal_work_ranges; work_before[i] is the work of [0, i),
// n + 1 values, non-decreasing) and, once through it, taking what is left of the
// others' from their back ends. Each thread then mostly keeps to the same part of the
// arrays from pass to pass, as parallel_for's threads do (the particles are sorted by
// cell), so that what it wrote in one pass is still in its own core's caches in the
// next; a thread slowed down (by the machine) is relieved of its range's tail. Measured
// on the cylinder at 10^6 particles, 2 threads: the passes' speed-up over 1 thread was
// 1.71 (right-hand side) and 1.91 (density gradient) with the tiles handed out 4 at a
// time, 1.96-1.97 with the ranges alone.
template <class Body>
void parallel_for_ranges(std::ptrdiff_t n, const std::int64_t* work_before, Body&& body) {
  const int threads = thread_count();
  const std::vector<std::ptrdiff_t> start = equal_work_ranges(n, work_before, threads);
  std::vector<RangeClaims> claims(static_cast<std::size_t>(threads));
  for (int k = 0; k < threads; ++k)
    claims[k].reset(start[k], start[k + 1]);
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < threads; ++k) {
    for (std::ptrdiff_t i = claims[k].from_front(); i >= 0; i = claims[k].from_front())
      body(i);
    for (int other = 1; other < threads; ++other) {
      RangeClaims& theirs = claims[(k + other) % threads];
      for (std::ptrdiff_t i = theirs.from_back(); i >= 0; i = theirs.from_back())
        body(i);
    }
  }
}

// Loop over [0, n) in chunks of fixed size; `body(begin, end, partial)` adds the
// chunk's contributions to `partial` (`slots` doubles, zeroed). Returns the partials,
// chunk after chunk (`slots` doubles each), whatever thread computed them.
template <class Body>
std::vector<double> chunk_partials(std::ptrdiff_t n, std::size_t slots, Body&& body,
                                   std::ptrdiff_t chunk = 1024) {
  const std::ptrdiff_t chunks = (n + chunk - 1) / chunk;
  std::vector<double> partial(static_cast<std::size_t>(chunks) * slots, 0.0);
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t c = 0; c < chunks; ++c)
    body(c * chunk, std::min(n, (c + 1) * chunk), partial.data() + c * slots);
  return partial;
}

// The partials (`slots` doubles each) added one after the other, in their order.
inline std::vector<double> sum_in_order(const std::vector<double>& partials, std::size_t slots) {
  std::vector<double> total(slots, 0.0);
  for (std::size_t c = 0; slots > 0 && c < partials.size() / slots; ++c)
    for (std::size_t k = 0; k < slots; ++k)
      total[k] += partials[c * slots + k];
  return total;
}

// The chunks' partials added in chunk order: the result is bitwise the same for any
// thread count.
template <class Body>
std::vector<double> deterministic_sum(std::ptrdiff_t n, std::size_t slots, Body&& body,
                                      std::ptrdiff_t chunk = 1024) {
  return sum_in_order(chunk_partials(n, slots, std::forward<Body>(body), chunk), slots);
}

} // namespace dsph
