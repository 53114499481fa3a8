// Printing the probe readings: a line each.
#include "probe_report.hpp"

#include "io/probe_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dsph::app {

LedgerHistory read_probe_rows(const std::filesystem::path& path, const Case& c) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path.string() + ": cannot open it");
  LedgerHistory rows;
  std::string line;
  std::getline(in, line);
  rows.columns = io::probe_columns();
  for (long number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');)
      cells.push_back(cell);
    std::vector<double> row;
    long probe = -1;
    for (std::size_t k = 0; k < c.probes.size(); ++k)
      if (cells.size() > 1 && c.probes[k].name == cells[1])
        probe = static_cast<long>(k);
    if (cells.size() != rows.columns.size() || probe < 0)
      throw std::runtime_error(path.string() + ":" + std::to_string(number) +
                               ": not a row of this case's probes");
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (k == 1) {
        row.push_back(static_cast<double>(probe));
        continue;
      }
      char* end = nullptr;
      row.push_back(std::strtod(cells[k].c_str(), &end));
      if (end == cells[k].c_str() || *end != '\0')
        throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": '" + cells[k] +
                                 "' is not a number");
    }
    rows.rows.push_back(std::move(row));
  }
  return rows;
}

io::ProbeReport report_probes(const Case& c, const LedgerHistory& probes, double window_start,
                              double window_end, const ForceStatistics* forces) {
  io::ProbeReport r;
  const std::vector<std::size_t>& pair = c.analysis.pressure_difference;
  if (pair.size() == 2) {
    r.pressure_probes = {c.probes[pair[0]].name, c.probes[pair[1]].name};
    const BodyForceStatistics* shedding = nullptr;
    for (std::size_t k = 0; forces && k < forces->bodies.size() && !shedding; ++k)
      if (forces->bodies[k].Cl_cycle)
        shedding = &forces->bodies[k];
    try {
      r.pressure_difference =
          pressure_difference(probes.rows, pair[0], pair[1], window_start, window_end,
                              shedding ? &*shedding->Cl_cycle : nullptr);
      const PressureDifference& d = *r.pressure_difference;
      std::printf("pressure difference p(%s) - p(%s) over t in [%.6g, %.6g] s: mean %.6g Pa "
                  "(rms %.4g, min %.6g, max %.6g), last %.6g Pa",
                  r.pressure_probes[0].c_str(), r.pressure_probes[1].c_str(), window_start,
                  window_end, d.dp.mean, d.dp.rms, d.dp.min, d.dp.max, d.last);
      if (std::isfinite(d.half_period_after_lift_max)) {
        r.lift_body = shedding->body;
        std::printf("; over its cycle, half a period after %s's largest lift: %.6g Pa",
                    shedding->body.c_str(), d.half_period_after_lift_max);
      }
      std::printf("\n");
    } catch (const std::invalid_argument& e) {
      std::printf("pressure difference: none: %s\n", e.what());
    }
  }
  if (c.analysis.recirculation >= 0) {
    const std::size_t line = static_cast<std::size_t>(c.analysis.recirculation);
    r.recirculation_probe = c.probes[line].name;
    r.recirculation = recirculation_length(probes.rows, line, window_end);
    if (std::isfinite(r.recirculation->length))
      std::printf("recirculation along '%s' at t = %.6g s: %.6g m\n", r.recirculation_probe.c_str(),
                  r.recirculation->t, r.recirculation->length);
    else
      std::printf("recirculation along '%s': none (u never turns back along it)\n",
                  r.recirculation_probe.c_str());
  }
  return r;
}

} // namespace dsph::app
