// The batched contact kernel (sim/pair_kernel.hpp) against the same law evaluated one contact at a
// time. The lanes compute with the same IEEE operations and forces are summed in list order, so the
// claim is bitwise equality, not a tolerance: any difference means a lane took another path. Each
// comparison runs on the monodisperse pack (the lanes' uniform-grain path, UniformGrains) and on the
// same pack with radii and masses varied by up to 2% (the lanes' general path).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "contact/contact_law.hpp"
#include "core/error.hpp"
#include "core/single_lanes.hpp"
#include "scene/cell_run.hpp"
#include "sim/pair_kernel.hpp"

namespace dem {
namespace {

using namespace contact;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

// A settled pack of the split-bottom cell, driven for a while so that contacts stick, slip and
// carry histories of every age (R_s = 6 d, H = 4 d: ~900 grain-grain contacts).
const Simulation& driven_pack() {
  static const Simulation sim = [] {
    scene::CellConfig c;
    c.split_radius = 6.0;
    c.outer_radius = 1.3018 * 6.0;
    c.fill_height = 4.0;
    c.dt = 2e-4;
    Simulation s = scene::build_cell(c);
    s.start_drive(0.1);  // 7x the paper's, so that more contacts slip
    s.run(3000);
    return s;
  }();
  return sim;
}

// The pack's grains with radii 0.5 (1 + 0.02 u), u in [-1, 1] per grain, the masses of the mobile ones
// following as R^3: within the list's skin, so the list still holds every pair that can touch.
ParticleStore varied_sizes(ParticleStore p) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double f = 1.0 + 0.02 * u(rng);
    p.radius[i] *= f;
    if (p.inv_mass[i] > 0.0) {
      p.mass[i] *= f * f * f;
      p.inv_mass[i] = 1.0 / p.mass[i];
      p.inv_inertia[i] /= f * f * f * f * f;
    }
  }
  return p;
}

// Two copies of a store with the driven pack's list and histories, forces and torques zeroed: one for
// each of the two evaluations a test compares.
struct TwoCopies {
  ParticleStore p1, p2;
  NeighborList nl1, nl2;
};
TwoCopies two_copies(const Simulation& sim, const ParticleStore& p) {
  TwoCopies c{p, p, NeighborList(sim.params().skin, true), NeighborList(sim.params().skin, true)};
  c.nl1.restore(sim.neighbors().state());
  c.nl2.restore(sim.neighbors().state());
  for (auto* q : {&c.p1, &c.p2})
    for (std::size_t i = 0; i < q->size(); ++i) q->f[i] = q->t[i] = Vec3{};
  return c;
}

TEST(PairKernel, UniformGrainsAreFoundAndRefused) {
  const ParticleStore p = driven_pack().particles();
  const auto u = uniform_grains(p);
  ASSERT_TRUE(u.has_value()) << "the cell's grains are monodisperse";
  EXPECT_EQ(u->radius, 0.5);
  EXPECT_TRUE(u->unit_diameter);
  EXPECT_EQ(u->m_eff_mobile, 1.0 / (2.0 * u->inv_mass));
  EXPECT_EQ(u->m_eff_frozen, 1.0 / u->inv_mass);
  EXPECT_TRUE(u->frozen_by_index) << "a serial store: frozen exactly below n_frozen";
  EXPECT_EQ(u->n_frozen, p.n_frozen);
  ParticleStore ghosted = p;  // the last grain a ghost: frozen or not, its index does not say
  ghosted.n_ghost = 1;
  ASSERT_TRUE(uniform_grains(ghosted).has_value());
  EXPECT_FALSE(uniform_grains(ghosted)->frozen_by_index);
  EXPECT_FALSE(uniform_grains(varied_sizes(p)).has_value());
  ParticleStore one_radius = p;  // a frozen grain of another size
  one_radius.radius[0] = 0.6;
  EXPECT_FALSE(uniform_grains(one_radius).has_value());
  ParticleStore one_mass = p;  // a mobile grain of another mass
  one_mass.mass.back() *= 1.5;
  one_mass.inv_mass.back() = 1.0 / one_mass.mass.back();
  EXPECT_FALSE(uniform_grains(one_mass).has_value());
  ParticleStore larger = p;  // all larger: uniform, but the diameter is not 1
  for (auto& r : larger.radius) r = 0.7;
  ASSERT_TRUE(uniform_grains(larger).has_value());
  EXPECT_FALSE(uniform_grains(larger)->unit_diameter);
  EXPECT_FALSE(uniform_grains(ParticleStore{}).has_value());
}

