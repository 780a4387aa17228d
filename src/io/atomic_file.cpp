#include "takt/io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "takt/error.hpp"

namespace takt {
namespace {

constexpr size_t kBufferSize = 1 << 16;

// The permissions a plain create would give (0666 less the umask): mkstemp makes 0600. Read once,
// before any thread could race on umask().
mode_t creation_mode() {
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mode_t(0666 & ~mask);
  }();
  return mode;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target, std::string_view field)
    : target_(std::move(target)), field_(field) {
  const std::filesystem::path folder = target_.has_parent_path() ? target_.parent_path() : ".";
  // A hidden sibling of the target: same folder, so the rename stays on one file system.
  std::string name = target_.filename().string();
  name.insert(name.begin(), '.');
  name.append(".tmp-XXXXXX");
  std::string pattern = (folder / name).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    throw InputError(field_ + ": cannot create a file in '" + folder.string() + "': " + std::strerror(errno));
  }
  temp_ = pattern;
  (void)::fchmod(fd, creation_mode());
  file_ = ::fdopen(fd, "w");
  if (!file_) {
    ::close(fd);
    std::filesystem::remove(temp_);
    throw InputError(field_ + ": cannot write '" + temp_.string() + "': " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, kBufferSize);
}

AtomicFile::~AtomicFile() {
  if (file_) {
    std::fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

void AtomicFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    throw InputError(field_ + ": cannot write '" + target_.string() + "': " + std::strerror(errno));
  }
}

void AtomicFile::commit() {
  const bool flushed = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const int error = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed || std::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int cause = flushed && closed ? errno : error;
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
    throw InputError(field_ + ": cannot write '" + target_.string() + "': " + std::strerror(cause));
  }
}

void create_output_folder(const std::filesystem::path& folder, std::string_view field) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    throw InputError(std::string(field) + ": cannot create folder '" + folder.string() +
                     "': " + error.message());
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text, std::string_view field) {
  AtomicFile file(path, field);
  file.write(text);
  file.commit();
}

}  // namespace takt
