// MPI's start and end, and the few collectives on plain counts.
#include "mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>

namespace dsph::decomposition {

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

bool mpi_started() {
  int started = 0;
  MPI_Initialized(&started);
  return started != 0;
}

int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  int size = 1;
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
  MPI_Bcast(values.data(), static_cast<int>(size), MPI_DOUBLE, 0, MPI_COMM_WORLD);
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
  MPI_Abort(MPI_COMM_WORLD, status);
  std::abort(); // not reached
}

} // namespace dsph::decomposition
