// SPDX-License-Identifier: MIT
#include "reference/oracle_points.hpp"

namespace sams::oracle {

namespace {

template <class T>
std::vector<P2> convert(std::span<const Vec2T<T>> points) {
  std::vector<P2> out;
  out.reserve(points.size());
  for (const Vec2T<T>& p : points) out.push_back({static_cast<Real>(p.x), static_cast<Real>(p.y)});
  return out;
}

}  // namespace

std::vector<P2> to_oracle_points(std::span<const Vec2> points) { return convert(points); }
std::vector<P2> to_oracle_points(std::span<const Vec2T<double>> points) { return convert(points); }
std::vector<P2> to_oracle_points(std::span<const Vec2T<reference::Mp>> points) { return convert(points); }

}  // namespace sams::oracle
