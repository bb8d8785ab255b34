// SPDX-License-Identifier: MIT
// Points of a float, double or MPFR zone as oracle points (long double: exact for float and
// double, the nearest long double for MPFR).
#pragma once

#include <span>
#include <vector>

#include "reference/mpfr.hpp"
#include "reference/oracle_geometry.hpp"
#include "sams/types.hpp"

namespace sams::oracle {

std::vector<P2> to_oracle_points(std::span<const Vec2> points);
std::vector<P2> to_oracle_points(std::span<const Vec2T<double>> points);
std::vector<P2> to_oracle_points(std::span<const Vec2T<reference::Mp>> points);

}  // namespace sams::oracle
