// SPDX-License-Identifier: MIT
// REQ-FILE: IN-1
// IN-1: every input outside SPEC §3 gets its specific status (never "safe"), the Diagnostic names
// the field / index / member, describe() says so in a sentence, and no buffer is written past its
// capacity. One test per sams::Status; each domain limit is probed one float ulp inside (must be
// accepted) and one ulp outside (must be rejected), with std::nextafter.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sams/pipeline.hpp"
#include "scenes/demo_vehicle.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kDenorm = std::numeric_limits<float>::denorm_min();
constexpr float kPiF = 3.14159265358979323846f;

float up(float x) { return std::nextafter(x, kInf); }
float down(float x) { return std::nextafter(x, -kInf); }

/// The demo vehicle with its scanner (SPEC §5 example).
VehicleSpec demo_spec() {
  return with_scanner(demo_paper_spec(), scenes::DemoVehicle{}.scanner);
}

VehicleSpec no_scanner(VehicleSpec v) {
  v.has_scanner = false;
  return v;
}

/// Diagnostic names exactly field / index / member, and describe() is one sentence that names
/// the status and the field (and index) and ends with a full stop.
void expect_diagnostic(const Diagnostic& d, Status status, const char* field, std::int32_t index,
                       const char* member) {
  EXPECT_EQ(d.status, status) << status_name(d.status);
  ASSERT_NE(d.field, nullptr);
  EXPECT_STREQ(d.field, field);
  EXPECT_EQ(d.index, index);
  if (member == nullptr) {
    EXPECT_EQ(d.member, nullptr) << d.member;
  } else {
    ASSERT_NE(d.member, nullptr);
    EXPECT_STREQ(d.member, member);
  }
  if (status == Status::value_not_finite) {
    EXPECT_EQ(d.limit, 0.0) << "a non-finite value breaks no limit";
  }
  const std::string text = describe_string(d);
  EXPECT_NE(text.find(field), std::string::npos) << text;
  EXPECT_NE(text.find(status_name(status)), std::string::npos) << text;
  if (index >= 0) {
    EXPECT_NE(text.find("[" + std::to_string(index) + "]"), std::string::npos) << text;
  }
  if (member != nullptr) {
    EXPECT_NE(text.find(member), std::string::npos) << text;
  }
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '.') << text;
}

/// validate_vehicle and prepare_vehicle both reject; prepare leaves the vehicle untouched.
/// Returns validate_vehicle's diagnostic, for the callers that check its value and limit too.
Diagnostic expect_config_rejected(const VehicleSpec& spec, Status status, const char* field,
                                  std::int32_t index, const char* member = nullptr) {
  Diagnostic d;
  EXPECT_EQ(validate_vehicle(spec.config(), &d), status) << status_name(status);
  expect_diagnostic(d, status, field, index, member);
  auto vehicle = std::make_unique<Vehicle>();
  vehicle->shape_count = -7;  // marker: "written only when the result is safe"
  vehicle->braking_count = -7;
  Diagnostic d2;
  EXPECT_EQ(prepare_vehicle(spec.config(), vehicle.get(), &d2), status);
  expect_diagnostic(d2, status, field, index, member);
  EXPECT_EQ(vehicle->shape_count, -7);
  EXPECT_EQ(vehicle->braking_count, -7);
  return d;
}

void expect_config_accepted(const VehicleSpec& spec, const char* what) {
  Diagnostic d;
  d.status = Status::capacity_exceeded;  // must be reset by accept
  EXPECT_EQ(validate_vehicle(spec.config(), &d), Status::safe) << what << ": " << describe_string(d);
  EXPECT_EQ(d.status, Status::safe);
}

// ----- caller buffers with sentinels -----------------------------------------------------------------

constexpr Vec2 kSentinelPoint{-4242.0f, 4242.0f};
constexpr std::int32_t kSentinelScan = -99;
constexpr std::size_t kGuard = 16;

SamplingVertexOf<float> sentinel_vertex() {
  SamplingVertexOf<float> v;
  v.x = v.y = v.nx = v.ny = v.norm = v.arc_start = v.edge_start = -4242.5;
  return v;
}

/// Buffers of chosen sizes, each inside a vector with kGuard extra sentinel elements.
struct GuardedBuffers {
  std::vector<Vec2> points, scratch, hull;
  std::vector<SamplingVertexOf<float>> sampling;
  std::vector<std::int32_t> scan;
  std::size_t n_points, n_scratch, n_hull, n_sampling, n_scan;

  GuardedBuffers(std::size_t p, std::size_t s, std::size_t h, std::size_t w, std::size_t n)
      : points(p + kGuard, kSentinelPoint), scratch(s + kGuard, kSentinelPoint), hull(h + kGuard, kSentinelPoint),
        sampling(w + kGuard, sentinel_vertex()), scan(n + kGuard, kSentinelScan),
        n_points(p), n_scratch(s), n_hull(h), n_sampling(w), n_scan(n) {}

  static GuardedBuffers exact(const Vehicle& v) {
    const auto k = static_cast<std::size_t>(zone_point_count(v.shape_count, v.arc_segments));
    const auto n = static_cast<std::size_t>(v.has_scanner ? v.scanner.config.sectors : 0);
    return GuardedBuffers(k, k, 2 * k, k, n);
  }

  ZoneBuffers buffers() {
    return {std::span(points.data(), n_points), std::span(scratch.data(), n_scratch),
            std::span(hull.data(), n_hull), std::span(sampling.data(), n_sampling),
            std::span(scan.data(), n_scan)};
  }

