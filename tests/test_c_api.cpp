// SPDX-License-Identifier: MIT
// The C API (sams/sams.h): its status enum mirrors sams::Status name by name, every function
// gives the C++ API's result bit for bit (DET-1), and the C-only rules (an unprepared vehicle,
// negative counts, step 3* without a scanner, out-of-range status values) hold.
// REQ-FILE: DET-1 IN-1
#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "sams/pipeline.hpp"
#include "sams/sams.h"
#include "scenes/demo_vehicle.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

struct CStatus {
  sams_status value;
  const char* identifier;
};

// Every enumerator of sams_status, by its C identifier.
#define SAMS_C_STATUS(id) CStatus{id, #id}
constexpr CStatus kCStatuses[] = {
    SAMS_C_STATUS(SAMS_SAFE),
    SAMS_C_STATUS(SAMS_VALUE_NOT_FINITE),
    SAMS_C_STATUS(SAMS_SHAPE_EMPTY),
    SAMS_C_STATUS(SAMS_SHAPE_TOO_LARGE),
    SAMS_C_STATUS(SAMS_SHAPE_COORDINATE_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_BRAKING_TABLE_EMPTY),
    SAMS_C_STATUS(SAMS_BRAKING_TABLE_TOO_LARGE),
    SAMS_C_STATUS(SAMS_BRAKING_SPEED_NOT_POSITIVE),
    SAMS_C_STATUS(SAMS_BRAKING_SPEEDS_NOT_INCREASING),
    SAMS_C_STATUS(SAMS_BRAKING_SPEED_TOO_HIGH),
    SAMS_C_STATUS(SAMS_BRAKING_DISTANCE_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_BRAKING_TIME_TOO_LONG),
    SAMS_C_STATUS(SAMS_BRAKING_TABLE_NOT_CONVEX),
    SAMS_C_STATUS(SAMS_LATENCY_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_ARC_SEGMENTS_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_VELOCITY_INTERVAL_REVERSED),
    SAMS_C_STATUS(SAMS_SPEED_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_TURN_RATE_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_SPEED_BEYOND_BRAKING_TABLE),
    SAMS_C_STATUS(SAMS_ARC_SEGMENTS_TOO_FEW),
    SAMS_C_STATUS(SAMS_SCANNER_UNIT_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_SCANNER_SECTORS_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_SCANNER_FOV_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_SCANNER_FOV_REVERSED),
    SAMS_C_STATUS(SAMS_SCANNER_OUTSIDE_SHAPE),
    SAMS_C_STATUS(SAMS_SCAN_OVERFLOW),
    SAMS_C_STATUS(SAMS_CAPACITY_EXCEEDED),
    SAMS_C_STATUS(SAMS_BRAKING_ANGLE_RANGE_TOO_WIDE),
    SAMS_C_STATUS(SAMS_BUFFER_RADIUS_NEGATIVE),
    SAMS_C_STATUS(SAMS_SHAPE_TOO_SMALL),
    SAMS_C_STATUS(SAMS_BRAKING_SPEED_TOO_LOW),
    SAMS_C_STATUS(SAMS_PHYSICS_MASS_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_PHYSICS_BRAKES_EMPTY),
    SAMS_C_STATUS(SAMS_PHYSICS_BRAKES_TOO_MANY),
    SAMS_C_STATUS(SAMS_PHYSICS_BRAKE_KIND_INVALID),
    SAMS_C_STATUS(SAMS_PHYSICS_BRAKE_VISCOUS),
    SAMS_C_STATUS(SAMS_PHYSICS_BRAKE_COEFFICIENT_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_PHYSICS_COORDINATE_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_PHYSICS_INERTIA_OUT_OF_RANGE),
    SAMS_C_STATUS(SAMS_PHYSICS_DISSIPATION_RATIO_TOO_LARGE),
};
#undef SAMS_C_STATUS

// "SAMS_BRAKING_TABLE_NOT_CONVEX" -> "braking_table_not_convex"
std::string snake_name(const char* identifier) {
  std::string name(identifier + std::strlen("SAMS_"));
  for (char& c : name) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return name;
}

