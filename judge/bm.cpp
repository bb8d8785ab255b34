// SPDX-License-Identifier: MIT
#include "judge/bm.hpp"

#include "judge/suite.hpp"
#include "reference/oracle_braking.hpp"

namespace sams::judge {

Verdict judge_bm2(const VehicleConfig& config, const VelocityBox& velocity, const BrakingBox& box, int grid,
                  int random, std::uint64_t seed) {
  return bm2_verdict(oracle::check_braking_box(config, velocity, box, grid, random, seed));
}

}  // namespace sams::judge
