// SPDX-License-Identifier: MIT
// SC-1 (docs/requirements.md §4): the laser-scan form covers A(W; q) within the field of view, and
// no d_j exceeds the sector's exact extent by more than 0.2 % + 1 unit. The one definition of
// SC-1's bounds: properties, fuzz targets, `sams replay`, the survey and the evidence call this.
//   covered: d_j unit >= extent_j - kRelativeTolerance max(1, extent_j)  (the oracle's rounding)
//   tight:   d_j unit <= (1 + kSc1ExcessRelative) extent_j + kSc1ExcessUnits unit
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "judge/scan_extents.hpp"
#include "judge/verdict.hpp"

namespace sams::judge {

/// The allowed excess of d_j over the exact extent: 0.2 % of the extent plus one unit (step 3*
/// may bound a vertex's contribution by |P| + q; the ceiling adds up to one unit).
inline constexpr Real kSc1ExcessRelative = 0.002L;
inline constexpr Real kSc1ExcessUnits = 1;

/// The planted defects judge_sc1 checks itself against on every scan it judges: d_j 1 % + 2
/// units above a sector's exact extent must fail tightness, and d_j 2 units below it must fail
/// coverage. They are not the bound (that is kSc1Excess* above): they are a scan that
/// docs/requirements.md's SC-1 forbids, so a bound loosened past them (0.2 % -> 20 %, or a coverage
/// tolerance of units) makes every consumer of this judge fail, not pass quietly.
inline constexpr Real kSc1PlantedExcessRelative = 0.01L;
inline constexpr Real kSc1PlantedUnits = 2;

struct Sc1Options {
  Depth depth = Depth::exhaustive;
  /// fast: ray-feature pairs allowed ((N + 1) x hull); beyond it every stride-th sector from `offset`.
  std::size_t budget = 20000;
  std::uint32_t offset = 0;
  /// exhaustive: also cross-check every sector's extent by this many interior rays (0: off).
  int sampling_per_sector = 0;
};

/// SC-1 of `scan` against the exact extents of `g` (A(W; q) in the scanner frame). `worst` is the
/// largest violation in units (<= 0 holds: the larger of the shortfall below the extent and the
/// excess over the tightness limit); the witness names the sector, d_j and the extent.
Verdict judge_sc1(ScanGeometry& g, std::span<const std::int32_t> scan, const ScannerConfig& scanner,
                  const Sc1Options& options = {});

/// The same for the zone A(W; q), W in C0.
Verdict judge_sc1(std::span<const Vec2> w, Real q, const ScannerConfig& scanner, std::span<const std::int32_t> scan,
                  const Sc1Options& options = {});
Verdict judge_sc1(std::span<const P2> w, Real q, const ScannerConfig& scanner, std::span<const std::int32_t> scan,
                  const Sc1Options& options = {});

}  // namespace sams::judge
