#include "steady/steady_check.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace dem::steady {

analysis::SteadyVerdict check_steady_state(const measure::ObservableSeries& s) {
  std::vector<analysis::TrendTest> tests;
  for (const char* name : {"omega_0", "drive_torque"}) {
    const measure::ObservableColumn* c = s.find(name);
    if (!c || !std::isfinite(s.average_start_time) || !std::isfinite(s.average_end_time)) {
      analysis::TrendTest t;
      t.name = name;
      t.reason = "no time series recorded (output.observables_interval = 0, or a run file written before they were)";
      tests.push_back(t);
      continue;
    }
    const measure::ObservableColumn* w = std::string(name) == "omega_0" ? s.find("omega_0_moment") : nullptr;
    tests.push_back(analysis::trend_test(name, s.time, c->values, s.average_start_time, s.average_end_time,
                                         w ? w->values : std::vector<double>{}));
  }
  return analysis::steady_verdict(std::move(tests));
}

}  // namespace dem::steady
