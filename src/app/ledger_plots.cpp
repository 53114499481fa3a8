// Ledger columns to chart series: time in units of L/U, powers in W/m and energies in
// J/m (per unit depth of the 2D flow).
#include "ledger_plots.hpp"

#include "render/chart.hpp"

#include <cstdio>

namespace dsph::app {

namespace {

std::vector<double> scaled_time(const Case& c, const LedgerHistory& ledger) {
  std::vector<double> t = ledger.column("t");
  for (double& v : t)
    v *= c.reference.U / c.reference.L;
  return t;
}

render::Series series(const std::string& name, const std::vector<double>& x,
                      std::vector<double> y) {
  return render::Series{name, x, std::move(y)};
}

// The column less its first value: the change since the start of the run.
std::vector<double> change(const LedgerHistory& ledger, const std::string& name) {
  std::vector<double> v = ledger.column(name);
  const double start = v.empty() ? 0.0 : v.front();
  for (double& x : v)
    x -= start;
  return v;
}

} // namespace

void draw_ledger_plots(const Case& c, const LedgerHistory& ledger,
                       const std::filesystem::path& png_dir) {
  if (!c.render.enabled || ledger.rows.size() < 2)
    return;
  std::filesystem::create_directories(png_dir);
  const std::vector<double> t = scaled_time(c, ledger);
  std::vector<render::Series> powers;
  for (const char* name :
       {"dEM_dt", "dEC_dt", "P_V", "P_delta", "Ps_P", "Ps_C", "Pbf_P", "Ps_V", "Pbf_V"})
    powers.push_back(series(name, t, ledger.column(name)));
  const int w = c.render.width, h = std::max(c.render.height, c.render.width / 2);
  render::render_chart_png((png_dir / "powers.png").string(), c.name + ": powers", "t U/D [-]",
                           "power [W/m]", powers, w, h);
  const std::vector<render::Series> energy = {
      series("E_M - E_M(0)", t, change(ledger, "E_M")),
      series("E_C - E_C(0)", t, change(ledger, "E_C")), series("Q_V", t, ledger.column("Q_V")),
      series("W_bf", t, ledger.column("W_bf")), series("W_s", t, ledger.column("W_s"))};
  render::render_chart_png((png_dir / "energy.png").string(), c.name + ": energy", "t U/D [-]",
                           "energy [J/m]", energy, w, h);
}

void draw_convergence_plot(const Case& c, const std::vector<ResolvedRun>& runs,
                           const std::filesystem::path& path) {
  if (!c.render.enabled)
    return;
  std::vector<render::Series> terms;
  for (const char* name : {"dP_V", "dP_P", "dP_C"})
    for (const ResolvedRun& run : runs) {
      char label[64];
      std::snprintf(label, sizeof label, "%s, D/dx = %g", name, run.D_over_dx);
      terms.push_back(series(label, scaled_time(c, run.ledger), run.ledger.column(name)));
    }
  const int w = c.render.width, h = std::max(c.render.height, c.render.width / 2);
  render::render_chart_png(path.string(), c.name + ": extra power terms of eq. (18)", "t U/D [-]",
                           "power [W/m]", terms, w, h);
}

} // namespace dsph::app
