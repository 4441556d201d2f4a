// The identities of a resolved cell spec: the run id (every key that can change a run's result, what its
// grains start from, the engine's arithmetic and measurement versions) and the shared pack's id.
// Internal to the spec library.
#pragma once

#include <string>

#include "spec/cell_keys.hpp"

namespace dem::spec::detail {

// 16 hex digits. `located_at` ("file:line:col" of initial.file) locates an unreadable initial file.
std::string run_identity(const Values& v, const std::string& located_at);
// The pack is the same cell settled at initial.pack_height: the pack keys plus that height.
std::string pack_identity(const Values& v);

}  // namespace dem::spec::detail
