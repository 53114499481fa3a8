// Ledger columns to chart series: time in units of L/U, powers in W/m and energies in
// J/m (per unit depth of the 2D flow); a free body's path and motion in L and U.
#include "ledger_plots.hpp"

#include "render/chart.hpp"

#include <algorithm>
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

// png_dir/file: the series against x (tU/D unless named), at the case's picture width;
// nothing if none.
void draw_chart(const Case& c, const std::filesystem::path& png_dir, const std::string& file,
                const std::string& title, const std::string& y_title,
                const std::vector<render::Series>& lines,
                const std::string& x_title = "t U/D [-]") {
  if (lines.empty())
    return;
  std::filesystem::create_directories(png_dir);
  // As wide as the pictures, at least 800 px, and no taller than wide (a tall tank's).
  const int w = std::max(c.render.width, 800);
  const int h = std::min(std::max(c.render.height, w / 2), w);
  render::render_chart_png((png_dir / file).string(), c.name + ": " + title, x_title, y_title,
                           lines, w, h);
}

} // namespace

void draw_ledger_plots(const Case& c, const LedgerHistory& ledger,
                       const std::filesystem::path& png_dir) {
  if (!c.render.enabled || ledger.rows.size() < 2)
    return;
  const std::vector<double> t = scaled_time(c, ledger);
  std::vector<render::Series> powers;
  for (const char* name :
       {"dEM_dt", "dEC_dt", "P_V", "P_delta", "Ps_P", "Ps_C", "Pbf_P", "Ps_V", "Pbf_V"})
    powers.push_back(series(name, t, ledger.column(name)));
  draw_chart(c, png_dir, "powers.png", "powers", "power [W/m]", powers);
  const std::vector<render::Series> energy = {
      series("E_M - E_M(0)", t, change(ledger, "E_M")),
      series("E_C - E_C(0)", t, change(ledger, "E_C")), series("Q_V", t, ledger.column("Q_V")),
      series("W_bf", t, ledger.column("W_bf")), series("W_s", t, ledger.column("W_s"))};
  draw_chart(c, png_dir, "energy.png", "energy", "energy [J/m]", energy);
}

void draw_force_plot(const Case& c, const LedgerHistory& forces,
                     const std::filesystem::path& png_dir) {
  if (!c.render.enabled || forces.rows.size() < 2)
    return;
  const std::vector<double> t = scaled_time(c, forces);
  std::vector<render::Series> coefficients;
  for (const std::string& column : forces.columns) {
    const std::size_t colon = column.rfind(":Cd_p");
    if (colon == std::string::npos || colon + 5 != column.size())
      continue;
    const std::string body = column.substr(0, colon);
    const std::vector<double> cd_p = forces.column(body + ":Cd_p");
    const std::vector<double> cd_v = forces.column(body + ":Cd_v");
    std::vector<double> cd = cd_p, cl = forces.column(body + ":Cl_p");
    const std::vector<double> cl_v = forces.column(body + ":Cl_v");
    for (std::size_t k = 0; k < cd.size(); ++k) {
      cd[k] += cd_v[k];
      cl[k] += cl_v[k];
    }
    coefficients.push_back(series(body + ": Cd_p", t, cd_p));
    coefficients.push_back(series(body + ": Cd_v", t, cd_v));
    coefficients.push_back(series(body + ": Cd", t, cd));
    coefficients.push_back(series(body + ": Cl", t, cl));
  }
  draw_chart(c, png_dir, "forces.png", "force coefficients", "coefficient [-]", coefficients);
}

