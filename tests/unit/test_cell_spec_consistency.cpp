// The cell spec's checks across keys, located at the most recently set of the keys involved (the cell's
// gap, dt against the contact time, averaging against the blocks, ...), and the protocol and contact keys
// that need another: target_error and max_average_time, the viscous tangential law, check_dt.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "scene/cell_config.hpp"
#include "sim/stability_guard.hpp"
#include "spec/cell_spec.hpp"
#include "support/assert_close.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

using test::contains;
using test::error_of;
using test::parse;
using test::starts_with;

// ---------------------------------------------------------------------------------------------------
// Consistency errors: located at the most recently set of the keys involved

TEST(CellSpecConsistency, OuterRadiusMustExceedSplitRadiusPlusABottomGrain) {
  // R_s + bottom grain = 10 + 1 = 11 exactly: not enough
  const std::string m = error_of("[geometry]\nsplit_radius = 10\nouter_radius = 11.0\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:16: geometry.outer_radius")) << m;
  EXPECT_TRUE(contains(m, "must exceed"));
  EXPECT_NO_THROW(parse("[geometry]\nsplit_radius = 10\nouter_radius = 11.5\n"));
  // a bigger bottom grain needs a bigger gap
  EXPECT_TRUE(starts_with(error_of("[geometry]\nouter_radius = 11.5\nbottom_diameter = 1.5\n"),
                          "cell.toml:3:19: geometry.outer_radius"));
  // every key at its default but one: that one is named
  EXPECT_TRUE(starts_with(error_of("[geometry]\nsplit_radius = 50\n\nouter_radius = 40\n"), "cell.toml:4:16: "));
}

TEST(CellSpecConsistency, TimeStepTooLargeForTheStiffnessStatesTheBound) {
  const std::string m = error_of("[integration]\ndt = 0.01\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:6: integration.dt")) << m;
  // The bound: a Hertz contact between two default grains (m_eff = 1/2) at 3 d/tau, resolved by 15 steps.
  const double bound = StabilityGuard::contact_time(contact::ContactParams{}, 3.0, 0.5, 1.0) / 15.0;
  const auto at = m.find("dt <= ");
  ASSERT_NE(at, std::string::npos) << m;
  const double stated = std::strtod(m.c_str() + at + 6, nullptr);
  EXPECT_CLOSE_REL(stated, bound, 1e-5);  // printed with 6 significant digits
  EXPECT_GT(bound, 1e-4);                 // the paper's dt passes ...
  EXPECT_LT(bound, 1e-2);                 // ... the 0.01 above does not

  // Just below the stated bound passes, just above fails.
  std::ostringstream below, above;
  below.precision(17), above.precision(17);
  below << "[integration]\ndt = " << 0.99 * bound << "\n[protocol]\nsample_interval = 0.1\n";
  above << "[integration]\ndt = " << 1.01 * bound << "\n";
  EXPECT_NO_THROW(parse(below.str()));
  EXPECT_TRUE(starts_with(error_of(above.str()), "cell.toml:2:6: integration.dt"));
  // a stiffer contact set after dt is the one pointed at
  EXPECT_TRUE(starts_with(error_of("[integration]\ndt = 5e-4\n[contact]\nk_n = 2e7\n"), "cell.toml:4:7: integration.dt"));
  // A softer contact lasts longer and allows a larger step.
  EXPECT_NO_THROW(parse("[contact]\nk_n = 1e3\n[integration]\ndt = 0.005\n[protocol]\nsample_interval = 0.1\n"));
}

TEST(CellSpecConsistency, AveragingShorterThanTheBlocksIsRejected) {
  // 10 blocks * 0.1 tau = 1 tau > 0.5 tau
  const std::string m = error_of("[protocol]\naverage_time = 0.5\nblocks = 10\nsample_interval = 0.1\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:4:19: protocol.average_time")) << m;
  EXPECT_NO_THROW(parse("[protocol]\naverage_time = 1.0\nblocks = 10\nsample_interval = 0.1\n"));
}

