// probes.csv and probes.h5: the samples of the case's [[probe]]s, each file written whole
// from all rows so far (temporary name, then renamed), at checkpoints and at the end.
//
// A row is one point of one probe at one time: t [s], the probe's index in the case, the
// point's index along it (0 for a point probe), x, y [m], u, v [m/s], p [Pa], omega [1/s]
// (NaN where no fluid particle was within the kernel support).
//   probes.csv: t,probe,point,x,y,u,v,p,omega with the probe's name, 17 digits;
//   probes.h5:  one 2-D float64 dataset a probe, named as the probe, rows of
//               t, point, x, y, u, v, p, omega (attribute `columns` lists them).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dsph::io {

// The columns of a run's probe table, as kept in memory and in checkpoints.
const std::vector<std::string>& probe_columns();

void write_probe_files(const std::filesystem::path& out, const std::vector<std::string>& names,
                       const std::vector<std::vector<double>>& rows);

} // namespace dsph::io
