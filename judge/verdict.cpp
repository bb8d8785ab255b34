// SPDX-License-Identifier: MIT
#include "judge/verdict.hpp"

#include <cstdio>
#include <utility>

namespace sams::judge {

const char* outcome_name(Outcome outcome) noexcept {
  switch (outcome) {
    case Outcome::pass:
      return "pass";
    case Outcome::fail:
      return "fail";
    case Outcome::not_judged:
      return "not judged";
  }
  return "?";
}

std::string Verdict::summary() const {
  char figures[160];
  std::snprintf(figures, sizeof figures, ": %zu cases, worst %.6g %s (bound %.6g %s)", cases, worst, unit.c_str(),
                bound, unit.c_str());
  std::string out = id + " " + outcome_name(outcome);
  if (outcome != Outcome::not_judged) out += figures;
  if (!witness.empty()) out += "; " + witness;
  return out;
}

Verdict judged(std::string_view id, bool holds, std::size_t cases, double worst, double bound, std::string unit,
               std::string witness) {
  Verdict v;
  v.id = std::string(id);
  v.outcome = holds ? Outcome::pass : Outcome::fail;
  v.cases = cases;
  v.worst = worst;
  v.bound = bound;
  v.unit = std::move(unit);
  v.witness = std::move(witness);
  return v;
}

Verdict not_judged(std::string_view id, std::string reason) {
  Verdict v;
  v.id = std::string(id);
  v.outcome = Outcome::not_judged;
  v.witness = std::move(reason);
  return v;
}

}  // namespace sams::judge
