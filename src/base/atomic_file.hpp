// Writing a file under a temporary name in its own folder, then renaming it into place,
// so that a crash or an error never leaves half a file at the final path.
#pragma once

#include <optional>
#include <string>

namespace dsph {

// Picks the temporary name on construction (hidden, in the same folder, with the process
// id in it) after checking that the folder exists; throws std::runtime_error otherwise.
// The caller writes temporary_path(), then commit() renames it to the final path (an
// existing file there is replaced in one step). If commit() is never reached, the
// destructor removes whatever was written.
class AtomicFile {
public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temporary_; }

  // Throws std::runtime_error naming the file if the temporary file is missing or empty
  // or the rename fails.
  void commit();

private:
  std::string path_;
  std::string temporary_;
  bool committed_ = false;
};

// Writes the whole content through an AtomicFile.
void write_file_atomically(const std::string& path, const std::string& content);
// The whole content of a file, byte for byte; nothing if it cannot be opened or read.
std::optional<std::string> read_whole_file(const std::string& path);

} // namespace dsph
