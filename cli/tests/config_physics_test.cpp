// SPDX-License-Identifier: MIT
// REQ-FILE: IN-1
// The vehicle file's `physics` (SPEC §5) as the reader gives it to the core: the fields as written,
// the defaults of `inertia` and `centroid` (uniform density over conv(shape): the footprint's exact
// moments, the centroid rounded to nearest, J rounded up), and the sentences of what it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "config_json.hpp"
#include "reference/sim_from_config.hpp"
#include "reference/simulator.hpp"
#include "sams/vehicle.hpp"

namespace sams::cli {
namespace {

// The demo vehicle (scenes/demo.json without scanner) and the demo AGV's brakes.
const std::string kHead =
    R"({"shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]], "braking": [[1.25, 0.3], [2.5, 1.05]],
        "latency": 0.1)";
const std::string kDemoBrakes =
    R"("brakes": [{"at": [0.0, 0.25], "kind": "coulomb", "c": 120.0}, {"at": [0.0, -0.25], "kind": "coulomb", "c": 120.0}])";

std::string with_physics(const std::string& physics, const std::string& top = "") {
  return kHead + R"(, "physics": {)" + physics + "}" + top + "}";
}

VehicleFile parsed(const std::string& text) {
  VehicleFile file;
  const auto failure = parse_vehicle_json(text, "test.json", &file);
  EXPECT_FALSE(failure.has_value()) << (failure ? failure->message : "");
  return file;
}

Failure refused(const std::string& text) {
  VehicleFile file;
  auto failure = parse_vehicle_json(text, "test.json", &file);
  EXPECT_TRUE(failure.has_value()) << text;
  return failure.value_or(Failure{});
}

float rounded_up(double x) {
  float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

TEST(ConfigPhysics, DemoAgvIsReadAndPrepared) {
  const VehicleFile file = parsed(with_physics(R"("mass": 80.0, )" + kDemoBrakes));
  ASSERT_TRUE(file.has_physics);
  EXPECT_FALSE(file.paper_braking_model);
  EXPECT_EQ(file.mass, 80.0f);
  ASSERT_EQ(file.brakes.size(), 2u);
  EXPECT_EQ(file.brakes[0].at.x, 0.0f);
  EXPECT_EQ(file.brakes[0].at.y, 0.25f);
  EXPECT_EQ(file.brakes[1].at.y, -0.25f);
  EXPECT_EQ(file.brakes[1].kind, BrakeKind::coulomb);
  EXPECT_EQ(file.brakes[1].c, 120.0f);
  const VehicleConfig view = file.view();
  EXPECT_TRUE(view.has_physics);
  EXPECT_EQ(view.physics.brakes.size(), 2u);
  auto vehicle = std::make_unique<Vehicle>();
  Diagnostic why;
  EXPECT_EQ(prepare_vehicle(view, vehicle.get(), &why), Status::safe) << core_failure(why).message;
  EXPECT_TRUE(vehicle->uses_physics);
}

TEST(ConfigPhysics, DefaultsAreTheFootprintsMoments) {
  const VehicleFile file = parsed(with_physics(R"("mass": 80.0, )" + kDemoBrakes));
  const sim::Footprint fp = sim::footprint_of(file.shape);
  const double j = fp.inertia_about(80.0, 0.0, 0.0);
  EXPECT_EQ(file.centroid.x, static_cast<float>(fp.cx));
  EXPECT_EQ(file.centroid.y, static_cast<float>(fp.cy));
  EXPECT_EQ(file.inertia, rounded_up(j));
  EXPECT_GE(static_cast<double>(file.inertia), j);  // rounded up: conservative for BM*
  EXPECT_LT(static_cast<double>(std::nextafter(file.inertia, 0.0f)), j);
  // The rectangle x in [-0.25, 0.45], y in [-0.3, 0.3]: centroid (0.1, 0), J = m ((a^2 + b^2) / 12 + 0.1^2).
  EXPECT_NEAR(file.centroid.x, 0.1, 1e-7);
  EXPECT_NEAR(file.centroid.y, 0.0, 1e-7);
  EXPECT_NEAR(file.inertia, 80.0 * ((0.7 * 0.7 + 0.6 * 0.6) / 12.0 + 0.1 * 0.1), 1e-5);
}

TEST(ConfigPhysics, ExplicitMomentsAreKeptAndEachDefaultsAlone) {
  const VehicleFile both = parsed(with_physics(R"("mass": 80.0, )" + kDemoBrakes +
                                               R"(, "inertia": 12.5, "centroid": [0.05, -0.02])"));
  EXPECT_EQ(both.inertia, 12.5f);
  EXPECT_EQ(both.centroid.x, 0.05f);
  EXPECT_EQ(both.centroid.y, -0.02f);
  const VehicleFile defaults = parsed(with_physics(R"("mass": 80.0, )" + kDemoBrakes));
  const VehicleFile only_j = parsed(with_physics(R"("mass": 80.0, "inertia": 9.0, )" + kDemoBrakes));
  EXPECT_EQ(only_j.inertia, 9.0f);
  EXPECT_EQ(only_j.centroid.x, defaults.centroid.x);
  const VehicleFile only_g = parsed(with_physics(R"("centroid": [0.0, 0.1], "mass": 80.0, )" + kDemoBrakes));
  EXPECT_EQ(only_g.centroid.y, 0.1f);
  EXPECT_EQ(only_g.inertia, defaults.inertia);  // J about the reference point, not about the centroid
}

TEST(ConfigPhysics, KindsAndBrakingModelAreRead) {
  const VehicleFile file = parsed(with_physics(
      R"("mass": 50, "brakes": [{"c": 1, "kind": "proportional", "at": [1, 2]}, {"at": [0, 0], "kind": "power", "c": 200},
          {"at": [0, 0], "kind": "viscous", "c": 3}])",
      R"(, "braking_model": "paper")"));
  ASSERT_EQ(file.brakes.size(), 3u);
  EXPECT_EQ(file.brakes[0].kind, BrakeKind::proportional);
  EXPECT_EQ(file.brakes[0].at.x, 1.0f);
  EXPECT_EQ(file.brakes[0].at.y, 2.0f);
  EXPECT_EQ(file.brakes[1].kind, BrakeKind::power);
  EXPECT_EQ(file.brakes[2].kind, BrakeKind::viscous);  // the core refuses it, not the reader
  EXPECT_TRUE(file.paper_braking_model);
  Diagnostic why;
  EXPECT_EQ(validate_vehicle(file.view(), &why), Status::physics_brake_viscous);
  EXPECT_FALSE(parsed(with_physics(R"("mass": 80.0, )" + kDemoBrakes, R"(, "braking_model": "physics")"))
                   .paper_braking_model);
  EXPECT_FALSE(parsed(kHead + "}").has_physics);
  EXPECT_TRUE(parsed(kHead + R"(, "braking_model": "paper"})").paper_braking_model);
}

