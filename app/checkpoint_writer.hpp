// The checkpoints of a run: every time.checkpoint_every, at the end when due, and when a
// signal stops it; each with the tables flushed first, so that the files on disk agree
// with it. Whatever the ranks, a checkpoint holds one process's state.
#pragma once

#include "probe_writer.hpp"
#include "run_context.hpp"

#include <filesystem>

namespace dsph::app {

class CheckpointWriter {
public:
  // last: the run's last good checkpoint so far (a restart's own; empty for a new run).
  CheckpointWriter(RunContext& run, const ProbeWriter& probes, std::filesystem::path last)
      : run_(run), probes_(probes), last_(std::move(last)) {}
  bool due() const { return run_.record.checkpoint.due(run_.sim().time()); }
  bool due_at_end() const { return run_.record.checkpoint.due_at_end(run_.sim().time()); }
  // Writes one at the simulation's state. Collective when cut (the snapshot is gathered).
  void save();
  const std::filesystem::path& last() const { return last_; }

private:
  RunContext& run_;
  const ProbeWriter& probes_;
  std::filesystem::path last_;
};

} // namespace dsph::app
