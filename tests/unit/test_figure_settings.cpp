// The figures' own settings (figures/figN/figN.cpp) against the spec library's checks. Apart from
// test_study so that the sanitizer build need not build the figure pipeline (it links OSMesa, gnuplot's
// runner and qpdf); tests/cli/test_figure_settings.sh checks that each setting changes its drawing.
#include <gtest/gtest.h>

#include <string>

#include "pipeline/registry.hpp"
#include "spec/cell_spec.hpp"
#include "spec/figure_spec.hpp"

namespace dem {
namespace {

using spec::SpecError;

const std::string kTitle = "[figure]\ntitle = \"t\"\n";

// Every figure's declared settings: the default and the alternative (what tests/cli/test_figure_settings.sh
// sets to see the drawing change) are valid values of their own declaration, and differ.
TEST(FigureSpec, EveryDeclaredSettingsDefaultAndAlternativeAreValidAndDiffer) {
  const auto table = app::figures::figure_setting_table();
  ASSERT_EQ(table.size(), 5u);
  for (const auto& [figure, settings] : table)
    for (const auto& k : settings) {
      EXPECT_NE(k.default_json, k.alternative_json) << figure << " " << k.key;
      for (const std::string* value : {&k.default_json, &k.alternative_json}) {
        const std::string text = kTitle + "[runs]\nfill_heights = \"sweep\"\n[" + k.section + "]\n" + k.key + " = " + *value + "\n";
        try {
          const auto f = spec::parse_figure_spec(text, figure + ".toml", 10.0, table);
          const std::string& json = k.section == "analysis" ? f.analysis_json : k.section == "plot" ? f.plot_json : f.paper_json;
          EXPECT_NE(json.find("\"" + k.key + "\": "), std::string::npos) << json;
        } catch (const SpecError& e) {
          ADD_FAILURE() << figure << " " << k.section << "." << k.key << " = " << *value << ": " << e.what();
        }
      }
    }
}

}  // namespace
}  // namespace dem
