// The .pvd collection around a series of .vtu files; see vtk_series.hpp.
#include "vtk_series.hpp"

#include "base/atomic_file.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace fs = std::filesystem;

namespace dsph::io {
namespace {

bool valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") {
    return false;
  }
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) {
      return false;
    }
  }
  return true;
}

// name_NNNNNN.vtu, name_NNNNNN.pvtu, or piece K of it, name_NNNNNN_K.vtu.
std::string file_name(const std::string& name, std::size_t index, const char* extension = ".vtu") {
  char digits[32];
  std::snprintf(digits, sizeof digits, "_%06zu", index);
  return name + digits + extension;
}

std::string piece_name(const std::string& name, std::size_t index, int piece) {
  return file_name(name, index, ("_" + std::to_string(piece) + ".vtu").c_str());
}

// Shortest text that reads back to the same double, so a resumed series keeps its
// times bit for bit.
std::string format_time(double t) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, t);
  return std::string(text, result.ptr);
}

// The value of attribute `key` in the element text `element` (double quotes, as VTK
// and ParaView write them), with XML's predefined entities replaced.
bool attribute(const std::string& element, const std::string& key, std::string& value) {
  const std::string opening = key + "=\"";
  std::size_t at = 0;
  while ((at = element.find(opening, at)) != std::string::npos) {
    // A whole attribute name, not the tail of another one.
    if (at == 0 || element[at - 1] == ' ' || element[at - 1] == '\t' || element[at - 1] == '\n' ||
        element[at - 1] == '\r') {
      break;
    }
    at += opening.size();
  }
  if (at == std::string::npos) {
    return false;
  }
  const std::size_t start = at + opening.size();
  const std::size_t end = element.find('"', start);
  if (end == std::string::npos) {
    return false;
  }
  const std::string raw = element.substr(start, end - start);
  static const std::pair<const char*, char> entities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  value.clear();
  for (std::size_t i = 0; i < raw.size();) {
    bool replaced = false;
    if (raw[i] == '&') {
      for (const auto& [entity, c] : entities) {
        const std::string e(entity);
        if (raw.compare(i, e.size(), e) == 0) {
          value += c;
          i += e.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) {
      value += raw[i++];
    }
  }
  return true;
}

} // namespace

VtkSeries::VtkSeries(fs::path dir, std::string name)
    : dir_(std::move(dir)), name_(std::move(name)) {
  if (!valid_name(name_)) {
    throw std::invalid_argument("'" + name_ +
                                "' is not a series name (letters, digits, '_', '-', '.')");
  }
  const fs::path folder = dir_ / name_;
  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder)) {
    throw std::runtime_error("cannot create the folder '" + folder.string() +
                             "': " + (error ? error.message() : "not a folder"));
  }
}

fs::path VtkSeries::pvd_path() const {
  return dir_ / (name_ + ".pvd");
}

fs::path VtkSeries::file_path(std::size_t index) const {
  return dir_ / name_ / file_name(name_, index);
}

fs::path VtkSeries::pvtu_path(std::size_t index) const {
  return dir_ / name_ / file_name(name_, index, ".pvtu");
}

fs::path VtkSeries::piece_path(const fs::path& dir, const std::string& name, std::size_t index,
                               int piece) {
  return dir / name / piece_name(name, index, piece);
}

void VtkSeries::add(double time, const fs::path& file) {
  times_.push_back(time);
  files_.push_back(name_ + "/" + file.filename().string());
  try {
    write_pvd();
  } catch (...) {
    times_.pop_back();
    files_.pop_back();
    throw;
  }
}

template <class Frame> void VtkSeries::append(const Frame& frame) {
  write_vtu(frame, file_path(times_.size()).string());
  add(frame.time, file_path(times_.size()));
}

void VtkSeries::write_pieces(double time, int pieces) {
  const std::size_t index = times_.size();
  std::vector<std::string> names;
  for (int k = 0; k < pieces; ++k)
    names.push_back(piece_name(name_, index, k));
  write_particle_pvtu(names, pvtu_path(index).string());
  add(time, pvtu_path(index));
}

void VtkSeries::write(const ParticleFrame& frame) {
  append(frame);
}

void VtkSeries::write(const OutlineFrame& frame) {
  append(frame);
}

