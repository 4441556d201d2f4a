// What every fuzz test shares: how many cases (SHEAR3D_FUZZ_CASES, default thousands), the tally of a
// format's cases and its "[measured] <format>: N cases, A accepted, R refused (located)" line, the
// checks that a refusal is located, a scratch directory, and the source tree's experiments/.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace dem::fuzz {

namespace fs = std::filesystem;

// The fixed seed of every fuzz test (each format adds its own offset): the cases are the same on every run.
constexpr std::uint64_t kSeed = 0x5eed'f022'2024'0015ULL;

// Cases per format: SHEAR3D_FUZZ_CASES if set (a smaller count for sanitizer builds), else `fallback`.
inline int case_count(int fallback) {
  if (const char* env = std::getenv("SHEAR3D_FUZZ_CASES"))
    if (const int n = std::atoi(env); n > 0) return n;
  return fallback;
}

// With SHEAR3D_FUZZ_TRACE set, each case is named on stderr before it runs (to find one that crashes).
inline void trace(const std::string& what) {
  static const bool on = std::getenv("SHEAR3D_FUZZ_TRACE") != nullptr;
  if (on) std::fprintf(stderr, "fuzz: %s\n", what.c_str());
}

// The experiments/ directory of the source tree (SHEAR3D_SOURCE_DIR is set by tests/CMakeLists.txt).
inline fs::path experiments_dir() { return fs::path(SHEAR3D_SOURCE_DIR) / "experiments"; }

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// One format's cases: counted, reported, and at most a few failures printed in full.
class Tally {
 public:
  explicit Tally(std::string format) : format_(std::move(format)), t0_(std::chrono::steady_clock::now()) {}
  ~Tally() {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::printf("[measured] %s: %d cases, %d accepted, %d refused (located) in %.1f s\n", format_.c_str(), cases(),
                accepted_, refused_, s);
    std::fflush(stdout);
  }
  void accepted() { ++accepted_; }
  void refused() { ++refused_; }
  // A case that broke the contract: a test failure with everything needed to replay it.
  void bug(const std::string& what, const std::string& mutation, const std::string& input) {
    ++bugs_;
    if (bugs_ <= 5)
      ADD_FAILURE() << format_ << ": " << what << "\n  mutation: " << mutation << "\n  input (" << input.size()
                    << " bytes):\n" << input.substr(0, 3000);
  }
  int cases() const { return accepted_ + refused_ + bugs_; }
  int bugs() const { return bugs_; }

 private:
  std::string format_;
  std::chrono::steady_clock::time_point t0_;
  int accepted_ = 0, refused_ = 0, bugs_ = 0;
};

// "<name>:<line>:<col>: ..." with 1 <= line <= max_line + 1 and col >= 1 (TOML specs).
inline bool located_line_col(const std::string& message, const std::string& name, long max_line) {
  if (message.rfind(name + ":", 0) != 0) return false;
  static const std::regex pos(R"(^(\d+):(\d+): )");
  std::smatch m;
  const std::string rest = message.substr(name.size() + 1);
  if (!std::regex_search(rest, m, pos)) return false;
  const long line = std::stol(m[1]), col = std::stol(m[2]);
  return line >= 1 && line <= max_line + 1 && col >= 1;
}

// "<file>:<line>: ..." with 1 <= line <= max_line + 1 (LAMMPS data files).
inline bool located_line(const std::string& message, const std::string& file, long max_line) {
  if (message.rfind(file + ":", 0) != 0) return false;
  static const std::regex pos(R"(^(\d+): )");
  std::smatch m;
  const std::string rest = message.substr(file.size() + 1);
  if (!std::regex_search(rest, m, pos)) return false;
  const long line = std::stol(m[1]);
  return line >= 1 && line <= max_line + 1;
}

// "--set '<override>'" as the spec parser names an override in its messages: control characters, which
// it refuses, shown as \xNN.
inline std::string set_label(const std::string& o) {
  std::string s = "--set '";
  for (const char c : o) {
    const auto u = static_cast<unsigned char>(c);
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", u);
    s += (u < 0x20 && u != '\t') || u == 0x7f ? std::string(hex) : std::string(1, c);
  }
  return s + "'";
}

inline long line_count(const std::string& text) {
  long n = 0;
  for (char c : text) n += c == '\n';
  return n + 1;
}

// A scratch directory for the test, removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag)
      : path_(fs::temp_directory_path() / ("shear3d_fuzz_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace dem::fuzz
