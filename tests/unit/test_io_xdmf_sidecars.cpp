// The XDMF sidecars ParaView opens: a run's final state (final.h5.xdmf, one H5MD frame) and its (r, h)
// fields (run.h5.xdmf). Parsed as XML (libxml2); every HDF DataItem must name a dataset that exists in
// the .h5 beside it with exactly the stated Dimensions, and the grid's declared sizes must match them.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/field_xdmf.hpp"
#include "io/h5_file.hpp"
#include "io/run_file.hpp"
#include "io/snapshot_writer.hpp"
#include "support/io_fixture.hpp"
#include "support/raw_hdf5.hpp"
#include "support/synthetic_run.hpp"

namespace {

namespace fs = std::filesystem;
using dem::test::IoTest;
using dem::test::Raw;
using dem::test::raw_dims;

std::string attr(xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return "";
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}
std::string text(xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}
bool named(xmlNode* n, const char* name) { return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0; }
std::vector<xmlNode*> children(xmlNode* n, const char* name) {
  std::vector<xmlNode*> out;
  for (xmlNode* c = n->children; c; c = c->next)
    if (named(c, name)) out.push_back(c);
  return out;
}
void all_named(xmlNode* n, const char* name, std::vector<xmlNode*>& out) {
  for (xmlNode* c = n->children; c; c = c->next) {
    if (named(c, name)) out.push_back(c);
    all_named(c, name, out);
  }
}
std::vector<hsize_t> dims_of(const std::string& s) {
  std::istringstream in(s);
  std::vector<hsize_t> d;
  for (hsize_t v; in >> v;) d.push_back(v);
  return d;
}

struct Xml {
  explicit Xml(const fs::path& p) : doc(xmlReadFile(p.c_str(), nullptr, XML_PARSE_NONET)) {}
  ~Xml() { if (doc) xmlFreeDoc(doc); }
  xmlNode* root() const { return xmlDocGetRootElement(doc); }
  xmlDocPtr doc;
};

// Every Format="HDF" DataItem: "file:/path" names a dataset of the file beside the sidecar whose shape
// is the item's Dimensions. Returns how many were checked.
int check_hdf_items(xmlNode* root, const fs::path& dir) {
  std::vector<xmlNode*> items;
  all_named(root, "DataItem", items);
  int checked = 0;
  for (xmlNode* item : items) {
    if (attr(item, "Format") != "HDF") continue;
    const std::string ref = text(item);
    const auto colon = ref.find(':');
    EXPECT_NE(colon, std::string::npos) << ref;
    if (colon == std::string::npos) continue;
    const fs::path file = dir / ref.substr(0, colon);
    const std::string dataset = ref.substr(colon + 1);
    Raw f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    EXPECT_GE(f.id, 0) << file;
    if (f.id < 0) continue;
    EXPECT_GT(H5Lexists(f.id, dataset.c_str(), H5P_DEFAULT), 0) << dataset;
    EXPECT_EQ(raw_dims(f.id, dataset.c_str()), dims_of(attr(item, "Dimensions"))) << dataset;
    ++checked;
  }
  return checked;
}

TEST_F(IoTest, FinalStateSidecarMatchesItsOneFrame) {
  dem::ParticleStore p;
  p.add({1, 0, 0}, {}, 0.5, dem::Family::frozen_rotating, 4);
  p.add({-3, 0, 0}, {}, 0.5, dem::Family::frozen_static, 1);
  p.add({0, 1, 2}, {0.1, 0, 0}, 0.45, dem::Family::mobile, 9);
  p.add({0, -2, 2}, {0, 0.2, 0}, 0.55, dem::Family::mobile, 3);
  const fs::path h5 = dir_ / "final.h5";
  {
    dem::io::H5mdSnapshotWriter w(h5, p, "shear3d", "test");
    w.append(p, 700, 0.35);
    w.close();
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Xml x(dem::io::H5mdSnapshotWriter::xdmf_path(h5));
  ASSERT_NE(x.doc, nullptr);
  std::vector<xmlNode*> grids, topologies, attributes;
  all_named(x.root(), "Grid", grids);
  all_named(x.root(), "Topology", topologies);
  all_named(x.root(), "Attribute", attributes);
  ASSERT_EQ(topologies.size(), 1u);  // one frame
  EXPECT_EQ(attr(topologies[0], "TopologyType"), "Polyvertex");
  EXPECT_EQ(attr(topologies[0], "NumberOfElements"), "4");
  std::vector<std::string> names;
  for (xmlNode* a : attributes) names.push_back(attr(a, "Name"));
  EXPECT_EQ(names, (std::vector<std::string>{"velocity", "angular_velocity", "radius", "species", "id"}));
  // position, velocity, angular_velocity (in HyperSlabs) and radius, species, id
  EXPECT_EQ(check_hdf_items(x.root(), dir_), 6);
  // A HyperSlab selects frame 0 of [1][4][3] as a 4 x 3 array.
  std::vector<xmlNode*> items;
  all_named(x.root(), "DataItem", items);
  for (xmlNode* item : items) {
    if (attr(item, "ItemType") == "HyperSlab") {
      EXPECT_EQ(dims_of(attr(item, "Dimensions")), (std::vector<hsize_t>{4, 3}));
    }
  }
}

TEST_F(IoTest, FieldSidecarIsARectilinearGridOfTheRunFilesFields) {
  auto r = dem::test::synthetic_result();
  r.config.omega = 0.02;
  const fs::path h5 = dir_ / "run.h5";
  dem::io::write_run_file(h5, r, dem::test::synthetic_meta());
  const fs::path xdmf = dem::io::write_field_xdmf(h5);
  EXPECT_EQ(xdmf, dir_ / "run.h5.xdmf");
  EXPECT_FALSE(has_temp_files());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Xml x(xdmf);
  ASSERT_NE(x.doc, nullptr);
  std::vector<xmlNode*> grids;
  all_named(x.root(), "Grid", grids);
  ASSERT_EQ(grids.size(), 1u);
  const auto topology = children(grids[0], "Topology");
  const auto geometry = children(grids[0], "Geometry");
  ASSERT_EQ(topology.size(), 1u);
  ASSERT_EQ(geometry.size(), 1u);
  const std::size_t nr = dem::test::kNr, nh = dem::test::kNh;
  EXPECT_EQ(attr(topology[0], "TopologyType"), "2DRectMesh");
  EXPECT_EQ(dims_of(attr(topology[0], "Dimensions")), (std::vector<hsize_t>{nh + 1, nr + 1}));  // slowest first: h, r
  EXPECT_EQ(attr(geometry[0], "GeometryType"), "VXVY");
  const auto axes = children(geometry[0], "DataItem");
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(text(axes[0]), "run.h5:/bins/r_edges");  // VX: the fastest index, r
  EXPECT_EQ(text(axes[1]), "run.h5:/bins/h_edges");
  std::vector<std::string> names;
  for (xmlNode* a : children(grids[0], "Attribute")) {
    names.push_back(attr(a, "Name"));
    EXPECT_EQ(attr(a, "Center"), "Cell");
    const auto item = children(a, "DataItem");
    ASSERT_EQ(item.size(), 1u);
    EXPECT_EQ(dims_of(attr(item[0], "Dimensions")), (std::vector<hsize_t>{nh, nr})) << names.back();
    if (names.back() == "omega_over_Omega") {
      EXPECT_EQ(attr(item[0], "ItemType"), "Function");
      EXPECT_EQ(attr(item[0], "Function"), "$0 / 0.02");
      const auto arg = children(item[0], "DataItem");
      ASSERT_EQ(arg.size(), 1u);
      EXPECT_EQ(text(arg[0]), "run.h5:/field/omega");
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"omega", "omega_err", "omega_err_fixed", "omega_tau_int", "omega_plateau", "count",
                                             "packing_fraction", "omega_over_Omega"}));
  // 2 edges + 7 fields + the Function's argument
  EXPECT_EQ(check_hdf_items(x.root(), dir_), 10);
}

TEST_F(IoTest, FieldSidecarRefusesAFileWithoutAField) {
  const fs::path h5 = dir_ / "empty.h5";
  { auto f = dem::io::H5File::create(h5); f.create_group("/bins"); f.close(); }
  EXPECT_THROW(dem::io::write_field_xdmf(h5), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "empty.h5.xdmf"));
}

}  // namespace
