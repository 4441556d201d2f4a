// The cell spec parser's basics: the paper's defaults, SpecError as an InputError, the key
// documentation, and specs read from files. The rest of its contract, one concept a file:
// test_cell_spec_errors.cpp (located errors), _consistency (checks across keys), _overrides (relative
// lengths, --set, presets), _identity (the resolved text and the run id).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>

#include "core/error.hpp"
#include "scene/cell_config.hpp"
#include "spec/cell_spec.hpp"
#include "support/assert_close.hpp"
#include "support/cell_spec_checks.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

using scene::CellConfig;
using spec::SpecError;
using test::contains;
using test::expect_same_config;
using test::keys_of;
using test::parse;
using test::starts_with;

// ---------------------------------------------------------------------------------------------------
// Defaults

TEST(CellSpec, EmptySpecGivesThePapersDefaults) {
  const auto r = parse("");
  const CellConfig& c = r.config;
  EXPECT_EQ(c.contact.normal_law, "hertz");
  EXPECT_EQ(c.contact.k_n, 2.0e5);
  // k_t = 2/7 k_n; the parser and CellConfig may round the product differently by an ulp.
  EXPECT_CLOSE_REL(c.contact.k_t, 2.0e5 * 2.0 / 7.0, 1e-15);
  EXPECT_EQ(c.contact.gamma_n, 50.0);
  EXPECT_EQ(c.contact.gamma_t, 0.0);
  EXPECT_EQ(c.contact.mu, 0.5);
  EXPECT_EQ(c.contact.mu_wall, 0.5);
  EXPECT_EQ(c.omega, 0.014);
  EXPECT_EQ(c.dt, 1.0e-4);
  EXPECT_EQ(c.split_radius, 10.0);
  EXPECT_EQ(c.outer_radius, 1.3018 * c.split_radius);
  EXPECT_EQ(r.source, "cell.toml");

  // Everything else is CellConfig's default.
  CellConfig expected;
  expected.contact.k_t = c.contact.k_t;
  expect_same_config(c, expected);
}

TEST(CellSpec, CommentsAndEmptySectionsAlsoGiveDefaults) {
  const auto r = parse("# nothing set\n\n[geometry]\n[contact]  # still nothing\n");
  expect_same_config(r.config, parse("").config);
  EXPECT_EQ(r.text, parse("").text);
}

// ---------------------------------------------------------------------------------------------------
// The error type, the key documentation, and files

TEST(CellSpec, SpecErrorIsAnInputError) {
  static_assert(std::is_base_of_v<InputError, SpecError>);
  EXPECT_THROW(parse("[contact]\nk_n = -1\n"), InputError);
  EXPECT_THROW(parse("", {"contact.k_n"}), InputError);
  EXPECT_THROW(parse("[integration]\ndt = 0.01\n"), InputError);
}

TEST(CellSpec, DescribeKeysListsEveryKeyWithUnitAndDefault) {
  const std::string doc = spec::describe_keys();
  EXPECT_TRUE(contains(doc, "contact.k_n [m g / d] default 200000.0"));
  EXPECT_TRUE(contains(doc, "geometry.fill_height ["));
  // every key of the resolved text is documented, one line each, with a unit and a default
  const auto keys = keys_of(parse("").text);
  ASSERT_FALSE(keys.empty());
  std::istringstream in(doc);
  std::string line;
  std::set<std::string> documented;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    ASSERT_NE(sp, std::string::npos) << line;
    documented.insert(line.substr(0, sp));
    EXPECT_EQ(line.compare(sp, 2, " ["), 0) << line;
    const auto close = line.find("] default ");
    ASSERT_NE(close, std::string::npos) << line;
    EXPECT_GT(close, sp + 2) << "empty unit: " << line;
  }
  EXPECT_EQ(documented, keys);
}

TEST(CellSpec, LoadFromFile) {
  const std::string path = ::testing::TempDir() + "test_cell_spec_load.toml";
  {
    std::ofstream out(path);
    out << "[geometry]\nfill_height = \"0.5R_s\"\n\n[contact]\nmu = -1\n";
  }
  try {
    spec::load_cell_spec(path);
    ADD_FAILURE() << "accepted mu = -1";
  } catch (const SpecError& e) {
    EXPECT_TRUE(starts_with(e.what(), path + ":5:6: ")) << e.what();
  }
  {
    std::ofstream out(path);
    out << "[geometry]\nfill_height = \"0.5R_s\"\n";
  }
  const auto r = spec::load_cell_spec(path, {"run.seed=3"});
  EXPECT_EQ(r.config.fill_height, 5.0);
  EXPECT_EQ(r.config.seed, 3u);
  EXPECT_EQ(r.source, path);
  std::remove(path.c_str());

  const std::string missing = ::testing::TempDir() + "no_such_spec.toml";
  EXPECT_THROW(spec::load_cell_spec(missing), SpecError);
}

}  // namespace
}  // namespace dem