TEST(CApiStatus, everyValueOfSamsStatusHasTheCEnumeratorOfItsName) {
  ASSERT_GE(SAMS_STATUS_COUNT, kStatusCount) << "sams_status lacks a value of sams::Status";
  ASSERT_EQ(std::size(kCStatuses), static_cast<std::size_t>(SAMS_STATUS_COUNT));
  std::vector<int> seen(SAMS_STATUS_COUNT, 0);
  for (const CStatus& c : kCStatuses) {
    const int value = static_cast<int>(c.value);
    ASSERT_GE(value, 0);
    ASSERT_LT(value, SAMS_STATUS_COUNT) << c.identifier;
    ++seen[static_cast<std::size_t>(value)];
    if (value >= kStatusCount) {
      // Announced in sams.h before sams::Status has it (the domain rules of 0.2).
      std::printf("skipped %s = %d: not yet a sams::Status (kStatusCount = %d)\n", c.identifier, value,
                  kStatusCount);
      continue;
    }
    EXPECT_EQ(snake_name(c.identifier), status_name(static_cast<Status>(value))) << c.identifier;
    EXPECT_STREQ(sams_status_name(c.value), status_name(static_cast<Status>(value))) << c.identifier;
  }
  for (int value = 0; value < SAMS_STATUS_COUNT; ++value) {
    EXPECT_EQ(seen[static_cast<std::size_t>(value)], 1) << "value " << value;
  }
}

TEST(CApiStatus, aValueThatIsNoStatusIsUnknownAndNeverWrapsOntoOne) {
  for (const int value : {kStatusCount, 255, 256, 256 + 2, 1000, -1}) {
    EXPECT_STREQ(sams_status_name(static_cast<sams_status>(value)), "unknown_status") << value;
    const sams_diagnostic d{static_cast<sams_status>(value), "field", -1, nullptr, 1.0, 2.0};
    char sentence[200];
    sams_describe(&d, sentence, sizeof sentence);
    EXPECT_EQ(std::string(sentence).rfind("unknown_status: field", 0), 0u) << sentence;
  }
}

TEST(CApiVersion, theLibraryReportsTheHeadersVersion) {
  EXPECT_STREQ(sams_version(), SAMS_VERSION_STRING);
  EXPECT_EQ(std::to_string(SAMS_VERSION_MAJOR) + "." + std::to_string(SAMS_VERSION_MINOR) + "." +
                std::to_string(SAMS_VERSION_PATCH),
            sams_version());
}

// The demo vehicle (scenes/demo.json) as C values, and its C++ twin.
struct CDemo {
  scenes::DemoVehicle demo;
  std::vector<sams_vec2> shape;
  std::vector<sams_braking_measurement> braking;
  std::vector<sams_brake> brakes;
  sams_vehicle_config config{};

  CDemo() {
    for (const Vec2& p : demo.shape) {
      shape.push_back({p.x, p.y});
    }
    for (const BrakingMeasurement& m : demo.braking) {
      braking.push_back({m.v, m.s});
    }
    config.shape = shape.data();
    config.shape_count = static_cast<std::int32_t>(shape.size());
    config.braking = braking.data();
    config.braking_count = static_cast<std::int32_t>(braking.size());
    config.latency = demo.latency;
    config.arc_segments = demo.arc_segments;
    config.has_scanner = 1;
    const ScannerConfig& s = demo.scanner;
    config.scanner = {s.x, s.y, s.theta, s.fov_min, s.fov_max, s.sectors, s.unit};
    // The demo's physics (step 1 is BM*), as the C++ twin has it.
    for (const Brake& b : demo.brakes) {
      brakes.push_back({{b.at.x, b.at.y}, static_cast<uint8_t>(b.kind), b.c});
    }
    config.mass = demo.mass;
    config.brakes = brakes.data();
    config.brake_count = static_cast<std::int32_t>(brakes.size());
    config.inertia = demo.inertia;
    config.centroid = {demo.centroid.x, demo.centroid.y};
    config.has_physics = demo.has_physics ? 1 : 0;
    config.paper_braking_model = demo.paper_braking_model ? 1 : 0;
  }
};

std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

