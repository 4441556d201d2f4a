// Plot outputs: gnuplot runs write their files atomically (a failing script leaves no file), PNGs carry
// provenance text chunks, and tables serialise to CSV with their header lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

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

TEST_F(PlotIo, PdfGetsAnInformationDictionaryByIncrementalUpdate) {
  const fs::path pdf = dir / "f.pdf";
  io::run_gnuplot(dir / "f.gp", "plot x\n", {{"pdfcairo size 2in,1.5in", pdf}});
  const std::string before = io::read_text(pdf);
  io::set_pdf_info(pdf, {{"Title", "Fig. (1)"}, {"Keywords", "runs 0123456789abcdef"}});
  const std::string after = io::read_text(pdf);
  EXPECT_EQ(after.substr(0, before.size()), before);  // the original bytes are kept
  EXPECT_NE(after.find("/Title (Fig. \\(1\\))"), std::string::npos);
  EXPECT_NE(after.find("/Keywords (runs 0123456789abcdef)"), std::string::npos);
  // The new trailer points at the new dictionary and back at the old cross-reference section.
  const auto trailer = after.substr(after.rfind("trailer"));
  EXPECT_NE(trailer.find("/Info "), std::string::npos);
  EXPECT_NE(trailer.find("/Prev "), std::string::npos);
  EXPECT_EQ(after.substr(after.size() - 6), "%%EOF\n");
  // The offsets are right: startxref points at the new section, its entry at the new object.
  const auto sx = after.rfind("startxref");
  const std::size_t xref = std::stoul(after.substr(sx + 10));
  ASSERT_EQ(after.substr(xref, 5), "xref\n");
  const auto section = after.substr(xref + 5);
  const std::string object = section.substr(0, section.find(' '));
  const std::size_t entry = std::stoul(section.substr(section.find('\n') + 1, 10));
  EXPECT_EQ(after.substr(entry, object.size() + 6), object + " 0 obj");
  EXPECT_THROW(io::set_pdf_info(dir / "f.gp", {{"Title", "x"}}), std::runtime_error);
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
