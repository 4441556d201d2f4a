// The figures that have drawing code: for each, its builder (tables, plots and pictures), the settings it
// reads from its spec (checked by the spec library when the batch is planned) and the files it writes,
// so that each output is a make target of its own.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "pipeline/figure_context.hpp"
#include "spec/figure_spec.hpp"

namespace dem::app::figures {

struct FigureUnit {
  std::string name;                                  // fig1 ...
  void (*build)(const FigureContext&);
  std::vector<spec::FigureSetting> settings;         // [analysis], [plot] and [paper] keys it reads
  std::vector<std::string> (*outputs)(const nlohmann::json& figure_plan);  // file names under RESULTS
};

// A setting's declaration (bounds, lengths and choices are set on the result where they apply).
inline spec::FigureSetting setting_of(std::string section, std::string key, spec::SettingKind kind, std::string default_json,
                                      std::string alternative_json, std::string doc) {
  spec::FigureSetting s;
  s.section = std::move(section), s.key = std::move(key), s.kind = kind;
  s.default_json = std::move(default_json), s.alternative_json = std::move(alternative_json), s.doc = std::move(doc);
  return s;
}

const std::vector<FigureUnit>& figure_units();
const FigureUnit* figure_unit(const std::string& name);  // nullptr: the figure is only gathered
spec::FigureSettingTable figure_setting_table();

// Each figure's unit (figures/figN/figN.cpp).
FigureUnit fig1_unit();
FigureUnit fig2_unit();
FigureUnit fig3_unit();
FigureUnit fig4_unit();
FigureUnit fig5_unit();

}  // namespace dem::app::figures
