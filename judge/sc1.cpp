// SPDX-License-Identifier: MIT
#include "judge/sc1.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "reference/oracle_scan.hpp"

namespace sams::judge {
namespace {

/// How far d units of `unit` lie outside SC-1's band around a sector's exact extent, in units:
/// the shortfall below the extent (less the oracle's rounding) and the excess over the
/// tightness limit; both <= 0 holds.
struct SectorViolation {
  Real shortfall;
  Real excess;
};

SectorViolation sector_violation(Real extent, Real given, Real unit) {
  const Real tol = oracle::kRelativeTolerance * std::max(Real(1), extent);
  return {(extent - given - tol) / unit, (given - (extent * (1 + kSc1ExcessRelative) + kSc1ExcessUnits * unit)) / unit};
}

/// The judge on the planted defects of sector j (kSc1Planted*): `missed` empty when it sees both,
/// else the witness of the one it let pass, and `margin` how far inside the judge's band that
/// defect lay, in units (> 0: the verdict's worst).
struct PlantedCheck {
  std::string missed;
  Real margin = 0;
};

PlantedCheck planted_defects(Real extent, Real unit, std::size_t j) {
  const Real loose = extent * (1 + kSc1PlantedExcessRelative) + kSc1PlantedUnits * unit;
  const Real shy = extent - kSc1PlantedUnits * unit;
  const Real loose_excess = sector_violation(extent, loose, unit).excess;
  const Real shy_shortfall = sector_violation(extent, shy, unit).shortfall;
  const bool sees_loose = loose_excess > 0;
  const bool sees_shy = shy_shortfall > 0;
  if (sees_loose && sees_shy) {
    return {};
  }
  char defect[96];
  if (sees_loose) {
    std::snprintf(defect, sizeof defect, "%.3Lg units short of the extent", kSc1PlantedUnits);
  } else {
    std::snprintf(defect, sizeof defect, "%.3Lg %% + %.3Lg units above the extent", kSc1PlantedExcessRelative * 100,
                  kSc1PlantedUnits);
  }
  char text[384];
  std::snprintf(text, sizeof text,
                "SC-1's judge passes a planted defect at sector %zu (exact extent %.12Lg m): d = %.12Lg m, %s, which "
                "docs/requirements.md's SC-1 forbids: the judge's bound, %.3Lg %% + %.3Lg unit, is looser",
                j, extent, sees_loose ? shy : loose, defect, kSc1ExcessRelative * 100, kSc1ExcessUnits);
  // NaN (an extent that is not a number) is the worst there is, as in the scan's own check.
  const Real margin = sees_loose ? -shy_shortfall : -loose_excess;
  return {text, std::isnan(margin) ? std::numeric_limits<Real>::infinity() : margin};
}

}  // namespace

Verdict judge_sc1(ScanGeometry& g, std::span<const std::int32_t> scan, const ScannerConfig& scanner,
                  const Sc1Options& options) {
  Verdict v;
  v.id = "SC-1";
  v.unit = "units";
  v.bound = 0;
  const std::size_t n = g.sectors();
  if (scan.size() != n) {
    v.outcome = Outcome::fail;
    v.worst = std::numeric_limits<double>::infinity();
    v.witness = "the scan has " + std::to_string(scan.size()) + " sectors, the scanner " + std::to_string(n);
    return v;
  }
  const Real unit = scanner.unit;
  std::size_t stride = 1, first = 0;
  if (options.depth == Depth::fast) {
    stride = scan_stride(n, g.hull.size(), options.budget);
    first = options.offset % stride;
  }
  Real worst = -std::numeric_limits<Real>::infinity();
  std::size_t worst_j = 0;
  bool worst_short = false;
  Real largest = -1;  // the largest extent judged, where the planted defects go
  std::size_t largest_j = 0;
  for (std::size_t j = first; j < n; j += stride) {
    const Real extent = sector_extent(g, j);
    if (extent > largest) {
      largest = extent;
      largest_j = j;
    }
    const Real given = static_cast<Real>(scan[j]) * unit;
    const auto [shortfall, excess] = sector_violation(extent, given, unit);
    if (!(shortfall <= worst) || !(excess <= worst)) {  // NaN is the worst there is
      worst = std::isnan(shortfall) || shortfall > excess ? shortfall : excess;
      worst_j = j;
      worst_short = std::isnan(shortfall) || shortfall > excess;
    }
    ++v.cases;
  }
  v.worst = static_cast<double>(worst);
  const bool holds = !(worst > 0) && !std::isnan(worst);
  v.outcome = holds ? Outcome::pass : Outcome::fail;
  if (v.cases > 0) {
    char limit[64];
    std::snprintf(limit, sizeof limit, "above %.3Lg %% + %.3Lg unit by", kSc1ExcessRelative * 100, kSc1ExcessUnits);
    char text[320];
    std::snprintf(text, sizeof text, "sector %zu: d = %d units of %.9g m, exact extent %.12Lg m (%s %.4Lg units)",
                  worst_j, scan[worst_j], static_cast<double>(scanner.unit), sector_extent(g, worst_j),
                  worst_short ? "short of it by" : limit, worst);
    v.witness = text;
    if (!holds) {
      v.witness += worst_short ? ": A(W; q) is not covered in that sector" : ": d_j is not tight";
    }
    if (const PlantedCheck planted = planted_defects(largest, unit, largest_j); !planted.missed.empty()) {
      v.outcome = Outcome::fail;
      // worst > 0 fails wherever a consumer reads the number rather than the outcome.
      const Real margin = planted.margin > 0 ? planted.margin : std::numeric_limits<Real>::min();
      v.worst = std::max(v.worst, static_cast<double>(margin));
      v.witness = planted.missed;
    }
  }
  if (holds && options.depth == Depth::exhaustive && options.sampling_per_sector > 0) {
    // The extents themselves against rays through each sector (the oracle's own self-check).
    std::vector<Real> extents(n);
    for (std::size_t j = 0; j < n; ++j) extents[j] = sector_extent(g, j);
    const Real gap = oracle::sampling_gap(g.hull, g.q, scanner, extents, options.sampling_per_sector);
    if (gap > 0) {
      v.outcome = Outcome::fail;
      char text[160];
      std::snprintf(text, sizeof text, "the exact extents disagree with %d sampled rays per sector by %.6Lg m",
                    options.sampling_per_sector, gap);
      v.witness = text;
    }
  }
  return v;
}

Verdict judge_sc1(std::span<const Vec2> w, Real q, const ScannerConfig& scanner, std::span<const std::int32_t> scan,
                  const Sc1Options& options) {
  ScanGeometry g = scan_geometry(w, q, scanner);
  return judge_sc1(g, scan, scanner, options);
}

Verdict judge_sc1(std::span<const P2> w, Real q, const ScannerConfig& scanner, std::span<const std::int32_t> scan,
                  const Sc1Options& options) {
  ScanGeometry g = scan_geometry(w, q, scanner);
  return judge_sc1(g, scan, scanner, options);
}

}  // namespace sams::judge
