// Grains drawn as lit 3-D spheres off screen (OSMesa, render/offscreen_canvas.hpp's context): a perspective
// camera, a depth buffer and one directional light (Lambert diffuse + a Blinn-Phong highlight, GL's
// fixed-function lighting). Each grain is an icosphere (a subdivided icosahedron, its normals the unit
// sphere's) scaled and moved on the CPU, drawn in batches of indexed triangles: plain vertex arrays,
// which Mesa's llvmpipe rasterises at some 10^7 triangles per second.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "render/offscreen_canvas.hpp"

namespace dem::render {

struct SceneGrain {
  float x, y, z, radius;
  Rgba colour;
};

struct SceneCamera {
  std::array<double, 3> eye, target, up{0.0, 0.0, 1.0};
  double fov_y_deg = 30.0;        // vertical field of view
  double near = 1.0, far = 1e4;   // clip distances from the eye
};

// Subdivisions of the icosahedron: 1 (80 triangles per grain) for ~10^5 grains, 2 (320) for ~10^4.
int sphere_detail_for(std::size_t grains);

// A width x height RGBA image (rows top-down) of `grains` seen by `camera` over `background`.
std::vector<std::uint8_t> draw_grains(const std::vector<SceneGrain>& grains, const SceneCamera& camera, int width, int height,
                                      Rgba background, int sphere_detail);

}  // namespace dem::render
