// SPDX-License-Identifier: MIT
#include "judge/scan_extents.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "reference/oracle_scan.hpp"

namespace sams::judge {

namespace {

/// Whether the direction (an angle) lies in the closed sector [a0, a1], modulo 2 pi (as
/// oracle_scan.cpp decides it).
bool in_sector(Real direction, Real a0, Real a1) {
  const Real turn = 2 * oracle::kPi;
  const Real width = a1 - a0;
  Real offset = direction - a0;
  offset -= turn * std::floor(offset / turn);
  return offset <= width || width >= turn;
}

/// Far exit distance of A(hull; q) along the ray at angle phi: the largest intersection with a
/// vertex disk or an offset edge (oracle::ray_extent, with the offset edges precomputed).
Real ray_exit(const ScanGeometry& g, Real phi) {
  const P2 u{std::cos(phi), std::sin(phi)};
  Real best = -std::numeric_limits<Real>::infinity();
  const Real q2 = g.q * g.q;
  for (const P2& p : g.hull) {
    const Real across = oracle::cross(u, p);
    const Real disc = q2 - across * across;
    if (disc >= 0) best = std::max(best, oracle::dot(p, u) + std::sqrt(disc));
  }
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const P2& e = g.edges[i];
    const Real den = oracle::cross(u, e);
    if (den == 0) continue;
    const Real t = oracle::cross(g.offsets[i], e) / den;
    const Real mu = oracle::cross(g.offsets[i], u) / den;
    if (mu >= 0 && mu <= 1 && t >= 0) best = std::max(best, t);
  }
  return best;
}

}  // namespace

ScanGeometry scan_geometry(std::span<const Vec2> w, Real q, const ScannerConfig& scanner) {
  std::vector<P2> points;
  points.reserve(w.size());
  for (const Vec2& p : w) points.push_back({p.x, p.y});
  return scan_geometry(points, q, scanner);
}

ScanGeometry scan_geometry(std::span<const P2> w, Real q, const ScannerConfig& scanner) {
  return scan_geometry_of_hull(oracle::exact_hull(w), q, scanner);
}

ScanGeometry scan_geometry_of_hull(std::span<const P2> hull_c0, Real q, const ScannerConfig& scanner) {
  ScanGeometry g;
  // The hull in the scanner frame is the rigid image of the hull in C0 (the rotation's rounding,
  // ~1e-19 of the coordinates, changes no extent beyond the oracle's tolerance); vertices that
  // the rounding makes equal are merged, so that no edge has length zero.
  for (const P2& p : oracle::to_scanner_frame(hull_c0, scanner)) {
    if (g.hull.empty() || p.x != g.hull.back().x || p.y != g.hull.back().y) g.hull.push_back(p);
  }
  while (g.hull.size() > 1 && g.hull.front().x == g.hull.back().x && g.hull.front().y == g.hull.back().y) g.hull.pop_back();
  g.q = q;
  const std::size_t h = g.hull.size();
  for (std::size_t i = 0; i < h; ++i) {
    const P2& p = g.hull[i];
    g.norms.push_back(oracle::norm(p));
    g.directions.push_back(std::atan2(p.y, p.x));
    g.farthest = std::max(g.farthest, g.norms.back() + g.q);
    if (h >= 2) {
      const P2 e = g.hull[(i + 1) % h] - p;
      g.edges.push_back(e);
      g.offsets.push_back(p + (g.q / oracle::norm(e)) * P2{e.y, -e.x});  // outward offset of a ccw edge
    }
  }
  g.angles = oracle::sector_angles(scanner);
  const std::size_t n = g.angles.size() - 1;
  g.rays.assign(n + 1, 0);
  g.ray_done.assign(n + 1, 0);
  // Vertex peaks: the sector index of each vertex direction from its angle, then the exact
  // closed-sector test on the neighbours (a direction on a boundary belongs to both sectors).
  g.peaks.assign(n, {});
  const Real phi0 = g.angles.front();
  const Real width = (g.angles.back() - phi0) / static_cast<Real>(n);
  const Real turn = 2 * oracle::kPi;
  for (std::size_t i = 0; i < h; ++i) {
    if (!(g.norms[i] > 0)) continue;  // a vertex at the scanner: its disk's q is met by every ray
    Real offset = g.directions[i] - phi0;
    offset -= turn * std::floor(offset / turn);
    const long guess = width > 0 ? static_cast<long>(std::floor(offset / width)) : 0;
    const auto test = [&](long j) {
      if (j < 0 || j >= static_cast<long>(n)) return;
      const std::size_t k = static_cast<std::size_t>(j);
      if (in_sector(g.directions[i], g.angles[k], g.angles[k + 1])) g.peaks[k].push_back(i);
    };
    if (n <= 8) {  // a few wide sectors: test every one
      for (long j = 0; j < static_cast<long>(n); ++j) test(j);
    } else {
      for (long j = guess - 2; j <= guess + 2; ++j) test(j);
      // A full circle's ends are the same direction: the first and last sectors by wrapping.
      for (const long j : {0L, 1L, static_cast<long>(n) - 2, static_cast<long>(n) - 1}) {
        if (j < guess - 2 || j > guess + 2) test(j);
      }
    }
  }
  return g;
}

Real sector_extent(ScanGeometry& g, std::size_t j) {
  for (const std::size_t k : {j, j + 1}) {
    if (!g.ray_done[k]) {
      g.rays[k] = ray_exit(g, g.angles[k]);
      g.ray_done[k] = 1;
    }
  }
  Real best = std::max(g.rays[j], g.rays[j + 1]);
  for (const std::size_t i : g.peaks[j]) best = std::max(best, g.norms[i] + g.q);
  return best;
}

std::string cross_check_extents(ScanGeometry& g, const ScannerConfig& scanner) {
  if (g.angles.size() * std::max<std::size_t>(g.hull.size(), 1) > 100000) return {};
  const std::vector<Real> exact = oracle::sector_extents(g.hull, g.q, scanner);
  for (std::size_t j = 0; j < exact.size(); ++j) {
    const Real mine = sector_extent(g, j);
    if (std::fabs(mine - exact[j]) > 1e-12L * std::max<Real>(1, exact[j])) {
      char text[160];
      std::snprintf(text, sizeof text, "sector %zu: judge %.15Lg m, oracle::sector_extents %.15Lg m", j, mine, exact[j]);
      return text;
    }
  }
  return {};
}

std::size_t scan_stride(std::size_t sectors, std::size_t hull, std::size_t budget) {
  const std::size_t work = (sectors + 1) * std::max<std::size_t>(hull, 1);
  return work <= budget ? 1 : (work + budget - 1) / budget;
}

}  // namespace sams::judge
