// SPDX-License-Identifier: MIT
// AV-1 (availability, not safety): on the paper's kind of vehicle (the demo AGV of
// scenes/sim_demo.json: 0.7 x 0.6 m, 80 kg, two Coulomb brakes on the axle), the zone's area over
// the area the footprint really sweeps while braking in the §6.2 simulator stays within the
// paper's worst-case overestimation (Fig. 19: 62 % with 1 measurement, 34 % with 2, 27 % with 9),
// for any (v, w) of the paper's range (v 0 .. 2.5 m/s, w 0 .. 1.5 rad/s), and the zone always
// covers the swept area (factor >= 1 up to the area estimate's bracket).
#include <cmath>

#include "properties/gen/floats.hpp"
#include "properties/support.hpp"
#include "reference/availability.hpp"
#include "reference/simulator.hpp"

namespace {

const sams::sim::SimVehicle& demo_agv() {
  static const sams::sim::SimVehicle vehicle = [] {
    sams::sim::SimVehicle v;
    if (sams::sim::load_vehicle_file(SAMS_SOURCE_DIR "/scenes/sim_demo.json", &v)) std::abort();
    return v;
  }();
  return vehicle;
}

const std::vector<sams::BrakingMeasurement>& table_of(int m) {
  static std::vector<sams::BrakingMeasurement> tables[10];
  if (tables[m].empty()) {
    const auto speeds = sams::sim::equally_spaced_speeds(demo_agv(), m);
    tables[m] = sams::sim::measure_table(demo_agv(), speeds).core;
  }
  return tables[m];
}

}  // namespace

// REQ: AV-1
RC_GTEST_PROP(AV1, zoneOverBrakingAreaStaysWithinThePaperFigures, ()) {
  const int m = *rc::gen::elementOf(std::vector<int>{1, 2, 9});
  const float v = *sams::gen::uniform(0.05f, 2.5f);
  const float w = *sams::gen::uniform(0.0f, 1.5f);
  const double paper_worst = m == 1 ? 0.62 : m == 2 ? 0.34 : 0.27;
  RC_TAG(std::to_string(m) + " measurements");
  RC_CLASSIFY(w == 0.0f, "straight");
  const sams::sim::StopResult stop = sams::sim::simulate_stop(demo_agv(), v, w);
  RC_ASSERT(stop.status == sams::sim::SimStatus::ok);
  const sams::sim::SweptArea truth = sams::sim::swept_area(demo_agv().shape, stop.s, stop.alpha);
  const sams::sim::ZoneArea zone = sams::sim::zone_area(demo_agv().shape, table_of(m), {v, v, w, w});
  RC_PRE(zone.status == sams::Status::safe);
  const double factor = zone.area / truth.estimate;
  RC_ASSERT(zone.area >= truth.lower);  // coverage, judged against a guaranteed subset of the sweep
  RC_ASSERT(factor - 1.0 <= paper_worst);
}
