// The source revision this binary was built from (git describe, "-dirty" if modified).
#pragma once

namespace dem {
const char* code_revision();
}
