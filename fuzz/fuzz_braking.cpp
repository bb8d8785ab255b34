// SPDX-License-Identifier: MIT
// REQ-FILE: OVF-1 IN-1 BM-2
// Target `braking`: step 1* alone. Findings: a crash or trapped FP exception (OVF-1), an input
// outside SPEC §3 answered safe or a valid one refused (IN-1), and a braking box that misses
// BM(v, w) evaluated in long double at the candidates, on a grid and at the zero crossings (BM-2).
#include <cmath>
#include <memory>

#include "fuzz/fuzz_input.hpp"
#include "judge/bm.hpp"
#include "judge/core_run.hpp"
#include "judge/domain.hpp"
#ifdef SAMS_LIBFUZZER
#include "fuzz/zone_mutator.hpp"
#endif
#include "sams/braking_model.hpp"
#include "sams/vehicle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sams;
  fuzz::ZoneInput in;
  fuzz::decode_zone(data, size, &in);
  fuzz::g_current_input = &in;
  in.config.has_scanner = false;  // the scanner rules have their own target
  static auto vehicle = std::make_unique<Vehicle>();
  Status prepared;
  {
    judge::FpTrap trap;
    prepared = prepare_vehicle(in.config, vehicle.get());
  }
  const judge::Domain config_domain = judge::config_in_domain(in.config);
  if (config_domain == judge::Domain::borderline) return 0;  // the float core may go either way
  const bool config_ok = config_domain == judge::Domain::inside;
  if (prepared != Status::safe) {
    if (config_ok) fuzz::report_finding("IN-1", "a configuration inside SPEC §3 was rejected");
    return 0;
  }
  if (!config_ok) fuzz::report_finding("IN-1", "a configuration outside SPEC §3 was accepted");
  BrakingBox box;
  Status st;
  {
    judge::FpTrap trap;
    st = braking_model_interval(*vehicle, in.box, &box);
  }
  const judge::Domain domain =
      judge::finite_box(in.box) ? judge::velocity_in_domain(in.config, in.box) : judge::Domain::outside;
  if (st != Status::safe) {
    if (domain == judge::Domain::inside) fuzz::report_finding("IN-1", "a velocity box inside SPEC §3 was rejected");
    return 0;
  }
  if (domain == judge::Domain::outside) fuzz::report_finding("IN-1", "a velocity box outside SPEC §3 answered safe");
  if (!std::isfinite(box.s_min) || !std::isfinite(box.s_max) || !std::isfinite(box.alpha_min) ||
      !std::isfinite(box.alpha_max)) {
    fuzz::report_finding("OVF-1", "a braking box bound is not finite");
  }
  fuzz::require(judge::judge_bm2(in.config, in.box, box, 7, 0));
  return 0;
}
