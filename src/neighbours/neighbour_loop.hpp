// The one loop over particles and their neighbours that every pass uses: cells in
// fixed tiles (deterministic sums), the block of cells around each cell gathered
// once into contiguous arrays, and for each particle the list of its neighbours.
#pragma once

#include "neighbour_grid.hpp"
#include "parallel.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace dsph {

// The neighbours of one particle, as slots into its cell block: for the n-th
// neighbour, s = slot[n], its index is j[s] and r_ij = r_i - r_j is (dx[s], dy[s]).
struct NeighbourList {
  std::vector<std::int32_t> slot;
  std::vector<std::uint64_t> mask; // one bit per slot of the block (neighbours_of only)
  std::size_t size = 0;
  const std::int32_t* j = nullptr;
  const double* dx = nullptr;
  const double* dy = nullptr;
  const double* r2 = nullptr;
};

// The points of the block of cells around one cell, in runs of slots that share a
// periodic shift, so that r_i - r_j = (x_i - x_j) - shift exactly as the grid
// computes it.
struct CellBlock {
  struct Run {
    std::size_t end; // the run is [previous run's end, end)
    double shift_x, shift_y;
  };
  std::vector<std::int32_t> index;
  std::vector<double> x, y;
  std::vector<double> normal_x, normal_y, plane; // with gather(..., side) only
  std::vector<Run> runs;
  std::size_t size = 0;
  bool sided = false; // neighbours only on the side of their plane (OtherPoints)
  // Scratch for the displacements of every point of the block from one particle.
  mutable std::vector<double> dx, dy, r2;

  // With `sides` (the OtherPoints), a point of the block is a neighbour of r_i only if
  // (r_i - r_j) . n_j > plane_j.
  void gather(const NeighbourGrid& grid, int cell, const PerAxis<const double*>& r,
              const struct OtherPoints* sides = nullptr);
  // Fills the neighbours of the point (xi, yi) within the support (r2 > 0).
  void neighbours_of(double xi, double yi, double support2, NeighbourList& out) const;
  // Empties the block (a pass without ghosts).
  void clear() {
    size = 0;
    runs.clear();
  }
  // The 64-bit words of a mask with one bit per slot of this block.
  std::size_t mask_words() const { return (size + 63) / 64; }
  // Sets the bits of the list's slots in `mask` (mask_words() words); the list must come
  // from neighbours_of on this block.
  static void mark(const NeighbourList& list, std::size_t words, std::uint64_t* mask);
  // Fills the neighbours of (xi, yi) from the mask of slots neighbours_of found for
  // it: the same list with the same displacements, bit for bit, without the search.
  void listed_neighbours(double xi, double yi, const std::uint64_t* mask, NeighbourList& out) const;

private:
  // Sizes the scratch and `out` for this block and points `out` at them.
  void make_room(NeighbourList& out) const;
};

// The neighbour lists found by one pass over a grid, kept for the next pass over the
// same points (the density gradient records them, the right-hand side replays them):
// per tile of cells, for each particle a mask over the slots of its cell's fluid
// block and one over its ghost block, one bit per slot (about 18 bytes a particle
// for the 100 or so points of a fluid block, 2 words, and 1/8 spare).
class NeighbourLists {
public:
  enum class Use { search, record, replay };

  // Starts a record over `grid` and the ghosts' grid (may be null), in `chunks` tiles.
  void start_record(const NeighbourGrid& grid, const NeighbourGrid* ghosts, std::size_t chunks) {
    chunk_.resize(chunks);
    recorded_ = {&grid, grid.builds(), ghosts, ghosts ? ghosts->builds() : 0};
  }
  // Whether the lists were recorded over these grids as they are now built.
  bool recorded_over(const NeighbourGrid& grid, const NeighbourGrid* ghosts) const {
    return recorded_.grid == &grid && recorded_.grid_builds == grid.builds() &&
           recorded_.ghosts == ghosts && (!ghosts || recorded_.ghost_builds == ghosts->builds());
  }
  std::vector<std::uint64_t>& chunk(std::size_t c) { return chunk_[c]; }
  std::size_t memory_bytes() const {
    std::size_t bytes = 0;
    for (const auto& c : chunk_)
      bytes += c.capacity() * sizeof(std::uint64_t);
    return bytes;
  }

private:
  struct Grids {
    const NeighbourGrid* grid = nullptr;
    long grid_builds = 0;
    const NeighbourGrid* ghosts = nullptr;
    long ghost_builds = 0;
  };
  std::vector<std::vector<std::uint64_t>> chunk_;
  Grids recorded_;
};

