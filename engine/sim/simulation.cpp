#include "sim/simulation.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "core/error.hpp"
#include "integrate/velocity_verlet.hpp"

namespace dem {

Simulation::Simulation(ParticleStore particles, SimulationParams params)
    : p_(std::move(particles)),
      params_(params),
      forces_(make_force_field(params.contact, params.walls, params.gravity)),
      neighbors_(params.skin, forces_->has_history()),
      guard_(params.guard, params.contact, params.walls) {
  hold_rotating_grains();
  prepare();
  total_grains_ = p_.size();
}

Simulation::Simulation(SimulationState state, SimulationParams params)
    : p_(std::move(state.particles)),
      params_(params),
      forces_(make_force_field(params.contact, params.walls, params.gravity)),
      neighbors_(params.skin, forces_->has_history()),
      guard_(params.guard, params.contact, params.walls),
      drive_(state.drive),
      budget_(state.energy),
      step_(state.step),
      rebuilds_since_sort_(state.rebuilds_since_sort) {
  if (forces_->has_history() && !params_.walls.empty() && p_.wall_shear.size() != walls::WallSet::slots)
    throw std::invalid_argument("Simulation: captured state lacks the wall histories this scene needs");
  for (const auto& n : state.neighbors.first)
    if (n >= p_.size()) throw std::invalid_argument("Simulation: captured pair list does not fit the grains");
  for (const auto& n : state.neighbors.second)
    if (n >= p_.size()) throw std::invalid_argument("Simulation: captured pair list does not fit the grains");
  neighbors_.restore(std::move(state.neighbors));
  guard_.check_containment(p_, step_, params_.dt);
  total_grains_ = p_.size();
  restored_ = true;
}

SimulationState Simulation::capture() const {
  if (!domain_) return {p_, step_, drive_, neighbors_.state(), rebuilds_since_sort_, budget_};
  // Distributed: the grains gathered in id order and the pairs in contact as a stale list over them
  // (no build positions), which a restart with any number of processes rebuilds before its first force.
  SimulationState s{domain_->gather(p_), step_, drive_, {}, 0, std::nullopt};
  const std::vector<HistoryEntry> history = domain_->gather(neighbors_.harvest_history(p_));
  std::unordered_map<std::uint32_t, std::uint32_t> index;
  for (std::size_t i = 0; i < s.particles.size(); ++i) index[s.particles.id[i]] = static_cast<std::uint32_t>(i);
  struct Pair {
    std::uint32_t first, second;
    Vec3 shear;
  };
  std::vector<Pair> pairs;
  pairs.reserve(history.size());
  for (const HistoryEntry& e : history) {
    const std::uint32_t lo = index.at(static_cast<std::uint32_t>(e.key >> 32));
    const std::uint32_t hi = index.at(static_cast<std::uint32_t>(e.key & 0xffffffffu));
    // The entry's shear is oriented for (lower id, higher id); the list's for (first, second).
    pairs.push_back(lo < hi ? Pair{lo, hi, e.shear} : Pair{hi, lo, -e.shear});
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.first < b.first || (a.first == b.first && a.second < b.second);
  });
  for (const Pair& q : pairs) {
    s.neighbors.first.push_back(q.first);
    s.neighbors.second.push_back(q.second);
    s.neighbors.shear.push_back(q.shear);
  }
  s.neighbors.builds = neighbors_.builds();
  return s;
}

ParticleStore Simulation::collect() const { return domain_ ? domain_->gather(p_) : p_; }

std::size_t Simulation::count_grains() const {
  return domain_ ? static_cast<std::size_t>(domain_->sum(static_cast<double>(p_.n_local()))) : p_.size();
}

void Simulation::distribute(Domain& domain) {
  if (domain_) throw std::logic_error("Simulation::distribute: already distributed");
  if (budget_) throw InputError("an energy budget is kept by serial runs only (output.energy_budget with more than one process)");
  domain_ = &domain;
  const auto history = neighbors_.harvest_history(p_);
  const long builds = neighbors_.builds();
  domain_->claim(p_);
  finish_redistribution(history);
  // A restored run continues the captured one, whose list build at the capture this build repeats.
  if (restored_) neighbors_.set_builds(builds);
  total_grains_ = count_grains();
}

void Simulation::fail_together(const std::string& mine) { throw StabilityError(domain_->first_failure(mine)); }

template <class Check>
void Simulation::check_together(Check check) {
  std::string failure;
  try {
    check();
  } catch (const StabilityError& e) {
    failure = e.what();
  }
  if (domain_->any(!failure.empty())) fail_together(failure);
}

void Simulation::realign() {
  if (!domain_) return;
  redistribute(neighbors_.harvest_history(p_), true);
  rebuilds_since_sort_ = 0;
}

void Simulation::redistribute(std::vector<HistoryEntry> history, bool recut) {
  p_.strip_ghosts();
  if (recut) domain_->rebalance(p_);
  domain_->migrate(p_, history);
  finish_redistribution(history);
}

