#include "io/snapshot_writer.hpp"

#include <algorithm>
#include <array>
#include <exception>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "io/h5md_root.hpp"
#include "io/xml_text.hpp"

namespace dem::io {

namespace {

namespace fs = std::filesystem;

const std::string kAll = "/particles/all";
const std::array<std::string, 3> kElements{"position", "velocity", "angular_velocity"};
// Rows per chunk at most: keeps a chunk (rows x 3 doubles = 768 KiB) inside HDF5's default 1 MiB chunk
// cache, so large frames still compress chunk by chunk.
constexpr std::size_t kMaxChunkRows = 32768;

// Frame t of value[T][N][3] as an N x 3 array.
void hyperslab(std::ostream& o, const std::string& file, const std::string& dataset, long t, long frames,
               std::size_t n, const std::string& indent) {
  o << indent << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n << " 3\" Type=\"HyperSlab\">\n"
    << indent << "  <DataItem Dimensions=\"3 3\" Format=\"XML\">" << t << " 0 0  1 1 1  1 " << n << " 3</DataItem>\n"
    << indent << "  <DataItem Dimensions=\"" << frames << " " << n << " 3\" NumberType=\"Float\" Precision=\"8\" "
    << "Format=\"HDF\">" << file << ":" << dataset << "</DataItem>\n"
    << indent << "</DataItem>\n";
}

}  // namespace

fs::path H5mdSnapshotWriter::xdmf_path(const fs::path& h5_path) {
  fs::path p = h5_path;
  p += ".xdmf";
  return p;
}

H5mdSnapshotWriter::H5mdSnapshotWriter(const fs::path& path, const ParticleStore& p, const std::string& author,
                                       const std::string& creator_version)
    : path_(path), h5_(path), uncaught_at_start_(std::uncaught_exceptions()) {
  if (p.size() == 0) throw std::runtime_error("H5mdSnapshotWriter: no grains to write to " + path.string());
  ids_ = p.id;
  std::sort(ids_.begin(), ids_.end());
  if (std::adjacent_find(ids_.begin(), ids_.end()) != ids_.end())
    throw std::runtime_error("H5mdSnapshotWriter: duplicate grain ids, cannot write " + path.string());
  const std::size_t n = ids_.size();
  const std::vector<std::uint32_t> rows = rows_by_id(p);

  file_.emplace(H5File::create(h5_.temp()));
  H5File& f = *file_;
  write_h5md_root(f, author, creator_version);

  f.create_group(kAll + "/box");
  f.set_attribute(kAll + "/box", "dimension", std::int64_t{3});
  const std::vector<std::string> boundary{"none", "none", "none"};
  f.set_attribute(kAll + "/box", "boundary", std::span<const std::string>(boundary));

  const std::vector<std::size_t> chunk{1, std::min(n, kMaxChunkRows), 3};
  for (const auto& e : kElements) f.create_appendable(kAll + "/" + e + "/value", H5Type::float64, {n, 3}, chunk, 4);
  // step and time: small, so many frames per chunk and no compression.
  f.create_appendable(kAll + "/position/step", H5Type::int64, {}, {1024});
  f.create_appendable(kAll + "/position/time", H5Type::float64, {}, {1024});
  for (std::size_t k = 1; k < kElements.size(); ++k) {
    f.hard_link(kAll + "/position/step", kAll + "/" + kElements[k] + "/step");
    f.hard_link(kAll + "/position/time", kAll + "/" + kElements[k] + "/time");
  }

  std::vector<double> radius(n);
  std::vector<std::int64_t> species(n), id(n);
  for (std::size_t k = 0; k < n; ++k) {
    radius[k] = p.radius[rows[k]];
    species[k] = static_cast<std::int64_t>(p.family[rows[k]]);
    id[k] = static_cast<std::int64_t>(p.id[rows[k]]);
  }
  f.write_doubles(kAll + "/radius", radius);
  f.write_int64s(kAll + "/species", species);
  f.write_int64s(kAll + "/id", id);
}

H5mdSnapshotWriter::~H5mdSnapshotWriter() {
  if (closed_) return;
  if (std::uncaught_exceptions() > uncaught_at_start_) {
    file_.reset();  // unwinding: discard; ~AtomicPath removes the temp file
    return;
  }
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "H5mdSnapshotWriter: " << e.what() << "\n";
  }
}

