// SPDX-License-Identifier: MIT
// The schema of the SPEC §5 vehicle file as the SAX reader (config_json.cpp) walks it: the places
// of the file, the kind of JSON value each takes, the members of each object, the tuples, and the
// edit distance behind the did-you-mean hints. Internal to the reader.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "reference/owned_config.hpp"

namespace sams::cli::schema {

// The places of the file. Each node takes one kind of JSON value.
enum class Node : std::uint8_t {
  vehicle, shape, point, braking, measurement, latency, arc_segments, scanner, pose, fov, sectors, unit,
  physics, mass, brakes, brake, at, brake_kind, coefficient, inertia, centroid, braking_model,
  coordinate,  // a number of a point, a measurement, pose, fov, a brake's `at` or the centroid
  extra,       // an element beyond a tuple's length: only counted, for the sentence
};

enum class Kind : std::uint8_t { object, array, float32, int32, string, any };

constexpr Kind kind_of(Node node) {
  switch (node) {
    case Node::vehicle:
    case Node::scanner:
    case Node::physics:
    case Node::brake: return Kind::object;
    case Node::shape:
    case Node::point:
    case Node::braking:
    case Node::measurement:
    case Node::pose:
    case Node::fov:
    case Node::brakes:
    case Node::at:
    case Node::centroid: return Kind::array;
    case Node::arc_segments:
    case Node::sectors: return Kind::int32;
    case Node::brake_kind:
    case Node::braking_model: return Kind::string;
    case Node::extra: return Kind::any;
    default: return Kind::float32;
  }
}

struct Field {
  std::string_view name;
  Node node;
  bool required;
};

// In the order of the messages: a hint names the first nearest field, a missing one the first absent.
// At most 8 members per object (Frame::seen has one bit each).
constexpr std::array<Field, 7> kVehicleFields{{{"shape", Node::shape, true},
                                               {"braking", Node::braking, true},
                                               {"latency", Node::latency, true},
                                               {"arc_segments", Node::arc_segments, false},
                                               {"scanner", Node::scanner, false},
                                               {"physics", Node::physics, false},
                                               {"braking_model", Node::braking_model, false}}};
constexpr std::array<Field, 4> kScannerFields{{{"pose", Node::pose, true},
                                               {"fov", Node::fov, true},
                                               {"sectors", Node::sectors, true},
                                               {"unit", Node::unit, true}}};
constexpr std::array<Field, 4> kPhysicsFields{{{"mass", Node::mass, true},
                                               {"brakes", Node::brakes, true},
                                               {"inertia", Node::inertia, false},
                                               {"centroid", Node::centroid, false}}};
constexpr std::array<Field, 3> kBrakeFields{{{"at", Node::at, true},
                                             {"kind", Node::brake_kind, true},
                                             {"c", Node::coefficient, true}}};
// Indices of the optional physics members, for the defaults (Frame::seen bits).
inline constexpr std::size_t kInertiaField = 2;
inline constexpr std::size_t kCentroidField = 3;

/// The words of the string fields, in the order of BrakeKind's values.
inline constexpr const auto& kBrakeKinds = reference::kBrakeKindNames;
constexpr std::array<std::string_view, 2> kBrakingModels{"paper", "physics"};

constexpr std::size_t kLongestName = 13;  // "braking_model": the row of edit_distance
constexpr bool short_names(std::span<const Field> fields) {
  return std::ranges::all_of(fields, [](const Field& f) { return f.name.size() <= kLongestName; });
}
constexpr bool short_words(std::span<const std::string_view> words) {
  return std::ranges::all_of(words, [](std::string_view w) { return w.size() <= kLongestName; });
}
static_assert(short_names(kVehicleFields) && short_names(kScannerFields) && short_names(kPhysicsFields) &&
              short_names(kBrakeFields) && short_words(kBrakeKinds) && short_words(kBrakingModels));

/// The members of an object node.
constexpr std::span<const Field> fields_of(Node object) {
  switch (object) {
    case Node::scanner: return kScannerFields;
    case Node::physics: return kPhysicsFields;
    case Node::brake: return kBrakeFields;
    default: return kVehicleFields;
  }
}

struct Tuple {
  std::size_t size;
  const char* form;
  const char* members;  // one letter per element (".x"), or nullptr: elements are indexed ("[0]")
};

constexpr Tuple tuple_of(Node node) {
  switch (node) {
    case Node::point:
    case Node::at: return {2, "[x, y]", "xy"};
    case Node::centroid: return {2, "[x, y]", nullptr};  // the core names it physics.centroid[0]
    case Node::measurement: return {2, "[v, s]", "vs"};
    case Node::pose: return {3, "[x, y, theta]", nullptr};
    default: return {2, "[min, max]", nullptr};  // fov
  }
}

/// Levenshtein distance of a key to a name; any value above 2 when the lengths alone differ by more
/// (so a long key costs nothing), and one row on the stack since names are short.
inline std::size_t edit_distance(std::string_view key, std::string_view name) {
  if (key.size() > name.size() + 2 || name.size() > key.size() + 2) {
    return 3;
  }
  std::array<std::size_t, kLongestName + 1> row{};
  for (std::size_t j = 0; j <= name.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= key.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= name.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (key[i - 1] == name[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[name.size()];
}

/// The first of `names` within two edits of `key`, nearest first; empty when there is none.
template <class Names, class NameOf>
std::string_view nearest_name(std::string_view key, const Names& names, NameOf name_of) {
  std::string_view nearest;
  std::size_t best = 3;  // suggest only names within two edits
  for (const auto& n : names) {
    if (const std::size_t d = edit_distance(key, name_of(n)); d < best) {
      best = d;
      nearest = name_of(n);
    }
  }
  return nearest;
}

}  // namespace sams::cli::schema
