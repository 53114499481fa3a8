// MPI started and finished once per process, and where this process stands in
// MPI_COMM_WORLD. The only header of the decomposition layer that names MPI's types is
// the .cpp files'; the rest of the code sees ranks as ints.
#pragma once

#include <string>
#include <vector>

namespace dsph::decomposition {

class MpiSession {
public:
  // MPI_Init_thread with MPI_THREAD_FUNNELED: OpenMP threads run inside each rank, only
  // the main thread calls MPI.
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// Whether MPI has been started in this process (by an MpiSession).
bool mpi_started();
int world_rank();
int world_size();
// The sum over the ranks of a count, on every rank.
long sum_over_ranks(long value);
// The largest over the ranks of a count, on every rank.
long max_over_ranks(long value);
// The element-wise sum over the ranks, on every rank. Exact for whole numbers below 2^53
// (counts); other values would depend on MPI's order of addition.
std::vector<double> sum_counts_over_ranks(const std::vector<double>& values);
// Rank 0's values, on every rank (the others' `values` are replaced). Collective.
void broadcast_from_first(std::vector<double>& values);
// The message of the lowest rank whose `mine` is not empty, on every rank; empty if
// every rank's is. Collective.
std::string first_message(const std::string& mine);
// Ends every rank of the job at once, with this status.
[[noreturn]] void abort_all(int status);

} // namespace dsph::decomposition
