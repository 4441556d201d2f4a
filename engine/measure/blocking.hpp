// Online blocking analysis of ratio estimators R = sum N / sum D, one per bin, after Flyvbjerg &
// Petersen, J. Chem. Phys. 91, 461 (1989), with the plateau criterion of Lee, Conduit, Nemec, Lopez Rios &
// Drummond, Phys. Rev. E 83, 066706 (2011), eq. 14 (after Wolff 2004), as pyblock's find_optimal_block
// applies it.
//
// Each sample gives every bin a pair (N_s, D_s). Level 0 blocks are single samples; a level k+1 block
// is the sum (N, D) of two consecutive level-k blocks (earlier + later). All bins receive every sample,
// so the shape of the tree is shared and follows from the sample count n alone: level k has
// n_k = floor(n / 2^k) completed blocks and holds a pending half block iff n_k is odd. Per bin and level
// the tree keeps that pending block and the moments over the completed blocks; memory is
// 7 doubles x bins x (log2 n + 1).
//
// Standard error at level k (delta method for a ratio): R_k = sum N / sum D over the level's blocks,
// Sy2 = sum (N_j - R_k D_j)^2 (>= 0), SE_k = sqrt(Sy2 / (n_k (n_k - 1))) n_k / |sum D|; with D = 1 it is the
// standard error of the mean of the block values. Blocks with N = D = 0 (an empty bin) add nothing to
// Sy2 but count as blocks, as the ratio estimator needs. The moments are kept about a per-bin shift R0 (the
// ratio of the bin's first sample with D != 0): y_j = N_j - R0 D_j, so Sy2 = sum y^2 - 2 dR sum y D +
// dR^2 sum D^2 with dR = sum y / sum D. The same estimator, without the cancellation of raw moments
// (a rigid rotation gives an SE at the round-off of R, not of R^2).
//
// The chosen level: the smallest k among the levels with >= 4 blocks with B_k^3 > 2 n (SE_k / SE_0)^4,
// B_k = 2^k samples per block (the plateau). Without one, "no plateau" and the largest SE_k of those levels
// (conservative). The statistical inefficiency g = (SE_k / SE_0)^2 at the chosen level: var(mean) =
// g sigma^2 / n. With samples dt apart, the integrated autocorrelation time is tau_int = g dt / 2, in the
// convention var(mean) = 2 tau_int sigma^2 / T over the time T = n dt (white noise: tau_int = dt / 2).
// A plateau needs n / B >= 4 at B ~ (2 n g^2)^(1/3), i.e. n > ~11 g (up to ~23 g, B being a power of two):
// 2000 samples resolve g up to ~100-180, 200 samples only up to ~10-18. Without one, g and tau_int are
// lower bounds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dem::measure {

class BlockingTree {
 public:
  explicit BlockingTree(std::size_t bins = 0) { resize(bins); }
  void resize(std::size_t bins);  // and forget every sample

  // One sample: num[b], den[b] for every bin b (bins() values each).
  void add_sample(std::span<const double> num, std::span<const double> den);

  struct Result {
    std::vector<double> error;         // SE at the chosen level; NaN below 4 samples or where sum D = 0
    std::vector<double> inefficiency;  // g = (SE_k / SE_0)^2 at the chosen level; NaN where SE_0 = 0 or NaN
    std::vector<double> plateau;       // 1: the criterion chose the level, 0: no plateau (or no estimate)
    std::vector<int> level;            // the chosen level k (B = 2^k samples), -1: none
  };
  Result result() const;
  // SE_k of one bin at every level with >= 2 blocks (k = 0, 1, ...): the blocking curve.
  std::vector<double> level_errors(std::size_t bin) const;

  std::size_t bins() const { return shift_.size(); }
  std::int64_t samples() const { return samples_; }
  int levels() const;  // levels holding at least one completed block

  // Everything accumulated, to resume bit for bit. Per-level arrays are [level][bin] flattened, levels() rows.
  struct State {
    std::int64_t samples = 0;
    std::vector<double> shift;                    // R0 per bin (0 until the bin's first sample with D != 0)
    std::vector<std::int64_t> shift_set;          // 1 once R0 is set
    std::vector<double> pending_num, pending_den; // the waiting half block (meaningful where n_k is odd)
    std::vector<double> sum_d, sum_y, sum_yy, sum_yd, sum_dd;  // moments over completed blocks, y = N - R0 D
  };
  State state() const;
  void restore(const State& s);  // throws std::invalid_argument if s does not fit bins() and its sample count

 private:
  struct Cell {  // one bin at one level
    double pending_num = 0.0, pending_den = 0.0;
    double sum_d = 0.0, sum_y = 0.0, sum_yy = 0.0, sum_yd = 0.0, sum_dd = 0.0;
  };
  double level_error(int k, std::size_t bin) const;  // NaN below 2 blocks or where sum D = 0
  std::int64_t samples_ = 0;
  std::vector<double> shift_;
  std::vector<std::uint8_t> shift_set_;
  std::vector<Cell> cells_;  // [level][bin]
};

}  // namespace dem::measure
