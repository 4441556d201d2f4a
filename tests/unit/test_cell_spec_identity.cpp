// What identifies a cell spec: its resolved text (every key, no relative lengths) re-parses to the same
// configuration bit for bit, and its run id keeps for a change of spelling or output cadence and changes
// for every key that changes the results.
#include <gtest/gtest.h>

#include <string>

#include "spec/cell_spec.hpp"
#include "support/cell_spec_checks.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

using test::contains;
using test::expect_same_config;
using test::keys_of;
using test::parse;

// ---------------------------------------------------------------------------------------------------
// The resolved text

const char* const kEveryKey = R"([geometry]
split_radius = 12.5
outer_radius = "1.4R_s"
fill_height = "0.35R_s"
bottom_diameter = 1.1
floor = false

[grains]
diameter = 0.9
polydispersity = 0.15

[contact]
normal_law = "hooke"
k_n = 123456.789
gamma_n = 33.3
gamma_t = 1.5
mu = 0.31
mu_wall = 0.77
precision = "single"

[drive]
omega = -0.0137
gravity = 0.98

[integration]
dt = 3.3e-5
skin = 0.25
sort_every_rebuilds = 7

[guard]
max_overlap = 0.04
max_speed = 15.5
escape_margin = 2.0

[protocol]
settle_ke_threshold = 2.5e-6
settle_max_time = 150.0
settle_check_interval = 0.25
transient_time = 12.5
average_time = 40.0
sample_interval = 0.2
blocks = 8

[measurement]
bin_dr = 0.4
bin_dh = 0.6
surface_depth = 1.5
axis_radius = 1.2

[output]
snapshot_interval = 5.0

[run]
seed = 9223372036854775807
)";

TEST(CellSpecResolved, DefaultsReparseToTheSameConfig) {
  const auto a = parse("");
  const auto b = parse(a.text);
  expect_same_config(b.config, a.config);
  EXPECT_EQ(b.text, a.text);
}

TEST(CellSpecResolved, EveryKeySetReparsesToTheSameConfig) {
  const auto a = parse(kEveryKey, {"contact.gamma_t=0.25", "geometry.fill_height=0.3R_s"});
  // spot checks that the spec was read as written
  EXPECT_EQ(a.config.outer_radius, 1.4 * 12.5);
  EXPECT_EQ(a.config.fill_height, 0.3 * 12.5);
  EXPECT_EQ(a.config.contact.gamma_t, 0.25);
  EXPECT_EQ(a.config.contact.k_t, 2.0 / 7.0 * 123456.789);
  EXPECT_EQ(a.config.seed, 9223372036854775807ull);
  EXPECT_EQ(a.config.guard.max_overlap_ratio, 0.04);

  const auto b = parse(a.text);
  expect_same_config(b.config, a.config);
  EXPECT_EQ(b.text, a.text);
}

TEST(CellSpecResolved, TextHoldsEveryKeyAndNoRelativeLengths) {
  const auto r = parse("[geometry]\nfill_height = \"0.4R_s\"\n");
  EXPECT_FALSE(contains(r.text, "R_s"));
  EXPECT_TRUE(contains(r.text, "fill_height = 4.0\n"));
  EXPECT_EQ(keys_of(r.text).size(), 50u);  // every key of the table
}

// ---------------------------------------------------------------------------------------------------
// The run id

TEST(CellSpecRunId, SamePhysicsSameIdWhateverTheSpelling) {
  const auto a = parse("[geometry]\nsplit_radius = 10.0\nfill_height = \"0.4R_s\"\n");
  const auto b = parse("# a comment\n[geometry]\nfill_height = 4.0   # the same H\nsplit_radius = 10\n");
  EXPECT_EQ(a.run_id.size(), 16u);
  EXPECT_EQ(a.run_id.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.run_id, parse("", {"geometry.fill_height=0.4R_s"}).run_id);
}

TEST(CellSpecRunId, OutputAndCheckpointCadenceDoNotChangeTheId) {
  const auto base = parse("");
  EXPECT_EQ(base.run_id, parse("", {"output.snapshot_interval=5"}).run_id);
  EXPECT_EQ(base.run_id, parse("", {"protocol.checkpoint_interval=0"}).run_id);
}

TEST(CellSpecRunId, EveryResultKeyChangesTheId) {
  const auto base = parse("").run_id;
  for (const char* o : {"contact.k_n=1e5", "geometry.fill_height=5.0", "run.seed=2", "drive.omega=0.02",
                        "integration.dt=5e-5", "measurement.bin_dr=1.0", "protocol.average_time=60",
                        "contact.normal_law=hooke", "geometry.floor=false", "integration.skin=0.3",
                        "geometry.bottom=random"}) {
    SCOPED_TRACE(o);
    EXPECT_NE(parse("", {o}).run_id, base);
  }
  // contact.tangential at its default stays out of the ids (runs recorded before the key keep theirs);
  // the other law changes both ids.
  const auto viscous = parse("", {"contact.tangential=viscous", "contact.gamma_t=25"});
  const auto spring = parse("", {"contact.gamma_t=25"});
  EXPECT_NE(viscous.run_id, spring.run_id);
  EXPECT_NE(viscous.pack_id, spring.pack_id);
  EXPECT_EQ(parse("", {"contact.tangential=spring"}).run_id, base);
  // contact.precision likewise: "double" is the old arithmetic, "single" changes both ids.
  EXPECT_EQ(parse("", {"contact.precision=double"}).run_id, base);
  EXPECT_NE(parse("", {"contact.precision=single"}).run_id, base);
  EXPECT_NE(parse("", {"contact.precision=single"}).pack_id, parse("").pack_id);
}

}  // namespace
}  // namespace dem
