// The one place that owns OpenMP parallelism: a parallel loop and a sum whose
// result does not depend on the number of threads (fixed chunks, summed in order).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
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

// The same with iterations of uneven cost, handed out a few at a time.
template <class Body> void parallel_for_dynamic(std::ptrdiff_t n, Body&& body) {
#pragma omp parallel for schedule(dynamic, 4)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    body(i);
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
