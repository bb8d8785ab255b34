// SPDX-License-Identifier: MIT
// The measurement behind kReferenceDigits: the core algorithm in MPFR with a runtime precision
// (MpfrNumber<0>), run at several digit counts and compared with a 100-digit run. The deviation is
// expressed in NUM-1 units (1 = the float32 error bound: 0.1 % of the largest coordinate for s,
// q and points, the alpha bound of compare.hpp, 1 unit for d_j) and relative to the zone's scale.
// Its own translation unit: the only other MPFR instantiation of the core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "reference/detail/run_zone.hpp"
#include "reference/inputs.hpp"
#include "reference/mpfr.hpp"

namespace sams::reference {

namespace {

using Md = MpfrNumber<0>;
using Hi = MpfrNumber<120>;

Hi hi(const Md& x) { return Hi(x.str(0)); }

struct Deviation {
  double num1_units = 0;   // worst |ref_d - ref_100| over the outputs, in NUM-1 bounds
  double relative = 0;     // worst |ref_d - ref_100| / scale over s, q and points
  int scan_flips = 0;      // d_j that differ
  int mismatched = 0;      // status or size mismatches
};

ReferenceZone<Md> run_at(const Input& in, unsigned digits) {
  Md::default_precision(digits);
  const auto vehicle = std::make_unique<VehicleT<Md>>();  // made at this precision
  return detail::run_zone<Md>(in.config(), in.velocity, *vehicle);
}

void accumulate(const ReferenceZone<Md>& a, const ReferenceZone<Md>& best, Deviation* d) {
  if (a.status != best.status || a.points.size() != best.points.size() || a.scan.size() != best.scan.size()) {
    ++d->mismatched;
    return;
  }
  if (a.status != Status::safe) {
    return;
  }
  Hi scale(0);
  for (const auto& p : best.points) {
    scale = std::max({scale, Hi(abs(hi(p.x))), Hi(abs(hi(p.y)))});
  }
  const Hi point_bound = scale / 1000;
  const Hi alpha_bound =
      std::max({Hi(abs(hi(best.box.alpha_min))), Hi(abs(hi(best.box.alpha_max))), Hi("1e-3")}) / 1000;
  const auto dev = [&](const Md& x, const Md& y, const Hi& bound, bool length) {
    const Hi diff = abs(hi(x) - hi(y));
    d->num1_units = std::max(d->num1_units, static_cast<double>(diff / bound));
    if (length) {
      d->relative = std::max(d->relative, static_cast<double>(diff / scale));
    }
  };
  dev(a.box.s_min, best.box.s_min, point_bound, true);
  dev(a.box.s_max, best.box.s_max, point_bound, true);
  dev(a.box.alpha_min, best.box.alpha_min, alpha_bound, false);
  dev(a.box.alpha_max, best.box.alpha_max, alpha_bound, false);
  dev(a.radius.q, best.radius.q, point_bound, true);
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    dev(a.points[k].x, best.points[k].x, point_bound, true);
    dev(a.points[k].y, best.points[k].y, point_bound, true);
  }
  for (std::size_t j = 0; j < a.scan.size(); ++j) {
    if (a.scan[j] != best.scan[j]) {
      ++d->scan_flips;
      d->num1_units = std::max(d->num1_units, std::abs(double(a.scan[j]) - double(best.scan[j])));
    }
  }
}

}  // namespace

void precision_probe(int random_inputs) {
  std::vector<Input> inputs = demo_inputs();
  for (int i = 0; i < random_inputs; ++i) {
    inputs.push_back(random_input(static_cast<std::uint64_t>(i)));
  }
  const unsigned digits[] = {16, 20, 25, 30, 40, 60};
  std::vector<Deviation> dev(std::size(digits));
  std::vector<double> seconds(std::size(digits));
  for (const Input& in : inputs) {
    const ReferenceZone<Md> best = run_at(in, 100);
    for (std::size_t i = 0; i < std::size(digits); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const ReferenceZone<Md> zone = run_at(in, digits[i]);
      seconds[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      accumulate(zone, best, &dev[i]);
    }
  }
  std::printf("precision probe: %zu inputs (demo boxes + %d random), deviation from 100 digits\n",
              inputs.size(), random_inputs);
  std::printf("%8s %6s %22s %22s %10s %11s %14s\n", "digits", "bits", "worst (NUM-1 units)",
              "worst (rel. to scale)", "d_j flips", "mismatches", "ms per input");
  for (std::size_t i = 0; i < std::size(digits); ++i) {
    Md::default_precision(digits[i]);
    const long bits = static_cast<long>(mpfr_get_prec(Md(1).backend().data()));
    std::printf("%8u %6ld %22.3e %22.3e %10d %11d %14.2f\n", digits[i], bits, dev[i].num1_units, dev[i].relative,
                dev[i].scan_flips, dev[i].mismatched, 1e3 * seconds[i] / static_cast<double>(inputs.size()));
  }
}

}  // namespace sams::reference