template <class A, class B>
void expect_same_points(const A* a, const B* b, std::int32_t n) {
  for (std::int32_t i = 0; i < n; ++i) {
    ASSERT_EQ(bits(a[i].x), bits(b[i].x)) << "point " << i;
    ASSERT_EQ(bits(a[i].y), bits(b[i].y)) << "point " << i;
  }
}

// Owns one cycle's C buffers for a vehicle of K points and N sectors.
struct CBuffers {
  std::vector<sams_vec2> points, scratch, hull;
  std::vector<sams_sampling_vertex> work;
  std::vector<std::int32_t> scan;
  explicit CBuffers(std::int32_t k, std::int32_t n)
      : points(static_cast<std::size_t>(k)), scratch(static_cast<std::size_t>(k)),
        hull(static_cast<std::size_t>(SAMS_HULL_CAPACITY(k))), work(static_cast<std::size_t>(k)),
        scan(static_cast<std::size_t>(n), -7) {}
  sams_zone_buffers view() {
    auto size = [](const auto& v) { return static_cast<std::int32_t>(v.size()); };
    return {points.data(), size(points), scratch.data(), size(scratch), hull.data(), size(hull),
            work.data(),   size(work),   scan.data(),    size(scan)};
  }
};

class CApiDemo : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(prepare_vehicle(c.demo.config(), cpp_vehicle.get()), Status::safe);
    ASSERT_EQ(sams_prepare_vehicle(&c.config, c_vehicle.get(), nullptr), SAMS_SAFE);
  }
  CDemo c;
  std::unique_ptr<Vehicle> cpp_vehicle = std::make_unique<Vehicle>();
  std::unique_ptr<sams_vehicle> c_vehicle = std::make_unique<sams_vehicle>();
  const std::int32_t k = SAMS_ZONE_POINT_COUNT(4, 8);
  const std::int32_t sectors = 540;
  const VelocityBox box = scenes::demo_velocity_box();
  const sams_velocity_box c_box{box.v_min, box.v_max, box.w_min, box.w_max};
};

TEST_F(CApiDemo, computeZoneGivesTheCppZoneBitForBit) {
  const auto storage = std::make_unique<ZoneStorage>();
  Zone zone;
  ASSERT_EQ(compute_zone(*cpp_vehicle, box, storage->buffers(), &zone), Status::safe);
  CBuffers b(k, sectors);
  const sams_zone_buffers buffers = b.view();
  sams_zone c_zone;
  sams_diagnostic why;
  ASSERT_EQ(sams_compute_zone(c_vehicle.get(), &c_box, &buffers, &c_zone, &why), SAMS_SAFE);
  EXPECT_EQ(why.status, SAMS_SAFE);
  const float c_values[] = {c_zone.box.s_min,    c_zone.box.s_max,      c_zone.box.alpha_min, c_zone.box.alpha_max,
                            c_zone.radius.q_a,   c_zone.radius.q_b,     c_zone.radius.q_num,  c_zone.radius.q};
  const float cpp_values[] = {zone.box.s_min,  zone.box.s_max, zone.box.alpha_min,  zone.box.alpha_max,
                              zone.radius.q_a, zone.radius.q_b, zone.radius.q_num, zone.radius.q};
  for (std::size_t i = 0; i < std::size(c_values); ++i) {
    EXPECT_EQ(bits(c_values[i]), bits(cpp_values[i])) << "box/radius value " << i;
  }
  ASSERT_EQ(c_zone.point_count, zone.point_count);
  ASSERT_EQ(c_zone.point_count, k);
  ASSERT_EQ(c_zone.hull_count, zone.hull_count);
  ASSERT_EQ(c_zone.scan_count, sectors);
  expect_same_points(b.points.data(), storage->points.data(), k);
  expect_same_points(b.hull.data(), storage->hull.data(), zone.hull_count);
  for (std::int32_t j = 0; j < sectors; ++j) {
    ASSERT_EQ(b.scan[static_cast<std::size_t>(j)], storage->scan[static_cast<std::size_t>(j)]) << "sector " << j;
  }
}

