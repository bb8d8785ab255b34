// SPDX-License-Identifier: MIT
#include "export_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sams::cli {

using oracle::P2;
using oracle::Real;

std::optional<std::string> outward_polygon(std::span<const Vec2> hull, float q, double max_excess,
                                           ExportPolygon* out) {
  if (!(max_excess >= kMinExportExcess) || !std::isfinite(max_excess)) {
    return "--max-excess must be a finite number of at least 1e-6 m";
  }
  if (hull.empty()) {
    return "the zone has no hull";
  }
  constexpr Real kPi = std::numbers::pi_v<Real>;
  const std::size_t n = hull.size();
  std::vector<P2> p(n);
  Real scale = std::max<Real>(1, q);
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = P2{hull[i].x, hull[i].y};
    scale = std::max({scale, std::fabs(p[i].x), std::fabs(p[i].y)});
  }
  const Real qq = static_cast<Real>(q) + 1e-9L * scale;
  const Real e = static_cast<Real>(max_excess);
  // The largest half step with qq / cos h - q <= e.
  const Real h_max = std::min(std::acos(qq / (static_cast<Real>(q) + e)), kPi / 4);
  // Normal angle of edge i -> i + 1 (outward of a counter-clockwise polygon: the direction turned right).
  const auto normal_angle = [&](std::size_t i) {
    const P2 d = p[(i + 1) % n] - p[i];
    return std::atan2(-d.x, d.y);
  };
  out->points.clear();
  out->excess = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Real a0 = 0;
    Real theta = 2 * kPi;
    if (n > 1) {
      a0 = normal_angle((i + n - 1) % n);
      theta = normal_angle(i) - a0;
      while (theta <= 0) {
        theta += 2 * kPi;
      }
      while (theta > 2 * kPi) {
        theta -= 2 * kPi;
      }
    }
    const auto m = static_cast<long>(std::ceil(theta / (2 * h_max)));
    const Real h = theta / static_cast<Real>(2 * std::max(1L, m));
    const Real r = qq / std::cos(h);
    out->excess = std::max(out->excess, r - static_cast<Real>(q));
    for (long j = 0; j < std::max(1L, m); ++j) {
      const Real a = a0 + static_cast<Real>(2 * j + 1) * h;
      out->points.push_back(P2{p[i].x + r * std::cos(a), p[i].y + r * std::sin(a)});
    }
  }
  return std::nullopt;
}

}  // namespace sams::cli
