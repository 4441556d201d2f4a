#include "io/h5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace dem::io {

static_assert(std::is_same_v<hid_t, std::int64_t>, "H5File stores hid_t as std::int64_t");

namespace {

namespace fs = std::filesystem;

// HDF5 prints its error stack to stderr by default; we report errors by exception instead.
void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// The most specific message on HDF5's error stack (e.g. "No such file or directory"), then clears it.
std::string innermost_error() {
  std::string msg;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        if (n == 0 && e->desc != nullptr) *static_cast<std::string*>(data) = e->desc;
        return 0;
      },
      &msg);
  H5Eclear2(H5E_DEFAULT);
  return msg;
}

// `what` names the operation and the object, e.g. "create dataset '/field/omega'".
[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  std::string msg = "HDF5 (" + file.string() + "): cannot " + what;
  if (const std::string inner = innermost_error(); !inner.empty()) msg += ": " + inner;
  throw std::runtime_error(msg);
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }
std::string attr_name(const std::string& object, const std::string& name) {
  return "attribute '" + name + "' of '" + object + "'";
}

// Owns one HDF5 identifier and releases it with the matching H5*close.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Hid(Hid&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  Hid& operator=(Hid&&) = delete;
  ~Hid() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  Closer closer_;
};

Hid make(hid_t id, Hid::Closer closer, const fs::path& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return Hid(id, closer);
}
void check(herr_t rc, const fs::path& file, const std::string& what) {
  if (rc < 0) fail(file, what);
}

// Link-creation properties that create missing intermediate groups.
Hid intermediate_lcpl(const fs::path& file, const std::string& object) {
  Hid lcpl = make(H5Pcreate(H5P_LINK_CREATE), H5Pclose, file, "create link properties for " + quoted(object));
  check(H5Pset_create_intermediate_group(lcpl.get(), 1), file, "set link properties for " + quoted(object));
  return lcpl;
}

std::vector<hsize_t> to_hsize(const std::vector<std::size_t>& dims) { return {dims.begin(), dims.end()}; }

std::size_t product(const std::vector<std::size_t>& dims, std::size_t from = 0) {
  std::size_t n = 1;
  for (std::size_t k = from; k < dims.size(); ++k) n *= dims[k];
  return n;
}

// A simple dataspace of the given extent (rank 0: scalar).
Hid make_space(const std::vector<std::size_t>& dims, const fs::path& file, const std::string& object) {
  if (dims.empty()) return make(H5Screate(H5S_SCALAR), H5Sclose, file, "create dataspace for " + quoted(object));
  const auto hd = to_hsize(dims);
  return make(H5Screate_simple(static_cast<int>(hd.size()), hd.data(), nullptr), H5Sclose, file,
              "create dataspace for " + quoted(object));
}

// Fixed-length UTF-8 string type of `size` bytes (content + terminating NUL).
Hid string_type(std::size_t size, const fs::path& file, const std::string& object) {
  Hid t = make(H5Tcopy(H5T_C_S1), H5Tclose, file, "create string type for " + quoted(object));
  check(H5Tset_size(t.get(), std::max<std::size_t>(size, 1)), file, "size string type for " + quoted(object));
  check(H5Tset_strpad(t.get(), H5T_STR_NULLTERM), file, "pad string type for " + quoted(object));
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), file, "set string charset for " + quoted(object));
  return t;
}

// Creation properties without object timestamps (HDF5 stamps objects by default), so the same content
// gives the same bytes: a file's bytes can then identify a run's starting state.
Hid untimed_props(hid_t cls, const fs::path& file, const std::string& object) {
  Hid p = make(H5Pcreate(cls), H5Pclose, file, "create properties for " + quoted(object));
  check(H5Pset_obj_track_times(p.get(), 0), file, "untime " + quoted(object));
  return p;
}

