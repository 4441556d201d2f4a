#include "render/offscreen_canvas.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace dem::render {

struct OffscreenCanvas::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;
};

OffscreenCanvas::OffscreenCanvas(int width, int height, double x0, double x1, double y0, double y1)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);  // reproducible pixels (softpipe draws others)
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
  impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa: cannot make the context current");
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(x0, x1, y0, y1, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

OffscreenCanvas::~OffscreenCanvas() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OffscreenCanvas::clear(Rgba c) {
  glClearColor(c.r / 255.f, c.g / 255.f, c.b / 255.f, c.a / 255.f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void OffscreenCanvas::fill_rect(double x0, double y0, double x1, double y1, Rgba c) {
  glColor4ub(c.r, c.g, c.b, c.a);
  glBegin(GL_QUADS);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

void OffscreenCanvas::fill_polygon(const std::vector<std::pair<double, double>>& vertices, Rgba c, bool hatched) {
  if (vertices.size() < 3) return;
  if (hatched) {
    // 32 x 32 bits: stripes 4 pixels wide every 8 pixels, along the diagonal.
    static GLubyte pattern[128];
    for (int row = 0; row < 32; ++row)
      for (int byte = 0; byte < 4; ++byte) {
        GLubyte bits = 0;
        for (int bit = 0; bit < 8; ++bit) {
          const int col = byte * 8 + bit;
          if (((col + row) % 8) < 3) bits |= static_cast<GLubyte>(0x80 >> bit);
        }
        pattern[row * 4 + byte] = bits;
      }
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(pattern);
  }
  glColor4ub(c.r, c.g, c.b, c.a);
  glBegin(GL_POLYGON);
  for (const auto& [x, y] : vertices) glVertex2d(x, y);
  glEnd();
  if (hatched) glDisable(GL_POLYGON_STIPPLE);
}

void OffscreenCanvas::line(double x0, double y0, double x1, double y1, Rgba c, float width, bool dashed) {
  glLineWidth(width);
  if (dashed) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(3, 0x00FF);
  }
  glColor4ub(c.r, c.g, c.b, c.a);
  glBegin(GL_LINES);
  glVertex2d(x0, y0);
  glVertex2d(x1, y1);
  glEnd();
  if (dashed) glDisable(GL_LINE_STIPPLE);
}

void OffscreenCanvas::fill_disc(double x, double y, double radius, Rgba c, int segments) {
  glColor4ub(c.r, c.g, c.b, c.a);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(x, y);
  for (int k = 0; k <= segments; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / segments;
    glVertex2d(x + radius * std::cos(a), y + radius * std::sin(a));
  }
  glEnd();
}

void OffscreenCanvas::circle(double x, double y, double radius, Rgba c, float width, int segments) {
  glLineWidth(width);
  glColor4ub(c.r, c.g, c.b, c.a);
  glBegin(GL_LINE_LOOP);
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / segments;
    glVertex2d(x + radius * std::cos(a), y + radius * std::sin(a));
  }
  glEnd();
}

std::vector<std::uint8_t> OffscreenCanvas::pixels() {
  glFinish();
  // The buffer's rows are bottom-up (OSMESA_Y_UP): flip them.
  const std::size_t stride = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> out(impl_->buffer.size());
  for (int y = 0; y < height_; ++y)
    std::memcpy(out.data() + static_cast<std::size_t>(y) * stride,
                impl_->buffer.data() + static_cast<std::size_t>(height_ - 1 - y) * stride, stride);
  return out;
}

}  // namespace dem::render
