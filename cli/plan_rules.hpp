// Pieces of a generated batch makefile shared by the study plans (apps/plan_command.cpp for the figures,
// apps/accuracy_plan_command.cpp for the accuracy study): shell quoting, the pack, run, analysis and
// pooling rules, and linking finished runs and packs from other results trees instead of re-running them
// (a run's id is its physics: the same id in another tree is the same result).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dem::app {

// Single quotes for the shell (make passes recipe lines to /bin/sh); '$' doubled for make.
std::string sh(const std::string& s);
// "--preset 'a' --set 'k=v' ..." (each word quoted).
std::string spec_words(const std::vector<std::string>& layers, const std::vector<std::string>& overrides);
// The preset named by `name` (a file, or EXPERIMENTS/presets/<name>.toml); InputError if neither.
std::string preset_path(const std::string& experiments, const std::string& name);
// Refuses paths make would misread in a target name.
void require_make_safe(const std::string& path);
// A fill height's ensemble name: "H0.400Rs" (no '=' or ':'), made unique among `taken` by a suffix.
std::string ensemble_label(double h, double rs, const std::vector<std::string>& taken);

// make rules: the pack (settled by `shear3d pack`), the run, its analysis, an ensemble's pooling.
std::string pack_rule(const std::string& pack_path, const std::string& spec_args, const std::string& pack_id);
std::string run_rule(const std::string& run_dir, const std::string& pack_path, bool needs_pack, const std::string& spec_args,
                     const std::string& run_id, const std::string& packs_dir, const std::string& label,
                     const std::string& then = "");  // a further recipe line (e.g. the batch's ETA)
std::string analysis_rule(const std::string& run_dir);
std::string pool_rule(const std::string& ensemble_file, const std::string& plan_json, const std::vector<std::string>& run_dirs,
                      const std::string& label);
// One recipe that makes all of `targets` at once: a grouped rule (GNU make >= 4.3, `&:`) when there are
// several, so make runs it once for the group and remakes the group when any target is missing or older
// than a prerequisite.
std::string grouped_rule(const std::vector<std::string>& targets, const std::vector<std::string>& prerequisites,
                         const std::string& recipe);

// Hard-links a finished run directory (run.h5 present) or pack file of the same id from one of the
// `trees` (other results directories) into place, if it is not there yet. True if it is there after.
bool link_finished_run(const std::filesystem::path& run_dir, const std::vector<std::string>& trees);
bool link_finished_pack(const std::filesystem::path& pack_file, const std::vector<std::string>& trees);

}  // namespace dem::app
