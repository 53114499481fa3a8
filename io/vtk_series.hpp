// A time series for ParaView: a .pvd collection listing one .vtu file per output time,
// written so that the .pvd and every .vtu are always whole files.
#pragma once

#include "particle_output.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace dsph::io {

// One entry of a .pvd collection: its time and its file, as written there.
struct PvdEntry {
  double time = 0;
  std::string file;
};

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
  // A particle frame cut into `pieces` pieces, each written by its own writer (a rank)
  // with write_vtu to piece_path(dir, name, frames(), k), k < pieces, before this call:
  // adds the .pvtu that joins them (pvtu_path(frames())) and rewrites the .pvd listing it.
  void write_pieces(double time, int pieces);
  // dir/name/name_NNNNNN_K.vtu: piece K of frame NNNNNN of the series `name` in `dir`.
  static std::filesystem::path piece_path(const std::filesystem::path& dir, const std::string& name,
                                          std::size_t index, int piece);

  // Continues a series whose first `frames_kept` files are already on disk and whose
  // times are times[0 .. frames_kept) (times may be longer, e.g. read from a .pvd that
  // went on past the checkpoint). Rewrites the .pvd with just those frames and removes
  // the series' files numbered frames_kept and above, so the next write() is frame
  // frames_kept. Throws std::invalid_argument if times is too short and
  // std::runtime_error naming the first kept file that is missing.
  void resume(std::size_t frames_kept, const std::vector<double>& times);
  // The same with the times and files read back from the existing .pvd (read_pvd): its
  // frames may be whole .vtu files or .pvtu files of pieces (written by any number of
  // ranks), and the folder's files numbered frames_kept and above go, pieces included.
  void resume(std::size_t frames_kept);

  std::size_t frames() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  std::filesystem::path pvd_path() const;
  std::filesystem::path file_path(std::size_t index) const; // name_NNNNNN.vtu
  std::filesystem::path pvtu_path(std::size_t index) const; // name_NNNNNN.pvtu

private:
  template <class Frame> void append(const Frame& frame);
  // The frame now on disk at `file`: listed, then the .pvd rewritten.
  void add(double time, const std::filesystem::path& file);
  void resume(std::size_t frames_kept, const std::vector<PvdEntry>& entries);
  void write_pvd() const;

  std::filesystem::path dir_;
  std::string name_;
  std::vector<double> times_;
  std::vector<std::string> files_; // each frame's file, relative to dir_
};

// Reads back the DataSet entries of a .pvd collection in file order. Throws
// std::runtime_error naming the file if it cannot be read or is not a collection.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& pvd);
// The times of read_pvd, in order.
std::vector<double> read_pvd_times(const std::filesystem::path& pvd);

} // namespace dsph::io
