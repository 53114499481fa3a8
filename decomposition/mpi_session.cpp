// MPI's start and end and the collectives of the decomposition layer: the only file that
// calls MPI, and the only one that asks whether the build has it (DELTASPH_MPI, set by
// decomposition/CMakeLists.txt). Without MPI, the same functions for a job of one process.
#include "mpi_session.hpp"

#if DELTASPH_MPI
#include <mpi.h>
#endif

#include <algorithm>
#include <cstdlib>

namespace dsph::decomposition {

#if DELTASPH_MPI

namespace {
bool started() {
  int flag = 0;
  MPI_Initialized(&flag);
  if (!flag)
    return false;
  MPI_Finalized(&flag);
  return !flag;
}
} // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  // Open MPI starts a process launched alone (a singleton) with a helper daemon that takes
  // about 2 % of a core beside the run and a quarter of a second to start; asked to stay
  // isolated it does without (it would only serve MPI_Comm_spawn, unused here). Not
  // overwritten if set; ignored under mpirun and by other MPI implementations.
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

bool built_with_mpi() {
  return true;
}

int world_rank() {
  int rank = 0;
  if (started())
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  int size = 1;
  if (started())
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

long sum_over_ranks(long value) {
  long total = 0;
  MPI_Allreduce(&value, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

long max_over_ranks(long value) {
  long largest = 0;
  MPI_Allreduce(&value, &largest, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
  return largest;
}

std::vector<double> sum_counts_over_ranks(const std::vector<double>& values) {
  std::vector<double> total(values.size(), 0.0);
  MPI_Allreduce(values.data(), total.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
  return total;
}

void broadcast_from_first(std::vector<double>& values) {
  long size = static_cast<long>(values.size());
  MPI_Bcast(&size, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  values.resize(static_cast<std::size_t>(size));
  broadcast_from_first(values.data(), static_cast<int>(size));
}

std::string first_message(const std::string& mine) {
  const int size = world_size();
  const int candidate = mine.empty() ? size : world_rank();
  int first = size;
  MPI_Allreduce(&candidate, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size)
    return {};
  int length = static_cast<int>(mine.size());
  MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
  std::string message =
      world_rank() == first ? mine : std::string(static_cast<std::size_t>(length), ' ');
  MPI_Bcast(message.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
  return message;
}

void abort_all(int status) {
  if (started() && world_size() > 1)
    MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

std::vector<int> all_to_all_counts(const std::vector<int>& send) {
  std::vector<int> received(send.size());
  MPI_Alltoall(send.data(), 1, MPI_INT, received.data(), 1, MPI_INT, MPI_COMM_WORLD);
  return received;
}

void all_to_all_values(const double* send, const std::vector<int>& send_count,
                       const std::vector<int>& send_offset, double* received,
                       const std::vector<int>& receive_count,
                       const std::vector<int>& receive_offset) {
  MPI_Alltoallv(send, send_count.data(), send_offset.data(), MPI_DOUBLE, received,
                receive_count.data(), receive_offset.data(), MPI_DOUBLE, MPI_COMM_WORLD);
}

std::vector<int> gather_counts_to_first(int mine) {
  std::vector<int> counts(world_rank() == 0 ? static_cast<std::size_t>(world_size()) : 0);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  return counts;
}

void gather_to_first(const int* mine, int count, int* all, const std::vector<int>& counts,
                     const std::vector<int>& offsets) {
  MPI_Gatherv(mine, count, MPI_INT, all, counts.data(), offsets.data(), MPI_INT, 0, MPI_COMM_WORLD);
}

void gather_to_first(const double* mine, int count, double* all, const std::vector<int>& counts,
                     const std::vector<int>& offsets) {
  MPI_Gatherv(mine, count, MPI_DOUBLE, all, counts.data(), offsets.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
}

void broadcast_from_first(double* values, int count) {
  MPI_Bcast(values, count, MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

#else // a job of one process

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;
bool built_with_mpi() {
  return false;
}
int world_rank() {
  return 0;
}
int world_size() {
  return 1;
}
long sum_over_ranks(long value) {
  return value;
}
long max_over_ranks(long value) {
  return value;
}
std::vector<double> sum_counts_over_ranks(const std::vector<double>& values) {
  return values;
}
void broadcast_from_first(std::vector<double>&) {}
std::string first_message(const std::string& mine) {
  return mine;
}
void abort_all(int status) {
  std::exit(status);
}
std::vector<int> all_to_all_counts(const std::vector<int>& send) {
  return send;
}
void all_to_all_values(const double* send, const std::vector<int>& send_count,
                       const std::vector<int>& send_offset, double* received,
                       const std::vector<int>&, const std::vector<int>& receive_offset) {
  std::copy(send + send_offset[0], send + send_offset[0] + send_count[0],
            received + receive_offset[0]);
}
std::vector<int> gather_counts_to_first(int mine) {
  return {mine};
}
void gather_to_first(const int* mine, int count, int* all, const std::vector<int>&,
                     const std::vector<int>& offsets) {
  std::copy(mine, mine + count, all + offsets[0]);
}
void gather_to_first(const double* mine, int count, double* all, const std::vector<int>&,
                     const std::vector<int>& offsets) {
  std::copy(mine, mine + count, all + offsets[0]);
}
void broadcast_from_first(double*, int) {}

#endif

} // namespace dsph::decomposition