void VtkSeries::write(const TrackerFrame& frame) {
  append(frame);
}

void VtkSeries::write_pvd() const {
  std::ostringstream text;
  text << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
  for (std::size_t i = 0; i < times_.size(); ++i) {
    // The name is restricted to characters that need no escaping in XML.
    text << "    <DataSet timestep=\"" << format_time(times_[i])
         << "\" group=\"\" part=\"0\" file=\"" << files_[i] << "\"/>\n";
  }
  text << "  </Collection>\n"
       << "</VTKFile>\n";
  write_file_atomically(pvd_path().string(), text.str());
}

void VtkSeries::resume(std::size_t frames_kept, const std::vector<double>& times) {
  std::vector<PvdEntry> entries;
  for (std::size_t i = 0; i < times.size(); ++i)
    entries.push_back(PvdEntry{times[i], name_ + "/" + file_name(name_, i)});
  resume(frames_kept, entries);
}

void VtkSeries::resume(std::size_t frames_kept, const std::vector<PvdEntry>& entries) {
  if (entries.size() < frames_kept) {
    throw std::invalid_argument("cannot resume the series '" + pvd_path().string() + "' at " +
                                std::to_string(frames_kept) + " frames: only " +
                                std::to_string(entries.size()) + " times given");
  }
  for (std::size_t i = 0; i < frames_kept; ++i) {
    std::error_code error;
    if (!fs::is_regular_file(dir_ / entries[i].file, error)) {
      throw std::runtime_error("cannot resume the series '" + pvd_path().string() + "': '" +
                               (dir_ / entries[i].file).string() + "' is missing");
    }
  }
  times_.clear();
  files_.clear();
  for (std::size_t i = 0; i < frames_kept; ++i) {
    times_.push_back(entries[i].time);
    files_.push_back(entries[i].file);
  }
  write_pvd();
  // Frames written after the checkpoint are redone by the restarted run; drop them now
  // (whole, or a .pvtu and its pieces, whatever the number of ranks that wrote them) so
  // the folder never holds files from two different runs.
  for (std::size_t i = frames_kept;; ++i) {
    std::error_code error;
    bool removed = fs::remove(file_path(i), error);
    removed = fs::remove(pvtu_path(i), error) || removed;
    for (int k = 0; fs::remove(piece_path(dir_, name_, i, k), error); ++k)
      removed = true;
    if (!removed)
      break;
  }
}

void VtkSeries::resume(std::size_t frames_kept) {
  // Nothing to read back when nothing is kept (the .pvd may not exist yet).
  resume(frames_kept, frames_kept == 0 ? std::vector<PvdEntry>{} : read_pvd(pvd_path()));
}

std::vector<PvdEntry> read_pvd(const fs::path& pvd) {
  const std::optional<std::string> whole = read_whole_file(pvd.string());
  if (!whole) {
    throw std::runtime_error("cannot read '" + pvd.string() + "'");
  }
  const std::string& text = *whole;
  if (text.find("type=\"Collection\"") == std::string::npos ||
      text.find("<Collection") == std::string::npos) {
    throw std::runtime_error("'" + pvd.string() + "' is not a VTK collection (.pvd) file");
  }
  std::vector<PvdEntry> entries;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) {
      throw std::runtime_error("'" + pvd.string() + "': unterminated DataSet element");
    }
    const std::string element = text.substr(at, end - at);
    PvdEntry entry;
    std::string time;
    if (!attribute(element, "timestep", time) || !attribute(element, "file", entry.file)) {
      throw std::runtime_error("'" + pvd.string() + "': DataSet " + std::to_string(entries.size()) +
                               " lacks 'timestep' or 'file'");
    }
    const auto parsed = std::from_chars(time.data(), time.data() + time.size(), entry.time);
    if (parsed.ec != std::errc() || parsed.ptr != time.data() + time.size()) {
      throw std::runtime_error("'" + pvd.string() + "': DataSet " + std::to_string(entries.size()) +
                               " has the timestep '" + time + "', not a number");
    }
    entries.push_back(entry);
  }
  return entries;
}

std::vector<double> read_pvd_times(const fs::path& pvd) {
  std::vector<double> times;
  for (const auto& entry : read_pvd(pvd)) {
    times.push_back(entry.time);
  }
  return times;
}

} // namespace dsph::io
