// Temporary-name-then-rename file writing; see atomic_file.hpp.
#include "atomic_file.hpp"

#include <fstream>
#include <sstream>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace dsph {

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  const fs::path target(path);
  if (path.empty() || !target.has_filename()) {
    throw std::runtime_error("'" + path + "' is not a file name");
  }
  fs::path folder = target.parent_path();
  if (folder.empty()) {
    folder = ".";
  }
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    throw std::runtime_error("cannot write '" + path + "': folder '" + folder.string() +
                             "' does not exist");
  }
  // Same folder, so the rename cannot cross file systems.
  const std::string name =
      "." + target.filename().string() + "." + std::to_string(::getpid()) + ".tmp";
  temporary_ = (target.parent_path() / name).string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicFile::commit() {
  std::error_code error;
  const auto size = fs::file_size(temporary_, error);
  if (error || size == 0) {
    throw std::runtime_error("cannot write '" + path_ + "': nothing was written to '" + temporary_ +
                             "'");
  }
  fs::rename(temporary_, path_, error);
  if (error) {
    throw std::runtime_error("cannot write '" + path_ + "': renaming '" + temporary_ +
                             "' failed: " + error.message());
  }
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temporary_path(), std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out)
      throw std::runtime_error("cannot write '" + path + "'");
  }
  file.commit();
}

std::optional<std::string> read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    return std::nullopt;
  return text.str();
}

} // namespace dsph
