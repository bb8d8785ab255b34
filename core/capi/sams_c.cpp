// SPDX-License-Identifier: MIT
// The C API (sams/sams.h): thin wrappers that convert at the boundary and call the float core.
// Compiled with the core's flags, so it needs nothing of the C++ runtime either: no exceptions,
// no RTTI, no function-local statics, no operator new beyond placement new.
#include "sams/sams.h"

#include <cstddef>
#include <new>
#include <span>
#include <type_traits>

#include "sams/detail/common.hpp"
#include "sams/pipeline.hpp"

namespace {

// Arrays cross the boundary without a copy (a cycle's buffers hold up to 2 x 16,704 points), as
// the same bytes seen through a C struct on one side and the core's type on the other. This
// file only passes the pointers on; each side reads and writes the elements through its own
// type, in translation units that never see the other one.
template <class C, class Cpp>
constexpr bool kSameLayout = sizeof(C) == sizeof(Cpp) && alignof(C) == alignof(Cpp) &&
                             std::is_standard_layout_v<C> && std::is_standard_layout_v<Cpp> &&
                             std::is_trivially_copyable_v<C> && std::is_trivially_copyable_v<Cpp>;

static_assert(kSameLayout<sams_vec2, sams::Vec2> && offsetof(sams_vec2, x) == offsetof(sams::Vec2, x) &&
              offsetof(sams_vec2, y) == offsetof(sams::Vec2, y));
static_assert(kSameLayout<sams_braking_measurement, sams::BrakingMeasurement> &&
              offsetof(sams_braking_measurement, v) == offsetof(sams::BrakingMeasurement, v) &&
              offsetof(sams_braking_measurement, s) == offsetof(sams::BrakingMeasurement, s));
static_assert(kSameLayout<sams_brake, sams::Brake> && offsetof(sams_brake, at) == offsetof(sams::Brake, at) &&
              offsetof(sams_brake, kind) == offsetof(sams::Brake, kind) &&
              offsetof(sams_brake, c) == offsetof(sams::Brake, c) &&
              sizeof(sams_brake::kind) == sizeof(sams::BrakeKind));
static_assert(SAMS_BRAKE_COULOMB == static_cast<int>(sams::BrakeKind::coulomb) &&
              SAMS_BRAKE_PROPORTIONAL == static_cast<int>(sams::BrakeKind::proportional) &&
              SAMS_BRAKE_POWER == static_cast<int>(sams::BrakeKind::power) &&
              SAMS_BRAKE_VISCOUS == static_cast<int>(sams::BrakeKind::viscous));
// The work space of step 3* is opaque to C: only its size and alignment matter.
static_assert(kSameLayout<sams_sampling_vertex, sams::SamplingVertexOf<float>>);
// A prepared vehicle lives in the opaque storage (placement new in sams_prepare_vehicle).
static_assert(sizeof(sams::Vehicle) <= sizeof(sams_vehicle::storage) &&
                  alignof(sams::Vehicle) <= alignof(sams_vehicle),
              "SAMS_VEHICLE_STORAGE_DOUBLES is too small for sams::Vehicle");
static_assert(std::is_trivially_destructible_v<sams::Vehicle>);

// The limits of sams.h are the core's.
static_assert(SAMS_MAX_SHAPE_POINTS == sams::kMaxShapePoints && SAMS_MAX_MEASUREMENTS == sams::kMaxMeasurements &&
              SAMS_MIN_ARC_SEGMENTS == sams::kMinArcSegments && SAMS_MAX_ARC_SEGMENTS == sams::kMaxArcSegments &&
              SAMS_DEFAULT_ARC_SEGMENTS == sams::kDefaultArcSegments && SAMS_MAX_SECTORS == sams::kMaxSectors &&
              SAMS_MAX_BRAKES == sams::kMaxBrakes);
static_assert(SAMS_MAX_ZONE_POINTS == sams::kMaxZonePoints &&
              SAMS_ZONE_POINT_COUNT(3, 7) == sams::zone_point_count(3, 7) &&
              SAMS_HULL_CAPACITY(17) == sams::hull_capacity(17));
// Every sams::Status has a C value (tests/test_c_api.cpp compares them name by name).
static_assert(SAMS_STATUS_COUNT >= sams::kStatusCount, "sams_status lacks a value of sams::Status");

// Set by sams_prepare_vehicle only: a zero-initialised or garbage sams_vehicle is not a vehicle.
constexpr std::uint32_t kPreparedMark = 0x534D4153u;  // "SAMS"

std::size_t count_of(std::int32_t n) { return n > 0 ? static_cast<std::size_t>(n) : 0; }

template <class To, class From>
std::span<To> view(From* data, std::int32_t n) {
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): C and C++ structs of the same layout (static_asserts above)
  return {reinterpret_cast<To*>(data), count_of(n)};
}

std::span<sams::Vec2> points_view(sams_vec2* data, std::int32_t n) { return view<sams::Vec2>(data, n); }

