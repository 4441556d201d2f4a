// Text for the XDMF sidecars (snapshot_writer.cpp, field_xdmf.cpp): XML-escaped strings and numbers
// written as the shortest decimal that reads back as the same double.
#pragma once

#include <array>
#include <charconv>
#include <string>

namespace dem::io {

inline std::string xml_number(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

inline std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace dem::io
