// How the accuracy study's outputs write observables and numbers: display names (gnuplot enhanced text
// and Markdown), "x ± e", and gnuplot-safe text.
#pragma once

#include <string>
#include <utility>

namespace dem::app::accuracy {

// The display names of an observable: {gnuplot enhanced text, Markdown}.
std::pair<std::string, std::string> display(const std::string& name);
// "x ± e" with `digits` decimals; "x ± ?" without an error (one realisation: no spread), "—" without x.
std::string pm(double x, double e, int digits = 3);
// Text for a gnuplot single-quoted enhanced-text string (quotes doubled, _ not a subscript).
std::string escape_gnuplot(const std::string& s);

}  // namespace dem::app::accuracy
