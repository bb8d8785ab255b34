// SPDX-License-Identifier: MIT
// The oracles accept the float32 core's zones: BM-2, SZ-1, SZ-2 (and SZ-2 of the reference without
// q_num), SZ-3 and SC-1, on the demo boxes and on the 1,000 random inputs of num_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "reference/inputs.hpp"
#include "judge/suite.hpp"
#include "reference/reference.hpp"
#include "test_support.hpp"

namespace sams::reference {
namespace {

using namespace sams::judge;

void check_input(const Input& in, const judge::SuiteOptions& options, test::Tally* tally) {
  const VehicleConfig config = in.config();
  const ReferenceZone<float> zone = core_zone_f32(config, in.velocity);
  tally->add(zone.status);
  if (zone.status != Status::safe) {
    return;
  }
  const ReferenceZone<Mp> ref = reference_zone_mpfr(config, in.velocity);
  ASSERT_EQ(ref.status, Status::safe) << in.to_json();
  const judge::SuiteReport r = judge::check_zone(config, in.velocity, zone, ref, options);
  EXPECT_TRUE(r.holds()) << r.summary() << "for " << in.to_json();
}

// REQ: BM-2 SZ-1 SZ-2 SZ-3 SC-1
TEST(Oracles, AcceptTheCoreOnTheDemoBoxes) {
  judge::SuiteOptions options;
  options.scan_sampling = 16;
  options.sweep.grid = 9;
  options.sweep.lambdas = 33;
  test::Tally tally;
  for (const Input& in : demo_inputs()) {
    SCOPED_TRACE(in.name);
    check_input(in, options, &tally);
  }
  EXPECT_EQ(tally.accepted, static_cast<int>(demo_inputs().size()));
}

class RandomOracles : public ::testing::TestWithParam<int> {};

// REQ: BM-2 SZ-1 SZ-2 SZ-3 SC-1
TEST_P(RandomOracles, AcceptTheCore) {
  // Lighter sampling than the demo's (SuiteOptions::sampled), with one edge point and a 4 x 4 grid.
  judge::SuiteOptions options = judge::SuiteOptions::sampled();
  options.scan_sampling = 2;
  options.sweep.per_edge = 1;
  options.sweep.grid = 4;
  options.bm_grid = 11;
  options.bm_random = 50;
  test::Tally tally;
  for (int i = 0; i < test::kInputsPerChunk; ++i) {
    const Input in = random_input(test::random_seed(GetParam(), i));
    SCOPED_TRACE(in.name);
    check_input(in, options, &tally);
  }
  std::printf("oracles random chunk %d: %s\n", GetParam(), tally.str().c_str());
}

INSTANTIATE_TEST_SUITE_P(Chunks, RandomOracles, ::testing::Range(0, test::kRandomChunks));

}  // namespace
}  // namespace sams::reference