const sams::Vehicle* vehicle_of(const sams_vehicle* v) {
  // A prepared vehicle's storage holds the Vehicle that sams_prepare_vehicle placement-new'd.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the storage's object, std::launder'd
  return v->prepared == kPreparedMark ? std::launder(reinterpret_cast<const sams::Vehicle*>(v->storage))
                                      : nullptr;
}

sams_status to_c(sams::Status s) { return static_cast<sams_status>(s); }

// Returns st and copies the core's diagnostic into the caller's, when there is one.
sams_status finish(sams::Status st, const sams::Diagnostic& d, sams_diagnostic* why) {
  if (why != nullptr) {
    *why = sams_diagnostic{to_c(d.status), d.field, d.index, d.member, d.value, d.limit};
  }
  return to_c(st);
}

// An unprepared vehicle is the empty configuration, whose first broken rule is the empty shape.
sams_status unprepared(sams_diagnostic* why) {
  sams::Diagnostic d;
  return finish(sams::detail::reject(&d, sams::Status::shape_empty, "vehicle", -1, nullptr, 0.0, 1.0), d, why);
}

// The frame of every call on a prepared vehicle: an unprepared one is rejected before the core
// is called; otherwise step(vehicle, &diagnostic) calls it (and copies its results out on
// safe), and its status and diagnostic are returned.
template <class Step>
sams_status on_prepared(const sams_vehicle* vehicle, sams_diagnostic* why, Step step) {
  const sams::Vehicle* v = vehicle_of(vehicle);
  if (v == nullptr) {
    return unprepared(why);
  }
  sams::Diagnostic d;
  const sams::Status st = step(*v, &d);
  return finish(st, d, why);
}

sams::VehicleConfig to_cpp(const sams_vehicle_config& c) {
  sams::VehicleConfig out;
  out.shape = view<const sams::Vec2>(c.shape, c.shape_count);
  out.braking = view<const sams::BrakingMeasurement>(c.braking, c.braking_count);
  out.latency = c.latency;
  out.arc_segments = c.arc_segments;
  out.has_scanner = c.has_scanner != 0;
  const sams_scanner_config& s = c.scanner;
  out.scanner = sams::ScannerConfig{s.x, s.y, s.theta, s.fov_min, s.fov_max, s.sectors, s.unit};
  out.has_physics = c.has_physics != 0;
  out.physics = sams::PhysicsConfig{c.mass, view<const sams::Brake>(c.brakes, c.brake_count), c.inertia,
                                    sams::Vec2{c.centroid.x, c.centroid.y}};
  out.paper_braking_model = c.paper_braking_model != 0;
  return out;
}

sams_braking_box to_c(const sams::BrakingBox& b) { return {b.s_min, b.s_max, b.alpha_min, b.alpha_max}; }
sams::BrakingBox to_cpp(const sams_braking_box& b) { return {b.s_min, b.s_max, b.alpha_min, b.alpha_max}; }
sams::VelocityBox to_cpp(const sams_velocity_box& b) { return {b.v_min, b.v_max, b.w_min, b.w_max}; }
sams_buffer_radius to_c(const sams::BufferRadius& r) { return {r.q_a, r.q_b, r.q_num, r.q}; }

}  // namespace

