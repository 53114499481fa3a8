// The rows a run has written to a table (ledger.csv, forces.csv), kept in memory for
// the plots at the end, the convergence study and checkpoints.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsph::app {

struct LedgerHistory {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  // The values of one column over the rows; std::out_of_range for an unknown name.
  std::vector<double> column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end())
      throw std::out_of_range("no ledger column '" + name + "'");
    const std::size_t k = static_cast<std::size_t>(it - columns.begin());
    std::vector<double> values;
    values.reserve(rows.size());
    for (const std::vector<double>& row : rows)
      values.push_back(row[k]);
    return values;
  }
};

} // namespace dsph::app