void draw_free_body_plots(const Case& c, const LedgerHistory& bodies, const LedgerHistory& ledger,
                          const std::vector<std::string>& names,
                          const std::filesystem::path& png_dir) {
  if (!c.render.enabled || bodies.rows.size() < 2)
    return;
  const double L = c.reference.L, U = c.reference.U;
  const std::vector<double> t = scaled_time(c, bodies);
  const auto scaled = [](std::vector<double> v, double by) {
    for (double& x : v)
      x /= by;
    return v;
  };
  for (const std::string& b : names) {
    const std::vector<double> x = bodies.column(b + ":x"), y = bodies.column(b + ":y");
    draw_chart(c, png_dir, b + "_path.png", b + "'s path", "y / L [-]",
               {series("reference point", scaled(x, L), scaled(y, L))}, "x / L [-]");
    draw_chart(c, png_dir, b + "_motion.png", b + "'s motion", "displacement / L, velocity / U [-]",
               {series("x - x(0)", t, scaled(change(bodies, b + ":x"), L)),
                series("y - y(0)", t, scaled(change(bodies, b + ":y"), L)),
                series("angle [rad]", t, bodies.column(b + ":angle")),
                series("u", t, scaled(bodies.column(b + ":u"), U)),
                series("v", t, scaled(bodies.column(b + ":v"), U))});
    if (ledger.rows.size() < 2)
      continue;
    const std::vector<double> tl = scaled_time(c, ledger);
    std::vector<render::Series> energy;
    for (const char* name : {"E_K", "E_P", "E_S"})
      energy.push_back(
          series(std::string(name) + " - " + name + "(0)", tl, change(ledger, b + ":" + name)));
    for (const char* name : {"W_fluid", "Q_D", "W_A", "W_drive"})
      energy.push_back(series(name, tl, ledger.column(b + ":" + name)));
    draw_chart(c, png_dir, b + "_energy.png", b + "'s energy", "energy [J/m]", energy);
  }
}

void draw_probe_plot(const Case& c, const LedgerHistory& probes,
                     const std::filesystem::path& png_dir) {
  if (!c.render.enabled || probes.rows.empty())
    return;
  // Columns of io::probe_columns(): t, probe, point, x, y, u, v, p, omega.
  std::vector<render::Series> lines;
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    if (c.probes[k].line)
      continue;
    std::vector<double> t, u, v, p;
    for (const std::vector<double>& row : probes.rows)
      if (static_cast<std::size_t>(row[1]) == k) {
        t.push_back(row[0] * c.reference.U / c.reference.L);
        u.push_back(row[5]);
        v.push_back(row[6]);
        p.push_back(row[7] - c.fluid.p_background);
      }
    if (t.size() < 2)
      continue;
    const std::string& name = c.probes[k].name;
    lines.push_back(series(name + ": u [m/s]", t, u));
    lines.push_back(series(name + ": v [m/s]", t, v));
    lines.push_back(series(name + ": p - p_b [Pa]", t, p));
  }
  draw_chart(c, png_dir, "probes.png", "probes", "u, v [m/s]; p - p_b [Pa]", lines);
}

void draw_surface_plot(const Case& c, const std::vector<SurfaceTable>& tables,
                       const std::filesystem::path& png_dir, long index) {
  if (!c.render.enabled)
    return;
  std::vector<render::Series> lines;
  for (const SurfaceTable& t : tables) {
    std::vector<double> theta, Cp, Cf;
    const std::size_t n = t.theta.size();
    for (std::size_t step = 0; step <= n; ++step) { // round to the front node again
      const std::size_t i = (t.front + step) % n;
      theta.push_back(step == n ? 360.0 : t.theta[i]);
      Cp.push_back(t.Cp[i]);
      Cf.push_back(10.0 * t.Cf[i]);
    }
    lines.push_back(series(t.body + ": Cp", theta, Cp));
    lines.push_back(series(t.body + ": 10 Cf", theta, Cf));
  }
  char file[40], title[64];
  std::snprintf(file, sizeof file, "surface_%06ld.png", index);
  std::snprintf(title, sizeof title, "surface pressure and friction, t U/D = %.3g",
                tables.empty() ? 0.0 : tables.front().time * c.reference.U / c.reference.L);
  draw_chart(c, png_dir, file, title, "Cp, 10 Cf [-]", lines,
             "angle from the front stagnation point, counter-clockwise [deg]");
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
  draw_chart(c, path.parent_path(), path.filename().string(), "extra power terms of eq. (18)",
             "power [W/m]", terms);
}

} // namespace dsph::app
