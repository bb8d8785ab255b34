// SPDX-License-Identifier: MIT
#include "reference/oracle_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sams::oracle {

std::vector<P2> to_scanner_frame(std::span<const P2> points, const ScannerConfig& scanner) {
  const Real c = std::cos(static_cast<Real>(scanner.theta));
  const Real s = std::sin(static_cast<Real>(scanner.theta));
  const P2 origin{scanner.x, scanner.y};
  std::vector<P2> out;
  out.reserve(points.size());
  for (const P2& p : points) {
    const P2 d = p - origin;
    out.push_back({c * d.x + s * d.y, c * d.y - s * d.x});
  }
  return out;
}

bool in_sector(Real direction, Real a0, Real a1) {
  const Real turn = 2 * kPi;
  const Real width = a1 - a0;
  Real offset = direction - a0;
  offset -= turn * std::floor(offset / turn);  // [0, 2 pi)
  return offset <= width || width >= turn;
}

Real ray_extent(std::span<const P2> hull, Real q, Real phi) {
  const P2 u{std::cos(phi), std::sin(phi)};
  Real best = -std::numeric_limits<Real>::infinity();
  for (const P2& p : hull) {
    const Real along = dot(p, u);
    const Real across = cross(u, p);
    const Real disc = q * q - across * across;
    if (disc >= 0) {
      best = std::max(best, along + std::sqrt(disc));
    }
  }
  const std::size_t h = hull.size();
  if (h >= 2) {
    for (std::size_t i = 0; i < h; ++i) {
      const P2 e = hull[(i + 1) % h] - hull[i];
      const Real len = norm(e);
      const P2 a = hull[i] + (q / len) * P2{e.y, -e.x};  // outward offset of a ccw edge
      const Real den = cross(u, e);
      if (den == 0) {
        continue;
      }
      const Real t = cross(a, e) / den;
      const Real mu = cross(a, u) / den;
      if (mu >= 0 && mu <= 1 && t >= 0) {
        best = std::max(best, t);
      }
    }
  }
  return best;
}

std::vector<Real> sector_angles(const ScannerConfig& scanner) {
  const Real phi0 = scanner.fov_min;
  const Real phi1 = scanner.fov_max;
  const int n = scanner.sectors;
  std::vector<Real> angles(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j < n; ++j) {
    angles[static_cast<std::size_t>(j)] = phi0 + (phi1 - phi0) * j / n;
  }
  angles[static_cast<std::size_t>(n)] = phi1;
  return angles;
}

std::vector<Real> sector_extents(std::span<const P2> hull, Real q, const ScannerConfig& scanner) {
  const std::vector<Real> angles = sector_angles(scanner);
  const std::size_t n = angles.size() - 1;
  std::vector<Real> ray(n + 1);
  for (std::size_t j = 0; j <= n; ++j) {
    ray[j] = ray_extent(hull, q, angles[j]);
  }
  std::vector<Real> extent(n);
  for (std::size_t j = 0; j < n; ++j) {
    extent[j] = std::max(ray[j], ray[j + 1]);
  }
  for (const P2& p : hull) {
    const Real r = norm(p);
    if (!(r > 0)) {
      continue;  // a vertex at the scanner: its disk's extent q is met by every ray
    }
    const Real direction = std::atan2(p.y, p.x);
    for (std::size_t j = 0; j < n; ++j) {
      if (in_sector(direction, angles[j], angles[j + 1])) {
        extent[j] = std::max(extent[j], r + q);
      }
    }
  }
  return extent;
}

std::vector<Real> sampled_sector_extents(std::span<const P2> hull, Real q, const ScannerConfig& scanner,
                                         int per_sector) {
  const std::vector<Real> angles = sector_angles(scanner);
  const std::size_t n = angles.size() - 1;
  std::vector<Real> out(n);
  for (std::size_t j = 0; j < n; ++j) {
    Real best = std::max(ray_extent(hull, q, angles[j]), ray_extent(hull, q, angles[j + 1]));
    for (int k = 1; k <= per_sector; ++k) {
      const Real phi = angles[j] + (angles[j + 1] - angles[j]) * k / (per_sector + 1);
      best = std::max(best, ray_extent(hull, q, phi));
    }
    out[j] = best;
  }
  return out;
}

namespace {

/// How far the far exit of a ray through the disk of radius q around P (|P| = r) falls below
/// r + q when the ray is `offset` rad off P's direction; infinite when the ray misses the disk.
Real disk_drop(Real r, Real q, Real offset) {
  const Real across = r * std::sin(offset);
  if (std::fabs(across) > q) {
    return std::numeric_limits<Real>::infinity();
  }
  return r + q - (r * std::cos(offset) + std::sqrt(q * q - across * across));
}

}  // namespace

Real sampling_gap(std::span<const P2> hull, Real q, const ScannerConfig& scanner, std::span<const Real> extents,
                  int per_sector) {
  const std::vector<Real> sampled = sampled_sector_extents(hull, q, scanner, per_sector);
  const std::vector<Real> angles = sector_angles(scanner);
  Real worst = -std::numeric_limits<Real>::infinity();
  for (std::size_t j = 0; j < extents.size() && j < sampled.size(); ++j) {
    const Real extent = extents[j];
    const Real tol = kRelativeTolerance * std::max(Real(1), extent);
    worst = std::max(worst, sampled[j] - extent - tol);  // sampled above exact: exact too low
    // Where the exact value comes from a vertex peak |P| + q (not a sampled end ray), the
    // nearest sample is at most half a spacing off P's direction.
    const Real half_spacing = (angles[j + 1] - angles[j]) / (2 * (per_sector + 1));
    Real allowed = 0;
    const Real ends = std::max(ray_extent(hull, q, angles[j]), ray_extent(hull, q, angles[j + 1]));
    if (extent > ends) {
      allowed = std::numeric_limits<Real>::infinity();
      for (const P2& p : hull) {
        const Real r = norm(p);
        if (r > 0 && r + q >= extent - tol && in_sector(std::atan2(p.y, p.x), angles[j], angles[j + 1])) {
          allowed = std::min(allowed, disk_drop(r, q, half_spacing));
        }
      }
    }
    worst = std::max(worst, extent - sampled[j] - allowed - tol);  // exact too high
  }
  return worst;
}

}  // namespace sams::oracle
