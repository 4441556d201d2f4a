// shear3d hard: runs hard cases (experiments/hard/*.toml) in their short or long form, prints one verdict
// line each, and with --out writes <out>/<case>.json per case (reused when its spec and form are
// unchanged, so an interrupted `make hard` resumes), then <out>/HARD.md and <out>/hard.json for all.
#include <cmath>
#include <filesystem>
#include <functional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/revision.hpp"
#include "hard/hard_case.hpp"
#include "io/text_file.hpp"
#include "spec/hard_spec.hpp"

namespace dem::app {

namespace {

namespace fs = std::filesystem;

nlohmann::ordered_json verdict_json(const hard::Verdict& v, const std::string& spec_hash, bool long_form) {
  nlohmann::ordered_json j;
  j["case"] = v.name;
  j["title"] = v.title;
  j["scenario"] = v.scenario;
  j["expect"] = v.expect;
  j["form"] = long_form ? "long" : "short";
  j["spec_hash"] = spec_hash;
  j["code_revision"] = code_revision();
  j["steps"] = v.outcome.steps;
  j["wall_s"] = v.wall_s;
  j["invariant"] = v.outcome.invariant;
  j["worst"] = std::isfinite(v.outcome.worst) ? nlohmann::ordered_json(v.outcome.worst) : nlohmann::ordered_json();
  j["limit"] = v.outcome.limit;
  j["stopped"] = v.outcome.stopped;
  j["diagnosis"] = v.outcome.diagnosis;
  j["passed"] = v.passed;
  j["verdict"] = v.summary;
  auto& m = j["measured"] = nlohmann::ordered_json::object();
  for (const auto& [name, value] : v.outcome.measured)
    m[name] = std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json();
  return j;
}

std::string number(const nlohmann::ordered_json& x) {
  return x.is_number() ? fmt::format("{:.3g}", x.get<double>()) : std::string("-");
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string markdown(const std::vector<nlohmann::ordered_json>& cases, bool long_form) {
  std::string md = "# Hard cases\n\n";
  int passed = 0;
  for (const auto& c : cases) passed += c["passed"].get<bool>() ? 1 : 0;
  md += fmt::format("{} of {} cases pass ({} form; `make hard` for the long form, `ctest -L hard` the short). "
                    "Each case is a spec in experiments/hard/ whose header says what makes it hard, the invariant and "
                    "the tolerance's basis. *Worst* is the invariant's worst value over the run, against *limit* (for a "
                    "case that expects a stop: what tripped the guard, against the guard's limit; the cases' own "
                    "sections say what each pair means).\n\n",
                    passed, cases.size(), long_form ? "long" : "short");
  md += "| case | scenario | expects | steps | wall (s) | worst | limit | verdict |\n|---|---|---|---:|---:|---:|---:|---|\n";
  for (const auto& c : cases)
    md += fmt::format("| {} | {} | {} | {} | {:.1f} | {} | {} | {} |\n", c["case"].get<std::string>(),
                      c["scenario"].get<std::string>(), c["expect"].get<std::string>(), c["steps"].get<long>(),
                      c["wall_s"].get<double>(), number(c["worst"]), number(c["limit"]),
                      c["verdict"].get<std::string>());
  md += "\n## Each case\n";
  for (const auto& c : cases) {
    md += fmt::format("\n### {}: {}\n\nInvariant: {}.\n\n", c["case"].get<std::string>(), c["title"].get<std::string>(),
                      c["invariant"].get<std::string>());
    for (const auto& [name, value] : c["measured"].items()) md += fmt::format("- {}: {}\n", name, number(value));
    if (!c["diagnosis"].get<std::string>().empty())
      md += fmt::format("\nThe guard's diagnosis:\n\n```\n{}\n```\n", c["diagnosis"].get<std::string>());
  }
  return md;
}

}  // namespace

int hard_command(const HardArgs& args) {
  if (args.list) {
    for (const hard::Scenario& s : hard::scenarios()) {
      fmt::print("{}: {}\n", s.name, s.help);
      for (const hard::ParamDef& p : s.params)
        fmt::print("  {} = {}  # {}\n", p.name, p.is_text ? "\"" + p.text + "\"" : fmt::format("{}", p.number), p.help);
    }
    return 0;
  }
  std::vector<hard::CaseSpec> specs;
  for (const std::string& path : args.cases) specs.push_back(spec::read_hard_case(path, hard::scenarios()));
  if (!args.out_dir.empty()) fs::create_directories(args.out_dir);
  std::vector<nlohmann::ordered_json> done;
  bool all_passed = true;
  for (const hard::CaseSpec& spec : specs) {
    const std::string hash = fmt::format("{:016x}", std::hash<std::string>{}(io::read_text(spec.source)));
    const fs::path record = args.out_dir.empty() ? fs::path() : fs::path(args.out_dir) / (spec.name + ".json");
    nlohmann::ordered_json j;
    if (!record.empty() && fs::exists(record)) {
      auto old = nlohmann::ordered_json::parse(io::read_text(record), nullptr, false);
      if (!old.is_discarded() && old.value("spec_hash", "") == hash && old.value("form", "") == (args.long_form ? "long" : "short") &&
          old.value("code_revision", "") == code_revision())
        j = old;
    }
    const bool reused = !j.is_null();
    if (!reused) {
      const hard::Verdict v = hard::run_case(spec, args.long_form);
      j = verdict_json(v, hash, args.long_form);
      if (!record.empty()) io::write_text_atomically(record, j.dump(2) + "\n");
    }
    fmt::print("{:<26} {:<8} {:>9} steps {:>7.1f} s  worst {:>9} (limit {})  {}{}\n", spec.name,
               j["passed"].get<bool>() ? "pass" : "FAIL", j["steps"].get<long>(), j["wall_s"].get<double>(),
               number(j["worst"]), number(j["limit"]), j["verdict"].get<std::string>(), reused ? " (reused)" : "");
    if (!j["passed"].get<bool>() && !j["diagnosis"].get<std::string>().empty() &&
        j["verdict"].get<std::string>().find(first_line(j["diagnosis"].get<std::string>())) == std::string::npos)
      fmt::print("  {}\n", first_line(j["diagnosis"].get<std::string>()));
    all_passed = all_passed && j["passed"].get<bool>();
    done.push_back(j);
  }
  if (!args.out_dir.empty()) {
    io::write_text_atomically(fs::path(args.out_dir) / "hard.json", nlohmann::ordered_json(done).dump(2) + "\n");
    io::write_text_atomically(fs::path(args.out_dir) / "HARD.md", markdown(done, args.long_form));
  }
  return all_passed ? 0 : static_cast<int>(ExitCode::failure);
}

}  // namespace dem::app