  static bool same(const Vec2& a, const Vec2& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
  static bool same(const SamplingVertexOf<float>& a, const SamplingVertexOf<float>& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
  }

  /// Every element from `from(size)` on is still the sentinel.
  template <class T, class F>
  static bool intact(const std::vector<T>& v, std::size_t from, const T& sentinel, F eq) {
    for (std::size_t i = from; i < v.size(); ++i) {
      if (!eq(v[i], sentinel)) return false;
    }
    return true;
  }
  /// whole = false: only the guard elements past each span; true: every element.
  bool sentinels_intact(bool whole) const {
    const bool all = whole;
    const auto eq2 = [](const Vec2& a, const Vec2& b) { return same(a, b); };
    const auto eqv = [](const SamplingVertexOf<float>& a, const SamplingVertexOf<float>& b) { return same(a, b); };
    const auto eqi = [](std::int32_t a, std::int32_t b) { return a == b; };
    return intact(points, all ? 0 : n_points, kSentinelPoint, eq2) &&
           intact(scratch, all ? 0 : n_scratch, kSentinelPoint, eq2) &&
           intact(hull, all ? 0 : n_hull, kSentinelPoint, eq2) &&
           intact(sampling, all ? 0 : n_sampling, sentinel_vertex(), eqv) &&
           intact(scan, all ? 0 : n_scan, kSentinelScan, eqi);
  }
  bool guards_intact() const { return sentinels_intact(false); }
  bool untouched() const { return sentinels_intact(true); }
};

bool zone_is_empty(const Zone& z) {
  return z.point_count == 0 && z.hull_count == 0 && z.scan_count == 0 && z.radius.q == 0.0f &&
         z.box.s_min == 0.0f && z.box.s_max == 0.0f && z.box.alpha_min == 0.0f && z.box.alpha_max == 0.0f;
}

Zone garbage_zone() {
  Zone z;
  z.point_count = 77;
  z.hull_count = 77;
  z.scan_count = 77;
  z.radius.q = 7.0f;
  z.box = {1, 2, 3, 4};
  return z;
}

/// compute_zone rejects the velocity box: status, diagnostic, empty zone, guards intact.
void expect_cycle_rejected(const Vehicle& vehicle, const VelocityBox& box, Status status, const char* field,
                           std::int32_t index, const char* member = nullptr) {
  GuardedBuffers buf = GuardedBuffers::exact(vehicle);
  Zone zone = garbage_zone();
  Diagnostic d;
  EXPECT_EQ(compute_zone(vehicle, box, buf.buffers(), &zone, &d), status) << status_name(status);
  expect_diagnostic(d, status, field, index, member);
  EXPECT_TRUE(zone_is_empty(zone)) << "a rejected cycle must leave an empty zone";
  EXPECT_TRUE(buf.guards_intact()) << "written past a buffer's capacity";
}

void expect_cycle_safe(const Vehicle& vehicle, const VelocityBox& box, const char* what) {
  GuardedBuffers buf = GuardedBuffers::exact(vehicle);
  Zone zone;
  Diagnostic d;
  EXPECT_EQ(compute_zone(vehicle, box, buf.buffers(), &zone, &d), Status::safe) << what << ": " << describe_string(d);
  EXPECT_TRUE(buf.guards_intact()) << what << ": written past a buffer's capacity";
}

// ----- statuses of the configuration -------------------------------------------------------------------

TEST(InvalidInput, ValueNotFinite) {
  const VehicleSpec base = demo_spec();
  // One non-finite number in the demo vehicle each, and the field / index / member it is named by.
  const struct {
    void (*spoil)(VehicleSpec&);
    const char* field;
    std::int32_t index;
    const char* member;
  } cases[] = {
      {[](VehicleSpec& s) { s.shape[1].y = kNaN; }, "shape", 1, "y"},
      {[](VehicleSpec& s) { s.shape[3].x = kInf; }, "shape", 3, "x"},
      {[](VehicleSpec& s) { s.shape[0].x = -kInf; }, "shape", 0, "x"},
      {[](VehicleSpec& s) { s.braking[0].v = kNaN; }, "braking", 0, "v"},
      {[](VehicleSpec& s) { s.braking[1].s = kInf; }, "braking", 1, "s"},
      {[](VehicleSpec& s) { s.latency = kNaN; }, "latency", -1, nullptr},
      {[](VehicleSpec& s) { s.latency = kInf; }, "latency", -1, nullptr},
      {[](VehicleSpec& s) { s.scanner.x = kInf; }, "scanner.pose", 0, nullptr},
      {[](VehicleSpec& s) { s.scanner.y = kNaN; }, "scanner.pose", 1, nullptr},
      {[](VehicleSpec& s) { s.scanner.theta = kNaN; }, "scanner.pose", 2, nullptr},
      {[](VehicleSpec& s) { s.scanner.fov_min = -kInf; }, "scanner.fov", 0, nullptr},
      {[](VehicleSpec& s) { s.scanner.fov_max = kInf; }, "scanner.fov", 1, nullptr},
      {[](VehicleSpec& s) { s.scanner.unit = kNaN; }, "scanner.unit", -1, nullptr},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("case " + std::to_string(&c - cases));
    VehicleSpec s = base;
    c.spoil(s);
    expect_config_rejected(s, Status::value_not_finite, c.field, c.index, c.member);
  }
  {
    // Without a scanner its fields are not read: a NaN there is not an error.
    VehicleSpec s = no_scanner(base);
    s.scanner.unit = kNaN;
    expect_config_accepted(s, "unused scanner");
  }
  {
    // Subnormal numbers are finite: a subnormal coordinate and latency are in the domain.
    VehicleSpec s = no_scanner(base);
    s.shape[0].y = kDenorm;
    s.latency = kDenorm;
    expect_config_accepted(s, "subnormal shape and latency");
  }
}

TEST(InvalidInput, ValueNotFiniteInTheCycle) {
  auto vehicle = prepare(demo_spec());
  ASSERT_NE(vehicle, nullptr);
  expect_cycle_rejected(*vehicle, {kNaN, 1.0f, 0.0f, 0.1f}, Status::value_not_finite, "velocity", 0, "v");
  expect_cycle_rejected(*vehicle, {0.0f, 1.0f, kNaN, 0.1f}, Status::value_not_finite, "velocity", 0, "w");
  expect_cycle_rejected(*vehicle, {0.0f, -kInf, 0.0f, 0.1f}, Status::value_not_finite, "velocity", 1, "v");
  expect_cycle_rejected(*vehicle, {0.0f, 1.0f, 0.0f, kInf}, Status::value_not_finite, "velocity", 1, "w");
  // NaN compares false with everything: it must not slip through as "not reversed".
  expect_cycle_rejected(*vehicle, {0.0f, kNaN, 0.0f, 0.0f}, Status::value_not_finite, "velocity", 1, "v");
  // Subnormal speeds are finite and inside: accepted (0 is then a strict interior candidate).
  expect_cycle_safe(*vehicle, {-kDenorm, kDenorm, -kDenorm, kDenorm}, "subnormal box");

  BrakingConfig c;
  Diagnostic d;
  EXPECT_EQ(braking_model(*vehicle, kInf, 0.0f, &c, &d), Status::value_not_finite);
  expect_diagnostic(d, Status::value_not_finite, "velocity", -1, "v");
  EXPECT_EQ(braking_model(*vehicle, 0.0f, kNaN, &c, &d), Status::value_not_finite);
  expect_diagnostic(d, Status::value_not_finite, "velocity", -1, "w");

  std::vector<Vec2> out(64);
  std::int32_t count = -1;
  EXPECT_EQ(safety_zone(*vehicle, BrakingConfig{kNaN, 0.0f}, std::span(out), &count, &d), Status::value_not_finite);
  expect_diagnostic(d, Status::value_not_finite, "s", -1, nullptr);
  EXPECT_EQ(count, 0);
  EXPECT_EQ(safety_zone(*vehicle, BrakingConfig{0.0f, -kInf}, std::span(out), &count, &d), Status::value_not_finite);
  expect_diagnostic(d, Status::value_not_finite, "alpha", -1, nullptr);

  std::vector<Vec2> w(static_cast<std::size_t>(zone_point_count(4, 8)));
  BufferRadius radius;
  EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.0f, kNaN, 0.0f, 0.0f}, std::span(w), &count, &radius, &d),
            Status::value_not_finite);
  expect_diagnostic(d, Status::value_not_finite, "s_max", -1, nullptr);
  EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.0f, 0.0f, kInf, kInf}, std::span(w), &count, &radius, &d),
            Status::value_not_finite);
  expect_diagnostic(d, Status::value_not_finite, "alpha_min", -1, nullptr);
}

TEST(InvalidInput, NonFiniteBrakingBoxFieldInStepTwoStar) {
  // Step 2* on its own checks each of its four numbers: a NaN or inf in s_min, s_max, alpha_min
  // or alpha_max is value_not_finite naming that field (IN-1), with no point written and a
  // count of 0. A NaN s_min would otherwise pass the reversed-box test (NaN compares false) and
  // yield NaN points with status safe.
  auto vehicle = prepare(no_scanner(demo_spec()));
  ASSERT_NE(vehicle, nullptr);
  const char* names[4] = {"s_min", "s_max", "alpha_min", "alpha_max"};
  for (int i = 0; i < 4; ++i) {
    for (float bad : {kNaN, -kInf, kInf}) {
      float f[4] = {0.5f, 1.0f, 0.1f, 0.2f};
      f[i] = bad;
      std::vector<Vec2> out(static_cast<std::size_t>(zone_point_count(4, 8)), kSentinelPoint);
      std::int32_t count = -1;
      BufferRadius radius;
      Diagnostic d;
      EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{f[0], f[1], f[2], f[3]}, std::span(out), &count, &radius, &d),
                Status::value_not_finite)
          << names[i] << " = " << bad;
      expect_diagnostic(d, Status::value_not_finite, names[i], -1, nullptr);
      EXPECT_EQ(count, 0) << names[i];
      for (const Vec2& p : out) EXPECT_TRUE(GuardedBuffers::same(p, kSentinelPoint)) << names[i];
    }
  }
}

TEST(InvalidInput, RejectedStepTwoStarReportsNoPoints) {
  // Whatever the reason step 2* rejects its input, the count it returns is 0, not a value left
  // over from the caller's variable (IN-1: a rejected call yields no zone). Demo vehicle, L = 8:
  // |alpha| < 8 pi/2 = 12.57, alpha range <= 2 pi, K = 148.
  auto vehicle = prepare(no_scanner(demo_spec()));
  ASSERT_NE(vehicle, nullptr);
  const struct {
    BrakingBox box;
    std::size_t capacity;
    Status status;
  } cases[] = {
      {{kNaN, 1.0f, 0.1f, 0.2f}, 148, Status::value_not_finite},
      {{1.0f, 0.5f, 0.1f, 0.2f}, 148, Status::velocity_interval_reversed},
      {{0.5f, 1.0f, -13.0f, 0.2f}, 148, Status::arc_segments_too_few},
      {{0.5f, 1.0f, 0.1f, 13.0f}, 148, Status::arc_segments_too_few},
      {{0.5f, 1.0f, -4.0f, 4.0f}, 148, Status::braking_angle_range_too_wide},
      {{0.5f, 1.0f, 0.1f, 0.2f}, 147, Status::capacity_exceeded},
  };
  for (const auto& c : cases) {
    std::vector<Vec2> out(148);
    std::int32_t count = 77;
    BufferRadius radius;
    Diagnostic d;
    EXPECT_EQ(safety_zone_interval(*vehicle, c.box, std::span(out.data(), c.capacity), &count, &radius, &d), c.status);
    EXPECT_EQ(count, 0) << status_name(c.status);
  }
}

