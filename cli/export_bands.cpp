// SPDX-License-Identifier: MIT
#include "export_bands.hpp"

#include <span>

namespace sams::cli {

std::optional<Failure> parse_bands(std::string_view list, const std::string& option, std::vector<Band>* out) {
  out->clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string_view item = list.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    Band band;
    band.text = std::string(item);
    if (auto f = parse_interval(item, option, &band.lo, &band.hi)) {
      return f;
    }
    out->push_back(std::move(band));
    if (comma == std::string_view::npos) {
      return std::nullopt;
    }
    start = comma + 1;
  }
}

std::optional<Failure> BandZones::prepare(const VehicleFile& file) {
  Diagnostic d;
  if (prepare_vehicle(file.view(), vehicle_.get(), &d) != Status::safe) {
    return core_failure(d);
  }
  return std::nullopt;
}

std::optional<Failure> BandZones::zone(const Band& v, const Band& w, BandZone* out) const {
  const VelocityBox velocity{v.lo, v.hi, w.lo, w.hi};
  const ZoneBuffers buffers = storage_->buffers();
  Zone zone;
  Diagnostic d;
  if (compute_zone(*vehicle_, velocity, buffers, &zone, &d) != Status::safe) {
    Failure f = core_failure(d);
    f.message = "band v " + v.text + " x w " + w.text + ": " + f.message;
    return f;
  }
  const auto take = [](auto buffer, std::int32_t count) {
    const auto s = std::span(buffer).first(static_cast<std::size_t>(count));
    return std::vector(s.begin(), s.end());
  };
  out->points = take(std::span<const Vec2>(buffers.points), zone.point_count);
  out->hull = take(std::span<const Vec2>(buffers.hull), zone.hull_count);
  out->scan = take(std::span<const std::int32_t>(buffers.scan), zone.scan_count);
  out->q = zone.radius.q;
  return std::nullopt;
}

}  // namespace sams::cli
