// The geometry and relative motion of one contact, as the contact policies see it. A policy knows nothing
// of neighbour lists or walls: grain-grain and grain-wall contacts both arrive here.
#pragma once

#include "core/vec3.hpp"

namespace dem::contact {

struct PairKinematics {
  Vec3 n;            // unit normal pointing from j (or the wall) to i
  double overlap;    // delta = (d_i + d_j)/2 - |r_ij| > 0   (against a wall: R_i - distance)
  double diameter;   // d in sqrt(delta/d): the pair's mean diameter, or d_i against a wall
  double m_eff;      // m_i m_j / (m_i + m_j), or m_i against a wall
  double v_n;        // (v_i - v_j) . n; negative while the grains approach
  Vec3 v_t;          // tangential relative velocity of the two contact points
};

// What a contact law returns: the force on i (j gets the opposite) and its tangential part,
// which acts at the contact point and so produces the torques.
struct ContactForce {
  Vec3 force;
  Vec3 tangential;
};

}  // namespace dem::contact