TEST_F(CApiDemo, eachStepGivesTheCppStepBitForBit) {
  BrakingConfig bm;
  sams_braking_config c_bm;
  ASSERT_EQ(braking_model(*cpp_vehicle, 2.0f, 0.5f, &bm), Status::safe);
  ASSERT_EQ(sams_braking_model(c_vehicle.get(), 2.0f, 0.5f, &c_bm, nullptr), SAMS_SAFE);
  EXPECT_EQ(bits(c_bm.s), bits(bm.s));
  EXPECT_EQ(bits(c_bm.alpha), bits(bm.alpha));

  BrakingBox bb;
  sams_braking_box c_bb;
  ASSERT_EQ(braking_model_interval(*cpp_vehicle, box, &bb), Status::safe);
  ASSERT_EQ(sams_braking_model_interval(c_vehicle.get(), &c_box, &c_bb, nullptr), SAMS_SAFE);
  EXPECT_EQ(bits(c_bb.s_max), bits(bb.s_max));
  EXPECT_EQ(bits(c_bb.alpha_min), bits(bb.alpha_min));

  std::vector<Vec2> arc(static_cast<std::size_t>(4 * 9));
  std::vector<sams_vec2> c_arc(arc.size());
  std::int32_t count = 0;
  std::int32_t c_count = 0;
  ASSERT_EQ(safety_zone(*cpp_vehicle, bm, std::span<Vec2>(arc), &count), Status::safe);
  ASSERT_EQ(sams_safety_zone(c_vehicle.get(), &c_bm, c_arc.data(), 36, &c_count, nullptr), SAMS_SAFE);
  ASSERT_EQ(c_count, count);
  expect_same_points(c_arc.data(), arc.data(), count);

  std::vector<Vec2> w(static_cast<std::size_t>(k));
  CBuffers b(k, sectors);
  BufferRadius r;
  sams_buffer_radius c_r;
  ASSERT_EQ(safety_zone_interval(*cpp_vehicle, bb, std::span<Vec2>(w), &count, &r), Status::safe);
  ASSERT_EQ(sams_safety_zone_interval(c_vehicle.get(), &c_bb, b.points.data(), k, &c_count, &c_r, nullptr),
            SAMS_SAFE);
  ASSERT_EQ(c_count, count);
  expect_same_points(b.points.data(), w.data(), count);
  EXPECT_EQ(bits(c_r.q), bits(r.q));

  std::vector<Vec2> scratch(w.size());
  std::vector<Vec2> hull(static_cast<std::size_t>(hull_capacity(k)));
  std::int32_t hull_count = 0;
  std::int32_t c_hull_count = 0;
  ASSERT_EQ(convex_hull(std::span<const Vec2>(w), std::span<Vec2>(scratch), std::span<Vec2>(hull), &hull_count),
            Status::safe);
  ASSERT_EQ(sams_convex_hull(b.points.data(), k, b.scratch.data(), k, b.hull.data(), SAMS_HULL_CAPACITY(k),
                             &c_hull_count, nullptr),
            SAMS_SAFE);
  ASSERT_EQ(c_hull_count, hull_count);
  expect_same_points(b.hull.data(), hull.data(), hull_count);

  std::vector<SamplingVertexOf<float>> work(static_cast<std::size_t>(hull_count));
  std::vector<std::int32_t> scan(static_cast<std::size_t>(sectors));
  ASSERT_EQ(sampling(cpp_vehicle->scanner, std::span<const Vec2>(hull.data(), static_cast<std::size_t>(hull_count)),
                     r.q, std::span<SamplingVertexOf<float>>(work), std::span<std::int32_t>(scan)),
            Status::safe);
  ASSERT_EQ(sams_sampling(c_vehicle.get(), b.hull.data(), c_hull_count, c_r.q, b.work.data(), k, b.scan.data(),
                          sectors, nullptr),
            SAMS_SAFE);
  for (std::int32_t j = 0; j < sectors; ++j) {
    ASSERT_EQ(b.scan[static_cast<std::size_t>(j)], scan[static_cast<std::size_t>(j)]) << "sector " << j;
  }
}

