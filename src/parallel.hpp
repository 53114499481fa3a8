// The one place that owns OpenMP parallelism: a parallel loop and a sum whose
// result does not depend on the number of threads (fixed chunks, summed in order).
#pragma once

#include <algorithm>
#include <array>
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

// body(begin, end) for one contiguous range [begin, end) of [0, n) a thread, the
// ranges of about equal work: work_before[i] is the work of [0, i) (n + 1 values,
// non-decreasing). Each thread then keeps to the same part of the arrays from pass to
// pass, as parallel_for's threads do (the particles are sorted by cell), so that what
// it wrote in one pass is still in its own core's caches in the next. Measured on the
// cylinder at 10^6 particles, 2 threads: the passes' speed-up over 1 thread was
// 1.71-1.91 with the tiles handed out 4 at a time, 1.96-1.97 this way.
template <class Body>
void parallel_for_ranges(std::ptrdiff_t n, const std::int64_t* work_before, Body&& body) {
  const std::vector<std::ptrdiff_t> start = equal_work_ranges(n, work_before, thread_count());
  const int ranges = static_cast<int>(start.size()) - 1;
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < ranges; ++k)
    body(start[k], start[k + 1]);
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
