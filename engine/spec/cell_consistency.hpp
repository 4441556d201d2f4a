// The cell spec's cross-key checks (a dt the contact time cannot resolve, a fill above the pack, ...).
// Internal to the spec library.
#pragma once

#include <string>

#include "spec/cell_keys.hpp"
#include "spec/cell_layers.hpp"

namespace dem::spec::detail {

// Throws SpecError located at the most recently set of the keys a failed check involves (the one a
// user most likely just changed); a check on defaults only points at `base_file`.
void check_consistency(const Values& v, const Applied& applied, const std::string& base_file);

}  // namespace dem::spec::detail
