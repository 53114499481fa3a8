// Catch2's runner inside MPI: every rank runs every test; a failure on any rank fails
// the job's exit status, which mpirun passes on.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "decomposition/mpi_session.hpp"

int main(int argc, char* argv[]) {
  dsph::decomposition::MpiSession mpi(argc, argv);
  const int failed = Catch::Session().run(argc, argv);
  // Every rank reports its own failures; the job fails if any rank did.
  return dsph::decomposition::sum_over_ranks(failed) > 0 ? 1 : 0;
}
