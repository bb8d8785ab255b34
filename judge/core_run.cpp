// SPDX-License-Identifier: MIT
#include "judge/core_run.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

namespace sams::judge {

FpTrap::FpTrap() {
  std::feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO);
}

FpTrap::~FpTrap() {
  fedisableexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO);
  std::feclearexcept(FE_ALL_EXCEPT);
}

std::string fp_flag_names(int flags) {
  std::string out;
  if (flags & FE_OVERFLOW) out += "FE_OVERFLOW ";
  if (flags & FE_INVALID) out += "FE_INVALID ";
  if (flags & FE_DIVBYZERO) out += "FE_DIVBYZERO ";
  if (out.empty()) return "none";
  out.pop_back();
  return out;
}

namespace {

Vehicle& static_vehicle() {
  static const auto vehicle = std::make_unique<Vehicle>();
  return *vehicle;
}

ZoneStorage& static_storage() {
  static const auto storage = std::make_unique<ZoneStorage>();
  return *storage;
}

constexpr float kSentinel = -12345.678f;
constexpr std::int32_t kSentinelInt = -1234567;
constexpr Vec2 kSentinelPoint{kSentinel, kSentinel};

bool is_sentinel(const Vec2& p) { return p.x == kSentinel && p.y == kSentinel; }

void written_past(Verdict* v, std::size_t i, const char* what) {
  if (v->failed()) return;  // the first one found is the witness
  v->outcome = Outcome::fail;
  v->witness = std::string("buffer ") + what + " written at index " + std::to_string(i);
}

/// Runs f with FP exceptions trapped or recorded.
template <class F>
void watched(bool trap, int* flags, F&& f) {
  if (trap) {
    const FpTrap t;
    f();
    return;
  }
  std::feclearexcept(FE_ALL_EXCEPT);
  f();
  *flags |= std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO);
  std::feclearexcept(FE_ALL_EXCEPT);
}

}  // namespace

