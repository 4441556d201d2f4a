#include "io/h5md_root.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace dem::io {

void write_h5md_root(H5File& f, const std::string& author, const std::string& creator_version) {
  const std::vector<std::int64_t> version{1, 1};
  f.create_group("/h5md");
  f.set_attribute("/h5md", "version", std::span<const std::int64_t>(version));
  f.create_group("/h5md/author");
  f.set_attribute("/h5md/author", "name", author);
  f.create_group("/h5md/creator");
  f.set_attribute("/h5md/creator", "name", "shear3d");
  f.set_attribute("/h5md/creator", "version", creator_version);
}

}  // namespace dem::io
