// A table of numbers behind a figure: named columns, rows, and header lines (provenance, units).
#pragma once

#include <string>
#include <vector>

namespace dem::plot {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> header;  // written as "# ..." lines before the column names
  void add(std::vector<double> row) { rows.push_back(std::move(row)); }
};

// CSV text: "# header" lines, the column names, then the rows (shortest round-trip numbers; NaN as "nan").
std::string to_csv(const Table& t);

}  // namespace dem::plot