TEST(InvalidInput, NonFiniteValueIsReportedAsGiven) {
  // The diagnostic's value is the offending input itself (Abseil-style messages name the value):
  // +inf, -inf or NaN, read from the float's bits so that a signalling NaN raises nothing. A NaN
  // with any payload, the smallest included, stays NaN, and an infinity keeps its sign.
  std::uint32_t snan_bits = 0x7f800001u;
  float snan;
  std::memcpy(&snan, &snan_bits, sizeof snan);
  const struct {
    float latency;
    double expected;  // NaN: any NaN
  } cases[] = {{kInf, std::numeric_limits<double>::infinity()},
               {-kInf, -std::numeric_limits<double>::infinity()},
               {kNaN, std::numeric_limits<double>::quiet_NaN()},
               {snan, std::numeric_limits<double>::quiet_NaN()}};
  for (const auto& c : cases) {
    VehicleSpec s = demo_spec();
    s.latency = c.latency;
    auto vehicle = std::make_unique<Vehicle>();
    Diagnostic d;
    ASSERT_EQ(prepare_vehicle(s.config(), vehicle.get(), &d), Status::value_not_finite);
    expect_diagnostic(d, Status::value_not_finite, "latency", -1, nullptr);
    if (std::isnan(c.expected)) {
      EXPECT_TRUE(std::isnan(d.value)) << "latency " << c.latency << " reported as " << d.value;
    } else {
      EXPECT_EQ(d.value, c.expected) << "latency " << c.latency << " reported as " << d.value;
    }
  }
}

TEST(InvalidInput, ShapeEmpty) {
  VehicleSpec s = no_scanner(demo_spec());
  s.shape.clear();
  const Diagnostic d = expect_config_rejected(s, Status::shape_empty, "shape", -1);
  EXPECT_EQ(d.value, 0.0) << "the number of points given";
  EXPECT_EQ(d.limit, 1.0) << "the fewest points allowed";
  // One point is the smallest valid footprint.
  s.shape = {{0.1f, 0.2f}};
  expect_config_accepted(s, "one point");
}

TEST(InvalidInput, ShapeTooLarge) {
  VehicleSpec s = no_scanner(demo_spec());
  s.shape.clear();
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * kPi * i / 64;
    s.shape.push_back({static_cast<float>(0.5 * std::cos(a)), static_cast<float>(0.5 * std::sin(a))});
  }
  expect_config_accepted(s, "64 points");
  s.shape.push_back({0.0f, 0.0f});
  expect_config_rejected(s, Status::shape_too_large, "shape", -1);
}

TEST(InvalidInput, ShapeCoordinateOutOfRange) {
  const VehicleSpec base = no_scanner(demo_spec());
  {
    VehicleSpec s = base;
    s.shape[2].x = up(100.0f);
    expect_config_rejected(s, Status::shape_coordinate_out_of_range, "shape", 2, "x");
    s.shape[2].x = 100.0f;
    expect_config_accepted(s, "x = 100");
  }
  {
    VehicleSpec s = base;
    s.shape[0].y = down(-100.0f);
    expect_config_rejected(s, Status::shape_coordinate_out_of_range, "shape", 0, "y");
    s.shape[0].y = -100.0f;
    expect_config_accepted(s, "y = -100");
  }
}

TEST(InvalidInput, ShapeTooSmall) {
  const VehicleSpec base = no_scanner(demo_spec());
  const float limit = kMinVehicleRadius;
  {
    // One point at D = 0.001f exactly, on either axis: at the limit, accepted.
    VehicleSpec s = base;
    s.shape = {{limit, 0.0f}};
    expect_config_accepted(s, "D = 0.001f on x");
    s.shape = {{0.0f, -limit}};
    expect_config_accepted(s, "D = 0.001f on y");
    // Just above the limit by less than the rounding of |R|^2 in double: x^2 + y^2 rounds onto
    // the limit squared, and only the sign of the sum's exact error (TwoSum) says "above".
    s.shape = {{limit, 1.0e-12f}};
    expect_config_accepted(s, "D^2 rounds onto 1 mm squared from above");
    // One float ulp below: rejected, naming the farthest point.
    s.shape = {{down(limit), 0.0f}};
    const Diagnostic d = expect_config_rejected(s, Status::shape_too_small, "shape", 0, "radius");
    EXPECT_EQ(d.value, static_cast<double>(down(limit))) << "the value is D";
    EXPECT_EQ(d.limit, static_cast<double>(limit)) << "the limit is kMinVehicleRadius";
  }
  {
    // D is the largest |R_i|, not a coordinate: (0.0006, 0.0008) has both coordinates below 1 mm
    // and |R| just above it; every point inside 1 mm is rejected, with the farthest named.
    VehicleSpec s = base;
    s.shape = {{0.0f, 0.0f}, {0.0006f, 0.00080001f}};
    expect_config_accepted(s, "|R_1| just above 1 mm");
    s.shape = {{0.0001f, 0.0f}, {0.0006f, 0.0007999f}, {-0.0002f, 0.0003f}};
    expect_config_rejected(s, Status::shape_too_small, "shape", 1, "radius");
  }
  {
    // A subnormal footprint (the size of several fuzz findings) is no vehicle.
    VehicleSpec s = base;
    s.shape = {{kDenorm, 0.0f}, {0.0f, kDenorm}, {0.0f, 0.0f}};
    expect_config_rejected(s, Status::shape_too_small, "shape", 0, "radius");
  }
  {
    // The size rule comes after every per-point rule: a NaN or a far point is reported as such.
    VehicleSpec s = base;
    s.shape = {{0.0f, 0.0f}, {kNaN, 0.0f}};
    expect_config_rejected(s, Status::value_not_finite, "shape", 1, "x");
    s.shape = {{0.0f, 0.0f}, {0.0f, up(100.0f)}};
    expect_config_rejected(s, Status::shape_coordinate_out_of_range, "shape", 1, "y");
  }
}

TEST(InvalidInput, ShapeSizeIsDecidedWithoutRounding) {
  // x^2 + y^2 is exact in double only after TwoSum: (1, 1.5 * 2^-27) has |p|^2 = 1 + 1.125 * 2^-53,
  // whose double sum rounds up to 1 + 2^-52. Against r^2 = 1 + 2^-52 the rounded sum would say
  // "at least"; the exact error says below. (No float point is known whose sum rounds onto
  // kMinVehicleRadius^2 itself, so the branch is reached with this r^2.)
  const Vec2 p{1.0f, 0x1.8p-27f};
  EXPECT_FALSE(detail::radius_squared_at_least<float>(p, 1.0 + 0x1p-52));
  EXPECT_TRUE(detail::radius_squared_at_least<float>(p, 1.0));
  const Vec2 q{1.0f, 0x1p-27f};  // 1 + 2^-54 rounds down to 1: the error is positive
  EXPECT_TRUE(detail::radius_squared_at_least<float>(q, 1.0));
  EXPECT_FALSE(detail::radius_squared_at_least<float>(q, 1.0 + 0x1p-52));
}

TEST(InvalidInput, BrakingTableEmpty) {
  VehicleSpec s = demo_spec();
  s.braking.clear();
  const Diagnostic d = expect_config_rejected(s, Status::braking_table_empty, "braking", -1);
  EXPECT_EQ(d.value, 0.0) << "the value is the table's size";
  EXPECT_EQ(d.limit, 1.0) << "the limit is the smallest size allowed";
}

TEST(InvalidInput, BrakingTableTooLarge) {
  VehicleSpec s = demo_spec();
  s.braking.clear();
  for (int j = 1; j <= 16; ++j) {  // v_j = j, s_j = 0.1 j^2: slopes 0.1 (2j - 1), increasing
    s.braking.push_back({static_cast<float>(j), 0.1f * static_cast<float>(j * j)});
  }
  expect_config_accepted(s, "16 measurements");
  s.braking.push_back({17.0f, 0.1f * 289.0f});
  expect_config_rejected(s, Status::braking_table_too_large, "braking", -1);
}

/// Each of `values` as the `name` member of the demo vehicle's first measurement is rejected with
/// `status`; the diagnostic's value is the number given and its limit 0, the bound it must exceed.
void expect_first_measurement_not_positive(float BrakingMeasurement::*member, const char* name,
                                           std::initializer_list<float> values, Status status) {
  const VehicleSpec base = demo_spec();
  for (float bad : values) {
    VehicleSpec s = base;
    s.braking[0].*member = bad;
    const Diagnostic d = expect_config_rejected(s, status, "braking", 0, name);
    EXPECT_EQ(d.value, static_cast<double>(bad)) << "the value found";
    EXPECT_EQ(d.limit, 0.0) << "the lower end, which the value must exceed";
  }
}

TEST(InvalidInput, BrakingSpeedNotPositive) {
  expect_first_measurement_not_positive(&BrakingMeasurement::v, "v", {0.0f, -0.0f, -1.0f, -kDenorm},
                                        Status::braking_speed_not_positive);
}