void write_dataset(hid_t file_id, const fs::path& file, const std::string& path, hid_t file_type, hid_t mem_type,
                   const void* data, std::size_t n, const std::vector<std::size_t>& dims) {
  if (product(dims) != n)
    throw std::runtime_error("H5File: dims do not match the data size for '" + path + "' in " + file.string());
  Hid space = make_space(dims, file, path);
  Hid lcpl = intermediate_lcpl(file, path);
  Hid dcpl = untimed_props(H5P_DATASET_CREATE, file, path);
  Hid ds = make(H5Dcreate2(file_id, path.c_str(), file_type, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
                H5Dclose, file, "create dataset " + quoted(path));
  if (n > 0) check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file, "write " + quoted(path));
}

void write_attribute(hid_t file_id, const fs::path& file, const std::string& object, const std::string& name,
                     hid_t file_type, hid_t mem_type, hid_t space, const void* data) {
  const std::string what = attr_name(object, name);
  Hid obj = make(H5Oopen(file_id, object.c_str(), H5P_DEFAULT), H5Oclose, file, "open " + quoted(object));
  const htri_t exists = H5Aexists(obj.get(), name.c_str());
  check(exists, file, "look up " + what);
  if (exists > 0) check(H5Adelete(obj.get(), name.c_str()), file, "replace " + what);
  Hid a = make(H5Acreate2(obj.get(), name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file,
               "create " + what);
  check(H5Awrite(a.get(), mem_type, data), file, "write " + what);
}

void append_frame(hid_t file_id, const fs::path& file, const std::string& path, hid_t mem_type, const void* data,
                  std::size_t n) {
  Hid ds = make(H5Dopen2(file_id, path.c_str(), H5P_DEFAULT), H5Dclose, file, "open dataset " + quoted(path));
  Hid space = make(H5Dget_space(ds.get()), H5Sclose, file, "get dataspace of " + quoted(path));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1) fail(file, "append to non-array dataset " + quoted(path));
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), file, "get extent of " + quoted(path));
  hsize_t frame = 1;
  for (std::size_t k = 1; k < dims.size(); ++k) frame *= dims[k];
  if (frame != n)
    throw std::runtime_error("H5File: frame of " + std::to_string(n) + " values does not fit '" + path + "' (" +
                                std::to_string(frame) + " per frame) in " + file.string());
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = dims[0];
  count[0] = 1;
  dims[0] += 1;
  check(H5Dset_extent(ds.get(), dims.data()), file, "extend " + quoted(path));
  Hid fspace = make(H5Dget_space(ds.get()), H5Sclose, file, "get dataspace of " + quoted(path));
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), file,
        "select frame of " + quoted(path));
  const hsize_t mem_n = n;
  Hid mspace = make(H5Screate_simple(1, &mem_n, nullptr), H5Sclose, file, "create dataspace for " + quoted(path));
  check(H5Dwrite(ds.get(), mem_type, mspace.get(), fspace.get(), H5P_DEFAULT, data), file,
        "write frame of " + quoted(path));
}

// Reads a scalar string from a dataset or attribute: `read(mem_type, buffer)` does the H5Dread/H5Aread.
std::string read_string_value(hid_t type, hid_t space, const std::function<herr_t(hid_t, void*)>& read,
                              const fs::path& file, const std::string& what) {
  if (H5Tget_class(type) != H5T_STRING) fail(file, "read non-string " + what + " as a string");
  if (H5Sget_simple_extent_npoints(space) != 1) fail(file, "read non-scalar " + what + " as a string");
  const htri_t variable = H5Tis_variable_str(type);
  check(variable, file, "inspect string type of " + what);
  if (variable > 0) {
    Hid mem = make(H5Tcopy(H5T_C_S1), H5Tclose, file, "create string type for " + what);
    check(H5Tset_size(mem.get(), H5T_VARIABLE), file, "size string type for " + what);
    check(H5Tset_cset(mem.get(), H5Tget_cset(type)), file, "set string charset for " + what);
    char* p = nullptr;
    check(read(mem.get(), &p), file, "read " + what);
    std::string s = p != nullptr ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(type);
  std::string buf(size, '\0');
  Hid mem = make(H5Tcopy(type), H5Tclose, file, "copy string type of " + what);
  check(read(mem.get(), buf.data()), file, "read " + what);
  buf.resize(std::min(buf.find('\0'), buf.size()));
  if (H5Tget_strpad(type) == H5T_STR_SPACEPAD) buf.erase(buf.find_last_not_of(' ') + 1);
  return buf;
}

template <class T>
H5Array<T> read_numeric(hid_t file_id, const fs::path& file, const std::string& path, hid_t mem_type) {
  Hid ds = make(H5Dopen2(file_id, path.c_str(), H5P_DEFAULT), H5Dclose, file, "open dataset " + quoted(path));
  Hid type = make(H5Dget_type(ds.get()), H5Tclose, file, "get type of " + quoted(path));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(file, "read non-numeric dataset " + quoted(path) + " as numbers");
  Hid space = make(H5Dget_space(ds.get()), H5Sclose, file, "get dataspace of " + quoted(path));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(file, "get rank of " + quoted(path));
  std::vector<hsize_t> hd(static_cast<std::size_t>(rank));
  if (rank > 0) check(H5Sget_simple_extent_dims(space.get(), hd.data(), nullptr), file, "get extent of " + quoted(path));
  H5Array<T> out;
  out.dims.assign(hd.begin(), hd.end());
  out.values.resize(product(out.dims));
  if (!out.values.empty())
    check(H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()), file, "read " + quoted(path));
  return out;
}