void Simulation::finish_redistribution(const std::vector<HistoryEntry>& history) {
  sort_by_cell();
  // A ghost is needed wherever it may come within R_i + R_j + skin of an owned grain, all of which
  // lie inside the subdomain at this build.
  const double reach = 2.0 * domain_->max(p_.max_radius()) + params_.skin;
  domain_->add_ghosts(p_, reach);
  neighbors_.build(p_);
  neighbors_.restore_history(p_, history);
}

void Simulation::reset_particles(ParticleStore particles) {
  // Grain-grain histories of the grains that remain are kept (matched by id), like the wall histories
  // that travel in the store: trimming a pack must not relax its friction springs.
  const auto history = neighbors_.harvest_history(p_);
  p_ = std::move(particles);
  restart_lists(history);
}

void Simulation::relist_particles() { restart_lists(neighbors_.harvest_history(p_)); }

void Simulation::restart_lists(const std::vector<HistoryEntry>& history) {
  p_.strip_ghosts();  // a store derived from particles() of a distributed run
  hold_rotating_grains();
  neighbors_ = NeighborList(params_.skin, forces_->has_history());
  prepare(&history);
  total_grains_ = count_grains();
}

void Simulation::hold_rotating_grains() {
  // A store handed over mid-drive (or from a file) carries positions, not the drive angle: take the
  // current positions as the reference so the disk does not jump back to where its drive started.
  for (std::size_t i = 0; i < p_.n_frozen; ++i)
    if (p_.family[i] == Family::frozen_rotating) p_.x_ref[i] = p_.x[i];
  if (drive_.running()) drive_.start_step = step_;
}

void Simulation::refresh() {
  if (domain_) {
    realign();
    return;
  }
  const auto history = neighbors_.harvest_history(p_);
  relist();
  neighbors_.restore_history(p_, history);
}

void Simulation::reorder(const std::vector<std::uint32_t>& order) {
  if (domain_) throw std::logic_error("reorder: a distributed run orders its grains itself");
  // It must be a permutation that keeps the frozen grains in front.
  std::vector<bool> seen(p_.size(), false);
  if (order.size() != p_.size()) throw std::invalid_argument("reorder: order has the wrong size");
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (order[k] >= p_.size() || seen[order[k]]) throw std::invalid_argument("reorder: order is not a permutation");
    seen[order[k]] = true;
    if ((k < p_.n_frozen) != (order[k] < p_.n_frozen))
      throw std::invalid_argument("reorder: frozen grains must stay in front");
  }
  const auto history = neighbors_.harvest_history(p_);
  p_.permute(order);
  relist();
  neighbors_.restore_history(p_, history);
}

void Simulation::clear_contact_history() {
  for (auto& s : neighbors_.shear()) s = Vec3{};
}

void Simulation::relist() {
  guard_.check_containment(p_, step_, params_.dt);  // before any grid sees a non-finite position
  sort_by_cell();
  neighbors_.build(p_);
}

void Simulation::prepare(const std::vector<HistoryEntry>* history) {
  if (forces_->has_history() && !params_.walls.empty() && p_.wall_shear.empty())
    p_.enable_wall_history(walls::WallSet::slots);
  drive_.apply(p_, step_, params_.dt);
  if (domain_) {
    check_together([&] { guard_.check_containment(p_, step_, params_.dt); });
    redistribute(history ? *history : std::vector<HistoryEntry>{}, true);
  } else {
    relist();
    if (history) neighbors_.restore_history(p_, *history);
  }
  contacts_.reset();
  forces_->compute(p_, neighbors_, 0.0, contacts_);  // dt = 0: prime forces without advancing history
  if (domain_) check_together([&] { guard_.check_step(p_, step_, params_.dt, {}, contacts_); });
  else guard_.check_step(p_, step_, params_.dt, {}, contacts_);
}

void Simulation::enable_energy_budget() {
  if (domain_) throw InputError("an energy budget is kept by serial runs only (output.energy_budget with more than one process)");
  if (params_.contact.single_precision())  // its tally runs one contact at a time in double
    throw InputError("an energy budget is kept of double-precision contacts only (output.energy_budget with contact.precision = \"single\")");
  if (!budget_) budget_.emplace();
}

void Simulation::add_observer(Observer* obs, long every) { observers_.push_back({obs, std::max(1L, every)}); }

void Simulation::start_drive(double omega) {
  // Re-reference the rotating grains at their current positions so the motion stays continuous.
  for (std::size_t i = 0; i < p_.n_frozen; ++i)
    if (p_.family[i] == Family::frozen_rotating) p_.x_ref[i] = p_.x[i];
  drive_.omega = omega;
  drive_.start_step = step_;
  drive_.apply(p_, step_, params_.dt);
}

void Simulation::stop_drive() {
  for (std::size_t i = 0; i < p_.n_frozen; ++i)
    if (p_.family[i] == Family::frozen_rotating) p_.x_ref[i] = p_.x[i];
  drive_ = {};
  drive_.apply(p_, step_, params_.dt);
}

