// Reading a cell spec (TOML) into a CellConfig. The spec library is the only place that knows TOML or spec
// key names: the keys (cell_keys), reading layers (cell_layers), cross-key checks (cell_consistency), the
// run and pack ids (cell_identity), and here the merge of base file, presets and overrides.
//
// Every problem is reported as "file:line:col: message" through SpecError (exit code 2): syntax errors,
// unknown keys (with the nearest known key suggested), wrong types, out-of-range or inconsistent values.
// Overrides given as "key=value" (e.g. --set geometry.fill_height=0.6R_s) are validated the same way.
// Lengths may be written relative to R_s as a string "<number>R_s" where the key allows it.
#pragma once

#include <string>
#include <vector>

#include "core/error.hpp"
#include "scene/cell_config.hpp"
#include "scene/initial_state.hpp"

namespace dem::spec {

class SpecError : public InputError {
 public:
  using InputError::InputError;
};

struct ResolvedSpec {
  scene::CellConfig config;
  scene::InitialSpec initial;          // [initial]: where the grains come from
  std::vector<double> sweep_heights;   // [sweep] fill_heights, d (empty if the spec has none)
  int realisations = 1;                // [study] realisations: independent packs per fill height
  std::string text;     // the resolved spec as TOML (every key, defaults filled in)
  std::string source;   // file it came from
  // The run's identity: 16 hex digits hashing the resolved values of every key that can change the
  // result (not output.snapshot_interval or protocol.checkpoint_interval, which provably do not).
  // The same physics written differently (comments, order, "0.4R_s" vs 4.0) has the same id.
  // For initial.source = "pack" the grains start from a file's content or the shared pack, so the id also
  // hashes that: the file's bytes, or the pack's height (the pack itself follows from the other keys).
  std::string run_id;
  // The shared settled pack's identity: the keys that shape it (geometry but H, grains, contact law,
  // gravity, integration, settling, seed) and initial.pack_height. Runs cut from one pack share it.
  std::string pack_id;
};

// A partial spec merged over the base (e.g. experiments/presets/smoke.toml): the same keys, any subset.
struct SpecLayer {
  std::string text;
  std::string name;  // file name used in messages
};

// Parses `path`, merges the `presets` over it in order, then applies `overrides` ("section.key=value",
// TOML value syntax; bare words are strings). Later layers win; validation runs on the result.
ResolvedSpec load_cell_spec(const std::string& path, const std::vector<std::string>& overrides = {},
                            const std::vector<std::string>& presets = {});
// Same, from text (for tests); `name` stands for the file name in messages.
ResolvedSpec parse_cell_spec(const std::string& text, const std::string& name,
                             const std::vector<std::string>& overrides = {},
                             const std::vector<SpecLayer>& presets = {});

// The full name of an observable protocol.target_error (and a study's TARGET) may name: "R_c" or
// "R_c_over_Rs" -> "R_c_over_Rs"; "" if it names none.
std::string target_observable(const std::string& name);
// "R_c=0.005" -> {"R_c_over_Rs", 0.005}; false if the text is no "<observable>=<number > 0>".
bool parse_target(const std::string& text, std::string& observable, double& error);

// The documentation of every key: section.key, unit, default, meaning (for `shear3d check --keys`).
std::string describe_keys();

}  // namespace dem::spec