// The points of a second grid (the ghosts) that a pass visits beside the fluid;
// its grid must have the same cell layout as the fluid's. With `normal` and `plane`, a
// point j is seen only from r_i with (r_i - r_j) . n_j > plane_j (see ghost_sides()).
struct OtherPoints {
  const NeighbourGrid* grid = nullptr;
  PerAxis<const double*> r{};
  PerAxis<const double*> normal{};
  const double* plane = nullptr;
};

// Which points a pass computes, and the tile whose partial each one's contributions go
// to: its home tile, the tile of its cell when the particles were last sorted (at the
// step's start), which a rank owns for the whole step. The partials then do not depend
// on which cell a particle has moved into since, so a decomposition can add them up as
// one process does.
struct HomeTiles {
  // Per point: its home tile, or < 0 for a point not computed here (a halo's); null:
  // every point is computed and its home tile is that of its cell now.
  const std::int32_t* of_point = nullptr;
  // The home tiles whose partials are returned, ascending; null: every tile of the grid.
  const std::vector<int>* tiles = nullptr;
};

// Partials of `slots` values a particle per home tile, without neighbours: add(i,
// partial) adds particle i's values to the partial of its home tile home_tile[i] (one of
// `tiles`, ascending, or of [0, tile_count) without; particles at -1 are left out),
// each tile's particles in the order of the arrays. The partials are returned in the
// order of the tiles, for a decomposition to add up as one process does.
template <class Add>
std::vector<double> particle_partials(std::size_t n, const std::int32_t* home_tile,
                                      const std::vector<int>* tiles, int tile_count,
                                      std::size_t slots, Add&& add) {
  const std::size_t count = tiles ? tiles->size() : static_cast<std::size_t>(tile_count);
  std::vector<std::int32_t> index(static_cast<std::size_t>(tile_count), -1);
  for (std::size_t k = 0; k < count; ++k)
    index[tiles ? (*tiles)[k] : static_cast<int>(k)] = static_cast<std::int32_t>(k);
  std::vector<double> partials(slots * count, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (home_tile[i] < 0)
      continue;
    const std::int32_t k = index[home_tile[i]];
    if (k < 0)
      throw std::logic_error("particle_partials: a particle's home tile is not among those given");
    add(i, &partials[slots * static_cast<std::size_t>(k)]);
  }
  return partials;
}

