// The source revision this binary was built from (git describe, "-dirty" if modified).
#pragma once

namespace dem {
const char* code_revision();
// The figure pipeline's revision: a SHA-256 over the relative paths and contents of figures/**/*.{cpp,hpp,gp,cmake},
// so it changes exactly when the drawing code does (`shear3d plan` writes it to RESULTS/figures.rev).
const char* figures_revision();
}
