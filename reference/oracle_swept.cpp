// SPDX-License-Identifier: MIT
#include "reference/oracle_swept.hpp"

namespace sams::oracle {

std::vector<P2> footprint_samples(std::span<const Vec2> shape, int per_edge) {
  std::vector<P2> points;
  points.reserve(shape.size());
  for (const Vec2& p : shape) {
    points.push_back({p.x, p.y});
  }
  const std::vector<P2> hull = exact_hull(points);
  std::vector<P2> out = hull;
  if (hull.size() >= 2) {
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const P2 a = hull[i];
      const P2 e = hull[(i + 1) % hull.size()] - a;
      for (int k = 1; k <= per_edge; ++k) {
        out.push_back(a + (Real(k) / (per_edge + 1)) * e);
      }
    }
  }
  return out;
}

}  // namespace sams::oracle