// Calls body(i, fluid_neighbours, ghost_neighbours, partial) for every point i of `grid`
// that `home` computes, tile by tile and cell by cell, with its neighbours among the
// points of `grid` and of `ghosts`; `partial` is that of i's home tile. Returns one
// partial (`slots` doubles) a home tile, in the order of home.tiles (or of the grid's
// tiles): each is the sum, tile after tile in the grid's order, of what the tile's
// points added to it, so it is the same for any thread count and any decomposition
// that visits the same points. With Use::record the lists are kept in `lists`, per
// tile; Use::replay reads them back where they were recorded over the same grids as
// built now (and searches otherwise). The points must not have moved since the grids
// were built.
template <class Body>
std::vector<double> tile_partials(const NeighbourGrid& grid, const PerAxis<const double*>& r,
                                  const OtherPoints& ghosts, NeighbourLists* lists,
                                  NeighbourLists::Use use, std::size_t slots, const HomeTiles& home,
                                  Body&& body) {
  using Use = NeighbourLists::Use;
  const double support2 = grid.support() * grid.support();
  const int tiles = grid.tile_count();
  if (!lists || (use == Use::replay && !lists->recorded_over(grid, ghosts.grid)))
    use = Use::search;
  if (use == Use::record)
    lists->start_record(grid, ghosts.grid, static_cast<std::size_t>(tiles));
  // Each tile's additions, as records of [home tile, slots...], in the order they opened.
  std::vector<std::vector<double>> added(static_cast<std::size_t>(slots > 0 ? tiles : 0));
  parallel_for_ranges(tiles, grid.points_before_tile().data(), [&](std::ptrdiff_t t) {
    const int tile = static_cast<int>(t);
    // Kept per thread between tiles and passes: no allocation in a step once warm.
    thread_local CellBlock block, ghost_block;
    thread_local NeighbourList list, ghost_list;
    // The tile's record: written from its start by a record (its size only grows, so a
    // warm record allocates nothing), read from its start by a replay.
    std::vector<std::uint64_t>* kept =
        use == Use::search ? nullptr : &lists->chunk(static_cast<std::size_t>(tile));
    std::size_t used = 0;
    std::vector<double>* records = slots > 0 ? &added[tile] : nullptr;
    std::size_t open = 0; // the record last added to, of home tile open_tile
    std::int32_t open_tile = -1;
    grid.for_each_tile_cell(tile, [&](int c) {
      const auto [first, last] = grid.cell_range(c);
      if (first == last)
        return;
      block.gather(grid, c, r);
      if (ghosts.grid)
        ghost_block.gather(*ghosts.grid, c, ghosts.r, ghosts.plane ? &ghosts : nullptr);
      else
        ghost_block.clear();
      const std::size_t fluid_words = block.mask_words();
      const std::size_t ghost_words = ghost_block.mask_words();
      if (use == Use::record) {
        const std::size_t need =
            used + static_cast<std::size_t>(last - first) * (fluid_words + ghost_words);
        if (kept->size() < need) {
          // Exact capacity (a plain resize would double it): 1/8 over, once warm.
          if (kept->capacity() < need)
            kept->reserve(need + need / 8);
          kept->resize(need);
        }
      }
      for (std::int32_t k = first; k < last; ++k) {
        const std::int32_t i = grid.sorted()[k];
        const std::int32_t home_tile = home.of_point ? home.of_point[i] : tile;
        if (use == Use::replay) {
          block.listed_neighbours(r[0][i], r[1][i], kept->data() + used, list);
          used += fluid_words;
          ghost_block.listed_neighbours(r[0][i], r[1][i], kept->data() + used, ghost_list);
          used += ghost_words;
        } else {
          block.neighbours_of(r[0][i], r[1][i], support2, list);
          ghost_block.neighbours_of(r[0][i], r[1][i], support2, ghost_list);
          if (use == Use::record) {
            CellBlock::mark(list, fluid_words, kept->data() + used);
            used += fluid_words;
            CellBlock::mark(ghost_list, ghost_words, kept->data() + used);
            used += ghost_words;
          }
        }
        if (home_tile < 0)
          continue;
        double* partial = nullptr;
        if (records) {
          if (home_tile != open_tile) {
            open = 0;
            while (open < records->size() && (*records)[open] != home_tile)
              open += 1 + slots;
            if (open == records->size()) {
              records->push_back(home_tile);
              records->insert(records->end(), slots, 0.0);
            }
            open_tile = home_tile;
          }
          partial = records->data() + open + 1;
        }
        body(i, list, ghost_list, partial);
      }
    });
  });
  // The home tiles' partials: their records added tile after tile.
  const std::size_t count = home.tiles ? home.tiles->size() : static_cast<std::size_t>(tiles);
  std::vector<double> partials(count * slots, 0.0);
  if (slots == 0)
    return partials;
  std::vector<std::int32_t> index(static_cast<std::size_t>(tiles), -1);
  for (std::size_t k = 0; k < count; ++k)
    index[home.tiles ? (*home.tiles)[k] : static_cast<int>(k)] = static_cast<std::int32_t>(k);
  for (const std::vector<double>& records : added)
    for (std::size_t at = 0; at < records.size(); at += 1 + slots) {
      const std::int32_t k = index[static_cast<std::size_t>(records[at])];
      if (k < 0)
        throw std::logic_error("tile_partials: a point's home tile is not among those returned");
      for (std::size_t s = 0; s < slots; ++s)
        partials[k * slots + s] += records[at + 1 + s];
    }
  return partials;
}

// The loop over every tile, its partials added in tile order: the result is the same
// for any thread count.
template <class Body>
std::vector<double> for_each_particle(const NeighbourGrid& grid, const PerAxis<const double*>& r,
                                      const OtherPoints& ghosts, NeighbourLists* lists,
                                      NeighbourLists::Use use, std::size_t slots, Body&& body) {
  return sum_in_order(
      tile_partials(grid, r, ghosts, lists, use, slots, HomeTiles{}, std::forward<Body>(body)),
      slots);
}

// The same loop with a fresh search for every particle.
template <class Body>
std::vector<double> for_each_particle(const NeighbourGrid& grid, const PerAxis<const double*>& r,
                                      const OtherPoints& ghosts, std::size_t slots, Body&& body) {
  return for_each_particle(grid, r, ghosts, nullptr, NeighbourLists::Use::search, slots,
                           std::forward<Body>(body));
}

} // namespace dsph
