#pragma once

#include <cstdio>
#include <filesystem>
#include <string_view>

namespace takt {

/// An output file that appears whole or not at all: written to a temporary file in the target's
/// folder, flushed to disk and renamed into place by commit(). Destroyed uncommitted, it leaves the
/// target untouched.
class AtomicFile {
 public:
  /// Throws InputError when the folder cannot take the file; `field` names the option in messages.
  AtomicFile(std::filesystem::path target, std::string_view field);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  void write(std::string_view text);
  /// Flushes, syncs and renames the file into place; throws InputError on failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::string field_;
  std::FILE* file_ = nullptr;
};

/// Creates an output folder (and its parents) if missing; InputError naming `field` otherwise.
void create_output_folder(const std::filesystem::path& folder, std::string_view field);

/// Writes `text` to `path` atomically (an AtomicFile written and committed in one go).
void write_file_atomically(const std::filesystem::path& path, std::string_view text, std::string_view field);

}  // namespace takt
