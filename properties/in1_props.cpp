// SPDX-License-Identifier: MIT
// IN-1: every input outside SPEC §3 gets its specific status, never `safe`, and no buffer is
// written past its capacity.
#include <algorithm>
#include <limits>

#include "properties/gen/floats.hpp"
#include "properties/support.hpp"

namespace {

using sams::Status;
using sams::gen::Case;

// One field broken on purpose, and the statuses that may answer it (the first rule broken wins).
struct Broken {
  Case original;
  Case c;
  const char* field;
  std::vector<Status> expected;
};

rc::Gen<Broken> broken_case() {
  return rc::gen::exec([] {
    const Case original = *sams::gen::valid_case();
    Case c = original;
    const int pick = *sams::gen::in_range(0, 13);
    const char* field = "";
    std::vector<Status> expected{Status::value_not_finite};
    const auto out_of = [&](float lo, float hi) {  // a value outside [lo, hi]
      return *rc::gen::weightedOneOf<float>({{1, rc::gen::just(std::nextafter(hi, 1e30f))},
                                             {1, rc::gen::just(std::nextafter(lo, -1e30f))},
                                             {1, rc::gen::just(std::numeric_limits<float>::quiet_NaN())},
                                             {1, rc::gen::just(std::numeric_limits<float>::infinity())}});
    };
    switch (pick) {
      case 0: c.shape[0].x = out_of(-100.0f, 100.0f); field = "shape.x"; expected.push_back(Status::shape_coordinate_out_of_range); break;
      case 1: c.shape.resize(65, c.shape[0]); field = "shape.size"; expected = {Status::shape_too_large}; break;
      case 2: c.shape.clear(); field = "shape.empty"; expected = {Status::shape_empty}; break;
      case 3:
        c.braking.back().v = out_of(0.0f, 30.0f);
        field = "braking.v";
        expected.insert(expected.end(), {Status::braking_speed_too_high, Status::braking_speeds_not_increasing,
                                         Status::braking_speed_not_positive});
        break;
      case 4: c.braking[0].s = out_of(0.0f, 1000.0f); field = "braking.s"; expected.push_back(Status::braking_distance_out_of_range); break;
      case 5: c.latency = out_of(0.0f, 10.0f); field = "latency"; expected.push_back(Status::latency_out_of_range); break;
      case 6:
        c.arc_segments = *rc::gen::elementOf(std::vector<int>{-1, 0, 4, 65, 1000});
        field = "arc_segments";
        expected = {Status::arc_segments_out_of_range};
        break;
      case 7:
        c.box.v_max = out_of(-30.0f, 30.0f);
        field = "velocity.v";
        expected.insert(expected.end(), {Status::speed_out_of_range, Status::velocity_interval_reversed});
        break;
      case 8:
        c.box.w_min = out_of(-20.0f, 20.0f);
        field = "velocity.w";
        expected.insert(expected.end(), {Status::turn_rate_out_of_range, Status::velocity_interval_reversed});
        break;
      case 9:
        std::swap(c.box.v_min, c.box.v_max);
        c.box.v_max -= 1.0f;
        field = "velocity.reversed";
        expected = {Status::velocity_interval_reversed, Status::speed_out_of_range};
        break;
      case 10:
        c.has_scanner = true;
        c.scanner = *sams::gen::scanner(c.shape);
        c.scanner.unit = *rc::gen::elementOf(std::vector<float>{0.0f, -1.0f, 9.9e-7f, 1.0001f, 1e30f});
        field = "scanner.unit";
        expected = {Status::scanner_unit_out_of_range};
        break;
      case 11: {
        // s_j / v_j one float step above kMaxCharacteristicTime: v_j lowered to the largest float
        // with s_j > 1000 v_j (exact in double); below the valid v_j >= s_j / 1000 and above 0 (s_j >=
        // 1e-6 m); the speeds stay increasing and positive, and this
        // rule is checked before convexity, so it is the first one broken.
        const auto lowered = [&c](std::size_t j) {
          const double s_j = c.braking[j].s;
          float v = static_cast<float>(s_j / 1000.0);
          while (!(s_j > 1000.0 * static_cast<double>(v))) v = std::nextafter(v, 0.0f);
          return v;
        };
        std::size_t j = static_cast<std::size_t>(*sams::gen::in_range<int>(0, static_cast<int>(c.braking.size())));
        if (j > 0 && !(lowered(j) > c.braking[j - 1].v)) j = 0;  // keep the speeds increasing
        c.braking[j].v = lowered(j);
        field = "braking.s/v";
        expected = {Status::braking_time_too_long};
        // A first speed lowered below 1 mm/s (s_1 < 1 m) breaks v_1 >= 1 mm/s too, checked first.
        if (j == 0 && c.braking[0].v < sams::kMinTableSpeed) expected.push_back(Status::braking_speed_too_low);
        break;
      }
      default:
        c.has_scanner = true;
        c.scanner = *sams::gen::scanner(c.shape);
        c.scanner.sectors = *rc::gen::elementOf(std::vector<int>{0, -5, 4097, 1 << 30});
        field = "scanner.sectors";
        expected = {Status::scanner_sectors_out_of_range};
        break;
    }
    return Broken{original, std::move(c), field, std::move(expected)};
  });
}

}  // namespace

