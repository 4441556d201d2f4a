// The geometry and relative motion of one contact, as the contact policies see it. A policy knows nothing
// of neighbour lists or walls: grain-grain and grain-wall contacts both arrive here. T is double for one
// contact, Lanes for a batch of contacts (core/lanes.hpp).
#pragma once

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace dem::contact {

template <class T = double>
struct PairKinematics {
  Vec3T<T> n;        // unit normal pointing from j (or the wall) to i
  T overlap;         // delta = (d_i + d_j)/2 - |r_ij| > 0   (against a wall: R_i - distance)
  T overlap_ratio;   // delta / d, d the pair's mean diameter, or d_i against a wall
  T m_eff;           // m_i m_j / (m_i + m_j), or m_i against a wall
  T v_n;             // (v_i - v_j) . n; negative while the grains approach
  Vec3T<T> v_t;      // tangential relative velocity of the two contact points
};

// What a contact law returns: the force on i (j gets the opposite) and its tangential part,
// which acts at the contact point and so produces the torques.
template <class T = double>
struct ContactForce {
  Vec3T<T> force;
  Vec3T<T> tangential;
};

}  // namespace dem::contact
