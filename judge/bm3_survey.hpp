// SPDX-License-Identifier: MIT
// The BM-3 survey (docs/requirements.md §4 BM-3): random layouts by brake kind and layout class,
// each braked in the §6.2 simulator from random motions, pivots and spins, the stop held against
// the paper's BM and against BM* of the same measured table. BM fails where A3a fails; BM* must
// not fail anywhere. Viscous braking is the negative control: refused by BM*, violating BM.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sams::judge {

struct Bm3SurveyRow {
  std::string kind;    ///< "coulomb", "proportional", "power", "mix", "viscous (control)"
  std::string layout;  ///< "symmetric axle", "asymmetric axle", "anywhere", "off-centre mass"
  int vehicles = 0;
  int motions = 0;
  double worst_bm = 0;       ///< stop / BM, worst
  double worst_star = 0;     ///< stop / BM*, worst (0 for the control: refused)
  int bm_violations = 0;
  int star_violations = 0;
  int star_refused = 0;      ///< vehicles BM* refuses (viscous; a layout that can turn without braking)
};

struct Bm3Survey {
  std::vector<Bm3SurveyRow> rows;
  std::uint64_t seed = 0;
  int motions = 0;
  int star_violations = 0;  ///< over every row but the control: must be 0
  double worst_star = 0;
  std::string worst_star_vehicle;  ///< the simulator file of the worst BM* case
};

/// `vehicles` random vehicles per (kind, layout) row, `motions` motions each.
[[nodiscard]] Bm3Survey run_bm3_survey(std::uint64_t seed, int vehicles, int motions);

}  // namespace sams::judge
