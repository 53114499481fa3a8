// The decomposition layer built without MPI (mpi_session.cpp without DELTASPH_MPI): a job
// of one process, whose exchanges give back what it sent and whose sums over the tiles
// are one process's, bit for bit.
#include "decomposition/mpi_session.hpp"
#include "decomposition/row_exchange.hpp"
#include "decomposition/tile_reduction.hpp"
#include "neighbours/parallel.hpp"

#include <catch2/catch.hpp>

using namespace dsph;
using namespace dsph::decomposition;

TEST_CASE("without MPI the job is one rank, and its collectives give back its own values") {
  int argc = 0;
  char** argv = nullptr;
  const MpiSession session(argc, argv);
  CHECK_FALSE(built_with_mpi());
  CHECK(world_size() == 1);
  CHECK(world_rank() == 0);
  CHECK(first_rank());
  CHECK(sum_over_ranks(7) == 7);
  CHECK(max_over_ranks(-3) == -3);
  CHECK(first_message("") == "");
  CHECK(first_message("diverged") == "diverged");
  std::vector<double> counts = {1.0, 2.0};
  CHECK(sum_counts_over_ranks(counts) == counts);
  broadcast_from_first(counts);
  CHECK(counts == std::vector<double>{1.0, 2.0});

  // Rows to itself come back as they were sent; rows not whole are refused.
  const std::vector<std::vector<double>> outgoing = {{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}};
  CHECK(exchange_rows(outgoing, 3) == outgoing[0]);
  CHECK_THROWS(exchange_rows(outgoing, 4));
  CHECK_THROWS(exchange_rows({{}, {}}, 1)); // rows for two ranks in a job of one
}

TEST_CASE("without MPI the sum over the tiles is one process's, in tile order") {
  // Three tiles given out of order, two slots each: summed in tile order.
  const std::vector<int> tiles = {2, 0, 1};
  const std::vector<double> partials = {0.1, 1e16, 0.2, -1e16, 0.3, 1.0};
  const std::vector<double> in_order = {0.2, -1e16, 0.3, 1.0, 0.1, 1e16};
  const std::vector<double> total = sum_over_tiles(tiles, partials, 2, 3);
  const std::vector<double> expected = sum_in_order(in_order, 2);
  REQUIRE(total.size() == 2);
  CHECK(total[0] == expected[0]);
  CHECK(total[1] == expected[1]);
  CHECK(total[0] == (0.2 + 0.3) + 0.1);
}
