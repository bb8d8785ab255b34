// SPDX-License-Identifier: MIT
// The one result type of every requirement check (docs/requirements.md §4): which requirement,
// what came out, how much was looked at, the worst figure next to its bound, and where it is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace sams::judge {

/// What a check concluded.
enum class Outcome : std::uint8_t {
  pass = 0,        ///< every case judged holds
  fail = 1,        ///< at least one case breaks the requirement; `witness` names the worst
  not_judged = 2,  ///< the requirement could not be judged here (outside the domain, no scanner,
                   ///< no physics, the other side refused): a stated gap, never a pass
};

[[nodiscard]] const char* outcome_name(Outcome outcome) noexcept;

/// How hard a judge looks: `fast` for fuzzing (a budgeted subset, chosen by the input), `exhaustive`
/// for replay, properties and evidence (every sector, every point). One implementation; the depth
/// only chooses how many of its cases are visited, never a different bound.
enum class Depth : std::uint8_t { fast = 0, exhaustive = 1 };

struct Verdict {
  std::string id;                       ///< requirement ID, e.g. "SC-1"
  Outcome outcome = Outcome::not_judged;
  std::size_t cases = 0;                ///< how many cases were judged (sectors, points, motions)
  double worst = 0;                     ///< the worst figure, in the unit of `bound`
  double bound = 0;                     ///< what `worst` is held against (worst <= bound holds)
  std::string unit;                     ///< unit of worst and bound, e.g. "units", "m", "normalised"
  std::string witness;                  ///< one sentence: where the worst is, with its values

  [[nodiscard]] bool passed() const { return outcome == Outcome::pass; }
  [[nodiscard]] bool failed() const { return outcome == Outcome::fail; }
  /// "SC-1 pass: 540 cases, worst 0.98 units (bound 1 units); sector 37: ..."
  [[nodiscard]] std::string summary() const;
};

/// A verdict judged against `bound`: pass when the worst holds, fail otherwise.
[[nodiscard]] Verdict judged(std::string_view id, bool holds, std::size_t cases, double worst, double bound,
                             std::string unit, std::string witness);

/// A verdict for a requirement that was not judged, with the reason.
[[nodiscard]] Verdict not_judged(std::string_view id, std::string reason);

}  // namespace sams::judge
