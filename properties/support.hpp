// SPDX-License-Identifier: MIT
// What every property file needs: run the float32 core on a generated case, classify the case,
// and keep a failing case as a replayable JSON file (the last failing case RapidCheck evaluates
// is the shrunk one, so each failure overwrites the file).
#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cfenv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "properties/gen/cases.hpp"
#include "sams/pipeline.hpp"

namespace sams::props {

/// The folder for shrunk counterexamples (set by CMake to corpus/regressions/properties/).
inline std::filesystem::path regression_folder() {
#ifdef SAMS_PROPERTY_REGRESSIONS
  return SAMS_PROPERTY_REGRESSIONS;
#else
  return "corpus/regressions/properties";
#endif
}

/// Writes `c` as `<property>.json` when `ok` is false, then asserts it.
inline void keep_if_failing(bool ok, const gen::Case& c, const std::string& property, const std::string& what) {
  if (!ok) {
    std::filesystem::create_directories(regression_folder());
    std::ofstream(regression_folder() / (property + ".json")) << gen::to_json(c, property) << "\n";
    RC_FAIL(property + ": " + what + "; case kept in " + (regression_folder() / (property + ".json")).string());
  }
}

/// The float32 core on one case, with its own storage.
struct CoreRun {
  std::unique_ptr<Vehicle> vehicle = std::make_unique<Vehicle>();
  std::unique_ptr<ZoneStorage> storage = std::make_unique<ZoneStorage>();
  Zone zone;
  Diagnostic why;
  Status prepared = Status::safe;
  Status status = Status::safe;
  bool fp_flags = false;  ///< FE_OVERFLOW, FE_INVALID or FE_DIVBYZERO raised inside the core

  explicit CoreRun(const gen::Case& c) {
    std::feclearexcept(FE_ALL_EXCEPT);
    prepared = prepare_vehicle(c.config(), vehicle.get(), &why);
    status = prepared == Status::safe ? compute_zone(*vehicle, c.box, storage->buffers(), &zone, &why) : prepared;
    fp_flags = std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO) != 0;
    std::feclearexcept(FE_ALL_EXCEPT);
  }
};

/// The spread of cases: the regions where the algorithm branches.
inline void classify(const gen::Case& c) {
  RC_TAG(gen::box_kind_name(c.kind));
  RC_CLASSIFY(c.braking.size() == 1, "one measurement");
  RC_CLASSIFY(c.braking.size() > 1, "several measurements");
  RC_CLASSIFY(c.has_scanner, "scanner");
  RC_CLASSIFY(c.shape.size() <= 2, "degenerate footprint");
  const long double u = gen::corner_speed(c.box, c.radius());
  RC_CLASSIFY(u > c.braking.back().v, "extrapolation above v_m");
}

}  // namespace sams::props
