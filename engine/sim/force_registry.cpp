// The registry of contact-law compositions: one row per (normal, damping, tangential) the engine offers.
// Adding a model means adding its policy header and rows here.
#include <array>
#include <functional>
#include <string>

#include "core/error.hpp"
#include "sim/force_field.hpp"
#include "sim/force_field_impl.hpp"

namespace dem {

namespace {

using namespace contact;

template <class Normal, class Damping, class Tangential>
std::unique_ptr<ForceField> make(const ContactParams& c, const walls::WallSet& w, const Vec3& g) {
  using Law = ContactLaw<Normal, Damping, Tangential>;
  Law pair{Normal{c.k_n}, Damping{}, Tangential{}};
  if constexpr (Damping::active) pair.damping.gamma_n = c.gamma_n;
  if constexpr (Tangential::active) pair.tangential = Tangential{c.k_t, c.gamma_t, c.mu};
  Law wall = pair;
  if constexpr (Tangential::active) wall.tangential.mu = c.mu_wall;
  return std::make_unique<ForceFieldImpl<Law>>(pair, wall, w, g, c.single_precision());
}

struct Row {
  const char* normal;
  bool damped;
  const char* tangential;
  std::unique_ptr<ForceField> (*factory)(const ContactParams&, const walls::WallSet&, const Vec3&);
};

template <class Normal>
constexpr std::array<Row, 8> rows_for() {
  return {{
      {Normal::name, false, NoTangential::name, &make<Normal, NoNormalDamping, NoTangential>},
      {Normal::name, true, NoTangential::name, &make<Normal, ViscousNormalDamping, NoTangential>},
      {Normal::name, false, CoulombSpring<false>::name, &make<Normal, NoNormalDamping, CoulombSpring<false>>},
      {Normal::name, true, CoulombSpring<false>::name, &make<Normal, ViscousNormalDamping, CoulombSpring<false>>},
      {Normal::name, false, CoulombSpring<true>::name, &make<Normal, NoNormalDamping, CoulombSpring<true>>},
      {Normal::name, true, CoulombSpring<true>::name, &make<Normal, ViscousNormalDamping, CoulombSpring<true>>},
      {Normal::name, false, ViscousFriction::name, &make<Normal, NoNormalDamping, ViscousFriction>},
      {Normal::name, true, ViscousFriction::name, &make<Normal, ViscousNormalDamping, ViscousFriction>},
  }};
}

const auto kHertzRows = rows_for<HertzNormal>();
const auto kHookeRows = rows_for<HookeNormal>();

}  // namespace

int contact_batch_lanes() { return kLanes; }

std::unique_ptr<ForceField> make_force_field(const ContactParams& c, const walls::WallSet& w, const Vec3& g) {
  const bool damped = c.gamma_n > 0.0;
  const char* tangential = !c.friction()          ? NoTangential::name
                           : c.viscous()          ? ViscousFriction::name
                           : c.gamma_t > 0.0      ? CoulombSpring<true>::name
                                                  : CoulombSpring<false>::name;
  if (c.precision != "double" && c.precision != "single")
    throw InputError("unknown contact precision '" + c.precision + "' (expected 'double' or 'single')");
  for (const auto* rows : {&kHertzRows, &kHookeRows})
    for (const Row& row : *rows)
      if (c.normal_law == row.normal && row.damped == damped && std::string(tangential) == row.tangential)
        return row.factory(c, w, g);
  throw InputError("unknown normal law '" + c.normal_law + "' (expected 'hertz' or 'hooke')");
}

}  // namespace dem
