#include "plot/pdf_info.hpp"

#include <qpdf/QPDF.hh>
#include <qpdf/QPDFObjectHandle.hh>
#include <qpdf/QPDFWriter.hh>

#include <stdexcept>

#include "io/atomic_file.hpp"

namespace dem::io {

void set_pdf_info(const std::filesystem::path& pdf, const std::vector<std::pair<std::string, std::string>>& entries) {
  AtomicPath out(pdf);
  try {
    QPDF doc;
    doc.setSuppressWarnings(true);
    doc.setAttemptRecovery(false);  // a damaged file is an error, not something to rewrite silently
    doc.processFile(pdf.c_str());
    QPDFObjectHandle trailer = doc.getTrailer();
    QPDFObjectHandle info = trailer.getKey("/Info");
    if (!info.isDictionary()) {
      info = doc.makeIndirectObject(QPDFObjectHandle::newDictionary());
      trailer.replaceKey("/Info", info);
    }
    for (const auto& [key, value] : entries) info.replaceKey("/" + key, QPDFObjectHandle::newUnicodeString(value));
    // Everything else as it was (object streams, stream data); the /ID from the contents, not the clock,
    // so the same figure gets the same bytes.
    QPDFWriter writer(doc, out.temp().c_str());
    if (!doc.isEncrypted()) writer.setDeterministicID(true);
    writer.write();
  } catch (const std::exception& e) {
    throw std::runtime_error(pdf.string() + ": cannot set its document information: " + e.what());
  }
  out.commit();
}

}  // namespace dem::io
