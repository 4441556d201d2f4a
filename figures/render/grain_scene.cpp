#include "render/grain_scene.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace dem::render {

namespace {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V3 unit(const V3& a) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / n, a[1] / n, a[2] / n};
}

struct Mesh {
  std::vector<V3> vertices;  // on the unit sphere: also the normals
  std::vector<std::uint32_t> triangles;
};

// The icosahedron (vertices (0, +-1, +-phi) and cyclic permutations), each subdivision splitting every
// triangle into four at its edges' midpoints, pushed out onto the sphere.
Mesh icosphere(int detail) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh m;
  for (const V3& v : std::vector<V3>{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                     {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
    m.vertices.push_back(unit(v));
  m.triangles = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (int level = 0; level < detail; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
    const auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const V3& p = m.vertices[a];
      const V3& q = m.vertices[b];
      m.vertices.push_back(unit({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
      const auto k = static_cast<std::uint32_t>(m.vertices.size() - 1);
      midpoint.emplace(key, k);
      return k;
    };
    std::vector<std::uint32_t> finer;
    for (std::size_t f = 0; f < m.triangles.size(); f += 3) {
      const std::uint32_t a = m.triangles[f], b = m.triangles[f + 1], c = m.triangles[f + 2];
      const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    m.triangles = std::move(finer);
  }
  // Counter-clockwise seen from outside (GL's front faces): the normal (b - a) x (c - a) points outward.
  for (std::size_t f = 0; f < m.triangles.size(); f += 3) {
    const V3& a = m.vertices[m.triangles[f]];
    const V3 n = cross(sub(m.vertices[m.triangles[f + 1]], a), sub(m.vertices[m.triangles[f + 2]], a));
    if (n[0] * a[0] + n[1] * a[1] + n[2] * a[2] < 0.0) std::swap(m.triangles[f + 1], m.triangles[f + 2]);
  }
  return m;
}

// gluPerspective and gluLookAt, written out (no GLU): column-major matrices for glLoadMatrixd.
void set_camera(const SceneCamera& c, int width, int height) {
  const double aspect = static_cast<double>(width) / height;
  const double top = c.near * std::tan(c.fov_y_deg * 3.14159265358979323846 / 360.0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-top * aspect, top * aspect, -top, top, c.near, c.far);
  const V3 f = unit(sub(c.target, c.eye));
  const V3 s = unit(cross(f, c.up));
  const V3 u = cross(s, f);
  const double view[16] = {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
                           -(s[0] * c.eye[0] + s[1] * c.eye[1] + s[2] * c.eye[2]),
                           -(u[0] * c.eye[0] + u[1] * c.eye[1] + u[2] * c.eye[2]),
                           f[0] * c.eye[0] + f[1] * c.eye[1] + f[2] * c.eye[2], 1};
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view);
}

// A white light from over the viewer's left shoulder (direction in eye coordinates), a dim ambient term
// so the shadowed sides keep their colour, and a small highlight.
void set_lighting() {
  glPushMatrix();
  glLoadIdentity();  // the light's direction is given in eye coordinates
  const GLfloat direction[4] = {-0.4f, 0.6f, 1.0f, 0.0f};
  const GLfloat diffuse[4] = {0.75f, 0.75f, 0.75f, 1.0f}, ambient[4] = {0.35f, 0.35f, 0.35f, 1.0f};
  const GLfloat specular[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glPopMatrix();
  const GLfloat no_ambient[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
}

}  // namespace

int sphere_detail_for(std::size_t grains) { return grains > 30000 ? 1 : 2; }

std::vector<std::uint8_t> draw_grains(const std::vector<SceneGrain>& grains, const SceneCamera& camera, int width, int height,
                                      Rgba background, int sphere_detail) {
  OffscreenCanvas canvas(width, height, 0.0, 1.0, 0.0, 1.0);  // its context, with a 24-bit depth buffer
  glDisable(GL_BLEND);
  glDisable(GL_LINE_SMOOTH);
  glClearColor(background.r / 255.f, background.g / 255.f, background.b / 255.f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);  // the spheres are closed: back faces are hidden anyway
  glShadeModel(GL_SMOOTH);
  set_camera(camera, width, height);
  set_lighting();

  const Mesh sphere = icosphere(sphere_detail);
  const std::size_t nv = sphere.vertices.size(), nt = sphere.triangles.size();
  constexpr std::size_t kBatch = 4096;  // grains per draw call
  std::vector<GLfloat> position(kBatch * nv * 3), normal(kBatch * nv * 3);
  std::vector<GLubyte> colour(kBatch * nv * 4);
  std::vector<GLuint> index;
  index.reserve(kBatch * nt);
  for (std::size_t g = 0; g < kBatch; ++g)
    for (const std::uint32_t k : sphere.triangles) index.push_back(static_cast<GLuint>(g * nv + k));
  for (std::size_t k = 0; k < nv; ++k)  // unit normals, the same for every grain of a batch
    for (std::size_t g = 0; g < kBatch; ++g)
      for (int d = 0; d < 3; ++d) normal[3 * (g * nv + k) + d] = static_cast<GLfloat>(sphere.vertices[k][d]);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, position.data());
  glNormalPointer(GL_FLOAT, 0, normal.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colour.data());
  for (std::size_t first = 0; first < grains.size(); first += kBatch) {
    const std::size_t n = std::min(kBatch, grains.size() - first);
    for (std::size_t g = 0; g < n; ++g) {
      const SceneGrain& s = grains[first + g];
      for (std::size_t k = 0; k < nv; ++k) {
        const std::size_t v = g * nv + k;
        position[3 * v] = s.x + s.radius * static_cast<float>(sphere.vertices[k][0]);
        position[3 * v + 1] = s.y + s.radius * static_cast<float>(sphere.vertices[k][1]);
        position[3 * v + 2] = s.z + s.radius * static_cast<float>(sphere.vertices[k][2]);
        colour[4 * v] = s.colour.r, colour[4 * v + 1] = s.colour.g, colour[4 * v + 2] = s.colour.b, colour[4 * v + 3] = 255;
      }
    }
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(n * nt), GL_UNSIGNED_INT, index.data());
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  return canvas.pixels();
}

}  // namespace dem::render
