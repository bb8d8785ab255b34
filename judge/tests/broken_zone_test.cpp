// SPDX-License-Identifier: MIT
// The oracles catch deliberately broken zones: a correct float32 core zone is taken and broken in
// one way; the oracle responsible must reject it (and the unbroken zone must pass, so the
// detection is due to the break).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "judge/num1.hpp"
#include "reference/inputs.hpp"
#include "judge/sc1.hpp"
#include "judge/suite.hpp"
#include "reference/oracle_points.hpp"
#include "reference/oracle_scan.hpp"
#include "reference/reference.hpp"

namespace sams::reference {
namespace {

using namespace sams::judge;

using oracle::P2;
using oracle::Real;

Input demo(const char* name) {
  for (const Input& in : demo_inputs()) {
    if (in.name == name) {
      return in;
    }
  }
  ADD_FAILURE() << "no demo input " << name;
  return {};
}

struct Zones {
  ReferenceZone<float> zone;
  ReferenceZone<Mp> ref;
};

Zones zones_of(const Input& in) {
  Zones z{core_zone_f32(in.config(), in.velocity), reference_zone_mpfr(in.config(), in.velocity)};
  // Fatal: the broken-zone checks index into the zone.
  if (z.zone.status != Status::safe || z.ref.status != Status::safe) {
    ADD_FAILURE() << in.to_json() << ": " << status_name(z.zone.status) << " / " << status_name(z.ref.status);
    throw std::runtime_error("the demo zone was refused");
  }
  return z;
}

// REQ: SZ-2
TEST(BrokenZones, HalvedBufferIsCaughtBySweptArcs) {
  // Where the buffer is needed: a robot of the smallest size the domain allows (one point at
  // D = 2 mm, so q ~ q_A + q_num) driving 2 m/s with a turn-rate interval around 0. The end
  // points of the configurations between the alpha corners bulge beyond the chord of the corner
  // end points by ~ s h^2 / 6 = q_A, which the corner motions' own sweeps do not cover; half of q
  // leaves them outside.
  Input in = demo("demo/straight");
  in.has_physics = false;  // a 2 mm point vehicle: the demo AGV's physics does not fit it
  in.shape = {{0.002f, 0.0f}};
  in.scanner.x = 0.002f;
  in.scanner.y = 0.0f;
  in.velocity = {1.96f, 2.04f, -0.8f, 0.8f};
  Zones z = zones_of(in);
  ASSERT_TRUE(judge::check_zone(in.config(), in.velocity, z.zone, z.ref).holds());
  z.zone.radius.q /= 2;
  const judge::SuiteReport r = judge::check_zone(in.config(), in.velocity, z.zone, z.ref);
  EXPECT_FALSE(r.sz2.holds) << r.summary();
  EXPECT_FALSE(r.sz3.holds) << r.summary();
  EXPECT_TRUE(r.sc1.failed()) << r.summary();  // the scan of the full q is now too large for the zone
  EXPECT_NE(r.sc1.witness.find("not tight"), std::string::npos) << r.sc1.summary();
  const Comparison c = compare_zones(z.zone, z.ref, in.config());
  EXPECT_FALSE(c.num1_holds);
  // q itself is beyond its bound (the worst output may be a d_j: the scan of the full q is now
  // many units above the exact scan of the halved zone).
  ASSERT_EQ(c.scalars.back().name, std::string("q"));
  EXPECT_GT(c.scalars.back().error, 1.0);
  EXPECT_FALSE(c.num2_holds);
}

// REQ: BM-2
TEST(BrokenZones, ShrunkBrakingBoxIsCaughtByBrakingCoverage) {
  const Input in = demo("demo/curve");
  Zones z = zones_of(in);
  ASSERT_TRUE(judge::check_zone(in.config(), in.velocity, z.zone, z.ref).holds());
  z.zone.box.s_max *= 0.9f;
  const judge::SuiteReport r = judge::check_zone(in.config(), in.velocity, z.zone, z.ref);
  EXPECT_FALSE(r.bm2.holds) << r.summary();
  EXPECT_STREQ(r.bm2.worst_bound, "s_max");
}

// REQ: SZ-2
TEST(BrokenZones, DroppedQuarterOfPointsIsCaughtBySweptArcs) {
  const Input in = demo("demo/curve");
  Zones z = zones_of(in);
  ASSERT_TRUE(judge::check_zone(in.config(), in.velocity, z.zone, z.ref).holds());
  // The last quarter of W: most of the (s_max, alpha_max) corner motion, the far end of the zone.
  z.zone.points.resize(z.zone.points.size() - z.zone.points.size() / 4);
  const judge::SuiteReport r = judge::check_zone(in.config(), in.velocity, z.zone, z.ref);
  EXPECT_FALSE(r.sz2.holds) << r.summary();
  EXPECT_FALSE(r.sz3.holds) << r.summary();
  EXPECT_FALSE(compare_zones(z.zone, z.ref, in.config()).num2_holds);
}

// REQ: SZ-2
TEST(BrokenZones, ArcEndPointsInsteadOfTangentPointsAreCaughtBySweptArcs) {
  // A fast spin with few segments: the sub-arcs bulge beyond their chords by
  // D (1 - cos(alpha / 2L)) ~ 4 mm, more than q (~1 mm).
  Input in = demo("demo/spin");
  in.arc_segments = 5;
  in.velocity = {-0.02f, 0.02f, 2.9f, 3.1f};
  Zones z = zones_of(in);
  ASSERT_TRUE(judge::check_zone(in.config(), in.velocity, z.zone, z.ref).holds());
  // The broken step 2: T(j s/L, j alpha/L) R_i for j = 0 .. L (points on the arcs) instead of
  // T(j s/L, j alpha/L) V0 for j < L and the end point.
  const int l = in.arc_segments;
  const std::vector<P2> shape = oracle::to_oracle_points(in.shape);
  const BrakingBox& b = z.zone.box;
  std::vector<Vec2> broken(in.shape.begin(), in.shape.end());
  std::vector<P2> corner_motion;  // the (s_max, alpha_max) motion alone, for SZ-1
  for (const float s : {b.s_min, b.s_max}) {
    for (const float a : {b.alpha_min, b.alpha_max}) {
      corner_motion.assign(shape.begin(), shape.end());
      for (const P2& r : shape) {
        for (int j = 0; j <= l; ++j) {
          const P2 p = oracle::motion(Real(s) * j / l, Real(a) * j / l, r);
          broken.push_back({static_cast<float>(p.x), static_cast<float>(p.y)});
          corner_motion.push_back(p);
        }
      }
    }
  }
  ASSERT_EQ(broken.size(), z.zone.points.size());
  // SZ-1 on the one motion: conv(R u points) must contain the arcs; the chords do not.
  const std::vector<P2> footprint = oracle::footprint_samples(in.shape, 3);
  const oracle::SweepReport sz1 =
      judge::sweep_motion(footprint, b.s_max, b.alpha_max, judge::FastZone(corner_motion, 0), judge::SweepPlan{});
  EXPECT_FALSE(sz1.holds);
  EXPECT_GT(sz1.worst_excess, 1e-3L);
  // SZ-2 on the whole broken zone, with its buffer.
  z.zone.points = broken;
  const judge::SuiteReport r = judge::check_zone(in.config(), in.velocity, z.zone, z.ref);
  EXPECT_FALSE(r.sz2.holds) << r.summary();
}

// REQ: SC-1
TEST(BrokenZones, SectorMaximumAtTheCentreRayOnlyIsCaughtByScanCoverage) {
  // Few, wide sectors: the zone's extent varies a lot across each.
  Input in = demo("demo/curve");
  in.scanner.sectors = 8;
  Zones z = zones_of(in);
  ASSERT_TRUE(judge::check_zone(in.config(), in.velocity, z.zone, z.ref).holds());
  const std::vector<P2> w = oracle::to_oracle_points(z.zone.points);
  const std::vector<P2> hull = oracle::exact_hull(oracle::to_scanner_frame(w, in.scanner));
  const std::vector<Real> angles = oracle::sector_angles(in.scanner);
  for (std::size_t j = 0; j < z.zone.scan.size(); ++j) {
    const Real centre = (angles[j] + angles[j + 1]) / 2;
    const Real extent = oracle::ray_extent(hull, z.zone.radius.q, centre);
    z.zone.scan[j] = static_cast<std::int32_t>(std::ceil(extent / Real(in.scanner.unit)));
  }
  const Verdict r = judge_sc1(std::span<const P2>(w), z.zone.radius.q, in.scanner, z.zone.scan);
  EXPECT_TRUE(r.failed());
  EXPECT_NE(r.witness.find("not covered"), std::string::npos) << r.summary();
  EXPECT_GT(r.worst, 1);
}

}  // namespace
}  // namespace sams::reference
