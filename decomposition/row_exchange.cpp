// The row exchange as one all-to-all of the counts and one of the rows (MPI_Alltoall,
// MPI_Alltoallv).
#include "row_exchange.hpp"

#include "mpi_session.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace dsph::decomposition {

std::vector<double> exchange_rows(const std::vector<std::vector<double>>& outgoing,
                                  std::size_t width) {
  const int ranks = world_size();
  if (static_cast<int>(outgoing.size()) != ranks)
    throw std::invalid_argument("exchange_rows: rows for " + std::to_string(outgoing.size()) +
                                " ranks, the job has " + std::to_string(ranks));
  std::vector<int> send_count(ranks), send_offset(ranks), receive_count(ranks),
      receive_offset(ranks);
  std::vector<double> send;
  for (int r = 0; r < ranks; ++r) {
    const std::vector<double>& rows = outgoing[r];
    if (width == 0 || rows.size() % width != 0)
      throw std::invalid_argument("exchange_rows: " + std::to_string(rows.size()) +
                                  " values for rank " + std::to_string(r) +
                                  " are not whole rows of " + std::to_string(width));
    if (send.size() + rows.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::length_error("exchange_rows: more than 2^31 values to send");
    send_offset[r] = static_cast<int>(send.size());
    send_count[r] = static_cast<int>(rows.size());
    send.insert(send.end(), rows.begin(), rows.end());
  }
  receive_count = all_to_all_counts(send_count);
  long total = 0;
  for (int r = 0; r < ranks; ++r) {
    receive_offset[r] = static_cast<int>(total);
    total += receive_count[r];
  }
  std::vector<double> received(static_cast<std::size_t>(total));
  all_to_all_values(send.data(), send_count, send_offset, received.data(), receive_count,
                    receive_offset);
  return received;
}

} // namespace dsph::decomposition
