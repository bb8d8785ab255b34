// SPDX-License-Identifier: MIT
// NUM-2 (docs/requirements.md §4): the numerical margin does its job, A(W_ref; q_A,ref + q_B,ref) ⊆
// A(W_f32; q_f32). Both sets are convex, so it is checked on boundary samples of the inner zone
// (containment.hpp's boundary_samples): their hull misses A(inner; r) only between arc samples, by
// at most r (1 - cos 0.005) = 1.25e-5 r, 80 times below q_num whenever r < scale.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "judge/containment.hpp"
#include "judge/verdict.hpp"

namespace sams::judge {

struct Num2Options {
  Depth depth = Depth::exhaustive;
  /// fast: membership tests x hull edges allowed; every stride-th sample from `offset` beyond it.
  std::size_t budget = 200000;
  std::uint32_t offset = 0;
  /// When the inner points are the same K points as W, point k of one the rounding of point k of
  /// the other (a reference zone): each point within q - r of its twin W_k needs no further test
  /// (support functions: h_inner + r <= h_W + q, and W_k lies in conv(W)). Empty: unpaired.
  std::span<const Vec2> paired_w = {};
};

struct Num2Report {
  Verdict verdict;  ///< worst excess (m) of the inner zone outside the outer one; > 0 fails
  P2 worst_point{};
};

Num2Report judge_num2(const FastZone& outer, std::span<const P2> inner, Real inner_q, const Num2Options& options = {});

}  // namespace sams::judge