TEST_F(CApiDemo, aRejectedConfigurationLeavesThePreparedVehicleUsable) {
  CBuffers before(k, sectors);
  CBuffers after(k, sectors);
  sams_zone_buffers buffers = before.view();
  sams_zone zone_before;
  sams_zone zone_after;
  ASSERT_EQ(sams_compute_zone(c_vehicle.get(), &c_box, &buffers, &zone_before, nullptr), SAMS_SAFE);
  c.config.latency = 11.0f;
  sams_diagnostic why;
  EXPECT_EQ(sams_prepare_vehicle(&c.config, c_vehicle.get(), &why), SAMS_LATENCY_OUT_OF_RANGE);
  EXPECT_EQ(why.status, SAMS_LATENCY_OUT_OF_RANGE);
  EXPECT_STREQ(why.field, "latency");
  EXPECT_EQ(sams_validate_vehicle(&c.config, nullptr), SAMS_LATENCY_OUT_OF_RANGE);
  buffers = after.view();
  ASSERT_EQ(sams_compute_zone(c_vehicle.get(), &c_box, &buffers, &zone_after, nullptr), SAMS_SAFE);
  expect_same_points(after.points.data(), before.points.data(), k);
  EXPECT_EQ(after.scan, before.scan);
}

TEST_F(CApiDemo, aBufferTooSmallFailsBeforeAnythingIsWritten) {
  CBuffers b(k, sectors);
  sams_zone_buffers buffers = b.view();
  for (const std::int32_t capacity : {k - 1, 0, -5}) {
    buffers.points_capacity = capacity;
    sams_zone zone;
    sams_diagnostic why;
    EXPECT_EQ(sams_compute_zone(c_vehicle.get(), &c_box, &buffers, &zone, &why), SAMS_CAPACITY_EXCEEDED);
    EXPECT_STREQ(why.field, "points");
    EXPECT_EQ(why.value, capacity > 0 ? capacity : 0);
    EXPECT_EQ(why.limit, k);
    EXPECT_EQ(zone.point_count, 0);
    EXPECT_EQ(b.scan[0], -7) << "scan written";
  }
  sams_diagnostic why;
  std::int32_t hull_count = 5;
  EXPECT_EQ(sams_convex_hull(b.points.data(), k, b.scratch.data(), k - 1, b.hull.data(), 2 * k, &hull_count, &why),
            SAMS_CAPACITY_EXCEEDED);
  EXPECT_STREQ(why.field, "scratch");
  EXPECT_EQ(hull_count, 0);
  EXPECT_EQ(sams_convex_hull(b.points.data(), k, b.scratch.data(), k, b.hull.data(), 2 * k - 1, &hull_count, &why),
            SAMS_CAPACITY_EXCEEDED);
  EXPECT_STREQ(why.field, "hull");
  EXPECT_EQ(why.limit, 2 * k);
  EXPECT_EQ(sams_convex_hull(b.points.data(), -1, b.scratch.data(), k, b.hull.data(), 2 * k, &hull_count, &why),
            SAMS_SHAPE_EMPTY);
  EXPECT_STREQ(why.field, "points");
}

TEST(CApiVehicle, anUnpreparedVehicleIsTheEmptyConfiguration) {
  const auto vehicle = std::make_unique<sams_vehicle>();
  std::memset(vehicle.get(), 0, sizeof *vehicle);
  const sams_velocity_box box{1.0f, 1.0f, 0.0f, 0.0f};
  sams_vec2 points[8];
  sams_diagnostic why;
  sams_zone zone;
  const sams_zone_buffers buffers{points, 8, points, 8, points, 8, nullptr, 0, nullptr, 0};
  EXPECT_EQ(sams_compute_zone(vehicle.get(), &box, &buffers, &zone, &why), SAMS_SHAPE_EMPTY);
  EXPECT_STREQ(why.field, "vehicle");
  sams_braking_config bm{1.0f, 1.0f};
  EXPECT_EQ(sams_braking_model(vehicle.get(), 1.0f, 0.0f, &bm, nullptr), SAMS_SHAPE_EMPTY);
  EXPECT_EQ(bm.s, 0.0f);
  sams_braking_box bb;
  EXPECT_EQ(sams_braking_model_interval(vehicle.get(), &box, &bb, nullptr), SAMS_SHAPE_EMPTY);
  std::int32_t count = 3;
  EXPECT_EQ(sams_safety_zone(vehicle.get(), &bm, points, 8, &count, nullptr), SAMS_SHAPE_EMPTY);
  EXPECT_EQ(count, 0);
  sams_buffer_radius r{1.0f, 1.0f, 1.0f, 1.0f};
  count = 3;  // a refused call writes no points, and says so
  EXPECT_EQ(sams_safety_zone_interval(vehicle.get(), &bb, points, 8, &count, &r, nullptr), SAMS_SHAPE_EMPTY);
  EXPECT_EQ(count, 0);
  EXPECT_EQ(r.q, 0.0f);
  std::int32_t scan[4];
  sams_sampling_vertex work[4];
  EXPECT_EQ(sams_sampling(vehicle.get(), points, 4, 0.1f, work, 4, scan, 4, nullptr), SAMS_SHAPE_EMPTY);
}