template <class Law>
void expect_lanes_match_one_by_one(const Law& law, bool varied) {
  const Simulation& sim = driven_pack();
  ParticleStore p1 = varied ? varied_sizes(sim.particles()) : sim.particles(), p2 = p1;
  NeighborList nl1(sim.params().skin, Law::has_history), nl2(sim.params().skin, Law::has_history);
  auto state = sim.neighbors().state();
  if (!Law::has_history) state.shear.clear();
  nl1.restore(state);
  nl2.restore(state);
  ContactScratch s1, s2;
  ContactStats c1, c2;
  // Several steps, so that histories written by the kernel are read back by it.
  for (int step = 0; step < 5; ++step) {
    for (auto* p : {&p1, &p2})
      for (std::size_t i = 0; i < p->size(); ++i) p->f[i] = p->t[i] = Vec3{};
    c1.reset();
    c2.reset();
    pair_forces<double>(law, p1, nl1, 1e-4, c1, s1);
    pair_forces<Lanes>(law, p2, nl2, 1e-4, c2, s2);
    ASSERT_EQ(s2.uniform.has_value(), !varied);
    ASSERT_GT(c1.contacts, 500);
    ASSERT_EQ(c1.contacts, c2.contacts);
    EXPECT_TRUE(same_bits(c1.max_overlap_ratio, c2.max_overlap_ratio));
    EXPECT_EQ(c1.a, c2.a);
    EXPECT_EQ(c1.b, c2.b);
    // The largest overlap from the positions, pair by pair in list order (the first of equal ones).
    ContactStats largest;
    for (std::size_t k = 0; k < nl1.size(); ++k) {
      const std::uint32_t a = nl1.first()[k], b = nl1.second()[k];
      const double reach = p1.radius[a] + p1.radius[b], r2 = norm2(p1.x[a] - p1.x[b]);
      if (r2 < reach * reach) largest.note((reach - std::sqrt(r2)) / reach, a, b, -1);
    }
    ASSERT_GT(largest.max_overlap_ratio, 0.0);
    EXPECT_TRUE(same_bits(c2.max_overlap_ratio, largest.max_overlap_ratio)) << c2.max_overlap_ratio << " vs " << largest.max_overlap_ratio;
    EXPECT_EQ(c2.a, largest.a);
    EXPECT_EQ(c2.b, largest.b);
    for (std::size_t i = 0; i < p1.size(); ++i) {
      ASSERT_TRUE(same_bits(p1.f[i], p2.f[i])) << "force on grain " << i << " at step " << step;
      ASSERT_TRUE(same_bits(p1.t[i], p2.t[i])) << "torque on grain " << i << " at step " << step;
    }
    for (std::size_t k = 0; k < nl1.shear().size(); ++k)
      ASSERT_TRUE(same_bits(nl1.shear()[k], nl2.shear()[k])) << "history of pair " << k;
  }
}

const ContactParams kParams;

TEST(PairKernel, LanesEqualOneByOneForThePapersLaw) {
  for (const bool varied : {false, true})
    expect_lanes_match_one_by_one(ContactLaw<HertzNormal, ViscousNormalDamping, CoulombSpring<false>>{
        {kParams.k_n}, {kParams.gamma_n}, {kParams.k_t, 0.0, kParams.mu}}, varied);
}

