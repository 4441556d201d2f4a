// Means of ratios sum(A)/sum(B) per bin, with a standard error from block averaging (Flyvbjerg &
// Petersen, J. Chem. Phys. 91, 461 (1989)): the averaging time is cut into blocks long enough to be
// nearly independent; the error is the standard deviation of the block ratios over sqrt(blocks).
#pragma once

#include <cstddef>
#include <vector>

namespace dem::measure {

class BlockRatio {
 public:
  explicit BlockRatio(std::size_t bins = 0) { resize(bins); }
  void resize(std::size_t bins);

  void add(std::size_t bin, double numerator, double denominator) {
    num_[bin] += numerator;
    den_[bin] += denominator;
  }
  // Closes the current block.
  void end_block();

  struct Result {
    std::vector<double> mean;    // sum num / sum den over all blocks (NaN where den = 0)
    std::vector<double> error;   // standard error from the spread of block means (NaN below 2 blocks)
    std::vector<double> den_sum; // total denominator
  };
  Result result() const;
  std::size_t blocks() const { return blocks_; }

  // Everything accumulated so far, to resume an interrupted average bit for bit.
  struct State {
    std::vector<double> num, den, num_total, den_total, sum_q, sum_q2;
    std::vector<std::size_t> n_q;
    std::size_t blocks = 0;
  };
  State state() const { return {num_, den_, num_total_, den_total_, sum_q_, sum_q2_, n_q_, blocks_}; }
  void restore(const State& s);
  std::size_t bins() const { return num_.size(); }

 private:
  std::vector<double> num_, den_;              // current block
  std::vector<double> num_total_, den_total_;  // closed blocks
  std::vector<double> sum_q_, sum_q2_;         // block ratio moments
  std::vector<std::size_t> n_q_;               // blocks with data per bin
  std::size_t blocks_ = 0;
};

}  // namespace dem::measure
