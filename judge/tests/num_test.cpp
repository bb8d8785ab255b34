// SPDX-License-Identifier: MIT
// REQ-FILE: NUM-1
// NUM-1 and NUM-2 on the demo vehicle's boxes and on 1,000 random inputs of the domain.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "judge/num1.hpp"
#include "reference/inputs.hpp"
#include "test_support.hpp"

namespace sams::reference {
namespace {

using namespace sams::judge;

struct Worst {
  double error = -1;
  std::string name;
  std::string input;
  double num2_excess = -1e300;
  std::string num2_input;
};

void check_input(const Input& in, test::Tally* tally, Worst* worst) {
  const Comparison c = compare(in.config(), in.velocity);
  tally->add(c.status_f32);
  EXPECT_TRUE(c.num1_holds) << "NUM-1 fails at " << c.worst_name << " (" << c.worst_error
                            << " of the bound; statuses " << status_name(c.status_f32) << " / "
                            << status_name(c.status_ref) << ") for " << in.to_json() << "\n"
                            << comparison_json(c).substr(0, 2000);
  if (!c.compared) {
    return;
  }
  EXPECT_TRUE(c.num2_holds) << "NUM-2 fails: A(W_ref; q_A + q_B) leaves the float zone by " << c.num2_worst_excess
                            << " m for " << in.to_json();
  if (c.worst_error > worst->error) {
    worst->error = c.worst_error;
    worst->name = c.worst_name;
    worst->input = in.to_json();
  }
  if (c.num2_worst_excess > worst->num2_excess) {
    worst->num2_excess = c.num2_worst_excess;
    worst->num2_input = in.name;
  }
}

void print(const char* what, const test::Tally& tally, const Worst& w) {
  std::printf("%s: %s\n  largest NUM-1 error %.4g of the bound at %s\n  input %s\n"
              "  NUM-2 closest approach: %.3g m (negative = inside) at %s\n",
              what, tally.str().c_str(), w.error, w.name.c_str(), w.input.c_str(), w.num2_excess,
              w.num2_input.c_str());
}

// REQ: NUM-2
TEST(Num, DemoBoxes) {
  test::Tally tally;
  Worst worst;
  for (const Input& in : demo_inputs()) {
    SCOPED_TRACE(in.name);
    check_input(in, &tally, &worst);
  }
  EXPECT_EQ(tally.accepted, static_cast<int>(demo_inputs().size()));
  print("NUM demo boxes", tally, worst);
}

TEST(Num, ComparisonJsonCarriesEveryOutput) {
  const Input in = demo_inputs()[2];
  const Comparison c = compare(in.config(), in.velocity);
  const nlohmann::json j = nlohmann::json::parse(comparison_json(c));
  EXPECT_EQ(j.at("status"), "safe");
  EXPECT_EQ(j.at("reference_status"), "safe");
  for (const char* name : {"s_min", "s_max", "alpha_min", "alpha_max", "q"}) {
    EXPECT_TRUE(j.at("outputs").at(name).contains("error")) << name;
    EXPECT_TRUE(j.at("outputs").at(name).contains("f32")) << name;
    EXPECT_TRUE(j.at("outputs").at(name).contains("ref")) << name;
  }
  EXPECT_EQ(j.at("points").size(), static_cast<std::size_t>(zone_point_count(4, 8)));
  EXPECT_EQ(j.at("scan").size(), 540U);
  EXPECT_EQ(j.at("worst").at("name"), c.worst_name);
  EXPECT_EQ(j.at("num1_holds"), true);
  EXPECT_EQ(j.at("num2").at("holds"), true);
  // A status mismatch has no finite error: it is written as null, and NUM-1 fails.
  Comparison mismatch;
  mismatch.status_ref = Status::speed_beyond_braking_table;
  mismatch.worst_name = "status";
  mismatch.worst_error = std::numeric_limits<double>::infinity();
  const nlohmann::json m = nlohmann::json::parse(comparison_json(mismatch));
  EXPECT_TRUE(m.at("worst").at("error").is_null());
  EXPECT_EQ(m.at("num1_holds"), false);
}

class RandomNum : public ::testing::TestWithParam<int> {};

// REQ: NUM-2
TEST_P(RandomNum, Num1AndNum2Hold) {
  test::Tally tally;
  Worst worst;
  for (int i = 0; i < test::kInputsPerChunk; ++i) {
    const Input in = random_input(test::random_seed(GetParam(), i));
    SCOPED_TRACE(in.name);
    check_input(in, &tally, &worst);
  }
  // Most random inputs must be in the domain, or the test checks little.
  EXPECT_GE(tally.accepted, test::kInputsPerChunk * 8 / 10) << tally.str();
  print(("NUM random chunk " + std::to_string(GetParam())).c_str(), tally, worst);
}

INSTANTIATE_TEST_SUITE_P(Chunks, RandomNum, ::testing::Range(0, test::kRandomChunks));

}  // namespace
}  // namespace sams::reference