TEST(PairKernel, LanesEqualOneByOneForEveryOtherComposition) {
  for (const bool varied : {false, true}) {
    expect_lanes_match_one_by_one(ContactLaw<HertzNormal, ViscousNormalDamping, CoulombSpring<true>>{
        {kParams.k_n}, {kParams.gamma_n}, {kParams.k_t, 20.0, kParams.mu}}, varied);
    expect_lanes_match_one_by_one(ContactLaw<HookeNormal, ViscousNormalDamping, CoulombSpring<false>>{
        {kParams.k_n}, {kParams.gamma_n}, {kParams.k_t, 0.0, kParams.mu}}, varied);
    expect_lanes_match_one_by_one(ContactLaw<HertzNormal, NoNormalDamping, NoTangential>{{kParams.k_n}, {}, {}}, varied);
    expect_lanes_match_one_by_one(ContactLaw<HookeNormal, ViscousNormalDamping, NoTangential>{
        {kParams.k_n}, {kParams.gamma_n}, {}}, varied);
  }
}

// The tangential law alone: lanes holding a zero history, a sticking and a slipping contact, and a
// history parallel to the normal, each equal to the law applied to that contact alone.
TEST(PairKernel, TangentialLawLanesEqualSingleContacts) {
  std::printf("[lanes] %d contacts per batch in this build\n", kLanes);
  const CoulombSpring<true> law{kParams.k_t, 3.0, 0.5};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    PairKinematics<double> one[kLanes];
    Vec3 shear_one[kLanes];
    double scale[kLanes], fn[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      Vec3 n{u(rng), u(rng), u(rng)};
      n *= 1.0 / norm(n);
      one[j] = {n, 1e-3, 1e-3, 0.5, u(rng), {u(rng), u(rng), u(rng)}};
      scale[j] = std::sqrt(1e-3);
      fn[j] = 1e2 * std::fabs(u(rng));
      const int kind = (trial + j) % 4;
      shear_one[j] = kind == 0 ? Vec3{} : kind == 1 ? 1e-6 * Vec3{u(rng), u(rng), u(rng)}
                     : kind == 2 ? 1e-1 * Vec3{u(rng), u(rng), u(rng)} : 1e-4 * n;
    }
    PairKinematics<Lanes> lanes;
    Vec3T<Lanes> shear_lanes;
    Lanes scale_l, fn_l;
    for (int j = 0; j < kLanes; ++j) {
      lanes::set(lanes.n, j, one[j].n);
      lanes::set(lanes.overlap, j, one[j].overlap);
      lanes::set(lanes.overlap_ratio, j, one[j].overlap_ratio);
      lanes::set(lanes.m_eff, j, one[j].m_eff);
      lanes::set(lanes.v_n, j, one[j].v_n);
      lanes::set(lanes.v_t, j, one[j].v_t);
      lanes::set(shear_lanes, j, shear_one[j]);
      lanes::set(scale_l, j, scale[j]);
      lanes::set(fn_l, j, fn[j]);
    }
    const Vec3T<Lanes> ft_lanes = law.evaluate(lanes, scale_l, fn_l, shear_lanes, 1e-4);
    for (int j = 0; j < kLanes; ++j) {
      const Vec3 ft = law.evaluate(one[j], scale[j], fn[j], shear_one[j], 1e-4);
      ASSERT_TRUE(same_bits(ft, lanes::get(ft_lanes, j))) << "trial " << trial << " lane " << j;
      ASSERT_TRUE(same_bits(shear_one[j], lanes::get(shear_lanes, j))) << "trial " << trial << " lane " << j;
    }
  }
}

