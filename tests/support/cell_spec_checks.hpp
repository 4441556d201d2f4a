// Helpers shared by the cell spec tests (tests/unit/test_cell_spec*.cpp): every field of two
// configurations compared exactly, and the keys of a resolved spec text.
#pragma once

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "scene/cell_config.hpp"

namespace dem::test {

// Every field of CellConfig, compared exactly (a resolved spec must re-parse bit for bit).
inline void expect_same_config(const scene::CellConfig& a, const scene::CellConfig& b) {
  EXPECT_EQ(a.split_radius, b.split_radius);
  EXPECT_EQ(a.outer_radius, b.outer_radius);
  EXPECT_EQ(a.fill_height, b.fill_height);
  EXPECT_EQ(a.bottom_diameter, b.bottom_diameter);
  EXPECT_EQ(a.bottom, b.bottom);
  EXPECT_EQ(a.floor, b.floor);
  EXPECT_EQ(a.diameter, b.diameter);
  EXPECT_EQ(a.polydispersity, b.polydispersity);
  EXPECT_EQ(a.contact.normal_law, b.contact.normal_law);
  EXPECT_EQ(a.contact.k_n, b.contact.k_n);
  EXPECT_EQ(a.contact.k_t, b.contact.k_t);
  EXPECT_EQ(a.contact.gamma_n, b.contact.gamma_n);
  EXPECT_EQ(a.contact.gamma_t, b.contact.gamma_t);
  EXPECT_EQ(a.contact.mu, b.contact.mu);
  EXPECT_EQ(a.contact.mu_wall, b.contact.mu_wall);
  EXPECT_EQ(a.contact.tangential, b.contact.tangential);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.skin, b.skin);
  EXPECT_EQ(a.sort_every_rebuilds, b.sort_every_rebuilds);
  EXPECT_EQ(a.guard.max_overlap_ratio, b.guard.max_overlap_ratio);
  EXPECT_EQ(a.guard.max_speed, b.guard.max_speed);
  EXPECT_EQ(a.guard.escape_margin, b.guard.escape_margin);
  EXPECT_EQ(a.settle_ke_threshold, b.settle_ke_threshold);
  EXPECT_EQ(a.settle_max_time, b.settle_max_time);
  EXPECT_EQ(a.settle_check_interval, b.settle_check_interval);
  EXPECT_EQ(a.transient_time, b.transient_time);
  EXPECT_EQ(a.average_time, b.average_time);
  EXPECT_EQ(a.sample_interval, b.sample_interval);
  EXPECT_EQ(a.blocks, b.blocks);
  EXPECT_EQ(a.target_observable, b.target_observable);
  EXPECT_EQ(a.target_error, b.target_error);
  EXPECT_EQ(a.max_average_time, b.max_average_time);
  EXPECT_EQ(a.bin_dr, b.bin_dr);
  EXPECT_EQ(a.bin_dh, b.bin_dh);
  EXPECT_EQ(a.surface_depth, b.surface_depth);
  EXPECT_EQ(a.axis_radius, b.axis_radius);
  EXPECT_EQ(a.snapshot_interval, b.snapshot_interval);
  EXPECT_EQ(a.seed, b.seed);
}

// "section.key" of every "key = value" line of a resolved text.
inline std::set<std::string> keys_of(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    out.insert(section + "." + line.substr(0, line.find(" = ")));
  }
  return out;
}

}  // namespace dem::test