CoreZone run_core(const VehicleConfig& config, const VelocityBox& velocity, const CoreRunOptions& options) {
  CoreZone out;
  const BufferPlan& plan = options.plan;
  out.buffers.id = "IN-1";
  out.buffers.outcome = Outcome::pass;
  out.buffers.witness = "no buffer written past its size";
  out.fp.id = "OVF-1";
  Vehicle& vehicle = static_vehicle();
  const auto finish = [&out, &options]() {
    out.fp.cases = 1;
    if (options.trap) {
      out.fp.outcome = Outcome::pass;  // a trap would have ended the process
      out.fp.witness = "FP exceptions trapped, none raised";
    } else {
      out.fp.outcome = out.fp_flags == 0 ? Outcome::pass : Outcome::fail;
      out.fp.witness = "FP flags raised inside the core: " + fp_flag_names(out.fp_flags);
    }
  };
  watched(options.trap, &out.fp_flags, [&] { out.prepared = prepare_vehicle(config, &vehicle, &out.diagnostic); });
  out.status = out.prepared;
  out.zone.status = out.prepared;
  out.zone.diagnostic = out.diagnostic;
  if (out.prepared != Status::safe) {
    finish();
    return out;
  }
  ZoneStorage& st = static_storage();
  const std::int32_t k = zone_point_count(vehicle.shape_count, vehicle.arc_segments);
  const std::int32_t sectors = vehicle.has_scanner ? vehicle.scanner.config.sectors : 0;
  out.buffers.cases = 1;
  std::size_t sizes[5] = {static_cast<std::size_t>(k), static_cast<std::size_t>(k),
                          static_cast<std::size_t>(hull_capacity(k)),
                          vehicle.has_scanner ? static_cast<std::size_t>(k) : 0u, static_cast<std::size_t>(sectors)};
  if (plan.short_one) {
    int which = plan.which % 5;
    if (sizes[which] == 0) which = 0;  // no scanner: shorten W instead
    --sizes[which];
    // Everything the core may write carries a sentinel: a refusal must leave it all untouched.
    std::fill_n(st.points.begin(), sizes[0] + 1, kSentinelPoint);
    std::fill_n(st.scratch.begin(), sizes[1] + 1, kSentinelPoint);
    std::fill_n(st.hull.begin(), sizes[2] + 1, kSentinelPoint);
    std::fill_n(st.scan.begin(), sizes[4] + 1, kSentinelInt);
  } else {  // the element after each buffer
    if (sizes[0] < st.points.size()) st.points[sizes[0]] = kSentinelPoint;
    if (sizes[1] < st.scratch.size()) st.scratch[sizes[1]] = kSentinelPoint;
    if (sizes[2] < st.hull.size()) st.hull[sizes[2]] = kSentinelPoint;
    if (sizes[4] < st.scan.size()) st.scan[sizes[4]] = kSentinelInt;
  }
  if (sizes[3] < st.sampling.size()) st.sampling[sizes[3]].x = kSentinel;
  const ZoneBuffers buffers{std::span<Vec2>(st.points.data(), sizes[0]), std::span<Vec2>(st.scratch.data(), sizes[1]),
                            std::span<Vec2>(st.hull.data(), sizes[2]),
                            std::span<SamplingVertexOf<float>>(st.sampling.data(), sizes[3]),
                            std::span<std::int32_t>(st.scan.data(), sizes[4])};
  Zone zone;
  watched(options.trap, &out.fp_flags, [&] { out.status = compute_zone(vehicle, velocity, buffers, &zone, &out.diagnostic); });
  out.zone.status = out.status;
  out.zone.diagnostic = out.diagnostic;
  finish();
  if (sizes[0] < st.points.size() && !is_sentinel(st.points[sizes[0]])) written_past(&out.buffers, sizes[0], "points");
  if (sizes[1] < st.scratch.size() && !is_sentinel(st.scratch[sizes[1]])) written_past(&out.buffers, sizes[1], "scratch");
  if (sizes[2] < st.hull.size() && !is_sentinel(st.hull[sizes[2]])) written_past(&out.buffers, sizes[2], "hull");
  if (sizes[3] < st.sampling.size() && st.sampling[sizes[3]].x != kSentinel) written_past(&out.buffers, sizes[3], "sampling");
  if (sizes[4] < st.scan.size() && st.scan[sizes[4]] != kSentinelInt) written_past(&out.buffers, sizes[4], "scan");
  if (plan.short_one) {
    if (out.status != Status::capacity_exceeded) {
      out.buffers.outcome = Outcome::fail;
      out.buffers.witness = std::string("status ") + status_name(out.status) +
                            " with a buffer one element short: a too small buffer was not refused with capacity_exceeded";
    }
    for (std::size_t i = 0; i < sizes[0]; ++i) if (!is_sentinel(st.points[i])) written_past(&out.buffers, i, "points (refused run)");
    for (std::size_t i = 0; i < sizes[1]; ++i) if (!is_sentinel(st.scratch[i])) written_past(&out.buffers, i, "scratch (refused run)");
    for (std::size_t i = 0; i < sizes[2]; ++i) if (!is_sentinel(st.hull[i])) written_past(&out.buffers, i, "hull (refused run)");
    for (std::size_t i = 0; i < sizes[4]; ++i) if (st.scan[i] != kSentinelInt) written_past(&out.buffers, i, "scan (refused run)");
    return out;
  }
  if (out.status != Status::safe) return out;
  out.zone.box = zone.box;
  out.zone.radius = zone.radius;
  if (zone.point_count != k || zone.hull_count < 1 || zone.hull_count > k || zone.scan_count != sectors) {
    out.buffers.outcome = Outcome::fail;
    out.buffers.witness = "the zone's counts disagree with the buffers (K, hull, N)";
    return out;
  }
  out.zone.points.assign(st.points.begin(), st.points.begin() + zone.point_count);
  out.zone.hull.assign(st.hull.begin(), st.hull.begin() + zone.hull_count);
  out.zone.scan.assign(st.scan.begin(), st.scan.begin() + zone.scan_count);
  return out;
}

}  // namespace sams::judge
