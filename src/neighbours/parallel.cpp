// Thread-count control for the OpenMP loops of parallel.hpp.
#include "parallel.hpp"

#include <omp.h>

#include <algorithm>

namespace dsph {

void set_thread_count(int threads) {
  omp_set_num_threads(std::max(1, threads));
}

int thread_count() {
  return omp_get_max_threads();
}

std::vector<std::ptrdiff_t> equal_work_ranges(std::ptrdiff_t n, const std::int64_t* work_before,
                                              int parts) {
  std::vector<std::ptrdiff_t> start(static_cast<std::size_t>(parts) + 1, n);
  const double total = static_cast<double>(work_before[n]);
  for (int k = 0; k < parts; ++k) {
    // The i whose work before it is nearest k / parts of the whole.
    const double target = total * k / parts;
    std::ptrdiff_t i =
        std::lower_bound(work_before, work_before + n, target,
                         [](std::int64_t w, double t) { return static_cast<double>(w) < t; }) -
        work_before;
    if (i > 0 && target - static_cast<double>(work_before[i - 1]) <
                     static_cast<double>(work_before[i]) - target)
      --i;
    start[static_cast<std::size_t>(k)] = k == 0 ? 0 : i;
  }
  return start;
}

} // namespace dsph
