#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace takt::test {

/// The whole text of a file ("" when it cannot be read).
inline std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The folders scratch_folder() made, removed with what they hold when the test process ends
/// (a failed assertion included), so that runs leave nothing behind in the temporary folder.
class ScratchFolders {
 public:
  ScratchFolders() = default;
  ScratchFolders(const ScratchFolders&) = delete;
  ScratchFolders& operator=(const ScratchFolders&) = delete;
  ~ScratchFolders() {
    for (const std::filesystem::path& dir : folders_) {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  }
  void add(const std::filesystem::path& dir) { folders_.push_back(dir); }

 private:
  std::vector<std::filesystem::path> folders_;
};

inline ScratchFolders& scratch_folders() {
  static ScratchFolders folders;
  return folders;
}

/// A fresh, empty folder of this test process's own under the system's temporary folder, removed
/// when the process ends.
inline std::filesystem::path scratch_folder(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("takt-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  scratch_folders().add(dir);
  return dir;
}

}  // namespace takt::test