extern "C" {

const char* sams_status_name(sams_status status) {
  const int value = static_cast<int>(status);
  // sams::Status is 8 bits wide: a larger value must not wrap onto a real status.
  return value >= 0 && value < sams::kStatusCount ? sams::status_name(static_cast<sams::Status>(value))
                                                   : "unknown_status";
}

const char* sams_version(void) { return SAMS_VERSION_STRING; }

sams_status sams_validate_vehicle(const sams_vehicle_config* config, sams_diagnostic* why) {
  sams::Diagnostic d;
  return finish(sams::validate_vehicle(to_cpp(*config), &d), d, why);
}

sams_status sams_prepare_vehicle(const sams_vehicle_config* config, sams_vehicle* vehicle,
                                 sams_diagnostic* why) {
  if (vehicle->prepared != kPreparedMark) {
    // No vehicle lives in the storage yet: begin one (trivially destructible, so reusing the
    // storage later needs no destructor call).
    ::new (static_cast<void*>(vehicle->storage)) sams::Vehicle;
  }
  sams::Diagnostic d;
  const sams::Status st =
      // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the Vehicle begun above, std::launder'd
      sams::prepare_vehicle(to_cpp(*config), std::launder(reinterpret_cast<sams::Vehicle*>(vehicle->storage)), &d);
  if (st == sams::Status::safe) {
    vehicle->prepared = kPreparedMark;
  }
  return finish(st, d, why);
}

sams_status sams_compute_zone(const sams_vehicle* vehicle, const sams_velocity_box* velocity,
                              const sams_zone_buffers* buffers, sams_zone* zone, sams_diagnostic* why) {
  *zone = sams_zone{};
  return on_prepared(vehicle, why, [&](const sams::Vehicle& v, sams::Diagnostic* d) {
    const sams::ZoneBuffers b{points_view(buffers->points, buffers->points_capacity),
                              points_view(buffers->scratch, buffers->scratch_capacity),
                              points_view(buffers->hull, buffers->hull_capacity),
                              view<sams::SamplingVertexOf<float>>(buffers->sampling, buffers->sampling_capacity),
                              std::span<std::int32_t>(buffers->scan, count_of(buffers->scan_capacity))};
    sams::Zone z;
    const sams::Status st = sams::compute_zone(v, to_cpp(*velocity), b, &z, d);
    if (st == sams::Status::safe) {
      *zone = sams_zone{to_c(z.box), to_c(z.radius), z.point_count, z.hull_count, z.scan_count};
    }
    return st;
  });
}

sams_status sams_braking_model(const sams_vehicle* vehicle, float v, float w, sams_braking_config* out,
                               sams_diagnostic* why) {
  *out = sams_braking_config{};
  return on_prepared(vehicle, why, [&](const sams::Vehicle& veh, sams::Diagnostic* d) {
    sams::BrakingConfig c;
    const sams::Status st = sams::braking_model(veh, v, w, &c, d);
    if (st == sams::Status::safe) {
      *out = sams_braking_config{c.s, c.alpha};
    }
    return st;
  });
}

sams_status sams_braking_model_interval(const sams_vehicle* vehicle, const sams_velocity_box* velocity,
                                        sams_braking_box* out, sams_diagnostic* why) {
  *out = sams_braking_box{};
  return on_prepared(vehicle, why, [&](const sams::Vehicle& v, sams::Diagnostic* d) {
    sams::BrakingBox box;
    const sams::Status st = sams::braking_model_interval(v, to_cpp(*velocity), &box, d);
    if (st == sams::Status::safe) {
      *out = to_c(box);
    }
    return st;
  });
}

sams_status sams_safety_zone(const sams_vehicle* vehicle, const sams_braking_config* config,
                             sams_vec2* out, int32_t capacity, int32_t* count, sams_diagnostic* why) {
  *count = 0;
  return on_prepared(vehicle, why, [&](const sams::Vehicle& v, sams::Diagnostic* d) {
    return sams::safety_zone(v, sams::BrakingConfig{config->s, config->alpha}, points_view(out, capacity), count, d);
  });
}

sams_status sams_safety_zone_interval(const sams_vehicle* vehicle, const sams_braking_box* box,
                                      sams_vec2* out, int32_t capacity, int32_t* count,
                                      sams_buffer_radius* radius, sams_diagnostic* why) {
  *count = 0;
  *radius = sams_buffer_radius{};
  return on_prepared(vehicle, why, [&](const sams::Vehicle& v, sams::Diagnostic* d) {
    sams::BufferRadius r;
    const sams::Status st = sams::safety_zone_interval(v, to_cpp(*box), points_view(out, capacity), count, &r, d);
    if (st == sams::Status::safe) {
      *radius = to_c(r);
    }
    return st;
  });
}

sams_status sams_convex_hull(const sams_vec2* points, int32_t count, sams_vec2* scratch,
                             int32_t scratch_capacity, sams_vec2* hull, int32_t hull_capacity,
                             int32_t* hull_count, sams_diagnostic* why) {
  const std::span<const sams::Vec2> in = view<const sams::Vec2>(points, count);
  const sams::Status st =
      sams::convex_hull(in, points_view(scratch, scratch_capacity), points_view(hull, hull_capacity), hull_count);
  // The C++ hull reports no diagnostic; name the buffer or the input that failed.
  sams::Diagnostic d;
  const auto n = static_cast<std::int32_t>(in.size());
  if (st == sams::Status::shape_empty) {
    sams::detail::reject(&d, st, "points", -1, nullptr, 0.0, 1.0);
  } else if (st == sams::Status::capacity_exceeded) {
    const bool scratch_short = count_of(scratch_capacity) < in.size();
    sams::detail::reject(&d, st, scratch_short ? "scratch" : "hull", -1, nullptr,
                         static_cast<double>(count_of(scratch_short ? scratch_capacity : hull_capacity)),
                         scratch_short ? n : sams::hull_capacity(n));
  }
  return finish(st, d, why);
}

sams_status sams_sampling(const sams_vehicle* vehicle, const sams_vec2* hull, int32_t hull_count, float q,
                          sams_sampling_vertex* work, int32_t work_capacity, int32_t* scan,
                          int32_t scan_capacity, sams_diagnostic* why) {
  return on_prepared(vehicle, why, [&](const sams::Vehicle& v, sams::Diagnostic* d) {
    if (!v.has_scanner) {
      // Without a scanner N = 0, outside the scanner rule [1, kMaxSectors].
      return sams::detail::reject(d, sams::Status::scanner_sectors_out_of_range, "scanner", -1, "sectors", 0.0, 1.0);
    }
    return sams::sampling(v.scanner, view<const sams::Vec2>(hull, hull_count), q,
                          view<sams::SamplingVertexOf<float>>(work, work_capacity),
                          std::span<std::int32_t>(scan, count_of(scan_capacity)), d);
  });
}

}  // extern "C"