TEST(CellSpecConsistency, OtherChecks) {
  EXPECT_TRUE(starts_with(error_of("[geometry]\nfill_height = 0.4\n"), "cell.toml:2:15: geometry.fill_height"));
  EXPECT_TRUE(starts_with(error_of("[protocol]\nsample_interval = 5e-5\n"), "cell.toml:2:19: protocol.sample_interval"));
  EXPECT_TRUE(starts_with(error_of("[measurement]\nbin_dr = 20.0\n"), "cell.toml:2:10: measurement.bin_dr"));
}

// ---------------------------------------------------------------------------------------------------
// Keys that need another

TEST(CellSpec, TargetErrorIsParsedValidatedAndInTheRunIdOnlyWhenSet) {
  const auto r = parse("[protocol]\ntarget_error = \"R_c=0.005\"\nmax_average_time = 500.0\n");
  EXPECT_EQ(r.config.target_observable, "R_c_over_Rs");
  EXPECT_EQ(r.config.target_error, 0.005);
  EXPECT_EQ(r.config.max_average_time, 500.0);
  EXPECT_NE(r.run_id, parse("").run_id);
  EXPECT_EQ(r.pack_id, parse("").pack_id);  // the pack does not depend on how long a run averages
  EXPECT_EQ(parse("[protocol]\ntarget_error = \"\"\n").run_id, parse("").run_id);
  // One target, one id, however it is written.
  EXPECT_EQ(parse("[protocol]\ntarget_error = \"R_c_over_Rs=5e-3\"\nmax_average_time = 500.0\n").run_id, r.run_id);
  for (const char* bad : {"R_c", "Rc=0.1", "R_c=-1", "R_c=0.1x"}) {
    const std::string e = test::error_of(std::string("[protocol]\ntarget_error = \"") + bad + "\"\n");
    EXPECT_TRUE(test::starts_with(e, "cell.toml:2:16: ")) << e;
    EXPECT_TRUE(test::contains(e, "protocol.target_error: expected")) << e;
  }
  EXPECT_TRUE(test::contains(test::error_of("[protocol]\nmax_average_time = 100.0\n"), "needs protocol.target_error"));
  EXPECT_TRUE(test::contains(test::error_of("[protocol]\naverage_time = 50.0\ntarget_error = \"W=0.1\"\nmax_average_time = 10.0\n"),
                             "below protocol.average_time"));
}

TEST(CellSpec, TheViscousTangentialLawNeedsDampingAndCheckDtOnlyLiftsTheContactTimeCheck) {
  const std::string viscous = test::error_of("[contact]\ntangential = \"viscous\"\n");
  EXPECT_TRUE(test::starts_with(viscous, "cell.toml:2:14: "));
  EXPECT_TRUE(test::contains(viscous, "needs contact.gamma_t > 0"));
  const std::string big = "[integration]\ndt = 2e-3\n";
  const std::string refused = test::error_of(big);
  EXPECT_TRUE(test::starts_with(refused, "cell.toml:2:6: "));
  EXPECT_TRUE(test::contains(refused, "too large"));
  const auto lifted = parse(big + "check_dt = false\n");
  EXPECT_EQ(lifted.config.dt, 2e-3);
  // At a dt the check passes, lifting it changes nothing, not even the id.
  EXPECT_EQ(parse("", {"integration.check_dt=false"}).run_id, parse("").run_id);
}

TEST(CellSpec, SinglePrecisionIsRefusedWithAnEnergyBudgetAndReachesTheConfig) {
  const std::string both = test::error_of("[contact]\nprecision = \"single\"\n[output]\nenergy_budget = true\n");
  EXPECT_TRUE(test::starts_with(both, "cell.toml:4:17: ")) << both;  // located at the later key
  EXPECT_TRUE(test::contains(both, "cannot keep the budget of contact.precision = \"single\"")) << both;
  EXPECT_EQ(parse("[contact]\nprecision = \"single\"\n").config.contact.precision, "single");
  EXPECT_TRUE(test::contains(test::error_of("[contact]\nprecision = \"half\"\n"), "must be one of \"double\", \"single\""));
}

}  // namespace
}  // namespace dem
