// SPDX-License-Identifier: MIT
// The fuzz targets' zone record: bytes <-> a typed SAMS input (vehicle configuration and velocity
// box). The record is fixed (Layout::kRecordSize bytes, short inputs read as zeros) so that a
// mutator can step one field without shifting the others; every float comes from raw bits, so
// NaN, inf and subnormals are reachable. The one codec: the fuzz targets, their seeds and
// `sams replay` of a fuzz record use it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "sams/types.hpp"

namespace sams::judge {

/// Field offsets of the zone record (little-endian).
struct Layout {
  static constexpr std::size_t kShapeCount = 0;   // u8: n = byte % 65
  static constexpr std::size_t kTableCount = 1;   // u8: m = byte % 17
  static constexpr std::size_t kArcSegments = 2;  // u8: L = byte % 70
  static constexpr std::size_t kFlags = 3;        // u8: bit 0 scanner
  static constexpr std::size_t kShape = 4;        // 64 x (f32 x, f32 y)
  static constexpr std::size_t kTable = kShape + 64 * 8;   // 16 x (f32 v, f32 s)
  static constexpr std::size_t kLatency = kTable + 16 * 8;  // f32
  static constexpr std::size_t kBox = kLatency + 4;         // f32 v_min, v_max, w_min, w_max
  static constexpr std::size_t kScanner = kBox + 16;        // f32 x, y, theta, fov0, fov1, unit
  static constexpr std::size_t kSectors = kScanner + 24;    // u16: N = value % 4100
  static constexpr std::size_t kRecordSize = kSectors + 2;
};

inline float float_at(const std::uint8_t* data, std::size_t size, std::size_t offset) {
  std::uint32_t bits = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    if (offset + i < size) {
      bits |= static_cast<std::uint32_t>(data[offset + i]) << (8 * i);
    }
  }
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

inline std::uint32_t byte_at(const std::uint8_t* data, std::size_t size, std::size_t offset) {
  return offset < size ? data[offset] : 0u;
}

/// A decoded zone input with owned storage.
struct ZoneInput {
  std::vector<Vec2> shape;
  std::vector<BrakingMeasurement> braking;
  VehicleConfig config;
  VelocityBox box;

  ZoneInput() = default;
  ZoneInput(const ZoneInput&) = delete;
  ZoneInput& operator=(const ZoneInput&) = delete;
};

inline void decode_zone(const std::uint8_t* data, std::size_t size, ZoneInput* in) {
  using L = Layout;
  const std::uint32_t n = byte_at(data, size, L::kShapeCount) % 65;
  const std::uint32_t m = byte_at(data, size, L::kTableCount) % 17;
  in->shape.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    in->shape[i] = {float_at(data, size, L::kShape + 8 * i), float_at(data, size, L::kShape + 8 * i + 4)};
  }
  in->braking.resize(m);
  for (std::uint32_t j = 0; j < m; ++j) {
    in->braking[j] = {float_at(data, size, L::kTable + 8 * j), float_at(data, size, L::kTable + 8 * j + 4)};
  }
  VehicleConfig& c = in->config;
  c.shape = in->shape;
  c.braking = in->braking;
  c.latency = float_at(data, size, L::kLatency);
  c.arc_segments = static_cast<std::int32_t>(byte_at(data, size, L::kArcSegments) % 70);
  c.has_scanner = (byte_at(data, size, L::kFlags) & 1u) != 0;
  c.scanner.x = float_at(data, size, L::kScanner);
  c.scanner.y = float_at(data, size, L::kScanner + 4);
  c.scanner.theta = float_at(data, size, L::kScanner + 8);
  c.scanner.fov_min = float_at(data, size, L::kScanner + 12);
  c.scanner.fov_max = float_at(data, size, L::kScanner + 16);
  c.scanner.unit = float_at(data, size, L::kScanner + 20);
  c.scanner.sectors = static_cast<std::int32_t>(
      (byte_at(data, size, L::kSectors) | (byte_at(data, size, L::kSectors + 1) << 8)) % 4100);
  in->box = {float_at(data, size, L::kBox), float_at(data, size, L::kBox + 4),
             float_at(data, size, L::kBox + 8), float_at(data, size, L::kBox + 12)};
}