// Store index of each row: rows[k] is where grain ids_[k] sits in `p`.
std::vector<std::uint32_t> H5mdSnapshotWriter::rows_by_id(const ParticleStore& p) const {
  if (p.size() != ids_.size())
    throw std::runtime_error("H5mdSnapshotWriter: " + std::to_string(p.size()) + " grains, the file " +
                             path_.string() + " holds " + std::to_string(ids_.size()));
  std::vector<std::uint32_t> rows(p.size());
  std::iota(rows.begin(), rows.end(), 0u);
  std::sort(rows.begin(), rows.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (p.id[rows[k]] != ids_[k])
      throw std::runtime_error("H5mdSnapshotWriter: the grain set changed (id " + std::to_string(p.id[rows[k]]) +
                               " where " + std::to_string(ids_[k]) + " was expected) in " + path_.string());
  return rows;
}

void H5mdSnapshotWriter::append(const ParticleStore& p, long step, double time) {
  if (closed_) throw std::runtime_error("H5mdSnapshotWriter: append after close of " + path_.string());
  const std::vector<std::uint32_t> rows = rows_by_id(p);
  std::vector<double> buf(3 * rows.size());
  const std::array<const std::vector<Vec3>*, 3> columns{&p.x, &p.v, &p.w};
  for (std::size_t e = 0; e < kElements.size(); ++e) {
    const auto& col = *columns[e];
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Vec3& a = col[rows[k]];
      buf[3 * k] = a.x;
      buf[3 * k + 1] = a.y;
      buf[3 * k + 2] = a.z;
    }
    file_->append(kAll + "/" + kElements[e] + "/value", std::span<const double>(buf));
  }
  const std::int64_t s = step;
  file_->append(kAll + "/position/step", std::span<const std::int64_t>(&s, 1));
  file_->append(kAll + "/position/time", std::span<const double>(&time, 1));
  times_.push_back(time);
}

void H5mdSnapshotWriter::close() {
  if (closed_) return;
  closed_ = true;  // even if what follows throws: the AtomicPath then drops the temp file
  file_->close();
  file_.reset();
  h5_.commit();
  write_xdmf();
}

void H5mdSnapshotWriter::write_xdmf() const {
  const std::string file = xml_escape(path_.filename().string());  // relative: the sidecar sits beside it
  const std::size_t n = ids_.size();
  const long frames = this->frames();
  std::ostringstream o;
  o << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
    << "    <!-- " << frames << " frames of " << n << " grains from " << file << " (H5MD); open with ParaView's "
    << "\"XDMF Reader\" -->\n"
    << "    <Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const std::string in = "          ";
  for (long t = 0; t < frames; ++t) {
    o << "      <Grid Name=\"frame " << t << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << xml_number(times_[static_cast<std::size_t>(t)]) << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n";
    hyperslab(o, file, kAll + "/position/value", t, frames, n, in);
    o << "        </Geometry>\n";
    for (std::size_t e = 1; e < kElements.size(); ++e) {
      o << "        <Attribute Name=\"" << kElements[e] << "\" AttributeType=\"Vector\" Center=\"Node\">\n";
      hyperslab(o, file, kAll + "/" + kElements[e] + "/value", t, frames, n, in);
      o << "        </Attribute>\n";
    }
    const std::array<std::pair<const char*, const char*>, 3> fixed{
        {{"radius", "NumberType=\"Float\" Precision=\"8\""},
         {"species", "NumberType=\"Int\" Precision=\"8\""},
         {"id", "NumberType=\"Int\" Precision=\"8\""}}};
    for (const auto& [name, type] : fixed)
      o << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << in << "<DataItem Dimensions=\"" << n << "\" " << type << " Format=\"HDF\">" << file << ":" << kAll << "/"
        << name << "</DataItem>\n"
        << "        </Attribute>\n";
    o << "      </Grid>\n";
  }
  o << "    </Grid>\n  </Domain>\n</Xdmf>\n";

  AtomicPath out(xdmf_path(path_));
  {
    std::ofstream s(out.temp(), std::ios::binary | std::ios::trunc);
    s << o.str();
    s.close();
    if (!s) throw std::runtime_error("H5mdSnapshotWriter: cannot write " + out.temp().string());
  }
  out.commit();
}

}  // namespace dem::io
