// SPDX-License-Identifier: MIT
#include "judge/bm.hpp"

#include <algorithm>

namespace sams::judge {

Verdict judge_bm2_grid(const VehicleConfig& config, const VelocityBox& b, const BrakingBox& box, int grid) {
  using LD = long double;
  Verdict v;
  v.id = "BM-2";
  v.unit = "m or rad";
  v.bound = 0;
  v.outcome = Outcome::pass;
  LD worst = -1e300L;
  const auto lerp = [grid](LD lo, LD hi, int k) { return lo * (grid - k) / grid + hi * k / grid; };
  const auto check = [&](LD vv, LD w) {
    LD s, a;
    bm_long_double(config, vv, w, &s, &a);
    const LD excess = std::max({box.s_min - s, s - box.s_max, box.alpha_min - a, a - box.alpha_max});
    ++v.cases;
    if (!(excess <= worst)) {
      worst = excess;
      char text[240];
      std::snprintf(text, sizeof text, "v=%.9Lg w=%.9Lg BM=(%.12Lg, %.12Lg) box s[%.9g, %.9g] alpha[%.9g, %.9g]", vv, w,
                    s, a, static_cast<double>(box.s_min), static_cast<double>(box.s_max),
                    static_cast<double>(box.alpha_min), static_cast<double>(box.alpha_max));
      v.witness = text;
    }
  };
  for (int i = 0; i <= grid; ++i) {
    for (int j = 0; j <= grid; ++j) check(lerp(b.v_min, b.v_max, i), lerp(b.w_min, b.w_max, j));
  }
  if (b.v_min < 0 && b.v_max > 0) {
    check(0, b.w_min);
    check(0, b.w_max);
  }
  if (b.w_min < 0 && b.w_max > 0) {
    check(b.v_min, 0);
    check(b.v_max, 0);
  }
  v.worst = static_cast<double>(worst);
  if (!(worst <= 0)) {
    v.outcome = Outcome::fail;
    v.witness += ": BM(v, w) of the velocity box lies outside the braking box";
  }
  return v;
}

}  // namespace sams::judge
