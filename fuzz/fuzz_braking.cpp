// SPDX-License-Identifier: MIT
// Target `braking`: step 1* alone. Findings: a crash or trapped FP exception (OVF-1), an input
// outside SPEC §3 answered safe or a valid one refused (IN-1), and a braking box that misses
// BM(v, w) evaluated in long double at the candidates, on a grid and at the zero crossings (BM-2).
#include <cmath>
#include <cstdio>
#include <memory>

#include "fuzz/domain_oracle.hpp"
#include "fuzz/fuzz_input.hpp"
#ifdef SAMS_LIBFUZZER
#include "fuzz/zone_mutator.hpp"
#endif
#include "sams/braking_model.hpp"
#include "sams/vehicle.hpp"

namespace {

using LD = long double;

// BM from SPEC §2 in long double, written from the formulas, not from core/ (domain_oracle.hpp).
void reference_bm(const sams::VehicleConfig& c, LD v, LD w, LD* s, LD* a) { sams::fuzz::bm_long_double(c, v, w, s, a); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sams;
  fuzz::ZoneInput in;
  fuzz::decode_zone(data, size, &in);
  fuzz::g_current_input = &in;
  in.config.has_scanner = false;  // the scanner rules have their own target
  static auto vehicle = std::make_unique<Vehicle>();
  Status prepared;
  {
    fuzz::FpTrap trap;
    prepared = prepare_vehicle(in.config, vehicle.get());
  }
  const bool config_ok = fuzz::finite_config(in.config) && fuzz::table_and_shape_in_domain(in.config);
  if (prepared != Status::safe) {
    if (config_ok) fuzz::report_finding("IN-1", "a configuration inside SPEC §3 was rejected");
    return 0;
  }
  if (!config_ok) fuzz::report_finding("IN-1", "a configuration outside SPEC §3 was accepted");
  BrakingBox box;
  Status st;
  {
    fuzz::FpTrap trap;
    st = braking_model_interval(*vehicle, in.box, &box);
  }
  const fuzz::Domain domain =
      fuzz::finite_box(in.box) ? fuzz::velocity_in_domain(in.config, in.box) : fuzz::Domain::outside;
  if (st != Status::safe) {
    if (domain == fuzz::Domain::inside) fuzz::report_finding("IN-1", "a velocity box inside SPEC §3 was rejected");
    return 0;
  }
  if (domain == fuzz::Domain::outside) fuzz::report_finding("IN-1", "a velocity box outside SPEC §3 answered safe");
  if (!std::isfinite(box.s_min) || !std::isfinite(box.s_max) || !std::isfinite(box.alpha_min) ||
      !std::isfinite(box.alpha_max)) {
    fuzz::report_finding("OVF-1", "a braking box bound is not finite");
  }
  const auto check = [&](LD v, LD w) {
    LD s, a;
    reference_bm(in.config, v, w, &s, &a);
    if (s < box.s_min || s > box.s_max || a < box.alpha_min || a > box.alpha_max) {
      std::fprintf(stderr, "v=%.9Lg w=%.9Lg BM=(%.12Lg, %.12Lg) box s[%.9g, %.9g] alpha[%.9g, %.9g]\n", v, w, s, a,
                   static_cast<double>(box.s_min), static_cast<double>(box.s_max),
                   static_cast<double>(box.alpha_min), static_cast<double>(box.alpha_max));
      fuzz::report_finding("BM-2", "BM(v, w) of the velocity box lies outside the braking box");
    }
  };
  const VelocityBox& b = in.box;
  constexpr int kGrid = 6;
  // (1 - t) lo + t hi hits both ends exactly; lo + (hi - lo) t does not when |lo| >> |hi|.
  const auto lerp = [](LD lo, LD hi, int k) { return lo * (kGrid - k) / kGrid + hi * k / kGrid; };
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      check(lerp(b.v_min, b.v_max, i), lerp(b.w_min, b.w_max, j));
    }
  }
  if (b.v_min < 0 && b.v_max > 0) {
    check(0, b.w_min);
    check(0, b.w_max);
  }
  if (b.w_min < 0 && b.w_max > 0) {
    check(b.v_min, 0);
    check(b.v_max, 0);
  }
  return 0;
}
