// [initial] and [sweep] in cell specs: what the shared pack's identity ignores and what it hashes, a start
// file identified by its content, relative paths, LAMMPS type maps, sweep heights — each error located.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "spec/cell_spec.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

using test::contains;
using test::error_of;
using test::parse;
using test::starts_with;

// ---------------------------------------------------------------------------------------------------
// 9. Where the grains come from ([initial]), the pack's identity, the sweep

TEST(CellSpecInitial, PackIdIgnoresWhereThePackIsCutAndWhatIsDoneWithIt) {
  const auto base = parse("[initial]\nsource = \"pack\"\n");
  // Keys that act after the pack is made: cut height, drive, driven protocol, measurement, output.
  for (const std::string o : {"geometry.fill_height=0.7R_s", "drive.omega=0.02", "protocol.average_time=80",
                              "protocol.transient_time=5", "measurement.bin_dr=0.25", "output.snapshot_interval=2"}) {
    const auto r = parse("[initial]\nsource = \"pack\"\n", {o});
    EXPECT_EQ(r.pack_id, base.pack_id) << o;
    if (o.rfind("output.", 0) != 0) {
      EXPECT_NE(r.run_id, base.run_id) << o;
    }
  }
  // Keys that shape the pack: its height, the cell, the law, settling, the seed.
  for (const std::string o : {"initial.pack_height=1.5R_s", "geometry.split_radius=12", "contact.k_n=1e5",
                              "contact.mu=0.3", "integration.dt=2e-4", "protocol.settle_ke_threshold=5e-5", "run.seed=2"}) {
    const auto r = parse("[initial]\nsource = \"pack\"\n", {o});
    EXPECT_NE(r.pack_id, base.pack_id) << o;
    EXPECT_NE(r.run_id, base.run_id) << o;
  }
}

TEST(CellSpecInitial, TheStartIsPartOfTheRunId) {
  const auto settle = parse("");
  const auto pack = parse("[initial]\nsource = \"pack\"\n");
  EXPECT_NE(settle.run_id, pack.run_id);  // the same cell settled at H or cut from a taller pack
  // Settled runs keep the id they had before [initial] existed: an explicit default changes nothing.
  EXPECT_EQ(settle.run_id, parse("[initial]\nsource = \"settle\"\npack_height = 30.0\n").run_id);
  EXPECT_EQ(pack.config.fill_height, 4.0);
  EXPECT_EQ(pack.initial.pack_height, 12.0);  // default 1.2 R_s
  EXPECT_EQ(parse("[geometry]\nsplit_radius = 20\n[initial]\nsource = \"pack\"\n").initial.pack_height, 24.0);
}

TEST(CellSpecInitial, AFileStartIsIdentifiedByItsContentNotItsName) {
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + name) << text;
    return dir + name;
  };
  const std::string a = write("state_a.h5", "the same bytes"), b = write("state_b.h5", "the same bytes");
  const std::string c = write("state_c.h5", "other bytes");
  auto id = [&](const std::string& file) {
    return parse("[initial]\nsource = \"state\"\nfile = \"" + file + "\"\n").run_id;
  };
  EXPECT_EQ(id(a), id(b));
  EXPECT_NE(id(a), id(c));
  EXPECT_NE(id(a), parse("").run_id);
  // Files are hashed in 1 MiB pieces: a byte past the first piece, or in the last short one, still counts.
  const std::string big(3u << 20, 'x');
  std::string late = big, last = big + "tail", last_other = big + "tall";
  late[(1u << 20) + 17] = 'y';
  EXPECT_NE(id(write("big.h5", big)), id(write("late.h5", late)));
  EXPECT_NE(id(write("last.h5", last)), id(write("last_other.h5", last_other)));
  EXPECT_EQ(id(write("big_again.h5", big)), id(write("big.h5", big)));
  const std::string m = error_of("[initial]\nsource = \"state\"\nfile = \"/no/such/file.h5\"\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:8: initial.file: cannot read")) << m;
  EXPECT_TRUE(starts_with(error_of("[initial]\nsource = \"state\"\n"), "cell.toml:2:10: initial.source = \"state\" needs initial.file"));
}

