#include "plot/gnuplot_variables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dem::plot {

namespace {
std::string quoted(const std::string& v) {
  std::string q = "'";
  for (const char c : v) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}
}  // namespace

void GnuplotVariables::number(const std::string& name, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  text += name + " = " + (std::isfinite(v) ? std::string(buf) : std::string("NaN")) + "\n";
}

void GnuplotVariables::string(const std::string& name, const std::string& v) { text += name + " = " + quoted(v) + "\n"; }

void GnuplotVariables::strings(const std::string& name, const std::vector<std::string>& v) {
  text += "array " + name + "[" + std::to_string(std::max<std::size_t>(v.size(), 1)) + "] = [";
  for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + quoted(v[i]);
  text += v.empty() ? "'']\n" : "]\n";
}

void GnuplotVariables::numbers(const std::string& name, const std::vector<double>& v) {
  text += "array " + name + "[" + std::to_string(std::max<std::size_t>(v.size(), 1)) + "] = [";
  for (std::size_t i = 0; i < v.size(); ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    text += (i ? ", " : "") + (std::isfinite(v[i]) ? std::string(buf) : std::string("NaN"));
  }
  text += v.empty() ? "NaN]\n" : "]\n";
}

}  // namespace dem::plot
