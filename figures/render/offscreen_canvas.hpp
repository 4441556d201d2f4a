// An off-screen OpenGL canvas (OSMesa, Mesa's llvmpipe): the only code that includes GL or OSMesa
// headers. Draws in world coordinates through an orthographic projection; pixels() returns RGBA rows
// top-down, ready for a PNG. Pin GALLIUM_DRIVER=llvmpipe for reproducible pixels (set here).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace dem::render {

struct Rgba {
  std::uint8_t r, g, b, a;
};

class OffscreenCanvas {
 public:
  // Throws std::runtime_error if no OSMesa context can be made.
  OffscreenCanvas(int width, int height, double x0, double x1, double y0, double y1);
  ~OffscreenCanvas();
  OffscreenCanvas(const OffscreenCanvas&) = delete;
  OffscreenCanvas& operator=(const OffscreenCanvas&) = delete;

  void clear(Rgba c);
  void fill_rect(double x0, double y0, double x1, double y1, Rgba c);
  void line(double x0, double y0, double x1, double y1, Rgba c, float width = 2.0f, bool dashed = false);
  // A convex polygon (vertices in order). `hatched`: diagonal stripes of colour c over what is there
  // (a polygon stipple), for "no data".
  void fill_polygon(const std::vector<std::pair<double, double>>& vertices, Rgba c, bool hatched = false);
  void fill_disc(double x, double y, double radius, Rgba c, int segments = 24);
  void circle(double x, double y, double radius, Rgba c, float width = 2.0f, int segments = 180);
  std::vector<std::uint8_t> pixels();  // width * height * 4, row 0 at the top
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace dem::render