// The whole force field, walls included: without an energy tally it evaluates grain-grain and
// grain-wall contacts in lanes, with one it evaluates them one at a time. Several steps of the driven
// pack for each friction setting (some 60 of its grains touch the cylinder wall at each step),
// compared bit for bit: forces, torques, wall histories and the stats; monodisperse and varied.
TEST(PairKernel, WallContactsInLanesEqualOneByOne) {
  const Simulation& sim = driven_pack();
  for (const bool varied : {false, true}) {
    for (const double gamma_t : {0.0, 20.0}) {
      ContactParams c = kParams;
      c.gamma_t = gamma_t;
      c.mu_wall = 0.3;  // another coefficient than the grains'
      const auto field = make_force_field(c, sim.params().walls, sim.params().gravity);
      auto [p1, p2, nl1, nl2] = two_copies(sim, varied ? varied_sizes(sim.particles()) : sim.particles());
      ContactStats c1, c2;
      contact::ContactEnergy tally;
      long wall_contacts = 0;
      for (int step = 0; step < 5; ++step) {
        c1.reset();
        c2.reset();
        field->compute(p1, nl1, 1e-4, c1, &tally);  // one contact at a time
        field->compute(p2, nl2, 1e-4, c2, nullptr);  // in lanes
        EXPECT_TRUE(same_bits(c1.max_overlap_ratio, c2.max_overlap_ratio));
        EXPECT_EQ(c1.a, c2.a);
        EXPECT_EQ(c1.wall, c2.wall);
        for (std::size_t i = 0; i < p1.size(); ++i) {
          ASSERT_TRUE(same_bits(p1.f[i], p2.f[i])) << "force on grain " << i << " at step " << step;
          ASSERT_TRUE(same_bits(p1.t[i], p2.t[i])) << "torque on grain " << i << " at step " << step;
        }
        for (std::size_t slot = 0; slot < p1.wall_shear.size(); ++slot)
          for (std::size_t i = 0; i < p1.size(); ++i) {
            ASSERT_TRUE(same_bits(p1.wall_shear[slot][i], p2.wall_shear[slot][i])) << "wall " << slot << ", grain " << i;
            wall_contacts += norm2(p1.wall_shear[slot][i]) > 0.0;
          }
      }
      EXPECT_GT(wall_contacts, 5 * 40) << "the pack must press on its wall";
    }
  }
}

