// SPDX-License-Identifier: MIT
// What every fuzz target shares: the zone record (judge/fuzz_record.hpp), the input being judged,
// and how a finding ends the run (a judge's failing Verdict: printed, then abort, so that libFuzzer
// keeps the input and the replay test fails).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "judge/fuzz_record.hpp"
#include "judge/verdict.hpp"
#include "sams/types.hpp"

// The judge's and the decoder's own code: no coverage or sanitizer instrumentation (their loops
// would add traced compares and features of the harness, not of the core under test).
#if defined(__clang__)
#define SAMS_FUZZ_JUDGE __attribute__((no_sanitize("coverage", "address", "undefined")))
#else
#define SAMS_FUZZ_JUDGE
#endif

namespace sams::fuzz {

using judge::byte_at;
using judge::decode_zone;
using judge::encode_zone;
using judge::float_at;
using judge::Layout;
using judge::print_input;
using judge::ZoneInput;

/// A cheap deterministic hash of the input (FNV-1a), for budget offsets that differ between inputs.
inline std::uint32_t input_hash(const std::uint8_t* data, std::size_t size) {
  std::uint32_t h = 2166136261u;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 16777619u;
  return h;
}

/// The input being judged, printed with a finding (set by the zone targets; may stay null).
inline const ZoneInput* g_current_input = nullptr;

/// A finding: print the requirement, what broke and the input, then abort, so that libFuzzer
/// keeps the input as a crash file and the replay test fails.
[[noreturn]] inline void report_finding(const char* requirement, const char* what) {
  std::fprintf(stderr, "FINDING %s: %s\n", requirement, what);
  if (g_current_input != nullptr) print_input(*g_current_input, stderr);
  std::abort();
}

/// A finding when `verdict` failed (its summary names the worst case); nothing otherwise.
inline void require(const judge::Verdict& verdict) {
  if (!verdict.failed()) return;
  std::fprintf(stderr, "%s\n", verdict.summary().c_str());
  static std::string what;
  what = verdict.witness;
  report_finding(verdict.id.c_str(), what.c_str());
}

}  // namespace sams::fuzz
