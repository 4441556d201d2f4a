#include "plot/table.hpp"

#include <charconv>
#include <cmath>

namespace dem::plot {

std::string to_csv(const Table& t) {
  std::string out;
  for (const auto& h : t.header) out += "# " + h + "\n";
  for (std::size_t c = 0; c < t.columns.size(); ++c) out += (c ? "," : "") + t.columns[c];
  out += "\n";
  char buf[64];
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ",";
      if (std::isnan(row[c])) out += "nan";
      else out.append(buf, std::to_chars(buf, buf + sizeof buf, row[c]).ptr);
    }
    out += "\n";
  }
  return out;
}

}  // namespace dem::plot