TEST(ConfigPhysics, RefusalsNameFieldIndexAndValue) {
  const Failure kind = refused(with_physics(R"("mass": 80.0, "brakes": [{"at": [0, 1], "kind": "coulomb", "c": 1},
      {"at": [0, 1], "kind": "Coulomb", "c": 1}])"));
  EXPECT_EQ(kind.status, status::kBrakeKindUnknown);
  EXPECT_NE(kind.message.find("physics.brakes[1].kind = \"Coulomb\""), std::string::npos) << kind.message;
  EXPECT_NE(kind.message.find("did you mean \"coulomb\""), std::string::npos) << kind.message;

  const Failure model = refused(with_physics(R"("mass": 80.0, )" + kDemoBrakes, R"(, "braking_model": "papr")"));
  EXPECT_EQ(model.status, status::kBrakingModelUnknown);
  EXPECT_NE(model.message.find("braking_model = \"papr\""), std::string::npos) << model.message;
  EXPECT_NE(model.message.find("did you mean \"paper\""), std::string::npos) << model.message;

  const Failure alone = refused(kHead + R"(, "braking_model": "physics"})");
  EXPECT_EQ(alone.status, status::kFieldMissing);
  EXPECT_NE(alone.message.find("\"physics\""), std::string::npos) << alone.message;

  const Failure coordinate = refused(with_physics(R"("mass": 80.0, "brakes": [{"at": [0, "1"], "kind": "power", "c": 1}])"));
  EXPECT_EQ(coordinate.status, status::kFieldWrongType);
  EXPECT_NE(coordinate.message.find("physics.brakes[0].at.y must be a number"), std::string::npos)
      << coordinate.message;

  const Failure typo = refused(with_physics(R"("mass": 80.0, "inertai": 3, )" + kDemoBrakes));
  EXPECT_EQ(typo.status, status::kFieldUnknown);
  EXPECT_NE(typo.message.find("did you mean \"inertia\""), std::string::npos) << typo.message;

  const Failure missing = refused(with_physics(R"("mass": 80.0, "brakes": [{"at": [0, 1], "c": 1}])"));
  EXPECT_EQ(missing.status, status::kFieldMissing);
  EXPECT_NE(missing.message.find("physics.brakes[0] has no field \"kind\""), std::string::npos) << missing.message;

  const Failure centroid = refused(with_physics(R"("mass": 80.0, "centroid": [1, 2, 3], )" + kDemoBrakes));
  EXPECT_EQ(centroid.status, status::kFieldWrongLength);
  EXPECT_NE(centroid.message.find("physics.centroid must have 2 elements"), std::string::npos) << centroid.message;
}

