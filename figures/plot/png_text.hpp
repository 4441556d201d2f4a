// PNG files: RGBA images written atomically, and provenance as tEXt chunks (key, value) added to an
// existing file (rewritten atomically).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dem::io {

void add_png_text(const std::filesystem::path& png, const std::vector<std::pair<std::string, std::string>>& entries);
std::vector<std::pair<std::string, std::string>> read_png_text(const std::filesystem::path& png);
// RGBA pixels (8 bits per channel, row 0 at the top) of any 8-bit PNG (palette, grey, RGB expanded).
std::vector<std::uint8_t> read_png_rgba(const std::filesystem::path& png, int* width, int* height);
// rgba: width * height * 4 bytes, row 0 at the top.
void write_png_rgba(const std::filesystem::path& png, int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace dem::io
