// SPDX-License-Identifier: MIT
// SVG drawing of one zone case (`sams zone --svg FILE`).
#pragma once

#include <optional>
#include <span>
#include <string>

#include "config_json.hpp"
#include "sams/types.hpp"

namespace sams::cli {

/// Everything the drawing shows; spans point into the zone's buffers.
struct ZoneDrawing {
  const VehicleFile* vehicle = nullptr;
  std::string title;
  BrakingBox box{};
  float q = 0.0f;
  std::span<const Vec2> points;  ///< W
  std::span<const Vec2> hull;    ///< conv(W), counter-clockwise
  std::span<const std::int32_t> scan;
};

/// The SVG text: footprint, the four limiting braking motions, W, conv(W), A(W; q), the scan
/// field, legend and scale bar; y axis up. Element ids: footprint, motion-0..3, zone-points,
/// zone-hull, zone-buffer, scan-field, scanner, frame-c0, legend, scale-bar.
[[nodiscard]] std::string render_zone_svg(const ZoneDrawing& drawing);

/// render_zone_svg into `path`; fails with output_unwritable.
[[nodiscard]] std::optional<Failure> write_zone_svg(const std::string& path, const ZoneDrawing& drawing);

}  // namespace sams::cli
