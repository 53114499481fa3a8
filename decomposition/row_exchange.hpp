// Particles between ranks, as rows of doubles of one width (the halo exchange before a
// pass, the migration at the end of a step): every rank sends its rows for each rank
// and receives theirs, in an order that does not depend on timing.
#pragma once

#include <cstddef>
#include <vector>

namespace dsph::decomposition {

// outgoing[r]: the rows (each `width` doubles, one after the other) this rank sends to
// rank r (outgoing.size() == world_size(); its own entry is sent to itself). Returns the
// rows received: those of rank 0 first, then rank 1's, ..., each rank's in the order it
// sent them. Collective: every rank calls it with the same width.
std::vector<double> exchange_rows(const std::vector<std::vector<double>>& outgoing,
                                  std::size_t width);

} // namespace dsph::decomposition