// contact.precision = "single": the same contacts with the law in float lanes (core/single_lanes.hpp),
// one step from the same histories, against the double lanes. Each pair's separation is taken in
// double and rounded to float, so the overlap delta = d - r carries an error of a few float ulps of d
// (|delta_error| <= 4 * 2^-24 d, from r's rounding in the dot product, the square root and d - r); a
// Hertz force k_n delta^1.5 moves by 1.5 k_n sqrt(delta) delta_error, at most
// 1.5 * 2e5 * sqrt(0.01) * 2.4e-7 = 7.2e-3 m g per contact at an overlap of 1% of d (the pack's largest
// is asserted below it); the float rounding of the rest is 2^-24 relative. Bound per grain: its contacts
// times that, plus 1e-6 of its force.
TEST(PairKernel, SinglePrecisionLanesStayWithinFloatRounding) {
  using Law = ContactLaw<HertzNormal, ViscousNormalDamping, CoulombSpring<false>>;
  const Law law{{kParams.k_n}, {kParams.gamma_n}, {kParams.k_t, 0.0, kParams.mu}};
  const Simulation& sim = driven_pack();
  auto [p1, p2, nl1, nl2] = two_copies(sim, sim.particles());
  ContactScratch s1, s2;
  ContactStats c1, c2;
  pair_forces<Lanes>(law, p1, nl1, 1e-4, c1, s1);
  pair_forces<SingleLanes>(law, p2, nl2, 1e-4, c2, s2);
  ASSERT_EQ(c1.contacts, c2.contacts);
  ASSERT_GT(c1.contacts, 500);
  ASSERT_LT(c1.max_overlap_ratio, 0.01);  // the bound's overlap
  std::vector<int> contacts(p1.size(), 0);
  for (std::size_t k = 0; k < nl1.size(); ++k)
    if (norm2(nl1.shear()[k]) > 0.0) ++contacts[nl1.first()[k]], ++contacts[nl1.second()[k]];
  double worst = 0.0, largest_difference = 0.0;
  for (std::size_t i = 0; i < p1.size(); ++i) {
    const double difference = norm(p1.f[i] - p2.f[i]);
    const double bound = std::max(contacts[i], 1) * 7.2e-3 + 1e-6 * norm(p1.f[i]);
    worst = std::max(worst, difference / bound);
    largest_difference = std::max(largest_difference, difference);
    ASSERT_LE(difference, bound) << "grain " << i << ": " << contacts[i] << " contacts, force " << norm(p1.f[i]);
  }
  std::printf("[single] largest force difference %.3g m g, %.3g of its bound\n", largest_difference, worst);
  EXPECT_GT(largest_difference, 0.0) << "single precision must round somewhere";
  EXPECT_NEAR(c1.max_overlap_ratio, c2.max_overlap_ratio, 1e-6);
  // The spring's history: a sticking one moves by float rounding (1e-6 of its length covers the dozen
  // operations on it); a slipping one is set by the cap: |xi| = mu |F_n| / (k_t sqrt(delta)) =
  // mu (k_n / k_t) delta (less the damping part), so it moves by mu (k_n / k_t) |delta_error|.
  const double slip_bound = kParams.mu * kParams.k_n / kParams.k_t * 2.4e-7;
  for (std::size_t k = 0; k < nl1.size(); ++k)
    ASSERT_LE(norm(nl1.shear()[k] - nl2.shear()[k]), 1e-6 * norm(nl1.shear()[k]) + slip_bound) << "pair " << k;
}

// Grazing pairs in single precision: pairs of grains of diameters 1 +- 0.1, 1e-9 d closer than their
// mean diameter, touch in double (pass 1); in floats the rounded radii and distance often say they do
// not (the test prints how many). Their overlap is then zero: every force finite and tiny. The test
// requires such cases, so that it means something.
TEST(PairKernel, SinglePrecisionGrazingPairsStayFinite) {
  using Law = ContactLaw<HertzNormal, ViscousNormalDamping, CoulombSpring<false>>;
  const Law law{{kParams.k_n}, {kParams.gamma_n}, {kParams.k_t, 0.0, kParams.mu}};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleStore p;
  int rounds_past = 0;
  for (int k = 0; k < 400; ++k) {
    Vec3 n{u(rng), u(rng), u(rng)};
    n *= 1.0 / norm(n);
    const double da = 1.0 + 0.1 * u(rng), db = 1.0 + 0.1 * u(rng);
    const Vec3 a{10.0 * k, 0.0, 0.0}, b = a + (0.5 * (da + db) - 1e-9) * n;
    const Vec3 dx = b - a;
    const float fx = static_cast<float>(dx.x), fy = static_cast<float>(dx.y), fz = static_cast<float>(dx.z);
    const float reach = static_cast<float>(0.5 * da) + static_cast<float>(0.5 * db);
    rounds_past += std::sqrt(fx * fx + fy * fy + fz * fz) > reach;
    p.add(a, {}, da, Family::mobile, static_cast<std::uint32_t>(2 * k));
    p.add(b, {}, db, Family::mobile, static_cast<std::uint32_t>(2 * k + 1));
  }
  std::printf("[single] %d of 400 grazing pairs touch in double but not in floats\n", rounds_past);
  ASSERT_GT(rounds_past, 10);
  NeighborList nl(0.2, true);
  nl.build(p);
  ContactScratch scratch;
  ContactStats stats;
  pair_forces<SingleLanes>(law, p, nl, 1e-4, stats, scratch);
  EXPECT_EQ(stats.contacts, 400);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(is_finite(p.f[i])) << "grain " << i;
    ASSERT_LE(norm(p.f[i]), 1e-3) << "grain " << i;  // k_n delta^1.5, delta a few float ulps: < 1e-5
  }
}

