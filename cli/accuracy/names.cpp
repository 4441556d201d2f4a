#include "cli/accuracy/names.hpp"

#include <fmt/core.h>

#include <cmath>
#include <map>

namespace dem::app::accuracy {

std::string pm(double x, double e, int digits) {
  if (!std::isfinite(x)) return "—";
  // "± ?": no error (one realisation with a value: no spread)
  return std::isfinite(e) ? fmt::format("{:.{}f} ± {:.{}f}", x, digits, e, digits) : fmt::format("{:.{}f} ± ?", x, digits);
}

std::string escape_gnuplot(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '\'' ? std::string("''") : c == '_' ? std::string("\\\\_") : std::string(1, c);
  return out;
}

std::pair<std::string, std::string> display(const std::string& name) {
  static const std::map<std::string, std::pair<std::string, std::string>> names = {
      {"R_c_over_Rs", {"R_c / R_s", "R_c/R_s"}},          {"W_over_Rs", {"W / R_s", "W/R_s"}},
      {"omega0_over_Omega", {"{/Symbol w}_0 / {/Symbol W}", "ω₀/Ω"}}, {"a", {"a", "a"}},
      {"sigma_over_Rs", {"{/Symbol s} / R_s", "σ/R_s"}},   {"H_star_over_Rs", {"H* / R_s", "H*/R_s"}},
      {"amplitude", {"A", "A"}},                          {"R_c_max_shear_over_Rs", {"R_c (max shear) / R_s", "R_c(max shear)/R_s"}},
      {"H_measured_over_Rs", {"H_m / R_s", "H_m/R_s"}}};
  const auto it = names.find(name);
  return it == names.end() ? std::pair{escape_gnuplot(name), name} : it->second;
}

}  // namespace dem::app::accuracy
