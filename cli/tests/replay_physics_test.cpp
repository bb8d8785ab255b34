// SPDX-License-Identifier: MIT
// REQ-FILE: IN-1
// A counterexample's physics survives the JSON case codec: what the writers (reference::Input::to_json,
// properties/gen/cases.hpp to_json, both through reference::physics_members_json) write, `sams replay`
// (cli/replay_case.cpp) reads back bit for bit — also a kind value the core must refuse.
#include <gtest/gtest.h>

#include <string>

#include "reference/inputs.hpp"
#include "replay_case.hpp"

namespace sams::cli {
namespace {

reference::Input input_with_physics() {
  reference::Input in;
  in.name = "physics/round-trip";
  in.shape = {{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
  in.braking = {{1.25f, 0.3f}, {2.5f, 1.05f}};
  in.latency = 0.1f;
  in.has_physics = true;
  in.mass = 80.1f;
  in.brakes = {Brake{{0.0f, 0.25f}, BrakeKind::coulomb, 120.3f}, Brake{{-0.1f, -0.25f}, BrakeKind::proportional, 7.7f},
               Brake{{0.2f, 1e-7f}, BrakeKind::power, 200.0f}, Brake{{0.0f, 0.0f}, static_cast<BrakeKind>(7), 1.0f}};
  in.inertia = 6.46666718f;
  in.centroid = {0.1f, -0.0123f};
  in.paper_braking_model = true;
  in.velocity = {1.0f, 1.1f, -0.1f, 0.1f};
  return in;
}

void expect_same_physics(const reference::OwnedConfig& a, const reference::OwnedConfig& b) {
  EXPECT_EQ(a.has_physics, b.has_physics);
  EXPECT_EQ(a.mass, b.mass);
  ASSERT_EQ(a.brakes.size(), b.brakes.size());
  for (std::size_t i = 0; i < a.brakes.size(); ++i) {
    EXPECT_EQ(a.brakes[i].at.x, b.brakes[i].at.x) << i;
    EXPECT_EQ(a.brakes[i].at.y, b.brakes[i].at.y) << i;
    EXPECT_EQ(a.brakes[i].kind, b.brakes[i].kind) << i;
    EXPECT_EQ(a.brakes[i].c, b.brakes[i].c) << i;
  }
  EXPECT_EQ(a.inertia, b.inertia);
  EXPECT_EQ(a.centroid.x, b.centroid.x);
  EXPECT_EQ(a.centroid.y, b.centroid.y);
  EXPECT_EQ(a.paper_braking_model, b.paper_braking_model);
}

TEST(ReplayPhysics, ReferenceInputRoundTrips) {
  const reference::Input in = input_with_physics();
  const std::string text = in.to_json();
  ReplayCase c;
  const auto failure = parse_replay_case(text, "case.json", &c);
  ASSERT_FALSE(failure.has_value()) << failure->message << "\n" << text;
  EXPECT_EQ(c.format, "reference_input");
  expect_same_physics(c, in);
  expect_same_physics(reference::Input::from_json(text), in);
}

TEST(ReplayPhysics, PropertyCaseRoundTrips) {
  const reference::Input in = input_with_physics();
  const std::string text = R"({"property": "BM3", "shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]],
      "braking": [[1.25, 0.3], [2.5, 1.05]], "latency": 0.1)" +
                           reference::physics_members_json(in) + R"(, "velocity": {"v": [1, 1.1], "w": [0, 0]}})";
  ReplayCase c;
  const auto failure = parse_replay_case(text, "case.json", &c);
  ASSERT_FALSE(failure.has_value()) << failure->message << "\n" << text;
  EXPECT_EQ(c.format, "property");
  expect_same_physics(c, in);
  EXPECT_TRUE(c.config().has_physics);
  EXPECT_EQ(c.config().physics.brakes.size(), 4u);
}

TEST(ReplayPhysics, WithoutPhysicsNothingIsWritten) {
  reference::Input in = input_with_physics();
  in.has_physics = false;
  in.paper_braking_model = false;
  EXPECT_EQ(reference::physics_members_json(in), "");
  ReplayCase c;
  ASSERT_FALSE(parse_replay_case(in.to_json(), "case.json", &c).has_value());
  EXPECT_FALSE(c.has_physics);
  EXPECT_TRUE(c.brakes.empty());
}

TEST(ReplayPhysics, MalformedPhysicsIsRefusedWithItsPath) {
  const std::string head = R"({"config": {"shape": [[1, 0]], "braking": [[1, 1]], "latency": 0, "physics": )";
  const std::string tail = R"(}, "v": [0, 0], "w": [0, 0]})";
  const struct {
    const char* physics;
    const char* status;
    const char* path;
  } cases[] = {
      {R"({"mass": 1, "brakes": [], "inertia": 1})", status::kFieldMissing, "config.physics"},
      {R"({"mass": 1, "brakes": [{"at": [0, 0], "kind": "dry", "c": 1}], "inertia": 1, "centroid": [0, 0]})",
       status::kBrakeKindUnknown, "config.physics.brakes[0].kind"},
      {R"({"mass": 1, "brakes": [{"at": [0], "kind": 0, "c": 1}], "inertia": 1, "centroid": [0, 0]})",
       status::kFieldWrongLength, "config.physics.brakes[0].at"},
      {R"({"mass": "1", "brakes": [], "inertia": 1, "centroid": [0, 0]})", status::kFieldWrongType,
       "config.physics.mass"},
  };
  for (const auto& k : cases) {
    ReplayCase c;
    const auto failure = parse_replay_case(head + k.physics + tail, "case.json", &c);
    ASSERT_TRUE(failure.has_value()) << k.physics;
    EXPECT_EQ(failure->status, k.status) << failure->message;
    EXPECT_NE(failure->message.find(k.path), std::string::npos) << failure->message;
  }
}

}  // namespace
}  // namespace sams::cli