// With uniform grains the single lanes give the general single path's bits (reach, arms, overlap/d and
// m_eff from the same float operations), so processes that differ only in whether their grains are
// uniform agree on a shared pair. (Not resolved here: m_eff's last bit, which the damping of this pack's
// contacts absorbs.)
TEST(PairKernel, SinglePrecisionUniformEqualsGeneral) {
  using Law = ContactLaw<HertzNormal, ViscousNormalDamping, CoulombSpring<false>>;
  const Law law{{kParams.k_n}, {kParams.gamma_n}, {kParams.k_t, 0.0, kParams.mu}};
  const Simulation& sim = driven_pack();
  for (const double mass : {1.0, 1.7}) {
    ParticleStore p1 = sim.particles();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> speed(-3.0, 3.0);
    for (std::size_t i = 0; i < p1.size(); ++i)
      if (p1.inv_mass[i] > 0.0) {
        p1.mass[i] = mass, p1.inv_mass[i] = 1.0 / mass;
        p1.v[i] = {speed(rng), speed(rng), speed(rng)};  // fast impacts, so that m_eff's last bit shows in the damping
      }
    auto [q1, q2, nl1, nl2] = two_copies(sim, p1);
    ContactScratch s1, s2;
    ContactStats c1, c2;
    const std::size_t n1 = find_contacts<true>(q1, nl1, s1), n2 = find_contacts<true>(q2, nl2, s2);
    const auto u = uniform_grains(q1);
    ASSERT_TRUE(u.has_value());
    contact_forces<SingleLanes>(law, q1, nl1, s1, n1, 1e-4, c1, static_cast<NoEnergyTally*>(nullptr), &*u);
    contact_forces<SingleLanes>(law, q2, nl2, s2, n2, 1e-4, c2);  // general
    for (std::size_t i = 0; i < q1.size(); ++i) {
      ASSERT_TRUE(same_bits(q1.f[i], q2.f[i])) << "m = " << mass << ", force on grain " << i;
      ASSERT_TRUE(same_bits(q1.t[i], q2.t[i])) << "m = " << mass << ", torque on grain " << i;
    }
  }
}

// The key reaches the step loop: a force field made with contact.precision = "single" says so and
// evaluates the grain pairs in float lanes (the forces differ from the double field's, within the bound
// above); an unknown precision is refused.
TEST(PairKernel, PrecisionKeyReachesTheForceField) {
  const Simulation& sim = driven_pack();
  ContactParams single = kParams;
  single.precision = "single";
  const auto field_double = make_force_field(kParams, sim.params().walls, sim.params().gravity);
  const auto field_single = make_force_field(single, sim.params().walls, sim.params().gravity);
  EXPECT_EQ(field_double->describe().find("single precision"), std::string::npos);
  EXPECT_NE(field_single->describe().find("grain-grain contacts in single precision"), std::string::npos);
  auto [p1, p2, nl1, nl2] = two_copies(sim, sim.particles());
  ContactStats c1, c2;
  field_double->compute(p1, nl1, 1e-4, c1, nullptr);
  field_single->compute(p2, nl2, 1e-4, c2, nullptr);
  double largest = 0.0;
  for (std::size_t i = 0; i < p1.size(); ++i) largest = std::max(largest, norm(p1.f[i] - p2.f[i]));
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(largest, 12 * 7.2e-3);  // at most 12 contacts a grain, each within the bound above
  single.precision = "half";
  EXPECT_THROW(make_force_field(single, sim.params().walls, sim.params().gravity), InputError);
}

