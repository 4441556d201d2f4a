// Figure regression. A reference is made from the same preset run with several seeds (each a study of
// study.realisations realisations, pooled): the seed mean of every pooled figure number that is finite
// in all seeds (per fill height the ensemble means of omega_0, the erf amplitude, R_c, W, a, sigma; and
// H*) with a tolerance of 8 x sd x sqrt(1 + 1/n) (n seeds, sd the spread of the seeds' ensemble means,
// at least 1e-3): another machine's trajectories act like a new seed, and (x - mean)/(sd sqrt(1 + 1/n)) follows Student's t with n - 1
// degrees of freedom, so with n = 5 one quantity fails by chance with probability 0.13% (about 2% for
// the ~18 quantities together); on this project's Debian 12 stack the results are bitwise the
// reference seed's. The seed-1 PNGs
// with a pixel threshold of 1.5x the largest fraction of pixels that differ between the seeds' images.
// A check compares a results tree with it: any number outside its tolerance, or any figure whose PNG
// differs in more pixels than the threshold, fails (exit 1) naming the figure and the quantity, and
// writes RESULTS/<figure>.diff.png (differing pixels in red).
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>

#include "regression/regression.hpp"
#include "core/error.hpp"
#include "plot/png_text.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace fs = std::filesystem;

namespace {

// figure -> quantity -> value, for one results tree; quantities are named "<key>@H=<H/R_s>".
using Numbers = std::map<std::string, std::map<std::string, double>>;

double mean_of(const nlohmann::json& ensemble, const char* quantity) {
  const auto& m = ensemble.at("numbers").at(quantity).at("mean");
  return m.is_number() ? m.get<double>() : NAN;
}

// The pooled numbers of a results tree: per fill height the ensemble means (RESULTS/ensemble/*.json),
// and H* of the Fig. 5 fit.
Numbers numbers_of(const fs::path& results) {
  const auto plan = nlohmann::json::parse(io::read_text(results / "plan.json"));
  Numbers n;
  for (const auto& h : plan.at("heights")) {
    // The ensembles of this tree (the plan's own path may point at another tree).
    const fs::path file = results / h.at("ensemble").get<std::string>();
    if (!fs::exists(file)) throw std::runtime_error(file.string() + " is missing: run the preset first");
    const auto e = nlohmann::json::parse(io::read_text(file));
    const std::string at = fmt::format("@H={:.2f}", h.at("H_over_Rs").get<double>());
    n["fig1"]["omega0" + at] = mean_of(e, "omega0_over_Omega");
    n["fig1"]["amplitude" + at] = mean_of(e, "amplitude");
    n["fig1"]["R_c_over_Rs" + at] = mean_of(e, "R_c_over_Rs");
    n["fig5"]["W_over_Rs" + at] = mean_of(e, "W_over_Rs");
    n["fig4"]["a" + at] = mean_of(e, "a");
    n["fig4"]["sigma_over_Rs" + at] = mean_of(e, "sigma_over_Rs");
  }
  if (fs::exists(results / "fig5_fit.json")) {
    const auto f = nlohmann::json::parse(io::read_text(results / "fig5_fit.json"));
    n["fig5"]["H_star_over_Rs"] = f.contains("H_star_over_Rs") ? f.at("H_star_over_Rs").get<double>() : NAN;
  }
  return n;
}

// Fraction of pixels whose largest channel difference exceeds 40 (of 255); optionally a diff image.
double pixel_difference(const fs::path& a, const fs::path& b, const fs::path* diff_out) {
  if (!fs::exists(a) || !fs::exists(b)) return 1.0;
  int wa = 0, ha = 0, wb = 0, hb = 0;
  const auto pa = io::read_png_rgba(a, &wa, &ha), pb = io::read_png_rgba(b, &wb, &hb);
  if (wa != wb || ha != hb) return 1.0;  // another size: every pixel counts as different (no diff image)
  std::vector<std::uint8_t> diff(pa.size());
  std::size_t differing = 0;
  for (std::size_t p = 0; p < pa.size(); p += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(pa[p + c]) - int(pb[p + c])));
    const bool d = m > 40;
    differing += d;
    const std::uint8_t grey = static_cast<std::uint8_t>(128 + pa[p] / 2);
    diff[p] = d ? 255 : grey, diff[p + 1] = d ? 0 : grey, diff[p + 2] = d ? 0 : grey, diff[p + 3] = 255;
  }
  if (diff_out) io::write_png_rgba(*diff_out, wa, ha, diff);
  return static_cast<double>(differing) / (static_cast<double>(pa.size()) / 4.0);
}

const std::vector<std::string> kFigures = {"fig1", "fig2", "fig3", "fig4", "fig5"};

}  // namespace

