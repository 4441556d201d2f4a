// ACCURACY.md: the accuracy study's results as tables (rows, finite size, claims, fronts, the settings
// the front supports, what refining each knob buys, the presets' costs).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

#include "cli/accuracy/results.hpp"

namespace dem::app::accuracy {

void write_markdown(const nlohmann::json& plan, const Results& res, const std::filesystem::path& path);

}  // namespace dem::app::accuracy
