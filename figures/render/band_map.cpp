#include "render/band_map.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dem::render {

namespace {

using Point = std::pair<double, double>;
struct Node {
  double x, y, t;  // position and band coordinate (NaN: no data)
};

const Rgba kNoData{150, 150, 150, 255};
const Rgba kNoDataGround{236, 236, 236, 255};
const Rgba kInk{20, 20, 20, 255};

// The part of triangle (a, b, c) where lo <= t <= hi (linear t): a convex polygon (Sutherland-Hodgman
// against the two half-planes).
std::vector<Point> clip_band(const Node& a, const Node& b, const Node& c, double lo, double hi) {
  std::vector<Node> poly = {a, b, c};
  const auto clip = [](const std::vector<Node>& in, double level, bool keep_above) {
    std::vector<Node> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Node& p = in[i];
      const Node& q = in[(i + 1) % in.size()];
      const bool p_in = keep_above ? p.t >= level : p.t <= level;
      const bool q_in = keep_above ? q.t >= level : q.t <= level;
      if (p_in) out.push_back(p);
      if (p_in != q_in) {
        const double f = (level - p.t) / (q.t - p.t);
        out.push_back({p.x + f * (q.x - p.x), p.y + f * (q.y - p.y), level});
      }
    }
    return out;
  };
  poly = clip(poly, lo, true);
  if (!poly.empty()) poly = clip(poly, hi, false);
  std::vector<Point> pts;
  for (const auto& n : poly) pts.push_back({n.x, n.y});
  return pts;
}

// The segment of triangle (a, b, c) where t = level, if it crosses.
bool contour_segment(const Node& a, const Node& b, const Node& c, double level, Point& p0, Point& p1) {
  std::vector<Point> hits;
  const Node* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    const Node& p = *v[i];
    const Node& q = *v[(i + 1) % 3];
    if ((p.t < level) != (q.t < level)) {
      const double f = (level - p.t) / (q.t - p.t);
      hits.push_back({p.x + f * (q.x - p.x), p.y + f * (q.y - p.y)});
    }
  }
  if (hits.size() != 2) return false;
  p0 = hits[0], p1 = hits[1];
  return true;
}

}  // namespace

int band_of(const BandMap& m, double v) {
  const int bands = static_cast<int>(m.colours.size());
  for (int b = 0; b < bands; ++b)
    if (v < m.levels[static_cast<std::size_t>(b) + 1]) return b;
  return bands - 1;
}

double band_coordinate(const BandMap& m, double v) {
  const int bands = static_cast<int>(m.colours.size());
  const int b = band_of(m, v);
  const double lo = m.levels[static_cast<std::size_t>(b)], hi = m.levels[static_cast<std::size_t>(b) + 1];
  double f;
  if (v >= hi) f = 1.0;
  else if (lo <= 0.0) f = std::max(0.0, v) / hi;  // the lowest band from 0: linear
  else if (v <= lo) f = 0.0;
  else f = std::log(v / lo) / std::log(hi / lo);
  return std::clamp(static_cast<double>(b) + f, 0.0, static_cast<double>(bands));
}

std::vector<std::uint8_t> draw_band_map(const BandMap& m, int width, int height) {
  const std::size_t nr = m.r_edges.size() - 1, nh = m.h_edges.size() - 1;
  const double top = std::max(m.top, m.h_edges.back());
  OffscreenCanvas canvas(width, height, m.r_edges.front(), m.r_edges.back(), m.h_edges.front(), top);
  canvas.clear(kNoDataGround);
  // Nodes: the bin centres, and the outer bins' values again on the map's edges.
  std::vector<double> xs = {m.r_edges.front()}, ys = {m.h_edges.front()};
  for (std::size_t i = 0; i < nr; ++i) xs.push_back(0.5 * (m.r_edges[i] + m.r_edges[i + 1]));
  xs.push_back(m.r_edges.back());
  for (std::size_t j = 0; j < nh; ++j) ys.push_back(0.5 * (m.h_edges[j] + m.h_edges[j + 1]));
  ys.push_back(m.h_edges.back());
  const auto node = [&](std::size_t i, std::size_t j) {
    const std::size_t ir = std::min(nr - 1, i == 0 ? 0 : i - 1), ih = std::min(nh - 1, j == 0 ? 0 : j - 1);
    const double v = m.ratio[ih * nr + ir];
    return Node{xs[i], ys[j], std::isnan(v) ? NAN : band_coordinate(m, v)};
  };
  const int bands = static_cast<int>(m.colours.size());
  std::vector<std::pair<Point, Point>> lines;
  const auto triangle = [&](const Node& a, const Node& b, const Node& c) {
    if (std::isnan(a.t) || std::isnan(b.t) || std::isnan(c.t)) {
      canvas.fill_polygon({{a.x, a.y}, {b.x, b.y}, {c.x, c.y}}, kNoData, true);
      return;
    }
    for (int k = 0; k < bands; ++k) {
      const auto poly = clip_band(a, b, c, k, k + 1);
      if (poly.size() >= 3) canvas.fill_polygon(poly, m.colours[static_cast<std::size_t>(k)]);
    }
    if (m.contours)
      for (int k = 1; k < bands; ++k) {
        Point p0, p1;
        if (contour_segment(a, b, c, k, p0, p1)) lines.push_back({p0, p1});
      }
  };
  for (std::size_t j = 0; j + 1 < ys.size(); ++j)
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const Node n00 = node(i, j), n10 = node(i + 1, j), n01 = node(i, j + 1), n11 = node(i + 1, j + 1);
      triangle(n00, n10, n11);
      triangle(n00, n11, n01);
    }
  // Above the field: no data.
  if (top > m.h_edges.back())
    canvas.fill_polygon({{xs.front(), m.h_edges.back()}, {xs.back(), m.h_edges.back()}, {xs.back(), top}, {xs.front(), top}}, kNoData, true);
  for (const auto& [p0, p1] : lines) canvas.line(p0.first, p0.second, p1.first, p1.second, kInk, 1.5f);
  canvas.line(m.r_edges.front(), m.fill_height, m.r_edges.back(), m.fill_height, {0, 0, 0, 255}, 3.0f, true);
  return canvas.pixels();
}

}  // namespace dem::render
