// SPDX-License-Identifier: MIT
// The float32 core run once the way production runs it: a prepared vehicle, caller buffers of
// exactly the required size with a sentinel after each, the floating-point exceptions watched
// around the production calls only (MPFR and libm may raise them legitimately elsewhere). The one
// wrapper behind the fuzz targets, the properties and `sams replay`; it judges what one run can
// show: IN-1 (nothing written past a buffer; a buffer one short refused) and OVF-1 (no overflow,
// invalid operation or division by zero inside the core).
#pragma once

#include <cfenv>

#include "judge/verdict.hpp"
#include "reference/reference.hpp"
#include "sams/pipeline.hpp"

namespace sams::judge {

/// Enables FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO traps for its lifetime: a trapped exception is
/// SIGFPE, which libFuzzer and the replay driver report as a crash (the fuzz targets' mode).
class FpTrap {
 public:
  FpTrap();
  ~FpTrap();
  FpTrap(const FpTrap&) = delete;
  FpTrap& operator=(const FpTrap&) = delete;
  FpTrap(FpTrap&&) = delete;
  FpTrap& operator=(FpTrap&&) = delete;
};

/// Buffer sizing of one run: exact (every buffer exactly as large as required), or one buffer
/// one element short (then capacity_exceeded and nothing written is expected).
struct BufferPlan {
  bool short_one = false;
  int which = 0;  ///< 0 points, 1 scratch, 2 hull, 3 sampling, 4 scan
};

struct CoreRunOptions {
  bool trap = false;  ///< trap FP exceptions (SIGFPE) instead of recording the flags
  BufferPlan plan{};
};

/// The float32 core's answer on one input, with owned copies of its outputs.
struct CoreZone {
  Status prepared = Status::safe;  ///< prepare_vehicle
  Status status = Status::safe;    ///< compute_zone (= prepared when that failed)
  Diagnostic diagnostic{};
  reference::ReferenceZone<float> zone;  ///< status, box, radius, W, hull, scan when safe
  int fp_flags = 0;  ///< FE_OVERFLOW, FE_INVALID, FE_DIVBYZERO raised inside the core (flags mode)
  Verdict buffers;   ///< IN-1 of this run's buffers
  Verdict fp;        ///< OVF-1 of this run (not judged in trap mode: a trap ends the process)
};

/// prepare_vehicle + compute_zone into exactly sized static buffers (not reentrant).
CoreZone run_core(const VehicleConfig& config, const VelocityBox& velocity, const CoreRunOptions& options = {});

/// "FE_OVERFLOW FE_INVALID" for a flag set; "none" for 0.
std::string fp_flag_names(int flags);

}  // namespace sams::judge
