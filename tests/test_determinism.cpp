// SPDX-License-Identifier: MIT
// REQ-FILE: DET-1
// DET-1: identical inputs give bit-identical outputs, and the outputs of fixed scenes do not
// drift (golden FNV-1a hashes).
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <vector>

#include "sams/pipeline.hpp"
#include "scenes/demo_vehicle.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

struct Scene {
  const char* name;
  VelocityBox box;
  std::uint64_t golden;  // FNV-1a of the outputs, see output_hash
};

// Golden hashes of the demo vehicle (scenes/demo_vehicle.hpp) on four boxes. They pin the exact
// float results of this build (g++ 12, -O2 -ffp-contract=off, glibc's libm on x86-64). To
// regenerate after an intended change of the core: run
//   build-tests/bin/test_determinism --gtest_filter='*Golden*'
// and copy the "actual" values printed on mismatch here (after checking why they changed).
// Recorded from the core of commit c7fdc2b (step 1* in double with D in double), after the SC-1
// checks of test_sampling passed on the same four boxes.
// These four are the paper's BM (the demo with "braking_model": "paper"): unchanged since c7fdc2b,
// also through -fno-tree-slp-vectorize (corpus/README.md, toolchain-gcc12-slp-float-roundtrip).
const Scene kScenes[] = {
    {"straight", {1.96f, 2.04f, -0.04f, 0.04f}, 0x2908ce11594b85afull},
    {"curve", scenes::demo_velocity_box(), 0x82a3990772a1f9b5ull},
    {"spin", {-0.02f, 0.02f, 0.9f, 1.1f}, 0xdbe96d402afb7280ull},
    {"reverse", {-1.0f, -0.9f, -0.1f, 0.1f}, 0x9ed5c70275379ce3ull},
};
// The same boxes under BM* (the demo's physics, docs/braking-model.md), recorded when BM* was
// added, after BmStar.* and BM3Star.* passed.
const Scene kStarScenes[] = {
    {"straight", {1.96f, 2.04f, -0.04f, 0.04f}, 0xbb38a09ebae3ae2cull},
    {"curve", scenes::demo_velocity_box(), 0x4321dc0ebada47b5ull},
    {"spin", {-0.02f, 0.02f, 0.9f, 1.1f}, 0xd6366548c97c2310ull},
    {"reverse", {-1.0f, -0.9f, -0.1f, 0.1f}, 0xf4b9eea7cddb326eull},
};

struct Output {
  Status status;
  Zone zone;
  std::vector<Vec2> points;
  std::vector<Vec2> hull;
  std::vector<std::int32_t> scan;
};

Output run(const Vehicle& vehicle, const VelocityBox& box) {
  OwnedBuffers buf(vehicle);
  Output out{};
  out.status = compute_zone(vehicle, box, buf.buffers(), &out.zone);
  out.points.assign(buf.points.begin(), buf.points.begin() + out.zone.point_count);
  out.hull.assign(buf.hull.begin(), buf.hull.begin() + out.zone.hull_count);
  out.scan.assign(buf.scan.begin(), buf.scan.begin() + out.zone.scan_count);
  return out;
}

/// FNV-1a over the bytes of W (x, y per point), q, the braking box (s_min, s_max, alpha_min,
/// alpha_max) and the scan (Int32 per sector), in that order. Field by field, so padding never
/// enters.
std::uint64_t output_hash(const Output& o) {
  Fnv1a h;
  for (const Vec2& p : o.points) {
    h.add(&p.x, 4);
    h.add(&p.y, 4);
  }
  h.add(&o.zone.radius.q, 4);
  h.add(&o.zone.box.s_min, 4);
  h.add(&o.zone.box.s_max, 4);
  h.add(&o.zone.box.alpha_min, 4);
  h.add(&o.zone.box.alpha_max, 4);
  for (const std::int32_t d : o.scan) h.add(&d, 4);
  return h.h;
}

class Determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    const scenes::DemoVehicle demo;
    Diagnostic d;
    vehicle_ = std::make_unique<Vehicle>();
    ASSERT_EQ(prepare_vehicle(demo.config(), vehicle_.get(), &d), Status::safe) << describe_string(d);
  }
  std::unique_ptr<Vehicle> vehicle_;
};

