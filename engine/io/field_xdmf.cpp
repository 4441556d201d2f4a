#include "io/field_xdmf.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/h5_file.hpp"
#include "io/text_file.hpp"
#include "io/xml_text.hpp"

namespace dem::io {

namespace {

namespace fs = std::filesystem;

// The [n_h][n_r] datasets of /field (io/run_file.hpp), in the order ParaView lists them.
const std::vector<std::string> kFields{"omega", "omega_err", "omega_err_fixed", "omega_tau_int", "omega_plateau", "count",
                                       "packing_fraction"};

std::string hdf_item(const std::string& file, const std::string& dataset, const std::string& dims) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + file + ":" + dataset +
         "</DataItem>";
}

}  // namespace

fs::path field_xdmf_path(const fs::path& run_h5) {
  fs::path p = run_h5;
  p += ".xdmf";
  return p;
}

fs::path write_field_xdmf(const fs::path& run_h5) {
  const H5File f = H5File::open_read(run_h5);
  const auto fail = [&](const std::string& why) { throw std::runtime_error(run_h5.string() + ": " + why); };
  if (!f.exists("/bins/r_edges") || !f.exists("/bins/h_edges") || !f.exists("/field/omega")) fail("no /bins edges or /field/omega");
  const auto r_dims = f.dims("/bins/r_edges"), h_dims = f.dims("/bins/h_edges");
  if (r_dims.size() != 1 || h_dims.size() != 1 || r_dims[0] < 2 || h_dims[0] < 2) fail("/bins edges are not 1-D with >= 2 edges");
  const std::size_t n_r = r_dims[0] - 1, n_h = h_dims[0] - 1;
  const std::string cells = std::to_string(n_h) + " " + std::to_string(n_r);
  if (f.dims("/field/omega") != std::vector<std::size_t>{n_h, n_r}) fail("/field/omega is not [n_h][n_r] = [" + cells + "]");
  const double omega_drive = f.has_attribute("/parameters", "omega") ? f.read_attribute_double("/parameters", "omega") : 0.0;

  const std::string file = xml_escape(run_h5.filename().string());
  const std::string in = "        ";
  std::ostringstream o;
  o << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
    << "    <!-- the time-averaged (r, h) fields of " << file << " (x = r, y = h from the top of the bottom layer, d); "
    << "open with ParaView's \"XDMF Reader\" -->\n"
    << "    <Grid Name=\"field\" GridType=\"Uniform\">\n"
    << "      <Topology TopologyType=\"2DRectMesh\" Dimensions=\"" << n_h + 1 << " " << n_r + 1 << "\"/>\n"
    << "      <Geometry GeometryType=\"VXVY\">\n"
    << in << hdf_item(file, "/bins/r_edges", std::to_string(n_r + 1)) << "\n"
    << in << hdf_item(file, "/bins/h_edges", std::to_string(n_h + 1)) << "\n"
    << "      </Geometry>\n";
  for (const auto& name : kFields) {
    const std::string path = "/field/" + name;
    if (!f.exists(path)) continue;
    if (f.dims(path) != std::vector<std::size_t>{n_h, n_r}) fail(path + " is not [n_h][n_r] = [" + cells + "]");
    o << "      <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
      << in << hdf_item(file, path, cells) << "\n"
      << "      </Attribute>\n";
  }
  // omega / Omega, evaluated by the reader from /field/omega: no second copy of the field.
  if (omega_drive > 0.0)
    o << "      <Attribute Name=\"omega_over_Omega\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
      << in << "<DataItem ItemType=\"Function\" Function=\"$0 / " << xml_number(omega_drive) << "\" Dimensions=\"" << cells
      << "\">\n"
      << in << "  " << hdf_item(file, "/field/omega", cells) << "\n"
      << in << "</DataItem>\n"
      << "      </Attribute>\n";
  o << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  const fs::path out = field_xdmf_path(run_h5);
  write_text_atomically(out, o.str());
  return out;
}

}  // namespace dem::io
