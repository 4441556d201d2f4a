#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace dem::io {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& what, const fs::path& path, int err) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + std::strerror(err));
}

// Flushes the file's data to stable storage before the rename makes it visible.
void fsync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) fail("open for fsync", path, errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail("fsync", path, err);
}

// Makes the rename itself durable. Best effort: the file is already in place, and some file systems
// refuse to fsync a directory.
void fsync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicPath::AtomicPath(fs::path final_path) : final_(std::move(final_path)) {
  if (final_.filename().empty()) throw std::runtime_error("AtomicPath: not a file path: " + final_.string());
  temp_ = final_;
  temp_ += ".tmp." + std::to_string(::getpid());
  if (const fs::path dir = final_.parent_path(); !dir.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create directory " + dir.string() + ": " + ec.message());
  }
}

AtomicPath::~AtomicPath() {
  if (committed_) return;
  std::error_code ec;  // a destructor must not throw; a leftover temp file is harmless
  fs::remove(temp_, ec);
}

void AtomicPath::commit() {
  if (committed_) throw std::runtime_error("AtomicPath: " + final_.string() + " already committed");
  fsync_file(temp_);
  std::error_code ec;
  fs::rename(temp_, final_, ec);
  if (ec) throw std::runtime_error("cannot rename " + temp_.string() + " to " + final_.string() + ": " + ec.message());
  committed_ = true;
  fsync_directory(final_.parent_path().empty() ? fs::path(".") : final_.parent_path());
}

}  // namespace dem::io
