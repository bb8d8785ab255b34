// SPDX-License-Identifier: MIT
// The velocity bands of `sams export` and each band's zone, computed by the core itself
// (prepare_vehicle + compute_zone, as `sams zone` does): EXP-1 forbids a re-implementation.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config_json.hpp"
#include "sams/pipeline.hpp"

namespace sams::cli {

/// One "LO:HI" of a band list, with its text for messages and names.
struct Band {
  float lo = 0;
  float hi = 0;
  std::string text;
};

/// Parses "a:b,c:d,..." given to `option` (each item as parse_interval); an empty item is an error.
[[nodiscard]] std::optional<Failure> parse_bands(std::string_view list, const std::string& option,
                                                 std::vector<Band>* out);

/// One band's zone as the core returned it.
struct BandZone {
  std::vector<Vec2> points;  ///< W
  std::vector<Vec2> hull;    ///< the core's hull of W (counter-clockwise)
  std::vector<std::int32_t> scan;
  float q = 0;
};

/// The vehicle prepared once; zone() runs compute_zone for one (v band x w band).
class BandZones {
 public:
  /// prepare_vehicle on the file's configuration; `file` must outlive this object.
  [[nodiscard]] std::optional<Failure> prepare(const VehicleFile& file);
  /// The band's zone; a band the core refuses (outside the domain) is a failure naming the band.
  [[nodiscard]] std::optional<Failure> zone(const Band& v, const Band& w, BandZone* out) const;
  [[nodiscard]] const Vehicle& vehicle() const { return *vehicle_; }

 private:
  // Vehicle (~100 kB) and ZoneStorage (~1.5 MB) are too large for the stack.
  std::unique_ptr<Vehicle> vehicle_ = std::make_unique<Vehicle>();
  std::unique_ptr<ZoneStorage> storage_ = std::make_unique<ZoneStorage>();
};

}  // namespace sams::cli
