// The blocking analysis of ratio estimators (measure/blocking.hpp, fed through measure::BlockRatio):
// standard errors and correlation times of AR(1) series against their closed forms, white noise,
// a ratio with a varying denominator against the spread of independent runs, the online tree against an
// offline reblocking, and bitwise resume. The fixed-block estimate kept beside it is shown biased low where
// its blocks are shorter than the correlation, which is what the blocking analysis fixes.
//
// Every series is one bin of one accumulator: all bins receive every sample, as the omega field's do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/rng.hpp"
#include "measure/block_average.hpp"
#include "support/assert_close.hpp"
#include "support/same_bits.hpp"

namespace dem {
namespace {

// Standard normal numbers by Box-Muller from the project's generator.
class Gauss {
 public:
  explicit Gauss(std::uint64_t seed) : rng_(seed) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - rng_.uniform();  // (0, 1]: log(u1) finite
    const double u2 = rng_.uniform();
    const double rho = std::sqrt(-2.0 * std::log(u1));
    spare_ = rho * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return rho * std::cos(2.0 * M_PI * u2);
  }

 private:
  Rng rng_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// Var(mean of n consecutive values) of the stationary AR(1) x_t = phi x_{t-1} + eps_t, var(eps) = 1:
// sigma_x^2 / n [(1 + phi)/(1 - phi) - 2 phi (1 - phi^n) / (n (1 - phi)^2)], sigma_x^2 = 1/(1 - phi^2).
double ar1_var_of_mean(double phi, double n) {
  const double var_x = 1.0 / (1.0 - phi * phi);
  if (phi == 0.0) return var_x / n;
  return var_x / n * ((1.0 + phi) / (1.0 - phi) - 2.0 * phi * (1.0 - std::pow(phi, n)) / (n * (1.0 - phi) * (1.0 - phi)));
}

// What a run of `series` independent stationary AR(1) series of n samples gives, per series.
struct Ar1Run {
  std::vector<double> se, se_fixed, g, tau, plateau;
  std::vector<int> level;
};

Ar1Run run_ar1(double phi, long n, int series, long fixed_blocks, std::uint64_t seed, double dt) {
  measure::BlockRatio acc(static_cast<std::size_t>(series));
  std::vector<Gauss> noise;
  for (int m = 0; m < series; ++m) noise.emplace_back(seed + static_cast<std::uint64_t>(m));
  std::vector<double> x(static_cast<std::size_t>(series));
  const double sigma_x = 1.0 / std::sqrt(1.0 - phi * phi);
  const long per_block = n / fixed_blocks;
  for (long t = 0; t < n; ++t) {
    for (std::size_t m = 0; m < x.size(); ++m) {
      x[m] = t == 0 ? sigma_x * noise[m].next() : phi * x[m] + noise[m].next();  // stationary from t = 0
      acc.add(m, x[m], 1.0);
    }
    acc.end_sample();
    if ((t + 1) % per_block == 0) acc.end_block();
  }
  const auto res = acc.result();
  const auto tree = acc.blocking().result();
  Ar1Run r{res.error, res.error_fixed, res.inefficiency, {}, res.plateau, tree.level};
  for (double g : r.g) r.tau.push_back(0.5 * g * dt);
  return r;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double fraction_within(const std::vector<double>& v, double expected, double rel) {
  double k = 0;
  for (double x : v) k += std::fabs(x / expected - 1.0) <= rel;
  return k / static_cast<double>(v.size());
}

constexpr double kDt = 0.1;  // tau between samples, as the cell samples

TEST(Blocking, Ar1StandardErrorAndCorrelationTimeMatchTheClosedForm) {
  // M = 100 series of N = 131070 samples (10 fixed blocks of 13107). The chosen level for phi = 0.9
  // (g = 19): B^3 > 2 N g^2 = 9.5e7 gives B = 512, 255 blocks, so one series' SE scatters by
  // 1/sqrt(2 * 254) = 4.4% and is biased low by the blocks' residual correlation, 0.9% (the closed form of
  // a block mean's variance at B = 512); for phi = 0.5 (g = 3): B = 128 or 256 (1023 or 511 blocks),
  // scatter 2.2-3.1%, bias < 0.3%. Hence:
  //  - the mean SE over 100 series (scatter 0.44%) within 10% of the exact value: > 20 sigma;
  //  - >= 90% of the series within 10%: for phi = 0.9, 10% is 2.1 sigma, so ~97% are expected and more
  //    than 10 misses of 100 has a binomial probability < 1e-3; for phi = 0.5 it is > 3 sigma;
  //  - the mean tau_int = g dt / 2 (g scatters by twice the SE's relative scatter, 8.8%, so 0.9% for the
  //    mean; bias -1.9%) within 10% of (1 + phi)/(1 - phi) dt / 2.
  // The fixed 10 blocks (13107 samples >> the correlation time) are unbiased in variance but scatter by
  // 1/sqrt(2 * 9) = 24% per series, and their SE is low by c4(10) = 0.973 (E[s] < sigma for 9 degrees of
  // freedom): recorded, and their mean checked against 9.6% (2.7% bias + ~3 sigma of 2.4%).
  const long n = 131070;
  const int m = 100;
  for (const double phi : {0.9, 0.5}) {
    SCOPED_TRACE(phi);
    const Ar1Run r = run_ar1(phi, n, m, 10, phi == 0.9 ? 1000 : 2000, kDt);
    const double exact = std::sqrt(ar1_var_of_mean(phi, static_cast<double>(n)));
    const double tau_exact = 0.5 * (1.0 + phi) / (1.0 - phi) * kDt;
    const double se_ratio = mean(r.se) / exact;
    const double within = fraction_within(r.se, exact, 0.10);
    const double fixed_ratio = mean(r.se_fixed) / exact;
    std::vector<double> levels(r.level.begin(), r.level.end());
    std::printf("[measured] AR(1) phi = %.2f, N = %ld, M = %d: mean blocking SE / exact = %.4f, %.0f%% of series within "
                "10%%, mean chosen level %.2f, plateau in %.0f%%\n",
                phi, n, m, se_ratio, 100 * within, mean(levels), 100 * mean(r.plateau));
    std::printf("[measured] AR(1) phi = %.2f: mean tau_int = %.5f tau (exact %.5f), fixed 10-block mean SE / exact = %.4f\n",
                phi, mean(r.tau), tau_exact, fixed_ratio);
    EXPECT_CLOSE_REL(mean(r.se), exact, 0.10);
    EXPECT_GE(within, 0.90);
    EXPECT_CLOSE_REL(mean(r.tau), tau_exact, 0.10);
    EXPECT_GE(mean(r.plateau), 0.95);
    EXPECT_CLOSE_REL(mean(r.se_fixed), exact, 0.096);
  }
}

TEST(Blocking, FixedBlocksShorterThanTheCorrelationAreBiasedLowAndBlockingIsNot) {
  // phi = 0.99 (tau_int = 99.5 samples) with the fixed estimate on 1024 blocks of 128 samples: block
  // means are far from independent, and the estimate's expectation is known in closed form,
  // E[SE_fixed^2] = (V_128 - V_N) / (1024 - 1) with V_n the variance of an n-sample mean, i.e. 0.66 of the
  // exact SE. Its mean over 100 series scatters by ~0.3% (1024 blocks): 3% tolerance. The blocking
  // analysis (B = 2048 or 4096, 64 or 32 blocks: one series scatters by 9-13% and is biased low by 1-3%,
  // more where the criterion stops at the smaller B) must get the exact SE within 10% on average
  // (its mean scatters by ~1.1%).
  const long n = 1L << 17;
  const int m = 100;
  const double phi = 0.99;
  const Ar1Run r = run_ar1(phi, n, m, 1024, 3000, kDt);
  const double exact = std::sqrt(ar1_var_of_mean(phi, static_cast<double>(n)));
  const double fixed_expected =
      std::sqrt((ar1_var_of_mean(phi, 128.0) - ar1_var_of_mean(phi, static_cast<double>(n))) / 1023.0);
  std::printf("[measured] AR(1) phi = 0.99, N = 2^17: fixed 1024-block mean SE / exact = %.4f (closed form %.4f); "
              "blocking mean SE / exact = %.4f\n",
              mean(r.se_fixed) / exact, fixed_expected / exact, mean(r.se) / exact);
  std::printf("[measured] AR(1) phi = 0.99: mean tau_int = %.3f tau (exact %.3f)\n", mean(r.tau),
              0.5 * (1.0 + phi) / (1.0 - phi) * kDt);
  EXPECT_LT(fixed_expected / exact, 0.7);  // the closed form: provably low
  EXPECT_CLOSE_REL(mean(r.se_fixed), fixed_expected, 0.03);
  EXPECT_CLOSE_REL(mean(r.se), exact, 0.10);
  EXPECT_GT(mean(r.se) / mean(r.se_fixed), 1.3);  // the blocking analysis is what removes the bias
}

TEST(Blocking, WhiteNoiseHasUnitInefficiency) {
  // Independent samples: g = 1, tau_int = dt / 2. B^3 > 2 N = 131072 gives B = 64 (1024 blocks): g of one
  // series scatters by 2/sqrt(2 * 1023) = 4.4%, the mean of 100 by 0.44%: 3% is ~7 sigma. The criterion
  // fails at B = 64 only if g > sqrt(2) (9 sigma): every series has its plateau.
  const Ar1Run r = run_ar1(0.0, 1L << 16, 100, 16, 4000, kDt);
  std::printf("[measured] white noise, N = 2^16, M = 100: mean g = %.4f, mean tau_int = %.5f tau (dt/2 = %.5f)\n",
              mean(r.g), mean(r.tau), 0.5 * kDt);
  EXPECT_CLOSE_REL(mean(r.g), 1.0, 0.03);
  EXPECT_CLOSE_REL(mean(r.tau), 0.5 * kDt, 0.03);
  EXPECT_EQ(mean(r.plateau), 1.0);
  EXPECT_CLOSE_REL(mean(r.se), std::sqrt(1.0 / 65536.0), 0.03);
}

TEST(Blocking, RatioWithVaryingDenominatorMatchesTheSpreadOfIndependentRuns) {
  // Like an omega bin: per sample 0 to 4 "grains" (none: an empty sample, N = D = 0), each with weight
  // w in [0.5, 1.5] (m r^2) and value q_t + 0.2 e (q_t = 1 + 0.3 y_t, y an AR(1) with phi = 0.8 shared
  // by the bin's grains, e independent); N = sum w (q + 0.2 e), D = sum w. The estimate sum N / sum D
  // is unbiased (E = 1), so its true standard error is the RMS deviation from 1 over independent runs.
  // M = 2000 runs of 4096 samples: that RMS scatters by 1/sqrt(2 M) = 1.6%; the mean blocking SE (at
  // B = 64 or 128, 32-64 blocks: 9-13% per run, 0.3% for the mean) is biased low by 2-3% (the blocks'
  // residual correlation, and the criterion stopping at the smaller B where SE_k came out low). 8% is
  // the bias plus > 3 sigma of the comparison.
  const int m = 2000;
  const long n = 4096;
  measure::BlockRatio acc(static_cast<std::size_t>(m));
  std::vector<Gauss> noise;
  std::vector<Rng> counts;
  for (int k = 0; k < m; ++k) noise.emplace_back(5000 + k), counts.emplace_back(9000 + k);
  std::vector<double> y(static_cast<std::size_t>(m));
  const double phi = 0.8;
  for (long t = 0; t < n; ++t) {
    for (std::size_t b = 0; b < y.size(); ++b) {
      y[b] = t == 0 ? noise[b].next() / std::sqrt(1.0 - phi * phi) : phi * y[b] + noise[b].next();
      const double q = 1.0 + 0.3 * y[b];
      const int grains = static_cast<int>(counts[b].uniform() * 5.0);
      for (int i = 0; i < grains; ++i) {
        const double w = counts[b].uniform(0.5, 1.5);
        acc.add(b, w * (q + 0.2 * noise[b].next()), w);
      }
    }
    acc.end_sample();
    if ((t + 1) % (n / 8) == 0) acc.end_block();
  }
  const auto res = acc.result();
  double ms = 0.0;
  for (double r : res.mean) ms += (r - 1.0) * (r - 1.0);
  const double empirical = std::sqrt(ms / m);
  const double blocking = mean(res.error);
  std::printf("[measured] ratio with varying denominator (M = %d, N = %ld): mean blocking SE %.5f, RMS spread of the "
              "estimates %.5f (ratio %.4f); mean fixed 8-block SE %.5f; plateau in %.1f%%\n",
              m, n, blocking, empirical, blocking / empirical, mean(res.error_fixed), 100 * mean(res.plateau));
  EXPECT_CLOSE_REL(blocking, empirical, 0.08);
}

// The standard errors of an offline reblocking, computed directly: pairs summed level by level (an odd
// last block dropped), R_k and the residuals in two passes.
std::vector<double> offline_blocking(std::vector<double> num, std::vector<double> den) {
  std::vector<double> se;
  while (num.size() >= 2) {
    const double n = static_cast<double>(num.size());
    double sn = 0.0, sd = 0.0;
    for (std::size_t j = 0; j < num.size(); ++j) sn += num[j], sd += den[j];
    const double r = sn / sd;
    double sy2 = 0.0;
    for (std::size_t j = 0; j < num.size(); ++j) sy2 += (num[j] - r * den[j]) * (num[j] - r * den[j]);
    se.push_back(std::sqrt(sy2 / (n * (n - 1.0))) * n / std::fabs(sd));
    std::vector<double> n2, d2;
    for (std::size_t j = 0; j + 1 < num.size(); j += 2) n2.push_back(num[j] + num[j + 1]), d2.push_back(den[j] + den[j + 1]);
    num = n2, den = d2;
  }
  return se;
}

TEST(Blocking, OnlineTreeMatchesAnOfflineReblocking) {
  // 1000 samples (not a power of two: odd block counts on the way up), denominators varying and
  // sometimes zero (empty samples), a mean far from zero (the shifted moments must not lose digits):
  // every level's SE equals the direct two-pass computation to round-off.
  Rng rng(77);
  measure::BlockRatio acc(2);
  std::vector<double> num, den;
  for (int t = 0; t < 1000; ++t) {
    const double d = rng.uniform() < 0.2 ? 0.0 : rng.uniform(0.5, 2.0);
    const double n = d * (3.0 + 0.01 * rng.uniform(-1.0, 1.0));
    num.push_back(n), den.push_back(d);
    acc.add(0, n, d);
    acc.add(1, 0.5 * n, d);  // the other bin: just to have two
    acc.end_sample();
  }
  const auto online = acc.blocking().level_errors(0);
  const auto offline = offline_blocking(num, den);
  ASSERT_EQ(online.size(), offline.size());
  ASSERT_EQ(online.size(), 9u);  // 1000 >> 8 = 3 >= 2 blocks, 1000 >> 9 = 1
  for (std::size_t k = 0; k < online.size(); ++k) EXPECT_CLOSE_REL(online[k], offline[k], 1e-9) << "level " << k;
}

TEST(Blocking, FewerThanFourSamplesGiveNoBlockingEstimate) {
  measure::BlockRatio acc(1);
  for (int t = 0; t < 3; ++t) {
    acc.add(0, t, 1.0);
    acc.end_sample();
    acc.end_block();
  }
  const auto res = acc.result();
  EXPECT_DOUBLE_EQ(res.mean[0], 1.0);
  EXPECT_TRUE(std::isnan(res.error[0]));
  EXPECT_TRUE(std::isfinite(res.error_fixed[0]));
  EXPECT_EQ(res.plateau[0], 0.0);
}

TEST(Blocking, RestoredStateContinuesBitForBit) {
  // A state taken after 333 samples (mid fixed block, odd counts at several levels) and restored into a
  // fresh accumulator continues to the same bits as the uninterrupted one, with the same data.
  const auto feed = [](measure::BlockRatio& acc, Rng& rng, int from, int to) {
    for (int t = from; t < to; ++t) {
      for (int i = 0; i < 5; ++i) {
        const std::size_t b = static_cast<std::size_t>(rng.uniform() * 3.0);
        const double d = rng.uniform(0.1, 1.0);
        acc.add(b, d * rng.uniform(-1.0, 1.0), d);
      }
      acc.end_sample();
      if ((t + 1) % 100 == 0) acc.end_block();
    }
  };
  Rng rng_a(123), rng_b(123);
  measure::BlockRatio a(3);
  feed(a, rng_a, 0, 333);
  const measure::BlockRatio::State saved = a.state();
  feed(a, rng_a, 333, 1000);

  measure::BlockRatio b(3);
  feed(b, rng_b, 0, 333);  // the same random stream up to the checkpoint, then
  measure::BlockRatio resumed(3);
  resumed.restore(saved);
  feed(resumed, rng_b, 333, 1000);

  const auto ra = a.result(), rr = resumed.result();
  using test::same_bits;
  EXPECT_TRUE(same_bits(ra.mean, rr.mean));
  EXPECT_TRUE(same_bits(ra.error, rr.error));
  EXPECT_TRUE(same_bits(ra.error_fixed, rr.error_fixed));
  EXPECT_TRUE(same_bits(ra.inefficiency, rr.inefficiency));
  EXPECT_TRUE(same_bits(ra.plateau, rr.plateau));
  const auto sa = a.state().blocking, sr = resumed.state().blocking;
  EXPECT_EQ(sa.samples, 1000);
  EXPECT_EQ(sr.samples, 1000);
  for (auto member : {&measure::BlockingTree::State::pending_num, &measure::BlockingTree::State::pending_den,
                      &measure::BlockingTree::State::sum_d, &measure::BlockingTree::State::sum_y,
                      &measure::BlockingTree::State::sum_yy, &measure::BlockingTree::State::sum_yd,
                      &measure::BlockingTree::State::sum_dd, &measure::BlockingTree::State::shift})
    EXPECT_TRUE(same_bits(sa.*member, sr.*member));

  // A state of another shape is refused.
  measure::BlockRatio other(4);
  EXPECT_THROW(other.restore(saved), std::invalid_argument);
  measure::BlockRatio::State bad = saved;
  bad.blocking.samples += 1024;  // one more level than its arrays hold
  EXPECT_THROW(resumed.restore(bad), std::invalid_argument);
}

}  // namespace
}  // namespace dem
