// checkpoint.h5: everything a run needs to go on from where it stopped, as named values
// in one HDF5 file, written atomically and checked on reading so a damaged file is refused.
//
// Layout (for h5dump and h5py; all numbers little-endian):
//   /                    attributes: format = "deltasph checkpoint" (fixed-length string),
//                        format_version = 1 (int32), contents_fnv1a64 (uint64, see below)
//   /case_toml           scalar fixed-length string: the resolved case text
//   /arrays/<name>       1-D float64 dataset (contiguous, uncompressed)
//   /integer_arrays/<n>  1-D int64 dataset (contiguous, uncompressed)
//   /scalars/<name>      scalar float64 dataset
//   /integers/<name>     scalar int64 dataset
//   /texts/<name>        scalar fixed-length string dataset (an empty text is one NUL byte)
// Every dataset carries an attribute fnv1a64 (uint64): the 64-bit FNV-1a hash of its
// value's bytes (little-endian numbers; a string's own bytes, no padding). The root's
// contents_fnv1a64 is the FNV-1a of, for each dataset in the order above (names sorted
// bytewise), its full path, one NUL byte and its fnv1a64 as 8 little-endian bytes, so a
// renamed, missing or extra dataset is caught too.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsph::io {

// A checkpoint as named values; what they mean is the caller's business (app/).
// Names are letters, digits, '_', ':' and '.' (not "." or ".."); texts hold no NUL byte.
struct CheckpointRecord {
  std::string case_toml;                             // the resolved case text
  std::map<std::string, std::vector<double>> arrays; // e.g. "state", "mass"
  std::map<std::string, std::vector<std::int64_t>> integer_arrays;
  std::map<std::string, double> scalars;        // e.g. "t"
  std::map<std::string, std::int64_t> integers; // e.g. "step"
  std::map<std::string, std::string> texts;
};

// Thrown for a file that cannot be read as a deltasph checkpoint: missing, not HDF5,
// truncated, a dataset whose checksum does not match, wrong format version. The
// message names the file and the reason.
class CheckpointError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Writes the record through an AtomicFile (the folder must exist), so the path holds
// either the old file or the whole new one. Throws std::invalid_argument for a bad name
// or a text with a NUL byte (before anything is written), std::runtime_error naming the
// file when writing fails.
void write_checkpoint(const std::filesystem::path& path, const CheckpointRecord& record);

// Reads back exactly what write_checkpoint wrote, bit for bit; CheckpointError otherwise.
CheckpointRecord read_checkpoint(const std::filesystem::path& path);

} // namespace dsph::io