template <class T>
T read_numeric_attribute(hid_t file_id, const fs::path& file, const std::string& object, const std::string& name,
                         hid_t mem_type) {
  const std::string what = attr_name(object, name);
  Hid a = make(H5Aopen_by_name(file_id, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file,
               "open " + what);
  Hid type = make(H5Aget_type(a.get()), H5Tclose, file, "get type of " + what);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail(file, "read non-numeric " + what + " as a number");
  Hid space = make(H5Aget_space(a.get()), H5Sclose, file, "get dataspace of " + what);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(file, "read non-scalar " + what + " as a scalar");
  T value{};
  check(H5Aread(a.get(), mem_type, &value), file, "read " + what);
  return value;
}

hid_t file_type_of(H5Type t) { return t == H5Type::float64 ? H5T_IEEE_F64LE : H5T_STD_I64LE; }

}  // namespace

// --- lifetime ---

H5File H5File::create(const fs::path& path) {
  quiet();
  Hid fapl = make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "create file access properties");
  check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST), path, "set file format bounds");
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0) fail(path, "create file");
  return H5File(id, path);
}

H5File H5File::open_read(const fs::path& path) {
  quiet();
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) fail(path, "open file");
  return H5File(id, path);
}

H5File::H5File(H5File&& other) noexcept
    : id_(std::exchange(other.id_, H5I_INVALID_HID)), path_(std::move(other.path_)) {}

H5File& H5File::operator=(H5File&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0) H5Fclose(id_);
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    path_ = std::move(other.path_);
  }
  return *this;
}

H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void H5File::close() {
  if (id_ < 0) return;
  const herr_t rc = H5Fclose(std::exchange(id_, H5I_INVALID_HID));
  check(rc, path_, "close file");
}

// --- structure ---

