// The gnuplot scripts of the figures (figures/<figure>/<figure>.gp and figures/plot/style.gp), embedded
// in the binary at build time (figures/plot/embed_scripts.cmake), by file stem.
#pragma once

#include <string_view>

namespace dem::plot {

// Throws std::runtime_error for a name no script has.
std::string_view gnuplot_script(std::string_view name);

}  // namespace dem::plot
