// SPDX-License-Identifier: MIT
// BM-3 for the configured vehicle (docs/requirements.md §4): its physics, braked in the §6.2
// simulator from every kind of motion of its velocity domain, never stops beyond the braking
// model of step 1 (BM*, or the paper's BM when the file asks for it), built from the straight
// table measured in the same simulator at the file's table speeds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "judge/verdict.hpp"
#include "reference/simulator.hpp"
#include "sams/types.hpp"

namespace sams::judge {

struct Bm3Options {
  Depth depth = Depth::exhaustive;
  std::uint64_t seed = 1;
  /// The grid covers the domain u* <= 1.5 v_m: `directions` directions of (v, D w) times `levels`
  /// energy levels; then `random` uniform motions of the domain, then a directed search (pattern
  /// search on direction and level) from the `starts` worst motions found.
  int directions = 72;
  int levels = 12;
  int random = 600;
  int starts = 6;
};

/// One motion judged.
struct Bm3Motion {
  float v = 0;
  float w = 0;
  double ratio = 0;  ///< max of |s_sim| / |s bound| and |alpha_sim| / |alpha bound| (<= 1 holds)
};

struct Bm3VehicleReport {
  Verdict verdict;
  std::string model;                 ///< "BM*" or "paper BM"
  std::vector<double> table_speeds;  ///< the file's v_j
  std::vector<double> measured;      ///< the simulator's straight stop at each (double)
  std::vector<double> configured;    ///< the file's s_j
  bool table_covers = true;          ///< every s_j >= the simulated stop: the file's zone is safe too
  Bm3Motion worst{};
  std::size_t grid = 0;
  std::size_t random = 0;
  std::size_t search = 0;
};

/// BM-3 judged for `config`; not judged (with the reason) when it has no physics or the core
/// refuses it.
[[nodiscard]] Bm3VehicleReport judge_bm3_vehicle(const VehicleConfig& config, const Bm3Options& options = {});

}  // namespace sams::judge
