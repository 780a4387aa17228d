#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace takt {

/// SHA-256 of a byte stream (OpenSSL's libcrypto), for the fingerprints of exported files.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::string_view bytes);
  /// The digest as 64 lower-case hex digits; the object is spent afterwards.
  [[nodiscard]] std::string hex_digest();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

/// SHA-256 of a whole file; InputError naming it when it cannot be read.
[[nodiscard]] std::string sha256_of_file(const std::filesystem::path& path);

}  // namespace takt