bool H5File::exists(const std::string& path) const {
  quiet();
  std::string prefix;
  std::size_t pos = 0;
  while (pos < path.size()) {
    const std::size_t next = std::min(path.find('/', pos), path.size());
    if (next > pos) {
      prefix += "/" + path.substr(pos, next - pos);
      if (H5Lexists(id_, prefix.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    pos = next + 1;
  }
  if (prefix.empty()) return true;  // the root
  const bool ok = H5Oexists_by_name(id_, prefix.c_str(), H5P_DEFAULT) > 0;  // false for a dangling soft link
  H5Eclear2(H5E_DEFAULT);
  return ok;
}

void H5File::create_group(const std::string& path) {
  if (exists(path)) return;
  Hid lcpl = intermediate_lcpl(path_, path);
  Hid gcpl = untimed_props(H5P_GROUP_CREATE, path_, path);
  make(H5Gcreate2(id_, path.c_str(), lcpl.get(), gcpl.get(), H5P_DEFAULT), H5Gclose, path_,
       "create group " + quoted(path));
}

void H5File::hard_link(const std::string& target, const std::string& link) {
  Hid lcpl = intermediate_lcpl(path_, link);
  check(H5Lcreate_hard(id_, target.c_str(), id_, link.c_str(), lcpl.get(), H5P_DEFAULT), path_,
        "hard-link " + quoted(link) + " to " + quoted(target));
}

// --- datasets ---

void H5File::write_doubles(const std::string& path, std::span<const double> data,
                           const std::vector<std::size_t>& dims) {
  write_dataset(id_, path_, path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data.data(), data.size(), dims);
}
void H5File::write_doubles(const std::string& path, std::span<const double> data) {
  write_doubles(path, data, {data.size()});
}
void H5File::write_int64s(const std::string& path, std::span<const std::int64_t> data,
                          const std::vector<std::size_t>& dims) {
  write_dataset(id_, path_, path, H5T_STD_I64LE, H5T_NATIVE_INT64, data.data(), data.size(), dims);
}
void H5File::write_int64s(const std::string& path, std::span<const std::int64_t> data) {
  write_int64s(path, data, {data.size()});
}

void H5File::write_string(const std::string& path, std::string_view text) {
  const std::string s(text);  // NUL-terminated copy
  Hid type = string_type(s.size() + 1, path_, path);
  write_dataset(id_, path_, path, type.get(), type.get(), s.c_str(), 1, {});
}

void H5File::create_appendable(const std::string& path, H5Type type, const std::vector<std::size_t>& frame_dims,
                               const std::vector<std::size_t>& chunk_dims, int deflate_level) {
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{1};
  for (const std::size_t d : frame_dims) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d);
  }
  if (!chunk_dims.empty()) {
    if (chunk_dims.size() != chunk.size())
      throw std::runtime_error("H5File: chunk rank does not match appendable '" + path + "' in " + path_.string());
    chunk = to_hsize(chunk_dims);
  }
  if (std::find(chunk.begin(), chunk.end(), 0) != chunk.end())
    throw std::runtime_error("H5File: zero chunk extent for appendable '" + path + "' in " + path_.string());
  const int rank = static_cast<int>(dims.size());
  Hid space = make(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose, path_,
                   "create dataspace for " + quoted(path));
  Hid dcpl = untimed_props(H5P_DATASET_CREATE, path_, path);
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), path_, "set chunks of " + quoted(path));
  if (deflate_level > 0) {
    check(H5Pset_shuffle(dcpl.get()), path_, "set shuffle filter of " + quoted(path));
    check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(deflate_level)), path_,
          "set deflate filter of " + quoted(path));
  }
  Hid lcpl = intermediate_lcpl(path_, path);
  make(H5Dcreate2(id_, path.c_str(), file_type_of(type), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT), H5Dclose,
       path_, "create dataset " + quoted(path));
}

void H5File::append(const std::string& path, std::span<const double> frame) {
  append_frame(id_, path_, path, H5T_NATIVE_DOUBLE, frame.data(), frame.size());
}
void H5File::append(const std::string& path, std::span<const std::int64_t> frame) {
  append_frame(id_, path_, path, H5T_NATIVE_INT64, frame.data(), frame.size());
}

// --- attributes ---

void H5File::set_attribute(const std::string& object, const std::string& name, double value) {
  Hid space = make_space({}, path_, object);
  write_attribute(id_, path_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), &value);
}
void H5File::set_attribute(const std::string& object, const std::string& name, std::int64_t value) {
  Hid space = make_space({}, path_, object);
  write_attribute(id_, path_, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(), &value);
}
void H5File::set_attribute(const std::string& object, const std::string& name, std::uint64_t value) {
  Hid space = make_space({}, path_, object);
  write_attribute(id_, path_, object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, space.get(), &value);
}
void H5File::set_attribute(const std::string& object, const std::string& name, std::string_view value) {
  const std::string s(value);
  Hid type = string_type(s.size() + 1, path_, object);
  Hid space = make_space({}, path_, object);
  write_attribute(id_, path_, object, name, type.get(), type.get(), space.get(), s.c_str());
}
void H5File::set_attribute(const std::string& object, const std::string& name,
                           std::span<const std::int64_t> values) {
  Hid space = make_space({values.size()}, path_, object);
  write_attribute(id_, path_, object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(), values.data());
}
void H5File::set_attribute(const std::string& object, const std::string& name, std::span<const std::string> values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  std::string buf(width * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k) std::copy(values[k].begin(), values[k].end(), buf.begin() + k * width);
  Hid type = string_type(width, path_, object);
  Hid space = make_space({values.size()}, path_, object);
  write_attribute(id_, path_, object, name, type.get(), type.get(), space.get(), buf.data());
}

