// SPDX-License-Identifier: MIT
// EXP-1: an exported polygon (sams export) contains its band's zone A(W; q) exactly, and none of
// it lies farther from the zone than the excess the exporter states.
#pragma once

#include <span>

#include "judge/verdict.hpp"
#include "reference/oracle_geometry.hpp"

namespace sams::judge {

/// EXP-1 on one polygon. A(W; q) is the union of the disks of radius q around the vertices of
/// conv(W) (oracle::exact_hull), so a convex polygon contains it iff, for every hull vertex P and
/// every edge line, P's signed distance to the line (outward normal, long double) is >= q: no
/// tolerance. `polygon` must be strictly convex and counter-clockwise (oracle::orientation_sign)
/// and wind once. Then, the distance of a convex polygon to the convex zone is largest at a
/// vertex, so the excess is judged on the vertices with FastZone::excess against `stated_excess`.
/// worst: the largest shortfall q - distance in m (bound 0: "0 m of any zone outside");
/// `largest_excess`, when given, receives the largest vertex excess in m.
[[nodiscard]] Verdict judge_exp1(std::span<const oracle::P2> w, oracle::Real q, std::span<const oracle::P2> polygon,
                                 oracle::Real stated_excess, oracle::Real* largest_excess = nullptr);

}  // namespace sams::judge
