// gnuplot variable definitions for the scripts of figures/**/*.gp: name = value, numbers exact (%.17g,
// NaN for any non-finite), strings single-quoted (gnuplot doubles a quote inside).
#pragma once

#include <string>
#include <vector>

namespace dem::plot {

struct GnuplotVariables {
  std::string text;
  void number(const std::string& name, double v);
  void string(const std::string& name, const std::string& v);
  void strings(const std::string& name, const std::vector<std::string>& v);  // array name[n] (1-based)
  void numbers(const std::string& name, const std::vector<double>& v);       // array name[n]
};

}  // namespace dem::plot