// A batch that is not full: one to five contacts, so the spare lanes of the last batch repeat a
// contact that must not be applied twice. Compared with the closed form of a Hookean overlap.
TEST(PairKernel, PartialBatchesApplyEachContactOnce) {
  using Law = ContactLaw<HookeNormal, NoNormalDamping, NoTangential>;
  const Law law{{1000.0}, {}, {}};
  for (int n_pairs = 1; n_pairs <= 5; ++n_pairs) {
    ParticleStore p;
    // Pairs of grains along x, 0.99 d apart (overlap 0.01), pairs 10 d apart from each other.
    for (int k = 0; k < n_pairs; ++k) {
      p.add({10.0 * k, 0, 0}, {}, 1.0, Family::mobile, static_cast<std::uint32_t>(2 * k));
      p.add({10.0 * k + 0.99, 0, 0}, {}, 1.0, Family::mobile, static_cast<std::uint32_t>(2 * k + 1));
    }
    NeighborList nl(0.2, false);
    nl.build(p);
    ContactScratch scratch;
    ContactStats stats;
    pair_forces<Lanes>(law, p, nl, 1e-4, stats, scratch);
    EXPECT_EQ(stats.contacts, n_pairs);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double expected = (i % 2 == 0 ? -1.0 : 1.0) * 1000.0 * (1.0 - 0.99);  // k_n delta, apart
      EXPECT_NEAR(p.f[i].x, expected, 1e-9) << n_pairs << " pairs, grain " << i;
    }
  }
}

// Pass 1 in lanes (find_contacts_in_lanes) against find_contacts: the same
// contacts in the same order, the same touched flags, and the same histories zeroed where pairs
// separate. Grains are moved between the calls by up to 0.05 d a component, so that contacts open and
// close (after a few calls further than the list's skin allows; both passes read the same list, so the
// comparison holds).
TEST(PairKernel, PassOneInLanesFindsTheSamePairs) {
  const Simulation& sim = driven_pack();
  for (const bool varied : {false, true}) {
    auto [p1, p2, nl1, nl2] = two_copies(sim, varied ? varied_sizes(sim.particles()) : sim.particles());
    ContactScratch s1, s2;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> step(-0.05, 0.05);
    long separated = 0;
    for (int call = 0; call < 4; ++call) {
      const std::vector<Vec3> history_before = nl1.shear();
      const std::size_t n1 = find_contacts<true>(p1, nl1, s1);
      const auto u = uniform_grains(p2);
      ASSERT_EQ(u.has_value(), !varied);
      const std::size_t n2 = find_contacts_in_lanes<true>(p2, nl2, s2, u ? &*u : nullptr);
      ASSERT_EQ(n1, n2) << "call " << call;
      ASSERT_GT(n1, 500u);
      for (std::size_t c = 0; c < n1; ++c) ASSERT_EQ(s1.pair[c], s2.pair[c]) << "contact " << c;
      // The contacts' grains as pass 2 copies them, and the last contact's copies after them.
      ASSERT_EQ(s2.listed_contacts, n2);
      for (std::size_t c = 0; c < n2 + ContactScratch::kPad; ++c) {
        const std::uint32_t k = s2.pair[std::min(c, n2 - 1)];
        ASSERT_EQ(s2.pair[c], k) << "contact " << c;
        ASSERT_EQ(s2.first_of[c], nl2.first()[k]) << "contact " << c;
        ASSERT_EQ(s2.second_of[c], nl2.second()[k]) << "contact " << c;
      }
      ASSERT_EQ(s1.touched, s2.touched);
      for (std::size_t k = 0; k < nl1.size(); ++k) {
        ASSERT_TRUE(same_bits(nl1.shear()[k], nl2.shear()[k])) << "history " << k;
        separated += !(nl1.shear()[k] == history_before[k]);
      }
      for (std::size_t i = 0; i < p1.size(); ++i) {
        p1.x[i] += Vec3{step(rng), step(rng), step(rng)};
        p2.x[i] = p1.x[i];
      }
    }
    EXPECT_GT(separated, 0) << "no history was zeroed: the test would not see a wrong zeroing";
  }
}

