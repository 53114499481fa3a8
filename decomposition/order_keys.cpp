// Order keys from the sorted grid, and the permutation that sorts by them.
#include "order_keys.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace dsph::decomposition {

std::vector<std::uint64_t> order_keys(const NeighbourGrid& grid) {
  const std::vector<std::int32_t>& sorted = grid.sorted();
  std::vector<std::uint64_t> keys(sorted.size());
  for (std::size_t c = 0; c < grid.cell_count(); ++c) {
    const auto [first, last] = grid.cell_range(static_cast<int>(c));
    if (last - first > (1 << key_cell_shift))
      throw std::length_error("cell " + std::to_string(c) + " holds " +
                              std::to_string(last - first) + " particles, more than 2^16");
    for (std::int32_t k = first; k < last; ++k)
      keys[sorted[k]] =
          (static_cast<std::uint64_t>(c) << key_cell_shift) | static_cast<std::uint64_t>(k - first);
  }
  return keys;
}

std::vector<std::int32_t> key_order(const std::vector<std::uint64_t>& keys, std::size_t ascending) {
  auto by_key = [&](std::int32_t a, std::int32_t b) { return keys[a] < keys[b]; };
  std::vector<std::int32_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  const auto split = order.begin() + static_cast<std::ptrdiff_t>(ascending);
  if (ascending > keys.size() ||
      !std::is_sorted(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(ascending))) {
    std::sort(order.begin(), order.end(), by_key);
    return order;
  }
  std::sort(split, order.end(), by_key);
  std::inplace_merge(order.begin(), split, order.end(), by_key);
  return order;
}

} // namespace dsph::decomposition
