// The claims table: each claim of Cheng et al. (2006) about the shear profiles, the paper's value, ours
// with its uncertainty, and whether it holds at this preset. Writes RESULTS/summary.json (with a
// `claims` list) and RESULTS/REPORT.md, from the pooled ensembles (RESULTS/ensemble/*.json) and the
// Fig. 5 fit (fig5_fit.json). A claim is judged on the ensemble: the means over realisations with their
// standard errors (the realisations' spread). The same test is also applied to each realisation alone,
// with its own within-run errors, and the report says in how many it held. Below the claims, a table of
// how far one run's error bars understate the spread between realisations.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "analysis/ensemble.hpp"
#include "analysis/least_squares.hpp"
#include "report/claims_report.hpp"
#include "report/steady_runs.hpp"
#include "pipeline/json_numbers.hpp"
#include "core/error.hpp"
#include "core/revision.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace fs = std::filesystem;

namespace {

// A value and the error it is judged with.
struct Value {
  double v = NAN, e = NAN;
};

// One fill height as one view sees it: the ensemble (means, standard errors) or one realisation
// (its values, its within-run errors).
struct HeightNumbers {
  double h = 0;
  Value A, rc, w, a, sigma;
  bool axial_decays = false, axial_known = false;  // known: there was an axial profile to judge
};

struct View {
  std::vector<HeightNumbers> heights;
  Value h_star;
};

// Weighted straight line y = p0 + p1 x: slope and its error; none (NaN) if the fit did not converge,
// e.g. heights too few or too alike to determine a slope (rank deficient).
Value slope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& e) {
  if (x.size() < 3) return {};
  const auto f = analysis::fit_least_squares([](double v, const std::vector<double>& p) { return p[0] + p[1] * v; }, x, y, e,
                                             {y.front(), 0.0});
  if (!f.converged) return {};
  return {f.params[1], f.errors[1]};
}

struct Claim {
  std::string text, paper, ours, how;
  bool holds = false;
  Value value;  // the claim's number and its error
};

// The six claims, judged on one view. "Below" and "above" H* are judged against the view's own H* (the
// paper's H* (fig5.toml [paper]) if there is none), with a margin of 0.05 R_s on either side: the claims are about the
// two regimes, the value of H* is a claim of its own (3).
// The paper's reference values: experiments/fig5.toml [paper], through RESULTS/fig5/plan.json.
struct Paper {
  double h_star = NAN, h_star_err = NAN, sigma = NAN;
};