TEST(ConfigPhysics, The17thBrakeIsRefusedWhereItStarts) {
  std::string brakes = R"("brakes": [)";
  for (int i = 0; i < 17; ++i) {
    brakes += std::string(i == 0 ? "" : ", ") + R"({"at": [0, 1], "kind": "coulomb", "c": 1})";
  }
  const Failure f = refused(with_physics(R"("mass": 80.0, )" + brakes + "]"));
  EXPECT_EQ(f.status, status_name(Status::physics_brakes_too_many));
  EXPECT_NE(f.message.find("physics.brakes[16]"), std::string::npos) << f.message;
}

TEST(ConfigPhysics, ShapeWithoutAreaNeedsExplicitMoments) {
  const std::string line = R"({"shape": [[0.45, 0.0], [-0.25, 0.0]], "braking": [[1.25, 0.3]], "latency": 0.1, "physics": {)";
  const Failure f = refused(line + R"("mass": 80.0, "inertia": 5.0, )" + kDemoBrakes + "}}");
  EXPECT_EQ(f.status, status::kPhysicsMomentsUndefined);
  EXPECT_NE(f.message.find("give physics.inertia and physics.centroid"), std::string::npos) << f.message;
  const VehicleFile given = parsed(line + R"("mass": 80.0, "inertia": 5.0, "centroid": [0.1, 0], )" + kDemoBrakes + "}}");
  EXPECT_EQ(given.inertia, 5.0f);
  // An empty shape is the core's to name, not a missing moment.
  const Failure empty = refused(R"({"shape": [], "braking": [[1.25, 0.3]], "latency": 0.1, "physics": {"mass": 80.0, )" +
                                kDemoBrakes + "}}");
  EXPECT_EQ(empty.status, status_name(Status::shape_empty));
}

// The simulator brakes the vehicle the file describes: its brakes and moments copied exactly.
TEST(ConfigPhysics, SimulatorVehicleOfAZoneFile) {
  const VehicleFile file = parsed(with_physics(
      R"("mass": 80.1, "centroid": [0.1, -0.0123], "brakes": [{"at": [0.1, 0.25], "kind": "power", "c": 200.3},
          {"at": [0.0, -0.25], "kind": "proportional", "c": 7.7}])"));
  const sim::SimVehicle v = sim::sim_vehicle_of(file.view());
  EXPECT_EQ(v.shape.size(), 4u);
  EXPECT_EQ(v.shape[3].x, 0.45f);
  EXPECT_EQ(v.mass, double{80.1f});
  EXPECT_EQ(v.v_max, 2.5);  // the table's last speed
  ASSERT_EQ(v.brakes.size(), 2u);
  EXPECT_EQ(v.brakes[0].x, double{0.1f});
  EXPECT_EQ(v.brakes[0].y, 0.25);
  EXPECT_EQ(v.brakes[0].kind, BrakeKind::power);
  EXPECT_EQ(v.brakes[0].c, double{200.3f});
  EXPECT_EQ(v.brakes[1].kind, BrakeKind::proportional);
  EXPECT_EQ(v.brakes[1].c, double{7.7f});
  EXPECT_TRUE(v.explicit_moments);
  EXPECT_EQ(v.inertia, double{file.inertia});
  EXPECT_EQ(v.cx, double{0.1f});
  EXPECT_EQ(v.cy, double{-0.0123f});
  EXPECT_FALSE(sim::sim_vehicle_of(parsed(kHead + "}").view()).explicit_moments);
}

}  // namespace
}  // namespace sams::cli
