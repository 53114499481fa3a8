// `deltasph analyse RUN_DIR`: the force statistics and forces.png again from a run's
// case.toml and forces.csv, without running anything.
#include "case_file.hpp"
#include "commands.hpp"
#include "csv_table.hpp"
#include "force_report.hpp"
#include "input_error.hpp"
#include "summary.hpp"

#include <stdexcept>

namespace dsph::app {

int analyse_command(const Options& options) {
  const std::filesystem::path dir = *options.case_path;
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir.string() + ": not a run folder (no such directory)");
  const io::LoadedCase loaded = io::load_case(dir / "case.toml");
  const Case& c = loaded.data;
  if (c.bodies.empty())
    throw InputError(dir.string() + ": the case has no body, so no forces to analyse");
  LedgerHistory forces;
  try {
    io::CsvRows table = io::read_csv(dir / "forces.csv");
    forces = LedgerHistory{std::move(table.columns), std::move(table.rows)};
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  const double t0 = options.window ? options.window->first : c.analysis.window_start;
  const double t1 = options.window ? options.window->second : c.analysis.window_end;
  const std::optional<ForceStatistics> f = report_forces(c, forces, t0, t1, dir);
  if (!f)
    return 1;
  io::write_analysis(dir / "analysis.json", *f);
  return 0;
}

} // namespace dsph::app
