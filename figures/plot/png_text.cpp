#include "plot/png_text.hpp"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace dem::io {

namespace {

struct File {
  std::FILE* f;
  explicit File(const std::filesystem::path& p, const char* mode) : f(std::fopen(p.c_str(), mode)) {
    if (!f) throw std::runtime_error("cannot open " + p.string());
  }
  ~File() {
    if (f) std::fclose(f);
  }
};

[[noreturn]] void png_fail(png_structp, png_const_charp msg) { throw std::runtime_error(std::string("libpng: ") + msg); }

struct Image {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
  std::vector<std::vector<png_byte>> rows;
  std::vector<std::pair<std::string, std::string>> text;
};

Image read_image(const std::filesystem::path& path) {
  File in(path, "rb");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, nullptr);
  png_infop info = png_create_info_struct(png);
  Image img;
  try {
    png_init_io(png, in.f);
    png_read_info(png, info);
    img.width = png_get_image_width(png, info);
    img.height = png_get_image_height(png, info);
    img.bit_depth = png_get_bit_depth(png, info);
    img.colour_type = png_get_color_type(png, info);
    const std::size_t stride = png_get_rowbytes(png, info);
    img.rows.assign(img.height, std::vector<png_byte>(stride));
    std::vector<png_bytep> ptrs;
    for (auto& r : img.rows) ptrs.push_back(r.data());
    png_read_image(png, ptrs.data());
    png_read_end(png, info);
    png_textp text = nullptr;
    int n = 0;
    png_get_text(png, info, &text, &n);
    for (int i = 0; i < n; ++i) img.text.emplace_back(text[i].key, text[i].text ? text[i].text : "");
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> read_png_text(const std::filesystem::path& path) { return read_image(path).text; }

namespace {

// Writes `img` (with its text chunks) atomically.
void write_image(const std::filesystem::path& path, const Image& img) {
  AtomicPath out(path);
  {
    File f(out.temp(), "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, nullptr);
    png_infop info = png_create_info_struct(png);
    try {
      png_init_io(png, f.f);
      png_set_IHDR(png, info, img.width, img.height, img.bit_depth, img.colour_type, PNG_INTERLACE_NONE,
                   PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      std::vector<png_text> text(img.text.size());
      for (std::size_t i = 0; i < img.text.size(); ++i) {
        text[i].compression = PNG_TEXT_COMPRESSION_NONE;
        text[i].key = const_cast<char*>(img.text[i].first.c_str());
        text[i].text = const_cast<char*>(img.text[i].second.c_str());
        text[i].text_length = img.text[i].second.size();
      }
      if (!text.empty()) png_set_text(png, info, text.data(), static_cast<int>(text.size()));
      png_write_info(png, info);
      for (const auto& r : img.rows) png_write_row(png, const_cast<png_bytep>(r.data()));
      png_write_end(png, info);
    } catch (...) {
      png_destroy_write_struct(&png, &info);
      throw;
    }
    png_destroy_write_struct(&png, &info);
  }
  out.commit();
}

}  // namespace

void add_png_text(const std::filesystem::path& path, const std::vector<std::pair<std::string, std::string>>& entries) {
  Image img = read_image(path);
  for (const auto& e : entries) img.text.push_back(e);
  write_image(path, img);
}

std::vector<std::uint8_t> read_png_rgba(const std::filesystem::path& path, int* width, int* height) {
  File in(path, "rb");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<std::uint8_t> out;
  try {
    png_init_io(png, in.f);
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    *width = static_cast<int>(png_get_image_width(png, info));
    *height = static_cast<int>(png_get_image_height(png, info));
    out.resize(static_cast<std::size_t>(*width) * *height * 4);
    std::vector<png_bytep> rows;
    for (int y = 0; y < *height; ++y) rows.push_back(out.data() + static_cast<std::size_t>(y) * *width * 4);
    png_read_image(png, rows.data());
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return out;
}

void write_png_rgba(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
  if (rgba.size() != static_cast<std::size_t>(width) * height * 4) throw std::invalid_argument("write_png_rgba: size mismatch");
  Image img;
  img.width = static_cast<png_uint_32>(width);
  img.height = static_cast<png_uint_32>(height);
  img.bit_depth = 8;
  img.colour_type = PNG_COLOR_TYPE_RGBA;
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) img.rows.emplace_back(rgba.begin() + y * stride, rgba.begin() + (y + 1) * stride);
  write_image(path, img);
}

}  // namespace dem::io
