#include "io/grain_frame.hpp"

#include <stdexcept>
#include <string>

#include "io/h5_file.hpp"

namespace dem::io {

namespace {

// Row `first + i` of an [.., 3] array into three columns.
void split3(const std::vector<double>& v, std::size_t first, std::size_t n, std::vector<double>& a, std::vector<double>& b,
            std::vector<double>& c) {
  a.resize(n), b.resize(n), c.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = v[3 * (first + i)], b[i] = v[3 * (first + i) + 1], c[i] = v[3 * (first + i) + 2];
  }
}

}  // namespace

GrainFrame read_grain_frame(const std::filesystem::path& path) {
  const H5File f = H5File::open_read(path);
  const auto fail = [&](const std::string& why) { throw std::runtime_error(path.string() + ": " + why); };
  GrainFrame g;
  if (f.exists("/h5md") && f.exists("/particles/all/position/value")) {
    const std::string all = "/particles/all";
    const auto x = f.read_doubles(all + "/position/value");
    const auto v = f.read_doubles(all + "/velocity/value");
    if (x.dims.size() != 3 || x.dims[2] != 3 || x.dims[0] == 0) fail(all + "/position/value is not [T >= 1][N][3]");
    if (v.dims != x.dims) fail(all + "/velocity/value and position/value differ in shape");
    const std::size_t n = x.dims[1], last = (x.dims[0] - 1) * n;
    split3(x.values, last, n, g.x, g.y, g.z);
    split3(v.values, last, n, g.vx, g.vy, g.vz);
    g.radius = f.read_doubles(all + "/radius").values;
    g.family = f.read_int64s(all + "/species").values;
  } else if (f.has_attribute("/", "format") && f.read_attribute_string("/", "format") == "shear3d-checkpoint") {
    const auto x = f.read_doubles("/particles/x");
    const auto v = f.read_doubles("/particles/v");
    if (x.dims.size() != 2 || x.dims[1] != 3 || v.dims != x.dims) fail("/particles/{x,v} are not both [N][3]");
    split3(x.values, 0, x.dims[0], g.x, g.y, g.z);
    split3(v.values, 0, x.dims[0], g.vx, g.vy, g.vz);
    g.radius = f.read_doubles("/particles/radius").values;
    g.family = f.read_int64s("/particles/family").values;
  } else {
    fail("neither an H5MD file nor a shear3d checkpoint");
  }
  if (g.radius.size() != g.size() || g.family.size() != g.size()) fail("positions, radii and families disagree in length");
  return g;
}

}  // namespace dem::io
