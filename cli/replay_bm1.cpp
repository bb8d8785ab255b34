// SPDX-License-Identifier: MIT
// BM-1 for `sams replay`: step 1 (sams::braking_model) in float32 against the same algorithm in
// MPFR on the same (v, w), the bound of properties/bm_props.cpp: 2^-21 relative (step 1
// evaluates in double and rounds once to float) plus 1e-40 absolute near zero. The property draws
// one random (v, w) of the box and does not keep it, so replay evaluates the analytic extremes
// {v_min, v_max, nearest 0} x {w_min, w_max, nearest 0} and a 5 x 5 grid (1 - t) lo + t hi.
// The only TU of the CLI that instantiates the core's templates for MPFR (slow to compile).
#include <cmath>
#include <cstdio>
#include <vector>

#include "reference/detail/run_zone.hpp"
#include "replay_checks.hpp"
#include "sams/braking_model.hpp"

namespace sams::cli {

namespace {

using reference::Mp;

bool within_bm1_bound(float f32, const Mp& ref, double* error) {
  const double r = static_cast<double>(ref);
  const double bound = std::ldexp(std::fabs(r), -21) + 1e-40;
  *error = std::fabs(static_cast<double>(f32) - r) / bound;
  return std::fabs(static_cast<double>(f32) - r) <= bound;
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

}  // namespace

ReplayCheck check_bm1(const VehicleConfig& config, const VelocityBox& box, const Vehicle& vehicle) {
  const reference::detail::ConvertedConfig<Mp> converted(config);
  auto& ref_vehicle = reference::detail::scratch_vehicle<Mp>();
  if (const Status st = prepare_vehicle<Mp>(converted.config, &ref_vehicle); st != Status::safe) {
    return ReplayCheck{"BM-1", "fail", std::string("the MPFR reference rejects the vehicle: ") + status_name(st), {}};
  }
  const auto nearest0 = [](float lo, float hi) { return lo > 0.0f ? lo : (hi < 0.0f ? hi : 0.0f); };
  std::vector<float> vs{box.v_min, box.v_max, nearest0(box.v_min, box.v_max)};
  std::vector<float> ws{box.w_min, box.w_max, nearest0(box.w_min, box.w_max)};
  for (int i = 1; i < 4; ++i) {
    const float t = static_cast<float>(i) / 4.0f;
    vs.push_back((1.0f - t) * box.v_min + t * box.v_max);
    ws.push_back((1.0f - t) * box.w_min + t * box.w_max);
  }
  double worst = 0;
  std::string where = "none";
  int checked = 0;
  for (const float v : vs) {
    for (const float w : ws) {
      BrakingConfig f32;
      const Status st = braking_model(vehicle, v, w, &f32);
      BrakingConfigT<Mp> ref;
      const Status st_ref = braking_model<Mp>(ref_vehicle, Mp(v), Mp(w), &ref);
      if (st != st_ref) {
        return ReplayCheck{"BM-1", "fail",
                           "BM(" + num(v) + ", " + num(w) + "): float32 " + status_name(st) + ", MPFR " +
                               status_name(st_ref),
                           {}};
      }
      if (st != Status::safe) {
        continue;  // (v, w) of a box the interval step accepted; a shared rejection is not BM-1's
      }
      ++checked;
      double es = 0, ea = 0;
      within_bm1_bound(f32.s, ref.s, &es);
      within_bm1_bound(f32.alpha, ref.alpha, &ea);
      for (const auto& [e, name] : {std::pair{es, "s"}, std::pair{ea, "alpha"}}) {
        if (!(e <= worst)) {
          worst = e;
          where = std::string(name) + " of BM(" + num(v) + ", " + num(w) + ")";
        }
      }
    }
  }
  const bool holds = worst <= 1.0;
  return ReplayCheck{"BM-1", holds ? "pass" : "fail",
                     std::to_string(checked) + " (v, w) of the box: worst " + where + " at " + num(worst) +
                         " of the bound 2^-21 |ref| + 1e-40",
                     worst};
}

}  // namespace sams::cli
