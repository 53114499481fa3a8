// The forces of a convergence study, from each resolution's forces.csv.
#include "force_convergence.hpp"

#include "force_report.hpp"
#include "io/csv_table.hpp"
#include "readings/force_statistics.hpp"
#include "render/chart.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dsph::app {

std::vector<std::string> convergence_coefficients(const Case::Body& b) {
  std::vector<std::string> q{"Cd_p", "Cd_v", "Cd", "Cl"};
  if (b.motion.law == MotionLawKind::harmonic) {
    q.push_back("Cd_Morison");
    q.push_back("Ci_Morison");
  }
  return q;
}

ForceMeans window_means(const Case& c, double D_over_dx, const std::filesystem::path& run_dir) {
  const std::filesystem::path file = run_dir / "forces.csv";
  const io::CsvRows table = io::read_csv(file);
  ForceMeans m;
  m.D_over_dx = D_over_dx;
  ForceStatistics f;
  try {
    f = force_statistics(table.columns, table.rows, c.analysis.window_start, c.analysis.window_end,
                         c.reference.U, c.reference.L);
    fit_morison(c, LedgerHistory{table.columns, table.rows}, f);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr,
                 "deltasph convergence: warning: no force means at D/dx = %g: %s: %s (set "
                 "[analysis] window)\n",
                 D_over_dx, file.string().c_str(), e.what());
    for (const Case::Body& b : c.bodies)
      m.means.emplace_back(convergence_coefficients(b).size(), std::nan(""));
    return m;
  }
  for (const BodyForceStatistics& b : f.bodies) {
    m.means.push_back({b.Cd_p.mean, b.Cd_v.mean, b.Cd.mean, b.Cl.mean});
    if (b.morison) {
      m.means.back().push_back(b.morison->Cd);
      m.means.back().push_back(b.morison->Ci);
    }
  }
  return m;
}

std::vector<std::string> force_columns(const Case& c) {
  std::vector<std::string> columns;
  for (const Case::Body& b : c.bodies)
    for (const std::string& q : convergence_coefficients(b)) {
      const std::string name = b.shape.name + ":" + q;
      columns.push_back(name);
      columns.push_back("order_" + name);
      columns.push_back("richardson_" + name);
    }
  return columns;
}

std::vector<double> force_row(const std::vector<ForceMeans>& runs, std::size_t k) {
  std::vector<double> row;
  const ForceMeans& r = runs[k];
  for (std::size_t b = 0; b < r.means.size(); ++b)
    for (std::size_t q = 0; q < r.means[b].size(); ++q) {
      Extrapolation x;
      if (k >= 2) {
        const ForceMeans &r1 = runs[k - 2], &r2 = runs[k - 1];
        x = richardson(r1.D_over_dx, r1.means[b][q], r2.D_over_dx, r2.means[b][q], r.D_over_dx,
                       r.means[b][q]);
      }
      row.push_back(r.means[b][q]);
      row.push_back(x.order);
      row.push_back(x.estimate);
    }
  return row;
}

void report_force_convergence(const Case& c, const std::vector<ForceMeans>& runs,
                              const std::filesystem::path& out) {
  if (runs.empty() || c.bodies.empty())
    return;
  std::vector<double> N;
  for (const ForceMeans& r : runs)
    N.push_back(r.D_over_dx);
  std::vector<render::Series> lines;
  std::fprintf(stderr, "deltasph convergence: means over t in [%g, %g] s:\n",
               c.analysis.window_start, c.analysis.window_end);
  for (std::size_t b = 0; b < c.bodies.size(); ++b)
    for (std::size_t q = 0; q < runs.front().means[b].size(); ++q) {
      const std::string name =
          c.bodies[b].shape.name + ":" + convergence_coefficients(c.bodies[b])[q];
      std::vector<double> y;
      std::string values;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        y.push_back(runs[k].means[b][q]);
        char v[64];
        std::snprintf(v, sizeof v, "%s%.5g at %g", k ? ", " : "", runs[k].means[b][q], N[k]);
        values += v;
      }
      std::string tail;
      const std::size_t k = runs.size() - 1;
      if (runs.size() >= 3) {
        const Extrapolation x = richardson(N[k - 2], y[k - 2], N[k - 1], y[k - 1], N[k], y[k]);
        char v[96];
        std::snprintf(v, sizeof v, "; order %.3g, Richardson %.5g", x.order, x.estimate);
        tail = v;
      }
      std::fprintf(stderr, "  %s: %s%s\n", name.c_str(), values.c_str(), tail.c_str());
      lines.push_back(render::Series{name, N, y});
    }
  if (!c.render.enabled)
    return;
  const int w = c.render.width, h = std::max(c.render.height, c.render.width / 2);
  render::render_chart_png((out / "convergence_forces.png").string(),
                           c.name + ": force coefficients, means over the analysis window",
                           "D/dx [-]", "coefficient [-]", lines, w, h);
}

} // namespace dsph::app
