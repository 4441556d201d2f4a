// Per-step contact statistics gathered in the force loop, used by the stability guard.
#pragma once

#include <cstdint>

namespace dem {

struct ContactStats {
  double max_overlap_ratio = 0.0;  // max over contacts of delta / d
  std::uint32_t a = 0, b = 0;      // the grains (indices) of that contact; b unused for walls
  int wall = -1;                   // wall slot of that contact, or -1 for a grain pair
  long contacts = 0;               // grain-grain contacts this step

  void reset() { *this = ContactStats{}; }
  void note(double ratio, std::uint32_t i, std::uint32_t j, int wall_slot) {
    if (!(ratio <= max_overlap_ratio)) {  // NaN counts as the worst overlap, so the guard sees it
      max_overlap_ratio = ratio;
      a = i;
      b = j;
      wall = wall_slot;
    }
  }
  void merge(const ContactStats& o) {
    if (!(o.max_overlap_ratio <= max_overlap_ratio)) {
      max_overlap_ratio = o.max_overlap_ratio;
      a = o.a;
      b = o.b;
      wall = o.wall;
    }
    contacts += o.contacts;
  }
};

}  // namespace dem