TEST(InvalidInput, BrakingSpeedTooLow) {
  const VehicleSpec base = demo_spec();
  const float limit = kMinTableSpeed;
  {
    VehicleSpec s = base;
    s.braking = {{limit, 0.0001f}, {2.5f, 1.05f}};  // slopes 0.1, 0.42: convex; s/v = 0.1 s
    expect_config_accepted(s, "v_1 = 0.001f");
    s.braking[0].v = down(limit);
    const Diagnostic d = expect_config_rejected(s, Status::braking_speed_too_low, "braking", 0, "v");
    EXPECT_EQ(d.value, static_cast<double>(down(limit))) << "the speed found";
    EXPECT_EQ(d.limit, static_cast<double>(limit)) << "the lowest first speed";
  }
  // Positive but tiny speeds get this status; v_1 <= 0 keeps braking_speed_not_positive.
  for (float v : {kDenorm, std::numeric_limits<float>::min(), 1e-10f}) {
    VehicleSpec s = base;
    s.braking[0].v = v;
    expect_config_rejected(s, Status::braking_speed_too_low, "braking", 0, "v");
  }
  {
    VehicleSpec s = base;
    s.braking[0].v = 0.0f;
    expect_config_rejected(s, Status::braking_speed_not_positive, "braking", 0, "v");
  }
  // Only v_1 has a lower bound of its own; later speeds must exceed the one before.
  {
    VehicleSpec s = base;
    s.braking = {{limit, 0.0001f}, {up(limit), 0.0002f}};
    expect_config_accepted(s, "v_2 one ulp above v_1 = 0.001f");
  }
}

TEST(InvalidInput, BrakingSpeedsNotIncreasing) {
  const VehicleSpec base = demo_spec();
  {
    VehicleSpec s = base;
    s.braking[1].v = s.braking[0].v;  // equal
    expect_config_rejected(s, Status::braking_speeds_not_increasing, "braking", 1, "v");
    s.braking[1].v = down(s.braking[0].v);  // one ulp below
    const Diagnostic d = expect_config_rejected(s, Status::braking_speeds_not_increasing, "braking", 1, "v");
    EXPECT_EQ(d.value, static_cast<double>(s.braking[1].v));  // the speed found
    EXPECT_EQ(d.limit, static_cast<double>(s.braking[0].v));  // the previous speed it must exceed
    s.braking[1].v = up(s.braking[0].v);  // one ulp above: increasing; slope (1.05 - 0.3) / ulp is huge
    expect_config_accepted(s, "v_2 = v_1 + 1 ulp");
  }
}

TEST(InvalidInput, BrakingSpeedTooHigh) {
  VehicleSpec s = demo_spec();
  s.braking[1] = {30.0f, 500.0f};  // slopes 0.24, 499.7 / 28.75 = 17.4: convex
  expect_config_accepted(s, "v_m = 30");
  s.braking[1].v = up(30.0f);
  expect_config_rejected(s, Status::braking_speed_too_high, "braking", 1, "v");
}

TEST(InvalidInput, BrakingDistanceOutOfRange) {
  // A distance not above 0 names the lower end of (0, 1000].
  expect_first_measurement_not_positive(&BrakingMeasurement::s, "s", {0.0f, -0.0f, -0.5f, -kDenorm},
                                        Status::braking_distance_out_of_range);
  const VehicleSpec base = demo_spec();
  VehicleSpec s = base;
  s.braking[1] = {30.0f, up(1000.0f)};
  EXPECT_EQ(expect_config_rejected(s, Status::braking_distance_out_of_range, "braking", 1, "s").limit, 1000.0)
      << "a distance above 1000 m names the upper end";
  s.braking[1].s = 1000.0f;  // (0, 1000]: the limit itself is in; s/v = 33 s
  expect_config_accepted(s, "s = 1000");
  s = base;
  s.braking[0].s = kDenorm;  // tiny but positive: in the domain
  expect_config_accepted(s, "s_1 subnormal");
}

TEST(InvalidInput, BrakingTimeTooLong) {
  VehicleSpec s = demo_spec();
  s.braking = {{0.5f, 500.0f}};  // s / v = 1000 s: the limit, accepted
  expect_config_accepted(s, "s/v = 1000");
  s.braking = {{0.5f, up(500.0f)}};
  expect_config_rejected(s, Status::braking_time_too_long, "braking", 0, "s/v");
  // The diagnostic names the characteristic time found, s / v, and the limit 1000 s: for
  // (0.5, 501) that is 1002 s (SPEC §3 messages say by how much).
  s.braking = {{0.5f, 501.0f}};
  {
    Diagnostic d;
    ASSERT_EQ(validate_vehicle(s.config(), &d), Status::braking_time_too_long);
    EXPECT_DOUBLE_EQ(d.value, 1002.0) << "the value is s / v";
    EXPECT_EQ(d.limit, 1000.0) << "the limit is the longest characteristic time";
  }
  // At the lowest first speed a normal distance still breaks the time rule: 2 m at 1 mm/s.
  s.braking = {{kMinTableSpeed, 2.0f}};
  expect_config_rejected(s, Status::braking_time_too_long, "braking", 0, "s/v");
}

TEST(InvalidInput, BrakingTableNotConvex) {
  VehicleSpec s = demo_spec();
  // (1, 1), (2, 1.5): slope from the origin 1, then 0.5 < 1 -> not convex at index 1, by 0.5.
  s.braking = {{1.0f, 1.0f}, {2.0f, 1.5f}};
  Diagnostic d = expect_config_rejected(s, Status::braking_table_not_convex, "braking", 1, "slope");
  EXPECT_DOUBLE_EQ(d.value, 0.5);  // the slope found
  EXPECT_DOUBLE_EQ(d.limit, 1.0);  // the previous slope it must not fall below
  // Measurements 2 m/s apart: slopes 0.5 then 0.25; the limit is the previous slope, 1 / 2.
  s.braking = {{2.0f, 1.0f}, {4.0f, 1.5f}};
  d = expect_config_rejected(s, Status::braking_table_not_convex, "braking", 1, "slope");
  EXPECT_DOUBLE_EQ(d.value, 0.25);
  EXPECT_DOUBLE_EQ(d.limit, 0.5);
  // Equal slopes (collinear with the origin) are convex: accepted.
  s.braking = {{1.0f, 1.0f}, {2.0f, 2.0f}};
  expect_config_accepted(s, "equal slopes");
  // One ulp lower at the end: slope 1 - 2^-23 < 1.
  s.braking = {{1.0f, 1.0f}, {2.0f, down(2.0f)}};
  expect_config_rejected(s, Status::braking_table_not_convex, "braking", 1, "slope");
  // Three entries, the dent at index 2: slopes 0.5, 1, 0.75.
  s.braking = {{1.0f, 0.5f}, {2.0f, 1.5f}, {4.0f, 3.0f}};
  d = expect_config_rejected(s, Status::braking_table_not_convex, "braking", 2, "slope");
  EXPECT_DOUBLE_EQ(d.value, 0.75);
  EXPECT_DOUBLE_EQ(d.limit, 1.0);
}

/// A number of the demo vehicle whose domain is the closed range [lo, hi]: each of `inside` is
/// accepted; each of `outside` is rejected with `status` naming `field`, the diagnostic's value is
/// the number given and its limit the end of [lo, hi] that the number is beyond.
template <class T, class Field>
void expect_closed_range(Field field_of, std::initializer_list<T> inside, std::initializer_list<T> outside,
                         Status status, const char* field, double lo, double hi, const char* what) {
  VehicleSpec s = demo_spec();
  for (T ok : inside) {
    field_of(s) = ok;
    expect_config_accepted(s, what);
  }
  for (T bad : outside) {
    field_of(s) = bad;
    const Diagnostic d = expect_config_rejected(s, status, field, -1);
    EXPECT_EQ(d.value, static_cast<double>(bad));
    EXPECT_EQ(d.limit, static_cast<double>(bad) < lo ? lo : hi) << bad;
  }
}

TEST(InvalidInput, LatencyOutOfRange) {
  expect_closed_range<float>([](VehicleSpec& s) -> float& { return s.latency; },
                             {0.0f, -0.0f, kDenorm, 10.0f}, {-kDenorm, -1.0f, up(10.0f), 1e30f},
                             Status::latency_out_of_range, "latency", 0.0, 10.0, "latency in [0, 10]");
}

TEST(InvalidInput, ArcSegmentsOutOfRange) {
  expect_closed_range<std::int32_t>([](VehicleSpec& s) -> std::int32_t& { return s.arc_segments; }, {5, 64},
                                    {4, 65, 0, -1, std::numeric_limits<std::int32_t>::min()},
                                    Status::arc_segments_out_of_range, "arc_segments", 5.0, 64.0,
                                    "L in [5, 64]");
}

