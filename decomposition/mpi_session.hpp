// The job's processes: MPI started and finished once per process, where this process
// stands in MPI_COMM_WORLD, and every collective the decomposition layer calls. This is
// the one place that names MPI (mpi_session.cpp); in a build without MPI the same
// functions are those of a job of one process, so the rest of the code reads the same
// for one rank and many, and only ever sees ranks as ints.
#pragma once

#include <string>
#include <vector>

namespace dsph::decomposition {

class MpiSession {
public:
  // MPI_Init_thread with MPI_THREAD_FUNNELED, as the MPI standard starts a process of a
  // job (alone, or one of mpirun's): OpenMP threads run inside each rank, only the main
  // thread calls MPI. Nothing in a build without MPI.
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// Whether this build calls MPI (it was found when it was configured).
bool built_with_mpi();
// Where this process stands in the job: rank 0 of 1 before an MpiSession, and in a build
// without MPI.
int world_rank();
int world_size();
// Whether this process is the job's first, the one that writes and prints.
inline bool first_rank() {
  return world_rank() == 0;
}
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

// The exchanges' own collectives (row_exchange.cpp, tile_reduction.cpp), on plain arrays.
// One count to each rank (send[r] to rank r); returns the one from each.
std::vector<int> all_to_all_counts(const std::vector<int>& send);
// count[r] values from send + offset[r] to rank r; theirs into received at the offsets
// of receive_count and receive_offset.
void all_to_all_values(const double* send, const std::vector<int>& send_count,
                       const std::vector<int>& send_offset, double* received,
                       const std::vector<int>& receive_count,
                       const std::vector<int>& receive_offset);
// Every rank's `mine` on rank 0, one a rank (elsewhere: empty).
std::vector<int> gather_counts_to_first(int mine);
// `count` values of each rank to rank 0, rank r's at all + offset[r] (count[r] of them;
// count and offset read on rank 0 only).
void gather_to_first(const int* mine, int count, int* all, const std::vector<int>& counts,
                     const std::vector<int>& offsets);
void gather_to_first(const double* mine, int count, double* all, const std::vector<int>& counts,
                     const std::vector<int>& offsets);
// Rank 0's `count` values at `values`, on every rank.
void broadcast_from_first(double* values, int count);

} // namespace dsph::decomposition