TEST_F(Determinism, TwoRunsAreBitIdentical) {
  for (const Scene& scene : kScenes) {
    const Output a = run(*vehicle_, scene.box);
    // A second, separately prepared vehicle and fresh buffers: no hidden state may leak.
    const scenes::DemoVehicle demo;
    auto other = std::make_unique<Vehicle>();
    ASSERT_EQ(prepare_vehicle(demo.config(), other.get()), Status::safe);
    const Output b = run(*other, scene.box);
    const Output c = run(*vehicle_, scene.box);
    ASSERT_EQ(a.status, Status::safe) << scene.name;
    for (const Output* x : {&b, &c}) {
      ASSERT_EQ(x->status, a.status) << scene.name;
      ASSERT_EQ(x->points.size(), a.points.size()) << scene.name;
      ASSERT_EQ(x->hull.size(), a.hull.size()) << scene.name;
      ASSERT_EQ(x->scan.size(), a.scan.size()) << scene.name;
      for (std::size_t k = 0; k < a.points.size(); ++k) {
        ASSERT_EQ(bits_of(x->points[k].x), bits_of(a.points[k].x)) << scene.name << " W " << k;
        ASSERT_EQ(bits_of(x->points[k].y), bits_of(a.points[k].y)) << scene.name << " W " << k;
      }
      for (std::size_t k = 0; k < a.hull.size(); ++k) {
        ASSERT_EQ(bits_of(x->hull[k].x), bits_of(a.hull[k].x)) << scene.name << " hull " << k;
        ASSERT_EQ(bits_of(x->hull[k].y), bits_of(a.hull[k].y)) << scene.name << " hull " << k;
      }
      EXPECT_EQ(bits_of(x->zone.radius.q), bits_of(a.zone.radius.q)) << scene.name;
      EXPECT_EQ(bits_of(x->zone.box.s_min), bits_of(a.zone.box.s_min)) << scene.name;
      EXPECT_EQ(bits_of(x->zone.box.s_max), bits_of(a.zone.box.s_max)) << scene.name;
      EXPECT_EQ(bits_of(x->zone.box.alpha_min), bits_of(a.zone.box.alpha_min)) << scene.name;
      EXPECT_EQ(bits_of(x->zone.box.alpha_max), bits_of(a.zone.box.alpha_max)) << scene.name;
      EXPECT_EQ(x->scan, a.scan) << scene.name;
      EXPECT_EQ(output_hash(*x), output_hash(a)) << scene.name;
    }
  }
}

TEST_F(Determinism, AVehiclePreparedAgainForgetsItsFormerConfiguration) {
  // prepare_vehicle writes only the entries the new configuration has: a Vehicle first prepared
  // with kMaxBrakes brakes, a longer table and more footprint points, then with the demo, must give
  // the freshly prepared demo's outputs bit for bit, so no cycle may read past a count.
  scenes::DemoVehicle big;
  big.brakes.clear();
  for (std::int32_t k = 0; k < kMaxBrakes; ++k) {
    const float a = 0.4f * static_cast<float>(k % 4) - 0.6f;
    big.brakes.push_back(Brake{{a, k < kMaxBrakes / 2 ? 0.3f : -0.3f}, BrakeKind::coulomb, 50.0f + 10.0f * static_cast<float>(k)});
  }
  big.braking.push_back({2.0f * big.braking.back().v, 6.0f * big.braking.back().s});
  big.shape.insert(big.shape.begin() + 1, {0.5f * (big.shape[0].x + big.shape[1].x), 0.5f * (big.shape[0].y + big.shape[1].y) + 0.05f});
  const scenes::DemoVehicle demo;
  ASSERT_GT(big.brakes.size(), demo.brakes.size());
  auto reused = std::make_unique<Vehicle>();
  Diagnostic d;
  ASSERT_EQ(prepare_vehicle(big.config(), reused.get(), &d), Status::safe) << describe_string(d);
  ASSERT_EQ(prepare_vehicle(demo.config(), reused.get(), &d), Status::safe) << describe_string(d);
  for (const Scene& scene : kStarScenes) {
    const Output fresh = run(*vehicle_, scene.box);
    const Output again = run(*reused, scene.box);
    ASSERT_EQ(fresh.status, Status::safe) << scene.name;
    EXPECT_EQ(again.status, fresh.status) << scene.name;
    EXPECT_EQ(output_hash(again), output_hash(fresh)) << scene.name;
  }
}

TEST_F(Determinism, GoldenHashes) {
  scenes::DemoVehicle paper;
  paper.paper_braking_model = true;
  auto bm = std::make_unique<Vehicle>();
  ASSERT_EQ(prepare_vehicle(paper.config(), bm.get()), Status::safe);
  for (const auto& [vehicle, scenes_of] : {std::pair{bm.get(), &kScenes}, std::pair{vehicle_.get(), &kStarScenes}}) {
    for (const Scene& scene : *scenes_of) {
      const Output o = run(*vehicle, scene.box);
      ASSERT_EQ(o.status, Status::safe) << scene.name;
      const std::uint64_t actual = output_hash(o);
      char text[32];
      std::snprintf(text, sizeof text, "0x%016" PRIx64 "ull", actual);
      EXPECT_EQ(actual, scene.golden) << scene.name << (vehicle == bm.get() ? " (BM)" : " (BM*)") << ": actual " << text;
    }
  }
}

TEST(DeterminismHash, HashSeesEveryOutput) {
  // The hash must change when any hashed output changes by one bit (so the golden test can fail).
  Output o{};
  o.status = Status::safe;
  o.points = {{1.0f, 2.0f}};
  o.scan = {5};
  const std::uint64_t base = output_hash(o);
  Output p = o;
  p.points[0].y = std::nextafter(2.0f, 3.0f);
  EXPECT_NE(output_hash(p), base);
  p = o;
  p.zone.radius.q = 1e-30f;
  EXPECT_NE(output_hash(p), base);
  p = o;
  p.zone.box.alpha_max = -0.0f;  // the sign bit alone
  EXPECT_NE(output_hash(p), base);
  p = o;
  p.scan[0] = 6;
  EXPECT_NE(output_hash(p), base);
}

}  // namespace
}  // namespace sams::test
