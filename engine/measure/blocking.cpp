#include "measure/blocking.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dem::measure {

namespace {

int levels_for(std::int64_t samples) {
  return samples > 0 ? static_cast<int>(std::bit_width(static_cast<std::uint64_t>(samples))) : 0;
}

}  // namespace

int BlockingTree::levels() const { return levels_for(samples_); }

void BlockingTree::resize(std::size_t bins) {
  samples_ = 0;
  shift_.assign(bins, 0.0);
  shift_set_.assign(bins, 0);
  cells_.clear();
}

void BlockingTree::add_sample(std::span<const double> num, std::span<const double> den) {
  const std::size_t nb = bins();
  if (num.size() != nb || den.size() != nb) throw std::invalid_argument("BlockingTree::add_sample: wrong number of bins");
  const std::int64_t s = ++samples_;  // this sample's number, from 1
  // Levels 0..top complete a block with this sample (level k does when 2^k divides s).
  const int top = std::countr_zero(static_cast<std::uint64_t>(s));
  const auto levels = static_cast<std::size_t>(levels_for(s));
  if (cells_.size() < levels * nb) cells_.resize(levels * nb);
  for (std::size_t b = 0; b < nb; ++b) {
    double n = num[b], d = den[b];
    // The shift is set by the first sample with a ratio. Blocks recorded before had D = 0, so their
    // y = N - R0 D does not depend on R0: every recorded moment agrees with the final shift.
    if (!shift_set_[b] && d != 0.0 && std::isfinite(n / d)) shift_[b] = n / d, shift_set_[b] = 1;
    const double r0 = shift_[b];
    for (int k = 0; k <= top; ++k) {
      Cell& c = cells_[static_cast<std::size_t>(k) * nb + b];
      const double y = n - r0 * d;
      c.sum_d += d;
      c.sum_y += y;
      c.sum_yy += y * y;
      c.sum_yd += y * d;
      c.sum_dd += d * d;
      if (k < top) {  // the second block of a pair: merge with the waiting first one, on to level k + 1
        n = c.pending_num + n;
        d = c.pending_den + d;
        c.pending_num = c.pending_den = 0.0;
      } else {  // the first block of a pair: it waits
        c.pending_num = n;
        c.pending_den = d;
      }
    }
  }
}

double BlockingTree::level_error(int k, std::size_t b) const {
  const Cell& c = cells_[static_cast<std::size_t>(k) * bins() + b];
  const double blocks = static_cast<double>(samples_ >> k);
  if (c.sum_d == 0.0 || blocks < 2.0) return std::numeric_limits<double>::quiet_NaN();
  const double dr = c.sum_y / c.sum_d;  // R_k - R0
  const double sy2 = std::max(0.0, c.sum_yy - 2.0 * dr * c.sum_yd + dr * dr * c.sum_dd);
  return std::sqrt(sy2 / (blocks * (blocks - 1.0))) * blocks / std::fabs(c.sum_d);
}

std::vector<double> BlockingTree::level_errors(std::size_t bin) const {
  std::vector<double> e;
  for (int k = 0; k < levels() && (samples_ >> k) >= 2; ++k) e.push_back(level_error(k, bin));
  return e;
}

BlockingTree::Result BlockingTree::result() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t nb = bins();
  Result r;
  r.error.assign(nb, nan);
  r.inefficiency.assign(nb, nan);
  r.plateau.assign(nb, 0.0);
  r.level.assign(nb, -1);
  // Levels with at least 4 blocks take part.
  int candidates = 0;
  while (candidates < levels() && (samples_ >> candidates) >= 4) ++candidates;
  if (candidates == 0) return r;
  const double two_n = 2.0 * static_cast<double>(samples_);
  std::vector<double> se(static_cast<std::size_t>(candidates));
  for (std::size_t b = 0; b < nb; ++b) {
    for (int k = 0; k < candidates; ++k) se[static_cast<std::size_t>(k)] = level_error(k, b);
    const double se0 = se[0];
    int chosen = -1;
    if (se0 > 0.0)
      for (int k = 0; k < candidates && chosen < 0; ++k) {
        const double q = se[static_cast<std::size_t>(k)] / se0;
        if (std::ldexp(1.0, 3 * k) > two_n * q * q * q * q) chosen = k;  // B^3 > 2 n (SE_k / SE_0)^4
      }
    if (chosen >= 0) {
      r.plateau[b] = 1.0;
    } else {  // no plateau: the largest estimate (NaN ones skipped)
      for (int k = 0; k < candidates; ++k)
        if (!std::isnan(se[static_cast<std::size_t>(k)]) &&
            (chosen < 0 || se[static_cast<std::size_t>(k)] > se[static_cast<std::size_t>(chosen)]))
          chosen = k;
      if (chosen < 0) continue;
    }
    const double e = se[static_cast<std::size_t>(chosen)];
    r.level[b] = chosen;
    r.error[b] = e;
    if (se0 > 0.0) r.inefficiency[b] = (e / se0) * (e / se0);
  }
  return r;
}

BlockingTree::State BlockingTree::state() const {
  State s;
  s.samples = samples_;
  s.shift = shift_;
  s.shift_set.assign(shift_set_.begin(), shift_set_.end());
  const std::size_t n = static_cast<std::size_t>(levels()) * bins();
  for (auto* v : {&s.pending_num, &s.pending_den, &s.sum_d, &s.sum_y, &s.sum_yy, &s.sum_yd, &s.sum_dd}) v->reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Cell& c = cells_[i];
    s.pending_num.push_back(c.pending_num);
    s.pending_den.push_back(c.pending_den);
    s.sum_d.push_back(c.sum_d);
    s.sum_y.push_back(c.sum_y);
    s.sum_yy.push_back(c.sum_yy);
    s.sum_yd.push_back(c.sum_yd);
    s.sum_dd.push_back(c.sum_dd);
  }
  return s;
}

void BlockingTree::restore(const State& s) {
  const std::size_t nb = bins();
  if (s.samples < 0) throw std::invalid_argument("BlockingTree::restore: negative sample count");
  const std::size_t n = static_cast<std::size_t>(levels_for(s.samples)) * nb;
  if (s.shift.size() != nb || s.shift_set.size() != nb)
    throw std::invalid_argument("BlockingTree::restore: wrong number of bins");
  for (const auto* v : {&s.pending_num, &s.pending_den, &s.sum_d, &s.sum_y, &s.sum_yy, &s.sum_yd, &s.sum_dd})
    if (v->size() != n)
      throw std::invalid_argument("BlockingTree::restore: the levels do not match the sample count and bins");
  samples_ = s.samples;
  shift_ = s.shift;
  for (std::size_t b = 0; b < nb; ++b) shift_set_[b] = s.shift_set[b] != 0 ? 1 : 0;
  cells_.assign(n, Cell{});
  for (std::size_t i = 0; i < n; ++i)
    cells_[i] = {s.pending_num[i], s.pending_den[i], s.sum_d[i], s.sum_y[i], s.sum_yy[i], s.sum_yd[i], s.sum_dd[i]};
}

}  // namespace dem::measure
