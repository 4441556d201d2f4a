#include "cli/plan_rules.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.hpp"

namespace dem::app {

namespace fs = std::filesystem;

std::string sh(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : ch == '$' ? std::string("$$") : std::string(1, ch);
  return out + "'";
}

std::string spec_words(const std::vector<std::string>& layers, const std::vector<std::string>& overrides) {
  std::string out;
  for (const auto& l : layers) out += " --preset " + sh(l);
  for (const auto& o : overrides) out += " --set " + sh(o);
  return out;
}

std::string preset_path(const std::string& experiments, const std::string& name) {
  if (name.empty()) return "";
  if (fs::is_regular_file(name)) return name;
  const fs::path named = fs::path(experiments) / "presets" / (name + ".toml");
  if (fs::is_regular_file(named)) return named.string();
  throw InputError("no preset '" + name + "': neither a file nor " + named.string());
}

void require_make_safe(const std::string& p) {
  if (p.find_first_of(" \t#$:%;'\"\\") != std::string::npos)
    throw InputError("'" + p + "': the results and experiments paths must not contain spaces or any of # $ : % ; ' \" \\ (make)");
}

std::string ensemble_label(double h, double rs, const std::vector<std::string>& taken) {
  const std::string base = fmt::format("H{:.3f}Rs", h / rs);
  std::string label = base;
  for (int k = 2; std::find(taken.begin(), taken.end(), label) != taken.end(); ++k) label = base + "-" + std::to_string(k);
  return label;
}

// A failure the same physics would meet again (the guard stopped it, or a pack did not settle: the id is
// the physics and the arithmetic) is not redone by a repeated make, which says so instead; removing the
// failure file retries it. Other failures (I/O, a killed process) are retried.
std::string skip_known_failure(const std::string& failure_file) {
  return fmt::format("\t@if [ -f {0} ] && grep -q -e 'became unstable' -e 'did not settle' {0}; then echo \"{0}: failed before, the "
                     "same physics fails again (remove it to retry): $$(head -n 1 {0})\"; exit 1; fi\n",
                     failure_file);
}

std::string pack_rule(const std::string& pack_path, const std::string& spec_args, const std::string& pack_id) {
  return fmt::format("{}:\n{}\t$(LAUNCH) $(SHEAR3D) pack {} --expect-id {} --out $@\n\n", pack_path, skip_known_failure(pack_path + ".failed.txt"),
                     spec_args, pack_id);
}

std::string run_rule(const std::string& run_dir, const std::string& pack_path, bool needs_pack, const std::string& spec_args,
                     const std::string& run_id, const std::string& packs_dir, const std::string& label, const std::string& then) {
  return fmt::format("{}/run.h5:{}\n{}\t$(LAUNCH) $(SHEAR3D) run {} --expect-id {} --packs {} --out {} --label {}\n{}\n", run_dir,
                     needs_pack ? " | " + pack_path : "", skip_known_failure(run_dir + "/run.failed.txt"), spec_args, run_id, packs_dir,
                     run_dir, sh(label), then.empty() ? "" : "\t" + then + "\n");
}

// The analysis is milliseconds: redone whenever the binary changes, never re-simulated for it. It also
// draws the run's time series with its steady-state check (steady.png).
std::string analysis_rule(const std::string& run_dir) {
  return fmt::format("{0}/analysis.json {0}/steady.png &: {0}/run.h5 $(SHEAR3D)\n\t$(SHEAR3D) analyze {0}/run.h5 --out {0}/analysis.json "
                     "--steady-plot {0}/steady.png\n\n",
                     run_dir);
}

std::string pool_rule(const std::string& ensemble_file, const std::string& plan_json, const std::vector<std::string>& run_dirs,
                      const std::string& label) {
  std::string deps;
  for (const auto& d : run_dirs) deps += " " + d + "/analysis.json";
  return fmt::format("{0}: {1}{2}\n\t$(SHEAR3D) pool {1} {3}\n\n", ensemble_file, plan_json, deps, label);
}

std::string grouped_rule(const std::vector<std::string>& targets, const std::vector<std::string>& prerequisites,
                         const std::string& recipe) {
  std::string out;
  for (const auto& t : targets) out += (out.empty() ? "" : " ") + t;
  out += targets.size() > 1 ? " &:" : ":";
  for (const auto& p : prerequisites) out += " " + p;
  return out + "\n\t" + recipe + "\n\n";
}

namespace {
// A hard link (the same bits, no space), or a copy where the trees are on different file systems.
void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to);
}

void link_tree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to.parent_path());
  const fs::path tmp = to.string() + ".linking";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  for (const auto& e : fs::directory_iterator(from)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name == "checkpoint.h5" || name.find(".tmp.") != std::string::npos) continue;
    link_or_copy(e.path(), tmp / name);
  }
  fs::rename(tmp, to);  // whole or not at all
}
}  // namespace

bool link_finished_run(const fs::path& run_dir, const std::vector<std::string>& trees) {
  if (fs::exists(run_dir / "run.h5")) return true;
  if (fs::exists(run_dir)) return false;  // a run of its own in progress (checkpoint) or failed: leave it
  for (const auto& t : trees) {
    const fs::path other = fs::path(t) / "runs" / run_dir.filename();
    if (fs::exists(other / "run.h5") && fs::absolute(other) != fs::absolute(run_dir)) {
      link_tree(other, run_dir);
      return true;
    }
  }
  return false;
}

bool link_finished_pack(const fs::path& pack_file, const std::vector<std::string>& trees) {
  if (fs::exists(pack_file)) return true;
  for (const auto& t : trees) {
    const fs::path other = fs::path(t) / "packs" / pack_file.filename();
    if (fs::exists(other) && fs::absolute(other) != fs::absolute(pack_file)) {
      fs::create_directories(pack_file.parent_path());
      link_or_copy(other, pack_file);
      return true;
    }
  }
  return false;
}

}  // namespace dem::app
