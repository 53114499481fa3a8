// The pair loops and the neighbour search compiled for each instruction set
// (instruction_set.hpp) give the same bits.
#include "ghost_plates.hpp"
#include "neighbours/instruction_set.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

using namespace dsph;
using namespace dsph::ghost_test;

namespace {

// What one stage computes: the derivative (with the ledger's powers in it), the density
// gradient and the shifting velocity.
std::vector<double> one_stage(const Case& c, const FluidParticles& fluid,
                              const std::vector<Solid>& solids) {
  Simulation sim(c, fluid, solids);
  std::vector<double> out;
  sim.derivative(out);
  const FluidFields& f = sim.fluid_fields();
  for (const auto* v :
       {&f.density_gradient[0], &f.density_gradient[1], &f.shift_velocity[0], &f.shift_velocity[1]})
    out.insert(out.end(), v->begin(), v->end());
  return out;
}

} // namespace

// A disordered box with a tilted plate of ghosts (fluid and ghost lists, the search on
// the plate's side), shifting on, non-uniform p and u: one stage in each set this CPU
// runs, against the baseline, value for value.
TEST_CASE("Every instruction set this CPU runs gives the pair loops' sums bit for bit") {
  Case c = box_case();
  c.scheme.shifting = Shifting::delta_plus;
  c.fluid.nu = 0.01;
  const FluidParticles fluid = fluid_at(
      c, perturbed(whole_box(c.domain), 0.2, 5),
      [](const Vec& x) { return 3.0 + std::sin(3.0 * x[0]) * std::cos(2.0 * x[1]); },
      [](const Vec& x) { return Vec(std::sin(2.0 * x[1]), 0.5 * std::cos(3.0 * x[0])); });
  const std::vector<Solid> solids = {plate(Vec(1.0, 0.45), 0.3, columns(1.0), Vec(1.0, 0.45))};
  const std::vector<InstructionSet> sets = instruction_sets_here();
  const InstructionSet chosen = pair_loop_instruction_set();
  REQUIRE(sets.front() == InstructionSet::baseline);
  if (sets.size() == 1)
    WARN("this CPU runs the baseline only: nothing to compare it with");
  set_pair_loop_instruction_set(InstructionSet::baseline);
  const std::vector<double> baseline = one_stage(c, fluid, solids);
  for (InstructionSet set : sets) {
    INFO("instruction set " << instruction_set_name(set));
    set_pair_loop_instruction_set(set);
    const std::vector<double> out = one_stage(c, fluid, solids);
    REQUIRE(out.size() == baseline.size());
    std::size_t differ = 0;
    double largest = 0.0;
    for (std::size_t k = 0; k < out.size(); ++k)
      if (std::memcmp(&out[k], &baseline[k], sizeof(double)) != 0) {
        ++differ;
        largest = std::max(largest, std::abs(out[k] - baseline[k]));
      }
    INFO(differ << " of " << out.size() << " values differ, by up to " << largest);
    CHECK(differ == 0);
  }
  set_pair_loop_instruction_set(chosen);
  CHECK_THROWS_AS(set_pair_loop_instruction_set(static_cast<InstructionSet>(7)),
                  std::invalid_argument);
}
