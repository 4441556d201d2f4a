#include "measure/block_average.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dem::measure {

void BlockRatio::resize(std::size_t bins) {
  for (auto* v : {&num_, &den_, &num_total_, &den_total_, &sum_q_, &sum_q2_, &sample_num_, &sample_den_})
    v->assign(bins, 0.0);
  n_q_.assign(bins, 0);
  blocks_ = 0;
  tree_.resize(bins);
}

void BlockRatio::restore(const State& s) {
  const std::size_t n = num_.size();
  for (const auto* v : {&s.num, &s.den, &s.num_total, &s.den_total, &s.sum_q, &s.sum_q2})
    if (v->size() != n) throw std::invalid_argument("BlockRatio::restore: wrong number of bins");
  if (s.n_q.size() != n) throw std::invalid_argument("BlockRatio::restore: wrong number of bins");
  tree_.restore(s.blocking);
  num_ = s.num, den_ = s.den, num_total_ = s.num_total, den_total_ = s.den_total;
  sum_q_ = s.sum_q, sum_q2_ = s.sum_q2, n_q_ = s.n_q, blocks_ = s.blocks;
  sample_num_.assign(n, 0.0);
  sample_den_.assign(n, 0.0);
}

void BlockRatio::end_sample() {
  tree_.add_sample(sample_num_, sample_den_);
  std::fill(sample_num_.begin(), sample_num_.end(), 0.0);
  std::fill(sample_den_.begin(), sample_den_.end(), 0.0);
}

void BlockRatio::end_block() {
  for (std::size_t b = 0; b < num_.size(); ++b) {
    if (den_[b] > 0.0) {
      const double q = num_[b] / den_[b];
      sum_q_[b] += q;
      sum_q2_[b] += q * q;
      ++n_q_[b];
    }
    num_total_[b] += num_[b];
    den_total_[b] += den_[b];
    num_[b] = den_[b] = 0.0;
  }
  ++blocks_;
}

BlockRatio::Result BlockRatio::result() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Result r;
  r.mean.assign(num_.size(), nan);
  r.error_fixed.assign(num_.size(), nan);
  r.den_sum = den_total_;
  for (std::size_t b = 0; b < num_.size(); ++b) {
    if (den_total_[b] > 0.0) r.mean[b] = num_total_[b] / den_total_[b];
    const double n = static_cast<double>(n_q_[b]);
    if (n_q_[b] >= 2) {
      const double mean_q = sum_q_[b] / n;
      const double var = std::max(0.0, (sum_q2_[b] / n - mean_q * mean_q) * n / (n - 1.0));
      r.error_fixed[b] = std::sqrt(var / n);
    }
  }
  BlockingTree::Result t = tree_.result();
  r.error = std::move(t.error);
  r.inefficiency = std::move(t.inefficiency);
  r.plateau = std::move(t.plateau);
  // A bin without data has no estimate at all (the tree's NaN already says so for the error).
  for (std::size_t b = 0; b < num_.size(); ++b)
    if (!(den_total_[b] > 0.0)) r.error[b] = r.inefficiency[b] = nan, r.plateau[b] = 0.0;
  return r;
}

}  // namespace dem::measure