TEST(InvalidInput, ScannerUnitOutOfRange) {
  expect_closed_range<float>([](VehicleSpec& s) -> float& { return s.scanner.unit; }, {1e-6f, 1.0f, 0.001f},
                             {down(1e-6f), up(1.0f), 0.0f, -0.001f, kDenorm},
                             Status::scanner_unit_out_of_range, "scanner.unit", static_cast<double>(1e-6f),
                             1.0, "unit in [1e-6, 1]");
}

TEST(InvalidInput, ScannerSectorsOutOfRange) {
  expect_closed_range<std::int32_t>([](VehicleSpec& s) -> std::int32_t& { return s.scanner.sectors; },
                                    {1, 4096}, {0, -1, 4097}, Status::scanner_sectors_out_of_range,
                                    "scanner.sectors", 1.0, 4096.0, "N in [1, 4096]");
}

TEST(InvalidInput, ScannerFovOutOfRange) {
  // The limit is the float nearest pi (which a configuration writing pi produces).
  VehicleSpec s = demo_spec();
  s.scanner.fov_min = -kPiF;
  s.scanner.fov_max = kPiF;
  expect_config_accepted(s, "fov [-pi, pi]");
  s.scanner.fov_min = down(-kPiF);
  expect_config_rejected(s, Status::scanner_fov_out_of_range, "scanner.fov", 0);
  s.scanner.fov_min = -kPiF;
  s.scanner.fov_max = up(kPiF);
  expect_config_rejected(s, Status::scanner_fov_out_of_range, "scanner.fov", 1);
  s.scanner.fov_min = 4.0f;  // above +pi
  s.scanner.fov_max = 1.0f;
  expect_config_rejected(s, Status::scanner_fov_out_of_range, "scanner.fov", 0);
}

TEST(InvalidInput, ScannerFovReversed) {
  VehicleSpec s = demo_spec();
  s.scanner.fov_min = 0.5f;
  s.scanner.fov_max = 0.5f;
  expect_config_rejected(s, Status::scanner_fov_reversed, "scanner.fov", 1);
  s.scanner.fov_max = -0.5f;
  expect_config_rejected(s, Status::scanner_fov_reversed, "scanner.fov", 1);
  s.scanner.fov_max = up(0.5f);
  expect_config_accepted(s, "fov one ulp wide");
  // An empty field of view at either end of [-pi, pi]: both angles are in range, so the rule
  // broken is phi_0 < phi_1 (reversed), not the range.
  s.scanner.fov_min = kPiF;
  s.scanner.fov_max = kPiF;
  expect_config_rejected(s, Status::scanner_fov_reversed, "scanner.fov", 1);
  s.scanner.fov_min = -kPiF;
  s.scanner.fov_max = -kPiF;
  expect_config_rejected(s, Status::scanner_fov_reversed, "scanner.fov", 1);
}

TEST(InvalidInput, ScannerOutsideShape) {
  // Demo footprint [-0.25, 0.45] x [-0.3, 0.3].
  VehicleSpec s = demo_spec();
  const auto at = [&](float x, float y) {
    s.scanner.x = x;
    s.scanner.y = y;
  };
  at(0.45f, 0.0f);  // on the front edge
  expect_config_accepted(s, "on an edge");
  at(0.45f, 0.3f);  // on a corner
  expect_config_accepted(s, "on a corner");
  at(-0.25f, -0.3f);
  expect_config_accepted(s, "on the opposite corner");
  at(up(0.45f), 0.0f);
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
  at(0.45f, up(0.3f));
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
  at(down(-0.25f), -0.3f);
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
  // One-point footprint: only the point itself.
  s.shape = {{0.2f, 0.1f}};
  at(0.2f, 0.1f);
  expect_config_accepted(s, "on the only point");
  at(0.2f, up(0.1f));
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
  // Two-point footprint: the closed segment.
  s.shape = {{-0.5f, 0.0f}, {0.5f, 0.0f}};
  at(0.0f, 0.0f);
  expect_config_accepted(s, "on the segment");
  at(0.5f, 0.0f);
  expect_config_accepted(s, "on the segment's end");
  at(0.0f, kDenorm);  // a subnormal off the line is off the line
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
  at(up(0.5f), 0.0f);  // on the line, beyond the end
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
}

// ----- statuses of the cycle ---------------------------------------------------------------------------

TEST(InvalidInput, VelocityIntervalReversed) {
  auto vehicle = prepare(demo_spec());
  ASSERT_NE(vehicle, nullptr);
  expect_cycle_rejected(*vehicle, {up(1.0f), 1.0f, 0.0f, 0.0f}, Status::velocity_interval_reversed, "velocity", 1,
                        "v");
  expect_cycle_rejected(*vehicle, {1.0f, 1.0f, 0.2f, down(0.2f)}, Status::velocity_interval_reversed, "velocity",
                        1, "w");
  expect_cycle_safe(*vehicle, {1.0f, 1.0f, 0.2f, 0.2f}, "degenerate box");
  BrakingBox box;
  Diagnostic d;
  EXPECT_EQ(braking_model_interval(*vehicle, VelocityBox{2.0f, 1.0f, 0.0f, 0.0f}, &box, &d),
            Status::velocity_interval_reversed);
  // Step 2* on its own rejects a reversed braking box too.
  std::vector<Vec2> w(static_cast<std::size_t>(zone_point_count(4, 8)));
  std::int32_t count = -1;
  BufferRadius radius;
  EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{1.0f, 0.5f, 0.0f, 0.0f}, std::span(w), &count, &radius, &d),
            Status::velocity_interval_reversed);
  // The braking box is not an array: index -1; the component names the reversed pair, the
  // value is its upper end found, the limit the lower end it must not fall below.
  expect_diagnostic(d, Status::velocity_interval_reversed, "braking_box", -1, "s");
  EXPECT_EQ(d.value, 0.5);
  EXPECT_EQ(d.limit, 1.0);
  EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.5f, 1.0f, 0.1f, 0.0f}, std::span(w), &count, &radius, &d),
            Status::velocity_interval_reversed);
  expect_diagnostic(d, Status::velocity_interval_reversed, "braking_box", -1, "alpha");
  EXPECT_EQ(d.value, static_cast<double>(0.0f));
  EXPECT_EQ(d.limit, static_cast<double>(0.1f));
}

/// The demo vehicle without its scanner, with the braking table `braking` and L = `arc_segments`.
VehicleSpec demo_with_table(std::vector<BrakingMeasurement> braking, std::int32_t arc_segments) {
  VehicleSpec s = no_scanner(demo_spec());
  s.braking = std::move(braking);
  s.arc_segments = arc_segments;
  return s;
}

/// Table v_m = 20 m/s (1.5 v_m = 30 = the speed limit) and L = 16, so the speed and turn-rate
/// limits can be reached without hitting the table or arc limits first.
VehicleSpec fast_spec() {
  return demo_with_table({{20.0f, 20.0f}}, 16);
}

TEST(InvalidInput, SpeedOutOfRange) {
  auto vehicle = prepare(fast_spec());
  ASSERT_NE(vehicle, nullptr);
  // |v| = 30 with w = 0: u = 30 = 1.5 v_m, inside.
  expect_cycle_safe(*vehicle, {30.0f, 30.0f, 0.0f, 0.0f}, "v = 30");
  expect_cycle_safe(*vehicle, {-30.0f, -30.0f, 0.0f, 0.0f}, "v = -30");
  expect_cycle_rejected(*vehicle, {29.0f, up(30.0f), 0.0f, 0.0f}, Status::speed_out_of_range, "velocity", 1, "v");
  expect_cycle_rejected(*vehicle, {down(-30.0f), 0.0f, 0.0f, 0.0f}, Status::speed_out_of_range, "velocity", 0, "v");
  BrakingConfig c;
  Diagnostic d;
  EXPECT_EQ(braking_model(*vehicle, up(30.0f), 0.0f, &c, &d), Status::speed_out_of_range);
  expect_diagnostic(d, Status::speed_out_of_range, "velocity", -1, "v");
}

TEST(InvalidInput, TurnRateOutOfRange) {
  auto vehicle = prepare(fast_spec());
  ASSERT_NE(vehicle, nullptr);
  // |w| = 20: u = D 20 = 0.5408 * 20 = 10.8 <= 30; alpha = 20 (tau + 0.1) = 20 * 1.1 = 22 < 16 pi/2.
  expect_cycle_safe(*vehicle, {0.0f, 0.0f, 20.0f, 20.0f}, "w = 20");
  expect_cycle_safe(*vehicle, {0.0f, 0.0f, -20.0f, -20.0f}, "w = -20");
  expect_cycle_rejected(*vehicle, {0.0f, 0.0f, 0.0f, up(20.0f)}, Status::turn_rate_out_of_range, "velocity", 1, "w");
  expect_cycle_rejected(*vehicle, {0.0f, 0.0f, down(-20.0f), 0.0f}, Status::turn_rate_out_of_range, "velocity", 0,
                        "w");
}

