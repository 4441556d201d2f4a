// Means of ratios sum(A)/sum(B) per bin with two standard errors: the blocking analysis
// (measure/blocking.hpp, Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989)), which finds per bin the
// block length beyond which the samples are uncorrelated, and the fixed-block error of earlier versions
// (the standard deviation of the ratios of a fixed number of blocks over sqrt(blocks)), kept beside it
// for comparison. The fixed estimate is only right when every block is much longer than the bin's
// correlation time; the blocking one also reports that time.
//
// Use: add() for every grain of a sample, end_sample() after each sample, end_block() after each
// fixed block (a whole number of samples).
#pragma once

#include <cstddef>
#include <vector>

#include "measure/blocking.hpp"

namespace dem::measure {

class BlockRatio {
 public:
  explicit BlockRatio(std::size_t bins = 0) { resize(bins); }
  void resize(std::size_t bins);

  // One grain's contribution to the open sample (and fixed block).
  void add(std::size_t bin, double numerator, double denominator) {
    num_[bin] += numerator;
    den_[bin] += denominator;
    sample_num_[bin] += numerator;
    sample_den_[bin] += denominator;
  }
  // Closes the current sample: its sums per bin go to the blocking tree.
  void end_sample();
  // Closes the current fixed block.
  void end_block();

  struct Result {
    std::vector<double> mean;          // sum num / sum den over all fixed blocks (NaN where den = 0)
    std::vector<double> error;         // blocking standard error (NaN below 4 samples or where den = 0)
    std::vector<double> error_fixed;   // from the spread of the fixed blocks' ratios (NaN below 2 blocks)
    std::vector<double> inefficiency;  // statistical inefficiency g (var(mean) = g var(sample) / samples)
    std::vector<double> plateau;       // 1: blocking found a plateau, 0: not (the error is then the largest)
    std::vector<double> den_sum;       // total denominator
  };
  Result result() const;
  std::size_t blocks() const { return blocks_; }
  std::int64_t samples() const { return tree_.samples(); }
  const BlockingTree& blocking() const { return tree_; }

  // Everything accumulated so far, to resume an interrupted average bit for bit. Taken between samples.
  struct State {
    std::vector<double> num, den, num_total, den_total, sum_q, sum_q2;  // the fixed blocks
    std::vector<std::size_t> n_q;
    std::size_t blocks = 0;
    BlockingTree::State blocking;
  };
  State state() const {
    return {num_, den_, num_total_, den_total_, sum_q_, sum_q2_, n_q_, blocks_, tree_.state()};
  }
  void restore(const State& s);
  std::size_t bins() const { return num_.size(); }

 private:
  std::vector<double> num_, den_;                // current fixed block
  std::vector<double> num_total_, den_total_;    // closed fixed blocks
  std::vector<double> sum_q_, sum_q2_;           // fixed-block ratio moments
  std::vector<std::size_t> n_q_;                 // fixed blocks with data per bin
  std::size_t blocks_ = 0;
  std::vector<double> sample_num_, sample_den_;  // current sample
  BlockingTree tree_;
};

}  // namespace dem::measure
