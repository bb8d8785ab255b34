// SPDX-License-Identifier: MIT
#include "judge/num2.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace sams::judge {

namespace {

/// Every stride-th of `count` items, so that count x hull stays within the budget.
std::size_t stride_for(std::size_t count, std::size_t hull, const Num2Options& o) {
  if (o.depth == Depth::exhaustive) return 1;
  const std::size_t work = count * std::max<std::size_t>(hull, 1);
  return work <= o.budget ? 1 : (work + o.budget - 1) / o.budget;
}

}  // namespace

Num2Report judge_num2(const FastZone& outer, std::span<const P2> inner, Real inner_q, const Num2Options& options) {
  Num2Report r;
  Verdict& v = r.verdict;
  v.id = "NUM-2";
  v.unit = "m";
  v.bound = 0;
  Real best = -std::numeric_limits<Real>::infinity();
  const auto consider = [&](const P2& p, Real e) {
    if (!(e <= best)) {
      best = e;
      r.worst_point = p;
    }
  };
  if (!options.paired_w.empty() && options.paired_w.size() == inner.size() && inner_q <= outer.q()) {
    const Real slack = outer.q() - inner_q;
    std::vector<std::size_t> hard;
    for (std::size_t k = 0; k < inner.size(); ++k) {
      // Both points are exact in long double: the distance rounds by a few 2^-64 relative.
      const Real dx = inner[k].x - static_cast<Real>(options.paired_w[k].x);
      const Real dy = inner[k].y - static_cast<Real>(options.paired_w[k].y);
      const Real bound = std::sqrt(dx * dx + dy * dy) * (1 + 0x1p-60L) - slack;
      if (bound <= 0) {
        consider(inner[k], bound);
      } else {
        hard.push_back(k);
      }
      ++v.cases;
    }
    const std::size_t stride = stride_for(hard.size(), outer.hull().size(), options);
    for (std::size_t i = options.offset % stride; i < hard.size(); i += stride) {
      consider(inner[hard[i]], outer.excess(inner[hard[i]]) + inner_q);
    }
  } else {
    const std::vector<P2> samples = boundary_samples(oracle::exact_hull(inner), inner_q);
    const std::size_t stride = stride_for(samples.size(), outer.hull().size(), options);
    for (std::size_t i = options.offset % stride; i < samples.size(); i += stride) {
      consider(samples[i], outer.excess(samples[i]));
      ++v.cases;
    }
  }
  v.worst = static_cast<double>(best);
  v.outcome = best > 0 || std::isnan(best) ? Outcome::fail : Outcome::pass;
  char text[200];
  // Every %Lg argument is a Real (long double; std::fabs(long double) is long double).
  // cppcheck-suppress invalidPrintfArgType_float ; cppcheck takes std::fabs(best) for the double overload
  std::snprintf(text, sizeof text, "point (%.12Lg, %.12Lg) of A(W_ref; %.9Lg) is %.6Lg m %s A(W_f32; %.9Lg)",
                r.worst_point.x, r.worst_point.y, inner_q, std::fabs(best), best > 0 ? "outside" : "inside",
                outer.q());
  v.witness = text;
  return r;
}

}  // namespace sams::judge