// Rows of grains along x, 0.99 d apart, listed with a small skin: every listed pair touches. The lanes'
// vector loads read four doubles where there are three (the next grain's or history's first), so the
// store's last grain and the list's last pair are taken apart, each in its own layout:
//   row      the last grain is in the last pair (as second: a serial list puts the lower index first);
//   isolated a grain far away ends the store, so the last pair's batch is loaded in vectors but its
//            last history is not (the batch's own fallback);
//   flipped  the pairs listed with the higher index first (as a run shared among processes lists
//            pairs with ghosts), so the last grain is a first grain.
// Lanes against one contact at a time, bit for bit, over several steps so that histories carry over.
TEST(PairKernel, LastGrainAndLastListedPairInLanesEqualOneByOne) {
  using Law = ContactLaw<HertzNormal, ViscousNormalDamping, CoulombSpring<false>>;
  const Law law{{kParams.k_n}, {kParams.gamma_n}, {kParams.k_t, 0.0, kParams.mu}};
  enum class Layout { row, isolated, flipped };
  for (const Layout layout : {Layout::row, Layout::isolated, Layout::flipped}) {
    for (int grains = 2; grains <= 3 * kLanes + 1; ++grains) {
      ParticleStore p;
      for (int k = 0; k < grains; ++k)
        p.add({0.99 * k, 0.0, 0.0}, {0.0, 0.01 * (k % 3), -0.02 * (k % 2)}, 1.0, Family::mobile, static_cast<std::uint32_t>(k));
      if (layout == Layout::isolated) p.add({0.0, 50.0, 0.0}, {}, 1.0, Family::mobile, static_cast<std::uint32_t>(grains));
      for (std::size_t k = 0; k < p.size(); ++k) p.w[k] = {0.1 * static_cast<double>(k), -0.05, 0.02 * static_cast<double>(k)};
      NeighborList built(0.2, true);
      built.build(p);
      NeighborListState state = built.state();
      ASSERT_EQ(state.first.size(), static_cast<std::size_t>(grains - 1));
      if (layout == Layout::flipped) {  // (i, i + 1) listed as (i + 1, i): already sorted by the first grain
        std::swap(state.first, state.second);
        ASSERT_EQ(state.first.back(), static_cast<std::uint32_t>(grains - 1));
      }
      ParticleStore p1 = p, p2 = p;
      NeighborList nl1(0.2, true), nl2(0.2, true);
      nl1.restore(state);
      nl2.restore(state);
      ContactScratch s1, s2;
      const std::string where = "layout " + std::to_string(static_cast<int>(layout)) + ", " + std::to_string(grains) + " grains";
      for (int step = 0; step < 3; ++step) {
        for (auto* q : {&p1, &p2})
          for (std::size_t i = 0; i < q->size(); ++i) q->f[i] = q->t[i] = Vec3{};
        ContactStats c1, c2;
        pair_forces<double>(law, p1, nl1, 1e-4, c1, s1);
        pair_forces<Lanes>(law, p2, nl2, 1e-4, c2, s2);
        ASSERT_EQ(c1.contacts, grains - 1) << where;
        ASSERT_EQ(c2.contacts, grains - 1) << where;
        for (std::size_t i = 0; i < p1.size(); ++i) {
          ASSERT_TRUE(same_bits(p1.f[i], p2.f[i])) << where << ", force on " << i;
          ASSERT_TRUE(same_bits(p1.t[i], p2.t[i])) << where << ", torque on " << i;
        }
        for (std::size_t k = 0; k < nl1.size(); ++k)
          ASSERT_TRUE(same_bits(nl1.shear()[k], nl2.shear()[k])) << where << ", history " << k;
        ASSERT_NE(nl2.shear().back(), Vec3{}) << where << ": the last pair's history is written";
      }
    }
  }
}

}  // namespace
}  // namespace dem
