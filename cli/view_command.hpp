// shear3d view RUN [--out PNG] [--width W] [--height H]: the final state of a run as a picture
// (figures/view/state_view.hpp). RUN is a run directory (its final.h5, else state.h5) or one of those
// files; Omega, R_s, H and the run id come from run.h5 beside it.
#pragma once

#include <string>

namespace dem::app {

struct ViewArgs {
  std::string run;
  std::string out;  // default: <run directory>/view.png
  int width = 1600, height = 1000;
};

int view_command(const ViewArgs& a);

}  // namespace dem::app
