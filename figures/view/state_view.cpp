#include "view/state_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/revision.hpp"
#include "plot/gnuplot.hpp"
#include "plot/gnuplot_scripts.hpp"
#include "plot/gnuplot_variables.hpp"
#include "plot/png_text.hpp"
#include "render/grain_scene.hpp"

namespace dem::view {

namespace {

namespace fs = std::filesystem;

const render::Rgba kDisk{176, 176, 176, 255};  // frozen_rotating
const render::Rgba kRing{88, 88, 88, 255};     // frozen_static
const render::Rgba kBackground{255, 255, 255, 255};

render::Rgba palette_colour(double v) {
  const auto& stops = omega_palette();
  v = std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0);
  std::size_t k = 1;
  while (k + 1 < stops.size() && stops[k].at < v) ++k;
  const PaletteStop &a = stops[k - 1], &b = stops[k];
  const double f = (v - a.at) / (b.at - a.at);
  const auto mix = [f](unsigned p, unsigned q) { return static_cast<std::uint8_t>(std::lround(p + f * (static_cast<double>(q) - p))); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 255};
}

std::string hex(unsigned r, unsigned g, unsigned b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

// Text that gnuplot's enhanced mode prints as is (a path's _ and ^ are not sub- and superscripts).
std::string enhanced_literal(const std::string& s) {
  std::string out;
  for (const char c : s) out += (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') ? std::string("\\") + c : std::string(1, c);
  return out;
}

// In front of the cut face (the plane y = 0, seen from -y) and `elevation` above it, far enough that
// the cell's width and the visible depth both fit the view with a margin.
render::SceneCamera camera_for(double r_out, double z_lo, double z_hi, int width, int height) {
  const double pi = 3.14159265358979323846;
  const double elevation = 28.0 * pi / 180.0;
  render::SceneCamera c;
  c.fov_y_deg = 26.0;
  const double half_y = std::tan(c.fov_y_deg * pi / 360.0), half_x = half_y * width / height;
  const double half_h = 0.5 * ((z_hi - z_lo) * std::cos(elevation) + r_out * std::sin(elevation));
  // The cut face (y = 0, through the target) is the nearest part of what is drawn.
  const double distance = 1.04 * std::max(r_out / half_x, half_h / half_y);
  const double z_mid = 0.5 * (z_lo + z_hi) + 0.25 * r_out * std::sin(elevation);
  c.target = {0.0, 0.0, z_mid};
  c.eye = {0.0, -distance * std::cos(elevation), z_mid + distance * std::sin(elevation)};
  c.near = 0.2 * distance;
  c.far = 3.0 * distance;
  return c;
}

}  // namespace

// viridis (van der Walt and Smith, matplotlib 2015) at nine fractions: perceptually uniform and readable
// by colour-blind viewers, as the figures' Okabe-Ito series colours are.
const std::vector<PaletteStop>& omega_palette() {
  static const std::vector<PaletteStop> stops{{0.0, 0x44, 0x01, 0x54},   {0.125, 0x47, 0x2d, 0x7b}, {0.25, 0x3b, 0x52, 0x8b},
                                              {0.375, 0x2c, 0x72, 0x8e}, {0.5, 0x21, 0x91, 0x8c},   {0.625, 0x28, 0xae, 0x80},
                                              {0.75, 0x5e, 0xc9, 0x62},  {0.875, 0xad, 0xdc, 0x30}, {1.0, 0xfd, 0xe7, 0x25}};
  return stops;
}

void draw_state_view(const StateViewInput& in, const StateViewOptions& options) {
  const io::GrainFrame& g = in.grains;
  if (g.size() == 0) throw std::runtime_error(in.source + ": no grains to draw");
  if (!(in.omega_drive > 0.0)) throw std::runtime_error(in.source + ": the disk's Omega must be > 0 to colour by omega/Omega");
  std::vector<render::SceneGrain> scene;
  double r_out = 0.0, z_lo = INFINITY, z_hi = -INFINITY;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double r2 = g.x[i] * g.x[i] + g.y[i] * g.y[i];
    r_out = std::max(r_out, std::sqrt(r2) + g.radius[i]);
    z_lo = std::min(z_lo, g.z[i] - g.radius[i]), z_hi = std::max(z_hi, g.z[i] + g.radius[i]);
    if (g.y[i] < 0.0) continue;  // the cut-away half
    render::Rgba c;
    if (g.family[i] == 1) c = kDisk;
    else if (g.family[i] == 2) c = kRing;
    else c = palette_colour(r2 > 0.0 ? (g.x[i] * g.vy[i] - g.y[i] * g.vx[i]) / r2 / in.omega_drive : NAN);  // omega = v_theta / r
    scene.push_back({static_cast<float>(g.x[i]), static_cast<float>(g.y[i]), static_cast<float>(g.z[i]),
                     static_cast<float>(g.radius[i]), c});
  }
  // The rendering fills the plot area of view.gp (x 0.01..0.87, y 0.08..0.90 of the picture).
  const int scene_w = std::max(16, static_cast<int>(0.86 * options.width)), scene_h = std::max(16, static_cast<int>(0.82 * options.height));
  const render::SceneCamera camera = camera_for(r_out, z_lo, z_hi, scene_w, scene_h);
  const std::vector<std::uint8_t> pixels =
      render::draw_grains(scene, camera, scene_w, scene_h, kBackground, render::sphere_detail_for(scene.size()));

  const fs::path out = options.out;
  fs::path scene_png = out, script = out;
  scene_png.replace_extension(".scene.png");
  script.replace_extension(".gp");
  io::write_png_rgba(scene_png, scene_w, scene_h, pixels);

  plot::GnuplotVariables vars;
  vars.string("scene", scene_png.string());
  vars.number("scene_w", scene_w);
  vars.number("scene_h", scene_h);
  char title[256];
  std::snprintf(title, sizeof title, "run %s: H = %.3g d = %.3g R_s, R_s = %.3g d, %zu grains", in.run_id.c_str(), in.fill_height,
                in.fill_height / in.split_radius, in.split_radius, g.size());
  vars.string("title_text", title);
  vars.string("caption", "final state of " + enhanced_literal(in.source) + "; grain colour ω/Ω = v_{θ} / (r Ω)");
  std::vector<double> stop_at;
  std::vector<std::string> stop_colour;
  for (const auto& stop : omega_palette()) stop_at.push_back(stop.at), stop_colour.push_back(hex(stop.r, stop.g, stop.b));
  vars.numbers("stop_at", stop_at);
  vars.strings("stop_colour", stop_colour);
  vars.string("disk_colour", hex(kDisk.r, kDisk.g, kDisk.b));
  vars.string("ring_colour", hex(kRing.r, kRing.g, kRing.b));
  const std::string body = std::string("# shear3d view, drawn by shear3d ") + code_revision() + " (figures/view/view.gp after figures/plot/style.gp)\n" +
                           vars.text + "\n" + std::string(plot::gnuplot_script("style")) + "\n" + std::string(plot::gnuplot_script("view"));
  io::run_gnuplot(script, body,
                  {{"pngcairo size " + std::to_string(options.width) + "," + std::to_string(options.height) + " font 'DejaVu Sans,16'", out}});
  io::add_png_text(out, {{"Title", std::string("shear3d view: ") + title}, {"Software", std::string("shear3d ") + code_revision()}, {"Source", in.source}});
}

}  // namespace dem::view
