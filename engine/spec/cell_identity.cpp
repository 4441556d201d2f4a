#include "spec/cell_identity.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "spec/cell_spec.hpp"

namespace dem::spec::detail {

namespace {

using scene::InitialSource;

// Enters every run and pack id: bump it when the step loop computes other bits for the same spec (a
// changed summation order, say), so that runs, packs and checkpoints of the old arithmetic are not
// reused or resumed as if they were this code's. 2: contacts in batches, gravity summed first.
constexpr const char* kStepArithmetic = "\n[engine]\nstep_arithmetic = 2\n";
// Enters every run id (not the pack id): bump it when a run measures or records its fields differently
// for the same spec, so that older run.h5 files are not reused as this code's. 2: errors by blocking
// analysis, correlation times recorded.
constexpr const char* kMeasurement = "\n[engine]\nmeasurement = 3\n";

// FNV-1a, 64 bit (Fowler, Noll, Vo): deterministic everywhere, enough to tell specs apart.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// FNV-1a of a file's bytes, read in 1 MiB pieces: the same hash as of its whole text, without holding
// it (a start from the paper's cell reads a 74 MB state file, which as one string doubled the peak
// memory of the run).
std::uint64_t file_fnv1a(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string piece(1 << 20, '\0');
  std::uint64_t h = 0xcbf29ce484222325ULL;
  while (in) {
    in.read(piece.data(), static_cast<std::streamsize>(piece.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    h = fnv1a(got == piece.size() ? piece : piece.substr(0, got), h);
  }
  return h;
}

// What a run's grains start from, as identity text: nothing for "settle" (so ids of settled runs do not
// depend on the [initial] section existing), the pack's height for "pack", a file's content (not its
// name) for "state" and "lammps".
std::string initial_identity(const Values& v, const std::string& located_at) {
  const auto& init = v.initial;
  if (init.source == InitialSource::settle) return "";
  std::string text = "\n[initial]\nsource = " + quoted(v.initial_source) + "\n";
  if (init.source == InitialSource::pack) return text + "pack_height = " + format_real(init.pack_height) + "\n";
  if (!std::filesystem::is_regular_file(init.file))
    throw SpecError(located_at + ": initial.file: cannot read '" + init.file + "'");
  text += "file_content = " + hex16(file_fnv1a(init.file)) + "\n";
  if (init.source == InitialSource::lammps) {
    for (const auto& [t, fam] : init.lammps_types) text += "type_" + std::to_string(t) + " = " + quoted(fam) + "\n";
    text += "split_radius = " + format_real(v.cell.split_radius) + "\n";
  }
  return text;
}

}  // namespace

std::string run_identity(const Values& v, const std::string& located_at) {
  return hex16(fnv1a(resolved_text(v, [](const KeyDef& k) { return k.affects.result; }) + initial_identity(v, located_at) +
                     kStepArithmetic + kMeasurement));
}

std::string pack_identity(const Values& v) {
  return hex16(fnv1a(resolved_text(v, [](const KeyDef& k) { return k.affects.pack; }) + "\n[pack]\nheight = " +
                     format_real(v.initial.pack_height) + "\n" + kStepArithmetic));
}

}  // namespace dem::spec::detail