void Simulation::run(long n_steps) {
  if (domain_) {
    run_distributed(n_steps);
    return;
  }
  const double dt = params_.dt;
  for (long k = 0; k < n_steps; ++k) {
    integrate::kick_drift(p_, dt);
    ++step_;
    if (drive_.running()) drive_.apply(p_, step_, dt);
    if (neighbors_.needs_rebuild(p_)) rebuild();
    contacts_.reset();
    if (budget_) tally_.reset();
    forces_->compute(p_, neighbors_, dt, contacts_, budget_ ? &tally_ : nullptr);
    const integrate::SpeedReport speed = integrate::kick(p_, dt);
    guard_.check_step(p_, step_, dt, speed, contacts_);
    if (budget_) budget_->advance(p_, tally_, params_.gravity, dt);
    for (const Hook& h : observers_)
      if (step_ % h.every == 0) h.obs->observe(*this);
  }
}

// The serial loop with the domain's calls at fixed points. One reduction a step carries both the list
// rebuild vote and any guard failure of the step before, so the processes stop together, at most half
// a step after the failing one, with its diagnosis.
void Simulation::run_distributed(long n_steps) {
  constexpr unsigned kRebuild = 1u, kFailed = 2u;
  const double dt = params_.dt;
  std::string failure;
  if (n_steps > 0) restored_ = false;
  for (long k = 0; k < n_steps; ++k) {
    integrate::kick_drift(p_, dt);
    ++step_;
    if (drive_.running()) drive_.apply(p_, step_, dt);
    domain_->update_ghosts(p_);
    const unsigned votes = domain_->flags((neighbors_.needs_rebuild(p_) ? kRebuild : 0u) | (failure.empty() ? 0u : kFailed));
    if (votes & kFailed) fail_together(failure);
    if (votes & kRebuild) rebuild();
    contacts_.reset();
    forces_->compute(p_, neighbors_, dt, contacts_);
    const integrate::SpeedReport speed = integrate::kick(p_, dt);
    try {
      guard_.check_step(p_, step_, dt, speed, contacts_);
    } catch (const StabilityError& e) {
      failure = e.what();
    }
    bool due = false, reads = false;
    for (const Hook& h : observers_)
      if (step_ % h.every == 0) {
        due = true;
        reads = reads || h.obs->reads_grains();
      }
    if (!due) continue;
    // Nothing unstable is measured: agree on this step's verdict first, then gather once.
    if (domain_->any(!failure.empty())) fail_together(failure);
    if (reads) view_ = domain_->gather(p_);
    for (const Hook& h : observers_)
      if (step_ % h.every == 0) h.obs->observe(*this);
  }
  if (domain_->any(!failure.empty())) fail_together(failure);
}

void Simulation::rebuild() {
  if (domain_) {
    check_together([&] { guard_.check_containment(p_, step_, params_.dt); });
    // Grains change hands at every build; every sort_every_rebuilds builds the cuts move too.
    const bool recut = params_.sort_every_rebuilds > 0 && ++rebuilds_since_sort_ >= params_.sort_every_rebuilds;
    if (recut) rebuilds_since_sort_ = 0;
    redistribute(neighbors_.harvest_history(p_), recut);
    return;
  }
  guard_.check_containment(p_, step_, params_.dt);
  const auto history = neighbors_.harvest_history(p_);
  if (params_.sort_every_rebuilds > 0 && ++rebuilds_since_sort_ >= params_.sort_every_rebuilds) {
    sort_by_cell();
    rebuilds_since_sort_ = 0;
  }
  neighbors_.build(p_);
  neighbors_.restore_history(p_, history);
}

void Simulation::sort_by_cell() {
  // Grains near in space become near in memory; frozen grains stay in front. Ties keep the current
  // order, so the permutation is deterministic.
  CellGrid grid;
  grid.build(p_.x, 2.0 * p_.max_radius() + params_.skin);
  const auto& cell = grid.cell_of_point();
  std::vector<std::uint32_t> order(p_.size());
  std::iota(order.begin(), order.end(), 0u);
  // Distributed, ties go by id: the order then depends only on which grains a process holds and where,
  // not on how they arrived (a restart rebuilds the same order).
  const bool by_id = domain_ != nullptr;
  auto by_cell = [&](std::uint32_t a, std::uint32_t b) {
    return cell[a] < cell[b] || (by_id && cell[a] == cell[b] && p_.id[a] < p_.id[b]);
  };
  std::stable_sort(order.begin(), order.begin() + static_cast<long>(p_.n_frozen), by_cell);
  std::stable_sort(order.begin() + static_cast<long>(p_.n_frozen), order.end(), by_cell);
  p_.permute(order);
}

double Simulation::kinetic_energy_per_mobile() const {
  double e = 0.0;
  for (std::size_t i = p_.n_frozen; i < p_.n_local(); ++i)
    e += 0.5 * p_.mass[i] * norm2(p_.v[i]) + 0.5 / p_.inv_inertia[i] * norm2(p_.w[i]);
  double n = static_cast<double>(p_.n_mobile());
  if (domain_) {
    e = domain_->sum(e);
    n = domain_->sum(n);
  }
  return n > 0 ? e / n : 0.0;
}

}  // namespace dem