TEST(CApiVehicle, negativeCountsReadAsEmpty) {
  CDemo c;
  c.config.shape_count = -1;
  EXPECT_EQ(sams_validate_vehicle(&c.config, nullptr), SAMS_SHAPE_EMPTY);
  c.config.shape_count = 4;
  c.config.braking_count = -3;
  EXPECT_EQ(sams_validate_vehicle(&c.config, nullptr), SAMS_BRAKING_TABLE_EMPTY);
}

TEST(CApiVehicle, stepThreeWithoutAScannerIsRefused) {
  CDemo c;
  c.config.has_scanner = 0;
  const auto vehicle = std::make_unique<sams_vehicle>();
  ASSERT_EQ(sams_prepare_vehicle(&c.config, vehicle.get(), nullptr), SAMS_SAFE);
  sams_vec2 hull[4] = {{-0.25f, -0.3f}, {0.45f, -0.3f}, {0.45f, 0.3f}, {-0.25f, 0.3f}};
  sams_sampling_vertex work[4];
  std::int32_t scan[4];
  sams_diagnostic why;
  EXPECT_EQ(sams_sampling(vehicle.get(), hull, 4, 0.1f, work, 4, scan, 4, &why), SAMS_SCANNER_SECTORS_OUT_OF_RANGE);
  EXPECT_STREQ(why.field, "scanner");
  EXPECT_STREQ(why.member, "sectors");
}

// The demo AGV's physics (80 kg, Coulomb 120 N at (0, +/-0.25), the footprint's moments) on the
// demo vehicle, given through the C struct and through the C++ one.
struct CPhysicsDemo : CDemo {
  sams_brake brakes[SAMS_MAX_BRAKES + 1]{};
  VehicleSpec spec;

  CPhysicsDemo() {
    for (sams_brake& b : brakes) {
      b = sams_brake{{0.0f, 0.25f}, SAMS_BRAKE_COULOMB, 120.0f};
    }
    brakes[1].at.y = -0.25f;
    config.has_physics = 1;
    config.mass = 80.0f;
    config.brakes = brakes;
    config.brake_count = 2;
    config.inertia = 6.46666718f;
    config.centroid = {0.1f, 0.0f};
    spec = VehicleSpec::from(demo.config());
    spec.has_physics = true;
    spec.mass = 80.0f;
    spec.brakes = {Brake{{0.0f, 0.25f}, BrakeKind::coulomb, 120.0f}, Brake{{0.0f, -0.25f}, BrakeKind::coulomb, 120.0f}};
    spec.inertia = 6.46666718f;
    spec.centroid = {0.1f, 0.0f};
  }
};