TEST(CellSpecInitial, RelativeFilesResolveAgainstTheSpecThatNamesThem) {
  const auto r = spec::parse_cell_spec("[initial]\nfile = \"packs/p.data\"\n", "experiments/mine/cell.toml");
  EXPECT_EQ(r.initial.file, "experiments/mine/packs/p.data");
  const auto o = spec::parse_cell_spec("", "experiments/mine/cell.toml", {"initial.file=packs/p.data"});
  EXPECT_EQ(o.initial.file, "packs/p.data");  // --set: relative to the working directory
  EXPECT_EQ(spec::parse_cell_spec("[initial]\nfile = \"/abs/p.data\"\n", "a/cell.toml").initial.file, "/abs/p.data");
}

TEST(CellSpecInitial, LammpsTypeMapsAreCheckedAndLocated) {
  const std::string ok = "[initial]\nsource = \"lammps\"\nfile = \"" + std::string(::testing::TempDir()) + "x.data\"\n";
  std::ofstream(::testing::TempDir() + "x.data") << "LAMMPS\n";
  const auto r = parse(ok + "types = { 1 = \"mobile\", 2 = \"frozen\", 7 = \"frozen_static\" }\n");
  EXPECT_EQ(r.initial.lammps_types, (std::map<int, std::string>{{1, "mobile"}, {2, "frozen"}, {7, "frozen_static"}}));
  EXPECT_NE(r.run_id, parse(ok + "types = { 1 = \"mobile\", 2 = \"frozen_rotating\", 7 = \"frozen_static\" }\n").run_id);
  EXPECT_TRUE(starts_with(error_of(ok + "types = { 1 = \"sand\" }\n"), "cell.toml:4:15: initial.types.1: must be one of"));
  EXPECT_TRUE(starts_with(error_of(ok + "types = { one = \"mobile\" }\n"), "cell.toml:4:11: initial.types: atom types are positive integers"));
  EXPECT_TRUE(starts_with(error_of(ok + "types = { 0 = \"mobile\" }\n"), "cell.toml:4:11: "));
  EXPECT_TRUE(starts_with(error_of(ok + "types = \"mobile\"\n"), "cell.toml:4:9: initial.types: expected a table"));
  EXPECT_TRUE(contains(error_of(ok), "needs initial.types"));
}

TEST(CellSpecSweep, HeightsResolveAgainstRsAndMustFitInThePack) {
  const auto r = parse("[geometry]\nsplit_radius = 20\n[sweep]\nfill_heights = [\"0.1R_s\", 5.0, \"1.1R_s\"]\n");
  EXPECT_EQ(r.sweep_heights, (std::vector<double>{0.1 * 20, 5.0, 1.1 * 20}));
  EXPECT_EQ(r.run_id, parse("[geometry]\nsplit_radius = 20\n").run_id);  // a sweep is not a run's physics
  EXPECT_TRUE(starts_with(error_of("[sweep]\nfill_heights = [\"0.1R_s\", -2.0]\n"), "cell.toml:2:27: sweep.fill_heights: every height must be > 0"));
  EXPECT_TRUE(starts_with(error_of("[sweep]\nfill_heights = [\"0.1Rs\"]\n"), "cell.toml:2:17: "));
  EXPECT_TRUE(starts_with(error_of("[sweep]\nfill_heights = 0.4\n"), "cell.toml:2:16: sweep.fill_heights: expected a list"));
  // with a pack every H must fit under its height: the sweep's and the run's own
  const std::string m = error_of("[initial]\nsource = \"pack\"\npack_height = \"1.0R_s\"\n[sweep]\nfill_heights = [\"1.1R_s\"]\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:5:16: sweep.fill_heights")) << m;
  EXPECT_TRUE(starts_with(error_of("[initial]\nsource = \"pack\"\n", {"geometry.fill_height=1.3R_s"}),
                          "--set 'geometry.fill_height=1.3R_s':1:22: geometry.fill_height"));
}

}  // namespace
}  // namespace dem
