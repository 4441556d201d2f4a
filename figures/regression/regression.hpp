// The figure regression (`shear3d make-reference`, `shear3d regress`; figures/reference/smoke/README.md).
#pragma once

#include <string>
#include <vector>

namespace dem::app {

// Figure regression (apps/regress_command.cpp): a reference from a preset run with several seeds, and a
// check of a results tree against it.
int make_reference_command(const std::vector<std::string>& seed_results, const std::string& out_dir);
int regress_command(const std::string& results, const std::string& reference_dir);


}  // namespace dem::app
