// SPDX-License-Identifier: MIT
// DET-1: the production path allocates nothing (global operator new is counted in this
// executable, judge/alloc_count.cpp; tests/test_no_allocation also counts malloc) and gives
// bit-identical results for identical inputs.
#include <cstring>

#include "judge/alloc_count.hpp"
#include "properties/support.hpp"

// REQ: DET-1
RC_GTEST_PROP(DET1, productionPathAllocatesNothing, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::classify(c);
  auto vehicle = std::make_unique<sams::Vehicle>();
  auto storage = std::make_unique<sams::ZoneStorage>();
  const sams::VehicleConfig config = c.config();
  const sams::ZoneBuffers buffers = storage->buffers();
  sams::Zone zone;
  const long before = sams::judge::allocation_count();
  const sams::Status prepared = sams::prepare_vehicle(config, vehicle.get());
  const sams::Status st = prepared == sams::Status::safe ? sams::compute_zone(*vehicle, c.box, buffers, &zone) : prepared;
  const long allocations = sams::judge::allocation_count() - before;
  RC_CLASSIFY(st == sams::Status::safe, "safe");
  sams::props::keep_if_failing(allocations == 0, c, "DET1_productionPathAllocatesNothing",
                               std::to_string(allocations) + " allocations in prepare_vehicle + compute_zone");
}

// REQ: DET-1
RC_GTEST_PROP(DET1, identicalInputsGiveBitIdenticalResults, ()) {
  const sams::gen::Case c = *sams::gen::valid_case();
  sams::props::CoreRun first(c);
  sams::props::CoreRun second(c);
  RC_CLASSIFY(first.status == sams::Status::safe, "safe");
  bool same = first.status == second.status && std::memcmp(&first.zone, &second.zone, sizeof first.zone) == 0;
  if (same && first.status == sams::Status::safe) {
    same &= std::memcmp(first.storage->points.data(), second.storage->points.data(),
                        sizeof(sams::Vec2) * static_cast<std::size_t>(first.zone.point_count)) == 0;
    same &= std::memcmp(first.storage->hull.data(), second.storage->hull.data(),
                        sizeof(sams::Vec2) * static_cast<std::size_t>(first.zone.hull_count)) == 0;
    same &= std::memcmp(first.storage->scan.data(), second.storage->scan.data(),
                        sizeof(std::int32_t) * static_cast<std::size_t>(first.zone.scan_count)) == 0;
  }
  sams::props::keep_if_failing(same, c, "DET1_identicalInputsGiveBitIdenticalResults", "two runs differ");
}
