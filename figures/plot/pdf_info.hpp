// Provenance in a PDF: the entries of its document information dictionary (/Info, PDF 1.7, ISO 32000-1,
// 14.3.3), set through qpdf, which reads classic cross-reference tables and cross-reference streams
// alike and rewrites the whole file (the original bytes are not kept). Written atomically.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dem::io {

// entries: keys of the information dictionary without the slash (Title, Author, Subject, Keywords,
// Creator, ...), each set as a PDF text string (PDFDocEncoding, or UTF-16 if the UTF-8 value needs it);
// other entries already there (Producer, CreationDate) are kept. Throws std::runtime_error if the file
// is not a readable PDF (qpdf does not try to repair it) or cannot be written.
void set_pdf_info(const std::filesystem::path& pdf, const std::vector<std::pair<std::string, std::string>>& entries);

}  // namespace dem::io
