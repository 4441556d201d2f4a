#include "spec/cell_spec.hpp"

#include <algorithm>
#include <cmath>

#include "spec/cell_consistency.hpp"
#include "spec/cell_identity.hpp"
#include "spec/cell_keys.hpp"
#include "spec/cell_layers.hpp"
#include "spec/toml_support.hpp"

namespace dem::spec {

using detail::Applied;
using detail::fail;
using detail::format_real;
using detail::kTargetNames;
using detail::parse_document;
using detail::range_text;
using detail::read_text_file;
using detail::Values;
using scene::InitialSource;

ResolvedSpec parse_cell_spec(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                             const std::vector<SpecLayer>& presets) {
  Values c;
  Applied applied;
  std::vector<toml::table> layers;  // kept alive: queued relative values point into their nodes
  layers.reserve(presets.size() + 1);
  layers.push_back(parse_document(text, name));
  detail::apply_table(layers.back(), name, c, applied);
  std::string source = name;
  for (const auto& preset : presets) {
    layers.push_back(parse_document(preset.text, preset.name));
    detail::apply_table(layers.back(), preset.name, c, applied);
    source += " + " + preset.name;
  }
  std::vector<toml::table> override_tables;
  for (const auto& o : overrides) override_tables.push_back(detail::override_table(o));
  for (const auto& t : override_tables) detail::apply_table(t, name, c, applied);

  // Lengths given relative to R_s, now that R_s is known.
  const double rs = c.cell.split_radius;
  for (const auto& [def, val] : applied.relative) {
    const double x = val.first * rs;
    if (!std::isfinite(x) || x < def->lo || (def->lo_open && x == def->lo) || x > def->hi)
      fail(*val.second, name, std::string(def->section) + "." + def->name + ": must be " + range_text(*def));
    def->real(c) = x;
  }
  for (const auto& [def, entries] : applied.lists) {
    auto& out = def->list(c);
    out.clear();
    for (const auto& [x, relative, node] : entries) {
      const double h = relative ? x * rs : x;
      if (!std::isfinite(h) || h <= 0.0) fail(*node, name, std::string(def->section) + "." + def->name + ": every height must be > 0");
      out.push_back(h);
    }
  }
  if (!applied.set_keys.count("geometry.outer_radius")) c.cell.outer_radius = 1.3018 * rs;
  if (!applied.set_keys.count("contact.k_t")) c.cell.contact.k_t = c.cell.contact.k_n * 2.0 / 7.0;  // as contact_params.hpp
  c.cell.target_observable.clear();
  c.cell.target_error = 0.0;
  if (!c.target_error.empty()) {
    const std::string at = applied.set_keys.count("protocol.target_error") ? applied.set_keys.at("protocol.target_error").where : name + ":1:1";
    std::string names;
    for (const auto& [full, short_name] : kTargetNames) names += (names.empty() ? "" : ", ") + short_name;
    double x = 0.0;
    if (!parse_target(c.target_error, c.cell.target_observable, x))
      throw SpecError(at + ": protocol.target_error: expected \"<observable>=<error > 0>\" with one of " + names + ", got \"" +
                      c.target_error + "\"");
    c.cell.target_error = x;
    // One physics, one id: "R_c=0.005" and "R_c_over_Rs=5e-3" are the same target.
    c.target_error = c.cell.target_observable + "=" + format_real(x);
    if (c.cell.max_average_time > 0.0 && c.cell.max_average_time < c.cell.average_time)
      throw SpecError((applied.set_keys.count("protocol.max_average_time") ? applied.set_keys.at("protocol.max_average_time").where : at) +
                      ": protocol.max_average_time is below protocol.average_time");
  } else if (c.cell.max_average_time > 0.0) {
    throw SpecError(applied.set_keys.at("protocol.max_average_time").where + ": protocol.max_average_time needs protocol.target_error");
  }
  if (!applied.set_keys.count("initial.pack_height")) c.initial.pack_height = 1.2 * rs;
  const std::vector<std::string> sources = {"settle", "pack", "state", "lammps"};
  c.initial.source = static_cast<InitialSource>(std::find(sources.begin(), sources.end(), c.initial_source) - sources.begin());
  detail::check_consistency(c, applied, name);

  ResolvedSpec r;
  r.config = c.cell;
  r.initial = c.initial;
  r.sweep_heights = c.sweep_heights;
  r.realisations = c.realisations;
  r.text = detail::resolved_text(c);
  r.source = source;
  const auto at = applied.set_keys.count("initial.file") ? applied.set_keys.at("initial.file").where : name + ":1:1";
  r.run_id = detail::run_identity(c, at);
  r.pack_id = detail::pack_identity(c);
  return r;
}

ResolvedSpec load_cell_spec(const std::string& path, const std::vector<std::string>& overrides,
                            const std::vector<std::string>& presets) {
  std::vector<SpecLayer> layers;
  for (const auto& p : presets) layers.push_back({read_text_file(p), p});
  return parse_cell_spec(read_text_file(path), path, overrides, layers);
}

}  // namespace dem::spec