TEST(InvalidInput, SpeedBeyondBrakingTable) {
  // Demo table v_m = 2.5: 1.5 v_m = 3.75 m/s.
  auto vehicle = prepare(demo_spec());
  ASSERT_NE(vehicle, nullptr);
  expect_cycle_safe(*vehicle, {3.75f, 3.75f, 0.0f, 0.0f}, "u = 3.75");
  expect_cycle_safe(*vehicle, {-3.75f, 0.0f, 0.0f, 0.0f}, "u = 3.75 reverse");
  expect_cycle_rejected(*vehicle, {0.0f, up(3.75f), 0.0f, 0.0f}, Status::speed_beyond_braking_table, "velocity", -1,
                        "u");
  // Pure rotation: u = D |w| = 0.5408 * 7 = 3.79 > 3.75.
  expect_cycle_rejected(*vehicle, {0.0f, 0.0f, 7.0f, 7.0f}, Status::speed_beyond_braking_table, "velocity", -1, "u");
  // Only the corner (3.75, 0.5) of the box is beyond: u = sqrt(3.75^2 + 0.27^2) > 3.75.
  expect_cycle_rejected(*vehicle, {0.0f, 3.75f, 0.0f, 0.5f}, Status::speed_beyond_braking_table, "velocity", -1,
                        "u");
  BrakingConfig c;
  Diagnostic d;
  EXPECT_EQ(braking_model(*vehicle, 3.8f, 0.0f, &c, &d), Status::speed_beyond_braking_table);
  expect_diagnostic(d, Status::speed_beyond_braking_table, "velocity", -1, "u");
  EXPECT_EQ(braking_model(*vehicle, 3.75f, 0.0f, &c, &d), Status::safe);
}

/// Table (1, 10) and L = 5, the fewest: the arc limit 5 pi/2 and the one-turn range are reached
/// at turn rates below the speed limits.
VehicleSpec few_segments_spec() {
  return demo_with_table({{1.0f, 10.0f}}, 5);
}

TEST(InvalidInput, ArcSegmentsTooFew) {
  // Table (1, 10): tau = 10 s for u <= 1; latency 0.1; L = 5: |alpha| must stay below
  // 5 pi/2 = 7.854. w = 0.8: u = 0.54 * 0.8 < 1, alpha = 0.8 * 10.1 = 8.08 -> too few segments.
  auto vehicle = prepare(few_segments_spec());
  ASSERT_NE(vehicle, nullptr);
  expect_cycle_rejected(*vehicle, {0.0f, 0.0f, 0.0f, 0.8f}, Status::arc_segments_too_few, "alpha", 1);
  expect_cycle_rejected(*vehicle, {0.0f, 0.0f, -0.8f, 0.0f}, Status::arc_segments_too_few, "alpha", 0);
  expect_cycle_safe(*vehicle, {0.0f, 0.0f, 0.1f, 0.7f}, "alpha in [1.01, 7.07]");

  // Step 2 on one configuration: the float limit 5 * (pi_f / 2) is rejected, one ulp below is in.
  const float limit = 5.0f * (kPiF / 2.0f);
  std::vector<Vec2> out(static_cast<std::size_t>(4 * 6));
  std::int32_t count = -1;
  Diagnostic d;
  EXPECT_EQ(safety_zone(*vehicle, BrakingConfig{0.0f, limit}, std::span(out), &count, &d), Status::arc_segments_too_few);
  expect_diagnostic(d, Status::arc_segments_too_few, "alpha", -1, nullptr);
  EXPECT_EQ(safety_zone(*vehicle, BrakingConfig{0.0f, -limit}, std::span(out), &count, &d), Status::arc_segments_too_few);
  EXPECT_EQ(safety_zone(*vehicle, BrakingConfig{0.0f, down(limit)}, std::span(out), &count, &d), Status::safe);
  for (int k = 0; k < count; ++k) {
    EXPECT_TRUE(std::isfinite(out[k].x) && std::isfinite(out[k].y)) << "point " << k << " near the limit";
  }
}

TEST(InvalidInput, BrakingAngleRangeTooWide) {
  // Table (1, 10): tau = 10 s for u <= 1; latency 0.1, L = 5. w in [-0.7, 0.7]: alpha in
  // [-7.07, 7.07], each end below 5 pi/2 = 7.854, but the range 14.14 rad is more than one turn
  // (kMaxAngleRange = 2 pi). w in [-0.31, 0.31]: range 2 * 3.131 = 6.262 < 6.283, accepted.
  auto vehicle = prepare(few_segments_spec());
  ASSERT_NE(vehicle, nullptr);
  expect_cycle_rejected(*vehicle, {0.0f, 0.0f, -0.7f, 0.7f}, Status::braking_angle_range_too_wide, "alpha", -1);
  expect_cycle_safe(*vehicle, {0.0f, 0.0f, -0.31f, 0.31f}, "alpha range 6.262");

  // Step 2* on its own, at the limit: a range of exactly one turn (the float 2 pi) is in, one
  // ulp more is out, and the diagnostic names the range found and the limit 2 pi.
  const float turn = static_cast<float>(2 * kPi);
  std::vector<Vec2> w(static_cast<std::size_t>(zone_point_count(4, 5)));
  std::int32_t count = -1;
  BufferRadius radius;
  Diagnostic d;
  EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.5f, 1.0f, 0.0f, turn}, std::span(w), &count, &radius, &d),
            Status::safe)
      << describe_string(d);
  EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.5f, 1.0f, 0.0f, up(turn)}, std::span(w), &count, &radius, &d),
            Status::braking_angle_range_too_wide);
  expect_diagnostic(d, Status::braking_angle_range_too_wide, "alpha", -1, nullptr);
  EXPECT_EQ(d.value, static_cast<double>(up(turn)));
  EXPECT_EQ(d.limit, static_cast<double>(turn));
  // The value is the width alpha_max - alpha_min, not an end: [-3, 3.5] is 6.5 rad wide.
  EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.5f, 1.0f, -3.0f, 3.5f}, std::span(w), &count, &radius, &d),
            Status::braking_angle_range_too_wide);
  EXPECT_EQ(d.value, 6.5);
}

TEST(InvalidInput, ScanOverflow) {
  // A footprint 100 m long ([-50, 50] x [-0.3, 0.3]) with the scanner at its back (-50, 0),
  // table (2, 19.8): tau = 9.9 s, latency 0.1, v = 2: s = 20 m straight ahead. The largest
  // coordinate is ~70.07 m = 7.0e5 units of 0.1 mm (inside 2^20 = 1048576), but the extent ahead
  // is 70.07 + 50 = 120.07 m = 1.2e6 units > 2^20: the first sector to overflow is 269 =
  // [-Delta, 0] (Delta = 2 * 2.356 / 540); sector 268 ends at -Delta = -0.0087 rad, where the
  // extent is ~0.37 / 0.0087 = 42 m. At 1 mm everything fits.
  VehicleSpec spec = demo_spec();
  spec.shape = {{50.0f, 0.3f}, {-50.0f, 0.3f}, {-50.0f, -0.3f}, {50.0f, -0.3f}};
  spec.braking = {{2.0f, 19.8f}};
  spec.scanner.x = -50.0f;
  spec.scanner.y = 0.0f;
  spec.scanner.unit = 1e-4f;
  auto vehicle = prepare(spec);
  ASSERT_NE(vehicle, nullptr);
  expect_cycle_rejected(*vehicle, {2.0f, 2.0f, 0.0f, 0.0f}, Status::scan_overflow, "scan", 269);
  spec.scanner.unit = 1e-3f;
  auto coarse = prepare(spec);
  ASSERT_NE(coarse, nullptr);
  expect_cycle_safe(*coarse, {2.0f, 2.0f, 0.0f, 0.0f}, "unit 1 mm");
}

