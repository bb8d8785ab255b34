// SPDX-License-Identifier: MIT
// The saved counterexamples that `sams replay` reads, detected by content:
//   - a property case (properties/gen/cases.hpp to_json): the SPEC §5 vehicle fields at the top
//     level plus "velocity": {"v": [a, b], "w": [c, d]} and "property": NAME;
//   - a reference Input (reference/inputs.hpp to_json): {"name", "config": <SPEC §5 file>,
//     "v": [a, b], "w": [c, d]};
//   - a fuzz zone record (fuzz/fuzz_input.hpp decode_zone): binary, any length.
// A file that holds a byte JSON text cannot hold (a control character other than tab, LF, CR)
// is a zone record; any other file must be one JSON object of the first two forms.
//
// Unlike the vehicle-file reader (config_json.hpp), nothing of the domain is judged here: a
// counterexample may be outside SPEC §3 on purpose (IN-1, OVF-1 cases: 65 footprint points,
// arc_segments 1000, "NaN"), and the core must be the one that rejects it. Non-finite numbers are
// read from the strings "NaN", "inf" and "-inf" (how cases.hpp writes them); "-0" keeps its sign.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config_json.hpp"
#include "reference/owned_config.hpp"
#include "sams/types.hpp"

namespace sams::cli {

/// The vehicle (config() is a view into it) and the velocity box of one saved case.
struct ReplayCase : reference::OwnedConfig {
  std::string format;    ///< "property", "reference_input" or "fuzz_zone_record"
  std::string name;      ///< the property name, the Input name, or "" (a zone record)
  std::string note;      ///< e.g. trailing bytes of a zone record that decode_zone ignores
  std::size_t bytes = 0;
  VelocityBox box{};
};

/// Largest case file read.
inline constexpr std::size_t kMaxCaseBytes = 16u << 20;

/// Reads `path` and detects its form; a Failure (exit 2) when it is none of them.
[[nodiscard]] std::optional<Failure> load_replay_case(const std::string& path, ReplayCase* out);

/// Parses file content (`origin` names it in messages).
[[nodiscard]] std::optional<Failure> parse_replay_case(const std::string& bytes, const std::string& origin,
                                                       ReplayCase* out);

}  // namespace sams::cli
