// What the writers of a run share (frame_writer.hpp, ledger_writer.hpp, probe_writer.hpp,
// checkpoint_writer.hpp, run_summary.hpp): the case, the output folder, the run and its
// record, the files and the summary they fill. Every rank of a cut run holds one and
// calls every writer (their reads of the fluid are collective); only the first holds the
// files and writes.
#pragma once

#include "io/case_file.hpp"
#include "io/summary.hpp"
#include "run_checkpoint.hpp"
#include "run_files.hpp"
#include "run_simulation.hpp"

#include <filesystem>

namespace dsph::app {

struct RunContext {
  const io::LoadedCase& loaded;
  const std::filesystem::path& out;
  RunSimulation& run;
  RunRecord& record;
  RunFiles* files; // null on the ranks that do not write
  io::RunSummary& summary;

  const Case& c() const { return loaded.data; }
  Simulation& sim() const { return run.stepper(); }
  bool writer() const { return files != nullptr; }
};

} // namespace dsph::app