int make_reference_command(const std::vector<std::string>& seeds, const std::string& out_dir) {
  if (seeds.size() < 3) throw InputError("a reference needs the preset run with at least 3 seeds (the first is the reference)");
  std::vector<Numbers> all;
  for (const auto& s : seeds) all.push_back(numbers_of(s));
  nlohmann::json ref;
  ref["how"] = fmt::format("values: the mean over the seeds (first: {}) of numbers finite in all; tolerance: 8 x sd x sqrt(1 + 1/n) over {} seeds (>= 1e-3); "
                           "PNG threshold: 1.5 x the largest fraction of pixels differing between the seeds' figures",
                           seeds.front(), seeds.size());
  ref["seeds"] = seeds;
  for (const auto& [fig, quantities] : all.front())
    for (const auto& [q, v] : quantities) {
      double sum = 0, sum2 = 0;
      int n = 0;
      for (const auto& other : all) {
        const double x = other.at(fig).count(q) ? other.at(fig).at(q) : NAN;
        if (std::isfinite(x)) sum += x, sum2 += x * x, ++n;
      }
      // Only numbers every seed has: a fit that fails in one seed may fail on another machine too.
      if (!std::isfinite(v) || n != static_cast<int>(all.size())) continue;
      const double mean = sum / n, sd = std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1)));
      const double tolerance = std::max(8.0 * sd * std::sqrt(1.0 + 1.0 / n), 1e-3);
      ref["numbers"][fig][q] = {{"value", mean}, {"tolerance", tolerance}, {"seed_sd", sd}, {"seeds", n}, {"first_seed", v}};
    }
  fs::create_directories(out_dir);
  for (const auto& fig : kFigures) {
    double worst = 0.0;
    const fs::path first = fs::path(seeds.front()) / (fig + ".png");
    for (std::size_t k = 1; k < seeds.size(); ++k)
      worst = std::max(worst, pixel_difference(first, fs::path(seeds[k]) / (fig + ".png"), nullptr));
    ref["images"][fig] = {{"threshold", std::max(1.5 * worst, 0.002)}, {"seed_max_fraction", worst}};
    fs::copy_file(first, fs::path(out_dir) / (fig + ".png"), fs::copy_options::overwrite_existing);
  }
  io::write_text_atomically(fs::path(out_dir) / "reference.json", ref.dump(2) + "\n");
  fmt::print("reference written to {} ({} seeds)\n", out_dir, seeds.size());
  return static_cast<int>(ExitCode::ok);
}

int regress_command(const std::string& results, const std::string& reference_dir) {
  const auto ref = nlohmann::json::parse(io::read_text(fs::path(reference_dir) / "reference.json"));
  const Numbers got = numbers_of(results);
  nlohmann::json report;
  int failures = 0;
  for (const auto& [fig, quantities] : ref.at("numbers").items())
    for (const auto& [q, r] : quantities.items()) {
      const double want = r.at("value").get<double>(), tol = r.at("tolerance").get<double>();
      const double x = got.count(fig) && got.at(fig).count(q) ? got.at(fig).at(q) : NAN;
      const bool ok = std::isfinite(x) && std::fabs(x - want) <= tol;
      report["numbers"][fig][q] = {{"value", x}, {"reference", want}, {"tolerance", tol}, {"ok", ok}};
      if (!ok) {
        ++failures;
        fmt::print(stderr, "FAIL {}: {} = {} (reference {} +- {})\n", fig, q, x, want, tol);
      }
    }
  for (const auto& [fig, r] : ref.at("images").items()) {
    const fs::path diff = fs::path(results) / (fig + ".diff.png");
    fs::remove(diff);
    const double frac = pixel_difference(fs::path(reference_dir) / (fig + ".png"), fs::path(results) / (fig + ".png"), &diff);
    const double threshold = r.at("threshold").get<double>();
    const bool ok = frac <= threshold;
    report["images"][fig] = {{"differing_fraction", frac}, {"threshold", threshold}, {"ok", ok}};
    if (ok) fs::remove(diff);
    if (!ok)
      ++failures, fmt::print(stderr, "FAIL {}: {:.2f}% of the pixels differ (threshold {:.2f}%){}\n", fig, 100 * frac, 100 * threshold,
                             fs::exists(diff) ? "; see " + diff.string() : " (missing, or another size)");
  }
  io::write_text_atomically(fs::path(results) / "regression.json", report.dump(2) + "\n");
  fmt::print("figure regression against {}: {}\n", reference_dir, failures ? fmt::format("{} failures", failures) : "all within tolerance");
  return failures ? static_cast<int>(ExitCode::failure) : static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