std::vector<Claim> judge(const View& view, const Paper& paper) {
  std::vector<Claim> claims;
  const double h_star = std::isfinite(view.h_star.v) ? view.h_star.v : paper.h_star;
  const double below_h = h_star - 0.05, above_h = h_star + 0.05;
  const auto& runs = view.heights;
  // 1. a core co-rotating with the disk below H*
  {
    Value lowest{INFINITY, NAN};
    int n = 0;
    for (const auto& r : runs)
      if (r.h <= below_h && std::isfinite(r.A.v)) {
        if (r.A.v < lowest.v) lowest = r.A;
        ++n;
      }
    claims.push_back({"below H*, the centre of the surface turns with the disk (omega_0 = Omega)", "omega_0/Omega = 1",
                      n ? fmt::format("lowest erf amplitude {:.3f} +- {:.3f} over {} heights with H <= {:.2f} R_s", lowest.v, lowest.e, n, below_h)
                        : "no run",
                      "all erf amplitudes >= 0.9 for H <= H* - 0.05 R_s", n > 0 && lowest.v >= 0.9, n ? lowest : Value{}});
  }
  // 2. d omega / dh at r = 0: zero below H*, non-zero above
  {
    int below = 0, flat = 0, above = 0, decaying = 0;
    Value highest_a{-INFINITY, NAN};
    for (const auto& r : runs) {
      if (r.h <= below_h && r.axial_known) ++below, flat += !r.axial_decays;
      if (r.h >= above_h) {
        ++above, decaying += std::isfinite(r.a.v) && r.a.v < 0.9;
        if (std::isfinite(r.a.v) && r.a.v > highest_a.v) highest_a = r.a;
      }
    }
    claims.push_back({"d omega/dh on the axis is zero below H* and non-zero above", "zero below, non-zero above",
                      fmt::format("{}/{} heights with H <= {:.2f} R_s flat on the axis (omega(h) >= 0.9 Omega); {}/{} with "
                                  "H >= {:.2f} R_s decaying (a < 0.9; highest a {:.3f} +- {:.3f})",
                                  flat, below, below_h, decaying, above, above_h, highest_a.v, highest_a.e),
                      "axial profile: no point below 0.9 Omega (flat) vs a gaussian fit with offset a < 0.9",
                      below > 0 && above > 0 && flat == below && decaying == above,
                      std::isfinite(highest_a.v) ? highest_a : Value{}});
  }
  // 3. H* from the offsets
  claims.push_back({"onset of axial shear H*", fmt::format("{:.2f} +- {:.2f} R_s", paper.h_star, paper.h_star_err),
                    std::isfinite(view.h_star.e) ? fmt::format("{:.3f} +- {:.3f} R_s (fit of a = min(1, exp(-(H - H*)/lambda)))", view.h_star.v, view.h_star.e)
                                                 : "no fit",
                    "within 2 combined standard errors",
                    std::isfinite(view.h_star.e) && std::fabs(view.h_star.v - paper.h_star) <= 2.0 * std::hypot(view.h_star.e, paper.h_star_err), view.h_star});
  // 4. sigma ~ the paper's sigma, independent of H
  {
    std::vector<double> x, y, e;
    for (const auto& r : runs)
      if (r.h >= above_h && std::isfinite(r.sigma.v)) x.push_back(r.h), y.push_back(r.sigma.v), e.push_back(std::max(r.sigma.e, 1e-4));
    double mean = 0.0, var = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) mean += y[i] / static_cast<double>(y.size()), var += e[i] * e[i];
    const Value mean_sigma{y.empty() ? NAN : mean, y.empty() ? NAN : std::sqrt(var) / static_cast<double>(y.size())};
    const Value b = slope(x, y, e);
    claims.push_back({fmt::format("axial width sigma ~ {:g} R_s, independent of H", paper.sigma), fmt::format("sigma = {:g} R_s", paper.sigma),
                      x.empty() ? "no fit"
                                : fmt::format("mean {:.3f} +- {:.3f} R_s over {} heights with H >= {:.2f} R_s; slope d sigma/dH = {:.3f} +- {:.3f}",
                                              mean_sigma.v, mean_sigma.e, x.size(), above_h, b.v, b.e),
                      fmt::format("mean within 0.04 of {:g} and a slope consistent with 0 (2 standard errors)", paper.sigma),
                      x.size() >= 3 && std::fabs(mean - paper.sigma) < 0.04 && std::fabs(b.v) < 2.0 * b.e, mean_sigma});
  }
  // 5. the radial width grows with H
  {
    std::vector<double> x, y, e;
    for (const auto& r : runs)
      if (std::isfinite(r.w.v)) x.push_back(r.h), y.push_back(r.w.v), e.push_back(std::max(r.w.e, 1e-3));
    const Value b = slope(x, y, e);
    claims.push_back({"the radial (surface) width grows with H", "grows",
                      std::isfinite(b.v) ? fmt::format("dW/dH = {:.3f} +- {:.3f} over {} heights", b.v, b.e, x.size()) : "no fit",
                      "weighted straight line, slope > 2 standard errors", std::isfinite(b.v) && b.v > 2.0 * b.e, b});
  }
  // 6. R_c approaches a non-zero value
  {
    Value rc;
    double h = 0;
    for (const auto& r : runs)
      if (r.h >= 0.85 && std::isfinite(r.rc.v) && r.h > h) rc = r.rc, h = r.h;
    claims.push_back({"for H > H*, R_c approaches a non-zero value (the band stays at the surface)", "R_c > 0",
                      std::isfinite(rc.v) ? fmt::format("R_c = {:.3f} +- {:.3f} R_s at H = {:.2f} R_s (tallest height with a good fit)", rc.v, rc.e, h)
                                          : "no good surface fit for H >= 0.85 R_s",
                      "R_c - 2 errors > 0.1 R_s", std::isfinite(rc.v) && rc.v - 2.0 * rc.e > 0.1, rc});
  }
  return claims;
}

