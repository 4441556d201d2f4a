// Provenance in a PDF: an incremental update (PDF 1.7, ISO 32000-1, 7.5.6) appends a new document
// information dictionary and a trailer pointing at it; the original bytes are kept. Written atomically.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dem::io {

// entries: keys of the information dictionary (Title, Author, Subject, Keywords, Creator, ...).
// Throws std::runtime_error if the file has no classic trailer to update.
void set_pdf_info(const std::filesystem::path& pdf, const std::vector<std::pair<std::string, std::string>>& entries);

}  // namespace dem::io
