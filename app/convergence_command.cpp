// `deltasph convergence`: the case at several resolutions D/dx, one after the other,
// and the observed convergence of the extra power terms of eq. (18) and of the bodies'
// force coefficients (force_convergence.hpp).
#include "commands.hpp"
#include "decomposition/mpi_session.hpp"
#include "flow_defaults.hpp"
#include "force_convergence.hpp"
#include "run_simulation.hpp"

#include "base/atomic_file.hpp"
#include "io/csv_table.hpp"
#include "io/summary.hpp"
#include "ledger_plots.hpp"
#include "neighbours/parallel.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

namespace dsph::app {

namespace {

// Time means and maxima of |dP_V|, |dP_P|, |dP_C|, |dP_P + dP_C| over the ledger rows.
struct ExtraTerms {
  double mean[4] = {0, 0, 0, 0};
  double max[4] = {0, 0, 0, 0};
  double dW_end = 0.0;
};

ExtraTerms measure(const LedgerHistory& ledger) {
  ExtraTerms e;
  // Trapezoidal time mean over the samples (they need not be evenly spaced).
  double duration = 0.0;
  const std::vector<double> t = ledger.column("t"), dP_V = ledger.column("dP_V"),
                            dP_P = ledger.column("dP_P"), dP_C = ledger.column("dP_C"),
                            dW = ledger.column("dW");
  auto terms = [&](std::size_t k) {
    return std::array<double, 4>{std::abs(dP_V[k]), std::abs(dP_P[k]), std::abs(dP_C[k]),
                                 std::abs(dP_P[k] + dP_C[k])};
  };
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto v = terms(k);
    for (int q = 0; q < 4; ++q)
      e.max[q] = std::max(e.max[q], v[q]);
    if (k == 0)
      continue;
    const double dt = t[k] - t[k - 1];
    const auto u = terms(k - 1);
    for (int q = 0; q < 4; ++q)
      e.mean[q] += 0.5 * (u[q] + v[q]) * dt;
    duration += dt;
  }
  for (int q = 0; q < 4; ++q)
    e.mean[q] = duration > 0 ? e.mean[q] / duration : 0.0;
  if (!dW.empty())
    e.dW_end = dW.back();
  return e;
}

// The ledger of a finished run of the same resolved case in `dir` (--reuse), or nothing
// when the folder holds no run, an unfinished one or one of another case.
std::optional<LedgerHistory> finished_run(const std::filesystem::path& dir,
                                          const std::string& resolved_toml) {
  if (io::read_summary_status(dir / "summary.json") != "finished" ||
      read_whole_file((dir / "case.toml").string()) != resolved_toml)
    return std::nullopt;
  io::CsvRows table = io::read_csv(dir / "ledger.csv");
  return LedgerHistory{std::move(table.columns), std::move(table.rows)};
}

} // namespace

int convergence_command(const Options& options) {
  if (options.threads > 0)
    set_thread_count(options.threads);
  const std::filesystem::path out = options.out_dir ? *options.out_dir : "out/convergence";
  // Every resolution's case read before anything is written: a bad key or value stops the
  // study with nothing on disk.
  std::vector<io::LoadedCase> cases;
  for (const double resolution : options.resolutions)
    cases.push_back(load_run_case(*options.case_path, options.overrides, resolution));
  std::filesystem::create_directories(out);
  std::vector<ExtraTerms> measured;
  std::vector<ForceMeans> forces;
  std::vector<ResolvedRun> runs;
  Case plotted;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const double resolution = options.resolutions[k];
    const io::LoadedCase& loaded = cases[k];
    char name[32];
    std::snprintf(name, sizeof name, "D_over_dx_%g", resolution);
    std::optional<LedgerHistory> ledger;
    if (options.reuse)
      ledger = finished_run(out / name, loaded.resolved_toml);
    if (ledger) {
      if (decomposition::first_rank())
        std::fprintf(stderr, "deltasph convergence: D/dx = %g: reusing the finished run in %s\n",
                     resolution, (out / name).string().c_str());
    } else {
      if (decomposition::first_rank())
        std::fprintf(stderr, "deltasph convergence: D/dx = %g\n", resolution);
      RunOutcome run = run_case(loaded, out / name);
      if (run.status != 0)
        return run.status;
      ledger = std::move(run.ledger);
    }
    measured.push_back(measure(*ledger));
    if (!loaded.data.bodies.empty() && decomposition::first_rank())
      forces.push_back(window_means(loaded.data, resolution, out / name));
    runs.push_back({resolution, *ledger});
    plotted = loaded.data;
  }
  if (!decomposition::first_rank()) // the runs were cut among the ranks; the first writes the table
    return 0;
  const char* terms[4] = {"dP_V", "dP_P", "dP_C", "dP_P+dP_C"};
  std::vector<std::string> columns = {"D_over_dx"};
  for (const char* t : terms) {
    columns.push_back(std::string("mean|") + t + "|");
    columns.push_back(std::string("max|") + t + "|");
    columns.push_back(std::string("order_mean|") + t + "|");
  }
  columns.push_back("dW_end");
  const std::vector<std::string> force_names = force_columns(plotted);
  columns.insert(columns.end(), force_names.begin(), force_names.end());
  io::CsvTable table(out / "convergence.csv", columns);
  for (std::size_t k = 0; k < measured.size(); ++k) {
    std::vector<double> row = {options.resolutions[k]};
    for (int q = 0; q < 4; ++q) {
      row.push_back(measured[k].mean[q]);
      row.push_back(measured[k].max[q]);
      // Observed order against the previous (coarser) resolution; NaN for the first.
      double order = std::nan("");
      if (k > 0 && measured[k].mean[q] > 0 && measured[k - 1].mean[q] > 0)
        order = std::log(measured[k - 1].mean[q] / measured[k].mean[q]) /
                std::log(options.resolutions[k] / options.resolutions[k - 1]);
      row.push_back(order);
    }
    row.push_back(measured[k].dW_end);
    if (!forces.empty()) {
      const std::vector<double> f = force_row(forces, k);
      row.insert(row.end(), f.begin(), f.end());
    }
    table.append(row);
  }
  table.flush();
  draw_convergence_plot(plotted, runs, out / "convergence.png");
  report_force_convergence(plotted, forces, out);
  std::fprintf(stderr, "deltasph convergence: %s\n", (out / "convergence.csv").string().c_str());
  return 0;
}

} // namespace dsph::app
