#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace takt::test {

/// The whole text of a file ("" when it cannot be read).
inline std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh, empty folder of this test process's own under the system's temporary folder.
inline std::filesystem::path scratch_folder(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("takt-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace takt::test
