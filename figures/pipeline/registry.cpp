#include "pipeline/registry.hpp"

namespace dem::app::figures {

const std::vector<FigureUnit>& figure_units() {
  static const std::vector<FigureUnit> units = {fig1_unit(), fig2_unit(), fig3_unit(), fig4_unit(), fig5_unit()};
  return units;
}

const FigureUnit* figure_unit(const std::string& name) {
  for (const auto& u : figure_units())
    if (u.name == name) return &u;
  return nullptr;
}

spec::FigureSettingTable figure_setting_table() {
  spec::FigureSettingTable table;
  for (const auto& u : figure_units()) table.emplace_back(u.name, u.settings);
  return table;
}

}  // namespace dem::app::figures
