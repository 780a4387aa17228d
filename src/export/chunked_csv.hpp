#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "takt/export/trajectory_csv.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/sha256.hpp"

namespace takt {

/// A sampled trajectory's CSV written atomically in chunks of rows (a long motion never sits whole in
/// memory), hashed as it goes: what its sidecar states.
class ChunkedCsv {
 public:
  /// `header` without its newline.
  ChunkedCsv(const std::filesystem::path& path, std::string header)
      : file_(path, "--out"), chunk_(std::move(header)) {
    chunk_ += '\n';
  }
  void add(std::span<const double> row) {
    append_csv_row(chunk_, row);
    ++rows_;
    if (++in_chunk_ == kRowsPerChunk) flush();
  }
  /// Writes the rest and renames the file into place: its rows and hash (travel time and final
  /// position are the caller's).
  TrajectoryExport commit() {
    flush();
    file_.commit();
    TrajectoryExport out;
    out.samples = rows_;
    out.sha256 = sha_.hex_digest();
    return out;
  }

 private:
  static constexpr int kRowsPerChunk = 256;
  void flush() {
    sha_.update(chunk_);
    file_.write(chunk_);
    chunk_.clear();
    in_chunk_ = 0;
  }
  AtomicFile file_;
  Sha256 sha_;
  std::string chunk_;
  int in_chunk_ = 0;
  long long rows_ = 0;
};

}  // namespace takt
