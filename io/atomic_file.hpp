// Files written whole or not at all: the content goes to a temporary name in the
// same folder, which is then renamed over the target.
#pragma once

#include <filesystem>
#include <string>

namespace dsph::io {

void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// A temporary name beside `path`, unique to this process, for writers that produce
// the file themselves before calling commit_file().
std::filesystem::path temporary_name(const std::filesystem::path& path);
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& path);

} // namespace dsph::io
