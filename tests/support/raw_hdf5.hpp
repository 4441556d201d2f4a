// The raw HDF5 C API for the I/O tests, independent of dem::io: what a file holds as any HDF5 reader
// sees it (datasets' shapes and values, attributes, object identities).
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstddef>
#include <string>
#include <vector>

namespace dem::test {

// An HDF5 handle, closed by `closer` at the end of its scope.
struct Raw {
  hid_t id;
  herr_t (*closer)(hid_t);
  ~Raw() {
    if (id >= 0) closer(id);
  }
};

inline std::vector<hsize_t> raw_dims(hid_t file, const char* path) {
  Raw ds{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  Raw space{H5Dget_space(ds.id), H5Sclose};
  std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id)));
  H5Sget_simple_extent_dims(space.id, d.data(), nullptr);
  return d;
}

inline std::vector<double> raw_doubles(hid_t file, const char* path) {
  Raw ds{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  Raw space{H5Dget_space(ds.id), H5Sclose};
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
  EXPECT_GE(H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  return v;
}

inline std::vector<long long> raw_ints(hid_t file, const char* path) {
  Raw ds{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  Raw space{H5Dget_space(ds.id), H5Sclose};
  std::vector<long long> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
  EXPECT_GE(H5Dread(ds.id, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  return v;
}

// A scalar fixed-length string attribute; also reports the stored type size.
inline std::string raw_attr_string(hid_t file, const char* object, const char* name, std::size_t* type_size = nullptr) {
  Raw a{H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  Raw type{H5Aget_type(a.id), H5Tclose};
  EXPECT_EQ(H5Tget_class(type.id), H5T_STRING);
  EXPECT_LE(H5Tis_variable_str(type.id), 0);
  const std::size_t size = H5Tget_size(type.id);
  if (type_size != nullptr) *type_size = size;
  std::string buf(size, '\0');
  EXPECT_GE(H5Aread(a.id, type.id, buf.data()), 0);
  return buf.substr(0, buf.find('\0'));
}

template <class T>
inline T raw_attr(hid_t file, const char* object, const char* name, hid_t mem_type) {
  Raw a{H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  T v{};
  EXPECT_GE(H5Aread(a.id, mem_type, &v), 0) << object << "@" << name;
  return v;
}

inline H5O_info_t raw_object_info(hid_t file, const char* path) {
  H5O_info_t info{};
  EXPECT_GE(H5Oget_info_by_name2(file, path, &info, H5O_INFO_BASIC, H5P_DEFAULT), 0) << path;
  return info;
}

}  // namespace dem::test