// The ensemble's value of a quantity (mean, standard error; the within-run error where a single
// realisation leaves no spread), and realisation k's (value, within-run error).
Value ensemble_value(const nlohmann::json& q) {
  const double sem = number_or_nan(q.at("sem"));
  return {number_or_nan(q.at("mean")), std::isfinite(sem) ? sem : number_or_nan(q.at("within"))};
}
Value realisation_value(const nlohmann::json& q, std::size_t k) { return {number_at(q.at("values"), k), number_at(q.at("errors"), k)}; }

}  // namespace

int report_command(const std::string& plan_path) {
  const auto plan = nlohmann::json::parse(io::read_text(plan_path));
  const fs::path R = fs::path(plan_path).parent_path();  // this tree, wherever the plan was made
  const double rs = plan.at("split_radius").get<double>();
  const std::size_t realisations = plan.value("realisations", 1);
  std::vector<nlohmann::json> ensembles;
  for (const auto& h : plan.at("heights")) {
    const fs::path file = R / h.at("ensemble").get<std::string>();
    if (fs::exists(file)) ensembles.push_back(nlohmann::json::parse(io::read_text(file)));
  }
  // The paper's values, from the figure spec that draws them (experiments/fig5.toml [paper]).
  const fs::path fig5_plan = R / "fig5" / "plan.json";
  if (!fs::exists(fig5_plan)) throw std::runtime_error(fig5_plan.string() + ": missing (the report takes the paper's values from fig5's [paper])");
  const auto paper_json = nlohmann::json::parse(io::read_text(fig5_plan)).at("paper");
  const Paper paper{paper_json.at("H_star").get<double>(), paper_json.at("H_star_err").get<double>(), paper_json.at("sigma").get<double>()};
  nlohmann::json fit = nlohmann::json::object();
  if (fs::exists(R / "fig5_fit.json")) fit = nlohmann::json::parse(io::read_text(R / "fig5_fit.json"));

  // The ensemble view, and one view per realisation.
  View ensemble;
  std::vector<View> single(realisations);
  for (const auto& e : ensembles) {
    const auto& q = e.at("numbers");
    HeightNumbers n;
    n.h = e.at("H_over_Rs").get<double>();
    n.A = ensemble_value(q.at("amplitude")), n.rc = ensemble_value(q.at("R_c_over_Rs")), n.w = ensemble_value(q.at("W_over_Rs"));
    n.a = ensemble_value(q.at("a")), n.sigma = ensemble_value(q.at("sigma_over_Rs"));
    n.axial_known = e.at("axial_decay").at("known").get<int>() > 0;
    n.axial_decays = e.at("axial_decay").at("pooled").get<bool>();
    ensemble.heights.push_back(n);
    const std::size_t runs = e.at("runs").size();
    for (std::size_t k = 0; k < realisations && k < runs; ++k) {
      HeightNumbers m;
      m.h = n.h;
      m.A = realisation_value(q.at("amplitude"), k), m.rc = realisation_value(q.at("R_c_over_Rs"), k);
      m.w = realisation_value(q.at("W_over_Rs"), k), m.a = realisation_value(q.at("a"), k);
      m.sigma = realisation_value(q.at("sigma_over_Rs"), k);
      const auto& decay = e.at("axial_decay").at("values");
      m.axial_known = k < decay.size() && decay[k].is_boolean();
      m.axial_decays = m.axial_known && decay[k].get<bool>();
      single[k].heights.push_back(m);
    }
  }
  if (fit.contains("H_star_over_Rs")) ensemble.h_star = {fit.at("H_star_over_Rs").get<double>(), number_or_nan(fit.at("H_star_err"))};
  for (std::size_t k = 0; k < realisations; ++k)
    if (fit.contains("H_star_values")) single[k].h_star = {number_at(fit.at("H_star_values"), k), number_at(fit.at("H_star_errors"), k)};

  const auto claims = judge(ensemble, paper);
  std::vector<int> held_in(claims.size(), 0);
  for (const auto& view : single) {
    const auto c = judge(view, paper);
    for (std::size_t i = 0; i < c.size(); ++i) held_in[i] += c[i].holds;
  }
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < claims.size(); ++i) {
    const auto& c = claims[i];
    list.push_back({{"claim", c.text}, {"paper", c.paper}, {"ours", c.ours}, {"holds", c.holds}, {"how", c.how},
                    {"value", finite_or_null(c.value.v)}, {"standard_error", finite_or_null(c.value.e)}, {"n", realisations},
                    {"held_in", held_in[i]}, {"realisations", realisations}});
  }

  // How far one run's error bars understate the spread between realisations: per quantity, the median over
  // fill heights of (standard deviation over realisations) / (mean within-run error), with the blocking
  // analysis and with the fixed blocks used before it.
  struct RatioRow {
    const char* quantity;
    const char* label;
  };
  const RatioRow rows[] = {{"omega0_over_Omega", "omega_0 / Omega"}, {"amplitude", "erf amplitude A"}, {"R_c_over_Rs", "R_c (erf centre)"},
                           {"W_over_Rs", "W"}, {"a", "a"}, {"sigma_over_Rs", "sigma"}};
  nlohmann::json ratios = nlohmann::json::object();
  using analysis::median;
  std::string ratio_md;
  auto ratio_line = [&](const std::string& key, const std::string& label, std::vector<double> blocking, std::vector<double> fixed,
                        double spread_example) {
    const double mb = median(blocking), mf = median(fixed);
    ratios[key] = {{"spread_over_within", finite_or_null(mb)}, {"spread_over_within_fixed", finite_or_null(mf)}, {"heights", blocking.size()}};
    ratio_md += fmt::format("| {} | {} | {:.2f} | {:.2f} | {} |\n", label, blocking.size(), mf, mb,
                            std::isfinite(spread_example) ? fmt::format("{:.3g}", spread_example) : "-");
  };
  for (const auto& row : rows) {
    std::vector<double> blocking, fixed, sds;
    for (const auto& e : ensembles) {
      const auto& q = e.at("numbers").at(row.quantity);
      const double sd = number_or_nan(q.at("sd")), w = number_or_nan(q.at("within")), wf = number_or_nan(q.at("within_fixed"));
      if (std::isfinite(sd) && w > 0) blocking.push_back(sd / w), sds.push_back(sd);
      if (std::isfinite(sd) && wf > 0) fixed.push_back(sd / wf);
    }
    ratio_line(row.quantity, row.label, blocking, fixed, median(sds));
  }
  {
    const double sd = fit.contains("H_star_sd") ? number_or_nan(fit.at("H_star_sd")) : NAN;
    const double w = fit.contains("H_star_within") ? number_or_nan(fit.at("H_star_within")) : NAN;
    const double wf = fit.contains("H_star_within_fixed") ? number_or_nan(fit.at("H_star_within_fixed")) : NAN;
    ratio_line("H_star_over_Rs", "H*", std::isfinite(sd / w) ? std::vector<double>{sd / w} : std::vector<double>{},
               std::isfinite(sd / wf) ? std::vector<double>{sd / wf} : std::vector<double>{}, sd);
  }

  nlohmann::json summary = {{"preset", plan.at("preset")}, {"results", R.string()}, {"split_radius", rs},
                            {"code_revision", code_revision()}, {"realisations", realisations}, {"heights", ensembles.size()},
                            {"claims", list}, {"error_ratios", ratios}};
  // The claims the accuracy study judges (the friction one: its rows change mu): from the study on this
  // preset, results/accuracy[-<preset>]/accuracy.json beside this tree, if it has been made.
  const std::string preset_name = plan.at("preset").get<std::string>();
  const fs::path accuracy = R.parent_path() / (preset_name == "default" ? std::string("accuracy") : "accuracy-" + preset_name) / "accuracy.json";
  std::string accuracy_md = "\n## Claims the accuracy study judges\n\n";
  summary["accuracy_claims"] = nlohmann::json::array();
  if (fs::exists(accuracy)) {
    const auto acc = nlohmann::json::parse(io::read_text(accuracy));
    accuracy_md += "From `" + accuracy.string() + "` (`make accuracy" + (preset_name == "default" ? "" : " PRESET=" + preset_name) +
                   "`), whose rows vary one knob from this preset:\n\n| claim | verdict | test | detail |\n|---|---|---|---|\n";
    for (const auto& c : acc.at("claims")) {
      summary["accuracy_claims"].push_back(c);
      accuracy_md += fmt::format("| {} | **{}** | {} | {} |\n", c.at("claim").get<std::string>(), c.at("verdict").get<std::string>(),
                                 c.at("test").get<std::string>(), c.at("detail").get<std::string>().empty() ? "-" : c.at("detail").get<std::string>());
    }
  } else {
    accuracy_md += "The paper's \"changing the friction coefficients does not change the behaviour qualitatively\" is judged by the "
                   "accuracy study's friction rows: `make accuracy" + std::string(preset_name == "default" ? "" : " PRESET=" + preset_name) +
                   "` has not been run for this preset (" + accuracy.string() + ").\n";
  }
  const SteadyRuns steady = steady_runs(plan);
  summary["steady_state"] = steady.summary;
  io::write_text_atomically(R / "summary.json", summary.dump(2) + "\n");
  std::string md = fmt::format("# Claims of Cheng et al. (2006) at preset `{}` (R_s = {} d, {} fill heights x {} realisations, revision {})\n\n"
                               "Each claim is judged on the ensemble: means over the realisations, with their standard error "
                               "(spread / sqrt(n)) as the error. The same test applied to each realisation alone, with its own "
                               "within-run errors, gives the last column.\n\n"
                               "| claim | paper | ours (ensemble) | holds? | held in | test |\n|---|---|---|---|---|---|\n",
                               plan.at("preset").get<std::string>(), rs, ensembles.size(), realisations, code_revision());
  int held = 0;
  for (std::size_t i = 0; i < claims.size(); ++i) {
    const auto& c = claims[i];
    held += c.holds;
    md += fmt::format("| {} | {} | {} | {} | {} of {} | {} |\n", c.text, c.paper, c.ours, c.holds ? "yes" : "**no**", held_in[i],
                      realisations, c.how);
  }
  md += fmt::format("\n{} of {} claims hold on the ensemble at this preset. Figures: fig1.png ... fig5.png beside this file; the numbers "
                    "behind them in the CSV files and ensemble/*.json.\n\n", held, claims.size());
  md += "## One run's error bars against the spread between realisations\n\n"
        "Per quantity, the median over fill heights of (standard deviation over realisations) / (mean within-run error). "
        "1 means one run's error bar is honest about another realisation; the within-run error is from the blocking "
        "analysis, the 'fixed blocks' column from protocol.blocks equal blocks (the estimate before it).\n\n"
        "| quantity | heights | spread / within-run error, fixed blocks | spread / within-run error, blocking | median spread (s.d.) |\n"
        "|---|---|---|---|---|\n" + ratio_md + steady.markdown + accuracy_md;
  io::write_text_atomically(R / "REPORT.md", md);
  fmt::print("report: {} of {} claims hold on the ensemble of {} realisations -> {}\n", held, claims.size(), realisations,
             (R / "REPORT.md").string());
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