TEST(InvalidInput, ScanOverflowOfTheCoordinates) {
  // A one-point footprint at (19.84, 6.86) standing still, scanned in micrometres: every extent is
  // q ~ 0.0198 m = 19842 units, but the coordinates are 1.98e7 units > 2^20, where float32 rounds
  // W by more than a unit (NUM-1; the property finding in corpus/regressions/properties/).
  // At 1e-4 m the coordinates are 198424 units: accepted.
  VehicleSpec spec = demo_spec();
  spec.shape = {{19.8423767f, 6.85609102f}};
  spec.scanner.x = 19.8423767f;
  spec.scanner.y = 6.85609102f;
  spec.scanner.unit = 1e-6f;
  auto vehicle = prepare(spec);
  ASSERT_NE(vehicle, nullptr);
  expect_cycle_rejected(*vehicle, {0.0f, 0.0f, 0.0f, 0.0f}, Status::scan_overflow, "scan", -1, "coordinates");
  spec.scanner.unit = 1e-4f;
  auto coarse = prepare(spec);
  ASSERT_NE(coarse, nullptr);
  expect_cycle_safe(*coarse, {0.0f, 0.0f, 0.0f, 0.0f}, "unit 0.1 mm");
  // The largest |coordinate| counts whatever its sign and axis: 19.84 m as -x, +y or -y with the
  // other coordinate 0.5 m (5e5 units, inside 2^20) is refused alike.
  for (const Vec2 at : {Vec2{-19.8423767f, 0.5f}, Vec2{0.5f, 19.8423767f}, Vec2{0.5f, -19.8423767f}}) {
    spec.shape = {at};
    spec.scanner.x = at.x;
    spec.scanner.y = at.y;
    spec.scanner.unit = 1e-6f;
    auto far = prepare(spec);
    ASSERT_NE(far, nullptr);
    expect_cycle_rejected(*far, {0.0f, 0.0f, 0.0f, 0.0f}, Status::scan_overflow, "scan", -1, "coordinates");
  }
  // Exactly 2^20 units is still resolvable: a coordinate of 2 m at the unit 2^-19 m is accepted,
  // the next float above it refused.
  for (const float x : {2.0f, std::nextafter(2.0f, 3.0f)}) {
    spec.shape = {{x, 0.5f}};
    spec.scanner.x = x;
    spec.scanner.y = 0.5f;
    spec.scanner.unit = 0x1p-19f;
    auto edge = prepare(spec);
    ASSERT_NE(edge, nullptr);
    if (x == 2.0f) {
      expect_cycle_safe(*edge, {0.0f, 0.0f, 0.0f, 0.0f}, "2 m at 2^-19 m: 2^20 units");
    } else {
      expect_cycle_rejected(*edge, {0.0f, 0.0f, 0.0f, 0.0f}, Status::scan_overflow, "scan", -1, "coordinates");
    }
  }
}

// ----- capacity ----------------------------------------------------------------------------------------

TEST(InvalidInput, CapacityExceededInComputeZone) {
  auto vehicle = prepare(demo_spec());
  ASSERT_NE(vehicle, nullptr);
  const auto k = static_cast<std::size_t>(zone_point_count(4, 8));  // 4 + 16 * 9 = 148
  ASSERT_EQ(k, 148u);
  const std::size_t n = 540;
  struct Case {
    const char* field;
    std::size_t p, s, h, w, scan;
    std::size_t needed;
  };
  const Case cases[] = {
      {"points", k - 1, k, 2 * k, k, n, k},   {"scratch", k, k - 1, 2 * k, k, n, k},
      {"hull", k, k, 2 * k - 1, k, n, 2 * k}, {"sampling", k, k, 2 * k, k - 1, n, k},
      {"scan", k, k, 2 * k, k, n - 1, n},
  };
  for (const Case& c : cases) {
    GuardedBuffers buf(c.p, c.s, c.h, c.w, c.scan);
    Zone zone = garbage_zone();
    Diagnostic d;
    EXPECT_EQ(compute_zone(*vehicle, scenes::demo_velocity_box(), buf.buffers(), &zone, &d),
              Status::capacity_exceeded)
        << c.field;
    expect_diagnostic(d, Status::capacity_exceeded, c.field, -1, nullptr);
    EXPECT_DOUBLE_EQ(d.value, static_cast<double>(c.needed - 1)) << c.field << ": the capacity given";
    EXPECT_DOUBLE_EQ(d.limit, static_cast<double>(c.needed)) << c.field << ": the capacity needed";
    EXPECT_TRUE(zone_is_empty(zone)) << c.field;
    EXPECT_TRUE(buf.untouched()) << c.field << ": a cycle without room must write nothing";
  }
  // Capacity wins over a bad velocity box (all capacities are checked first).
  GuardedBuffers small(k - 1, k, 2 * k, k, n);
  Zone zone;
  EXPECT_EQ(compute_zone(*vehicle, VelocityBox{kNaN, 0, 0, 0}, small.buffers(), &zone), Status::capacity_exceeded);
  // Exact capacities: safe, and nothing past any end.
  GuardedBuffers exact(k, k, 2 * k, k, n);
  EXPECT_EQ(compute_zone(*vehicle, scenes::demo_velocity_box(), exact.buffers(), &zone), Status::safe);
  EXPECT_TRUE(exact.guards_intact());
  // Without a scanner the sampling and scan buffers may be empty.
  auto plain = prepare(no_scanner(demo_spec()));
  ASSERT_NE(plain, nullptr);
  GuardedBuffers none(k, k, 2 * k, 0, 0);
  EXPECT_EQ(compute_zone(*plain, scenes::demo_velocity_box(), none.buffers(), &zone), Status::safe);
  EXPECT_TRUE(none.guards_intact());
}

