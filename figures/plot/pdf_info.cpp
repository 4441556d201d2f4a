#include "plot/pdf_info.hpp"

#include <regex>
#include <stdexcept>

#include "io/text_file.hpp"

namespace dem::io {

namespace {

// A PDF literal string: backslash, parentheses escaped; non-ASCII bytes dropped (keys here are ASCII).
std::string literal(const std::string& s) {
  std::string out = "(";
  for (const unsigned char c : s) {
    if (c == '\\' || c == '(' || c == ')') out += '\\';
    if (c >= 32 && c < 127) out += static_cast<char>(c);
  }
  return out + ")";
}

}  // namespace

void set_pdf_info(const std::filesystem::path& pdf, const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string bytes = read_text(pdf);
  // The last trailer: its /Size and /Root, and the offset of the last cross-reference section.
  const auto trailer_at = bytes.rfind("trailer");
  const auto startxref_at = bytes.rfind("startxref");
  if (trailer_at == std::string::npos || startxref_at == std::string::npos || startxref_at < trailer_at)
    throw std::runtime_error(pdf.string() + ": no classic PDF trailer to update");
  const std::string trailer = bytes.substr(trailer_at, startxref_at - trailer_at);
  std::smatch size, root, prev;
  const std::string tail = bytes.substr(startxref_at);
  if (!std::regex_search(trailer, size, std::regex(R"(/Size\s+(\d+))")) ||
      !std::regex_search(trailer, root, std::regex(R"(/Root\s+(\d+\s+\d+\s+R))")) ||
      !std::regex_search(tail, prev, std::regex(R"(startxref\s+(\d+))")))
    throw std::runtime_error(pdf.string() + ": cannot read its trailer");
  const long object = std::stol(size[1]);
  if (!bytes.empty() && bytes.back() != '\n') bytes += '\n';
  const std::size_t object_at = bytes.size();
  bytes += std::to_string(object) + " 0 obj\n<<";
  for (const auto& [k, v] : entries) bytes += " /" + k + " " + literal(v);
  bytes += " >>\nendobj\n";
  const std::size_t xref_at = bytes.size();
  char entry[32];
  std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", object_at);
  bytes += "xref\n" + std::to_string(object) + " 1\n" + entry;
  bytes += "trailer\n<< /Size " + std::to_string(object + 1) + " /Root " + root[1].str() + " /Info " + std::to_string(object) +
           " 0 R /Prev " + prev[1].str() + " >>\nstartxref\n" + std::to_string(xref_at) + "\n%%EOF\n";
  write_text_atomically(pdf, bytes);
}

}  // namespace dem::io
