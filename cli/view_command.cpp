#include "cli/view_command.hpp"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "io/grain_frame.hpp"
#include "io/h5_file.hpp"
#include "view/state_view.hpp"

namespace dem::app {

namespace {

namespace fs = std::filesystem;

// The grains' file: RUN itself, or a run directory's final.h5 (else its state.h5).
fs::path state_file(const fs::path& run) {
  if (fs::is_directory(run)) {
    for (const char* name : {"final.h5", "state.h5"})
      if (fs::exists(run / name)) return run / name;
    throw InputError(run.string() + ": no final.h5 or state.h5 (is it a finished run directory?)");
  }
  if (!fs::exists(run)) throw InputError(run.string() + ": no such run directory or file");
  return run;
}

}  // namespace

int view_command(const ViewArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  if (a.width < 64 || a.height < 64 || a.width > 8192 || a.height > 8192)
    throw InputError(fmt::format("--width and --height must be within 64..8192 pixels, not {} x {}", a.width, a.height));
  const fs::path file = state_file(a.run);
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  view::StateViewInput in;
  in.source = file.string();
  try {
    in.grains = io::read_grain_frame(file);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("cannot read the grains: ") + e.what());
  }
  const fs::path run_h5 = dir / "run.h5";
  if (!fs::exists(run_h5)) throw InputError(run_h5.string() + ": missing; view needs the run file for Omega, R_s and H");
  try {
    const io::H5File f = io::H5File::open_read(run_h5);
    in.omega_drive = f.read_attribute_double("/parameters", "omega");
    in.split_radius = f.read_attribute_double("/parameters", "split_radius");
    in.fill_height = f.read_attribute_double("/parameters", "fill_height");
    in.run_id = f.has_attribute("/", "run_id") ? f.read_attribute_string("/", "run_id") : "?";
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("cannot read the run file: ") + e.what());
  }
  view::StateViewOptions options;
  options.out = a.out.empty() ? dir / "view.png" : fs::path(a.out);
  options.width = a.width, options.height = a.height;
  view::draw_state_view(in, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("wrote {} ({} grains, {:.1f} s)\n", options.out.string(), in.grains.size(), wall);
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
