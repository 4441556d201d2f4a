// Plot outputs: gnuplot runs write their files atomically (a failing script leaves no file), PNGs and
// PDFs carry provenance (text chunks; the /Info dictionary, checked with qpdf and poppler), and tables
// serialise to CSV with their header lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <qpdf/QPDF.hh>
#include <qpdf/QPDFObjectHandle.hh>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>

#include "plot/gnuplot.hpp"
#include "plot/pdf_info.hpp"
#include "plot/png_text.hpp"
#include "io/text_file.hpp"
#include "plot/table.hpp"

namespace dem {
namespace {

namespace fs = std::filesystem;

class PlotIo : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() /
                 ("shear3d_plot_io_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::remove_all(dir), fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(PlotIo, GnuplotWritesPngAndPdfAndPngCarriesProvenance) {
  const fs::path png = dir / "f.png", pdf = dir / "f.pdf";
  io::run_gnuplot(dir / "f.gp", "plot sin(x) title 'sin'\n", {{"pngcairo size 200,150", png}, {"pdfcairo size 2in,1.5in", pdf}});
  ASSERT_TRUE(fs::exists(png));
  ASSERT_TRUE(fs::exists(pdf));
  EXPECT_EQ(io::read_text(pdf).substr(0, 5), "%PDF-");
  io::add_png_text(png, {{"Software", "shear3d test"}, {"Source", "runs 0123456789abcdef"}});
  const auto text = io::read_png_text(png);
  EXPECT_NE(std::find(text.begin(), text.end(), std::pair<std::string, std::string>{"Source", "runs 0123456789abcdef"}), text.end());
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

// What qpdf's library reads back from a PDF's /Info: key (without the slash) -> UTF-8 value.
std::map<std::string, std::string> read_pdf_info(const fs::path& pdf) {
  QPDF doc;
  doc.setAttemptRecovery(false);
  doc.processFile(pdf.c_str());
  std::map<std::string, std::string> out;
  QPDFObjectHandle info = doc.getTrailer().getKey("/Info");
  if (!info.isDictionary()) return out;
  for (const auto& key : info.getKeys())
    if (info.getKey(key).isString()) out[key.substr(1)] = info.getKey(key).getUTF8Value();
  return out;
}

// Runs a shell command, its output to `log`; its exit status.
int run(const std::string& command, const fs::path& log) { return std::system((command + " >" + log.string() + " 2>&1").c_str()); }

// The entries are set as text strings (parentheses, non-ASCII), the file passes qpdf --check and poppler
// reads the title, cairo's own entries (Producer) stay, and no temp file is left; a file that is not a
// PDF is an error and is left as it was.
TEST_F(PlotIo, PdfGetsItsInformationDictionaryEntries) {
  const fs::path pdf = dir / "f.pdf";
  io::run_gnuplot(dir / "f.gp", "plot x\n", {{"pdfcairo size 2in,1.5in", pdf}});
  ASSERT_EQ(read_pdf_info(pdf).count("Title"), 0u) << "gnuplot's PDF has no title yet";
  const std::string producer = read_pdf_info(pdf)["Producer"];
  ASSERT_NE(producer.find("cairo"), std::string::npos) << "cairo names itself as Producer";
  io::set_pdf_info(pdf, {{"Title", "Fig. (1)"}, {"Creator", "shear3d 0123abc"}, {"Subject", "\u03c9/\u03a9 at the surface"},
                         {"Keywords", "runs 0123456789abcdef"}, {"Author", "shear3d"}});
  const auto info = read_pdf_info(pdf);
  EXPECT_EQ(info.at("Title"), "Fig. (1)");
  EXPECT_EQ(info.at("Creator"), "shear3d 0123abc");
  EXPECT_EQ(info.at("Subject"), "\u03c9/\u03a9 at the surface");
  EXPECT_EQ(info.at("Keywords"), "runs 0123456789abcdef");
  EXPECT_EQ(info.at("Author"), "shear3d");
  EXPECT_EQ(info.count("Producer") ? info.at("Producer") : "", producer) << "cairo's entries are kept";
  EXPECT_EQ(run("qpdf --check " + pdf.string(), dir / "check.log"), 0) << io::read_text(dir / "check.log");
  ASSERT_EQ(run("pdfinfo " + pdf.string(), dir / "pdfinfo.log"), 0) << io::read_text(dir / "pdfinfo.log");
  const std::string poppler = io::read_text(dir / "pdfinfo.log");
  EXPECT_TRUE(std::regex_search(poppler, std::regex("(^|\n)Title: +Fig\\. \\(1\\)\n"))) << poppler;
  EXPECT_TRUE(std::regex_search(poppler, std::regex("\nSubject: +\u03c9/\u03a9 at the surface\n"))) << poppler;
  // Setting again replaces, and the same entries on the same file give the same bytes (/ID from the contents).
  io::set_pdf_info(pdf, {{"Title", "Fig. 2"}});
  EXPECT_EQ(read_pdf_info(pdf).at("Title"), "Fig. 2");
  EXPECT_EQ(read_pdf_info(pdf).at("Keywords"), "runs 0123456789abcdef");
  fs::copy_file(pdf, dir / "g.pdf");
  io::set_pdf_info(pdf, {{"Title", "Fig. 3"}});
  io::set_pdf_info(dir / "g.pdf", {{"Title", "Fig. 3"}});
  EXPECT_EQ(io::read_text(pdf), io::read_text(dir / "g.pdf"));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();

  const std::string script = io::read_text(dir / "f.gp");
  EXPECT_THROW(io::set_pdf_info(dir / "f.gp", {{"Title", "x"}}), std::runtime_error);
  EXPECT_EQ(io::read_text(dir / "f.gp"), script);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

// A PDF whose cross-reference is a stream (PDF 1.5, ISO 32000-1 7.5.8; qpdf --object-streams=generate
// makes one, with no classic trailer) gets its entries too, and stays a valid PDF with an xref stream.
TEST_F(PlotIo, PdfWithACrossReferenceStreamGetsItsEntriesToo) {
  const fs::path plain = dir / "plain.pdf", pdf = dir / "xref_stream.pdf";
  io::run_gnuplot(dir / "f.gp", "plot x\n", {{"pdfcairo size 2in,1.5in", plain}});
  ASSERT_EQ(run("qpdf --object-streams=generate " + plain.string() + " " + pdf.string(), dir / "make.log"), 0) << io::read_text(dir / "make.log");
  const std::string before = io::read_text(pdf);
  ASSERT_NE(before.find("/XRef"), std::string::npos) << "qpdf made no cross-reference stream";
  ASSERT_EQ(before.find("\ntrailer"), std::string::npos) << "the file still has a classic trailer";
  io::set_pdf_info(pdf, {{"Title", "Fig. 4"}, {"Keywords", "runs fedcba9876543210"}});
  const auto info = read_pdf_info(pdf);
  EXPECT_EQ(info.at("Title"), "Fig. 4");
  EXPECT_EQ(info.at("Keywords"), "runs fedcba9876543210");
  EXPECT_EQ(run("qpdf --check " + pdf.string(), dir / "check.log"), 0) << io::read_text(dir / "check.log");
  EXPECT_NE(io::read_text(pdf).find("/XRef"), std::string::npos) << "the cross-reference stays a stream";
}

TEST_F(PlotIo, AFailingScriptLeavesNoOutputAndSaysWhichScript) {
  const fs::path png = dir / "bad.png";
  try {
    io::run_gnuplot(dir / "bad.gp", "plot this_is_not_a_function(x)\n", {{"pngcairo", png}});
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.gp"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(png));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(PlotTable, CsvHasHeaderColumnsAndExactNumbers) {
  plot::Table t;
  t.header = {"provenance"};
  t.columns = {"x", "y"};
  t.add({0.1, NAN});
  t.add({1.0 / 3.0, -2e-300});
  EXPECT_EQ(plot::to_csv(t), "# provenance\nx,y\n0.1,nan\n0.3333333333333333,-2e-300\n");
}

}  // namespace
}  // namespace dem
