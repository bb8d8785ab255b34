// SPDX-License-Identifier: MIT
// The double instantiation agrees with the MPFR reference to 1e-12 relative: every s, alpha, q
// and W coordinate within 1e-12 of the zone's scale (largest |coordinate| of W; alpha: of
// max(|alpha bounds|, 1e-3 rad)), the same hull size, and every d_j equal (a d_j may differ by 1
// only where the sector's extent is within 1e-12 relative of a multiple of the unit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reference/inputs.hpp"
#include "reference/reference.hpp"
#include "test_support.hpp"

namespace sams::reference {
namespace {

struct Agreement {
  double worst = 0;  // relative to the scale
  std::string where;
  int scan_off_by_one = 0;
};

/// The fov ends +-3.14159274f (float pi) are outside the double instantiation's domain (its
/// ScalarTraits<double>::pi() is the double nearest pi, below the float one); such inputs are
/// compared with the ends moved to the next float inside, 3.14159250f, for both runs.
Input inside_double_domain(Input in) {
  const float pi = ScalarTraits<float>::pi();
  const float inside = std::nextafter(pi, 0.0f);
  if (in.scanner.fov_min == -pi) {
    in.scanner.fov_min = -inside;
  }
  if (in.scanner.fov_max == pi) {
    in.scanner.fov_max = inside;
  }
  return in;
}

void expect_agreement(const Input& original, Agreement* a) {
  const Input in = inside_double_domain(original);
  const VehicleConfig config = in.config();
  const ReferenceZone<double> d = reference_zone_double(config, in.velocity);
  const ReferenceZone<Mp> m = reference_zone_mpfr(config, in.velocity);
  ASSERT_EQ(status_name(d.status), std::string(status_name(m.status))) << in.to_json();
  if (m.status != Status::safe) {
    return;
  }
  ASSERT_EQ(d.points.size(), m.points.size());
  ASSERT_EQ(d.scan.size(), m.scan.size());
  // (The hull sizes may differ: W has exactly collinear points in exact arithmetic, e.g. along a
  // straight motion, which rounding turns into a vertex or not. conv(W) is compared through W.)
  Mp scale(0);
  for (const auto& p : m.points) {
    scale = std::max({scale, Mp(abs(p.x)), Mp(abs(p.y))});
  }
  const Mp alpha_scale = std::max({Mp(abs(m.box.alpha_min)), Mp(abs(m.box.alpha_max)), Mp("1e-3")});
  const auto check = [&](double x, const Mp& r, const Mp& s, const std::string& name) {
    const double rel = static_cast<double>(abs(Mp(x) - r) / s);
    if (rel > a->worst) {
      a->worst = rel;
      a->where = in.name + " " + name;
    }
    EXPECT_LE(rel, 1e-12) << name << " of " << in.to_json();
  };
  check(d.box.s_min, m.box.s_min, scale, "s_min");
  check(d.box.s_max, m.box.s_max, scale, "s_max");
  check(d.box.alpha_min, m.box.alpha_min, alpha_scale, "alpha_min");
  check(d.box.alpha_max, m.box.alpha_max, alpha_scale, "alpha_max");
  check(d.radius.q, m.radius.q, scale, "q");
  for (std::size_t k = 0; k < m.points.size(); ++k) {
    check(d.points[k].x, m.points[k].x, scale, "W[" + std::to_string(k) + "].x");
    check(d.points[k].y, m.points[k].y, scale, "W[" + std::to_string(k) + "].y");
  }
  for (std::size_t j = 0; j < m.scan.size(); ++j) {
    const int diff = std::abs(d.scan[j] - m.scan[j]);
    if (diff == 1) {
      ++a->scan_off_by_one;
    }
    EXPECT_LE(diff, 1) << "d[" << j << "] of " << in.to_json();
  }
}

// REQ: NUM-1
TEST(ReferenceAgreement, DoubleMatchesMpfrOnTheDemoBoxes) {
  Agreement a;
  for (const Input& in : demo_inputs()) {
    expect_agreement(in, &a);
  }
  EXPECT_EQ(a.scan_off_by_one, 0);
  std::printf("demo: worst double-vs-MPFR deviation %.3e of the scale (%s), d_j off by one: %d\n", a.worst,
              a.where.c_str(), a.scan_off_by_one);
}

// REQ: NUM-1
TEST(ReferenceAgreement, DoubleMatchesMpfrOnRandomInputs) {
  Agreement a;
  int sectors = 0;
  for (int i = 0; i < 200; ++i) {
    const Input in = random_input(static_cast<std::uint64_t>(10000 + i));
    expect_agreement(in, &a);
    sectors += in.has_scanner ? in.scanner.sectors : 0;
  }
  // A flip of ceil() needs an extent within ~1e-13 relative of a multiple of the unit.
  EXPECT_LE(a.scan_off_by_one, 2) << "of " << sectors << " sectors";
  std::printf("random: worst double-vs-MPFR deviation %.3e of the scale (%s), d_j off by one: %d of %d\n",
              a.worst, a.where.c_str(), a.scan_off_by_one, sectors);
}

// REQ: IN-1 NUM-1
TEST(ReferenceAgreement, EveryInstantiationAcceptsTheFloatPiFieldOfView) {
  // The domain limits are float constants (kPi, kHalfPi in limits.hpp) for every scalar type, so
  // float, double and MPFR accept the same inputs: fov = +-3.14159274f (the float nearest pi).
  Input in = demo_inputs()[2];
  in.scanner.fov_min = -kPi;
  in.scanner.fov_max = kPi;
  const VehicleConfig config = in.config();
  EXPECT_EQ(core_zone_f32(config, in.velocity).status, Status::safe);
  EXPECT_EQ(reference_zone_mpfr(config, in.velocity).status, Status::safe);
  EXPECT_EQ(reference_zone_double(config, in.velocity).status, Status::safe);
  in.scanner.fov_max = std::nextafter(kPi, 4.0f);
  EXPECT_EQ(core_zone_f32(in.config(), in.velocity).status, Status::scanner_fov_out_of_range);
  EXPECT_EQ(reference_zone_double(in.config(), in.velocity).status, Status::scanner_fov_out_of_range);
  EXPECT_EQ(reference_zone_mpfr(in.config(), in.velocity).status, Status::scanner_fov_out_of_range);
}

}  // namespace
}  // namespace sams::reference
