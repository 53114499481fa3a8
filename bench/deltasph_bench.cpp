// deltasph-bench: times the fluid right-hand side on a perturbed periodic lattice, or
// with --case the whole step of a case, and prints one JSON line per thread count. It
// asserts nothing.
#include "case_bench.hpp"
#include "decomposition/mpi_session.hpp"
#include "fluid/initial_conditions.hpp"
#include "neighbours/parallel.hpp"
#include "stepper/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace dsph;

namespace {

void usage() {
  std::fputs("usage: deltasph-bench [--case CASE.toml [--set KEY=VALUE]...] [--particles N]\n"
             "                      [--threads T] [--repeat R]\n"
             "  times the delta-SPH right-hand side (both passes over the neighbours and\n"
             "  the ledger powers) on a perturbed periodic lattice of about N particles;\n"
             "  with --case, R whole steps of the case (fluid, ghost extension, trackers,\n"
             "  ledger) at the resolution that gives about N fluid particles, with the\n"
             "  share of each phase; --set changes a key of the case as `deltasph run --set`\n"
             "  does (e.g. --set scheme.shifting=delta_plus); without --threads it runs\n"
             "  with 1 and with 2 threads.\n"
             "  Under mpirun, --case steps are cut among the ranks: the whole run's and\n"
             "  each rank's updates/s, halo bytes and messages a stage and the imbalance.\n",
             stderr);
}

void bench_lattice(long particles, int threads, int repeat) {
  set_thread_count(threads);
  const long side = std::max(16L, std::lround(std::sqrt(static_cast<double>(particles))));
  Case c;
  c.domain = Domain{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  c.resolution.dx = 1.0 / side;
  c.fluid.nu = 0.01;
  c.fluid.c0 = 10.0;
  c.initial.flow = InitialFlow::taylor_green;
  FluidParticles p = fill_tank(c);
  perturb_positions(p, 0.1, c.resolution.dx, 1);
  Simulation sim(c, std::move(p));
  std::vector<double> dydt;
  sim.derivative(dydt); // warm up: first-touch allocation
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeat; ++k)
    sim.derivative(dydt);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = static_cast<double>(sim.fluid_count());
  const double pairs = static_cast<double>(sim.pair_count());
  std::printf("{\"particles\": %zu, \"threads\": %d, \"particle_stage_updates_per_s\": %.4g, "
              "\"pair_interactions_per_s\": %.4g, \"bytes_per_particle\": %.1f, "
              "\"neighbours_per_particle\": %.1f}\n",
              sim.fluid_count(), threads, n * repeat / seconds, pairs * repeat / seconds,
              sim.memory_bytes() / n, pairs / n);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  // Under mpirun, --case steps are cut among the ranks.
  const dsph::decomposition::MpiSession mpi(argc, argv);
  long particles = 100000;
  int threads = 0;
  int repeat = 0;
  std::string case_path;
  std::vector<std::string> settings;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--case" && k + 1 < argc) {
      case_path = argv[++k];
    } else if (a == "--set" && k + 1 < argc) {
      settings.push_back(argv[++k]);
    } else if ((a == "--particles" || a == "--threads" || a == "--repeat") && k + 1 < argc) {
      const long v = std::atol(argv[++k]);
      if (v < 1) {
        usage();
        return 1;
      }
      if (a == "--particles")
        particles = v;
      else if (a == "--threads")
        threads = static_cast<int>(v);
      else
        repeat = static_cast<int>(v);
    } else {
      usage();
      return a == "--help" || a == "-h" ? 0 : 1;
    }
  }
  if (!settings.empty() && case_path.empty()) {
    usage();
    return 1;
  }
  if (repeat == 0)
    repeat = static_cast<int>(std::max(3L, (case_path.empty() ? 2000000L : 500000L) / particles));
  try {
    const std::vector<int> counts =
        threads > 0 ? std::vector<int>{threads} : std::vector<int>{1, 2};
    for (int t : counts) {
      if (case_path.empty())
        bench_lattice(particles, t, repeat);
      else
        dsph::bench::bench_case(case_path, settings, particles, t, repeat);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deltasph-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