TEST(InvalidInput, CapacityExceededInTheSteps) {
  auto vehicle = prepare(demo_spec());
  ASSERT_NE(vehicle, nullptr);
  Diagnostic d;
  std::int32_t count = -1;
  // Step 2: n (L + 1) = 36 points.
  {
    std::vector<Vec2> out(36 + kGuard, kSentinelPoint);
    EXPECT_EQ(safety_zone(*vehicle, BrakingConfig{1.0f, 0.5f}, std::span(out.data(), 35), &count, &d),
              Status::capacity_exceeded);
    expect_diagnostic(d, Status::capacity_exceeded, "points", -1, nullptr);
    EXPECT_EQ(count, 0);
    for (const Vec2& p : out) EXPECT_TRUE(GuardedBuffers::same(p, kSentinelPoint));
    EXPECT_EQ(safety_zone(*vehicle, BrakingConfig{1.0f, 0.5f}, std::span(out.data(), 36), &count, &d), Status::safe);
    EXPECT_EQ(count, 36);
    for (std::size_t i = 36; i < out.size(); ++i) EXPECT_TRUE(GuardedBuffers::same(out[i], kSentinelPoint));
  }
  // Step 2*: K = 148 points.
  {
    std::vector<Vec2> out(148 + kGuard, kSentinelPoint);
    BufferRadius radius;
    EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.5f, 1.0f, 0.1f, 0.2f}, std::span(out.data(), 147),
                                   &count, &radius, &d),
              Status::capacity_exceeded);
    expect_diagnostic(d, Status::capacity_exceeded, "points", -1, nullptr);
    for (const Vec2& p : out) EXPECT_TRUE(GuardedBuffers::same(p, kSentinelPoint));
    EXPECT_EQ(safety_zone_interval(*vehicle, BrakingBox{0.5f, 1.0f, 0.1f, 0.2f}, std::span(out.data(), 148),
                                   &count, &radius, &d),
              Status::safe);
    for (std::size_t i = 148; i < out.size(); ++i) EXPECT_TRUE(GuardedBuffers::same(out[i], kSentinelPoint));
  }
  // Step 3*: scan N = 540, work >= hull size.
  {
    const std::vector<Vec2> hull{{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
    std::vector<SamplingVertexOf<float>> work(4 + kGuard, sentinel_vertex());
    std::vector<std::int32_t> scan(540 + kGuard, kSentinelScan);
    EXPECT_EQ(sams::sampling(vehicle->scanner, std::span<const Vec2>(hull), 0.01f, std::span(work.data(), 4),
                       std::span(scan.data(), 539), &d),
              Status::capacity_exceeded);
    expect_diagnostic(d, Status::capacity_exceeded, "scan", -1, nullptr);
    EXPECT_EQ(sams::sampling(vehicle->scanner, std::span<const Vec2>(hull), 0.01f, std::span(work.data(), 3),
                       std::span(scan.data(), 540), &d),
              Status::capacity_exceeded);
    expect_diagnostic(d, Status::capacity_exceeded, "sampling_work", -1, nullptr);
    for (std::int32_t v : scan) EXPECT_EQ(v, kSentinelScan);
    EXPECT_EQ(sams::sampling(vehicle->scanner, std::span<const Vec2>(hull), 0.01f, std::span(work.data(), 4),
                       std::span(scan.data(), 540), &d),
              Status::safe);
    for (std::size_t i = 540; i < scan.size(); ++i) EXPECT_EQ(scan[i], kSentinelScan);
    for (std::size_t i = 4; i < work.size(); ++i) EXPECT_TRUE(GuardedBuffers::same(work[i], sentinel_vertex()));
    // An empty hull is shape_empty.
    EXPECT_EQ(sams::sampling(vehicle->scanner, std::span<const Vec2>(), 0.01f, std::span(work.data(), 4),
                       std::span(scan.data(), 540), &d),
              Status::shape_empty);
  }
}

// ----- inputs at the edges of the domain: a status, never a floating-point exception (OVF-1) -----------

// REQ: OVF-1
TEST(InvalidInput, EdgeInputsRaiseNoFloatingPointException) {
  // Overflow, invalid operation and division by zero flags are cleared before and read after each
  // prepare_vehicle and compute_zone (libm's sin/cos raise none of them for finite arguments).
  struct Scene {
    const char* name;
    std::vector<Vec2> shape;
    std::vector<BrakingMeasurement> braking;
    float latency;
    std::int32_t arc_segments;
    ScannerConfig scanner;
    VelocityBox box;
  };
  const std::vector<Vec2> demo{{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
  const float r = kMinVehicleRadius;  // the smallest footprint of the domain
  const std::vector<Vec2> tiny{{r, 0}, {0, r}, {-r, 0}, {0, -r}};
  const std::vector<Vec2> big{{100, 100}, {-100, 100}, {-100, -100}, {100, -100}};
  const std::vector<BrakingMeasurement> table{{1.25f, 0.3f}, {2.5f, 1.05f}};
  const ScannerConfig full{0, 0, 0, -kPiF, kPiF, 4096, 1e-6f};
  const Scene scenes[] = {
      {"demo curve", demo, table, 0.1f, 8, {0.4f, 0, 0, -2.35619449f, 2.35619449f, 540, 0.001f}, {1.96f, 2.04f, 0.34f, 0.66f}},
      {"subnormal box", demo, table, 0.1f, 8, full, {-kDenorm, kDenorm, -kDenorm, kDenorm}},
      {"smallest footprint", tiny, table, 0.1f, 8, full, {0, 0, 0, 0}},
      {"smallest footprint, spinning", tiny, table, 0.1f, 8, full, {-kDenorm, kDenorm, -20, 20}},
      {"slowest table", demo, {{kMinTableSpeed, kDenorm}}, 0.0f, 8, full, {0, 0, 0, 0}},
      {"largest footprint, slow", big, {{20, 1000}}, 10, 64, {100, 100, 0, -kPiF, kPiF, 4096, 1.0f}, {-0.1f, 0.1f, -0.1f, 0.1f}},
      {"fastest, longest", demo, {{20, 1000}}, 10, 64, {0.4f, 0, 0, -kPiF, kPiF, 4096, 1e-5f}, {29.9f, 30, -0.01f, 0.01f}},
      {"overflowing scan", demo, {{20, 1000}}, 10, 64, full, {30, 30, 0, 0}},
      {"spin near the arc limit", {{0.5f, 0}}, {{1, 10}}, 0, 5, {0.5f, 0, 0, -kPiF, kPiF, 7, 1e-6f}, {0, 0, -0.77f, 0.77f}},
      {"beyond the table", demo, table, 0.1f, 8, full, {-3.75f, 3.8f, -20, 20}},
  };
  for (const Scene& sc : scenes) {
    const VehicleSpec spec =
        with_scanner(paper_spec(sc.shape, sc.braking, sc.latency, sc.arc_segments), sc.scanner);
    auto vehicle = std::make_unique<Vehicle>();
    std::feclearexcept(FE_ALL_EXCEPT);
    const Status prepared = prepare_vehicle(spec.config(), vehicle.get());
    const int flags_prepare = std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO);
    EXPECT_EQ(flags_prepare, 0) << sc.name << ": prepare_vehicle raised FP exceptions";
    ASSERT_EQ(prepared, Status::safe) << sc.name;
    GuardedBuffers buf = GuardedBuffers::exact(*vehicle);
    Zone zone;
    std::feclearexcept(FE_ALL_EXCEPT);
    const Status st = compute_zone(*vehicle, sc.box, buf.buffers(), &zone);
    const int flags = std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO);
    EXPECT_EQ(flags, 0) << sc.name << " (" << status_name(st) << "): overflow " << ((flags & FE_OVERFLOW) != 0)
                        << " invalid " << ((flags & FE_INVALID) != 0) << " divbyzero "
                        << ((flags & FE_DIVBYZERO) != 0);
    EXPECT_TRUE(buf.guards_intact()) << sc.name;
  }
  // Below the domain (subnormal footprint, subnormal first speed) the rejection raises none either.
  struct Rejected {
    const char* name;
    std::vector<Vec2> shape;
    std::vector<BrakingMeasurement> braking;
    Status status;
  };
  const std::vector<Vec2> subnormal{{kDenorm, kDenorm}, {-kDenorm, kDenorm}, {-kDenorm, -kDenorm}, {kDenorm, -kDenorm}};
  for (const Rejected& rj : {Rejected{"subnormal footprint", subnormal, table, Status::shape_too_small},
                             Rejected{"subnormal table", demo, {{kDenorm, kDenorm}}, Status::braking_speed_too_low}}) {
    VehicleSpec spec;
    spec.shape = rj.shape;
    spec.braking = rj.braking;
    spec.has_scanner = true;
    spec.scanner = full;
    auto vehicle = std::make_unique<Vehicle>();
    std::feclearexcept(FE_ALL_EXCEPT);
    EXPECT_EQ(prepare_vehicle(spec.config(), vehicle.get()), rj.status) << rj.name;
    EXPECT_EQ(std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO), 0) << rj.name;
  }
}

// ----- status names and describe() ------------------------------------------------------------------------

TEST(InvalidInput, EveryStatusHasItsOwnName) {
  std::set<std::string> names;
  for (int i = 0; i < kStatusCount; ++i) {
    const std::string name = status_name(static_cast<Status>(i));
    EXPECT_NE(name, "unknown_status") << i;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kStatusCount));
  EXPECT_STREQ(status_name(Status::safe), "safe");
  EXPECT_STREQ(status_name(Status::speed_beyond_braking_table), "speed_beyond_braking_table");
  EXPECT_STREQ(status_name(Status::capacity_exceeded), "capacity_exceeded");
}

TEST(InvalidInput, DescribeSaysWhatWasFoundAndTheRule) {
  // The sentence names the value found and the rule with its limit; the scanner outside the
  // shape is a position, printed as the point (value, limit) = (x, y).
  const std::string slope = describe_string(Diagnostic{Status::braking_table_not_convex, "braking", 2, "slope", 0.75, 1.0});
  EXPECT_EQ(slope.find("is outside"), std::string::npos) << slope;
  EXPECT_NE(slope.find("= 0.75 "), std::string::npos) << slope;
  const std::string pose = describe_string(Diagnostic{Status::scanner_outside_shape, "scanner.pose", -1, nullptr, 0.5, -0.25});
  EXPECT_NE(pose.find("scanner.pose = (0.5, -0.25) is outside the convex hull of the shape."), std::string::npos) << pose;
}

TEST(InvalidInput, DescribeTruncatesSafely) {
  const Diagnostic d{Status::braking_table_not_convex, "braking", 2, "slope", 0.75, 1.0};
  const std::string full = describe_string(d);
  EXPECT_NE(full.find("braking[2].slope"), std::string::npos) << full;
  EXPECT_NE(full.find("0.75"), std::string::npos) << full;
  char small[12];
  std::memset(small, 'x', sizeof small);
  const std::size_t needed = describe(d, small, 8);
  EXPECT_EQ(needed, full.size());   // the full length is reported
  EXPECT_EQ(small[7], '\0');        // NUL-terminated within the capacity
  EXPECT_EQ(small[8], 'x');         // nothing past it
  char none = 'y';
  EXPECT_EQ(describe(d, &none, 0), full.size());
  EXPECT_EQ(none, 'y');
}

// MC/DC (COV-1, scripts/mcdc.sh): each condition of these decisions decides the outcome alone.
TEST(InvalidInput, ScannerFovMaxBelowMinusPi) {
  // phi_1 below -pi while phi_0 is in range: the range rule of phi_1 rejects it (index 1), before
  // the order rule would.
  VehicleSpec s = demo_spec();
  s.scanner.fov_min = 0.0f;
  s.scanner.fov_max = down(-kPiF);
  expect_config_rejected(s, Status::scanner_fov_out_of_range, "scanner.fov", 1);
}

TEST(InvalidInput, ScannerOnTheLineOfASegmentFootprint) {
  // A two-point footprint is a segment: a scanner on its line is inside only between its ends.
  VehicleSpec s = demo_spec();
  s.shape = {{-0.5f, 0.0f}, {0.5f, 0.0f}};
  const auto at = [&](float x, float y) {
    s.scanner.x = x;
    s.scanner.y = y;
  };
  at(0.0f, 0.0f);
  expect_config_accepted(s, "between the ends");
  at(-0.6f, 0.0f);  // before the first end
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
  at(0.6f, 0.0f);  // beyond the second end
  expect_config_rejected(s, Status::scanner_outside_shape, "scanner.pose", -1);
}

}  // namespace
}  // namespace sams::test
