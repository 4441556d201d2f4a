// A small RAII wrapper over the HDF5 C API. Objects are addressed by absolute path ("/group/dataset",
// "/" for the root), so callers never hold an hid_t and hdf5.h stays inside engine/io/*.cpp.
// Generic: it knows nothing of cells. Every failure throws std::runtime_error naming the file, the
// object path and HDF5's innermost error message; HDF5's own error printing is silenced.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace dem::io {

// A dataset read back: values in row-major order and the extent of each dimension.
template <class T>
struct H5Array {
  std::vector<T> values;
  std::vector<std::size_t> dims;
};

enum class H5Type { float64, int64 };

class H5File {
 public:
  // Creates (truncating) a file whose objects use at least the HDF5 1.8 format, as H5MD recommends.
  static H5File create(const std::filesystem::path& path);
  static H5File open_read(const std::filesystem::path& path);

  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&& other) noexcept;
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  ~H5File();  // closes, ignoring errors: call close() to see them

  void close();  // flushes and closes; throws on failure; a no-op once closed
  bool is_open() const { return id_ >= 0; }
  const std::filesystem::path& path() const { return path_; }

  // --- structure ---
  bool exists(const std::string& path) const;   // every component of the path exists
  void create_group(const std::string& path);   // with intermediate groups; a no-op if it exists
  void hard_link(const std::string& target, const std::string& link);  // link -> target's object

  // --- datasets (intermediate groups are created; dims are row-major and must match data.size()) ---
  void write_doubles(const std::string& path, std::span<const double> data, const std::vector<std::size_t>& dims);
  void write_doubles(const std::string& path, std::span<const double> data);  // 1-D
  void write_int64s(const std::string& path, std::span<const std::int64_t> data,
                    const std::vector<std::size_t>& dims);
  void write_int64s(const std::string& path, std::span<const std::int64_t> data);  // 1-D
  void write_string(const std::string& path, std::string_view text);  // scalar, fixed length strlen+1, UTF-8

  // Appendable dataset of shape [0][frame_dims...], grown one frame at a time along the first axis.
  // chunk_dims has the full rank (frames per chunk first); empty: one whole frame per chunk.
  // deflate_level > 0 adds shuffle + deflate.
  void create_appendable(const std::string& path, H5Type type, const std::vector<std::size_t>& frame_dims,
                         const std::vector<std::size_t>& chunk_dims = {}, int deflate_level = 0);
  void append(const std::string& path, std::span<const double> frame);
  void append(const std::string& path, std::span<const std::int64_t> frame);

  // --- attributes on the object at `object` (group or dataset); an existing one is replaced ---
  void set_attribute(const std::string& object, const std::string& name, double value);
  void set_attribute(const std::string& object, const std::string& name, std::int64_t value);
  void set_attribute(const std::string& object, const std::string& name, std::uint64_t value);
  void set_attribute(const std::string& object, const std::string& name, std::string_view value);
  void set_attribute(const std::string& object, const std::string& name, const char* value) {
    set_attribute(object, name, std::string_view(value));
  }
  void set_attribute(const std::string& object, const std::string& name, std::span<const std::int64_t> values);
  void set_attribute(const std::string& object, const std::string& name, std::span<const std::string> values);
  // Any other integer (int, unsigned, ...): stored as a 64-bit integer of the same signedness.
  template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, std::int64_t> && !std::same_as<T, std::uint64_t>)
  void set_attribute(const std::string& object, const std::string& name, T value) {
    if constexpr (std::is_signed_v<T>)
      set_attribute(object, name, static_cast<std::int64_t>(value));
    else
      set_attribute(object, name, static_cast<std::uint64_t>(value));
  }

  // --- reading ---
  std::vector<std::size_t> dims(const std::string& path) const;  // of a dataset
  // The same, refused (std::runtime_error) if the extent holds more 8-byte values than the file has bytes:
  // for datasets stored uncompressed, a larger extent is a damaged or forged header, not data.
  std::vector<std::size_t> dims_within_file(const std::string& path) const;
  H5Array<double> read_doubles(const std::string& path) const;
  H5Array<std::int64_t> read_int64s(const std::string& path) const;
  std::string read_string(const std::string& path) const;  // scalar string dataset (fixed or variable)

  bool has_attribute(const std::string& object, const std::string& name) const;
  double read_attribute_double(const std::string& object, const std::string& name) const;
  std::int64_t read_attribute_int64(const std::string& object, const std::string& name) const;
  std::uint64_t read_attribute_uint64(const std::string& object, const std::string& name) const;
  std::string read_attribute_string(const std::string& object, const std::string& name) const;

 private:
  H5File(std::int64_t id, std::filesystem::path path) : id_(id), path_(std::move(path)) {}
  std::int64_t id_ = -1;  // the hid_t (int64_t in HDF5 >= 1.10; checked in the .cpp)
  std::filesystem::path path_;
};

}  // namespace dem::io