// --- reading ---

std::vector<std::size_t> H5File::dims_within_file(const std::string& path) const {
  const auto d = dims(path);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path_, ec);
  double values = 1.0;
  for (const std::size_t n : d) values *= static_cast<double>(n);
  if (!ec && values * 8.0 > static_cast<double>(bytes))
    throw std::runtime_error(path_.string() + ": dataset " + quoted(path) + " claims " + std::to_string(values) +
                             " values, more than the file's " + std::to_string(bytes) + " bytes hold");
  return d;
}

std::vector<std::size_t> H5File::dims(const std::string& path) const {
  Hid ds = make(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose, path_, "open dataset " + quoted(path));
  Hid space = make(H5Dget_space(ds.get()), H5Sclose, path_, "get dataspace of " + quoted(path));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(path_, "get rank of " + quoted(path));
  std::vector<hsize_t> hd(static_cast<std::size_t>(rank));
  if (rank > 0) check(H5Sget_simple_extent_dims(space.get(), hd.data(), nullptr), path_, "get extent of " + quoted(path));
  return {hd.begin(), hd.end()};
}

H5Array<double> H5File::read_doubles(const std::string& path) const {
  return read_numeric<double>(id_, path_, path, H5T_NATIVE_DOUBLE);
}
H5Array<std::int64_t> H5File::read_int64s(const std::string& path) const {
  return read_numeric<std::int64_t>(id_, path_, path, H5T_NATIVE_INT64);
}

std::string H5File::read_string(const std::string& path) const {
  Hid ds = make(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose, path_, "open dataset " + quoted(path));
  Hid type = make(H5Dget_type(ds.get()), H5Tclose, path_, "get type of " + quoted(path));
  Hid space = make(H5Dget_space(ds.get()), H5Sclose, path_, "get dataspace of " + quoted(path));
  const hid_t d = ds.get();
  return read_string_value(
      type.get(), space.get(),
      [d](hid_t mem, void* buf) { return H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); }, path_,
      "dataset " + quoted(path));
}

bool H5File::has_attribute(const std::string& object, const std::string& name) const {
  if (!exists(object)) return false;
  const htri_t r = H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT);
  H5Eclear2(H5E_DEFAULT);
  return r > 0;
}

double H5File::read_attribute_double(const std::string& object, const std::string& name) const {
  return read_numeric_attribute<double>(id_, path_, object, name, H5T_NATIVE_DOUBLE);
}
std::int64_t H5File::read_attribute_int64(const std::string& object, const std::string& name) const {
  return read_numeric_attribute<std::int64_t>(id_, path_, object, name, H5T_NATIVE_INT64);
}
std::uint64_t H5File::read_attribute_uint64(const std::string& object, const std::string& name) const {
  return read_numeric_attribute<std::uint64_t>(id_, path_, object, name, H5T_NATIVE_UINT64);
}

std::string H5File::read_attribute_string(const std::string& object, const std::string& name) const {
  const std::string what = attr_name(object, name);
  Hid a = make(H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, path_,
               "open " + what);
  Hid type = make(H5Aget_type(a.get()), H5Tclose, path_, "get type of " + what);
  Hid space = make(H5Aget_space(a.get()), H5Sclose, path_, "get dataspace of " + what);
  const hid_t id = a.get();
  return read_string_value(
      type.get(), space.get(), [id](hid_t mem, void* buf) { return H5Aread(id, mem, buf); }, path_, what);
}

}  // namespace dem::io