// REQ: IN-1
RC_GTEST_PROP(IN1, outOfDomainInputGetsItsSpecificStatus, ()) {
  const Broken b = *broken_case();
  RC_TAG(b.field);
  // The unbroken case must be in the domain (with its scanner, if the break added one), so that
  // the only rule broken is the one this case breaks.
  Case base = b.original;
  base.has_scanner = b.c.has_scanner;
  base.scanner = b.c.scanner;
  if (std::string(b.field).rfind("scanner", 0) == 0) base.scanner.unit = 0.001f, base.scanner.sectors = 16;
  RC_PRE(sams::props::CoreRun(base).status == Status::safe);
  sams::props::CoreRun run(b.c);
  const bool specific = std::find(b.expected.begin(), b.expected.end(), run.status) != b.expected.end();
  sams::props::keep_if_failing(run.status != Status::safe && specific, b.c, "IN1_outOfDomainInputGetsItsSpecificStatus",
                               std::string(b.field) + " broken answered " + sams::status_name(run.status));
}

// REQ: IN-1
RC_GTEST_PROP(IN1, buffersAreUntouchedPastTheirCapacity, ()) {
  const Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  auto vehicle = std::make_unique<sams::Vehicle>();
  RC_PRE(sams::prepare_vehicle(c.config(), vehicle.get()) == Status::safe);
  const std::int32_t k = sams::zone_point_count(vehicle->shape_count, vehicle->arc_segments);
  const int which = *sams::gen::in_range(0, 4);
  // Every buffer one element too small in turn, with sentinels behind it.
  std::vector<sams::Vec2> points(static_cast<std::size_t>(k) + 8, {-7.0f, -7.0f});
  std::vector<sams::Vec2> scratch(static_cast<std::size_t>(k) + 8, {-7.0f, -7.0f});
  std::vector<sams::Vec2> hull(static_cast<std::size_t>(sams::hull_capacity(k)) + 8, {-7.0f, -7.0f});
  std::vector<sams::SamplingVertexOf<float>> sampling(static_cast<std::size_t>(k));
  const std::int32_t sectors = c.has_scanner ? c.scanner.sectors : 0;
  std::vector<std::int32_t> scan(static_cast<std::size_t>(sectors) + 8, -7);
  const std::size_t np = static_cast<std::size_t>(k) - (which == 0);
  const std::size_t ns = static_cast<std::size_t>(k) - (which == 1);
  const std::size_t nh = static_cast<std::size_t>(sams::hull_capacity(k)) - (which == 2);
  const std::size_t nc = static_cast<std::size_t>(sectors) - (which == 3 && sectors > 0);
  RC_PRE(!(which == 3 && sectors == 0));
  sams::ZoneBuffers buffers{std::span(points.data(), np), std::span(scratch.data(), ns), std::span(hull.data(), nh),
                            std::span(sampling), std::span(scan.data(), nc)};
  sams::Zone zone;
  const Status st = sams::compute_zone(*vehicle, c.box, buffers, &zone);
  bool untouched = true;
  for (std::size_t i = np; i < points.size(); ++i) untouched &= points[i].x == -7.0f;
  for (std::size_t i = ns; i < scratch.size(); ++i) untouched &= scratch[i].x == -7.0f;
  for (std::size_t i = nh; i < hull.size(); ++i) untouched &= hull[i].x == -7.0f;
  for (std::size_t i = nc; i < scan.size(); ++i) untouched &= scan[i] == -7;
  sams::props::keep_if_failing(st == Status::capacity_exceeded && untouched, c, "IN1_buffersAreUntouchedPastTheirCapacity",
                               "a buffer one too small was not refused, or written past its end");
}