/// The inverse of decode_zone, for writing seeds.
inline std::vector<std::uint8_t> encode_zone(const VehicleConfig& c, const VelocityBox& box) {
  using L = Layout;
  std::vector<std::uint8_t> out(L::kRecordSize, 0);
  const auto put = [&out](std::size_t offset, float f) { std::memcpy(&out[offset], &f, 4); };
  out[L::kShapeCount] = static_cast<std::uint8_t>(c.shape.size());
  out[L::kTableCount] = static_cast<std::uint8_t>(c.braking.size());
  out[L::kArcSegments] = static_cast<std::uint8_t>(c.arc_segments);
  out[L::kFlags] = c.has_scanner ? 1 : 0;
  for (std::size_t i = 0; i < c.shape.size(); ++i) {
    put(L::kShape + 8 * i, c.shape[i].x);
    put(L::kShape + 8 * i + 4, c.shape[i].y);
  }
  for (std::size_t j = 0; j < c.braking.size(); ++j) {
    put(L::kTable + 8 * j, c.braking[j].v);
    put(L::kTable + 8 * j + 4, c.braking[j].s);
  }
  put(L::kLatency, c.latency);
  put(L::kBox, box.v_min);
  put(L::kBox + 4, box.v_max);
  put(L::kBox + 8, box.w_min);
  put(L::kBox + 12, box.w_max);
  put(L::kScanner, c.scanner.x);
  put(L::kScanner + 4, c.scanner.y);
  put(L::kScanner + 8, c.scanner.theta);
  put(L::kScanner + 12, c.scanner.fov_min);
  put(L::kScanner + 16, c.scanner.fov_max);
  put(L::kScanner + 20, c.scanner.unit);
  out[L::kSectors] = static_cast<std::uint8_t>(c.scanner.sectors & 0xff);
  out[L::kSectors + 1] = static_cast<std::uint8_t>((c.scanner.sectors >> 8) & 0xff);
  return out;
}

/// The decoded input as a SPEC §5 vehicle file plus the velocity box, so that a finding can be
/// replayed with the CLI (`sams zone|compare --config FILE --v a:b --w c:d`). Floats with 9
/// significant digits (they round-trip).
inline void print_input(const ZoneInput& in, std::FILE* out) {
  const VehicleConfig& c = in.config;
  std::fprintf(out, "input: {\"shape\": [");
  for (std::size_t i = 0; i < c.shape.size(); ++i) {
    std::fprintf(out, "%s[%.9g, %.9g]", i ? ", " : "", static_cast<double>(c.shape[i].x), static_cast<double>(c.shape[i].y));
  }
  std::fprintf(out, "], \"braking\": [");
  for (std::size_t j = 0; j < c.braking.size(); ++j) {
    std::fprintf(out, "%s[%.9g, %.9g]", j ? ", " : "", static_cast<double>(c.braking[j].v), static_cast<double>(c.braking[j].s));
  }
  std::fprintf(out, "], \"latency\": %.9g, \"arc_segments\": %d", static_cast<double>(c.latency), c.arc_segments);
  if (c.has_scanner) {
    const ScannerConfig& s = c.scanner;
    std::fprintf(out, ", \"scanner\": {\"pose\": [%.9g, %.9g, %.9g], \"fov\": [%.9g, %.9g], \"sectors\": %d, \"unit\": %.9g}",
                 static_cast<double>(s.x), static_cast<double>(s.y), static_cast<double>(s.theta),
                 static_cast<double>(s.fov_min), static_cast<double>(s.fov_max), s.sectors, static_cast<double>(s.unit));
  }
  std::fprintf(out, "}\nvelocity: --v %.9g:%.9g --w %.9g:%.9g\n", static_cast<double>(in.box.v_min),
               static_cast<double>(in.box.v_max), static_cast<double>(in.box.w_min), static_cast<double>(in.box.w_max));
}

}  // namespace sams::judge
