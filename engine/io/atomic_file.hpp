// Write-then-rename output: data goes to a temp file beside the final path, and only commit() (fsync,
// then rename, which is atomic within one directory) puts it in place. If commit() is never reached
// (an exception mid-write), the destructor deletes the temp file, so a file at the final path is always
// complete, and a previous file there survives until the new one replaces it.
#pragma once

#include <filesystem>

namespace dem::io {

class AtomicPath {
 public:
  // Creates the parent directories of final_path. The temp path is final_path + ".tmp." + pid, so two
  // processes never share one; one process must not hold two AtomicPaths for the same final path.
  explicit AtomicPath(std::filesystem::path final_path);
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  ~AtomicPath();  // removes the temp file unless committed

  const std::filesystem::path& temp() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  bool committed() const { return committed_; }

  // fsyncs the temp file, renames it over the final path and fsyncs the directory. Throws
  // std::runtime_error (and leaves the temp file to the destructor) on failure; commits at most once.
  void commit();

 private:
  std::filesystem::path final_, temp_;
  bool committed_ = false;
};

}  // namespace dem::io
