// A time series for ParaView: a .pvd collection listing one .vtu file per output time,
// written so that the .pvd and every .vtu are always whole files.
#pragma once

#include "particle_output.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace dsph::io {

// The series `name` in `dir` is the collection dir/name.pvd and the files
// dir/name/name_000000.vtu, name_000001.vtu, ... (index = number of frames written
// before it). Every write() adds the next file, then rewrites the whole .pvd listing
// every file with its time, in order, by paths relative to the .pvd. Both go through
// dsph::AtomicFile: a crash leaves the previous .pvd, which lists only whole files.
//
// A new series starts at frame 0 and overwrites whatever an older run left under the
// same names (files past the last one written stay, unlisted). A restarted run
// continues a series with resume(): the checkpoint records frames() at the time it was
// written, and resume(that count) drops what came after it. One series may hold
// particle frames, outline frames or both; ParaView shows each file as it is.
class VtkSeries {
public:
  // `name` is made of letters, digits, '_', '-' and '.', and is not "." or "..";
  // std::invalid_argument otherwise. Creates dir/name/ (and dir) if missing; throws
  // std::runtime_error naming the folder if that fails. Writes nothing else.
  VtkSeries(std::filesystem::path dir, std::string name);

  // Each appends one .vtu file and rewrites the .pvd; std::runtime_error naming the
  // file that could not be written. After a failure frames() and the .pvd are as
  // before, and the next write() retries the same index.
  void write(const ParticleFrame& frame);
  void write(const OutlineFrame& frame);
  void write(const TrackerFrame& frame);

  // Continues a series whose first `frames_kept` files are already on disk and whose
  // times are times[0 .. frames_kept) (times may be longer, e.g. read from a .pvd that
  // went on past the checkpoint). Rewrites the .pvd with just those frames and removes
  // the series' files numbered frames_kept and above, so the next write() is frame
  // frames_kept. Throws std::invalid_argument if times is too short and
  // std::runtime_error naming the first kept file that is missing.
  void resume(std::size_t frames_kept, const std::vector<double>& times);
  // The same with the times read back from the existing .pvd (read_pvd_times).
  void resume(std::size_t frames_kept);

  std::size_t frames() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  std::filesystem::path pvd_path() const;
  std::filesystem::path file_path(std::size_t index) const;

private:
  template <class Frame> void append(const Frame& frame);
  void write_pvd() const;

  std::filesystem::path dir_;
  std::string name_;
  std::vector<double> times_;
};

// One entry of a .pvd collection: its time and its file, as written there.
struct PvdEntry {
  double time = 0;
  std::string file;
};

// Reads back the DataSet entries of a .pvd collection in file order. Throws
// std::runtime_error naming the file if it cannot be read or is not a collection.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& pvd);
// The times of read_pvd, in order.
std::vector<double> read_pvd_times(const std::filesystem::path& pvd);

} // namespace dsph::io