TEST(CApiVehicle, physicsGivesTheCppBrakingModelBitForBit) {
  for (const bool paper : {false, true}) {
    CPhysicsDemo c;
    c.config.paper_braking_model = paper ? 1 : 0;
    c.spec.paper_braking_model = paper;
    const auto cpp_vehicle = std::make_unique<Vehicle>();
    const auto c_vehicle = std::make_unique<sams_vehicle>();
    const auto plain_vehicle = std::make_unique<Vehicle>();
    ASSERT_EQ(prepare_vehicle(c.spec.config(), cpp_vehicle.get()), Status::safe);
    ASSERT_EQ(sams_prepare_vehicle(&c.config, c_vehicle.get(), nullptr), SAMS_SAFE);
    scenes::DemoVehicle plain = c.demo;
    plain.has_physics = false;  // the demo without its physics: the paper's BM
    ASSERT_EQ(prepare_vehicle(plain.config(), plain_vehicle.get()), Status::safe);
    bool differs_from_bm = false;
    for (const auto& [v, w] : {std::pair{2.0f, 0.0f}, {2.0f, 0.5f}, {0.0f, 1.0f}, {-1.0f, -0.3f}}) {
      BrakingConfig bm, plain;
      sams_braking_config c_bm;
      ASSERT_EQ(braking_model(*cpp_vehicle, v, w, &bm), Status::safe);
      ASSERT_EQ(braking_model(*plain_vehicle, v, w, &plain), Status::safe);
      ASSERT_EQ(sams_braking_model(c_vehicle.get(), v, w, &c_bm, nullptr), SAMS_SAFE);
      EXPECT_EQ(bits(c_bm.s), bits(bm.s)) << v << ", " << w;
      EXPECT_EQ(bits(c_bm.alpha), bits(bm.alpha)) << v << ", " << w;
      differs_from_bm = differs_from_bm || bits(bm.s) != bits(plain.s) || bits(bm.alpha) != bits(plain.alpha);
    }
    // The physics reaches the core: BM* unless the paper's BM is asked for.
    EXPECT_EQ(differs_from_bm, !paper);
  }
}

TEST(CApiVehicle, physicsIsCheckedAsInCpp) {
  const struct {
    const char* what;
    void (*change)(CPhysicsDemo*);
    sams_status status;
  } cases[] = {
      {"viscous", [](CPhysicsDemo* c) { c->brakes[1].kind = SAMS_BRAKE_VISCOUS; }, SAMS_PHYSICS_BRAKE_VISCOUS},
      {"kind 9", [](CPhysicsDemo* c) { c->brakes[1].kind = 9; }, SAMS_PHYSICS_BRAKE_KIND_INVALID},
      {"17 brakes", [](CPhysicsDemo* c) { c->config.brake_count = SAMS_MAX_BRAKES + 1; }, SAMS_PHYSICS_BRAKES_TOO_MANY},
      {"negative count", [](CPhysicsDemo* c) { c->config.brake_count = -1; }, SAMS_PHYSICS_BRAKES_EMPTY},
      {"mass 0", [](CPhysicsDemo* c) { c->config.mass = 0.0f; }, SAMS_PHYSICS_MASS_OUT_OF_RANGE},
      {"small J", [](CPhysicsDemo* c) { c->config.inertia = 0.5f; }, SAMS_PHYSICS_INERTIA_OUT_OF_RANGE},
  };
  for (const auto& k : cases) {
    CPhysicsDemo c;
    k.change(&c);
    sams_diagnostic why;
    EXPECT_EQ(sams_validate_vehicle(&c.config, &why), k.status) << k.what;
    EXPECT_EQ(std::strncmp(why.field, "physics.", 8), 0) << k.what << ": " << why.field;
    c.config.has_physics = 0;  // the same fields without has_physics are not read
    EXPECT_EQ(sams_validate_vehicle(&c.config, nullptr), SAMS_SAFE) << k.what;
  }
}

TEST(CApiDescribe, theSentenceIsTheCppOne) {
  CDemo c;
  c.braking[1].s = 0.2f;  // below s_1: the second slope is negative
  sams_diagnostic why;
  ASSERT_NE(sams_validate_vehicle(&c.config, &why), SAMS_SAFE);
  Diagnostic d;
  VehicleSpec spec;
  spec.shape = c.demo.shape;
  spec.braking = {{1.25f, 0.30f}, {2.5f, 0.2f}};
  spec.latency = c.demo.latency;
  spec.has_scanner = true;
  spec.scanner = c.demo.scanner;
  ASSERT_EQ(static_cast<int>(validate_vehicle(spec.config(), &d)), static_cast<int>(why.status));
  char sentence[300];
  const std::size_t needed = sams_describe(&why, sentence, sizeof sentence);
  EXPECT_EQ(sentence, describe_string(d));
  EXPECT_EQ(needed, std::strlen(sentence));
  EXPECT_EQ(sams_describe(&why, nullptr, 0), needed);
}

}  // namespace
}  // namespace sams::test
